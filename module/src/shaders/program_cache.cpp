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
                  stage == ShaderStage::kVertex ? "vertex" : "fragment", info_log(shader, gl.GetShaderiv, gl.GetShaderInfoLog).c_str());
        gl.DeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

GLuint build_program(const GlApi& gl, const Logger& log, VariantKey key) {
    return link_program(gl, log, variant_name(key).c_str(), variant_source(key, ShaderStage::kVertex),
                        variant_source(key, ShaderStage::kFragment));
}

GLuint link_program(const GlApi& gl, const Logger& log, const char* name, const std::string& vertex_source,
                    const std::string& fragment_source) {
    const GLuint vertex = compile(gl, log, name, ShaderStage::kVertex, vertex_source);
    const GLuint fragment = vertex ? compile(gl, log, name, ShaderStage::kFragment, fragment_source) : 0;
    if (!fragment) {
        if (vertex) gl.DeleteShader(vertex);
        return 0;
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, vertex);
    gl.AttachShader(program, fragment);
    gl.LinkProgram(program);
    // The program keeps the compiled stages alive as long as it needs them.
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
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

const SurfaceProgram* ProgramCache::get(const GlApi& gl, const Logger& log, VariantKey key) {
    auto found = programs_.find(key);
    if (found != programs_.end()) return found->second.failed ? nullptr : &found->second.surface;

    Entry& entry = programs_[key];
    const GLuint program = build_program(gl, log, key);
    if (!program) {
        entry.failed = true;
        return nullptr;
    }
    SurfaceProgram& p = entry.surface;
    p.program = program;
    auto location = [&](const char* name) { return gl.GetUniformLocation(program, name); };
    p.model_view_projection = location("u_model_view_projection");
    p.model_to_camera = location("u_model_to_camera");
    p.model_to_probe = location("u_model_to_probe");
    p.normal_matrix = location("u_normal_matrix");
    p.base_color = location("u_base_color");
    p.base_texture = location("u_base_texture");
    p.alpha = location("u_alpha");
    p.environment = location("u_environment");
    p.reflectivity = location("u_reflectivity");
    p.environment_lod = location("u_environment_lod");
    p.ior = location("u_ior");
    p.box_min = location("u_box_min");
    p.box_max = location("u_box_max");
    p.box_axis_scale = location("u_box_axis_scale");
    p.box_clamp_min = location("u_box_clamp_min");
    p.box_clamp_max = location("u_box_clamp_max");
    p.debug_output = location("u_debug_output");
    log.info("built shader variant '%s'", variant_name(key).c_str());
    return &p;
}

void ProgramCache::destroy(const GlApi& gl) {
    for (auto& [key, entry] : programs_)
        if (entry.surface.program) gl.DeleteProgram(entry.surface.program);
    programs_.clear();
}

}  // namespace lc::detail
