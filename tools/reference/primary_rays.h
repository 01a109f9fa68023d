// Internal to lc_reference: the primary ray of each pixel of a View and the
// walk over a view's hits, so every per-pixel output (trace, trace_primary,
// trace_light) sees the same rays and the same hits.
#pragma once

#include <cstddef>
#include <cstdint>

#include "parallel_rows.h"
#include "reference/reference.h"

namespace lc_ref::detail {

struct Ray {
    glm::vec3 origin, direction;
};

// The ray from the eye through the centre of pixel (x, y); y = 0 is the top row.
inline Ray primary_ray(const View& view, const glm::mat4& clip_to_world, uint32_t x, uint32_t y) {
    const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(view.width) - 1.0f,
                        1.0f - 2.0f * (float(y) + 0.5f) / float(view.height));
    const glm::vec4 far_point = clip_to_world * glm::vec4(ndc, 1.0f, 1.0f);
    return {view.eye, glm::normalize(glm::vec3(far_point) / far_point.w - view.eye)};
}

// Calls visit(pixel, hit, ray) for every pixel whose primary ray hits
// `surfaces`, with pixel = y * width + x (top row first), rows spread over
// all hardware threads; a visit writes only its own pixel.
template <typename Visit>
void for_each_primary_hit(const Scene& surfaces, const View& view, const Visit& visit) {
    const glm::mat4 clip_to_world = glm::inverse(view.view_projection);
    for_each_row(view.height, [&](uint32_t y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const Ray ray = primary_ray(view, clip_to_world, x, y);
            const Hit hit = surfaces.intersect(ray.origin, ray.direction);
            if (hit.hit) visit(size_t(y) * view.width + x, hit, ray);
        }
    });
}

}  // namespace lc_ref::detail
