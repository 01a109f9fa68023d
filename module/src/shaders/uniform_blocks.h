// The surface programs' interface: one std140 uniform block per feature,
// each defined once here (as the bytes the draw uploads) and once in
// shaders_gles/lc_blocks.glsl, plus the fixed texture units of the samplers.
// A new uniform is a member here (with its offset asserted and a row in the
// block's member table) and the same member in lc_blocks.glsl; the uniform
// block test reads every offset back from the driver.
//
// std140, as the structs below spell it out: float/int 4 bytes, aligned 4;
// vec2 8, aligned 8; vec3 12 but aligned 16 (a float may follow in the
// same 16 bytes); vec4 16; mat4 four vec4 columns; mat3 three vec4 columns;
// a struct is aligned to 16 and its size rounded up to 16.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gl/gl_api.h"
#include "gl/gl_state.h"
#include "shaders/shader_library.h"

namespace lc::detail {

// Binding points, one per block. GLSL ES 3.00 has no binding qualifier:
// the program cache binds each block of a new program to its point once.
enum UniformBlockBinding : GLuint {
    kBlockObject = 0,         // LcObject: the vertex stage's transforms
    kBlockMaterial = 1,       // LcMaterial: base colour and alpha
    kBlockEnvironment = 2,    // LcEnvironment: the environment probe and its proxy
    kBlockLight = 3,          // LcLight
    kBlockCubemapShadow = 4,  // LcCubemapShadow: the light's shadow probe
    kBlockShadowMap = 5,      // LcShadowMap
    kBlockBlend = 6,          // LcBlend: the blended probes (LC_BLENDING_INFLUENCES)
    kBlockCount = 7,
};
// The bindings the module may change are the ones the state guard saves.
static_assert(kBlockCount <= kModuleUniformBindings,
              "kStateUniformBuffers saves only bindings below kModuleUniformBindings");

// Texture units, one per sampler a variant may have (LC_MAX_TEXTURE_UNITS).
// Samplers stay plain uniforms, set once per program after it is linked.
enum TextureUnit : int {
    kEnvironmentUnit = 0,
    kBaseTextureUnit = 1,
    kShadowCubemapUnit = 2,
    kShadowMapUnit = 3,
    kBlendUnit0 = 4,  // the blended probes' cubemaps, slot k on unit kBlendUnit0 + k
    // Solid glass reads one probe, never blended: its back faces take the first blend unit.
    kBackFaceUnit = kBlendUnit0,
};
static_assert(kBlendUnit0 + LC_MAX_BLENDED_PROBES <= LC_MAX_TEXTURE_UNITS);
struct SamplerUniform {
    const char* name;  // in surface.frag
    TextureUnit unit;
};
inline constexpr SamplerUniform kSamplerUniforms[] = {
    {"u_environment", kEnvironmentUnit},
    {"u_base_texture", kBaseTextureUnit},
    {"u_shadow_cubemap", kShadowCubemapUnit},
    {"u_shadow_map", kShadowMapUnit},
    {"u_blend_probe_0", TextureUnit(kBlendUnit0 + 0)},
    {"u_blend_probe_1", TextureUnit(kBlendUnit0 + 1)},
    {"u_blend_probe_2", TextureUnit(kBlendUnit0 + 2)},
    {"u_blend_probe_3", TextureUnit(kBlendUnit0 + 3)},
    {"u_back_faces", kBackFaceUnit},
};

// A proxy volume in its probe's space (GLSL struct lc_proxy): the public
// lc_shader_proxy, which hosts' own shaders read too. Every proxy shape
// reads the fields it needs; the box reads them all.
using ProxyStd140 = lc_shader_proxy;
static_assert(offsetof(ProxyStd140, box_max) == 16 && offsetof(ProxyStd140, clamp_min) == 32 &&
              offsetof(ProxyStd140, clamp_max) == 48 && offsetof(ProxyStd140, probe_to_world) == 64 &&
              offsetof(ProxyStd140, sphere_center) == 112 && offsetof(ProxyStd140, sphere_clamp_radius) == 124);
static_assert(sizeof(ProxyStd140) == 128);

struct LcObjectBlock {
    float model_view_projection[16];
    float model_to_blend[16];  // the draw's blend space (LC_BLENDING_INFLUENCES; see probe_blending.h)
    float
        model_to_camera[16];   // camera at the origin, the environment probe's orientation (world but for LC_PROXY_OBB)
    float model_to_probe[16];  // the environment probe's space (box proxies)
    float normal_matrix[3][4];  // mat3: inverse transpose of the model's upper 3x3, columns padded, in the
                                // environment probe's orientation (as model_to_camera)
};
static_assert(offsetof(LcObjectBlock, model_to_blend) == 64 && offsetof(LcObjectBlock, model_to_camera) == 128 &&
              offsetof(LcObjectBlock, model_to_probe) == 192 && offsetof(LcObjectBlock, normal_matrix) == 256);
static_assert(sizeof(LcObjectBlock) == 304);

struct LcMaterialBlock {
    float base_color[3];
    float alpha;  // 1 - material.transparency
};
static_assert(offsetof(LcMaterialBlock, alpha) == 12);
static_assert(sizeof(LcMaterialBlock) == 16);

struct LcEnvironmentBlock {
    ProxyStd140 proxy;
    float reflectivity;
    float lod;  // the roughness's LC_MIPS_FILTERED level, clamped to the chain (glossy_lobe.h)
    float ior;
    int32_t debug_output;     // tests only, with kVariantDebugOutput (see surface.frag)
    float base_lod;           // the same level unclamped (may be < 0): distance-based roughness adds to it
    float max_lod;            // levels - 1
    float thickness;          // lc_material.thickness in probe units (LC_SOLID_SPHERE, _SLAB)
    float dispersion_spread;  // the blue index less the green (dispersion_half_spread)
    // LC_SOLID_BACK_FACES: the camera-relative point (probe orientation) to
    // the draw's clip space, and probe units per world unit.
    float camera_to_clip[16];
    float probe_units_per_world;
    float march_length;  // lc_material.thickness, world units: how far the march looks
    float pad[2];
};
static_assert(offsetof(LcEnvironmentBlock, reflectivity) == 128 && offsetof(LcEnvironmentBlock, lod) == 132 &&
              offsetof(LcEnvironmentBlock, ior) == 136 && offsetof(LcEnvironmentBlock, debug_output) == 140 &&
              offsetof(LcEnvironmentBlock, base_lod) == 144 && offsetof(LcEnvironmentBlock, max_lod) == 148 &&
              offsetof(LcEnvironmentBlock, thickness) == 152 &&
              offsetof(LcEnvironmentBlock, dispersion_spread) == 156 &&
              offsetof(LcEnvironmentBlock, camera_to_clip) == 160 &&
              offsetof(LcEnvironmentBlock, probe_units_per_world) == 224 &&
              offsetof(LcEnvironmentBlock, march_length) == 228);
static_assert(sizeof(LcEnvironmentBlock) == 240);

struct LcLightBlock {
    float light_from_camera[3], pad0;  // light - camera, the environment probe's axes (as model_to_camera)
    float color[3], pad1;              // colour * intensity
    float ambient[3], pad2;
};
static_assert(offsetof(LcLightBlock, color) == 16 && offsetof(LcLightBlock, ambient) == 32);
static_assert(sizeof(LcLightBlock) == 48);

// The GLSL struct lc_cubemap_shadow_params, the block's only member: the
// public lc_light_shader_params, which hosts' own shaders read too.
using LcCubemapShadowBlock = lc_light_shader_params;
static_assert(offsetof(LcCubemapShadowBlock, proxy) == 64 && offsetof(LcCubemapShadowBlock, light) == 192 &&
              offsetof(LcCubemapShadowBlock, softness) == 204 && offsetof(LcCubemapShadowBlock, light_radius) == 208 &&
              offsetof(LcCubemapShadowBlock, lod_scale) == 212 && offsetof(LcCubemapShadowBlock, max_lod) == 216 &&
              offsetof(LcCubemapShadowBlock, weight) == 220 && offsetof(LcCubemapShadowBlock, nearest_level) == 224);
static_assert(sizeof(LcCubemapShadowBlock) == 240);

struct LcShadowMapBlock {
    float model_to_light_clip[16];
    float texel[2], pad[2];  // 1 / size
};
static_assert(offsetof(LcShadowMapBlock, texel) == 64);
static_assert(sizeof(LcShadowMapBlock) == 80);

// One blended probe (GLSL struct lc_blend_slot): its proxy and its
// influence (math/blend_weights.h's InfluenceFrame), from the draw's blend space.
struct BlendSlotStd140 {
    ProxyStd140 proxy;      // the probe's box in its probe space
    float probe_offset[3];  // probe-space point = blend point * probe_scale + probe_offset
    float probe_scale;
    float influence_offset[3];  // influence point = blend point * influence_scale + influence_offset
    float influence_scale;
    float half_extent[3];     // the influence box's, in influence units
    float sphere;             // 1: the influence is a sphere of radius 1
    float inv_blend_low[3];   // 1 / blend distance of the -x, -y, -z faces (a sphere: .x)
    float interior;           // 1: lc_influence.interior
    float inv_blend_high[3];  // ... of the +x, +y, +z faces
    float lod;                // the probe's LOD for the material's roughness
    // LC_BLEND_SHAPES only (the plain blend reads neither): world axes into
    // an oriented influence box's (mat3, columns padded; else the identity),
    // and 1 where the probe's proxy is a sphere.
    float influence_rotation[3][4];
    float sphere_proxy;
    float pad[3];
};
static_assert(offsetof(BlendSlotStd140, probe_offset) == 128 && offsetof(BlendSlotStd140, probe_scale) == 140 &&
              offsetof(BlendSlotStd140, influence_offset) == 144 && offsetof(BlendSlotStd140, half_extent) == 160 &&
              offsetof(BlendSlotStd140, inv_blend_low) == 176 && offsetof(BlendSlotStd140, inv_blend_high) == 192 &&
              offsetof(BlendSlotStd140, influence_rotation) == 208 && offsetof(BlendSlotStd140, sphere_proxy) == 256);
static_assert(sizeof(BlendSlotStd140) == 272);

struct LcBlendBlock {
    BlendSlotStd140 slot[LC_MAX_BLENDED_PROBES];  // in blend order; the variant reads the first LC_BLEND_COUNT
    float fallback;  // 1: u_environment is the fallback; 0: none, the base colour takes the leftover
    float pad[3];
};
static_assert(offsetof(LcBlendBlock, fallback) == 1088);
static_assert(sizeof(LcBlendBlock) == 1104);

// What the uniform block test compares with the driver: each block's GLSL
// name, binding, size and members ("LcEnvironment.proxy.box_min" -> offset).
struct BlockMember {
    const char* glsl_name;
    size_t offset;
};
struct UniformBlockInfo {
    const char* glsl_name;
    UniformBlockBinding binding;
    size_t size;
    VariantKey feature;  // the variant bit that declares it; 0 = every surface program
    const BlockMember* members;
    int member_count;
};
extern const UniformBlockInfo kUniformBlocks[kBlockCount];  // indexed by binding

// The largest block, for the copy of each block's last upload.
constexpr size_t kMaxBlockSize = 1104;  // LcBlendBlock

// The GL buffers behind the blocks, owned by the context (through its
// program cache) and made on first use: per block, a ring of kRing buffers
// written in turn. Rewriting a buffer that a queued draw still reads makes
// some drivers finish that draw first (llvmpipe: tens of microseconds a
// draw, bench/results/guard_cost.md); in a ring, the buffer written was last
// read kRing changes ago. An upload equal to the block's last one only binds
// it, so blocks that stay the same from draw to draw cost no write.
class UniformBuffers {
public:
    static constexpr int kRing = 32;

    // Makes the block's ring on the first call (every buffer at once, so
    // later draws allocate nothing), writes `size` bytes (always the block's
    // size, at most kMaxBlockSize) into its next buffer unless they equal
    // the last upload, and binds that buffer to the block's binding point.
    void upload(const GlApi& gl, UniformBlockBinding binding, const void* data, size_t size);
    template <typename Block>
    void upload(const GlApi& gl, UniformBlockBinding binding, const Block& block) {
        static_assert(sizeof(Block) <= kMaxBlockSize, "raise kMaxBlockSize");
        upload(gl, binding, &block, sizeof block);
    }

    void destroy(const GlApi& gl);               // context current
    void forget() { *this = UniformBuffers{}; }  // context lost: no GL calls

private:
    struct Ring {
        GLuint buffers[kRing] = {};
        int current = -1;  // the buffer holding `last`; -1 before the first write
        uint8_t last[kMaxBlockSize] = {};
    };
    Ring rings_[kBlockCount];
};

}  // namespace lc::detail
