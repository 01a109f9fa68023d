#include "support/mirror_check.h"

#include <cmath>
#include <vector>

#include "math/local_correction.h"
#include "render/draw.h"

namespace lc_test {

MirrorCheck check_against_mirror(lc_context* ctx, lc_platform* platform, const lc_draw_desc& draw, const Room& room) {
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
    // The probe-space box, worked out here in double from the room itself.
    const glm::dvec3 c(room.capture), lo(room.box_min), hi(room.box_max);
    const glm::dvec3 half = 0.5 * (hi - lo);
    const glm::vec3 box_min((lo - c) / half), box_max((hi - c) / half);
    const glm::vec3 axis_scale(std::max(half.x, std::max(half.y, half.z)) / half);
    glm::vec3 clamp_min, clamp_max;
    lc::detail::box_clamp_bounds(box_min, box_max, lc::detail::kInsideMargin, &clamp_min, &clamp_max);
    const float ior = draw.material.ior;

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
        const glm::vec3 mirror = lc::detail::box_lookup_direction(p, ray, axis_scale, box_min, box_max, clamp_min,
                                                                  clamp_max, lc::detail::kDirectionEpsilon);
        const double relative = double(glm::length(gpu - mirror)) / std::max(1e-6, double(glm::length(mirror)));
        check.max_relative = std::max(check.max_relative, relative);
        ++check.fragments;
    }
    return check;
}

}  // namespace lc_test
