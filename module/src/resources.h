// The objects behind mesh and cubemap handles. Each keeps the CPU copy it
// was created from, so it can be rebuilt after a context loss.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl/gl_api.h"
#include "log.h"

namespace lc::detail {

// Vertex attribute locations, as surface.vert declares them.
enum VertexAttribute : GLuint { kAttribPosition = 0, kAttribNormal = 1, kAttribTexcoord = 2 };

struct Mesh {
    std::string label;
    std::vector<float> positions, normals, texcoords;  // texcoords may be empty
    std::vector<uint32_t> indices;                     // empty: non-indexed
    uint32_t vertex_count = 0;

    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;

    // Creates the GL objects from the CPU copy. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { vertex_array = vertex_buffer = index_buffer = 0; }
};

struct Cubemap {
    std::string label;
    uint32_t size = 0;
    GLenum internal_format = 0, type = 0;
    uint32_t bytes_per_pixel = 0;
    bool mipmapped = false;
    std::vector<uint8_t> faces[6];  // level 0, tightly packed

    GLuint texture = 0;

    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
};

// Drains glGetError; true when it reported GL_OUT_OF_MEMORY.
bool drain_out_of_memory(const GlApi& gl);

}  // namespace lc::detail
