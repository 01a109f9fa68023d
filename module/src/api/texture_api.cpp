// lc_texture_*: 2D RGBA8 base textures, checked, with a CPU copy.
#include "core/context.h"

using namespace lc::detail;

extern "C" LC_API lc_result lc_texture_create(lc_context* ctx, const lc_texture_desc* desc, lc_texture* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_texture_create", true)) return r;
    const char* label = desc->label ? desc->label : "texture";
    const lc_image& image = desc->image;
    if (!image.pixels || image.width == 0 || image.height == 0 || image.width > LC_MAX_IMAGE_SIZE ||
        image.height > LC_MAX_IMAGE_SIZE) {
        ctx->log.error("lc_texture_create(%s): image is %ux%u%s; need 1..%u on each side with pixels", label,
                       image.width, image.height, image.pixels ? "" : " without pixels", LC_MAX_IMAGE_SIZE);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (desc->mips != LC_MIPS_NONE && desc->mips != LC_MIPS_GENERATE) {
        ctx->log.error("lc_texture_create(%s): unknown mip mode %d", label, int(desc->mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (lc_result r = make_room(ctx, ctx->textures, "lc_texture_create", label, "textures")) return r;
    HostPtr<Texture> texture;
    if (lc_result r = new_object(ctx, "lc_texture_create", label, &texture)) return r;
    if (lc_result r = copy_label(ctx, "lc_texture_create", label, &texture->label)) return r;
    texture->width = image.width;
    texture->height = image.height;
    texture->mipmapped = desc->mips == LC_MIPS_GENERATE;
    texture->clamp = desc->clamp != 0;
    const uint8_t* pixels = static_cast<const uint8_t*>(image.pixels);
    if (!texture->pixels.assign(ctx->allocator, pixels, size_t(image.width) * image.height * 4))
        return out_of_memory(ctx, "lc_texture_create", label, "the pixels");
    {
        auto saved =
            ctx->guard("lc_texture_create", kStateTextures | kStatePixelStore, 1, lc_context::kGuardWatchesOutOfMemory);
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
