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
    std::vector<float> positions, normals, texcoords;  // texcoords may be empty
    std::vector<uint32_t> indices;                     // empty: non-indexed
    uint32_t vertex_count = 0;
    // A sphere around every vertex, object space (shadow-map frustums are fitted to it).
    glm::vec3 bound_centre{0.0f};
    float bound_radius = 0.0f;

    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;

    // Copies a valid desc's arrays (the API checked them) and bounds them.
    void assign(const lc_mesh_desc& desc);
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
