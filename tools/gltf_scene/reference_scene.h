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

// The whole scene: what the probe captures, primary rays see
// (lc_ref::trace_primary, trace_light) and reflections are traced in
// (lc_ref::trace's `environment`, with reflection_start_offset()). The
// mirrors are in it too, as their base colour, as the probe's unlit bake
// shows them to each other.
std::unique_ptr<lc_ref::Scene> reference_environment(const Scene& scene);

// The start_offset of a ray reflected in reference_environment(): 1e-4 of
// its extent, so a mirror, which that scene holds too, does not meet itself
// at t = 0.
float reflection_start_offset(const lc_ref::Scene& environment);

// The instances whose material reflects (reflectivity > 0): the surfaces
// whose reflection is compared.
std::unique_ptr<lc_ref::Scene> reference_mirrors(const Scene& scene);

// The instances reference_mirrors() holds, in the order of its meshes: mesh k
// of that scene is instance mirror_instances(scene)[k].
std::vector<size_t> mirror_instances(const Scene& scene);

}  // namespace lc_gltf
