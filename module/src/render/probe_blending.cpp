#include "render/probe_blending.h"

#include <algorithm>

#include <glm/gtc/constants.hpp>

#include "render/proxy_shapes.h"

namespace lc::detail {
namespace {

// The box shrunk by its blend distances: where the weight is 1.
void full_weight_box(const Influence& in, glm::dvec3* lo, glm::dvec3* hi) {
    for (int axis = 0; axis < 3; ++axis) {
        (*lo)[axis] = in.box_min[axis] + in.blend_distance[2 * axis];
        (*hi)[axis] = in.box_max[axis] - in.blend_distance[2 * axis + 1];
    }
}

bool sphere_in_box(const WorldSphere& s, glm::dvec3 lo, glm::dvec3 hi) {
    return glm::all(glm::greaterThanEqual(s.centre - s.radius, lo)) &&
           glm::all(glm::lessThanEqual(s.centre + s.radius, hi));
}

double volume(const Influence& in) {
    if (in.shape == LC_INFLUENCE_SPHERE)
        return 4.0 / 3.0 * glm::pi<double>() * in.sphere_radius * in.sphere_radius * in.sphere_radius;
    const glm::dvec3 e = in.box_max - in.box_min;
    return e.x * e.y * e.z;
}

}  // namespace

bool influence_touches(const Influence& in, const WorldSphere& s) {
    if (in.shape == LC_INFLUENCE_SPHERE) return glm::length(s.centre - in.sphere_center) <= s.radius + in.sphere_radius;
    if (!in.is_box()) return false;
    // In the box's own frame the sphere is the same sphere about a turned centre.
    const glm::dvec3 centre = in.box_frame(s.centre);
    const glm::dvec3 nearest = glm::clamp(centre, in.box_min, in.box_max);
    return glm::length(centre - nearest) <= s.radius;
}

bool influence_covers(const Influence& in, const WorldSphere& s) {
    if (in.shape == LC_INFLUENCE_SPHERE) {
        const double full = in.interior ? in.sphere_radius : in.sphere_radius - in.blend_distance[0];
        return glm::length(s.centre - in.sphere_center) + s.radius <= full;
    }
    if (!in.is_box()) return false;
    const WorldSphere turned{in.box_frame(s.centre), s.radius};
    if (in.interior) return sphere_in_box(turned, in.box_min, in.box_max);
    glm::dvec3 lo, hi;
    full_weight_box(in, &lo, &hi);
    return sphere_in_box(turned, lo, hi);
}

bool influence_covers(const Influence& in, const glm::dvec3* points, int count) {
    for (int k = 0; k < count; ++k) {
        if (in.shape == LC_INFLUENCE_SPHERE) {
            const double full = in.interior ? in.sphere_radius : in.sphere_radius - in.blend_distance[0];
            if (glm::length(points[k] - in.sphere_center) > full) return false;
            continue;
        }
        if (!in.is_box()) return false;
        glm::dvec3 lo = in.box_min, hi = in.box_max;
        if (!in.interior) full_weight_box(in, &lo, &hi);
        const glm::dvec3 p = in.box_frame(points[k]);
        if (glm::any(glm::lessThan(p, lo)) || glm::any(glm::greaterThan(p, hi))) return false;
    }
    return true;
}

namespace {

// Blend order: higher priority first, then the smaller volume.
bool blends_before(const Probe* a, const Probe* b) {
    if (a->influence.priority != b->influence.priority) return a->influence.priority > b->influence.priority;
    return volume(a->influence) < volume(b->influence);
}

}  // namespace

bool reaches_draw(const Probe& p, const WorldSphere* bounds) {
    return p.influence.shape != LC_INFLUENCE_NONE && (!bounds || influence_touches(p.influence, *bounds));
}

void offer_blend_probe(const Probe* p, const WorldSphere* bounds, BlendSelection* s) {
    if (!reaches_draw(*p, bounds)) return;
    // Its place: after every probe it does not blend before (so ties keep the order offered).
    int at = s->count;
    while (at > 0 && blends_before(p, s->probes[at - 1])) --at;
    if (at == LC_MAX_BLENDED_PROBES) {
        ++s->dropped;
        return;
    }
    if (s->count == LC_MAX_BLENDED_PROBES) {
        ++s->dropped;  // the last one makes room
        --s->count;
    }
    std::copy_backward(s->probes + at, s->probes + s->count, s->probes + s->count + 1);
    s->probes[at] = p;
    ++s->count;
}

void finish_blend_selection(const WorldSphere* bounds, const glm::dvec3* corners, BlendSelection* s) {
    s->single = bounds && s->count == 1 &&
                (influence_covers(s->probes[0]->influence, *bounds) ||
                 (corners && influence_covers(s->probes[0]->influence, corners, 8)));
}

BlendSelection select_blend_probes(const std::vector<const Probe*>& candidates, const WorldSphere* bounds,
                                   const glm::dvec3* corners) {
    BlendSelection s;
    for (const Probe* p : candidates) offer_blend_probe(p, bounds, &s);
    finish_blend_selection(bounds, corners, &s);
    return s;
}

BlendSpace blend_space(const Probe* const* probes, int count) {
    // The first probe's capture point, and the largest probe-space unit of
    // any probe (a box's half-extent, a sphere's radius): probe and
    // influence points are then of order 1.
    BlendSpace s;
    if (count == 0) return s;
    s.origin = probes[0]->position;
    double largest = 0.0;
    for (int k = 0; k < count; ++k)
        largest = std::max(largest, proxy_shape(probes[k]->proxy).space(*probes[k]).largest_half_extent);
    s.scale = largest > 0.0 ? largest : 1.0;
    return s;
}

InfluenceFrame influence_frame(const Influence& in, const BlendSpace& space) {
    InfluenceFrame f;
    glm::dvec3 centre, half_extent;
    double unit;  // world units per influence unit
    // A hard face (blend distance 0) is pushed out by twice its ramp's
    // width (1 / kHardEdge of the influence; twice, so rounding cannot leave
    // the face on the ramp), so the weight is full up to and on the face
    // itself: a floor lying on the box's bottom face is inside.
    const double pad = 2.0 / kHardEdge;
    if (in.shape == LC_INFLUENCE_SPHERE) {
        f.sphere = true;
        centre = in.sphere_center;
        unit = in.sphere_radius * (in.blend_distance[0] > 0.0 ? 1.0 : 1.0 + pad);
        half_extent = glm::dvec3(1.0);
    } else {
        const double largest =
            0.5 * std::max({in.box_max.x - in.box_min.x, in.box_max.y - in.box_min.y, in.box_max.z - in.box_min.z});
        glm::dvec3 lo = in.box_min, hi = in.box_max;
        for (int axis = 0; axis < 3; ++axis) {
            if (in.blend_distance[2 * axis] == 0.0) lo[axis] -= pad * largest;
            if (in.blend_distance[2 * axis + 1] == 0.0) hi[axis] += pad * largest;
        }
        centre = 0.5 * (lo + hi);  // in the box's own frame
        const glm::dvec3 h = 0.5 * (hi - lo);
        unit = std::max(h.x, std::max(h.y, h.z));
        half_extent = h / unit;
    }
    // influence point = (box_frame(world) - centre) / unit, where box_frame(w)
    // = pivot + R (w - pivot) (w itself but for an oriented box) and world =
    // blend * scale + origin: R (blend * scale / unit) + (box_frame(origin) - centre) / unit.
    f.rotation = in.world_to_box();
    f.scale = space.scale / unit;
    f.offset = (in.box_frame(space.origin) - centre) / unit;
    f.half_extent = half_extent;
    auto inverse = [&](double blend) { return blend > 0.0 ? std::min(unit / blend, kHardEdge) : kHardEdge; };
    for (int axis = 0; axis < 3; ++axis) {
        f.inv_blend_low[axis] = inverse(in.blend_distance[2 * axis]);
        f.inv_blend_high[axis] = inverse(in.blend_distance[2 * axis + 1]);
    }
    f.interior = in.interior;
    return f;
}

}  // namespace lc::detail
