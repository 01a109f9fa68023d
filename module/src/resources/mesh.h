// The object behind an lc_mesh: the CPU copy it was created from (kept to
// rebuild it after a context loss) and its vertex array; and the readers of
// a mesh desc's arrays, whatever their layout and index width.
#pragma once

#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>

#include "core/host_memory.h"
#include "gl/gl_api.h"

namespace lc::detail {

// Vertex attribute locations, as surface.vert declares them.
enum VertexAttribute : GLuint { kAttribPosition = 0, kAttribNormal = 1, kAttribTexcoord = 2 };

// Bytes of one vertex's value of a position or normal, and of a texcoord.
constexpr uint32_t kVec3Bytes = 3 * sizeof(float), kVec2Bytes = 2 * sizeof(float);

// One vertex array of a mesh desc as its lc_attribute_layout places it. Read
// with memcpy: the API asks no alignment of the host's arrays.
struct DescAttribute {
    const unsigned char* first = nullptr;  // vertex 0's value; null: the attribute is absent
    size_t stride = 0;                     // bytes, the packed default filled in

    float get(size_t vertex, int component) const {
        float v;
        std::memcpy(&v, first + vertex * stride + size_t(component) * sizeof(float), sizeof v);
        return v;
    }
    glm::vec3 vec3(size_t vertex) const { return {get(vertex, 0), get(vertex, 1), get(vertex, 2)}; }
};

// `data` (may be null) laid out as `layout` says, values of `value_bytes`.
DescAttribute desc_attribute(const float* data, const lc_attribute_layout& layout, uint32_t value_bytes);

// A mesh desc's indices, from `indices` (uint32) or `index_data`.
struct DescIndices {
    const unsigned char* data = nullptr;  // null: non-indexed
    lc_index_type type = LC_INDEX_NONE;
    size_t size = 0;  // bytes per index

    uint32_t at(size_t i) const;
};

// The indices of a desc that gives at most one of `indices` and a valid `index_data`.
DescIndices desc_indices(const lc_mesh_desc& desc);

// A sphere in world space, in double: a draw's or a caster's bounds.
struct WorldSphere {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

struct Mesh {
    HostString label;
    // Positions relative to `centre`, so they are small however far from
    // the origin the host's vertices are.
    // From the context's allocator.
    HostArray<float> positions, normals, texcoords;  // tightly packed; texcoords may be empty
    // The host's indices at the width it gave them (uploaded as they are).
    HostBuffer indices;  // empty: non-indexed
    lc_index_type index_type = LC_INDEX_NONE;
    uint32_t index_count = 0;
    uint32_t vertex_count = 0;
    // The centre of the host's vertices' bounding box, object space, in
    // double: added back by model_matrix(), never rounded to float.
    glm::dvec3 centre{0.0};
    // A sphere around every (re-centred) vertex (shadow-map frustums are fitted to it).
    glm::vec3 bound_centre{0.0f};
    float bound_radius = 0.0f;
    // The (re-centred) vertices' bounding box: flat for a floor, where the sphere is not.
    glm::vec3 box_min{0.0f}, box_max{0.0f};

    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;

    // The normals assign() repaired: how many, and the first one's vertex.
    struct NormalRepair {
        uint32_t count = 0, first_vertex = 0;
    };
    // Copies a valid desc's arrays (the API checked them) into packed ones
    // from `allocator`, re-centres the positions on their bounding box's
    // centre, bounds them, and repairs the normals too short to normalise
    // (see lc_mesh_create). False when the allocator refuses an array or
    // the repair's scratch.
    bool assign(const HostAllocator& allocator, const lc_mesh_desc& desc, NormalRepair* repaired);
    // The CPU arrays' bytes, which the GL buffers hold too.
    uint64_t bytes() const {
        return uint64_t(positions.bytes()) + normals.bytes() + texcoords.bytes() + indices.bytes();
    }
    // The matrix from the stored (re-centred) positions to world: the host's
    // model matrix (all zero = identity) with the centre folded back in, in
    // double, so world-space offsets cancel before anything is rounded.
    // Every draw of the mesh uses it.
    glm::dmat4 model_matrix(const float host_model[16]) const;
    // The bounding sphere under `model` (a matrix model_matrix() made):
    // its radius grown by the model's largest scale, so it stays around
    // every vertex. What blending selects probes by and shadow maps fit to.
    WorldSphere world_bounds(const glm::dmat4& model) const;
    // The bounding box's eight corners under `model`, world space: every
    // vertex lies in their convex hull, so a convex volume holding all eight
    // holds the whole mesh (blending's "one probe covers the draw").
    void world_box_corners(const glm::dmat4& model, glm::dvec3 corners[8]) const;
    // Binds the vertex array and draws every triangle (the caller saves the VAO binding).
    void draw(const GlApi& gl) const;
    // Creates the GL objects from the CPU copy. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { vertex_array = vertex_buffer = index_buffer = 0; }

private:
    void compute_bounds();                                                   // from positions
    bool repair_normals(const HostAllocator& allocator, NormalRepair* out);  // from positions and indices
};

// Draws `mesh`, or without one the host's geometry, as lc_draw_desc names
// it (binding its vertex array: the caller saves the binding).
void draw_geometry(const GlApi& gl, const Mesh* mesh, const lc_host_geometry& host);

}  // namespace lc::detail
