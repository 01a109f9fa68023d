// The scene of the first end-to-end draw: a unit mirror sphere at the origin
// reflecting a cubemap whose texels encode their direction, so the expected
// colour of each pixel is direction_color(R) for the analytic reflected ray.
#pragma once

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "support/images.h"

namespace lc_test {

struct MirrorSphere {
    lc_mesh mesh{0};
    lc_cubemap cubemap{0};
    lc_probe probe{0};    // infinite: no proxy volume
    lc_draw_desc draw{};  // reflectivity 1, base colour black
    glm::vec3 eye{0.4f, 0.7f, 3.0f};
    glm::mat4 view_projection{1.0f};
};

// Registers the sphere (48 x 96) and a `face_size` direction cubemap.
// Returns LC_OK or the first failing call's result.
lc_result create_mirror_sphere(lc_context* ctx, MirrorSphere* scene, int face_size = 64);

// What the draw should look like at size x size: per pixel, the analytic
// sphere hit, and the colour looked up along the reflected ray (or, with
// reflect = false, along the view ray: the "no reflection" control). `mask`
// marks pixels whose hit faces the camera (|N.V| > 0.3), away from the
// silhouette where the tessellated sphere and the analytic one differ.
RgbaImage expected_mirror_sphere(const MirrorSphere& scene, uint32_t size, bool reflect, std::vector<uint8_t>* mask);

}  // namespace lc_test
