#include "shaders/program_cache.h"

#include <string>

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
    return shader;
}

// Links two compiled stages; the shader objects stay their owner's to delete.
GLuint link(const GlApi& gl, const Logger& log, const char* name, GLuint vertex, GLuint fragment) {
    const GLuint program = gl.CreateProgram();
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
    return program;
}

}  // namespace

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
    if (added) entry->second = compile(gl, log, variant_name(key).c_str(), stage, variant_source(key, stage));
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
    if (!program) {
        entry.failed = true;
        return nullptr;
    }
    SurfaceProgram& p = entry.surface;
    p.program = program;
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
    log.info("built shader variant '%s'", variant_name(key).c_str());
    return &p;
}

const DepthProgram* ProgramCache::depth(const GlApi& gl, const Logger& log) {
    if (!depth_.tried) {
        depth_.tried = true;
        const std::string header = "#version 300 es\nprecision highp float;\n";
        depth_.program.program = link_program(gl, log, "shadow depth", header + embedded_shader("shadow_depth.vert"),
                                              header + embedded_shader("shadow_depth.frag"));
        if (depth_.program.program) {
            depth_.program.model_to_light_clip = gl.GetUniformLocation(depth_.program.program, "u_model_to_light_clip");
            log.info("built the shadow depth program");
        }
    }
    return depth_.program.program ? &depth_.program : nullptr;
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
