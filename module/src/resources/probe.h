// The object behind an lc_probe: a cubemap, its capture point and its proxy.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gl/gl_api.h"

namespace lc::detail {

// A probe holds no GL object: its cubemap does. Positions are kept in
// double so probe-space transforms stay exact far from the origin.
struct Probe {
    std::string label;
    uint32_t cubemap = 0;  // handle id
    lc_proxy proxy = LC_PROXY_INFINITE;
    glm::dvec3 position{0.0}, box_min{0.0}, box_max{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // unit; what LC_PROXY_OBB turns the box by

    void destroy_gl(const GlApi&) {}  // nothing of its own in GL
};

}  // namespace lc::detail
