// trace_glossy: the GGX lobe of reflected directions, importance-sampled and
// traced through the real scene or through a box proxy (see reference.h).
#include <cmath>
#include <stdexcept>

#include "primary_rays.h"
#include "reference/reference.h"

namespace lc_ref {
namespace {

constexpr float kPi = 3.14159265358979f;

// A well-mixed 64-bit hash (splitmix64's finaliser).
uint64_t mix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Two numbers in [0, 1) from a hash.
glm::vec2 hash_shift(uint32_t seed, size_t pixel) {
    const uint64_t h = mix64((uint64_t(seed) << 40) ^ uint64_t(pixel));
    return {float(h >> 40) / float(1 << 24), float((h >> 16) & 0xFFFFFF) / float(1 << 24)};
}

// A unit vector perpendicular to unit n.
glm::vec3 perpendicular(glm::vec3 n) {
    const glm::vec3 other = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, other));
}

// Where the ray from `origin` (inside the box) along `d` leaves the box:
// slabs, with its own arithmetic (nothing shared with the module).
glm::vec3 box_exit(const BoxProxy& box, glm::vec3 origin, glm::vec3 d) {
    float t = INFINITY;
    for (int i = 0; i < 3; ++i) {
        if (d[i] > 0.0f) t = std::fmin(t, (box.box_max[i] - origin[i]) / d[i]);
        if (d[i] < 0.0f) t = std::fmin(t, (box.box_min[i] - origin[i]) / d[i]);
    }
    return origin + std::fmax(t, 0.0f) * d;
}

}  // namespace

Image trace_glossy(const Scene& surfaces, const Scene& environment, const View& view, const GlossyRay& ray,
                   const BoxProxy* proxy) {
    if (ray.samples < 1) throw std::invalid_argument("lc_reference: trace_glossy needs samples >= 1");
    if (!(ray.roughness >= 0.0f && ray.roughness <= 1.0f))
        throw std::invalid_argument("lc_reference: trace_glossy needs roughness in [0, 1]");
    const float alpha = ray.roughness * ray.roughness;
    const float golden = 0.6180339887f;  // the Fibonacci lattice's second coordinate steps by 1/phi
    // The colour along one reflected direction from the hit.
    auto color_along = [&](glm::vec3 origin, glm::vec3 direction) {
        if (!proxy) return environment.color_along(origin, direction, ray.start_offset);
        return environment.color_along(proxy->capture, box_exit(*proxy, origin, direction) - proxy->capture);
    };
    Image image;
    image.width = view.width;
    image.height = view.height;
    image.rgb.assign(size_t(view.width) * view.height, glm::vec3(0.0f));
    image.mask.assign(size_t(view.width) * view.height, 0);
    detail::for_each_primary_hit(surfaces, view, [&](size_t pixel, const Hit& hit, const detail::Ray& primary) {
        const glm::vec3 n = hit.shading_normal, d = primary.direction;
        const glm::vec3 mirror = d - 2.0f * glm::dot(n, d) * n;
        const glm::vec3 t = perpendicular(n), b = glm::cross(n, t);
        const glm::vec2 shift = hash_shift(ray.seed, pixel);
        glm::vec3 sum(0.0f);
        int kept = 0;
        for (int i = 0; i < ray.samples && alpha > 0.0f; ++i) {
            const float u1 = std::fmod((float(i) + 0.5f) / float(ray.samples) + shift.x, 1.0f);
            const float u2 = std::fmod(float(i) * golden + shift.y, 1.0f);
            // GGX: tan^2(theta_h) = alpha^2 u / (1 - u) samples D(h) (h.n).
            const float tan2 = alpha * alpha * u1 / std::fmax(1.0f - u1, 1e-7f);
            const float cos_h = 1.0f / std::sqrt(1.0f + tan2), sin_h = std::sqrt(tan2) * cos_h;
            const float phi = 2.0f * kPi * u2;
            const glm::vec3 h = sin_h * (std::cos(phi) * t + std::sin(phi) * b) + cos_h * n;
            const glm::vec3 r = d - 2.0f * glm::dot(h, d) * h;
            if (glm::dot(r, n) <= 0.0f) continue;  // reflected into the surface
            sum += color_along(hit.position, r);
            ++kept;
        }
        image.rgb[pixel] = kept ? sum / float(kept) : color_along(hit.position, mirror);
        image.mask[pixel] = 1;
    });
    return image;
}

}  // namespace lc_ref
