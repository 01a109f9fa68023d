// lc_mesh_*: validation, CPU copy, GL upload.
#include <cmath>

#include "context.h"
#include "math/finite.h"

namespace lc::detail {

bool drain_out_of_memory(const GlApi& gl) {
    bool oom = false;
    for (GLenum error; (error = gl.GetError()) != GL_NO_ERROR;) oom |= error == GL_OUT_OF_MEMORY;
    return oom;
}

bool Mesh::upload(const GlApi& gl) {
    drain_out_of_memory(gl);  // start from a clean error state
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

void Mesh::destroy_gl(const GlApi& gl) {
    if (vertex_array) gl.DeleteVertexArrays(1, &vertex_array);
    if (vertex_buffer) gl.DeleteBuffers(1, &vertex_buffer);
    if (index_buffer) gl.DeleteBuffers(1, &index_buffer);
    forget_gl();
}

namespace {

lc_result validate(const Logger& log, const lc_mesh_desc& d, const char* label) {
    auto fail = [&](const char* why) {
        log.error("lc_mesh_create(%s): %s", label, why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (!d.positions) return fail("positions is NULL");
    if (!d.normals) return fail("normals is NULL");
    if (d.vertex_count == 0) return fail("vertex_count is 0");
    // Keep every byte count well inside GLsizeiptr and the pool's memory budget.
    if (d.vertex_count > (1u << 26)) return fail("vertex_count is over 2^26");
    if (!finite(d.positions, size_t(d.vertex_count) * 3)) return fail("a position is NaN or infinite");
    if (!finite(d.normals, size_t(d.vertex_count) * 3)) return fail("a normal is NaN or infinite");
    if (d.texcoords && !finite(d.texcoords, size_t(d.vertex_count) * 2)) return fail("a texcoord is NaN or infinite");
    if (d.indices) {
        if (d.index_count == 0 || d.index_count % 3) return fail("index_count is not a positive multiple of 3");
        if (d.index_count > (1u << 28)) return fail("index_count is over 2^28");
        for (uint32_t i = 0; i < d.index_count; ++i) {
            if (d.indices[i] >= d.vertex_count) {
                log.error("lc_mesh_create(%s): index %u at position %u is out of range (vertex_count %u)", label,
                          d.indices[i], i, d.vertex_count);
                return LC_ERROR_INVALID_ARGUMENT;
            }
        }
    } else {
        if (d.index_count) return fail("index_count is set but indices is NULL");
        if (d.vertex_count % 3) return fail("non-indexed vertex_count is not a multiple of 3");
    }
    return LC_OK;
}

}  // namespace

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

using namespace lc::detail;

extern "C" LC_API lc_result lc_mesh_create(lc_context* ctx, const lc_mesh_desc* desc, lc_mesh* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_mesh_create", true)) return r;
    const char* label = desc->label ? desc->label : "mesh";
    if (lc_result r = validate(ctx->log, *desc, label)) return r;
    if (!pool_has_room(ctx, ctx->meshes, "lc_mesh_create", label, "meshes")) return LC_ERROR_LIMIT_REACHED;

    auto mesh = std::make_unique<Mesh>();
    mesh->label = label;
    mesh->vertex_count = desc->vertex_count;
    mesh->positions.assign(desc->positions, desc->positions + size_t(desc->vertex_count) * 3);
    mesh->normals.assign(desc->normals, desc->normals + size_t(desc->vertex_count) * 3);
    if (desc->texcoords) mesh->texcoords.assign(desc->texcoords, desc->texcoords + size_t(desc->vertex_count) * 2);
    if (desc->indices) mesh->indices.assign(desc->indices, desc->indices + desc->index_count);
    mesh->compute_bounds();

    {
        auto saved = ctx->guard(kStateVertexArray);
        if (!mesh->upload(ctx->gl)) {
            ctx->log.error("lc_mesh_create(%s): GL out of memory", label);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors("lc_mesh_create");
    out->id = ctx->meshes.insert(std::move(mesh));
    return LC_OK;
}

extern "C" LC_API lc_result lc_mesh_destroy(lc_context* ctx, lc_mesh mesh) {
    return destroy_object(ctx, &lc_context::meshes, mesh.id, "lc_mesh_destroy", "mesh");
}
