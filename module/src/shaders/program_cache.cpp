#include "shaders/program_cache.h"

#include <algorithm>
#include <cstring>

#include "shaders/program_blob.h"

namespace lc::detail {

namespace {

// The info log of a shader or a program, through the matching pair of
// getters; a long one is cut, as the log line it goes into would cut it.
struct InfoLog {
    char text[1024] = {};
    const char* c_str() const { return text; }
};
template <typename GetLog>
InfoLog info_log(GLuint object, GetLog get_log) {
    InfoLog log;
    get_log(object, GLsizei(sizeof log.text), nullptr, log.text);
    return log;
}

GLuint compile(const GlApi& gl, const Logger& log, const char* name, ShaderStage stage, const char* const* strings,
               int count) {
    const GLuint shader = gl.CreateShader(stage == ShaderStage::kVertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    gl.ShaderSource(shader, count, strings, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        log.error("shader variant '%s': %s stage failed to compile: %s", name,
                  stage == ShaderStage::kVertex ? "vertex" : "fragment", info_log(shader, gl.GetShaderInfoLog).c_str());
        gl.DeleteShader(shader);
        return 0;
    }
    label_gl_object(gl, kGlDebugLabelShader, shader,
                    stage == ShaderStage::kVertex ? "vertex stage of" : "fragment stage of", name);
    return shader;
}
GLuint compile(const GlApi& gl, const Logger& log, const char* name, ShaderStage stage, const StageSource& source) {
    return compile(gl, log, name, stage, source.strings(), source.count());
}

// Links two compiled stages; the shader objects stay their owner's to delete.
GLuint link(const GlApi& gl, const Logger& log, const char* name, GLuint vertex, GLuint fragment) {
    const GLuint program = gl.CreateProgram();
    // Asked for before the link, so that lc_program_cache_save may get it out.
    if (gl.ProgramParameteri) gl.ProgramParameteri(program, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    gl.AttachShader(program, vertex);
    gl.AttachShader(program, fragment);
    gl.LinkProgram(program);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        log.error("shader variant '%s' failed to link: %s", name, info_log(program, gl.GetProgramInfoLog).c_str());
        gl.DeleteProgram(program);
        return 0;
    }
    label_gl_object(gl, kGlDebugLabelProgram, program, "program", name);
    return program;
}

// The text of a stage's strings, joined, into a running hash.
uint64_t hash_strings(const StageSource& source, uint64_t hash) {
    for (int i = 0; i < source.count(); ++i) hash = fnv1a(source.strings()[i], std::strlen(source.strings()[i]), hash);
    return hash;
}

// Room for `extra` more elements, grown as push_back grows it (doubling),
// so that inserting them afterwards cannot fail; the contents stay as they
// were either way.
template <typename T>
bool make_room(HostVector<T>* table, size_t extra) {
    size_t pushed = 0;
    bool ok = true;
    while (pushed < extra && (ok = table->push_back(T{}))) ++pushed;
    while (pushed--) table->pop_back();
    return ok;
}

// Inserts `slot` into `table`, kept sorted by `key`; the room was made first.
template <typename T, typename Key>
T* insert_sorted(HostVector<T>* table, T slot, Key key) {
    T* at =
        std::lower_bound(table->begin(), table->end(), slot, [&](const T& a, const T& b) { return key(a) < key(b); });
    const size_t index = size_t(at - table->begin());
    table->push_back(slot);
    std::rotate(table->begin() + index, table->end() - 1, table->end());
    return table->begin() + index;
}

// A fixed pass's blob kind, and back.
BlobProgramKind blob_kind(FixedPass pass) { return BlobProgramKind(uint32_t(pass) + 1); }
FixedPass fixed_pass_of(BlobProgramKind kind) { return FixedPass(uint32_t(kind) - 1); }

}  // namespace

uint64_t driver_hash(const GlApi& gl) {
    uint64_t hash = fnv1a(nullptr, 0);
    for (GLenum name : {GL_VENDOR, GL_RENDERER, GL_VERSION}) {
        const char* text = reinterpret_cast<const char*>(gl.GetString(name));
        if (!text) text = "";
        hash = fnv1a(text, std::strlen(text) + 1, hash);  // + 1: the NUL between strings
    }
    return hash;
}

uint64_t program_source_hash(BlobProgramKind kind, VariantKey key) {
    const auto stage_hash = [&](ShaderStage stage, uint64_t hash) {
        return kind == BlobProgramKind::kSurface ? hash_strings(StageSource(key, stage), hash)
                                                 : hash_strings(StageSource(fixed_pass_of(kind), stage), hash);
    };
    const uint64_t vertex = fnv1a("", 1, stage_hash(ShaderStage::kVertex, fnv1a(nullptr, 0)));  // the NUL between
    return stage_hash(ShaderStage::kFragment, vertex);
}

GLuint link_program(const GlApi& gl, const Logger& log, const char* name, const char* vertex_source,
                    const char* fragment_source) {
    const GLuint vertex = compile(gl, log, name, ShaderStage::kVertex, &vertex_source, 1);
    const GLuint fragment = vertex ? compile(gl, log, name, ShaderStage::kFragment, &fragment_source, 1) : 0;
    const GLuint program = fragment ? link(gl, log, name, vertex, fragment) : 0;
    if (vertex) gl.DeleteShader(vertex);
    if (fragment) gl.DeleteShader(fragment);
    return program;
}

ProgramCache::ProgramSlot* ProgramCache::find_program(VariantKey key) {
    ProgramSlot* at = std::lower_bound(programs_.begin(), programs_.end(), key,
                                       [](const ProgramSlot& slot, VariantKey k) { return slot.key < k; });
    return at != programs_.end() && at->key == key ? at : nullptr;
}

void ProgramCache::insert(ProgramSlot slot) {
    insert_sorted(&programs_, slot, [](const ProgramSlot& s) { return s.key; });
}

GLuint ProgramCache::stage(const GlApi& gl, const Logger& log, VariantKey key, ShaderStage stage) {
    const uint64_t entry = stage_entry(key, stage);
    const StageSlot* at = std::lower_bound(stages_.begin(), stages_.end(), entry,
                                           [](const StageSlot& slot, uint64_t e) { return slot.entry < e; });
    if (at != stages_.end() && at->entry == entry) return at->shader;
    const GLuint shader = compile(gl, log, variant_name(key).c_str(), stage, StageSource(key, stage));
    ++counters_.shaders_compiled;
    insert_sorted(&stages_, StageSlot{entry, shader}, [](const StageSlot& s) { return s.entry; });
    return shader;
}

size_t ProgramCache::compiled_stage_count(ShaderStage stage) const {
    size_t count = 0;
    for (const StageSlot& slot : stages_) count += (slot.entry >> 32) == uint64_t(stage == ShaderStage::kFragment);
    return count;
}

lc_result ProgramCache::get(const GlApi& gl, const Logger& log, VariantKey key, const SurfaceProgram** out) {
    *out = nullptr;
    if (const ProgramSlot* found = find_program(key)) {
        if (found->failed) return LC_ERROR_SHADER;
        *out = &found->surface;
        return LC_OK;
    }
    // Room for the program and its two stages before any GL work: a refusal
    // then leaves the cache as it was, and nothing built is thrown away.
    if (!make_room(&programs_, 1) || !make_room(&stages_, 2)) {
        log.error("shader variant '%s': out of memory: the program cache's room for it (%zu bytes)",
                  variant_name(key).c_str(), programs_.allocator().failed_bytes);
        return LC_ERROR_OUT_OF_MEMORY;
    }
    const GLuint vertex = stage(gl, log, key, ShaderStage::kVertex);
    const GLuint fragment = vertex ? stage(gl, log, key, ShaderStage::kFragment) : 0;
    const GLuint program = fragment ? link(gl, log, variant_name(key).c_str(), vertex, fragment) : 0;
    if (fragment) ++counters_.programs_linked;
    ProgramSlot slot{key, SurfaceProgram{program}, program == 0};
    insert(slot);
    if (!program) return LC_ERROR_SHADER;
    bind_blocks_and_samplers(gl, program);
    log.info("built shader variant '%s'", variant_name(key).c_str());
    *out = &find_program(key)->surface;
    return LC_OK;
}

void ProgramCache::bind_blocks_and_samplers(const GlApi& gl, GLuint program) {
    // Each block the variant declares to its fixed point, each sampler to its
    // unit. The caller's state guard covers the program switch.
    for (const UniformBlockInfo& block : kUniformBlocks) {
        const GLuint index = gl.GetUniformBlockIndex(program, block.glsl_name);
        if (index != GL_INVALID_INDEX) gl.UniformBlockBinding(program, index, block.binding);
    }
    gl.UseProgram(program);
    for (const SamplerUniform& sampler : kSamplerUniforms) {
        const GLint location = gl.GetUniformLocation(program, sampler.name);
        if (location >= 0) gl.Uniform1i(location, sampler.unit);
    }
}

void ProgramCache::build_fixed(const GlApi& gl, const Logger& log, FixedPass pass) {
    if (fixed_tried_[int(pass)]) return;
    fixed_tried_[int(pass)] = true;
    const char* name = fixed_pass(pass).name;
    const GLuint vertex = compile(gl, log, name, ShaderStage::kVertex, StageSource(pass, ShaderStage::kVertex));
    const GLuint fragment =
        vertex ? compile(gl, log, name, ShaderStage::kFragment, StageSource(pass, ShaderStage::kFragment)) : 0;
    const GLuint program = fragment ? link(gl, log, name, vertex, fragment) : 0;
    counters_.shaders_compiled += vertex ? 2 : 1;  // the fragment stage only after the vertex one
    if (fragment) ++counters_.programs_linked;
    if (vertex) gl.DeleteShader(vertex);
    if (fragment) gl.DeleteShader(fragment);
    if (!program) return;
    adopt_fixed(gl, pass, program);
    log.info("built the %s program", name);
}

void ProgramCache::adopt_fixed(const GlApi& gl, FixedPass pass, GLuint program) {
    fixed_tried_[int(pass)] = true;
    const auto location = [&](const char* uniform) { return gl.GetUniformLocation(program, uniform); };
    if (pass == FixedPass::kShadowDepth) {
        depth_ = {program, location("u_model_to_light_clip")};
        return;
    }
    if (pass == FixedPass::kBackFaces) {
        back_faces_ = {program, location("u_model_to_clip"), location("u_normal_matrix")};
        return;
    }
    filter_lobe_ = {program,
                    location("u_source"),
                    location("u_faces"),
                    location("u_target_face"),
                    location("u_target_size"),
                    location("u_source_size"),
                    location("u_radius"),
                    location("u_sin_radius"),
                    location("u_max_chord2"),
                    location("u_lobe")};
}

const DepthProgram* ProgramCache::depth(const GlApi& gl, const Logger& log) {
    build_fixed(gl, log, FixedPass::kShadowDepth);
    return depth_.program ? &depth_ : nullptr;
}

const FilterLobeProgram* ProgramCache::filter_lobe(const GlApi& gl, const Logger& log) {
    build_fixed(gl, log, FixedPass::kFilterLobe);
    return filter_lobe_.program ? &filter_lobe_ : nullptr;
}

const BackFaceProgram* ProgramCache::back_faces(const GlApi& gl, const Logger& log) {
    build_fixed(gl, log, FixedPass::kBackFaces);
    return back_faces_.program ? &back_faces_ : nullptr;
}

uint32_t ProgramCache::program_count() const {
    uint32_t count = 0;
    for (int pass = 0; pass < kFixedPassCount; ++pass) count += fixed_program(FixedPass(pass)) ? 1 : 0;
    for (const ProgramSlot& slot : programs_) count += slot.surface.program ? 1 : 0;
    return count;
}

lc_result ProgramCache::save_binaries(const GlApi& gl, const Logger& log, uint64_t driver_hash, HostBuffer* out) const {
    out->reset();
    if (!has_program_binaries(gl)) return LC_OK;
    const HostAllocator& allocator = programs_.allocator();
    // Each program's binary, then the blob of them all.
    HostVector<BlobEntry> entries(allocator);
    HostVector<HostBuffer> binaries(allocator);
    const size_t most = programs_.size() + kFixedPassCount;  // the fixed passes too
    bool ok = entries.reserve(most) && binaries.reserve(most);
    auto add = [&](BlobProgramKind kind, VariantKey key, GLuint program) {
        GLint length = 0;
        gl.GetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
        if (!ok || length <= 0) return;  // the driver keeps this one to itself: it is compiled next time
        HostBuffer bytes;
        ok = bytes.allocate(allocator, size_t(length));
        if (!ok) return;
        GLenum format = 0;
        GLsizei written = 0;
        gl.GetProgramBinary(program, length, &written, &format, bytes.data());
        if (written <= 0) return;
        entries.push_back(
            BlobEntry{kind, key, format, program_source_hash(kind, key), bytes.data(), uint32_t(written)});
        binaries.push_back(std::move(bytes));  // where the entry points, kept until the blob is written
    };
    for (const ProgramSlot& slot : programs_)
        if (slot.surface.program) add(BlobProgramKind::kSurface, slot.key, slot.surface.program);
    for (int pass = 0; pass < kFixedPassCount; ++pass)
        if (fixed_program(FixedPass(pass))) add(blob_kind(FixedPass(pass)), 0, fixed_program(FixedPass(pass)));
    ok = ok && write_program_blob(allocator, driver_hash, entries.data(), entries.size(), out);
    if (ok) return LC_OK;
    log.error("lc_program_cache_save: out of memory: the programs' binaries and their blob (%zu bytes)",
              allocator.failed_bytes);
    return LC_ERROR_OUT_OF_MEMORY;
}

bool ProgramCache::adopt_binary(const GlApi& gl, uint32_t kind, VariantKey key, GLenum format, const void* binary,
                                GLsizei length) {
    const GLuint program = gl.CreateProgram();
    gl.ProgramBinary(program, format, binary, length);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        gl.DeleteProgram(program);
        return false;
    }
    ++counters_.programs_loaded;
    const bool fixed = kind != uint32_t(BlobProgramKind::kSurface);
    const FixedPass pass = fixed_pass_of(BlobProgramKind(kind));
    label_gl_object(gl, kGlDebugLabelProgram, program, "program (from a binary)",
                    fixed ? fixed_pass(pass).name : variant_name(key).c_str());
    if (fixed) {
        adopt_fixed(gl, pass, program);
        return true;
    }
    insert(ProgramSlot{key, SurfaceProgram{program}, false});  // load_binaries made the room
    // A loaded program starts with its uniforms reset: the bindings again.
    bind_blocks_and_samplers(gl, program);
    return true;
}

lc_result ProgramCache::load_binaries(const GlApi& gl, const Logger& log, uint64_t driver_hash, const void* data,
                                      size_t size, uint32_t* loaded) {
    *loaded = 0;
    if (!has_program_binaries(gl)) {
        log.warning("lc_program_cache_load: the GL driver lists no program binary format; nothing loaded");
        return LC_OK;
    }
    const HostAllocator& allocator = programs_.allocator();
    HostVector<BlobEntry> entries(allocator);
    Reason why;
    lc_result read = read_program_blob(data, size, driver_hash, &entries, &why);
    // Room for every surface program of it before the driver sees any, so
    // that a refusal takes nothing.
    if (read == LC_OK && !make_room(&programs_, entries.size())) read = LC_ERROR_OUT_OF_MEMORY;
    if (read == LC_ERROR_OUT_OF_MEMORY) {
        log.error("lc_program_cache_load: out of memory: the table of the blob's programs (%zu bytes)",
                  allocator.failed_bytes);
        return LC_ERROR_OUT_OF_MEMORY;
    }
    bool whole = read == LC_OK;
    // Every entry is checked before the driver sees any: one of other sources
    // (another variant set) makes the whole blob stale.
    for (size_t i = 0; whole && i < entries.size(); ++i) {
        const BlobEntry& e = entries[i];
        if (e.kind == BlobProgramKind::kSurface && !is_valid_variant(e.key)) {
            why.set("entry %zu names no shader variant of this build", i);
            whole = false;
        } else if (e.source_hash != program_source_hash(e.kind, e.key)) {
            why.set("entry %zu was built from other shader sources", i);
            whole = false;
        }
    }
    if (!whole) {
        log.warning("lc_program_cache_load: blob rejected (%s); programs are compiled when needed", why.c_str());
        return LC_OK;
    }
    uint32_t refused = 0, held = 0;
    for (const BlobEntry& e : entries) {
        const bool fixed = e.kind != BlobProgramKind::kSurface;
        // A program built already stays: the blob's copy is not needed.
        if (fixed ? fixed_tried_[int(fixed_pass_of(e.kind))] : find_program(e.key) != nullptr) {
            ++held;
            continue;
        }
        if (adopt_binary(gl, uint32_t(e.kind), e.key, e.format, e.binary, GLsizei(e.length)))
            ++*loaded;
        else
            ++refused;
    }
    if (refused)
        log.warning("lc_program_cache_load: the driver refused %u of %zu programs; they are compiled when needed",
                    refused, entries.size());
    else
        log.info("lc_program_cache_load: %u programs loaded (%u built already)", *loaded, held);
    return LC_OK;
}

void ProgramCache::destroy(const GlApi& gl) {
    for (const ProgramSlot& slot : programs_)
        if (slot.surface.program) gl.DeleteProgram(slot.surface.program);
    for (int pass = 0; pass < kFixedPassCount; ++pass)
        if (fixed_program(FixedPass(pass))) gl.DeleteProgram(fixed_program(FixedPass(pass)));
    for (const StageSlot& slot : stages_)
        if (slot.shader) gl.DeleteShader(slot.shader);
    uniform_buffers.destroy(gl);
    forget();
}

}  // namespace lc::detail
