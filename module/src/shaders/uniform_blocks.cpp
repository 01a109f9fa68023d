#include "shaders/uniform_blocks.h"

#include <cstring>

namespace lc::detail {
namespace {

// One row per GLSL member: its name in the block (as the driver reports it)
// and the C++ offset. Written from the struct's member, so the name the test
// looks up and the offset the draw writes come from the same spelling.
#define LC_BLOCK_MEMBER(block, glsl_block, member) \
    { glsl_block "." #member, offsetof(block, member) }
#define LC_PROXY_MEMBERS(block, glsl_block, proxy)                                                                \
    LC_BLOCK_MEMBER(block, glsl_block, proxy.box_min), LC_BLOCK_MEMBER(block, glsl_block, proxy.box_max),         \
        LC_BLOCK_MEMBER(block, glsl_block, proxy.clamp_min), LC_BLOCK_MEMBER(block, glsl_block, proxy.clamp_max), \
        LC_BLOCK_MEMBER(block, glsl_block, proxy.probe_to_world),                                                 \
        LC_BLOCK_MEMBER(block, glsl_block, proxy.sphere_center),                                                  \
        LC_BLOCK_MEMBER(block, glsl_block, proxy.sphere_clamp_radius)

const BlockMember kObjectMembers[] = {
    LC_BLOCK_MEMBER(LcObjectBlock, "LcObject", model_view_projection),
    LC_BLOCK_MEMBER(LcObjectBlock, "LcObject", model_to_blend),
    LC_BLOCK_MEMBER(LcObjectBlock, "LcObject", model_to_camera),
    LC_BLOCK_MEMBER(LcObjectBlock, "LcObject", model_to_probe),
    LC_BLOCK_MEMBER(LcObjectBlock, "LcObject", normal_matrix),
};
const BlockMember kMaterialMembers[] = {
    LC_BLOCK_MEMBER(LcMaterialBlock, "LcMaterial", base_color),
    LC_BLOCK_MEMBER(LcMaterialBlock, "LcMaterial", alpha),
};
const BlockMember kEnvironmentMembers[] = {
    LC_PROXY_MEMBERS(LcEnvironmentBlock, "LcEnvironment", proxy),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", reflectivity),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", lod),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", ior),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", debug_output),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", base_lod),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", max_lod),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", thickness),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", dispersion_spread),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", camera_to_clip),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", probe_units_per_world),
    LC_BLOCK_MEMBER(LcEnvironmentBlock, "LcEnvironment", march_length),
};
const BlockMember kLightMembers[] = {
    LC_BLOCK_MEMBER(LcLightBlock, "LcLight", light_from_camera),
    LC_BLOCK_MEMBER(LcLightBlock, "LcLight", color),
    LC_BLOCK_MEMBER(LcLightBlock, "LcLight", ambient),
};
const BlockMember kCubemapShadowMembers[] = {
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", model_to_shadow_probe),
    LC_PROXY_MEMBERS(LcCubemapShadowBlock, "LcCubemapShadow.params", proxy),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", light),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", softness),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", light_radius),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", lod_scale),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", max_lod),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", weight),
    LC_BLOCK_MEMBER(LcCubemapShadowBlock, "LcCubemapShadow.params", nearest_level),
};
const BlockMember kShadowMapMembers[] = {
    LC_BLOCK_MEMBER(LcShadowMapBlock, "LcShadowMap", model_to_light_clip),
    LC_BLOCK_MEMBER(LcShadowMapBlock, "LcShadowMap", texel),
};

#define LC_BLEND_SLOT_MEMBERS(k)                                              \
    LC_PROXY_MEMBERS(LcBlendBlock, "LcBlend", slot[k].proxy),                 \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].probe_offset),       \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].probe_scale),        \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].influence_offset),   \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].influence_scale),    \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].half_extent),        \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].sphere),             \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].inv_blend_low),      \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].interior),           \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].inv_blend_high),     \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].lod),                \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].influence_rotation), \
        LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", slot[k].sphere_proxy)
const BlockMember kBlendMembers[] = {
    LC_BLEND_SLOT_MEMBERS(0),
    LC_BLEND_SLOT_MEMBERS(1),
    LC_BLEND_SLOT_MEMBERS(2),
    LC_BLEND_SLOT_MEMBERS(3),
    LC_BLOCK_MEMBER(LcBlendBlock, "LcBlend", fallback),
};
#undef LC_BLEND_SLOT_MEMBERS

#undef LC_PROXY_MEMBERS
#undef LC_BLOCK_MEMBER

template <size_t N>
constexpr int count(const BlockMember (&)[N]) {
    return int(N);
}

}  // namespace

const UniformBlockInfo kUniformBlocks[kBlockCount] = {
    {"LcObject", kBlockObject, sizeof(LcObjectBlock), 0, kObjectMembers, count(kObjectMembers)},
    {"LcMaterial", kBlockMaterial, sizeof(LcMaterialBlock), 0, kMaterialMembers, count(kMaterialMembers)},
    {"LcEnvironment", kBlockEnvironment, sizeof(LcEnvironmentBlock), kVariantEnvironment, kEnvironmentMembers,
     count(kEnvironmentMembers)},
    {"LcLight", kBlockLight, sizeof(LcLightBlock), kVariantLit, kLightMembers, count(kLightMembers)},
    {"LcCubemapShadow", kBlockCubemapShadow, sizeof(LcCubemapShadowBlock), kVariantCubemapShadow, kCubemapShadowMembers,
     count(kCubemapShadowMembers)},
    {"LcShadowMap", kBlockShadowMap, sizeof(LcShadowMapBlock), kVariantShadowMap, kShadowMapMembers,
     count(kShadowMapMembers)},
    {"LcBlend", kBlockBlend, sizeof(LcBlendBlock), kVariantBlend, kBlendMembers, count(kBlendMembers)},
};

void UniformBuffers::upload(const GlApi& gl, UniformBlockBinding binding, const void* data, size_t size) {
    Ring& ring = rings_[binding];
    if (!ring.buffers[0]) {
        // The stores are made once (a block's size never changes) and rewritten
        // per draw: no GL allocation per frame.
        gl.GenBuffers(kRing, ring.buffers);
        for (GLuint buffer : ring.buffers) {
            gl.BindBuffer(GL_UNIFORM_BUFFER, buffer);
            gl.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(size), nullptr, GL_DYNAMIC_DRAW);
            label_gl_object(gl, kGlDebugLabelBuffer, buffer, "uniform block", kUniformBlocks[binding].glsl_name);
        }
    }
    const bool same = ring.current >= 0 && std::memcmp(ring.last, data, size) == 0;
    if (!same) ring.current = (ring.current + 1) % kRing;
    // Binding to the indexed point binds the generic one too, which the write below goes through.
    gl.BindBufferBase(GL_UNIFORM_BUFFER, binding, ring.buffers[ring.current]);
    if (same) return;
    gl.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(size), data);
    std::memcpy(ring.last, data, size);
}

void UniformBuffers::destroy(const GlApi& gl) {
    for (Ring& ring : rings_)
        if (ring.buffers[0]) gl.DeleteBuffers(kRing, ring.buffers);
    forget();
}

}  // namespace lc::detail
