// The object behind an lc_probe: a cubemap, its capture point and its proxy.
#pragma once

#include "core/host_memory.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gl/gl_api.h"

namespace lc::detail {

// Where a probe applies when draws blend probes (lc_influence), world
// space, in double.
struct Influence {
    lc_influence_shape shape = LC_INFLUENCE_NONE;
    glm::dvec3 box_min{0.0}, box_max{0.0};  // LC_INFLUENCE_BOX and _OBB (before the turn)
    glm::dvec3 sphere_center{0.0};          // LC_INFLUENCE_SPHERE
    double sphere_radius = 0.0;
    double blend_distance[6] = {};  // -x, +x, -y, +y, -z, +z (the sphere: [0])
    int priority = 0;
    bool interior = false;
    // LC_INFLUENCE_OBB's turn about `pivot` (the probe's capture point); the
    // identity for the other shapes, so every box is seen through box_frame.
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 pivot{0.0};

    bool is_box() const { return shape == LC_INFLUENCE_BOX || shape == LC_INFLUENCE_OBB; }
    // World to the box's own frame, where it is [box_min, box_max].
    glm::dmat3 world_to_box() const { return glm::mat3_cast(glm::conjugate(orientation)); }
    glm::dvec3 box_frame(glm::dvec3 world) const { return pivot + world_to_box() * (world - pivot); }
};

// A probe holds no GL object: its cubemap does. Positions are kept in
// double so probe-space transforms stay exact far from the origin.
struct Probe {
    HostString label;
    uint32_t cubemap = 0;  // handle id
    lc_proxy proxy = LC_PROXY_INFINITE;
    glm::dvec3 position{0.0}, box_min{0.0}, box_max{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // unit; what LC_PROXY_OBB turns the box by
    glm::dvec3 sphere_center{0.0};               // LC_PROXY_SPHERE's, world space
    double sphere_radius = 0.0;                  // world units, > 0 for LC_PROXY_SPHERE
    Influence influence;

    void destroy_gl(const GlApi&) {}  // nothing of its own in GL
};

}  // namespace lc::detail
