// A GL test fixture in the textured box room: the room traced once into a
// cubemap by the reference, the same cubemap registered twice in the
// module (as a box probe and as an infinite one), and helpers to draw a
// surface and compare it with the reference's trace of the same view.
#pragma once

#include <string>

#include <glm/gtc/quaternion.hpp>

#include "support/gl_fixture.h"
#include "support/images.h"
#include "support/room_scene.h"

namespace lc_test {

class RoomTest : public GlTest {
protected:
    static constexpr int kCubemapSize = 512;  // see the thresholds below
    static constexpr uint32_t kImageSize = 128;

    RoomTest() { size_ = kImageSize; }
    void SetUp() override;

    // The room's environment scene and its traced cubemap faces, made once per process.
    static const lc_ref::Scene& environment();
    static const std::vector<std::vector<uint8_t>>& cubemap_faces();

    // Draws `surface` with `material` (its environment set to the box or the
    // infinite probe) from `camera`; the image read back.
    RgbaImage draw(const lc_ref::Mesh& surface, lc_material material, bool local, const Camera& camera);
    // The same with `material`'s environment set to `probe`; or, `blended`,
    // with `probe` blended by its influence (LC_BLENDING_INFLUENCES, no
    // fallback) beside the blend partner, which must then take the blending
    // path (asserted).
    RgbaImage draw_with(const lc_ref::Mesh& surface, lc_material material, lc_probe probe, const Camera& camera,
                        bool blended = false);
    // Makes the blend partner: a probe whose influence, a 0.5 m sphere about
    // `centre` (put it below the surface), reaches the surface's bounding
    // sphere but none of its pixels. A probe whose influence holds the whole
    // surface is read alone, with no blending code; beside the partner
    // (lower priority, weight 0 on the surface) the draw blends two, so
    // what a blended draw shows of that probe can be held to the truth.
    void make_blend_partner(glm::vec3 centre);

    // Points both probes at another cubemap (e.g. one the module baked).
    void use_cubemap(lc_cubemap cubemap);

    // The reference's trace of the same view, and the pixels to compare.
    struct Expected {
        RgbaImage image;
        std::vector<uint8_t> mask;  // primary ray hit the surface, eroded by a pixel
    };
    Expected trace(const lc_ref::Mesh& surface, const lc_ref::SecondaryRay& ray, const Camera& camera);
    // The same in another environment (e.g. the room with something in it).
    Expected trace(const lc_ref::Scene& environment, const lc_ref::Mesh& surface, const lc_ref::SecondaryRay& ray,
                   const Camera& camera);

    // Compares local and infinite drawings of one view with the reference,
    // prints the figures, and asserts: local mean <= kMaxMean and p99 <=
    // kMaxP99, infinite mean at least kControlRatio times the local mean.
    void expect_local_beats_infinite(const std::string& view, const lc_ref::Mesh& surface, lc_material material,
                                     const lc_ref::SecondaryRay& ray, const Camera& camera);

    // One mirror view of `surface` in `environment` (a scene other than the
    // box room, e.g. the turned room or the dome), drawn once per probe of
    // `probes` (a label each, the candidate first) with `correction`, each
    // compared with the reference's trace: the candidate meets kMaxMean and
    // kMaxP99, every other probe (a control) is kControlRatio times worse.
    struct NamedProbe {
        const char* name;
        lc_probe probe;
        bool blended = false;  // drawn through blending (draw_with's `blended`)
    };
    void expect_candidate_beats_controls(const std::string& view, const lc_ref::Scene& environment,
                                         const lc_ref::Mesh& surface, const Camera& camera,
                                         const std::vector<NamedProbe>& probes,
                                         lc_correction correction = LC_CORRECTION_PER_FRAGMENT);

    // Thresholds in 0-255 units, tighter than the 2 / 24 first asked for.
    // What is left is the cubemap's resolution: with 512^2 faces the worst
    // view measures mean 0.61, p99 11; with 256^2 faces the same views
    // measured mean 1.1-1.8, p99 16-24 (error at the texture's sharp edges).
    // Draws the test sphere with `material` (its environment set to the box
    // probe) through the debug variant and asserts the shader's corrected
    // direction equals the C++ mirror's within 1e-5 relative on every
    // fragment. Needs an RGBA32F platform (color_format_).
    void expect_shader_equals_mirror(lc_material material);
    // The same check of any draw in the room (see check_against_mirror for
    // `obb_orientation` and `dome`).
    void expect_draw_equals_mirror(const lc_draw_desc& draw, const glm::dquat* obb_orientation,
                                   const Dome* dome = nullptr);

    static constexpr double kMaxMean = 1.0, kMaxP99 = 16.0, kPixelThreshold = 24.0, kControlRatio = 5.0;

    // Far from the origin: the room, the surface and the view moved by
    // `offset` (world units, in double) and handed to the module in float,
    // as a host there would hand them. Where the offset goes:
    enum class FarMode {
        kModelMatrix,  // the mesh keeps its vertices; the offset is in its model matrix
        kVertices,     // the vertices themselves sit far away (each rounded to float there)
        kVerticesRaw,  // as kVertices, with the module's re-centring undone (a test hook): the control
    };

    // A view whose float view-projection stays exact when it is moved far
    // (draw_far checks it, row by row): the camera looks along an axis, so the
    // rotation is 0s and 1s, and the image window is shifted off-axis by
    // dyadic fractions instead of tilting the camera. A tilted camera's float
    // matrix at 1e5 holds its translation only to about a centimetre (the
    // float spacing there times the projection's scale): measured, the
    // floor view tilted as the origin tests see it then shows mean 3.8 even
    // with the offset in the model matrix. That is a limit of the float
    // view_projection the host passes, not of the meshes, so these views
    // keep it out of what the far tests measure.
    struct AxisView {
        glm::vec3 eye;          // multiples of 1/4
        glm::vec3 forward, up;  // unit axis vectors
        glm::vec2 shift{0.0f};  // window centre at unit distance (right, up): multiples of 1/8
        float half = 1.0f;      // window half-size at unit distance: a power of two
        // World to clip with the eye moved by `offset` (near 0.05, far 50).
        glm::dmat4 view_projection(glm::dvec3 offset) const;
    };

    struct FarDraw {
        RgbaImage image;
        // The reference's trace, at the origin, of exactly what the module was
        // given (the rounded vertices moved back in double).
        Expected expected;
        ImageError error;
    };
    // Draws `surface` with `material` against the moved room's box probe,
    // whose cubemap is traced from where the float capture point really is
    // (so the module's input is exact and what is measured is the module
    // alone), and compares it with the reference. Offset 0 is the origin case.
    FarDraw draw_far(const lc_ref::Mesh& surface, const lc_material& material, const lc_ref::SecondaryRay& ray,
                     const AxisView& view, glm::dvec3 offset, FarMode mode);

    Room room_;
    lc_cubemap cubemap_{0};
    lc_probe box_probe_{0}, infinite_probe_{0};
    lc_probe blend_partner_{0};
};

}  // namespace lc_test
