// Base textures: the GL upload of the CPU copy.
#include "resources/texture.h"

#include "gl/gl_texture.h"

namespace lc::detail {

bool Texture::upload(const GlApi& gl) {
    texture = create_gl_texture(gl, GL_TEXTURE_2D, mipmapped ? Mips::kGenerateMips : Mips::kNone,
                                clamp ? GL_CLAMP_TO_EDGE : GL_REPEAT, [&] {
                                    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(width), GLsizei(height), 0,
                                                  GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
                                });
    label_gl_object(gl, GL_TEXTURE, texture, "texture", label.c_str());
    return texture != 0;
}

void Texture::destroy_gl(const GlApi& gl) {
    if (texture) gl.DeleteTextures(1, &texture);
    forget_gl();
}

}  // namespace lc::detail
