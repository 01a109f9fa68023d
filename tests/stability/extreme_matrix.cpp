#include "stability/extreme_matrix.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "math/probe_space.h"

namespace lc_stability {

namespace {

const double kZero = 0.0;

struct Geometry {
    std::string name;
    double size, aspect, offset;
};

// Box sizes from 1 mm to 10 km, aspect ratios to 1:10000, and world offsets
// to 1e5, crossed where it matters (the thin boxes at every offset).
std::vector<Geometry> geometries() {
    std::vector<Geometry> g;
    for (double offset : {0.0, 1e3, 1e5}) {
        for (double size : {1e-3, 1.0, 1e4}) g.push_back({"size", size, 1.0, offset});
        for (double aspect : {10.0, 100.0, 1e3, 1e4}) g.push_back({"aspect", 4.0, aspect, offset});
    }
    return g;
}

// Directions: exactly axial with signed zeros, tiny and subnormal
// components, grazing, the diagonals and fixed-seed random ones.
std::vector<std::pair<std::string, glm::dvec3>> directions() {
    std::vector<std::pair<std::string, glm::dvec3>> d;
    const double z = kZero, tiny = std::numeric_limits<float>::min(), sub = std::numeric_limits<float>::denorm_min();
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            for (double other : {z, -z}) {
                glm::dvec3 v(other);
                v[axis] = sign;
                d.push_back({"axial, signed zeros", v});
            }
            glm::dvec3 small(tiny, -sub, tiny);
            small[axis] = sign;
            d.push_back({"tiny and subnormal components", small});
            glm::dvec3 grazing(1e-7, -1e-7, 1e-7);
            grazing[(axis + 1) % 3] = sign;
            grazing[axis] = sign * 1e-7;
            d.push_back({"grazing", glm::normalize(grazing)});
        }
    }
    for (int i = 0; i < 8; ++i)
        d.push_back({"diagonal", glm::normalize(glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1))});
    std::mt19937 random(20261213);
    std::normal_distribution<double> normal;
    for (int i = 0; i < 12; ++i)
        d.push_back({"random", glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)))});
    // Refracted rays for index ratios 0.5 to 2, reflected on total internal reflection.
    for (double eta : {0.5, 0.75, 1.0, 1.33, 1.5, 2.0}) {
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 1.0, -0.2));
        const glm::dvec3 incident = glm::normalize(glm::dvec3(1.0, -0.4, 0.5));
        const glm::dvec3 t = glm::refract(incident, n, eta);
        d.push_back({"refraction", glm::length(t) > 0.0 ? glm::normalize(t) : glm::reflect(incident, n)});
    }
    return d;
}

// Shaded points relative to the box [lo, hi] with capture point c.
std::vector<std::pair<std::string, glm::dvec3>> points(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 c) {
    const glm::dvec3 mid = 0.5 * (lo + hi), e = hi - lo;
    std::vector<std::pair<std::string, glm::dvec3>> p = {{"capture point", c}, {"centre", mid}};
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 on_max = mid, on_min = mid;
        on_max[axis] = hi[axis];
        on_min[axis] = lo[axis];
        p.push_back({"on a face", on_max});
        p.push_back({"on a face", on_min});
        glm::dvec3 inside = on_max, outside = on_max, far = on_max;
        inside[axis] -= 1e-7 * e[axis];
        outside[axis] += 1e-7 * e[axis];
        far[axis] += 10.0 * e[axis];
        p.push_back({"a hair inside", inside});
        p.push_back({"a hair outside", outside});
        p.push_back({"far outside", far});
        glm::dvec3 edge = hi;
        edge[axis] = mid[axis];
        p.push_back({"on an edge", edge});
    }
    p.push_back({"on a corner", hi});
    p.push_back({"on a corner", lo});
    return p;
}

// The rotations of the oriented-box matrix, as an lc_probe_desc holds them
// (x, y, z, w in float) and the module normalises them.
std::vector<std::pair<std::string, glm::dquat>> rotations() {
    const float h = 0.70710678f;  // sin 45 degrees = cos 45 degrees
    auto about = [](double angle, glm::dvec3 axis) {
        const glm::dvec3 a = glm::normalize(axis) * std::sin(0.5 * angle);
        const float q[4] = {float(a.x), float(a.y), float(a.z), float(std::cos(0.5 * angle))};
        return lc::detail::obb_orientation(q);
    };
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f}, y90[4] = {0.0f, h, 0.0f, h}, z180[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    return {{"0 degrees", lc::detail::obb_orientation(zero)},
            {"90 degrees", lc::detail::obb_orientation(y90)},
            {"180 degrees", lc::detail::obb_orientation(z180)},
            {"1e-7 rad", about(1e-7, glm::dvec3(1.0, 1.0, 0.0))},
            {"45 degrees", about(0.25 * 3.14159265358979323846, glm::dvec3(0.0, 1.0, 0.0))},
            {"arbitrary", about(2.0, glm::dvec3(1.0, 2.0, 3.0))}};
}

// A box of `size` along x, y and z / aspect, off the origin by `offset`,
// with its capture point off-centre on every axis.
void box_of(const Geometry& g, glm::dvec3* lo, glm::dvec3* hi, glm::dvec3* capture) {
    const glm::dvec3 extent(g.size, g.size / std::sqrt(g.aspect), g.size / g.aspect);
    *lo = glm::dvec3(g.offset) - 0.5 * extent;
    *hi = *lo + extent;
    *capture = *lo + glm::dvec3(0.3, 0.45, 0.6) * extent;
}

// Two unit vectors orthogonal to the unit vector u, and to each other.
void tangents_of(glm::dvec3 u, glm::dvec3* t1, glm::dvec3* t2) {
    const glm::dvec3 other = std::abs(u.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    *t1 = glm::normalize(glm::cross(u, other));
    *t2 = glm::cross(u, *t1);
}

}  // namespace

std::vector<Case> sphere_matrix() {
    std::vector<Case> cases;
    // Where on the sphere the surface points lie: the axes (one component
    // exactly 1, signed zeros elsewhere), a diagonal and a random one.
    std::vector<glm::dvec3> on_sphere;
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) {
            glm::dvec3 u(-kZero);
            u[axis] = sign;
            on_sphere.push_back(u);
        }
    on_sphere.push_back(glm::normalize(glm::dvec3(1.0, -1.0, 1.0)));
    on_sphere.push_back(glm::normalize(glm::dvec3(-0.37, 0.81, 0.23)));
    for (double offset : {0.0, 1e3, 1e5}) {
        for (double radius : {1e-3, 1.0, 1e4}) {
            const glm::dvec3 center(offset);
            const std::pair<std::string, glm::dvec3> captures[] = {
                {"capture at the centre", center},
                {"capture off-centre", center + radius * glm::dvec3(0.3, -0.45, 0.6)},
                {"capture halfway out", center + radius * glm::dvec3(0.0, 0.0, -0.5)}};
            // Shaded points, each with the rays particular to it (tangent, straight out and in).
            struct Point {
                std::string kind;
                glm::dvec3 position;
                std::vector<glm::dvec3> own_rays;
            };
            std::vector<Point> points = {{"from the centre", center, {}}};
            for (const glm::dvec3& u : on_sphere) {
                glm::dvec3 t1, t2;
                tangents_of(u, &t1, &t2);
                const std::vector<glm::dvec3> rays = {t1, -t1, t2, glm::normalize(t1 + t2), u, -u};
                points.push_back({"on the surface", center + radius * u, rays});
                for (double inside : {1e-4, 1e-5, 1e-6, 1e-7})
                    points.push_back({"near the surface", center + radius * (1.0 - inside) * u, rays});
                points.push_back({"from outside", center + radius * (1.0 + 1e-7) * u, rays});
                points.push_back({"from outside", center + 10.0 * radius * u, rays});
            }
            for (const auto& [capture_name, capture] : captures) {
                std::vector<Point> all = points;
                all.push_back({"capture point", capture, {}});
                for (const Point& point : all) {
                    auto add = [&](const std::string& direction_name, glm::dvec3 direction) {
                        Case c;
                        c.group = capture_name + " / " + point.kind + " / " + direction_name;
                        c.capture = capture;
                        c.point = point.position;
                        c.direction = direction;
                        c.offset = offset;
                        c.sphere_center = center;
                        c.sphere_radius = radius;
                        c.point_kind = point.kind;
                        cases.push_back(c);
                    };
                    for (const auto& [direction_name, direction] : directions()) add(direction_name, direction);
                    for (size_t i = 0; i < point.own_rays.size(); ++i)
                        add(i < 4 ? "tangent" : i == 4 ? "straight out" : "straight in", point.own_rays[i]);
                }
            }
        }
    }
    return cases;
}

lc::detail::ProbeSpace sphere_space(const Case& c, double inside_margin) {
    return lc::detail::sphere_probe_space(c.capture, c.sphere_center, c.sphere_radius, inside_margin);
}

glm::dvec3 exact_sphere_direction(const Case& c, double inside_margin) {
    const lc::detail::ProbeSpace s = sphere_space(c, inside_margin);
    const glm::dvec3 p = lc::detail::clamp_into_sphere(s.to_probe(c.point), s.sphere_center, s.sphere_clamp_radius);
    // The textbook root in long double, independent of the module's forms:
    // its cancellation costs digits that long double has to spare.
    using L = long double;
    const L q[3] = {L(p.x) - L(s.sphere_center.x), L(p.y) - L(s.sphere_center.y), L(p.z) - L(s.sphere_center.z)};
    const L d[3] = {L(c.direction.x), L(c.direction.y), L(c.direction.z)};
    const L a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const L b = d[0] * q[0] + d[1] * q[1] + d[2] * q[2];
    const L qq = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
    const L t = (-b + std::sqrt(std::max(b * b - a * (qq - 1.0L), 0.0L))) / a;
    return glm::dvec3(double(L(p.x) + t * d[0]), double(L(p.y) + t * d[1]), double(L(p.z) + t * d[2]));
}

std::vector<Case> obb_matrix() {
    std::vector<Case> cases;
    const std::vector<Geometry> boxes = {{"size", 1e-3, 1.0, 0.0},   {"size", 1.0, 1.0, 0.0}, {"size", 1e4, 1.0, 0.0},
                                         {"size", 1e-3, 1.0, 1e5},   {"size", 1.0, 1.0, 1e5}, {"size", 1e4, 1.0, 1e5},
                                         {"aspect", 4.0, 100.0, 1e3}};
    for (const auto& [rotation_name, q] : rotations()) {
        const glm::dmat3 r = glm::mat3_cast(q);
        for (const Geometry& g : boxes) {
            glm::dvec3 lo, hi, capture;
            box_of(g, &lo, &hi, &capture);
            for (const auto& [point_name, point] : points(lo, hi, capture)) {
                for (const auto& [direction_name, direction] : directions()) {
                    Case c;
                    c.group = rotation_name + " / " + point_name + " / " + direction_name;
                    c.box_min = lo;
                    c.box_max = hi;
                    c.capture = capture;
                    c.point = capture + r * (point - capture);  // the point turned with the box
                    c.direction = r * direction;
                    c.aspect = g.aspect;
                    c.offset = g.offset;
                    c.orientation = q;
                    c.rotation = rotation_name;
                    cases.push_back(c);
                }
            }
        }
    }
    return cases;
}

lc::detail::ProbeSpace obb_space(const Case& c, double inside_margin) {
    return lc::detail::obb_probe_space(c.capture, c.box_min, c.box_max, c.orientation, inside_margin);
}

glm::dvec3 exact_obb_direction(const Case& c, double inside_margin) {
    const lc::detail::ProbeSpace s = obb_space(c, inside_margin);
    const glm::dvec3 p = glm::clamp(s.to_probe(c.point), s.clamp_min, s.clamp_max);
    return s.probe_to_world * exact_exit(s, p, s.to_probe_direction(c.direction));
}

std::vector<Case> extreme_matrix() {
    std::vector<Case> cases;
    for (const Geometry& g : geometries()) {
        glm::dvec3 lo, hi, capture;
        box_of(g, &lo, &hi, &capture);
        for (const auto& [point_name, point] : points(lo, hi, capture)) {
            for (const auto& [direction_name, direction] : directions()) {
                Case c;
                c.group = point_name + " / " + direction_name;
                c.box_min = lo;
                c.box_max = hi;
                c.capture = capture;
                c.point = point;
                c.direction = direction;
                c.aspect = g.aspect;
                c.offset = g.offset;
                cases.push_back(c);
            }
        }
    }
    return cases;
}

glm::dvec3 exact_direction(const Case& c, double inside_margin) {
    // Probe space, exactly as the module builds it, with the same clamp a
    // hair inside; then the slab exit with nothing but double rounding.
    const lc::detail::ProbeSpace s = lc::detail::box_probe_space(c.capture, c.box_min, c.box_max, inside_margin);
    return exact_exit(s, exact_shaded_point(c, inside_margin), c.direction);  // one scale: directions are kept
}

glm::dvec3 exact_exit(const lc::detail::ProbeSpace& s, glm::dvec3 p, glm::dvec3 d) {
    double t = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] == 0.0) continue;  // parallel to that pair of faces: never leaves through them
        const double plane = d[axis] > 0.0 ? s.box_max[axis] : s.box_min[axis];
        t = std::min(t, (plane - p[axis]) / d[axis]);
    }
    return p + t * d;  // C -> exit, in probe units
}

glm::dvec3 exact_shaded_point(const Case& c, double inside_margin) {
    const lc::detail::ProbeSpace s = lc::detail::box_probe_space(c.capture, c.box_min, c.box_max, inside_margin);
    return glm::clamp(s.to_probe(c.point), s.clamp_min, s.clamp_max);
}

double angle_in_texels(glm::dvec3 a, glm::dvec3 b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (!std::isfinite(la) || !std::isfinite(lb) || la == 0.0 || lb == 0.0)
        return std::numeric_limits<double>::infinity();
    const double angle = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    const double texel = (3.14159265358979323846 / 2.0) / 256.0;
    return angle / texel;
}

}  // namespace lc_stability
