// The surface programs' uniform blocks, std140, one per feature. The C++
// side of each (the bytes the draw uploads, with every offset asserted) is
// module/src/shaders/uniform_blocks.h: change both together. Each block is
// declared only in the stages and variants that read it; a block declared in
// both stages is this same text in both, as GLSL requires.

// lc_proxy, the proxy data both probe blocks hold, is in lc_proxy.glsl, and
// lc_cubemap_shadow_params in lc_cubemap_shadow.glsl: the host library's
// structs, which these blocks hold as they are.

#ifdef LC_VERTEX_STAGE
layout(std140) uniform LcObject {
    mat4 model_view_projection;
    mat4 model_to_blend;         // the draw's blend space (LC_BLEND): world - origin, over a scale
    mat4 model_to_camera;        // camera at the origin, the environment probe's orientation (world but for OBB)
    mat4 model_to_probe;         // the environment probe's space
    mat3 normal_matrix;          // inverse transpose of the model's upper 3x3, oriented as model_to_camera
} lc_object;
#endif

#ifdef LC_FRAGMENT_STAGE
layout(std140) uniform LcMaterial {
    vec3 base_color;
    float alpha;                 // 1 - material.transparency
} lc_material;
#endif

// The vertex stage reads the probe only when it brings the shaded point
// inside a proxy or does the correction.
#if defined(LC_ENVIRONMENT) && (defined(LC_FRAGMENT_STAGE) || defined(LC_LOCAL_PROXY))
layout(std140) uniform LcEnvironment {
    lc_proxy proxy;
    float reflectivity;
    float lod;                   // the roughness's LC_MIPS_FILTERED level, clamped to the chain
    float ior;
    int debug_output;            // tests only, under LC_DEBUG_OUTPUT (see surface.frag)
    float base_lod;              // the same level unclamped: LC_DISTANCE_ROUGHNESS adds to it
    float max_lod;               // levels - 1
} lc_environment;
#endif

#if defined(LC_LIT) && defined(LC_FRAGMENT_STAGE)
layout(std140) uniform LcLight {
    vec3 light_from_camera;      // light - camera, oriented as LcObject.model_to_camera
    vec3 color;                  // colour * intensity
    vec3 ambient;
} lc_light;
#endif

#ifdef LC_CUBEMAP_SHADOW
layout(std140) uniform LcCubemapShadow {
    lc_cubemap_shadow_params params;  // the light and its shadow probe (lc_cubemap_shadow.glsl)
} lc_cubemap_shadow;
#endif

#ifdef LC_SHADOW_MAP
layout(std140) uniform LcShadowMap {
    mat4 model_to_light_clip;    // the shadow map's clip space
    vec2 texel;                  // 1 / size
} lc_shadow_map;
#endif

#if defined(LC_BLEND) && defined(LC_FRAGMENT_STAGE)
// One blended probe: its proxy in its own probe space, and its influence
// volume, both reached from the blend-space point by a scale, an offset and,
// under LC_BLEND_SHAPES, a turn (lc_blend.glsl; BlendSlotStd140 in uniform_blocks.h).
struct lc_blend_slot {
    lc_proxy proxy;
    vec3 probe_offset;           // probe-space point = blend point * probe_scale + probe_offset
    float probe_scale;
    vec3 influence_offset;       // influence point = blend point * influence_scale + influence_offset
    float influence_scale;
    vec3 half_extent;            // the influence box's faces, in influence units
    float sphere;                // 1: the influence is the sphere of radius 1
    vec3 inv_blend_low;          // 1 / blend distance of the -x, -y, -z faces (a sphere: .x)
    float interior;              // 1: its share of the leftover weight goes back to the probes
    vec3 inv_blend_high;         // ... of the +x, +y, +z faces
    float lod;                   // this probe's LOD for the material's roughness
    // Read under LC_BLEND_SHAPES only:
    mat3 influence_rotation;     // world axes into an oriented influence box's (else the identity)
    float sphere_proxy;          // 1: the probe's proxy is a sphere; 0: a box, oriented or not
};
layout(std140) uniform LcBlend {
    lc_blend_slot slot[4];       // in blend order (priority); the variant reads LC_BLEND_COUNT of them
    float fallback;              // 1: u_environment holds the fallback; 0: the base colour takes the leftover
} lc_blend;
#endif
