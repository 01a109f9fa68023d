// The object behind an lc_mesh: the CPU copy it was created from (kept to
// rebuild it after a context loss) and its vertex array.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_api.h"

namespace lc::detail {

// Vertex attribute locations, as surface.vert declares them.
enum VertexAttribute : GLuint { kAttribPosition = 0, kAttribNormal = 1, kAttribTexcoord = 2 };

struct Mesh {
    std::string label;
    // Positions relative to `centre`, so they are small however far from
    // the origin the host's vertices are.
    std::vector<float> positions, normals, texcoords;  // texcoords may be empty
    std::vector<uint32_t> indices;                     // empty: non-indexed
    uint32_t vertex_count = 0;
    // The centre of the host's vertices' bounding box, object space, in
    // double: added back by model_matrix(), never rounded to float.
    glm::dvec3 centre{0.0};
    // A sphere around every (re-centred) vertex (shadow-map frustums are fitted to it).
    glm::vec3 bound_centre{0.0f};
    float bound_radius = 0.0f;

    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;

    // Copies a valid desc's arrays (the API checked them), re-centres the
    // positions on their bounding box's centre, and bounds them.
    void assign(const lc_mesh_desc& desc);
    // The matrix from the stored (re-centred) positions to world: the host's
    // model matrix (all zero = identity) with the centre folded back in, in
    // double, so world-space offsets cancel before anything is rounded.
    // Every draw of the mesh uses it.
    glm::dmat4 model_matrix(const float host_model[16]) const;
    // Binds the vertex array and draws every triangle (the caller saves the VAO binding).
    void draw(const GlApi& gl) const;
    // Creates the GL objects from the CPU copy. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { vertex_array = vertex_buffer = index_buffer = 0; }

private:
    void compute_bounds();  // from positions
};

}  // namespace lc::detail
