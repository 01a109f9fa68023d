// The same glTF scene in the Embree ground truth (tools/reference): every
// instance's triangles in world space (a mirroring instance's winding turned
// over, so counter-clockwise stays the front in world space too), with its
// material's base colour and texture.
#pragma once

#include <memory>
#include <vector>

#include "reference/reference.h"
#include "scene.h"

namespace lc_gltf {

// The whole scene: what the probe captures and primary rays see
// (lc_ref::trace_primary, trace_light).
std::unique_ptr<lc_ref::Scene> reference_environment(const Scene& scene);

// The instances whose material does not reflect: the environment to trace
// the mirrors' reflections in (lc_ref::trace's `environment`). The truth
// starts a reflected ray on the mirror itself with no offset, so a mirror in
// that scene would meet itself at t = 0; a planar mirror never sees itself
// anyway, and what a curved one would is left out (mirrors seeing each other
// too: the probe's single bounce shows them unlit, as their base colour).
std::unique_ptr<lc_ref::Scene> reference_surroundings(const Scene& scene);

// The instances whose material reflects (reflectivity > 0): the surfaces
// whose reflection is compared.
std::unique_ptr<lc_ref::Scene> reference_mirrors(const Scene& scene);

// The instances reference_mirrors() holds, in the order of its meshes: mesh k
// of that scene is instance mirror_instances(scene)[k].
std::vector<size_t> mirror_instances(const Scene& scene);

}  // namespace lc_gltf
