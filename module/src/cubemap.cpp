// lc_cubemap_*: validation, CPU copy, GL upload.
#include <cstring>

#include <algorithm>

#include "context.h"
#include "math/half.h"
#include "pixel_format.h"

namespace lc::detail {

namespace {

constexpr uint32_t kMaxCubemapSize = 16384;
const char* const kFaceNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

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
    if (pixel_format(d.format)->block) {
        log.error("lc_cubemap_create(%s): %s cubemaps come from files (lc_cubemap_load_ktx), not raw faces", label,
                  pixel_format(d.format)->name);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.mips != LC_MIPS_NONE && d.mips != LC_MIPS_GENERATE && d.mips != LC_MIPS_FILTERED) {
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
    const PixelFormat& f = *pixel_format(format);
    texture = create_gl_texture(gl, GL_TEXTURE_CUBE_MAP, mip_levels > 1 ? Mips::kUploadedMips : Mips::kNone,
                                GL_CLAMP_TO_EDGE, [&] {
        for (uint32_t level = 0; level < mip_levels; ++level) {
            const GLsizei s = GLsizei(level_size(size, level));
            for (int face = 0; face < 6; ++face) {
                const GLenum target = GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face);
                const std::vector<uint8_t>& data = faces[face][level];
                if (f.block)
                    gl.CompressedTexImage2D(target, GLint(level), f.internal_format, s, s, 0, GLsizei(data.size()),
                                            data.data());
                else
                    gl.TexImage2D(target, GLint(level), GLint(f.internal_format), s, s, 0, f.format, f.type,
                                  data.data());
            }
        }
        // A chain shorter than full is still complete up to its last level.
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(mip_levels - 1));
    });
    return texture != 0;
}

void Cubemap::destroy_gl(const GlApi& gl) {
    if (texture && !imported) gl.DeleteTextures(1, &texture);
    forget_gl();
}

namespace {

// One 2x2 box step of one face: `src` is `size` wide, the result
// level_size(size, 1); odd sizes reuse their last row and column.
template <typename Texel, typename Average>
std::vector<uint8_t> halve(const std::vector<uint8_t>& src, uint32_t size, Average average) {
    const uint32_t half = level_size(size, 1);
    std::vector<uint8_t> dst(size_t(half) * half * sizeof(Texel));
    const Texel* in = reinterpret_cast<const Texel*>(src.data());
    Texel* out = reinterpret_cast<Texel*>(dst.data());
    for (uint32_t y = 0; y < half; ++y) {
        for (uint32_t x = 0; x < half; ++x) {
            const uint32_t x0 = std::min(2 * x, size - 1), x1 = std::min(2 * x + 1, size - 1);
            const uint32_t y0 = std::min(2 * y, size - 1), y1 = std::min(2 * y + 1, size - 1);
            out[y * half + x] = average(in[y0 * size + x0], in[y0 * size + x1], in[y1 * size + x0], in[y1 * size + x1]);
        }
    }
    return dst;
}

struct Rgba8 {
    uint8_t c[4];
};
struct Rgba16f {
    uint16_t c[4];
};

Rgba8 average_rgba8(Rgba8 a, Rgba8 b, Rgba8 c, Rgba8 d) {
    Rgba8 r;
    for (int i = 0; i < 4; ++i) r.c[i] = uint8_t((a.c[i] + b.c[i] + c.c[i] + d.c[i] + 2) / 4);
    return r;
}

Rgba16f average_rgba16f(Rgba16f a, Rgba16f b, Rgba16f c, Rgba16f d) {
    Rgba16f r;
    for (int i = 0; i < 4; ++i)
        r.c[i] = half_bits(0.25f * (half_to_float(a.c[i]) + half_to_float(b.c[i]) + half_to_float(c.c[i]) +
                                    half_to_float(d.c[i])));
    return r;
}

}  // namespace

void generate_box_mips(Cubemap* cubemap) {
    cubemap->mip_levels = full_mip_levels(cubemap->size);
    for (auto& face : cubemap->faces) {
        face.resize(1);
        for (uint32_t level = 1; level < cubemap->mip_levels; ++level) {
            const uint32_t size = level_size(cubemap->size, level - 1);
            face.push_back(cubemap->format == LC_FORMAT_RGBA16F ? halve<Rgba16f>(face.back(), size, average_rgba16f)
                                                                : halve<Rgba8>(face.back(), size, average_rgba8));
        }
    }
}

lc_result add_cubemap(lc_context* ctx, std::unique_ptr<Cubemap> cubemap, const char* call, lc_cubemap* out) {
    const char* label = cubemap->label.c_str();
    if (!pool_has_room(ctx, ctx->cubemaps, call, label, "cubemaps")) return LC_ERROR_LIMIT_REACHED;
    const PixelFormat& format = *pixel_format(cubemap->format);
    if (format.block && !has_gl_extension(ctx->gl, "GL_KHR_texture_compression_astc_ldr")) {
        ctx->log.error("%s(%s): this GL context cannot sample %s (GL_KHR_texture_compression_astc_ldr missing)", call,
                       label, format.name);
        return LC_ERROR_UNSUPPORTED;
    }
    {
        auto saved = ctx->guard(kStateTextures | kStatePixelStore, 1);
        if (!cubemap->upload(ctx->gl)) {
            ctx->log.error("%s(%s): GL out of memory for %u^2 faces", call, label, cubemap->size);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors(call);
    out->id = ctx->cubemaps.insert(std::move(cubemap));
    return LC_OK;
}

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_cubemap_create(lc_context* ctx, const lc_cubemap_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_create", true)) return r;
    const char* label = desc->label ? desc->label : "cubemap";
    if (lc_result r = validate(ctx->log, *desc, label)) return r;

    auto cubemap = std::make_unique<Cubemap>();
    cubemap->label = label;
    cubemap->size = desc->faces[0].width;
    cubemap->format = desc->format;
    const size_t face_bytes = level_bytes(*pixel_format(desc->format), cubemap->size, 0);
    for (int f = 0; f < 6; ++f) {
        const uint8_t* pixels = static_cast<const uint8_t*>(desc->faces[f].pixels);
        cubemap->faces[f] = {std::vector<uint8_t>(pixels, pixels + face_bytes)};
    }
    if (desc->mips == LC_MIPS_GENERATE) generate_box_mips(cubemap.get());
    if (desc->mips == LC_MIPS_FILTERED) generate_filtered_mips(cubemap.get(), nullptr, nullptr);
    return add_cubemap(ctx, std::move(cubemap), "lc_cubemap_create", out);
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
