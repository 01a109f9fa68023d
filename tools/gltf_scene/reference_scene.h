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

// The whole scene: the environment the probe captures and reflections see.
std::unique_ptr<lc_ref::Scene> reference_environment(const Scene& scene);

// The instances whose material reflects (reflectivity > 0): the surfaces
// whose reflection is compared.
std::unique_ptr<lc_ref::Scene> reference_mirrors(const Scene& scene);

}  // namespace lc_gltf
