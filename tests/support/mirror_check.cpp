#include "support/mirror_check.h"

#include <cmath>
#include <vector>

#include "math/local_correction.h"
#include "render/draw.h"

namespace lc_test {

MirrorCheck check_against_mirror(lc_context* ctx, lc_platform* platform, const lc_draw_desc& draw, const Room& room,
                                 const glm::dquat* obb_orientation, const Dome* dome) {
    MirrorCheck check;
    const uint32_t w = lc_platform_width(platform), h = lc_platform_height(platform);
    std::vector<float> outputs[4];
    for (int k = 0; k < 4; ++k) {
        lc_platform_clear(platform, 0, 0, 0, 0);
        lc::detail::DrawOptions options;
        options.extra_bits = lc::detail::kVariantDebugOutput;
        options.debug_output = k;
        if (lc_result r = lc::detail::draw_surface(ctx, draw, options)) {
            check.error = std::string("debug draw failed: ") + lc_result_string(r);
            return check;
        }
        outputs[k].resize(size_t(w) * h * 4);
        if (!lc_platform_read_rgba32f(platform, outputs[k].data())) {
            check.error = "RGBA32F readback failed";
            return check;
        }
    }
    // The probe-space box, worked out here in double from the room itself:
    // the capture point at the origin, divided by the largest half-extent.
    const glm::dvec3 c(room.capture), lo(room.box_min), hi(room.box_max);
    const glm::dvec3 half = 0.5 * (hi - lo);
    const double largest = std::max(half.x, std::max(half.y, half.z));
    const glm::vec3 box_min((lo - c) / largest), box_max((hi - c) / largest);
    glm::vec3 clamp_min, clamp_max;
    lc::detail::box_clamp_bounds(box_min, box_max, lc::detail::kInsideMargin, &clamp_min, &clamp_max);
    const float ior = draw.material.ior;
    // The oriented box's way back to world orientation, as floats (the block's).
    const glm::mat3 to_world(obb_orientation ? glm::mat3_cast(*obb_orientation) : glm::dmat3(1.0));
    const lc::detail::Rotation<float> rotation{to_world[0], to_world[1], to_world[2]};
    // The dome's probe-space sphere, likewise from the dome: the unit sphere
    // about (centre - capture) / radius.
    const glm::vec3 sphere_center =
        dome ? glm::vec3((glm::dvec3(dome->centre) - glm::dvec3(dome->capture)) / double(dome->radius))
             : glm::vec3(0.0f);
    const float sphere_clamp_radius = 1.0f - lc::detail::kInsideMargin;

    for (size_t i = 0; i < size_t(w) * h; ++i) {
        if (outputs[0][i * 4 + 3] != 1.0f) continue;  // not covered
        auto at = [&](int k) { return glm::vec3(outputs[k][i * 4], outputs[k][i * 4 + 1], outputs[k][i * 4 + 2]); };
        const glm::vec3 gpu = at(0), p = at(1), d = at(2), n = at(3);
        if (!std::isfinite(gpu.x) || !std::isfinite(gpu.y) || !std::isfinite(gpu.z)) {
            ++check.non_finite;
            continue;
        }
        glm::vec3 ray = glm::reflect(d, n);
        if (ior != 0.0f) {
            glm::vec3 refracted;
            // Every covered fragment of these tests is a front face: eta = 1 / ior.
            if (lc::detail::refract_direction(d, n, 1.0f / ior, &refracted)) ray = refracted;
        }
        // The GPU's p is already inside (the vertex stage clamps it); it
        // must be, or the exit below is not the box's.
        const bool inside = dome ? glm::length(glm::dvec3(p) - glm::dvec3(sphere_center)) <= sphere_clamp_radius + 1e-6
                                 : p == lc::detail::clamp_into_box(p, clamp_min, clamp_max);
        if (!inside) ++check.outside;
        const glm::vec3 mirror = dome ? lc::detail::sphere_lookup_direction(p, ray, sphere_center)
                                 : obb_orientation
                                     ? lc::detail::obb_lookup_direction(p, ray, box_min, box_max, rotation)
                                     : lc::detail::box_lookup_direction(p, ray, box_min, box_max);
        // Both are the exit times a positive factor, not the same factor (the
        // GPU reflects about a normal it has not normalized): compare directions.
        const double relative = double(glm::length(glm::normalize(gpu) - glm::normalize(mirror)));
        check.max_relative = std::max(check.max_relative, relative);
        ++check.fragments;
    }
    return check;
}

}  // namespace lc_test
