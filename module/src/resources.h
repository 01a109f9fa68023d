// The objects behind mesh and cubemap handles. Each keeps the CPU copy it
// was created from, so it can be rebuilt after a context loss.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_api.h"
#include "gl/gl_state.h"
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
    uint32_t mip_levels = 1;
    GLenum internal_format = 0, type = 0;
    uint32_t bytes_per_pixel = 0;
    std::vector<uint8_t> faces[6];  // level 0, tightly packed; empty when imported
    bool imported = false;          // the host's texture: never uploaded or deleted here

    GLuint texture = 0;

    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
};

struct Texture {
    std::string label;
    uint32_t width = 0, height = 0;
    bool mipmapped = false, clamp = false;
    std::vector<uint8_t> pixels;  // RGBA8, tightly packed

    GLuint texture = 0;

    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
};

// A probe holds no GL object: its cubemap does. Positions are kept in
// double so probe-space transforms stay exact far from the origin.
struct Probe {
    std::string label;
    uint32_t cubemap = 0;  // handle id
    lc_proxy proxy = LC_PROXY_INFINITE;
    glm::dvec3 position{0.0}, box_min{0.0}, box_max{0.0};

    void destroy_gl(const GlApi&) {}  // nothing of its own in GL
};

// The full mip chain length of a square image: floor(log2(size)) + 1.
uint32_t full_mip_levels(uint32_t size);

// Drains glGetError; true when it reported GL_OUT_OF_MEMORY.
bool drain_out_of_memory(const GlApi& gl);

// Makes a texture of `target` on unit 0: tightly packed pixel store,
// `upload_level0()` to fill level 0, linear filtering, `wrap` on every axis,
// and a glGenerateMipmap chain when `mipmapped`. Returns 0 (nothing left
// behind) on GL_OUT_OF_MEMORY. The caller saves the texture and pixel-store
// state groups.
template <typename UploadLevel0>
GLuint create_gl_texture(const GlApi& gl, GLenum target, bool mipmapped, GLenum wrap, UploadLevel0&& upload_level0) {
    drain_out_of_memory(gl);  // start from a clean error state
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(target, texture);
    set_module_pixel_store(gl);
    upload_level0();
    gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GLint(wrap));
    gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GLint(wrap));
    gl.TexParameteri(target, GL_TEXTURE_WRAP_R, GLint(wrap));
    if (mipmapped) gl.GenerateMipmap(target);
    if (drain_out_of_memory(gl)) {
        gl.DeleteTextures(1, &texture);
        return 0;
    }
    return texture;
}

}  // namespace lc::detail
