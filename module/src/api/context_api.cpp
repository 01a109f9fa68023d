// lc_context_*, versions, results: the module's entry and exit points.
#include <cstddef>
#include <cstdint>
#include <new>

#include "core/context.h"

using namespace lc::detail;

namespace {

// Per-context generation seeds for the handle pools, derived from the
// context's address and the pool's type, so handles from another context or
// of another type fail the generation check (no global counter needed).
uint16_t generation_seed(const void* context, uint32_t type_tag) {
    uint64_t x = uint64_t(reinterpret_cast<uintptr_t>(context)) ^ (uint64_t(type_tag) * 0x9E3779B97F4A7C15ull);
    x ^= x >> 33;
    x *= 0xFF51AFD7ED558CCDull;
    x ^= x >> 33;
    const uint16_t seed = uint16_t(x);
    return seed ? seed : 1;
}

// Loads entry points and logs the result for create and restore alike.
lc_result load_gl(lc_context* ctx, const char* call) {
    const char* missing = nullptr;
    if (!load_gl_api(ctx->desc.get_proc_address, ctx->desc.loader_user, &ctx->gl, &missing)) {
        ctx->log.error("%s: the GL context is not usable: %s is missing", call, missing);
        return LC_ERROR_UNSUPPORTED;
    }
    ctx->log.info("%s: %s %d.%d (%s)", call, ctx->gl.is_gles ? "OpenGL ES" : "desktop OpenGL", ctx->gl.major,
                  ctx->gl.minor, reinterpret_cast<const char*>(ctx->gl.GetString(GL_RENDERER)));
    return LC_OK;
}

// Destroys the context's members (its objects' buffers go back to the
// allocator first), then gives its own memory back.
void free_context(lc_context* ctx) {
    const HostAllocator allocator = ctx->allocator;
    ctx->~lc_context();
    allocator.release(ctx);
}

}  // namespace

extern "C" {

LC_API uint32_t lc_api_version(void) { return LC_API_VERSION; }

LC_API const char* lc_result_string(lc_result result) {
    switch (result) {
        case LC_OK: return "LC_OK";
        case LC_ERROR_INVALID_ARGUMENT: return "LC_ERROR_INVALID_ARGUMENT";
        case LC_ERROR_INVALID_HANDLE: return "LC_ERROR_INVALID_HANDLE";
        case LC_ERROR_OUT_OF_MEMORY: return "LC_ERROR_OUT_OF_MEMORY";
        case LC_ERROR_LIMIT_REACHED: return "LC_ERROR_LIMIT_REACHED";
        case LC_ERROR_UNSUPPORTED: return "LC_ERROR_UNSUPPORTED";
        case LC_ERROR_SHADER: return "LC_ERROR_SHADER";
        case LC_ERROR_GL: return "LC_ERROR_GL";
        case LC_ERROR_CONTEXT_LOST: return "LC_ERROR_CONTEXT_LOST";
        case LC_ERROR_IO: return "LC_ERROR_IO";
        case LC_RESULT_COUNT:
        case LC_RESULT_FORCE_32BIT: break;
    }
    return "unknown lc_result";
}

LC_API lc_result lc_context_create(const lc_context_desc* desc, lc_context** out) {
    if (out) *out = nullptr;
    if (!desc || !out) {
        // Without a desc there is no logger to tell.
        if (desc && desc->log) desc->log(LC_LOG_ERROR, "lc_context_create: out is NULL", desc->log_user);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    Logger log{desc->log, desc->log_user};
    if (!desc->get_proc_address) {
        log.error("lc_context_create: desc.get_proc_address is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!desc->allocator.alloc_fn != !desc->allocator.free_fn) {
        log.error("lc_context_create: desc.allocator.%s is set but desc.allocator.%s is NULL; give both or neither",
                  desc->allocator.alloc_fn ? "alloc_fn" : "free_fn", desc->allocator.alloc_fn ? "free_fn" : "alloc_fn");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    HostAllocator allocator;
    allocator.callbacks = desc->allocator;
    static_assert(alignof(lc_context) <= alignof(std::max_align_t), "the host's alloc aligns to max_align_t");
    void* memory = allocator.allocate(sizeof(lc_context));
    if (!memory) {
        log.error("lc_context_create: out of memory: the context (%zu bytes)", sizeof(lc_context));
        return LC_ERROR_OUT_OF_MEMORY;
    }
    lc_context* ctx = new (memory) lc_context(allocator, generation_seed);
    ctx->desc = *desc;
    ctx->log = log;
    if (lc_result r = load_gl(ctx, "lc_context_create")) {
        free_context(ctx);
        return r;
    }
    *out = ctx;
    return LC_OK;
}

LC_API void lc_context_destroy(lc_context* ctx) {
    if (!ctx) return;
    close_pass_before_destroy(ctx);
    if (!ctx->lost) {
        ctx->meshes.for_each([&](Mesh& m) { m.destroy_gl(ctx->gl); });
        ctx->cubemaps.for_each([&](Cubemap& c) { c.destroy_gl(ctx->gl); });
        ctx->textures.for_each([&](Texture& t) { t.destroy_gl(ctx->gl); });
        ctx->lights.for_each([&](Light& l) { l.destroy_gl(ctx->gl); });
        ctx->back_faces.destroy_gl(ctx->gl);
        ctx->programs.destroy(ctx->gl);
    }
    free_context(ctx);
}

LC_API lc_result lc_context_lost(lc_context* ctx) {
    if (lc_result r = require_context(ctx, "lc_context_lost")) return r;
    ctx->meshes.for_each([](Mesh& m) { m.forget_gl(); });
    ctx->cubemaps.for_each([](Cubemap& c) { c.forget_gl(); });
    ctx->textures.for_each([](Texture& t) { t.forget_gl(); });
    ctx->lights.for_each([](Light& l) { l.forget_gl(); });
    ctx->back_faces.forget_gl();
    ctx->programs.forget();
    forget_pass_on_loss(ctx);
    ctx->lost = true;
    return LC_OK;
}

LC_API lc_result lc_begin(lc_context* ctx) { return begin_pass(ctx); }

LC_API lc_result lc_end(lc_context* ctx) { return end_pass(ctx); }

LC_API lc_result lc_context_set_loader(lc_context* ctx, lc_get_proc_address_fn get_proc_address, void* loader_user) {
    if (lc_result r = require_context(ctx, "lc_context_set_loader")) return r;
    if (!get_proc_address) {
        ctx->log.error("lc_context_set_loader: get_proc_address is NULL; keeping the old loader");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    ctx->desc.get_proc_address = get_proc_address;
    ctx->desc.loader_user = loader_user;
    return LC_OK;
}

LC_API lc_result lc_context_restored(lc_context* ctx) {
    if (lc_result r = require_context(ctx, "lc_context_restored")) return r;
    if (!ctx->lost) {
        ctx->log.warning("lc_context_restored: the context was not lost; nothing to do");
        return LC_OK;
    }
    if (lc_result r = load_gl(ctx, "lc_context_restored")) return r;
    bool uploaded = true;
    {
        auto saved =
            ctx->guard("lc_context_restored", kStateVertexArray | kStateTextures | kStatePixelStore | kStateFramebuffer,
                       1, lc_context::kGuardWatchesOutOfMemory);
        ctx->meshes.for_each([&](Mesh& m) { uploaded = uploaded && m.upload(ctx->gl); });
        // Imported and LC_CUBEMAP_NO_CPU_COPY cubemaps wait for their host.
        ctx->cubemaps.for_each(
            [&](Cubemap& c) { uploaded = uploaded && (c.imported || !c.keeps_cpu_copy || c.upload(ctx->gl)); });
        ctx->textures.for_each([&](Texture& t) { uploaded = uploaded && t.upload(ctx->gl); });
        ctx->lights.for_each([&](Light& l) { uploaded = uploaded && l.upload(ctx->gl); });
    }
    if (!uploaded) {
        // Leave it lost, with nothing half made, so the host may try again.
        ctx->meshes.for_each([&](Mesh& m) { m.destroy_gl(ctx->gl); });
        ctx->cubemaps.for_each([&](Cubemap& c) { c.destroy_gl(ctx->gl); });
        ctx->textures.for_each([&](Texture& t) { t.destroy_gl(ctx->gl); });
        ctx->lights.for_each([&](Light& l) { l.destroy_gl(ctx->gl); });
        ctx->log.error("lc_context_restored: GL out of memory while recreating objects; still lost");
        return LC_ERROR_OUT_OF_MEMORY;
    }
    ctx->lost = false;
    ctx->check_gl_errors("lc_context_restored");
    return LC_OK;
}

}  // extern "C"
