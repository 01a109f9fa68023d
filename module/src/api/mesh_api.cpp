// lc_mesh_*: argument checks, then the mesh's CPU copy and upload.
#include <cmath>

#include "core/context.h"
#include "gl/gl_formats.h"

namespace lc::detail {
namespace {

// One attribute's layout: its stride holds its value, which starts inside it.
bool layout_fits(const Logger& log, const char* label, const char* name, const lc_attribute_layout& a,
                 uint32_t value_bytes) {
    if (a.stride > LC_MAX_VERTEX_STRIDE) {
        log.error("lc_mesh_create(%s): layout.%s.stride %u is over LC_MAX_VERTEX_STRIDE (%u)", label, name, a.stride,
                  LC_MAX_VERTEX_STRIDE);
        return false;
    }
    const uint32_t stride = a.stride ? a.stride : value_bytes;
    if (stride < value_bytes) {
        log.error("lc_mesh_create(%s): layout.%s.stride %u is smaller than the value (%u bytes)", label, name, a.stride,
                  value_bytes);
        return false;
    }
    if (uint64_t(a.offset) + value_bytes > stride) {
        log.error("lc_mesh_create(%s): layout.%s.offset %u puts the %u-byte value outside its %u-byte stride", label,
                  name, a.offset, value_bytes, stride);
        return false;
    }
    return true;
}

bool attribute_finite(const DescAttribute& a, uint32_t vertex_count, int components) {
    for (size_t i = 0; i < vertex_count; ++i)
        for (int c = 0; c < components; ++c)
            if (!std::isfinite(a.get(i, c))) return false;
    return true;
}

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
    const lc_vertex_layout& layout = d.layout;
    if (!layout_fits(log, label, "position", layout.position, kVec3Bytes) ||
        !layout_fits(log, label, "normal", layout.normal, kVec3Bytes) ||
        (d.texcoords && !layout_fits(log, label, "texcoord", layout.texcoord, kVec2Bytes)))
        return LC_ERROR_INVALID_ARGUMENT;
    if (!attribute_finite(desc_attribute(d.positions, layout.position, kVec3Bytes), d.vertex_count, 3))
        return fail("a position is NaN or infinite");
    if (!attribute_finite(desc_attribute(d.normals, layout.normal, kVec3Bytes), d.vertex_count, 3))
        return fail("a normal is NaN or infinite");
    if (d.texcoords && !attribute_finite(desc_attribute(d.texcoords, layout.texcoord, kVec2Bytes), d.vertex_count, 2))
        return fail("a texcoord is NaN or infinite");
    if (d.indices && d.index_data) return fail("both indices and index_data are set");
    if (d.index_data && !gl_index_type(d.index_type).size) {
        log.error("lc_mesh_create(%s): index_type %d is not LC_INDEX_UINT8, _UINT16 or _UINT32", label,
                  int(d.index_type));
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!d.index_data && d.index_type != LC_INDEX_NONE) return fail("index_type is set but index_data is NULL");
    const DescIndices indices = desc_indices(d);
    if (indices.data) {
        if (d.index_count == 0 || d.index_count % 3) return fail("index_count is not a positive multiple of 3");
        if (d.index_count > (1u << 28)) return fail("index_count is over 2^28");
        for (uint32_t i = 0; i < d.index_count; ++i) {
            if (indices.at(i) >= d.vertex_count) {
                log.error("lc_mesh_create(%s): index %u at position %u is out of range (vertex_count %u)", label,
                          indices.at(i), i, d.vertex_count);
                return LC_ERROR_INVALID_ARGUMENT;
            }
        }
    } else {
        if (d.index_count) return fail("index_count is set but indices and index_data are NULL");
        if (d.vertex_count % 3) return fail("non-indexed vertex_count is not a multiple of 3");
    }
    return LC_OK;
}

}  // namespace

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_mesh_create(lc_context* ctx, const lc_mesh_desc* desc, lc_mesh* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_mesh_create", true)) return r;
    const char* label = desc->label ? desc->label : "mesh";
    if (lc_result r = validate(ctx->log, *desc, label)) return r;
    if (lc_result r = make_room(ctx, ctx->meshes, "lc_mesh_create", label, "meshes")) return r;

    HostPtr<Mesh> mesh;
    if (lc_result r = new_object(ctx, "lc_mesh_create", label, &mesh)) return r;
    if (lc_result r = copy_label(ctx, "lc_mesh_create", label, &mesh->label)) return r;
    Mesh::NormalRepair repaired;
    if (!mesh->assign(ctx->allocator, *desc, &repaired))
        return out_of_memory(ctx, "lc_mesh_create", label, "the vertex and index arrays");

    {
        auto saved = ctx->guard("lc_mesh_create", kStateVertexArray, 0, lc_context::kGuardWatchesOutOfMemory);
        if (!mesh->upload(ctx->gl)) {
            ctx->log.error("lc_mesh_create(%s): GL out of memory", label);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    ctx->check_gl_errors("lc_mesh_create");
    out->id = ctx->meshes.insert(std::move(mesh));
    if (repaired.count)
        ctx->log.warning(
            "lc_mesh_create(%s): %u normal(s) shorter than 1e-6, the first at vertex %u, replaced by their "
            "triangles' normal",
            label, repaired.count, repaired.first_vertex);
    return LC_OK;
}

extern "C" LC_API lc_result lc_mesh_destroy(lc_context* ctx, lc_mesh mesh) {
    return destroy_object(ctx, &lc_context::meshes, mesh.id, "lc_mesh_destroy", "mesh");
}
