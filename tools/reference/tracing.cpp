// trace / trace_primary: primary rays through pixel centres, then the
// reflected or refracted ray GLSL would compute for the same hit.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel_rows.h"
#include "primary_rays.h"
#include "reference/reference.h"

namespace lc_ref {
namespace {

using detail::Ray;

// GLSL reflect(I, N).
glm::vec3 reflect_glsl(glm::vec3 incident, glm::vec3 normal) {
    return incident - 2.0f * glm::dot(normal, incident) * normal;
}

// GLSL refract(I, N, eta) for unit I and N; false (and no output) on total internal reflection,
// where GLSL would return the zero vector.
bool refract_glsl(glm::vec3 incident, glm::vec3 normal, float eta, glm::vec3* refracted) {
    const float cos_i = glm::dot(normal, incident);
    const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
    if (k < 0.0f) return false;
    *refracted = eta * incident - (eta * cos_i + std::sqrt(k)) * normal;
    return true;
}

// What the ray sees of the environment: its colour, lit as ray.lighting says if it says.
// `t_near` is how far along the unit direction the ray starts.
glm::vec3 environment_color(const Scene& environment, glm::vec3 origin, glm::vec3 direction, const SecondaryRay& ray,
                            float t_near = 0.0f) {
    if (!ray.lighting) return environment.color_along(origin, direction, t_near);
    const Hit hit = environment.intersect(origin, direction, t_near);
    if (!hit.hit) return glm::vec3(0.0f);
    const Lighting& lit = *ray.lighting;
    const glm::vec3 to_light = lit.light->position - hit.position;
    const float length = glm::length(to_light);
    const float n_dot_l = length > 0.0f ? std::max(glm::dot(hit.shading_normal, to_light / length), 0.0f) : 0.0f;
    const float visibility =
        n_dot_l > 0.0f ? light_visibility(environment, hit.position, hit.geometric_normal, *lit.light) : 0.0f;
    return environment.color_at(hit) * (lit.ambient + lit.color * (n_dot_l * visibility));
}

// Relative index for crossing `hit`: `ior` is inside over outside, and front faces face outside.
float crossing_eta(const Hit& hit, float ior) { return hit.front_face ? 1.0f / ior : ior; }

// A ray travelling inside the solid `surfaces` from `origin`: find where it
// leaves, refracting out or reflecting internally (at most max_bounces times;
// black once they run out). The solid is assumed closed; a ray that finds no
// further surface has left through a gap and is traced on unchanged.
glm::vec3 color_through_solid(const Scene& surfaces, const Scene& environment, Ray inside, const SecondaryRay& ray) {
    // Past the surface the ray starts on, whatever the scene's units.
    const float offset = 1e-4f * surfaces.extent();
    for (int reflections = 0;; ++reflections) {
        const Hit exit = surfaces.intersect(inside.origin, inside.direction, offset);
        if (!exit.hit) return environment_color(environment, inside.origin, inside.direction, ray);
        glm::vec3 outgoing;
        if (refract_glsl(inside.direction, exit.shading_normal, crossing_eta(exit, ray.ior), &outgoing)) {
            return environment_color(environment, exit.position, outgoing, ray);
        }
        if (reflections == ray.max_bounces) return glm::vec3(0.0f);
        inside = {exit.position, reflect_glsl(inside.direction, exit.shading_normal)};
    }
}

// The colour the secondary ray of `ray.kind` sees from the primary hit, with the one index ray.ior.
glm::vec3 single_index_color(const Scene& surfaces, const Scene& environment, const Hit& hit, glm::vec3 direction,
                             const SecondaryRay& ray) {
    const glm::vec3 normal = hit.shading_normal;  // faces the eye, back faces already flipped
    const glm::vec3 reflected = reflect_glsl(direction, normal);
    if (ray.kind == SecondaryRay::Kind::kReflection)
        return environment_color(environment, hit.position, reflected, ray, ray.start_offset);

    glm::vec3 refracted;
    const bool crossed = refract_glsl(direction, normal, crossing_eta(hit, ray.ior), &refracted);
    if (ray.kind == SecondaryRay::Kind::kRefraction) {
        return environment_color(environment, hit.position, crossed ? refracted : reflected, ray, ray.start_offset);
    }
    // Two interfaces: the ray is inside the solid if it crossed in through a front face, or if it met a back
    // face (the eye inside) and reflected totally; otherwise it is outside and goes straight to the environment.
    const bool inside = crossed == hit.front_face;
    const Ray next{hit.position, crossed ? refracted : reflected};
    if (!inside) return environment_color(environment, next.origin, next.direction, ray);
    return color_through_solid(surfaces, environment, next, ray);
}

// The index that channel c (0 red, 1 green, 2 blue) refracts with, as KHR_materials_dispersion spreads ray.ior.
float channel_ior(const SecondaryRay& ray, int c) {
    const float half_spread = (ray.ior - 1.0f) * 0.025f * ray.dispersion;
    // The red index is kept at least 1 where ior is (below 1 the spread is negative and red the larger).
    const float red = ray.ior >= 1.0f ? std::max(ray.ior - half_spread, 1.0f) : ray.ior - half_spread;
    const float iors[3] = {red, ray.ior, ray.ior + half_spread};
    return iors[c];
}

// What the secondary ray sees: one trace, or with dispersion one per colour channel, each keeping its own channel.
glm::vec3 secondary_color(const Scene& surfaces, const Scene& environment, const Hit& hit, glm::vec3 direction,
                          const SecondaryRay& ray) {
    if (ray.dispersion == 0.0f || ray.kind == SecondaryRay::Kind::kReflection)
        return single_index_color(surfaces, environment, hit, direction, ray);
    glm::vec3 color;
    for (int c = 0; c < 3; ++c) {
        SecondaryRay channel = ray;
        channel.ior = channel_ior(ray, c);
        color[c] = single_index_color(surfaces, environment, hit, direction, channel)[c];
    }
    return color;
}

// An image of the view where shade(hit, ray) colours every pixel whose primary ray hits `surfaces`.
template <typename Shade>
Image render(const Scene& surfaces, const View& view, const Shade& shade) {
    Image image;
    image.width = view.width;
    image.height = view.height;
    image.rgb.assign(size_t(view.width) * view.height, glm::vec3(0.0f));
    image.mask.assign(size_t(view.width) * view.height, 0);
    detail::for_each_primary_hit(surfaces, view, [&](size_t pixel, const Hit& hit, const Ray& ray) {
        image.rgb[pixel] = shade(hit, ray);
        image.mask[pixel] = 1;
    });
    return image;
}

}  // namespace

std::vector<uint8_t> Image::rgba8() const {
    std::vector<uint8_t> bytes(rgb.size() * 4);
    for (size_t i = 0; i < rgb.size(); ++i) {
        for (int c = 0; c < 3; ++c) bytes[i * 4 + c] = detail::to_unorm8(rgb[i][c]);
        bytes[i * 4 + 3] = 255;
    }
    return bytes;
}

Image trace(const Scene& surfaces, const Scene& environment, const View& view, const SecondaryRay& ray) {
    if (!(ray.dispersion >= 0.0f)) throw std::invalid_argument("lc_ref::trace: dispersion must be >= 0");
    return render(surfaces, view, [&](const Hit& hit, const Ray& primary) {
        return secondary_color(surfaces, environment, hit, primary.direction, ray);
    });
}

Image trace_primary(const Scene& scene, const View& view) {
    return render(scene, view, [&](const Hit& hit, const Ray& /*primary*/) { return scene.color_at(hit); });
}

std::vector<int> primary_meshes(const Scene& scene, const View& view) {
    std::vector<int> meshes(size_t(view.width) * view.height, -1);
    detail::for_each_primary_hit(scene, view,
                                 [&](size_t pixel, const Hit& hit, const Ray&) { meshes[pixel] = hit.mesh; });
    return meshes;
}

}  // namespace lc_ref
