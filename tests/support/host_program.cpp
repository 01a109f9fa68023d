#include "support/host_program.h"

#include <gtest/gtest.h>

#include <vector>

#include "localcube/localcube.h"

namespace lc_test {
namespace {

GLuint host_stage(const lc::detail::GlApi& gl, GLenum type, const char* body) {
    const std::string text =
        std::string("#version 300 es\nprecision highp float;\n") + lc_shader_library_source() + "\n" + body;
    const char* source = text.c_str();
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return shader;
}

}  // namespace

GLuint host_program(const lc::detail::GlApi& gl, const char* vertex, const char* fragment) {
    const GLuint program = gl.CreateProgram();
    const GLuint stages[] = {host_stage(gl, GL_VERTEX_SHADER, vertex), host_stage(gl, GL_FRAGMENT_SHADER, fragment)};
    for (GLuint stage : stages) gl.AttachShader(program, stage);
    gl.LinkProgram(program);
    for (GLuint stage : stages) gl.DeleteShader(stage);  // freed with the program
    GLint linked = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    EXPECT_TRUE(linked) << log;
    if (linked) return program;
    gl.DeleteProgram(program);
    return 0;
}

HostMesh::HostMesh(const lc::detail::GlApi& gl, const lc_ref::Mesh& mesh) {
    gl.GenBuffers(2, buffers);
    gl.GenVertexArrays(1, &vertex_array);
    gl.BindVertexArray(vertex_array);
    std::vector<float> vertices;  // interleaved position, normal: the host's own layout
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        for (const glm::vec3& v : {mesh.positions[i], mesh.normals[i]})
            vertices.insert(vertices.end(), {v.x, v.y, v.z});
    gl.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)), mesh.indices.data(),
                  GL_STATIC_DRAW);
    count = GLsizei(mesh.indices.size());
    gl.BindVertexArray(0);
}

void HostMesh::draw(const lc::detail::GlApi& gl) const {
    gl.BindVertexArray(vertex_array);
    gl.DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
}

void HostMesh::destroy(const lc::detail::GlApi& gl) {
    gl.BindVertexArray(0);
    gl.DeleteVertexArrays(1, &vertex_array);
    gl.DeleteBuffers(2, buffers);
}

}  // namespace lc_test
