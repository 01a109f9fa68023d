#include "shaders/program_cache.h"

#include <string>

#include "shaders/program_blob.h"

namespace lc::detail {

namespace {

// The info log of a shader or a program, through the matching pair of getters.
template <typename GetIv, typename GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
    GLint length = 0;
    get_iv(object, GL_INFO_LOG_LENGTH, &length);
    std::string text(size_t(length > 1 ? length : 1), '\0');
    get_log(object, GLsizei(text.size()), nullptr, &text[0]);
    return text.c_str();
}

GLuint compile(const GlApi& gl, const Logger& log, const char* name, ShaderStage stage, const std::string& source) {
    const char* text = source.c_str();
    const GLuint shader = gl.CreateShader(stage == ShaderStage::kVertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER);
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        log.error("shader variant '%s': %s stage failed to compile: %s", name,
                  stage == ShaderStage::kVertex ? "vertex" : "fragment",
                  info_log(shader, gl.GetShaderiv, gl.GetShaderInfoLog).c_str());
        gl.DeleteShader(shader);
        return 0;
    }
    label_gl_object(gl, kGlDebugLabelShader, shader,
                    stage == ShaderStage::kVertex ? "vertex stage of" : "fragment stage of", name);
    return shader;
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
        log.error("shader variant '%s' failed to link: %s", name,
                  info_log(program, gl.GetProgramiv, gl.GetProgramInfoLog).c_str());
        gl.DeleteProgram(program);
        return 0;
    }
    label_gl_object(gl, kGlDebugLabelProgram, program, "program", name);
    return program;
}

// The shadow depth pass's two stages.
const std::string kDepthHeader = "#version 300 es\nprecision highp float;\n";
std::string depth_source(ShaderStage stage) {
    return kDepthHeader + embedded_shader(stage == ShaderStage::kVertex ? "shadow_depth.vert" : "shadow_depth.frag");
}

}  // namespace

uint64_t driver_hash(const GlApi& gl) {
    uint64_t hash = fnv1a(nullptr, 0);
    for (GLenum name : {GL_VENDOR, GL_RENDERER, GL_VERSION}) {
        const char* text = reinterpret_cast<const char*>(gl.GetString(name));
        const std::string value = text ? text : "";
        hash = fnv1a(value.c_str(), value.size() + 1, hash);  // + 1: the NUL between strings
    }
    return hash;
}

uint64_t program_source_hash(bool depth, VariantKey key) {
    const std::string vertex = depth ? depth_source(ShaderStage::kVertex) : variant_source(key, ShaderStage::kVertex);
    const std::string fragment =
        depth ? depth_source(ShaderStage::kFragment) : variant_source(key, ShaderStage::kFragment);
    return fnv1a(fragment.data(), fragment.size(), fnv1a(vertex.data(), vertex.size() + 1));  // + 1: the NUL between
}

GLuint link_program(const GlApi& gl, const Logger& log, const char* name, const std::string& vertex_source,
                    const std::string& fragment_source) {
    const GLuint vertex = compile(gl, log, name, ShaderStage::kVertex, vertex_source);
    const GLuint fragment = vertex ? compile(gl, log, name, ShaderStage::kFragment, fragment_source) : 0;
    const GLuint program = fragment ? link(gl, log, name, vertex, fragment) : 0;
    if (vertex) gl.DeleteShader(vertex);
    if (fragment) gl.DeleteShader(fragment);
    return program;
}

GLuint ProgramCache::stage(const GlApi& gl, const Logger& log, VariantKey key, ShaderStage stage) {
    auto [entry, added] = stages_.try_emplace(stage_entry(key, stage), 0);
    if (added) {
        entry->second = compile(gl, log, variant_name(key).c_str(), stage, variant_source(key, stage));
        ++counters_.shaders_compiled;
    }
    return entry->second;
}

size_t ProgramCache::compiled_stage_count(ShaderStage stage) const {
    size_t count = 0;
    for (const auto& [entry, shader] : stages_) count += (entry >> 32) == uint64_t(stage == ShaderStage::kFragment);
    return count;
}

const SurfaceProgram* ProgramCache::get(const GlApi& gl, const Logger& log, VariantKey key) {
    auto found = programs_.find(key);
    if (found != programs_.end()) return found->second.failed ? nullptr : &found->second.surface;

    Entry& entry = programs_[key];
    const GLuint vertex = stage(gl, log, key, ShaderStage::kVertex);
    const GLuint fragment = vertex ? stage(gl, log, key, ShaderStage::kFragment) : 0;
    const GLuint program = fragment ? link(gl, log, variant_name(key).c_str(), vertex, fragment) : 0;
    if (fragment) ++counters_.programs_linked;
    if (!program) {
        entry.failed = true;
        return nullptr;
    }
    entry.surface.program = program;
    bind_blocks_and_samplers(gl, program);
    log.info("built shader variant '%s'", variant_name(key).c_str());
    return &entry.surface;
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

const DepthProgram* ProgramCache::depth(const GlApi& gl, const Logger& log) {
    if (!depth_.tried) {
        depth_.tried = true;
        const GLuint vertex =
            compile(gl, log, "shadow depth", ShaderStage::kVertex, depth_source(ShaderStage::kVertex));
        const GLuint fragment =
            vertex ? compile(gl, log, "shadow depth", ShaderStage::kFragment, depth_source(ShaderStage::kFragment)) : 0;
        depth_.program.program = fragment ? link(gl, log, "shadow depth", vertex, fragment) : 0;
        counters_.shaders_compiled += vertex ? 2 : 1;  // the fragment stage only after the vertex one
        if (fragment) ++counters_.programs_linked;
        if (vertex) gl.DeleteShader(vertex);
        if (fragment) gl.DeleteShader(fragment);
        if (depth_.program.program) {
            depth_.program.model_to_light_clip = gl.GetUniformLocation(depth_.program.program, "u_model_to_light_clip");
            log.info("built the shadow depth program");
        }
    }
    return depth_.program.program ? &depth_.program : nullptr;
}

uint32_t ProgramCache::program_count() const {
    uint32_t count = depth_.program.program ? 1 : 0;
    for (const auto& [key, entry] : programs_) count += entry.surface.program ? 1 : 0;
    return count;
}

std::vector<uint8_t> ProgramCache::save_binaries(const GlApi& gl, uint64_t driver_hash) const {
    if (!has_program_binaries(gl)) return {};
    struct Binary {
        BlobEntry entry;
        std::vector<uint8_t> bytes;
    };
    std::vector<Binary> binaries;
    auto add = [&](BlobProgramKind kind, VariantKey key, GLuint program) {
        GLint length = 0;
        gl.GetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
        if (length <= 0) return;  // the driver keeps this one to itself: it is compiled next time
        Binary b;
        b.bytes.resize(size_t(length));
        GLenum format = 0;
        GLsizei written = 0;
        gl.GetProgramBinary(program, length, &written, &format, b.bytes.data());
        if (written <= 0) return;
        b.entry = BlobEntry{
            kind, key, format, program_source_hash(kind == BlobProgramKind::kDepth, key), nullptr, uint32_t(written)};
        binaries.push_back(std::move(b));
    };
    for (const auto& [key, entry] : programs_)
        if (entry.surface.program) add(BlobProgramKind::kSurface, key, entry.surface.program);
    if (depth_.program.program) add(BlobProgramKind::kDepth, 0, depth_.program.program);
    std::vector<BlobEntry> entries;
    for (Binary& b : binaries) {
        b.entry.binary = b.bytes.data();
        entries.push_back(b.entry);
    }
    return write_program_blob(driver_hash, entries);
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
    label_gl_object(gl, kGlDebugLabelProgram, program, "program (from a binary)",
                    kind == uint32_t(BlobProgramKind::kDepth) ? "shadow depth" : variant_name(key).c_str());
    if (kind == uint32_t(BlobProgramKind::kDepth)) {
        depth_.tried = true;
        depth_.program.program = program;
        depth_.program.model_to_light_clip = gl.GetUniformLocation(program, "u_model_to_light_clip");
        return true;
    }
    Entry& entry = programs_[key];
    entry.surface.program = program;
    // A loaded program starts with its uniforms reset: the bindings again.
    bind_blocks_and_samplers(gl, program);
    return true;
}

uint32_t ProgramCache::load_binaries(const GlApi& gl, const Logger& log, uint64_t driver_hash, const void* data,
                                     size_t size) {
    if (!has_program_binaries(gl)) {
        log.warning("lc_program_cache_load: the GL driver lists no program binary format; nothing loaded");
        return 0;
    }
    std::vector<BlobEntry> entries;
    std::string why;
    bool whole = read_program_blob(data, size, driver_hash, &entries, &why);
    // Every entry is checked before the driver sees any: one of other sources
    // (another variant set) makes the whole blob stale.
    for (size_t i = 0; whole && i < entries.size(); ++i) {
        const BlobEntry& e = entries[i];
        const bool depth = e.kind == BlobProgramKind::kDepth;
        if (!depth && !is_valid_variant(e.key)) {
            why = "entry " + std::to_string(i) + " names no shader variant of this build";
            whole = false;
        } else if (e.source_hash != program_source_hash(depth, e.key)) {
            why = "entry " + std::to_string(i) + " was built from other shader sources";
            whole = false;
        }
    }
    if (!whole) {
        log.warning("lc_program_cache_load: blob rejected (%s); programs are compiled when needed", why.c_str());
        return 0;
    }
    uint32_t loaded = 0, refused = 0, held = 0;
    for (const BlobEntry& e : entries) {
        const bool depth = e.kind == BlobProgramKind::kDepth;
        // A program built already stays: the blob's copy is not needed.
        if (depth ? depth_.tried : programs_.count(e.key) != 0) {
            ++held;
            continue;
        }
        if (adopt_binary(gl, uint32_t(e.kind), e.key, e.format, e.binary, GLsizei(e.length)))
            ++loaded;
        else
            ++refused;
    }
    if (refused)
        log.warning("lc_program_cache_load: the driver refused %u of %zu programs; they are compiled when needed",
                    refused, entries.size());
    else
        log.info("lc_program_cache_load: %u programs loaded (%u built already)", loaded, held);
    return loaded;
}

void ProgramCache::destroy(const GlApi& gl) {
    for (auto& [key, entry] : programs_)
        if (entry.surface.program) gl.DeleteProgram(entry.surface.program);
    if (depth_.program.program) gl.DeleteProgram(depth_.program.program);
    for (auto& [entry, shader] : stages_)
        if (shader) gl.DeleteShader(shader);
    uniform_buffers.destroy(gl);
    forget();
}

}  // namespace lc::detail
