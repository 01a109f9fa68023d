// The surface programs' uniform blocks, std140, one per feature. The C++
// side of each (the bytes the draw uploads, with every offset asserted) is
// module/src/shaders/uniform_blocks.h: change both together. Each block is
// declared only in the stages and variants that read it; a block declared in
// both stages is this same text in both, as GLSL requires.

// lc_proxy, the proxy data both probe blocks hold, is in lc_proxy.glsl,
// lc_cubemap_shadow_params in lc_cubemap_shadow.glsl and lc_blend_slot in
// lc_blend.glsl: the host library's structs, which these blocks hold as
// they are.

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
    float thickness;             // the solid's, in probe units (LC_SOLID_SPHERE, LC_SOLID_SLAB)
    float dispersion_spread;     // the blue index less the green (LC_DISPERSION)
    mat4 camera_to_clip;         // LC_SOLID_BACK_FACES: camera-relative point (probe axes) to the draw's clip space
    float probe_units_per_world;
    float march_length;          // how far (world units) a ray looks for the back face it leaves by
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
layout(std140) uniform LcBlend {
    lc_blend_slot slot[4];       // in blend order (priority); the variant reads LC_BLEND_COUNT of them
    float fallback;              // 1: u_environment holds the fallback; 0: the base colour takes the leftover
} lc_blend;
#endif
