// lc_prepare, the program-binary cache and lc_context_get_stats: the
// argument checks, then the program cache (shaders/program_cache.h) and
// render/prepare.h.
#include <cstring>

#include "core/context.h"
#include "render/prepare.h"

using namespace lc::detail;

extern "C" {

LC_API lc_result lc_prepare(lc_context* ctx, const lc_draw_desc* draws, uint32_t count) {
    if (lc_result r = require_current(ctx, "lc_prepare")) return r;
    if (!draws && count) {
        ctx->log.error("lc_prepare: draws is NULL and count is %u", count);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return prepare_draws(ctx, draws, count);
}

LC_API lc_result lc_program_cache_save(lc_context* ctx, void* data, size_t capacity, size_t* out_size) {
    if (lc_result r = require_current(ctx, "lc_program_cache_save")) return r;
    if (!out_size) {
        ctx->log.error("lc_program_cache_save: out_size is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    *out_size = 0;
    auto saved = ctx->guard("lc_program_cache_save", 0);
    if (!has_program_binaries(ctx->gl)) {
        ctx->log.error("lc_program_cache_save: the GL driver lists no program binary format");
        return LC_ERROR_UNSUPPORTED;
    }
    HostBuffer blob;
    if (lc_result r = ctx->programs.save_binaries(ctx->gl, ctx->log, driver_hash(ctx->gl), &blob)) return r;
    *out_size = blob.size();
    if (!ctx->check_gl_errors("lc_program_cache_save")) return LC_ERROR_GL;
    if (!data) return LC_OK;  // the size only
    if (capacity < blob.size()) {
        ctx->log.error("lc_program_cache_save: capacity %zu is less than the %zu bytes the blob needs", capacity,
                       blob.size());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    std::memcpy(data, blob.data(), blob.size());
    return LC_OK;
}

LC_API lc_result lc_program_cache_load(lc_context* ctx, const void* data, size_t size, uint32_t* out_loaded) {
    if (out_loaded) *out_loaded = 0;
    if (lc_result r = require_current(ctx, "lc_program_cache_load")) return r;
    if (!data || !size) {
        ctx->log.error("lc_program_cache_load: %s", data ? "size is 0" : "data is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    auto saved = ctx->guard("lc_program_cache_load", kStateProgram);
    uint32_t loaded = 0;
    const lc_result r = ctx->programs.load_binaries(ctx->gl, ctx->log, driver_hash(ctx->gl), data, size, &loaded);
    if (out_loaded) *out_loaded = loaded;
    if (r) return r;
    return ctx->check_gl_errors("lc_program_cache_load") ? LC_OK : LC_ERROR_GL;
}

LC_API lc_result lc_context_get_stats(const lc_context* ctx, lc_context_stats* out) {
    if (lc_result r = require_context(ctx, "lc_context_get_stats")) return r;
    if (!out) {
        ctx->log.error("lc_context_get_stats: out is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const ProgramCache::Counters& c = ctx->programs.counters();
    *out = lc_context_stats{};
    out->programs = ctx->programs.program_count();
    out->programs_linked = c.programs_linked;
    out->programs_loaded = c.programs_loaded;
    out->shaders_compiled = c.shaders_compiled;
    ctx->meshes.for_each([&](const Mesh& m) {
        out->cpu_bytes_meshes += m.bytes();
        if (m.vertex_array) out->gpu_bytes_meshes += m.bytes();  // the buffers hold the arrays as they are
    });
    ctx->cubemaps.for_each([&](const Cubemap& cubemap) {
        out->cpu_bytes_cubemaps += cubemap.bytes();
        out->gpu_bytes_cubemaps += cubemap.gpu_bytes();
    });
    ctx->textures.for_each([&](const Texture& t) {
        out->cpu_bytes_textures += t.pixels.size();
        out->gpu_bytes_textures += t.gpu_bytes();
    });
    ctx->lights.for_each([&](const Light& l) {
        if (l.depth_texture) out->gpu_bytes_lights += uint64_t(l.shadow_map_size) * l.shadow_map_size * 4;
    });
    return LC_OK;
}

}  // extern "C"
