// Linked programs, one per variant key, built the first time a draw needs
// them, from compiled stages cached per stage key: variants that differ only
// in bits one stage ignores share that stage (all_variants() needs far fewer
// vertex stages than programs). A variant that failed is remembered, so a
// broken shader is reported once instead of being recompiled every frame.
#pragma once

#include <string>
#include <unordered_map>

#include "core/log.h"
#include "gl/gl_api.h"
#include "shaders/shader_library.h"
#include "shaders/uniform_blocks.h"

namespace lc::detail {

// A linked surface variant. Its uniforms are the blocks of uniform_blocks.h,
// bound to their fixed points when it was built, and its samplers are set to
// their fixed units then too: a draw only binds buffers and textures.
struct SurfaceProgram {
    GLuint program = 0;
};

// The shadow-map depth pass (shadow_depth.vert/.frag).
struct DepthProgram {
    GLuint program = 0;
    GLint model_to_light_clip = -1;
};

class ProgramCache {
public:
    // The program of `key`, building it if needed; nullptr (and an error
    // logged on first failure) if it does not compile or link.
    const SurfaceProgram* get(const GlApi& gl, const Logger& log, VariantKey key);

    // The depth pass program, built on first use; nullptr if it fails.
    const DepthProgram* depth(const GlApi& gl, const Logger& log);

    // Deletes every program and uniform buffer (the context must be current).
    void destroy(const GlApi& gl);
    // Forgets every program and uniform buffer without GL calls (context lost).
    void forget() {
        programs_.clear();
        stages_.clear();
        depth_ = {};
        uniform_buffers.forget();
    }

    // The buffers behind the surface programs' blocks; they live and die
    // with the programs that read them.
    UniformBuffers uniform_buffers;

    // Surface variants built (or failed) so far, plus the depth pass once built.
    size_t built_count() const { return programs_.size() + (depth_.tried ? 1 : 0); }
    // Distinct surface stages compiled (or failed) so far.
    size_t compiled_stage_count(ShaderStage stage) const;

private:
    struct Entry {
        SurfaceProgram surface;
        bool failed = false;
    };
    // The compiled stage of a stage key, 0 if it failed; see stage_entry().
    GLuint stage(const GlApi& gl, const Logger& log, VariantKey key, ShaderStage stage);
    static uint64_t stage_entry(VariantKey key, ShaderStage stage) {
        return uint64_t(stage_key(key, stage)) | (uint64_t(stage == ShaderStage::kFragment) << 32);
    }

    std::unordered_map<VariantKey, Entry> programs_;
    std::unordered_map<uint64_t, GLuint> stages_;
    struct {
        DepthProgram program;
        bool tried = false;
    } depth_;
};

// Compiles and links a program of two stages' sources. Returns 0 and logs
// `name` (what the log calls the variant) and the driver's info log on failure.
GLuint link_program(const GlApi& gl, const Logger& log, const char* name, const std::string& vertex_source,
                    const std::string& fragment_source);

}  // namespace lc::detail
