// The object behind an lc_light: a point light's settings and, with
// shadow_map_size, its shadow map.
#pragma once

#include "core/host_memory.h"

#include <glm/glm.hpp>

#include "gl/gl_api.h"
#include "localcube/localcube.h"

namespace lc::detail {

// `d` with every zero that stands for a default replaced by that default
// (the flags say which zeros are meant): the one place a light's defaults
// live. Validation and the Light read the result.
lc_light_desc light_desc_defaults(const lc_light_desc& d);

// A point light and, with shadow_map_size, its shadow map: a depth texture
// with hardware comparison and the framebuffer that renders into it. After
// a context loss the map is remade empty; the host renders it every frame.
struct Light {
    HostString label;
    glm::dvec3 position{0.0};   // double, like probes, for far-from-origin worlds
    glm::vec3 radiance{1.0f};   // colour * intensity
    uint32_t shadow_probe = 0;  // handle id; 0 = no cubemap shadows
    float softness = 0.0f;
    float radius = 0.0f;      // > 0: the area-light rule instead of softness
    uint32_t shadow_lod = 0;  // lc_shadow_lod flags
    uint32_t shadow_map_size = 0, shadow_map_taps = 4;
    float shadow_map_bias = 4.0f, shadow_map_slope_bias = 2.0f;

    GLuint depth_texture = 0, framebuffer = 0;
    bool shadow_map_filled = false;       // casters were rendered into it since it was made
    glm::dmat4 world_to_light_clip{1.0};  // the frustum of the last render
    bool warned_no_frustum = false;       // the light-inside-the-casters warning is logged once

    // Makes the (empty) shadow map, if the light has one. False on GL_OUT_OF_MEMORY
    // or an incomplete framebuffer (nothing left behind).
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() {
        depth_texture = framebuffer = 0;
        shadow_map_filled = false;
    }
};

}  // namespace lc::detail
