#include "render/prepare.h"

#include <cstdio>

#include "core/context.h"
#include "gl/gl_api.h"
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

// The first draw of a program under a new state is where llvmpipe (and GPU
// drivers that key their code on state) generate the fragment code, not the
// link: measured, a prepared chess-room frame still took 1.7 s where the
// steady one takes 40 ms. So each prepared draw is also drawn once, into a
// 1x1 target of the common default framebuffer's formats (RGBA8, depth 24),
// which moves that work here too; a host framebuffer of other formats may
// still pay some at its first frame. The target lives for this call only.
void warm_up(lc_context* ctx, const HostVector<ResolvedDraw>& draws, const HostVector<VariantKey>& keys) {
    const GlApi& gl = ctx->gl;
    auto saved = ctx->guard("lc_prepare", kStateFramebuffer | kStateViewport | kStateRenderbuffer);
    GLuint framebuffer = 0, targets[2] = {0, 0};
    gl.GenRenderbuffers(2, targets);
    gl.BindRenderbuffer(GL_RENDERBUFFER, targets[0]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
    gl.BindRenderbuffer(GL_RENDERBUFFER, targets[1]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 1, 1);
    gl.GenFramebuffers(1, &framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, targets[0]);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, targets[1]);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
        gl.Viewport(0, 0, 1, 1);
        for (size_t i = 0; i < draws.size(); ++i) apply(ctx, draws[i], keys[i]);  // a failure is the frame's to report
    }
    gl.DeleteFramebuffers(1, &framebuffer);
    gl.DeleteRenderbuffers(2, targets);
}

}  // namespace

lc_result prepare_draws(lc_context* ctx, const lc_draw_desc* draws, uint32_t count) {
    DrawOptions options;
    options.shadow_map_as_rendered = true;
    options.pending_as_baked = true;
    HostVector<VariantKey> keys(ctx->allocator);
    HostVector<ResolvedDraw> resolved(ctx->allocator);
    // Room for every desc first: past this point nothing allocates but the
    // program cache, which says so itself.
    if (!keys.reserve(count) || !resolved.reserve(count)) {
        ctx->log.error("lc_prepare: out of memory: the resolved draws of %u descs (%zu bytes)", count,
                       ctx->allocator.failed_bytes);
        return LC_ERROR_OUT_OF_MEMORY;
    }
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
        resolved.push_back(draw);
        depth_pass = depth_pass || (draw.light && draw.light->shadow_map_size);
    }
    ctx->log = indexed.host;
    if (result != LC_OK) return result;

    {
        auto saved = ctx->guard("lc_prepare", kStateProgram);
        for (VariantKey key : keys) {
            const SurfaceProgram* program = nullptr;
            const lc_result r = ctx->programs.get(ctx->gl, ctx->log, key, &program);
            if (r == LC_ERROR_OUT_OF_MEMORY) return r;  // its line logged; what was built stays
            if (r != LC_OK) result = r;
        }
        if (depth_pass && !ctx->programs.depth(ctx->gl, ctx->log)) result = LC_ERROR_SHADER;
    }
    if (result == LC_OK) warm_up(ctx, resolved, keys);
    if (!ctx->check_gl_errors("lc_prepare") && result == LC_OK) result = LC_ERROR_GL;
    return result;
}

}  // namespace lc::detail
