// The objects behind mesh and cubemap handles. Each keeps the CPU copy it
// was created from, so it can be rebuilt after a context loss.
#pragma once

#include <cstdint>
#include <memory>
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
    // A sphere around every vertex, object space (shadow-map frustums are fitted to it).
    glm::vec3 bound_centre{0.0f};
    float bound_radius = 0.0f;

    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;

    void compute_bounds();  // from positions
    // Binds the vertex array and draws every triangle (the caller saves the VAO binding).
    void draw(const GlApi& gl) const;
    // Creates the GL objects from the CPU copy. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { vertex_array = vertex_buffer = index_buffer = 0; }
};

struct Cubemap {
    std::string label;
    uint32_t size = 0;  // level 0 face size
    uint32_t mip_levels = 1;
    lc_pixel_format format = LC_FORMAT_RGBA8;
    // faces[f][level]: every level, tightly packed texels or ASTC blocks.
    // Empty when imported.
    std::vector<std::vector<uint8_t>> faces[6];
    bool imported = false;  // the host's texture: never uploaded or deleted here

    GLuint texture = 0;

    // Uploads every level of every face. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
};

// Fills levels 1.. of an uncompressed cubemap's CPU copy from level 0 by
// 2x2 box filtering per face (faces[f] then holds the full chain). Done on
// the CPU rather than by glGenerateMipmap so the chain is the same on every
// driver, is kept for context loss and can be saved.
void generate_box_mips(Cubemap* cubemap);

// Replaces levels 1.. of an uncompressed cubemap's CPU copy by the
// LC_MIPS_FILTERED chain (cubemap_filter.cpp), reporting progress.
void generate_filtered_mips(Cubemap* cubemap, lc_progress_fn progress, void* progress_user);

// Registers a cubemap whose CPU copy is complete (size, format, mip_levels,
// faces of the right byte sizes): checks that the GL context can sample the
// format, uploads it and hands out a handle. `call` names the public entry
// point for log lines.
lc_result add_cubemap(lc_context* ctx, std::unique_ptr<Cubemap> cubemap, const char* call, lc_cubemap* out);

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
// `upload()` to fill its levels, linear filtering, `wrap` on every axis, and
// with `mips`: kGenerateMips builds the chain by glGenerateMipmap,
// kUploadedMips means upload() filled every level. Returns 0 (nothing left
// behind) on GL_OUT_OF_MEMORY. The caller saves the texture and pixel-store
// state groups.
enum class Mips { kNone, kGenerateMips, kUploadedMips };
template <typename Upload>
GLuint create_gl_texture(const GlApi& gl, GLenum target, Mips mips, GLenum wrap, Upload&& upload) {
    drain_out_of_memory(gl);  // start from a clean error state
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(target, texture);
    set_module_pixel_store(gl);
    upload();
    gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, mips == Mips::kNone ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GLint(wrap));
    gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GLint(wrap));
    gl.TexParameteri(target, GL_TEXTURE_WRAP_R, GLint(wrap));
    if (mips == Mips::kGenerateMips) gl.GenerateMipmap(target);
    if (drain_out_of_memory(gl)) {
        gl.DeleteTextures(1, &texture);
        return 0;
    }
    return texture;
}

}  // namespace lc::detail

namespace lc::detail {

// A point light and, with shadow_map_size, its shadow map: a depth texture
// with hardware comparison and the framebuffer that renders into it. After
// a context loss the map is remade empty; the host renders it every frame.
struct Light {
    std::string label;
    glm::dvec3 position{0.0};  // double, like probes, for far-from-origin worlds
    glm::vec3 radiance{1.0f};  // colour * intensity
    uint32_t shadow_probe = 0; // handle id; 0 = no cubemap shadows
    float softness = 0.0f;
    float radius = 0.0f;       // > 0: the area-light rule instead of softness
    uint32_t shadow_map_size = 0, shadow_map_taps = 4;
    float shadow_map_bias = 4.0f, shadow_map_slope_bias = 2.0f;

    GLuint depth_texture = 0, framebuffer = 0;
    bool shadow_map_filled = false;         // casters were rendered into it since it was made
    glm::dmat4 world_to_light_clip{1.0};    // the frustum of the last render
    bool warned_no_frustum = false;         // the light-inside-the-casters warning is logged once

    // Makes the (empty) shadow map, if the light has one. False on GL_OUT_OF_MEMORY
    // or an incomplete framebuffer (nothing left behind).
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() {
        depth_texture = framebuffer = 0;
        shadow_map_filled = false;
    }
};

}  // namespace lc::detail
