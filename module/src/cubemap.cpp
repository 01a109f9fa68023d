// lc_cubemap_*: validation, CPU copy, GL upload.
#include <cstring>

#include "context.h"

namespace lc::detail {

namespace {

constexpr uint32_t kMaxCubemapSize = 16384;
const char* const kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

struct FormatInfo {
    GLenum internal_format, type;
    uint32_t bytes_per_pixel;
};

FormatInfo format_info(lc_pixel_format format) {
    return format == LC_FORMAT_RGBA16F ? FormatInfo{GL_RGBA16F, GL_HALF_FLOAT, 8}
                                       : FormatInfo{GL_RGBA8, GL_UNSIGNED_BYTE, 4};
}

// A half float with an all-ones exponent is inf or NaN.
bool has_non_finite_half(const uint8_t* bytes, size_t count) {
    for (size_t i = 0; i < count; ++i) {
        uint16_t h;
        std::memcpy(&h, bytes + 2 * i, 2);
        if ((h & 0x7C00) == 0x7C00) return true;
    }
    return false;
}

lc_result validate(const Logger& log, const lc_cubemap_desc& d, const char* label) {
    if (unsigned(d.format) >= LC_FORMAT_COUNT) {
        log.error("lc_cubemap_create(%s): unknown format %d", label, int(d.format));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.mips != LC_MIPS_NONE && d.mips != LC_MIPS_GENERATE) {
        log.error("lc_cubemap_create(%s): unknown mip mode %d", label, int(d.mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const uint32_t size = d.faces[0].width;
    for (int f = 0; f < 6; ++f) {
        const lc_image& face = d.faces[f];
        if (!face.pixels) {
            log.error("lc_cubemap_create(%s): face %d (%s) has no pixels; a cubemap needs all six faces", label, f,
                      kFaceNames[f]);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width == 0 || face.height == 0) {
            log.error("lc_cubemap_create(%s): face %d (%s) is %ux%u", label, f, kFaceNames[f], face.width, face.height);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width != face.height) {
            log.error("lc_cubemap_create(%s): face %d (%s) is %ux%u, not square", label, f, kFaceNames[f], face.width,
                      face.height);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width != size) {
            log.error("lc_cubemap_create(%s): face %d (%s) is %ux%u but face 0 (+X) is %ux%u", label, f,
                      kFaceNames[f], face.width, face.height, size, size);
            return LC_ERROR_INVALID_ARGUMENT;
        }
    }
    if (size > kMaxCubemapSize) {
        log.error("lc_cubemap_create(%s): faces are %ux%u, over the %u limit", label, size, size, kMaxCubemapSize);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.format == LC_FORMAT_RGBA16F) {
        for (int f = 0; f < 6; ++f) {
            if (has_non_finite_half(static_cast<const uint8_t*>(d.faces[f].pixels), size_t(size) * size * 4)) {
                log.error("lc_cubemap_create(%s): face %d (%s) holds a NaN or infinite half float", label, f,
                          kFaceNames[f]);
                return LC_ERROR_INVALID_ARGUMENT;
            }
        }
    }
    return LC_OK;
}

}  // namespace

uint32_t full_mip_levels(uint32_t size) {
    uint32_t levels = 1;
    while (size > 1) {
        size >>= 1;
        ++levels;
    }
    return levels;
}

bool Cubemap::upload(const GlApi& gl) {
    texture = create_gl_texture(gl, GL_TEXTURE_CUBE_MAP, mip_levels > 1, GL_CLAMP_TO_EDGE, [&] {
        for (int f = 0; f < 6; ++f)
            gl.TexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GLint(internal_format), GLsizei(size),
                          GLsizei(size), 0, GL_RGBA, type, faces[f].data());
    });
    return texture != 0;
}

void Cubemap::destroy_gl(const GlApi& gl) {
    if (texture && !imported) gl.DeleteTextures(1, &texture);
    forget_gl();
}

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_cubemap_create(lc_context* ctx, const lc_cubemap_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_create", true)) return r;
    const char* label = desc->label ? desc->label : "cubemap";
    if (lc_result r = validate(ctx->log, *desc, label)) return r;
    if (!pool_has_room(ctx, ctx->cubemaps, "lc_cubemap_create", label, "cubemaps")) return LC_ERROR_LIMIT_REACHED;

    const FormatInfo info = format_info(desc->format);
    auto cubemap = std::make_unique<Cubemap>();
    cubemap->label = label;
    cubemap->size = desc->faces[0].width;
    cubemap->internal_format = info.internal_format;
    cubemap->type = info.type;
    cubemap->bytes_per_pixel = info.bytes_per_pixel;
    cubemap->mip_levels = desc->mips == LC_MIPS_GENERATE ? full_mip_levels(cubemap->size) : 1;
    const size_t face_bytes = size_t(cubemap->size) * cubemap->size * info.bytes_per_pixel;
    for (int f = 0; f < 6; ++f) {
        const uint8_t* pixels = static_cast<const uint8_t*>(desc->faces[f].pixels);
        cubemap->faces[f].assign(pixels, pixels + face_bytes);
    }

    {
        auto saved = ctx->guard(kStateTextures | kStatePixelStore, 1);
        if (!cubemap->upload(ctx->gl)) {
            ctx->log.error("lc_cubemap_create(%s): GL out of memory for %u^2 faces", label, cubemap->size);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors("lc_cubemap_create");
    out->id = ctx->cubemaps.insert(std::move(cubemap));
    return LC_OK;
}

extern "C" LC_API lc_result lc_cubemap_destroy(lc_context* ctx, lc_cubemap cubemap) {
    return destroy_object(ctx, &lc_context::cubemaps, cubemap.id, "lc_cubemap_destroy", "cubemap");
}

extern "C" LC_API lc_result lc_cubemap_gl_texture(lc_context* ctx, lc_cubemap cubemap, uint32_t* out) {
    if (lc_result r = require_context(ctx, "lc_cubemap_gl_texture")) return r;
    if (!out) {
        ctx->log.error("lc_cubemap_gl_texture: out is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Cubemap* c = lookup(ctx, ctx->cubemaps, cubemap.id, "lc_cubemap_gl_texture", "cubemap");
    if (!c) return LC_ERROR_INVALID_HANDLE;
    *out = c->texture;
    return LC_OK;
}

extern "C" LC_API lc_result lc_cubemap_import(lc_context* ctx, const lc_cubemap_import_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_import", false)) return r;
    const char* label = desc->label ? desc->label : "imported cubemap";
    const uint32_t levels = desc->mip_levels ? desc->mip_levels : 1;
    if (desc->gl_texture == 0 || desc->size == 0 || desc->size > kMaxCubemapSize ||
        levels > full_mip_levels(desc->size)) {
        ctx->log.error("lc_cubemap_import(%s): texture %u of size %u with %u levels is not a valid cubemap", label,
                       desc->gl_texture, desc->size, levels);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!pool_has_room(ctx, ctx->cubemaps, "lc_cubemap_import", label, "cubemaps")) return LC_ERROR_LIMIT_REACHED;
    auto cubemap = std::make_unique<Cubemap>();
    cubemap->label = label;
    cubemap->size = desc->size;
    cubemap->mip_levels = levels;
    cubemap->imported = true;
    cubemap->texture = desc->gl_texture;
    out->id = ctx->cubemaps.insert(std::move(cubemap));
    return LC_OK;
}

extern "C" LC_API lc_result lc_cubemap_set_import(lc_context* ctx, lc_cubemap cubemap, uint32_t gl_texture) {
    if (lc_result r = require_context(ctx, "lc_cubemap_set_import")) return r;
    Cubemap* c = lookup(ctx, ctx->cubemaps, cubemap.id, "lc_cubemap_set_import", "cubemap");
    if (!c) return LC_ERROR_INVALID_HANDLE;
    if (!c->imported || gl_texture == 0) {
        ctx->log.error("lc_cubemap_set_import(%s): %s", c->label.c_str(),
                       c->imported ? "gl_texture is 0" : "the cubemap was not imported; its texture is the module's");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    c->texture = gl_texture;
    return LC_OK;
}
