// Cubemaps: the GL upload of the CPU image.
#include "resources/cubemap.h"

#include "gl/gl_formats.h"
#include "gl/gl_texture.h"
#include "image/pixel_format.h"

namespace lc::detail {

bool Cubemap::upload(const GlApi& gl) {
    const bool compressed = pixel_format(format)->block != 0;
    const GlFormat& f = gl_format(format);
    texture = create_gl_texture(gl, GL_TEXTURE_CUBE_MAP, mip_levels > 1 ? Mips::kUploadedMips : Mips::kNone,
                                GL_CLAMP_TO_EDGE, [&] {
                                    for (uint32_t level = 0; level < mip_levels; ++level) {
                                        const GLsizei s = GLsizei(level_size(size, level));
                                        for (int face = 0; face < 6; ++face) {
                                            const GLenum target = GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face);
                                            const HostBuffer& data = faces[face][level];
                                            if (compressed)
                                                gl.CompressedTexImage2D(target, GLint(level), f.internal_format, s, s,
                                                                        0, GLsizei(data.size()), data.data());
                                            else
                                                gl.TexImage2D(target, GLint(level), GLint(f.internal_format), s, s, 0,
                                                              f.format, f.type, data.data());
                                        }
                                    }
                                    // A chain shorter than full is still complete up to its last level.
                                    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(mip_levels - 1));
                                });
    label_gl_object(gl, GL_TEXTURE, texture, "cubemap", label.c_str());
    return texture != 0;
}

uint64_t Cubemap::gpu_bytes() const {
    if (!texture || imported) return 0;
    uint64_t total = 0;
    for (uint32_t level = 0; level < mip_levels; ++level)
        total += 6 * uint64_t(level_bytes(*pixel_format(format), size, level));
    return update.back ? 2 * total : total;  // an update's second texture
}

void Cubemap::destroy_gl(const GlApi& gl) {
    if (texture && !imported) gl.DeleteTextures(1, &texture);
    if (update.back) gl.DeleteTextures(1, &update.back);
    if (update.framebuffer) gl.DeleteFramebuffers(1, &update.framebuffer);
    if (update.depth) gl.DeleteRenderbuffers(1, &update.depth);
    forget_gl();
}

}  // namespace lc::detail
