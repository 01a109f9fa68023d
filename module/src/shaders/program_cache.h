// Linked programs, one per variant key: linked the first time a draw (or
// lc_prepare) needs them, or taken from a program-binary blob. Compiled
// stages are cached per stage key: variants that differ only in bits one
// stage ignores share that stage (all_variants() needs far fewer
// vertex stages than programs). A variant that failed is remembered, so a
// broken shader is reported once instead of being recompiled every frame.
// Its tables are sorted arrays in the host's memory (tens of programs: a
// binary search per draw), grown before any GL work, so that a refusal
// leaves the cache as it was.
#pragma once

#include "core/host_memory.h"
#include "core/log.h"
#include "gl/gl_api.h"
#include "shaders/program_blob.h"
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

// Solid glass's back-face pass (back_faces.vert/.frag).
struct BackFaceProgram {
    GLuint program = 0;
    GLint model_to_clip = -1, normal_matrix = -1;
};

// The GPU mip filter's lobe (filter_lobe.vert/.frag): its uniforms'
// locations; the sampler and the face table are set by the pass.
struct FilterLobeProgram {
    GLuint program = 0;
    GLint source = -1, faces = -1, target_face = -1, target_size = -1, source_size = -1, radius = -1;
    GLint sin_radius = -1, max_chord2 = -1, lobe = -1;
};

class ProgramCache {
public:
    // Its tables' memory comes from `allocator`, which outlives the cache.
    explicit ProgramCache(const HostAllocator& allocator = default_host_allocator())
        : programs_(allocator), stages_(allocator) {}

    // The program of `key` in *out (valid until the next call that builds
    // or loads one), building it if needed. LC_ERROR_SHADER (an error logged
    // on first failure) if it does not compile or link; LC_ERROR_OUT_OF_MEMORY
    // (one line, the cache as it was) if the room for it is refused.
    lc_result get(const GlApi& gl, const Logger& log, VariantKey key, const SurfaceProgram** out);

    // The depth pass program, built on first use; nullptr if it fails.
    const DepthProgram* depth(const GlApi& gl, const Logger& log);
    // The GPU mip filter's program, built on first use; nullptr if it fails
    // (its one error line logged the first time).
    const FilterLobeProgram* filter_lobe(const GlApi& gl, const Logger& log);
    // Solid glass's back-face pass program, built on first use; nullptr if it fails.
    const BackFaceProgram* back_faces(const GlApi& gl, const Logger& log);

    // Deletes every program and uniform buffer (the context must be current).
    void destroy(const GlApi& gl);
    // The blob of every program built so far (lc_program_cache_save), for the
    // driver of `driver_hash`, into *out (from the cache's allocator);
    // programs the driver will not give out are left out. Empty, with no GL
    // call, if the driver lists no binary format. LC_ERROR_OUT_OF_MEMORY
    // (one line, `out` empty) if the blob's memory is refused.
    lc_result save_binaries(const GlApi& gl, const Logger& log, uint64_t driver_hash, HostBuffer* out) const;
    // Takes the programs of a blob save_binaries wrote (lc_program_cache_load),
    // each one a program no draw needs to build; a blob that is not whole, of
    // this version and driver and these sources is rejected before the driver
    // sees any of it. Logs one warning if the blob, or a program of it, is
    // refused, else one info line; *loaded is how many programs it took.
    // LC_ERROR_OUT_OF_MEMORY (one line, nothing taken) if the room for its
    // programs is refused; LC_OK otherwise.
    lc_result load_binaries(const GlApi& gl, const Logger& log, uint64_t driver_hash, const void* data, size_t size,
                            uint32_t* loaded);

    // Forgets every program and uniform buffer without GL calls (context lost).
    void forget() {
        programs_.clear();
        stages_.clear();
        depth_ = {};
        filter_lobe_ = {};
        back_faces_ = {};
        for (bool& tried : fixed_tried_) tried = false;
        uniform_buffers.forget();
    }

    // The buffers behind the surface programs' blocks; they live and die
    // with the programs that read them.
    UniformBuffers uniform_buffers;

    // Surface variants built (or failed) so far, plus each fixed pass once built.
    size_t built_count() const {
        size_t count = programs_.size();
        for (bool tried : fixed_tried_) count += tried ? 1 : 0;
        return count;
    }
    // Distinct surface stages compiled (or failed) so far.
    size_t compiled_stage_count(ShaderStage stage) const;

    // What was built since the context was made: lc_context_get_stats.
    struct Counters {
        uint32_t shaders_compiled = 0;  // glCompileShader calls
        uint32_t programs_linked = 0;   // programs linked from compiled stages
        uint32_t programs_loaded = 0;   // programs taken from a blob (glProgramBinary)
    };
    const Counters& counters() const { return counters_; }
    // Programs held now: surface variants and the fixed passes, however they were made.
    uint32_t program_count() const;

private:
    // A surface variant built (or failed), in programs_ sorted by key.
    struct ProgramSlot {
        VariantKey key = 0;
        SurfaceProgram surface;
        bool failed = false;
    };
    // A compiled stage (0 if it failed), in stages_ sorted by stage_entry().
    struct StageSlot {
        uint64_t entry = 0;
        GLuint shader = 0;
    };
    ProgramSlot* find_program(VariantKey key);
    // Inserts in key order; the room was made first (make_room), so it cannot fail.
    void insert(ProgramSlot slot);
    // The compiled stage of a stage key, 0 if it failed; see stage_entry().
    // stages_ has room for it.
    GLuint stage(const GlApi& gl, const Logger& log, VariantKey key, ShaderStage stage);
    static uint64_t stage_entry(VariantKey key, ShaderStage stage) {
        return uint64_t(stage_key(key, stage)) | (uint64_t(stage == ShaderStage::kFragment) << 32);
    }

    // A linked (or loaded) surface program's fixed block points and sampler units.
    static void bind_blocks_and_samplers(const GlApi& gl, GLuint program);
    // Takes one checked blob entry's binary; false if the driver refuses it.
    bool adopt_binary(const GlApi& gl, uint32_t kind, VariantKey key, GLenum format, const void* binary,
                      GLsizei length);

    // A fixed pass's program (0 until built or loaded, or if it failed).
    GLuint fixed_program(FixedPass pass) const {
        switch (pass) {
            case FixedPass::kShadowDepth: return depth_.program;
            case FixedPass::kFilterLobe: return filter_lobe_.program;
            case FixedPass::kBackFaces: return back_faces_.program;
        }
        return 0;
    }
    // Builds a fixed pass's program the first time it is asked for.
    void build_fixed(const GlApi& gl, const Logger& log, FixedPass pass);
    // Takes a fixed pass's program (built or loaded) and finds its uniforms.
    void adopt_fixed(const GlApi& gl, FixedPass pass, GLuint program);

    HostVector<ProgramSlot> programs_;
    Counters counters_;
    HostVector<StageSlot> stages_;
    DepthProgram depth_;
    FilterLobeProgram filter_lobe_;
    BackFaceProgram back_faces_;
    bool fixed_tried_[kFixedPassCount] = {};  // built (or failed) or loaded, by FixedPass
};

// The hash of the GL driver's vendor, renderer and version strings: a blob
// written under another driver (or another version of it) is stale.
uint64_t driver_hash(const GlApi& gl);

// The hash of the GLSL a program is built from (both stages: the surface
// variant `key`'s, or a fixed pass's): a blob entry built from other
// sources is stale.
uint64_t program_source_hash(BlobProgramKind kind, VariantKey key);

// Compiles and links a program of two stages' sources. Returns 0 and logs
// `name` (what the log calls the variant) and the driver's info log on failure.
GLuint link_program(const GlApi& gl, const Logger& log, const char* name, const char* vertex_source,
                    const char* fragment_source);

}  // namespace lc::detail
