#include "render/prepare.h"

#include <cstdio>
#include <vector>

#include "core/context.h"
#include "render/draw.h"

namespace lc::detail {

namespace {

// The host's logger behind one that puts "lc_prepare: draws[i]: " before the
// line lc_draw would log for that desc, so the host knows which one it was.
struct IndexedLog {
    Logger host;
    uint32_t index = 0;
};

void log_with_index(lc_log_level level, const char* message, void* user) {
    const IndexedLog& log = *static_cast<const IndexedLog*>(user);
    char line[1024];
    std::snprintf(line, sizeof line, "lc_prepare: draws[%u]: %s", log.index, message);
    log.host.fn(level, line, log.host.user);
}

}  // namespace

lc_result prepare_draws(lc_context* ctx, const lc_draw_desc* draws, uint32_t count) {
    DrawOptions options;
    options.shadow_map_as_rendered = true;
    std::vector<VariantKey> keys;
    bool depth_pass = false;
    IndexedLog indexed{ctx->log};
    if (ctx->log.fn) ctx->log = Logger{log_with_index, &indexed};
    lc_result result = LC_OK;
    for (uint32_t i = 0; i < count && result == LC_OK; ++i) {
        indexed.index = i;
        ResolvedDraw draw;
        VariantKey key = 0;
        result = resolve_variant(ctx, draws[i], options, &draw, &key);
        keys.push_back(key);
        depth_pass = depth_pass || (draw.light && draw.light->shadow_map_size);
    }
    ctx->log = indexed.host;
    if (result != LC_OK) return result;

    auto saved = ctx->guard("lc_prepare", kStateProgram);
    for (VariantKey key : keys)
        if (!ctx->programs.get(ctx->gl, ctx->log, key)) result = LC_ERROR_SHADER;
    if (depth_pass && !ctx->programs.depth(ctx->gl, ctx->log)) result = LC_ERROR_SHADER;
    if (!ctx->check_gl_errors("lc_prepare") && result == LC_OK) result = LC_ERROR_GL;
    return result;
}

}  // namespace lc::detail
