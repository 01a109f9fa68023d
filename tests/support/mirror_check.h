// Holds the shader's locally corrected lookup direction to the C++ mirror
// (module/src/math/local_correction.h): the debug variant writes, as floats,
// the shaded point, view direction and normal it used and the direction it
// looked up; the mirror recomputes the last from the first three.
#pragma once

#include <string>

#include <glm/gtc/quaternion.hpp>

#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "support/room_scene.h"

namespace lc_test {

struct MirrorCheck {
    size_t fragments = 0;     // covered pixels compared
    double max_relative = 0;  // largest difference of the unit directions gpu and mirror
    size_t non_finite = 0;    // fragments where the GPU wrote NaN or inf
    size_t outside = 0;       // fragments whose shaded point the vertex stage left outside the clamp bounds
    std::string error;        // a failed call, if any
};

// Draws `draw` (whose material's probe is the room's box probe) four times
// with the debug output variant into `platform` (an RGBA32F one) and
// compares every covered pixel. With `obb_orientation`, the probe is instead
// the room's box as an LC_PROXY_OBB turned by it (unit), and the mirror is
// obb_lookup_direction (view direction and normal come in box orientation).
// With `dome`, the probe is instead the dome's LC_PROXY_SPHERE probe, and
// the mirror is sphere_lookup_direction (room and obb_orientation unused).
MirrorCheck check_against_mirror(lc_context* ctx, lc_platform* platform, const lc_draw_desc& draw, const Room& room,
                                 const glm::dquat* obb_orientation = nullptr, const Dome* dome = nullptr);

}  // namespace lc_test
