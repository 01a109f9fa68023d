// Making GL textures and buffers without leaving anything half made.
#pragma once

#include "gl/gl_api.h"
#include "gl/gl_state.h"

namespace lc::detail {

// Drains glGetError after an upload; true when it reported GL_OUT_OF_MEMORY.
// The call took the host's pending errors before its GL work (its guard
// has lc_context::kGuardWatchesOutOfMemory), so what is drained here is the
// module's own and the host's are never taken for an out-of-memory.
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
