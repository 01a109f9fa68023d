// lc_draw: the pointer checks, then the draw pipeline (render/draw.cpp).
#include "core/context.h"
#include "render/draw.h"

extern "C" LC_API lc_result lc_draw(lc_context* ctx, const lc_draw_desc* desc) {
    if (lc_result r = lc::detail::require_current(ctx, "lc_draw")) return r;
    if (!desc) {
        ctx->log.error("lc_draw: desc is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return lc::detail::draw_surface(ctx, *desc, lc::detail::DrawOptions{});
}
