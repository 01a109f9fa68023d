// LC_SOLID_BACK_FACES: before a solid-glass draw, its object's back faces
// into a target the size of the host's viewport, so the draw's fragments can
// march their refracted rays to where they leave the object (in the spirit
// of Wyman 2005, "An approximate image-space approach for interactive
// refraction", with the exit found by a march instead of a distance guess).
#pragma once

#include <glm/glm.hpp>

#include "core/context.h"

namespace lc::detail {

// What the pass draws: the object of the draw (a registered mesh's vertex
// array and its draw, or the host's), in the draw's clip space.
struct BackFaceObject {
    glm::mat4 model_to_clip;
    glm::mat3 normal_matrix;                // object normals to the draw's probe orientation
    bool mirrored;                          // a model matrix of negative determinant: clockwise is front
    const Mesh* mesh;                       // or nullptr for the host's geometry
    const lc_host_geometry* host_geometry;  // the draw's (used without a mesh)
};

// Renders `object`'s back faces into ctx->back_faces (made or resized to the
// host's viewport first) and leaves its texture bound on `unit`. Puts the
// host's draw framebuffer and viewport back itself (the draw needs them,
// whatever the restore mode) and saves the clear values; the caller's guard
// holds the program, vertex array, raster state and textures.
// LC_ERROR_SHADER, LC_ERROR_OUT_OF_MEMORY or LC_ERROR_UNSUPPORTED (one line each).
lc_result render_back_faces(lc_context* ctx, const BackFaceObject& object, int unit);

}  // namespace lc::detail
