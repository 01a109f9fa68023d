// Meshes: the CPU copy, its bounds, the GL upload and the draw call.
#include "resources/mesh.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "gl/gl_formats.h"
#include "gl/gl_texture.h"
#include "math/finite.h"

namespace lc::detail {

namespace {

// Normals shorter than this (in object space) are repaired: the shaders
// normalise them, and a zero one, or one whose squared length underflows,
// would give NaN.
constexpr double kShortestNormal = 1e-6;

bool too_short(const float* n) {
    const glm::dvec3 v(n[0], n[1], n[2]);
    return !(glm::dot(v, v) >= kShortestNormal * kShortestNormal);
}

}  // namespace

DescAttribute desc_attribute(const float* data, const lc_attribute_layout& layout, uint32_t value_bytes) {
    DescAttribute a;
    if (!data) return a;
    a.first = reinterpret_cast<const unsigned char*>(data) + layout.offset;
    a.stride = layout.stride ? layout.stride : value_bytes;
    return a;
}

uint32_t DescIndices::at(size_t i) const {
    const unsigned char* p = data + i * size;
    if (size == 1) return *p;
    if (size == 2) {
        uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    uint32_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

DescIndices desc_indices(const lc_mesh_desc& desc) {
    DescIndices d;
    if (desc.indices) {
        d.data = reinterpret_cast<const unsigned char*>(desc.indices);
        d.type = LC_INDEX_UINT32;
    } else if (desc.index_data) {
        d.data = static_cast<const unsigned char*>(desc.index_data);
        d.type = desc.index_type;
    }
    d.size = gl_index_type(d.type).size;
    return d;
}

bool Mesh::assign(const HostAllocator& allocator, const lc_mesh_desc& desc, NormalRepair* repaired) {
    vertex_count = desc.vertex_count;
    const DescIndices host_indices = desc_indices(desc);
    const size_t index_bytes = host_indices.data ? size_t(desc.index_count) * host_indices.size : 0;
    if (!positions.allocate(allocator, size_t(vertex_count) * 3) ||
        !normals.allocate(allocator, size_t(vertex_count) * 3) ||
        !texcoords.allocate(allocator, desc.texcoords ? size_t(vertex_count) * 2 : 0) ||
        !indices.assign(allocator, host_indices.data, index_bytes))
        return false;
    const DescAttribute host_positions = desc_attribute(desc.positions, desc.layout.position, kVec3Bytes);
    const DescAttribute host_normals = desc_attribute(desc.normals, desc.layout.normal, kVec3Bytes);
    const DescAttribute host_texcoords = desc_attribute(desc.texcoords, desc.layout.texcoord, kVec2Bytes);
    // The bounding box's centre in double (exact for float corners); each
    // position minus it is exact in double and small, so its float loses
    // nothing that matters however far from the origin the mesh sits.
    glm::dvec3 lo(host_positions.vec3(0)), hi = lo;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::dvec3 p(host_positions.vec3(i));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    centre = 0.5 * (lo + hi);
    for (size_t i = 0; i < vertex_count; ++i) {
        for (int c = 0; c < 3; ++c) {
            positions[i * 3 + size_t(c)] = float(double(host_positions.get(i, c)) - centre[c]);
            normals[i * 3 + size_t(c)] = host_normals.get(i, c);
        }
    }
    if (host_texcoords.first) {
        for (size_t i = 0; i < vertex_count; ++i)
            for (int c = 0; c < 2; ++c) texcoords[i * 2 + size_t(c)] = host_texcoords.get(i, c);
    }
    index_type = host_indices.data ? host_indices.type : LC_INDEX_NONE;
    index_count = host_indices.data ? desc.index_count : 0;
    compute_bounds();
    return repair_normals(allocator, repaired);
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
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size()), indices.data(), GL_STATIC_DRAW);
    }
    gl.BindVertexArray(0);
    if (drain_out_of_memory(gl)) {
        destroy_gl(gl);
        return false;
    }
    label_gl_object(gl, kGlDebugLabelVertexArray, vertex_array, "mesh", label.c_str());
    label_gl_object(gl, kGlDebugLabelBuffer, vertex_buffer, "mesh vertices", label.c_str());
    label_gl_object(gl, kGlDebugLabelBuffer, index_buffer, "mesh indices", label.c_str());
    return true;
}

glm::dmat4 Mesh::model_matrix(const float host_model[16]) const {
    return model_or_identity(host_model) * glm::translate(glm::dmat4(1.0), centre);
}

WorldSphere Mesh::world_bounds(const glm::dmat4& model) const {
    double stretch = 0.0;
    for (int column = 0; column < 3; ++column) stretch = glm::max(stretch, glm::length(glm::dvec3(model[column])));
    return {glm::dvec3(model * glm::dvec4(glm::dvec3(bound_centre), 1.0)), double(bound_radius) * stretch};
}

void Mesh::world_box_corners(const glm::dmat4& model, glm::dvec3 corners[8]) const {
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 local(k & 1 ? box_max.x : box_min.x, k & 2 ? box_max.y : box_min.y,
                               k & 4 ? box_max.z : box_min.z);
        corners[k] = glm::dvec3(model * glm::dvec4(local, 1.0));
    }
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
        gl.DrawElements(GL_TRIANGLES, GLsizei(index_count), gl_index_type(index_type).type, nullptr);
}

void draw_geometry(const GlApi& gl, const Mesh* mesh, const lc_host_geometry& host) {
    if (mesh) {
        mesh->draw(gl);
        return;
    }
    gl.BindVertexArray(host.vertex_array);
    if (host.index_type == LC_INDEX_NONE)
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(host.count));
    else
        gl.DrawElements(GL_TRIANGLES, GLsizei(host.count), gl_index_type(host.index_type).type, nullptr);
}

void Mesh::compute_bounds() {
    glm::vec3 lo(positions[0], positions[1], positions[2]), hi = lo;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::vec3 p(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    box_min = lo;
    box_max = hi;
    bound_centre = 0.5f * (lo + hi);
    bound_radius = 0.0f;
    for (size_t i = 0; i < vertex_count; ++i) {
        const glm::vec3 p(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
        bound_radius = glm::max(bound_radius, glm::length(p - bound_centre));
    }
}

bool Mesh::repair_normals(const HostAllocator& allocator, NormalRepair* out) {
    NormalRepair& repair = *out;
    repair = NormalRepair{};
    // Each short normal's slot in the sums below; most meshes have none, and pay one pass.
    HostArray<int32_t> slot;
    for (uint32_t v = 0; v < vertex_count; ++v) {
        if (!too_short(&normals[size_t(v) * 3])) continue;
        if (slot.empty()) {
            if (!slot.allocate(allocator, vertex_count)) return false;
            std::fill(slot.begin(), slot.end(), -1);
        }
        if (repair.count++ == 0) repair.first_vertex = v;
        slot[v] = int32_t(repair.count - 1);
    }
    if (!repair.count) return true;

    // Per short normal: the area-weighted sum of its triangles' normals, the
    // sum of their lengths (to tell a cancelled sum), and the first non-zero one.
    struct Faces {
        glm::dvec3 sum{0.0}, first{0.0};
        double total = 0.0;
    };
    HostArray<Faces> faces;
    if (!faces.allocate(allocator, repair.count)) return false;
    std::fill(faces.begin(), faces.end(), Faces{});
    const DescIndices stored{indices.data(), index_type, gl_index_type(index_type).size};
    const size_t corners = indices.empty() ? vertex_count : index_count;
    auto position = [&](uint32_t v) { return glm::dvec3(glm::make_vec3(&positions[size_t(v) * 3])); };
    for (size_t t = 0; t + 2 < corners; t += 3) {
        uint32_t v[3];
        for (int k = 0; k < 3; ++k) v[k] = indices.empty() ? uint32_t(t + k) : stored.at(t + k);
        if (slot[v[0]] < 0 && slot[v[1]] < 0 && slot[v[2]] < 0) continue;
        // Twice the area along the counter-clockwise front's normal.
        const glm::dvec3 n = glm::cross(position(v[1]) - position(v[0]), position(v[2]) - position(v[0]));
        const double length = glm::length(n);
        if (!(length > 0.0)) continue;  // a triangle of no area is never drawn
        for (uint32_t corner : v) {
            if (slot[corner] < 0) continue;
            Faces& f = faces[size_t(slot[corner])];
            if (f.total == 0.0) f.first = n / length;
            f.sum += n;
            f.total += length;
        }
    }
    for (uint32_t v = 0; v < vertex_count; ++v) {
        if (slot[v] < 0) continue;
        const Faces& f = faces[size_t(slot[v])];
        const double length = glm::length(f.sum);
        // +z where no drawn triangle uses the vertex; a triangle's own normal where its faces cancel.
        const glm::dvec3 n = f.total == 0.0            ? glm::dvec3(0.0, 0.0, 1.0)
                             : length > 1e-6 * f.total ? f.sum / length
                                                       : f.first;
        for (int c = 0; c < 3; ++c) normals[size_t(v) * 3 + size_t(c)] = float(n[c]);
    }
    return true;
}

}  // namespace lc::detail
