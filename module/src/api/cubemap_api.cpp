// lc_cubemap_*: every call that makes, reads or writes a cubemap. Argument
// checks here; the CPU image, files and bake below (image/, io/, render/).
#include <cmath>
#include <cstring>

#include "api/register_cubemap.h"
#include "core/context.h"
#include "gl/gl_texture.h"
#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "io/cubemap_files.h"
#include "math/finite.h"
#include "math/half.h"
#include "render/bake.h"

namespace lc::detail {
namespace {

// A new cubemap of a create, load, import or bake call: its label and its
// pixels' allocator the host's.
lc_result new_cubemap(lc_context* ctx, const char* call, const char* label, HostPtr<Cubemap>* out) {
    if (lc_result r = new_object(ctx, call, label, out)) return r;
    (*out)->allocator = &ctx->allocator;
    return copy_label(ctx, call, label, &(*out)->label);
}

// The opening of a call on a live cubemap with a desc (lc_cubemap_resupply,
// lc_cubemap_update_begin): the context (current, when the call makes GL
// calls), the handle and a non-NULL desc; else null, *error set and its one
// line logged.
Cubemap* cubemap_with_desc(lc_context* ctx, lc_cubemap cubemap, const void* desc, const char* call, bool makes_gl_calls,
                           lc_result* error) {
    if ((*error = makes_gl_calls ? require_current(ctx, call) : require_context(ctx, call))) return nullptr;
    Cubemap* c = lookup(ctx, ctx->cubemaps, cubemap.id, call, "cubemap");
    if (!c) {
        *error = LC_ERROR_INVALID_HANDLE;
        return nullptr;
    }
    if (!desc) {
        ctx->log.error("%s(%s): desc is NULL", call, c->label.c_str());
        *error = LC_ERROR_INVALID_ARGUMENT;
        return nullptr;
    }
    return c;
}

// `call` names the entry point in the log line (create, or resupply).
lc_result validate_cubemap(const Logger& log, const lc_cubemap_desc& d, const char* label, const char* call) {
    if (unsigned(d.format) >= LC_FORMAT_COUNT) {
        log.error("%s(%s): unknown format %d", call, label, int(d.format));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (pixel_format(d.format)->block) {
        log.error("%s(%s): %s cubemaps come from files (lc_cubemap_load_ktx), not raw faces", call, label,
                  pixel_format(d.format)->name);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.mips != LC_MIPS_NONE && d.mips != LC_MIPS_GENERATE && d.mips != LC_MIPS_FILTERED) {
        log.error("%s(%s): unknown mip mode %d", call, label, int(d.mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const uint32_t size = d.faces[0].width;
    for (int f = 0; f < 6; ++f) {
        const lc_image& face = d.faces[f];
        if (!face.pixels) {
            log.error("%s(%s): face %d (%s) has no pixels; a cubemap needs all six faces", call, label, f,
                      kCubeFaces[f].name);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width == 0 || face.height == 0) {
            log.error("%s(%s): face %d (%s) is %ux%u", call, label, f, kCubeFaces[f].name, face.width, face.height);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width != face.height) {
            log.error("%s(%s): face %d (%s) is %ux%u, not square", call, label, f, kCubeFaces[f].name, face.width,
                      face.height);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (face.width != size) {
            log.error("%s(%s): face %d (%s) is %ux%u but face 0 (+X) is %ux%u", call, label, f, kCubeFaces[f].name,
                      face.width, face.height, size, size);
            return LC_ERROR_INVALID_ARGUMENT;
        }
    }
    if (size > LC_MAX_IMAGE_SIZE) {
        log.error("%s(%s): faces are %ux%u, over the %u limit", call, label, size, size, LC_MAX_IMAGE_SIZE);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.format == LC_FORMAT_RGBA16F) {
        for (int f = 0; f < 6; ++f) {
            if (has_non_finite_half(static_cast<const uint8_t*>(d.faces[f].pixels), size_t(size) * size * 4)) {
                log.error("%s(%s): face %d (%s) holds a NaN or infinite half float", call, label, f,
                          kCubeFaces[f].name);
                return LC_ERROR_INVALID_ARGUMENT;
            }
        }
    }
    return LC_OK;
}

// A checked desc's faces copied into `cubemap` (from the context's
// allocator), then its mips: all of it before any GL call, so a refusal
// costs nothing but this call (one line naming what and how many bytes).
// The chain `cubemap->mips` asks for, from its level 0.
lc_result generate_mips(lc_context* ctx, const char* call, const char* label, Cubemap* cubemap) {
    if (cubemap->mips == LC_MIPS_GENERATE && !generate_box_mips(cubemap))
        return out_of_memory(ctx, call, label, "a level of the box-filtered mip chain");
    if (cubemap->mips == LC_MIPS_FILTERED && !generate_filtered_mips(cubemap, nullptr, nullptr))
        return out_of_memory(ctx, call, label, "the filtered mip chain");
    return LC_OK;
}

lc_result fill_cubemap_image(lc_context* ctx, const lc_cubemap_desc& desc, const char* call, const char* label,
                             Cubemap* cubemap) {
    cubemap->allocator = &ctx->allocator;
    cubemap->size = desc.faces[0].width;
    cubemap->format = desc.format;
    cubemap->mips = desc.mips;
    cubemap->mip_levels = 1;
    const size_t face_bytes = level_bytes(*pixel_format(desc.format), cubemap->size, 0);
    for (int f = 0; f < 6; ++f) {
        HostBuffer level0;
        if (!level0.assign(ctx->allocator, static_cast<const uint8_t*>(desc.faces[f].pixels), face_bytes))
            return out_of_memory(ctx, call, label, Reason::format("the copy of face %s", kCubeFaces[f].name).c_str());
        cubemap->faces[f].clear();
        cubemap->faces[f].push_back(std::move(level0));
    }
    return generate_mips(ctx, call, label, cubemap);
}

// The upload of a complete CPU image, under the state guard of a cubemap upload.
lc_result upload_cubemap(lc_context* ctx, Cubemap* cubemap, const char* call) {
    {
        auto saved = ctx->guard(call, kStateTextures | kStatePixelStore, 1, lc_context::kGuardWatchesOutOfMemory);
        if (!cubemap->upload(ctx->gl)) {
            ctx->log.error("%s(%s): GL out of memory for %u^2 faces", call, cubemap->label.c_str(), cubemap->size);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors(call);
    // LC_CUBEMAP_NO_CPU_COPY: the GL texture is the only copy now.
    if (!cubemap->keeps_cpu_copy)
        for (auto& face : cubemap->faces) face.clear();
    return LC_OK;
}

// The saves work from the CPU copy: LC_ERROR_UNSUPPORTED, and one line, for
// a cubemap without one.
lc_result require_cpu_copy(const lc_context* ctx, const Cubemap& cubemap, const char* call) {
    if (!cubemap.imported && cubemap.keeps_cpu_copy) return LC_OK;
    ctx->log.error("%s(%s): %s; the module holds no copy to save", call, cubemap.label.c_str(),
                   cubemap.imported ? "an imported cubemap is the host's texture" : "made with LC_CUBEMAP_NO_CPU_COPY");
    return LC_ERROR_UNSUPPORTED;
}

// One bake item, as the bake will draw it: every field a bake uses, checked
// as lc_draw would check it, so that no face fails halfway with a second line.
lc_result validate_bake_item(const lc_context* ctx, const lc_bake_item& item, uint32_t index, const char* call,
                             const char* label) {
    const Reason what = Reason::format("%s(%s): item %u", call, label, index);
    auto fail = [&](const char* why) {
        ctx->log.error("%s: %s", what.c_str(), why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (!lookup(ctx, ctx->meshes, item.mesh.id, Reason::format("%s's mesh", what.c_str()).c_str(), "mesh"))
        return LC_ERROR_INVALID_HANDLE;
    if (!finite(item.model, 16)) return fail("model matrix holds NaN or inf");
    const lc_material& m = item.material;
    for (float c : m.base_color)
        if (!(c >= 0.0f && c <= 1.0f)) return fail("material.base_color is outside [0, 1] (or NaN)");
    if (!(m.transparency >= 0.0f && m.transparency <= 1.0f)) return fail("material.transparency is outside [0, 1]");
    if (m.base_texture.id && !lookup(ctx, ctx->textures, m.base_texture.id,
                                     Reason::format("%s's material.base_texture", what.c_str()).c_str(), "texture"))
        return LC_ERROR_INVALID_HANDLE;
    if (!item.light.id) return LC_OK;  // unlit: ambient and shadows are not read
    if (!lookup(ctx, ctx->lights, item.light.id, Reason::format("%s's light", what.c_str()).c_str(), "light"))
        return LC_ERROR_INVALID_HANDLE;
    for (float a : item.ambient)
        if (!(a >= 0.0f) || !std::isfinite(a)) return fail("ambient is negative, NaN or inf");
    if (item.shadows & ~uint32_t(LC_SHADOWS_NO_CUBEMAP | LC_SHADOWS_NO_SHADOW_MAP))
        return fail("shadows has unknown flags");
    return LC_OK;
}

// Checks a bake desc with its defaults filled in (bake_desc_defaults), every
// item included; `call` and `label` name it in the log line.
lc_result validate_bake(const lc_context* ctx, const lc_bake_desc& d, const char* call, const char* label) {
    auto fail = [&](const char* why) {
        ctx->log.error("%s(%s): %s", call, label, why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    for (float v : d.position)
        if (!std::isfinite(v)) return fail("position holds NaN or inf");
    if (d.size > LC_MAX_IMAGE_SIZE) return fail("size is over LC_MAX_IMAGE_SIZE");
    if (d.format != LC_FORMAT_RGBA8 && d.format != LC_FORMAT_RGBA16F) return fail("format must be RGBA8 or RGBA16F");
    if (unsigned(d.mips) > LC_MIPS_FILTERED) return fail("unknown mip mode");
    if (!d.draw_face && (!d.items || d.item_count == 0)) return fail("nothing to draw: no items and no draw_face");
    if (d.item_count && !d.items) return fail("item_count is set but items is NULL");
    if (!finite(d.background, 3)) return fail("background holds NaN or inf");
    if (!(d.near_plane > 0.0f && d.far_plane > d.near_plane && std::isfinite(d.far_plane)))
        return fail("near_plane and far_plane must satisfy 0 < near < far (finite; 0 = their defaults)");
    if (d.flags & ~uint32_t(LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY | LC_BAKE_DEFERRED))
        return fail("flags holds bits outside lc_bake_flags");
    if ((d.flags & LC_BAKE_KEEP_CPU_COPY) && !(d.flags & LC_BAKE_ON_GPU))
        return fail("flags: LC_BAKE_KEEP_CPU_COPY is for LC_BAKE_ON_GPU (a bake on the CPU keeps its copy anyway)");
    if ((d.flags & LC_BAKE_DEFERRED) && (d.flags & (LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY)) != LC_BAKE_ON_GPU)
        return fail("flags: LC_BAKE_DEFERRED is for LC_BAKE_ON_GPU without LC_BAKE_KEEP_CPU_COPY (it is updated)");
    for (uint32_t i = 0; i < d.item_count; ++i)
        if (lc_result r = validate_bake_item(ctx, d.items[i], i, call, label)) return r;
    return LC_OK;
}

// Starts `cubemap`'s update from the checked desc `d`. The items are the
// host's until the call returns: copied, so a step may come frames later.
lc_result begin_update(lc_context* ctx, const lc_bake_desc& d, const char* call, const char* label, Cubemap* cubemap) {
    HostVector<lc_bake_item> items(ctx->allocator);
    if (!items.reserve(d.item_count)) return out_of_memory(ctx, call, label, "the copy of the items");
    for (uint32_t i = 0; i < d.item_count; ++i) items.push_back(d.items[i]);
    CubemapUpdate& u = cubemap->update;
    u.items = std::move(items);
    u.desc = d;
    u.desc.items = u.items.data();
    u.desc.progress = nullptr;  // a step is one frame's work; progress is the steps'
    u.desc.flags = LC_BAKE_ON_GPU;
    u.faces_done = 0;
    u.levels_done = 1;
    u.level_faces_done = 0;
    u.active = true;
    return LC_OK;
}

}  // namespace

lc_result register_cubemap(lc_context* ctx, HostPtr<Cubemap> cubemap, const char* call, lc_cubemap* out) {
    const char* label = cubemap->label.c_str();
    if (lc_result r = make_room(ctx, ctx->cubemaps, call, label, "cubemaps")) return r;
    const PixelFormat& format = *pixel_format(cubemap->format);
    if (format.block && !has_gl_extension(ctx->gl, "GL_KHR_texture_compression_astc_ldr")) {
        ctx->log.error("%s(%s): this GL context cannot sample %s (GL_KHR_texture_compression_astc_ldr missing)", call,
                       label, format.name);
        return LC_ERROR_UNSUPPORTED;
    }
    if (lc_result r = upload_cubemap(ctx, cubemap.get(), call)) return r;
    out->id = ctx->cubemaps.insert(std::move(cubemap));
    return LC_OK;
}

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_cubemap_create(lc_context* ctx, const lc_cubemap_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_create", true)) return r;
    const char* label = desc->label ? desc->label : "cubemap";
    if (lc_result r = validate_cubemap(ctx->log, *desc, label, "lc_cubemap_create")) return r;
    if (desc->flags & ~uint32_t(LC_CUBEMAP_NO_CPU_COPY)) {
        ctx->log.error("lc_cubemap_create(%s): flags 0x%x holds bits outside lc_cubemap_flags", label, desc->flags);
        return LC_ERROR_INVALID_ARGUMENT;
    }

    HostPtr<Cubemap> cubemap;
    if (lc_result r = new_cubemap(ctx, "lc_cubemap_create", label, &cubemap)) return r;
    cubemap->keeps_cpu_copy = !(desc->flags & LC_CUBEMAP_NO_CPU_COPY);
    if (lc_result r = fill_cubemap_image(ctx, *desc, "lc_cubemap_create", label, cubemap.get())) return r;
    return register_cubemap(ctx, std::move(cubemap), "lc_cubemap_create", out);
}

extern "C" LC_API lc_result lc_cubemap_resupply(lc_context* ctx, lc_cubemap cubemap, const lc_cubemap_desc* desc) {
    const char* const call = "lc_cubemap_resupply";
    lc_result error = LC_OK;
    Cubemap* c = cubemap_with_desc(ctx, cubemap, desc, call, true, &error);
    if (!c) return error;
    const char* label = c->label.c_str();
    if (c->imported || c->keeps_cpu_copy) {
        ctx->log.error("%s(%s): %s", call, label,
                       c->imported ? "an imported cubemap is the host's texture (lc_cubemap_set_import)"
                                   : "the module keeps this cubemap's CPU copy; only LC_CUBEMAP_NO_CPU_COPY ones "
                                     "are re-supplied");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (lc_result r = validate_cubemap(ctx->log, *desc, label, call)) return r;
    if (desc->faces[0].width != c->size || desc->format != c->format || desc->mips != c->mips) {
        ctx->log.error("%s(%s): faces %ux%u %s with mip mode %d, but the cubemap was made %ux%u %s with mip mode %d",
                       call, label, desc->faces[0].width, desc->faces[0].width, pixel_format(desc->format)->name,
                       int(desc->mips), c->size, c->size, pixel_format(c->format)->name, int(c->mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    // A new texture first; the old one (if any) goes only once it is made.
    Cubemap next;
    if (lc_result r = copy_label(ctx, call, label, &next.label)) return r;
    next.keeps_cpu_copy = false;
    if (lc_result r = fill_cubemap_image(ctx, *desc, call, label, &next)) return r;
    if (lc_result r = upload_cubemap(ctx, &next, call)) return r;
    c->destroy_gl(ctx->gl);
    c->texture = next.texture;
    c->mip_levels = next.mip_levels;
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
    if (desc->gl_texture == 0 || desc->size == 0 || desc->size > LC_MAX_IMAGE_SIZE ||
        levels > full_mip_levels(desc->size)) {
        ctx->log.error("lc_cubemap_import(%s): texture %u of size %u with %u levels is not a valid cubemap", label,
                       desc->gl_texture, desc->size, levels);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (lc_result r = make_room(ctx, ctx->cubemaps, "lc_cubemap_import", label, "cubemaps")) return r;
    HostPtr<Cubemap> cubemap;
    if (lc_result r = new_cubemap(ctx, "lc_cubemap_import", label, &cubemap)) return r;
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

extern "C" LC_API lc_result lc_cubemap_load(lc_context* ctx, const lc_cubemap_file_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_load", true)) return r;
    if (unsigned(desc->layout) >= LC_LAYOUT_COUNT) {
        ctx->log.error("lc_cubemap_load: unknown layout %d", int(desc->layout));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const char* first = desc->layout == LC_LAYOUT_SIX_FILES ? desc->face_paths[0] : desc->cross_path;
    const char* label = desc->label ? desc->label : (first ? first : "cubemap");
    const char* call = "lc_cubemap_load";
    CubemapImage image;
    image.allocator = &ctx->allocator;
    if (lc_result r = read_image_files(ctx->log, *desc, label, &image)) return r;
    // Checked as lc_cubemap_create checks its faces (the size limit, half
    // floats finite), then the decoded faces become the cubemap's level 0
    // as they are: no second copy.
    lc_cubemap_desc faces{};
    for (int f = 0; f < 6; ++f) faces.faces[f] = lc_image{image.size, image.size, image.faces[f][0].data()};
    faces.format = image.format;
    faces.mips = desc->mips;
    if (lc_result r = validate_cubemap(ctx->log, faces, label, call)) return r;
    HostPtr<Cubemap> cubemap;
    if (lc_result r = new_cubemap(ctx, call, label, &cubemap)) return r;
    static_cast<CubemapImage&>(*cubemap) = std::move(image);
    cubemap->mips = desc->mips;
    if (lc_result r = generate_mips(ctx, call, label, cubemap.get())) return r;
    return register_cubemap(ctx, std::move(cubemap), call, out);
}

extern "C" LC_API lc_result lc_cubemap_load_ktx(lc_context* ctx, const lc_ktx_load_desc* desc, lc_cubemap* out) {
    const char* const call = "lc_cubemap_load_ktx";
    if (lc_result r = begin_create(ctx, desc, out, call, true)) return r;
    if (!desc->path == !desc->data) {
        ctx->log.error("%s: %s", call,
                       desc->path ? "desc->path and desc->data are both set; give one"
                                  : "desc->path is NULL and so is desc->data; give one");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (desc->data && desc->size == 0) {
        ctx->log.error("%s: desc->data is set but desc->size is 0", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!desc->data && desc->size != 0) {
        ctx->log.error("%s: desc->size is %zu but desc->data is NULL", call, desc->size);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    HostPtr<Cubemap> cubemap;
    if (lc_result r = new_cubemap(ctx, call,
                                  desc->label  ? desc->label
                                  : desc->path ? desc->path
                                               : "KTX data",
                                  &cubemap))
        return r;
    const char* label = cubemap->label.c_str();
    bool generate_mips = false;
    if (lc_result r = desc->path ? read_ktx_file(ctx->log, desc->path, label, cubemap.get(), &generate_mips)
                                 : read_ktx_data(ctx->log, static_cast<const uint8_t*>(desc->data), desc->size, label,
                                                 cubemap.get(), &generate_mips))
        return r;
    if (generate_mips) {
        cubemap->mips = LC_MIPS_GENERATE;
        if (!generate_box_mips(cubemap.get()))
            return out_of_memory(ctx, call, label, "a level of the box-filtered mip chain");
    }
    return register_cubemap(ctx, std::move(cubemap), call, out);
}

extern "C" LC_API lc_result lc_cubemap_save_ktx(lc_context* ctx, lc_cubemap cubemap, const lc_ktx_save_desc* desc) {
    const char* const call = "lc_cubemap_save_ktx";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!desc || !desc->path) {
        ctx->log.error("%s: %s is NULL", call, desc ? "desc->path" : "desc");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (unsigned(desc->encoding) >= LC_KTX_ENCODING_COUNT) {
        ctx->log.error("%s: unknown encoding %d", call, int(desc->encoding));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Cubemap* source = lookup(ctx, ctx->cubemaps, cubemap.id, call, "cubemap");
    if (!source) return LC_ERROR_INVALID_HANDLE;
    const char* label = source->label.c_str();
    if (lc_result r = require_cpu_copy(ctx, *source, call)) return r;
    return write_ktx_file(ctx->log, *source, label, *desc);
}

extern "C" LC_API lc_result lc_cubemap_save_png_faces(lc_context* ctx, lc_cubemap cubemap, const char* path_prefix) {
    const char* const call = "lc_cubemap_save_png_faces";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!path_prefix) {
        ctx->log.error("%s: path_prefix is NULL", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Cubemap* source = lookup(ctx, ctx->cubemaps, cubemap.id, call, "cubemap");
    if (!source) return LC_ERROR_INVALID_HANDLE;
    if (lc_result r = require_cpu_copy(ctx, *source, call)) return r;
    return write_png_faces(ctx->log, *source, source->label.c_str(), path_prefix);
}

extern "C" LC_API lc_result lc_cubemap_bake(lc_context* ctx, const lc_bake_desc* desc, lc_cubemap* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_cubemap_bake", true)) return r;
    const lc_bake_desc d = bake_desc_defaults(*desc);
    if (lc_result r = validate_bake(ctx, d, "lc_cubemap_bake", d.label)) return r;
    HostPtr<Cubemap> cubemap;
    if (lc_result r = new_cubemap(ctx, "lc_cubemap_bake", d.label, &cubemap)) return r;
    cubemap->mips = d.mips;
    if (!(d.flags & LC_BAKE_ON_GPU)) {
        if (lc_result r = bake_cubemap(ctx, d, d.label, cubemap.get())) return r;
        return register_cubemap(ctx, std::move(cubemap), "lc_cubemap_bake", out);
    }
    // Its texture made and filled on the GPU (or, deferred, its first
    // update begun): registered as it is.
    if (lc_result r = make_room(ctx, ctx->cubemaps, "lc_cubemap_bake", d.label, "cubemaps")) return r;
    if (d.flags & LC_BAKE_DEFERRED) {
        start_gpu_cubemap(d, cubemap.get());  // its texture comes with the first step
        cubemap->first_bake_pending = true;
        if (lc_result r = begin_update(ctx, d, "lc_cubemap_bake", d.label, cubemap.get())) return r;
    } else if (lc_result r = bake_cubemap_on_gpu(ctx, d, d.label, cubemap.get())) {
        return r;
    }
    out->id = ctx->cubemaps.insert(std::move(cubemap));
    return LC_OK;
}

extern "C" LC_API lc_result lc_cubemap_update_begin(lc_context* ctx, lc_cubemap cubemap, const lc_bake_desc* desc) {
    const char* const call = "lc_cubemap_update_begin";
    lc_result error = LC_OK;
    Cubemap* c = cubemap_with_desc(ctx, cubemap, desc, call, false, &error);
    if (!c) return error;
    const char* label = c->label.c_str();
    const lc_bake_desc d = bake_desc_defaults(*desc);
    if (lc_result r = validate_bake(ctx, d, call, label)) return r;
    if (!c->baked_on_gpu || c->keeps_cpu_copy) {
        ctx->log.error("%s(%s): only a cubemap baked with LC_BAKE_ON_GPU and no CPU copy is updated this way", call,
                       label);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (d.size != c->size || d.format != c->format || d.mips != c->mips || d.flags != LC_BAKE_ON_GPU) {
        ctx->log.error(
            "%s(%s): desc gives %u^2 %s with mip mode %d and flags 0x%x; the cubemap is %u^2 %s with mip "
            "mode %d, flags LC_BAKE_ON_GPU",
            call, label, d.size, pixel_format(d.format)->name, int(d.mips), d.flags, c->size,
            pixel_format(c->format)->name, int(c->mips));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return begin_update(ctx, d, call, label, c);
}

extern "C" LC_API lc_result lc_cubemap_update_step(lc_context* ctx, lc_cubemap cubemap, const lc_update_budget* budget,
                                                   int* complete) {
    const char* const call = "lc_cubemap_update_step";
    if (complete) *complete = 0;
    if (lc_result r = require_current(ctx, call)) return r;
    Cubemap* c = lookup(ctx, ctx->cubemaps, cubemap.id, call, "cubemap");
    if (!c) return LC_ERROR_INVALID_HANDLE;
    const char* label = c->label.c_str();
    if (!budget || !complete) {
        ctx->log.error("%s(%s): %s is NULL", call, label, budget ? "complete" : "budget");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!c->update.active) {
        ctx->log.error("%s(%s): no update in progress (lc_cubemap_update_begin starts one)", call, label);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    // Its meshes and textures must still be live (destroyed since begin: refused, the update kept).
    const lc_bake_desc& d = c->update.desc;
    for (uint32_t i = 0; i < d.item_count; ++i)
        if (lc_result r = validate_bake_item(ctx, d.items[i], i, call, label)) return r;
    return update_step_on_gpu(ctx, c, *budget, complete);
}
