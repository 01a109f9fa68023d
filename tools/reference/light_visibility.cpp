// light_visibility / trace_light: how much of a point or sphere light a
// surface point sees. Embree's occlusion query decides every shadow ray; the
// code here only chooses where the rays start and end.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/constants.hpp>

#include "primary_rays.h"
#include "reference/reference.h"

namespace lc_ref {
namespace {

// pi (3 - sqrt 5): turning by it between samples keeps a spiral's points from lining up in spokes.
constexpr double kGoldenAngle = 2.39996322972865332;

void check_light(const Light& light) {
    if (!(light.radius >= 0.0f)) throw std::invalid_argument("lc_reference: light radius must be >= 0");
    if (light.radius > 0.0f && light.samples < 1) {
        throw std::invalid_argument("lc_reference: a sphere light needs samples >= 1");
    }
}

// Two unit vectors that make an orthonormal basis with the unit `axis`.
void perpendicular_basis(glm::vec3 axis, glm::vec3* u, glm::vec3* v) {
    // Any helper not near the axis keeps the cross product well conditioned.
    const glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    *u = glm::normalize(glm::cross(helper, axis));
    *v = glm::cross(axis, *u);
}

// Whether nothing in `occluders` lies between `origin` and `target`, stopping `gap` short of the target so
// that a surface the light sits on does not shadow it.
bool reaches(const Scene& occluders, glm::vec3 origin, glm::vec3 target, float gap) {
    const glm::vec3 to_target = target - origin;
    const float distance = glm::length(to_target);
    if (distance <= gap) return true;  // no room for anything in between
    return !occluders.occluded(origin, to_target / distance, 0.0f, distance - gap);
}

}  // namespace

float light_visibility(const Scene& occluders, glm::vec3 point, glm::vec3 normal, const Light& light) {
    check_light(light);
    // Off the surface on the light's side, whatever the scene's units, so the receiver does not shadow itself
    // and a surface facing away still gets its geometric visibility.
    const float offset = 1e-4f * occluders.extent();
    const glm::vec3 to_light = light.position - point;
    const glm::vec3 unit_normal = glm::dot(normal, normal) > 0.0f ? glm::normalize(normal) : glm::vec3(0.0f);
    const glm::vec3 origin = point + offset * (glm::dot(unit_normal, to_light) < 0.0f ? -unit_normal : unit_normal);
    if (light.radius == 0.0f) return reaches(occluders, origin, light.position, offset) ? 1.0f : 0.0f;

    // The disc through the light's centre facing the point. Uniform over it is uniform over the solid angle
    // the sphere subtends to first order in radius / distance, enough for the small lights shadows use.
    const float distance = glm::length(to_light);
    const glm::vec3 axis = distance > 0.0f ? to_light / distance : glm::vec3(0, 0, 1);  // at the centre any disc
    glm::vec3 u, v;
    perpendicular_basis(axis, &u, &v);
    int reached = 0;
    for (int i = 0; i < light.samples; ++i) {
        // A golden-angle (Fibonacci) spiral: sample i at radius sqrt((i + 0.5) / n) gives every ring of equal
        // area its share of samples, the same ones every run. The angle in double, for large sample counts.
        const float r = light.radius * std::sqrt((float(i) + 0.5f) / float(light.samples));
        const double angle = std::fmod(kGoldenAngle * double(i), glm::two_pi<double>());
        const glm::vec3 sample = light.position + r * (float(std::cos(angle)) * u + float(std::sin(angle)) * v);
        reached += reaches(occluders, origin, sample, offset);
    }
    return float(reached) / float(light.samples);
}

std::vector<float> LightImage::diffuse() const {
    std::vector<float> term(n_dot_l.size());
    for (size_t i = 0; i < term.size(); ++i) term[i] = n_dot_l[i] * visibility[i];
    return term;
}

std::vector<uint8_t> LightImage::diffuse_rgba8() const {
    const std::vector<float> term = diffuse();
    std::vector<uint8_t> bytes(term.size() * 4, 255);
    for (size_t i = 0; i < term.size(); ++i)
        for (int c = 0; c < 3; ++c) bytes[i * 4 + size_t(c)] = detail::to_unorm8(term[i]);
    return bytes;
}

LightImage trace_light(const Scene& receivers, const Scene& occluders, const View& view, const Light& light) {
    check_light(light);  // also when no pixel hits, so a bad light never passes silently
    LightImage image;
    image.width = view.width;
    image.height = view.height;
    const size_t pixels = size_t(view.width) * view.height;
    image.visibility.assign(pixels, 0.0f);
    image.n_dot_l.assign(pixels, 0.0f);
    image.position.assign(pixels, glm::vec3(0.0f));
    image.mask.assign(pixels, 0);
    detail::for_each_primary_hit(receivers, view, [&](size_t pixel, const Hit& hit, const detail::Ray& /*primary*/) {
        // The shading normal already faces the eye, as the lit draw's gl_FrontFacing flip makes it.
        const glm::vec3 to_light = light.position - hit.position;
        const float length = glm::length(to_light);
        image.n_dot_l[pixel] = length > 0.0f ? std::max(glm::dot(hit.shading_normal, to_light / length), 0.0f) : 0.0f;
        image.visibility[pixel] = light_visibility(occluders, hit.position, hit.geometric_normal, light);
        image.position[pixel] = hit.position;
        image.mask[pixel] = 1;
    });
    return image;
}

}  // namespace lc_ref
