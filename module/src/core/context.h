// The state behind an lc_context*: the GL function table, the logger, the
// resource pools and the program cache. Private to the module.
#pragma once

#include <optional>

#include "core/handle_pool.h"
#include "core/host_memory.h"
#include "core/log.h"
#include "gl/gl_api.h"
#include "gl/gl_state.h"
#include "resources/back_face_target.h"
#include "resources/cubemap.h"
#include "resources/light.h"
#include "resources/mesh.h"
#include "resources/probe.h"
#include "resources/texture.h"
#include "shaders/program_cache.h"

struct lc_context {
    lc_context_desc desc{};
    lc::detail::GlApi gl;
    lc::detail::Logger log;
    // The host's callbacks: every bulk buffer of the context's objects
    // points here, so the context outlives them all.
    lc::detail::HostAllocator allocator;
    bool lost = false;

    lc::detail::HandlePool<lc::detail::Mesh> meshes;
    lc::detail::HandlePool<lc::detail::Cubemap> cubemaps;
    lc::detail::HandlePool<lc::detail::Texture> textures;
    lc::detail::HandlePool<lc::detail::Probe> probes;
    lc::detail::HandlePool<lc::detail::Light> lights;
    lc::detail::BackFaceTarget back_faces;         // solid glass's pre-pass (render/back_faces.h)
    lc::detail::ProgramCache programs{allocator};  // its tables in the host's memory too
    // A blending draw that had to leave probes out warns once per context.
    mutable bool warned_dropped_blend_probes = false;

    // The pools live in the host's memory; each pool's generations start
    // at their own seed (see handle_pool.h).
    lc_context(const lc::detail::HostAllocator& host, uint16_t (*seed)(const void* context, uint32_t type_tag))
        : allocator(host), meshes(allocator, seed(this, 1)), cubemaps(allocator, seed(this, 2)),
          textures(allocator, seed(this, 3)), probes(allocator, seed(this, 4)), lights(allocator, seed(this, 5)) {}

    // Between lc_begin and lc_end: `pass` holds the host's state saved by
    // lc_begin (empty once forgotten on a context loss, or with
    // LC_CONTEXT_SKIP_STATE_RESTORE).
    bool in_pass = false;
    std::optional<lc::detail::GlStateGuard> pass;

    bool restores_state() const { return !(desc.flags & LC_CONTEXT_SKIP_STATE_RESTORE); }
    // Debug builds, or LC_CONTEXT_CHECK_GL_ERRORS: calls read glGetError.
    bool checks_gl_errors() const;

    // How a call's guard behaves beyond saving its groups.
    enum GuardFlags : uint32_t {
        // The call drains glGetError for GL_OUT_OF_MEMORY even without error
        // checks, so it always takes the host's pending errors first.
        kGuardWatchesOutOfMemory = 1u << 0,
        // lc_draw: inside an lc_begin/lc_end pass that saved the host's
        // state (kPassStateGroups), the draw saves and restores nothing.
        kGuardSkippedInPass = 1u << 1,
    };

    // The start of a call's GL work: takes the GL errors the host left
    // pending (take_host_errors) and saves the state groups the call is
    // about to change, restored when the guard goes out of scope.
    lc::detail::GlStateGuard guard(const char* call, uint32_t groups, int texture_units = 0, uint32_t flags = 0) const;

    // GL errors pending when a call starts are the host's. GL cannot put an
    // error back, so when this call is about to read errors itself (error
    // checks on, or `always`) it reads them now and logs one warning,
    // "<call>: GL error 0x0500 was left pending by the host before the call;
    // it is not localcube's"; otherwise it leaves them pending for the host.
    // `when` replaces "before the call" (e.g. after a host callback).
    void take_host_errors(const char* call, const char* when = "before the call", bool always = false) const;

    // Logs any pending GL errors as "<call>: GL error 0x...". Active in debug
    // builds and with LC_CONTEXT_CHECK_GL_ERRORS. Returns false if there was one.
    bool check_gl_errors(const char* call) const;
};

namespace lc::detail {

// What lc_begin saves once for the pass: every group lc_draw changes, on
// units 0..LC_MAX_TEXTURE_UNITS-1.
constexpr uint32_t kPassStateGroups =
    kStateProgram | kStateVertexArray | kStateTextures | kStateRaster | kStateUniformBuffers;

// lc_begin / lc_end / the pass's end in lc_context_destroy and lc_context_lost.
lc_result begin_pass(lc_context* ctx);
lc_result end_pass(lc_context* ctx);
void close_pass_before_destroy(lc_context* ctx);  // logs the misuse, restores the host's state
void forget_pass_on_loss(lc_context* ctx);        // keeps the pass open, saved state dropped

// Shared guards of the public entry points: log and return the error.
// `call` is the public function's name, used as the log line's prefix.
lc_result require_context(const lc_context* ctx, const char* call);
lc_result require_current(const lc_context* ctx, const char* call);  // not lost, too

}  // namespace lc::detail

namespace lc::detail {

// The one log line of a bulk allocation the host's allocator refused:
// "<call>(<label>): out of memory: <what> (<bytes> bytes)"; returns
// LC_ERROR_OUT_OF_MEMORY.
lc_result out_of_memory(const lc_context* ctx, const char* call, const char* label, const char* what);

// The opening checks of every lc_*_create: clears *out, then requires the
// context (not lost, when the call makes GL objects) and non-NULL desc and out.
template <typename Desc, typename Handle>
lc_result begin_create(const lc_context* ctx, const Desc* desc, Handle* out, const char* call, bool makes_gl_objects) {
    if (out) *out = Handle{0};
    if (lc_result r = makes_gl_objects ? require_current(ctx, call) : require_context(ctx, call)) return r;
    if (!desc || !out) {
        ctx->log.error("%s: %s is NULL", call, desc ? "out" : "desc");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return LC_OK;
}

// A create call's new object, in the host's memory; or the out-of-memory line.
template <typename T>
lc_result new_object(const lc_context* ctx, const char* call, const char* label, HostPtr<T>* out) {
    *out = host_new<T>(ctx->allocator);
    return *out ? LC_OK : out_of_memory(ctx, call, label, "the object");
}

// A create or update call's label, copied into the host's memory; or the
// out-of-memory line.
lc_result copy_label(const lc_context* ctx, const char* call, const char* label, HostString* out);

// Room in `pool` for the object a create call is about to make, so that
// registering it cannot fail once its GL objects exist. Else one line:
// "<call>(<label>): too many <kinds>" (LC_ERROR_LIMIT_REACHED) or the
// out-of-memory line (LC_ERROR_OUT_OF_MEMORY).
template <typename T>
lc_result make_room(const lc_context* ctx, HandlePool<T>& pool, const char* call, const char* label,
                    const char* kinds) {
    if (pool.reserve()) return LC_OK;
    if (!pool.full()) return out_of_memory(ctx, call, label, "the handle table");
    ctx->log.error("%s(%s): too many %s (limit %u)", call, label, kinds, HandlePool<T>::kMaxSlots);
    return LC_ERROR_LIMIT_REACHED;
}

// The live object behind a handle, or nullptr after logging
// "<call>: handle 0x... is not a live <kind> of this context".
template <typename T>
T* lookup(const lc_context* ctx, const HandlePool<T>& pool, uint32_t id, const char* call, const char* kind) {
    T* object = pool.get(id);
    if (!object) ctx->log.error("%s: handle 0x%08x is not a live %s of this context", call, id, kind);
    return object;
}

// lc_*_destroy: the object's GL objects (unless the context is lost), then
// its slot; the zero handle is nothing to destroy. The pool is named as a member, since ctx may be NULL.
template <typename T>
lc_result destroy_object(lc_context* ctx, HandlePool<T> lc_context::*pool_member, uint32_t id, const char* call,
                         const char* kind) {
    if (lc_result r = require_context(ctx, call)) return r;
    if (id == 0) return LC_OK;  // like free(NULL): a host's cleanup needs no checks
    HandlePool<T>& pool = ctx->*pool_member;
    T* object = lookup(ctx, pool, id, call, kind);
    if (!object) return LC_ERROR_INVALID_HANDLE;
    if (!ctx->lost) object->destroy_gl(ctx->gl);
    pool.erase(id);
    return LC_OK;
}

}  // namespace lc::detail
