// The context's shared checks: the GL error checks, the state guard every GL
// call opens with, the lc_begin/lc_end pass, and the guards every entry point
// opens with.
#include "core/context.h"

using namespace lc::detail;

bool lc_context::checks_gl_errors() const {
#ifdef NDEBUG
    return (desc.flags & LC_CONTEXT_CHECK_GL_ERRORS) != 0;
#else
    return true;
#endif
}

GlStateGuard lc_context::guard(const char* call, uint32_t groups, int texture_units, uint32_t flags) const {
    take_host_errors(call, "before the call", (flags & kGuardWatchesOutOfMemory) != 0);
    const bool covered_by_pass = (flags & kGuardSkippedInPass) && pass && pass->saves_anything();
    return GlStateGuard(gl, groups, texture_units, restores_state() && !covered_by_pass, call);
}

void lc_context::take_host_errors(const char* call, const char* when, bool always) const {
    if (!always && !checks_gl_errors()) return;  // nobody reads them: they stay the host's to read
    lc::detail::Reason errors;
    int count = 0;
    for (GLenum error; (error = gl.GetError()) != GL_NO_ERROR && count < 8; ++count)
        errors.append("%s0x%04x", count ? ", " : "", unsigned(error));
    if (count)
        log.warning("%s: GL error%s %s %s left pending by the host %s; not localcube's", call, count > 1 ? "s" : "",
                    errors.c_str(), count > 1 ? "were" : "was", when);
}

bool lc_context::check_gl_errors(const char* call) const {
    if (!checks_gl_errors()) return true;
    bool clean = true;
    for (GLenum error; (error = gl.GetError()) != GL_NO_ERROR;) {
        log.error("%s: GL error 0x%04x", call, unsigned(error));
        clean = false;
    }
    return clean;
}

namespace lc::detail {

lc_result begin_pass(lc_context* ctx) {
    if (lc_result r = require_current(ctx, "lc_begin")) return r;
    if (ctx->in_pass) {
        ctx->log.error("lc_begin: a pass is already open (passes do not nest; call lc_end first)");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    ctx->pass.emplace(ctx->gl, kPassStateGroups, LC_MAX_TEXTURE_UNITS, ctx->restores_state());
    ctx->in_pass = true;
    return LC_OK;
}

lc_result end_pass(lc_context* ctx) {
    if (lc_result r = require_context(ctx, "lc_end")) return r;
    if (!ctx->in_pass) {
        ctx->log.error("lc_end: no pass is open (lc_end without lc_begin)");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    ctx->pass.reset();  // restores what lc_begin saved (nothing after a context loss)
    ctx->in_pass = false;
    return LC_OK;
}

void close_pass_before_destroy(lc_context* ctx) {
    if (!ctx->in_pass) return;
    ctx->log.error(
        "lc_context_destroy: a pass is still open (lc_begin without lc_end); the host's state is "
        "restored first");
    end_pass(ctx);
}

void forget_pass_on_loss(lc_context* ctx) {
    if (ctx->pass) ctx->pass->forget();  // no GL call on a lost context
}

lc_result out_of_memory(const lc_context* ctx, const char* call, const char* label, const char* what) {
    ctx->log.error("%s(%s): out of memory: %s (%zu bytes)", call, label, what, ctx->allocator.failed_bytes);
    return LC_ERROR_OUT_OF_MEMORY;
}

lc_result copy_label(const lc_context* ctx, const char* call, const char* label, HostString* out) {
    HostString copy(ctx->allocator);
    if (!copy.assign(label)) return out_of_memory(ctx, call, label, "its label");
    *out = std::move(copy);
    return LC_OK;
}

lc_result require_context(const lc_context* ctx, const char* call) {
    (void)call;  // no logger without a context
    return ctx ? LC_OK : LC_ERROR_INVALID_ARGUMENT;
}

lc_result require_current(const lc_context* ctx, const char* call) {
    if (!ctx) return LC_ERROR_INVALID_ARGUMENT;
    if (ctx->lost) {
        ctx->log.error("%s: the GL context is lost; call lc_context_restored() first", call);
        return LC_ERROR_CONTEXT_LOST;
    }
    return LC_OK;
}

}  // namespace lc::detail
