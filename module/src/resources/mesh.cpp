// Meshes: the CPU copy, its bounds, the GL upload and the draw call.
#include "resources/mesh.h"

#include <glm/gtc/matrix_transform.hpp>

#include "gl/gl_texture.h"
#include "math/finite.h"

namespace lc::detail {

void Mesh::assign(const lc_mesh_desc& desc) {
    vertex_count = desc.vertex_count;
    // The bounding box's centre in double (exact for float corners); each
    // position minus it is exact in double and small, so its float loses
    // nothing that matters however far from the origin the mesh sits.
    glm::dvec3 lo(desc.positions[0], desc.positions[1], desc.positions[2]), hi = lo;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::dvec3 p(desc.positions[i * 3], desc.positions[i * 3 + 1], desc.positions[i * 3 + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    centre = 0.5 * (lo + hi);
    positions.resize(size_t(vertex_count) * 3);
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = float(double(desc.positions[i]) - centre[int(i % 3)]);
    normals.assign(desc.normals, desc.normals + size_t(desc.vertex_count) * 3);
    if (desc.texcoords) texcoords.assign(desc.texcoords, desc.texcoords + size_t(desc.vertex_count) * 2);
    if (desc.indices) indices.assign(desc.indices, desc.indices + desc.index_count);
    compute_bounds();
}

bool Mesh::upload(const GlApi& gl) {
    const GLsizeiptr position_bytes = GLsizeiptr(positions.size() * sizeof(float));
    const GLsizeiptr normal_bytes = GLsizeiptr(normals.size() * sizeof(float));
    const GLsizeiptr texcoord_bytes = GLsizeiptr(texcoords.size() * sizeof(float));

    gl.GenVertexArrays(1, &vertex_array);
    gl.BindVertexArray(vertex_array);  // ours, so the element binding below lands in it
    gl.GenBuffers(1, &vertex_buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, position_bytes + normal_bytes + texcoord_bytes, nullptr, GL_STATIC_DRAW);
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, position_bytes, positions.data());
    gl.BufferSubData(GL_ARRAY_BUFFER, position_bytes, normal_bytes, normals.data());
    gl.EnableVertexAttribArray(kAttribPosition);
    gl.VertexAttribPointer(kAttribPosition, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.EnableVertexAttribArray(kAttribNormal);
    gl.VertexAttribPointer(kAttribNormal, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(position_bytes));
    if (texcoord_bytes) {
        gl.BufferSubData(GL_ARRAY_BUFFER, position_bytes + normal_bytes, texcoord_bytes, texcoords.data());
        gl.EnableVertexAttribArray(kAttribTexcoord);
        gl.VertexAttribPointer(kAttribTexcoord, 2, GL_FLOAT, GL_FALSE, 0,
                               reinterpret_cast<const void*>(position_bytes + normal_bytes));
    }
    if (!indices.empty()) {
        gl.GenBuffers(1, &index_buffer);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(),
                      GL_STATIC_DRAW);
    }
    gl.BindVertexArray(0);
    if (drain_out_of_memory(gl)) {
        destroy_gl(gl);
        return false;
    }
    return true;
}

glm::dmat4 Mesh::model_matrix(const float host_model[16]) const {
    return model_or_identity(host_model) * glm::translate(glm::dmat4(1.0), centre);
}

void Mesh::destroy_gl(const GlApi& gl) {
    if (vertex_array) gl.DeleteVertexArrays(1, &vertex_array);
    if (vertex_buffer) gl.DeleteBuffers(1, &vertex_buffer);
    if (index_buffer) gl.DeleteBuffers(1, &index_buffer);
    forget_gl();
}

void Mesh::draw(const GlApi& gl) const {
    gl.BindVertexArray(vertex_array);
    if (indices.empty())
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(vertex_count));
    else
        gl.DrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
}

void Mesh::compute_bounds() {
    glm::vec3 lo(positions[0], positions[1], positions[2]), hi = lo;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::vec3 p(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    bound_centre = 0.5f * (lo + hi);
    bound_radius = 0.0f;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::vec3 p(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
        bound_radius = glm::max(bound_radius, glm::length(p - bound_centre));
    }
}

}  // namespace lc::detail
