// lc_mesh_*: argument checks, then the mesh's CPU copy and upload.
#include "core/context.h"
#include "math/finite.h"

namespace lc::detail {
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

}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_mesh_create(lc_context* ctx, const lc_mesh_desc* desc, lc_mesh* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_mesh_create", true)) return r;
    const char* label = desc->label ? desc->label : "mesh";
    if (lc_result r = validate(ctx->log, *desc, label)) return r;
    if (!pool_has_room(ctx, ctx->meshes, "lc_mesh_create", label, "meshes")) return LC_ERROR_LIMIT_REACHED;

    auto mesh = std::make_unique<Mesh>();
    mesh->label = label;
    mesh->assign(*desc);

    {
        auto saved = ctx->guard("lc_mesh_create", kStateVertexArray, 0, lc_context::kGuardWatchesOutOfMemory);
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
