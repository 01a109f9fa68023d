// The context's shared checks: the GL error check and the guards every
// entry point opens with.
#include "core/context.h"

bool lc_context::check_gl_errors(const char* call) const {
#ifdef NDEBUG
    if (!(desc.flags & LC_CONTEXT_CHECK_GL_ERRORS)) return true;
#endif
    bool clean = true;
    for (GLenum error; (error = gl.GetError()) != GL_NO_ERROR;) {
        log.error("%s: GL error 0x%04x", call, unsigned(error));
        clean = false;
    }
    return clean;
}

namespace lc::detail {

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

