// lc_texture_*: 2D RGBA8 base textures, validated, with a CPU copy.
#include "context.h"

namespace lc::detail {

bool Texture::upload(const GlApi& gl) {
    texture = create_gl_texture(gl, GL_TEXTURE_2D, mipmapped ? Mips::kGenerateMips : Mips::kNone,
                                clamp ? GL_CLAMP_TO_EDGE : GL_REPEAT, [&] {
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(width), GLsizei(height), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      pixels.data());
    });
    return texture != 0;
}

void Texture::destroy_gl(const GlApi& gl) {
    if (texture) gl.DeleteTextures(1, &texture);
    forget_gl();
}

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_texture_create(lc_context* ctx, const lc_texture_desc* desc, lc_texture* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_texture_create", true)) return r;
    const char* label = desc->label ? desc->label : "texture";
    const lc_image& image = desc->image;
    if (!image.pixels || image.width == 0 || image.height == 0 || image.width > 16384 || image.height > 16384) {
        ctx->log.error("lc_texture_create(%s): image is %ux%u%s; need 1..16384 on each side with pixels", label,
                       image.width, image.height, image.pixels ? "" : " without pixels");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (desc->mips != LC_MIPS_NONE && desc->mips != LC_MIPS_GENERATE) {
        ctx->log.error("lc_texture_create(%s): unknown mip mode %d", label, int(desc->mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!pool_has_room(ctx, ctx->textures, "lc_texture_create", label, "textures")) return LC_ERROR_LIMIT_REACHED;
    auto texture = std::make_unique<Texture>();
    texture->label = label;
    texture->width = image.width;
    texture->height = image.height;
    texture->mipmapped = desc->mips == LC_MIPS_GENERATE;
    texture->clamp = desc->clamp != 0;
    const uint8_t* pixels = static_cast<const uint8_t*>(image.pixels);
    texture->pixels.assign(pixels, pixels + size_t(image.width) * image.height * 4);
    {
        auto saved = ctx->guard(kStateTextures | kStatePixelStore, 1);
        if (!texture->upload(ctx->gl)) {
            ctx->log.error("lc_texture_create(%s): GL out of memory", label);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors("lc_texture_create");
    out->id = ctx->textures.insert(std::move(texture));
    return LC_OK;
}

extern "C" LC_API lc_result lc_texture_destroy(lc_context* ctx, lc_texture texture) {
    return destroy_object(ctx, &lc_context::textures, texture.id, "lc_texture_destroy", "texture");
}
