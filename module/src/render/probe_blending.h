// Which probes a draw blends (LC_BLENDING_INFLUENCES), found on the CPU from
// the draw's world bounds and the registered influences, and the values of
// each probe's slot in the LcBlend block. GL-free, so the unit tests drive
// it directly.
#pragma once

#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "math/blend_weights.h"
#include "math/probe_space.h"
#include "resources/mesh.h"
#include "resources/probe.h"

namespace lc::detail {

// Whether the influence's volume reaches the sphere at all.
bool influence_touches(const Influence& influence, const WorldSphere& bounds);

// Whether the probe has full weight everywhere in the sphere (before
// priorities): inside the volume shrunk by its blend distances, or, for an
// interior probe, inside the volume (its leftover goes back to it).
bool influence_covers(const Influence& influence, const WorldSphere& bounds);
// The same for the convex hull of `count` points (a mesh's box corners):
// that region is convex, so holding every point is holding the hull.
bool influence_covers(const Influence& influence, const glm::dvec3* points, int count);

// The probes a draw blends, in blend order (priority, highest first; then
// the smaller volume; then the order offered). Fixed-size, so a draw
// allocates nothing to find them.
struct BlendSelection {
    const Probe* probes[LC_MAX_BLENDED_PROBES] = {};
    int count = 0;
    int dropped = 0;  // touched, but past LC_MAX_BLENDED_PROBES in blend order
    // Exactly one probe, with full weight wherever the draw is: the draw
    // reads it alone, as an environment probe, and compiles no blending.
    bool single = false;

    bool holds(const Probe* p) const { return std::find(probes, probes + count, p) != probes + count; }
};

// Whether a probe takes part in a draw of these bounds: it has an influence
// and, where there are bounds (not for host geometry), they touch it.
bool reaches_draw(const Probe& probe, const WorldSphere* bounds);

// Candidates are offered one by one (every probe with an influence, or the
// draw's explicit list); `bounds` is null for host geometry (no bounds:
// every candidate is taken). A candidate whose influence the bounds do not
// touch is passed over.
void offer_blend_probe(const Probe* candidate, const WorldSphere* bounds, BlendSelection* selection);
// After the last offer: whether the one probe covers the draw. `corners`
// (8, or null): the mesh's world box corners, a second, tighter way to find
// that (a floor's sphere pokes through the floor).
void finish_blend_selection(const WorldSphere* bounds, const glm::dvec3* corners, BlendSelection* selection);

// Both, over a list (the tests' way in).
BlendSelection select_blend_probes(const std::vector<const Probe*>& candidates, const WorldSphere* bounds,
                                   const glm::dvec3* corners = nullptr);

// The blend space of a draw (world minus `origin`, divided by `scale`),
// chosen from its probes so that every value the fragment sees is of order 1.
struct BlendSpace {
    glm::dvec3 origin{0.0};
    double scale = 1.0;
    glm::dvec3 to_blend(glm::dvec3 world) const { return (world - origin) / scale; }
};
// (An array and its length: the draw keeps its probes in one, and builds no vector per draw.)
BlendSpace blend_space(const Probe* const* probes, int count);

// A probe's influence in `space`'s terms, as its slot in LcBlend holds it.
InfluenceFrame influence_frame(const Influence& influence, const BlendSpace& space);

}  // namespace lc::detail
