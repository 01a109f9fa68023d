// Surface fragment stage:
//   lit   = base * (ambient + light * max(N.L, 0) * visibility)   (LC_LIT; else base)
//   colour = mix(lit, environment_term, reflectivity)
// where the environment term is the reflection, or with LC_REFRACTION the
// refraction (mixed with the reflection by Fresnel under LC_FRESNEL; the
// reflection alone on total internal reflection; through a solid, two
// interfaces, under LC_SOLID_SPHERE, LC_SOLID_SLAB or LC_SOLID_BACK_FACES; one index a channel
// under LC_DISPERSION). Under a local proxy
// (LC_LOCAL_PROXY, lc_proxy.glsl) every environment lookup is corrected
// against the probe's proxy shape; under LC_BLEND several probes are, each
// against its own box, and blended by their influences (lc_blend.glsl); the
// visibility is the darker of the cubemap shadow (LC_CUBEMAP_SHADOW) and the
// shadow map (LC_SHADOW_MAP), 1 without either.

// Uniforms: the blocks of lc_blocks.glsl; samplers on the fixed units of
// module/src/shaders/uniform_blocks.h.
#ifdef LC_BASE_TEXTURE
uniform sampler2D u_base_texture;
in vec2 v_texcoord;
#endif

#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
in vec3 v_view_direction;
in vec3 v_normal;
#endif
#ifdef LC_ENVIRONMENT
uniform samplerCube u_environment;
#endif
#if defined(LC_LOCAL_PROXY) && !defined(LC_PER_VERTEX)
in vec3 v_shading_position;
#endif
#ifdef LC_PER_VERTEX
in vec3 v_reflection_lookup;         // corrected at the vertices, interpolated
#ifdef LC_REFRACTION
in vec3 v_refraction_lookup;
#endif
#endif

#ifdef LC_BLEND
// How many probes the variant blends, from its count bits.
#if defined(LC_BLEND_FOUR)
#define LC_BLEND_COUNT 4
#elif defined(LC_BLEND_THREE)
#define LC_BLEND_COUNT 3
#elif defined(LC_BLEND_TWO)
#define LC_BLEND_COUNT 2
#else
#define LC_BLEND_COUNT 1
#endif
// The blended probes' cubemaps, in blend order (lc_blend.glsl); u_environment
// is the fallback.
uniform samplerCube u_blend_probe_0;
#if LC_BLEND_COUNT > 1
uniform samplerCube u_blend_probe_1;
#endif
#if LC_BLEND_COUNT > 2
uniform samplerCube u_blend_probe_2;
#endif
#if LC_BLEND_COUNT > 3
uniform samplerCube u_blend_probe_3;
#endif
in vec3 v_blend_position;
#endif

#ifdef LC_CUBEMAP_SHADOW
uniform samplerCube u_shadow_cubemap;  // alpha: the static scene's opacity
in vec3 v_shadow_position;
#ifdef LC_SHADOW_LOD_PER_VERTEX
in float v_shadow_lod;
#endif
#endif
#ifdef LC_SHADOW_MAP
uniform highp sampler2DShadow u_shadow_map;
in vec4 v_light_clip;
#endif

// Tests only, under LC_DEBUG_OUTPUT: lc_environment.debug_output 0 writes the
// corrected lookup direction of the first lookup (times a positive factor,
// world orientation), 1 the shaded point (inside the proxy), 2 the
// unit view direction, 3 the unit normal, as floats (2 and 3 in the box's
// orientation under an oriented box, LC_LOCAL_OBB).

out vec4 o_color;

#ifdef LC_ENVIRONMENT
// The probe-space point the fragment's lookups start from: the capture
// point where nothing is corrected per fragment.
vec3 lc_shaded_point() {
#if defined(LC_LOCAL_PROXY) && !defined(LC_PER_VERTEX)
    return v_shading_position;
#else
    return vec3(0.0);
#endif
}

// The direction to look the cubemap up along for a ray leaving the shaded point.
vec3 lc_lookup_direction(vec3 ray) {
#if defined(LC_PER_VERTEX)
    return ray;  // unused: the lookups come corrected from the vertices
#else
    return lc_proxy_lookup_direction(lc_shaded_point(), ray, lc_environment.proxy);
#endif
}

// The lookup of the reflected ray: corrected here, or, under LC_PER_VERTEX,
// at the vertices (cheaper, exact only where the correction is close to
// linear across a triangle).
vec3 lc_reflection_lookup(vec3 reflected) {
#ifdef LC_PER_VERTEX
    return v_reflection_lookup;
#else
    return lc_lookup_direction(reflected);
#endif
}
#ifdef LC_REFRACTION
// The lookup of the ray that leaves the surface into the probe: the refracted
// one, or the reflected one on total internal reflection. Per fragment that
// is one correction, of whichever ray it is.
vec3 lc_transmission_lookup(vec3 leaving, bool refracts) {
#ifdef LC_PER_VERTEX
    return refracts ? v_refraction_lookup : v_reflection_lookup;
#else
    return lc_lookup_direction(leaving);
#endif
}
#endif

vec3 lc_sample(samplerCube cubemap, vec3 lookup, float lod) {
#ifdef LC_ROUGHNESS
    return textureLod(cubemap, lookup, lod).rgb;
#else
    return texture(cubemap, lookup).rgb;
#endif
}

vec3 lc_sample_environment(vec3 lookup) {
    return lc_sample(u_environment, lookup, lc_environment.lod);
}

#ifdef LC_BLEND
// The pixel's blend, found once in main(): the probes' weights, the
// fallback's, and what the fallback shows (its cubemap, or the base colour).
vec4 lc_probe_weights;
float lc_fallback_weight;
vec3 lc_fallback_color;

// The probes' weights at blend-space point x, in `weights`; returns the
// fallback's (lc_blend.glsl).
float lc_blend_weights(vec3 x, out vec4 weights) {
    weights = vec4(0.0);
    float taken = 0.0;
    float interior = 0.0;
    for (int k = 0; k < LC_BLEND_COUNT; ++k) weights[k] = lc_blend_take(lc_blend.slot[k], x, taken, interior);
    return lc_blend_finish(taken, interior, weights);
}

vec3 lc_blend_sample(samplerCube cubemap, lc_blend_slot s, vec3 ray) {
    return lc_sample(cubemap, lc_blend_lookup(s, v_blend_position, ray), s.lod);
}

// What the blended probes show along a ray: each corrected against its own
// box and weighted; the fallback is looked up uncorrected.
vec3 lc_blended_environment(vec3 ray) {
    vec3 sum = lc_probe_weights[0] * lc_blend_sample(u_blend_probe_0, lc_blend.slot[0], ray);
#if LC_BLEND_COUNT > 1
    sum += lc_probe_weights[1] * lc_blend_sample(u_blend_probe_1, lc_blend.slot[1], ray);
#endif
#if LC_BLEND_COUNT > 2
    sum += lc_probe_weights[2] * lc_blend_sample(u_blend_probe_2, lc_blend.slot[2], ray);
#endif
#if LC_BLEND_COUNT > 3
    sum += lc_probe_weights[3] * lc_blend_sample(u_blend_probe_3, lc_blend.slot[3], ray);
#endif
    // A uniform branch: a draw without a fallback samples nothing for it.
    vec3 fallback = lc_fallback_color;
    if (lc_blend.fallback > 0.5) fallback = lc_sample_environment(ray);
    return sum + lc_fallback_weight * fallback;
}
#endif

#ifdef LC_DISTANCE_ROUGHNESS
// Distance-based roughness (lc_material.glossy = LC_GLOSSY_DISTANCE): the
// lobe leaving the shaded point P meets the proxy at Q in a patch the
// capture point C sees |P - Q| / |Q - C| times as wide, so that ratio
// (capped at 1: the lobe only narrows) scales the draw's blur, one LOD per
// fragment (mirrored, with why, by distance_lod in
// module/src/math/local_correction.h). Only the shape's exact hit is read.
vec3 lc_sample_environment_along(vec3 p, vec3 ray) {
    float distance;
    vec3 hit = lc_proxy_hit(p, ray, lc_environment.proxy, distance);
    float ratio = distance / length(hit);  // |Q - C| > 0: C is strictly inside the proxy
    float lod = clamp(lc_environment.base_lod + log2(clamp(ratio, 1e-6, 1.0)), 0.0, lc_environment.max_lod);
    return textureLod(u_environment, hit, lod).rgb;
}
#endif

// The environment along the reflected ray, and along the ray that leaves
// into the probe (refracted, or reflected on total internal reflection).
vec3 lc_reflection_color(vec3 reflected) {
#ifdef LC_BLEND
    return lc_blended_environment(reflected);
#elif defined(LC_DISTANCE_ROUGHNESS)
    return lc_sample_environment_along(v_shading_position, reflected);
#else
    return lc_sample_environment(lc_reflection_lookup(reflected));
#endif
}
#ifdef LC_REFRACTION
vec3 lc_transmission_color(vec3 leaving, bool refracts) {
#ifdef LC_BLEND
    return lc_blended_environment(leaving);
#elif defined(LC_DISTANCE_ROUGHNESS)
    return lc_sample_environment_along(v_shading_position, leaving);
#else
    return lc_sample_environment(lc_transmission_lookup(leaving, refracts));
#endif
}

#if defined(LC_SOLID_SPHERE) || defined(LC_SOLID_SLAB) || defined(LC_SOLID_BACK_FACES)
#define LC_SOLID 1
// The environment along `ray` leaving probe-space point p, which is inside
// the proxy (a solid's exit point, found per fragment: no blending).
vec3 lc_environment_from(vec3 p, vec3 ray) {
#ifdef LC_DISTANCE_ROUGHNESS
    return lc_sample_environment_along(p, ray);
#else
    return lc_sample_environment(lc_proxy_lookup_direction(p, ray, lc_environment.proxy));
#endif
}
#endif

#ifdef LC_SOLID_BACK_FACES
// The back-face pass's target (render/back_faces.h): per pixel of the
// viewport the object's nearest back face, its outward unit normal (probe
// axes) and NDC depth as float bits; a zero normal where there is none.
uniform highp usampler2D u_back_faces;

const int kMarchSteps = 16;
const int kRefineSteps = 6;

// Whether the point whose clip coordinates are `clip` has passed the
// nearest back face: it lies beyond that face's depth at its pixel, or off
// the object's pixels, off the screen or behind the eye (it has left
// somewhere before). In `normal` that pixel's back-face normal (zero where
// there is none).
bool lc_past_back_face(vec4 clip, out vec3 normal) {
    normal = vec3(0.0);
    if (clip.w <= 0.0) return true;
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) return true;
    uvec4 bits = texelFetch(u_back_faces, ivec2(uv * vec2(textureSize(u_back_faces, 0))), 0);
    normal = uintBitsToFloat(bits.xyz);
    return dot(normal, normal) < 0.5 || ndc.z >= uintBitsToFloat(bits.w);
}

// The back faces' outward unit normal under the point at `clip`,
// blended between the four texels around it: the nearest texel's alone
// turns a curved object's exit normal in steps of a pixel, which the
// refraction out magnifies. Only texels within about 18 degrees of the
// nearest one's normal join in, so a crease (a cube's edge) stays sharp.
// Zero where the nearest texel holds no face.
vec3 lc_back_face_normal_at(vec4 clip) {
    ivec2 size = textureSize(u_back_faces, 0);
    vec2 texel = (clip.xy / clip.w * 0.5 + 0.5) * vec2(size) - 0.5;
    ivec2 corner = ivec2(floor(texel));
    vec2 f = texel - floor(texel);
    ivec2 nearest = clamp(corner + ivec2(step(0.5, f)), ivec2(0), size - 1);
    vec3 own = uintBitsToFloat(texelFetch(u_back_faces, nearest, 0).xyz);
    vec3 sum = vec3(0.0);
    for (int k = 0; k < 4; ++k) {
        ivec2 offset = ivec2(k & 1, k >> 1);
        vec3 n = uintBitsToFloat(texelFetch(u_back_faces, clamp(corner + offset, ivec2(0), size - 1), 0).xyz);
        vec2 w = mix(1.0 - f, f, vec2(offset));
        if (dot(n, own) > 0.95) sum += (w.x * w.y) * n;
    }
    return dot(sum, sum) > 1e-12 ? normalize(sum) : vec3(0.0);
}

// Marches from x along unit t, at most lc_environment.march_length, to where
// it passes the nearest back face: that distance in `past` (refined to
// 1/1024 of the march) and the last distance still inside in `inside`;
// returns that face's outward normal, or zero where the march ended inside
// or left off the object's pixels (no face known there).
vec3 lc_march_to_back_face(vec3 x, vec3 t, out float inside, out float past) {
    float step = lc_environment.march_length / float(kMarchSteps);
    // Clip coordinates are linear along the ray: one matrix for its start
    // and one for its direction, then each step is a multiply-add.
    vec4 start = lc_environment.camera_to_clip * vec4(x, 1.0);
    vec4 along = lc_environment.camera_to_clip * vec4(t, 0.0);
    vec3 normal;
    inside = 0.0;
    past = -1.0;
    for (int i = 1; i <= kMarchSteps; ++i) {
        if (lc_past_back_face(start + step * float(i) * along, normal)) {
            past = step * float(i);
            break;
        }
        inside = step * float(i);
    }
    if (past < 0.0) {
        past = inside;
        return vec3(0.0);
    }
    for (int i = 0; i < kRefineSteps; ++i) {
        float middle = 0.5 * (inside + past);
        if (lc_past_back_face(start + middle * along, normal))
            past = middle;
        else
            inside = middle;
    }
    return lc_back_face_normal_at(start + past * along);
}

// The ray refracted in at the fragment (unit t), carried through the object
// to the back face it leaves by and refracted out by that face's normal:
// the ray that leaves, and in `exit_point` where (probe space). At most one
// total internal reflection is followed; then, or where no face is found,
// the ray leaves from where its march ended as it is (the header's rule).
vec3 lc_back_face_solid_exit(vec3 t, float ior, out vec3 exit_point) {
    vec3 x = v_view_direction;  // the fragment, camera-relative
    vec3 travelled = vec3(0.0);
    vec3 ray = t;
    for (int bounce = 0; bounce < 2; ++bounce) {
        float inside, past;
        vec3 normal = lc_march_to_back_face(x, ray, inside, past);
        travelled += past * ray;
        if (dot(normal, normal) < 0.5) break;
        vec3 leaving;
        if (lc_refract(ray, -normal, ior, leaving)) {
            ray = leaving;
            break;
        }
        if (bounce == 1) break;
        x += inside * ray;  // from just inside the face, reflected
        travelled -= (past - inside) * ray;
        ray = reflect(ray, normal);
    }
    exit_point = lc_shaded_point() + travelled * lc_environment.probe_units_per_world;
    return ray;
}
#endif

// What is seen through the surface for index `ior` (dispersion calls it
// once a channel): the ray refracted in (`leaving`, or the reflected ray on
// total internal reflection, `refracts` false) and, for a solid seen from
// outside, carried through it by the material's model and out of its far
// side, looked up from where it leaves. Back faces (the eye inside the
// solid) refract once.
vec3 lc_transmitted_color(vec3 d, vec3 n, vec3 reflected, float ior, bool front, out bool refracts,
                          out vec3 leaving) {
    refracts = lc_transmitted_ray(d, n, reflected, ior, front, leaving);
#ifdef LC_SOLID
    if (refracts && front) {
        vec3 exit_point;
#if defined(LC_SOLID_SPHERE)
        vec3 out_ray = lc_sphere_solid_exit(lc_shaded_point(), leaving, n, lc_environment.thickness, ior, exit_point);
#elif defined(LC_SOLID_BACK_FACES)
        vec3 out_ray = lc_back_face_solid_exit(leaving, ior, exit_point);
#else
        vec3 out_ray = lc_slab_solid_exit(lc_shaded_point(), leaving, n, d, lc_environment.thickness, exit_point);
#endif
        // The exit may lie past the proxy (a solid near a wall): brought inside, as the shaded point is.
        return lc_environment_from(lc_proxy_shaded_point(exit_point, lc_environment.proxy), out_ray);
    }
#endif
    return lc_transmission_color(leaving, refracts);
}
#endif
#endif

#ifdef LC_CUBEMAP_SHADOW
// 1 - the static scene's opacity where the ray to the light leaves the box,
// blurred by a LOD that grows with the distance travelled to get there
// (lc_cubemap_shadow.glsl).
float lc_cubemap_visibility() {
#ifdef LC_SHADOW_LOD_PER_VERTEX
    // The rule at the vertices, interpolated: the fragment skips its
    // arithmetic (bench rows cubemap_soft "lod per vertex").
    float distance;
    vec3 direction = lc_cubemap_shadow_direction(v_shadow_position, lc_cubemap_shadow.params, distance);
    return lc_cubemap_shadow_sample(u_shadow_cubemap, direction, v_shadow_lod, lc_cubemap_shadow.params);
#else
    return lc_cubemap_shadow_visibility(u_shadow_cubemap, v_shadow_position, lc_cubemap_shadow.params);
#endif
}
#endif

#ifdef LC_SHADOW_MAP
// The fraction of PCF taps that see no caster nearer the light. Each tap is
// a hardware comparison with linear filtering (2x2 texels).
float lc_shadow_map_visibility() {
    if (v_light_clip.w <= 0.0) return 1.0;  // behind the light: no caster there
    vec3 p = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
    if (any(lessThan(p.xy, vec2(0.0))) || any(greaterThan(p.xy, vec2(1.0)))) return 1.0;  // outside every caster
    p.z = clamp(p.z, 0.0, 1.0);  // past the far plane is behind every caster
#if defined(LC_PCF16)
    float sum = 0.0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            sum += texture(u_shadow_map, vec3(p.xy + (vec2(x, y) - 1.5) * lc_shadow_map.texel, p.z));
    return sum / 16.0;
#elif defined(LC_PCF4)
    float sum = 0.0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            sum += texture(u_shadow_map, vec3(p.xy + (vec2(x, y) - 0.5) * lc_shadow_map.texel, p.z));
    return sum / 4.0;
#else
    return texture(u_shadow_map, p);
#endif
}
#endif

#ifdef LC_LIT
vec3 lc_lit(vec3 base, vec3 n) {
    float n_dot_l = dot(n, normalize(lc_light.light_from_camera - v_view_direction));
    if (n_dot_l <= 0.0) return base * lc_light.ambient;  // facing away: in its own shadow
    float visibility = 1.0;
#ifdef LC_CUBEMAP_SHADOW
    visibility = min(visibility, lc_cubemap_visibility());
#endif
#ifdef LC_SHADOW_MAP
    visibility = min(visibility, lc_shadow_map_visibility());
#endif
    return base * (lc_light.ambient + lc_light.color * (n_dot_l * visibility));
}
#endif

void main() {
    vec3 base = lc_material.base_color;
#ifdef LC_BASE_TEXTURE
    base *= texture(u_base_texture, v_texcoord).rgb;
#endif
#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
    // Unit length only where a cosine needs it (lighting, refraction,
    // Fresnel): a reflection is the same for a normal of any length.
#if defined(LC_LIT) || defined(LC_REFRACTION)
    vec3 n = normalize(lc_usable_or(v_normal, -v_view_direction));  // no usable normal: face the camera
#else
    vec3 n = lc_usable_or(v_normal, -v_view_direction);
#endif
    bool front = gl_FrontFacing;
    if (!front) n = -n;  // seen from behind (double-sided, or from inside a refractor)
#endif
#ifdef LC_LIT
    base = lc_lit(base, n);
#endif
    vec3 color = base;
#ifdef LC_ENVIRONMENT
#ifdef LC_BLEND
    lc_fallback_weight = lc_blend_weights(v_blend_position, lc_probe_weights);
    lc_fallback_color = base;
#endif
#ifdef LC_REFRACTION
    vec3 d = normalize(v_view_direction);  // refract() and Fresnel take unit vectors
#else
    vec3 d = v_view_direction;
#endif
    vec3 reflected = lc_reflect_unnormalized(d, n);
    vec3 first_ray = reflected;
#ifdef LC_REFRACTION
    // The refracted ray (through the solid, under LC_SOLID_*), or on total
    // internal reflection the reflected one; under LC_DISPERSION each channel
    // at its own index, the green one deciding Fresnel.
    bool refracts;
#ifdef LC_DISPERSION
    vec3 iors = lc_dispersion_iors(lc_environment.ior, lc_environment.dispersion_spread);
    bool refracts_red, refracts_blue;
    vec3 ray_red, ray_blue;
    vec3 environment = vec3(lc_transmitted_color(d, n, reflected, iors.r, front, refracts_red, ray_red).r,
                            lc_transmitted_color(d, n, reflected, iors.g, front, refracts, first_ray).g,
                            lc_transmitted_color(d, n, reflected, iors.b, front, refracts_blue, ray_blue).b);
#else
    vec3 environment = lc_transmitted_color(d, n, reflected, lc_environment.ior, front, refracts, first_ray);
#endif
#ifdef LC_FRESNEL
    if (refracts) {
        float f = lc_schlick_fresnel(dot(-d, n), lc_environment.ior);
        environment = mix(environment, lc_reflection_color(reflected), f);
    }
#endif
#else
    vec3 environment = lc_reflection_color(reflected);
#endif
    color = mix(base, environment, lc_environment.reflectivity);
#ifdef LC_DEBUG_OUTPUT
    if (lc_environment.debug_output == 0) color = lc_lookup_direction(first_ray);
    // (alpha stays lc_material.alpha: the tests clear to alpha 0 and draw opaque, so 1 marks coverage)
    else if (lc_environment.debug_output == 1) color = v_shading_position;
    else if (lc_environment.debug_output == 2) color = normalize(d);
    else color = normalize(n);
#endif
#endif
    o_color = vec4(color, lc_material.alpha);
}
