// The ground truth: an Embree ray tracer over the same triangle scenes the GL
// tests draw. It shares no intersection code with the module, so a bug in the
// module's ray/box math cannot hide on both sides of a comparison.
//
// Conventions, matching what GL does with the same data:
// - Textures are RGBA8, row 0 first as glTexImage2D takes it (t = 0), sampled
//   like GL_LINEAR on level 0: texel centres at (i + 0.5) / width.
// - Normals are interpolated across a triangle with its barycentrics and then
//   normalized, as a fragment shader's normalize(v_normal) does; a triangle
//   seen from its back (clockwise on screen, i.e. dot(geometric normal,
//   ray) > 0 with the geometric normal from counter-clockwise winding) has its
//   shading normal flipped, as gl_FrontFacing does for double-sided materials.
// - Cubemap faces follow the OpenGL ES 3.0 face orientation (table 3.21).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace lc_ref {

struct Texture {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba8;  // width * height * 4, row 0 at t = 0
};

enum class Wrap { kClampToEdge, kRepeat };

// GL_LINEAR sampling of level 0 at texture coordinate st; RGB in [0, 1].
glm::vec3 sample_linear(const Texture& texture, glm::vec2 st, Wrap wrap);

struct Mesh {
    std::vector<glm::vec3> positions;  // world space
    std::vector<glm::vec3> normals;    // per vertex; empty = the flat geometric normal
    std::vector<glm::vec2> texcoords;  // per vertex; empty = none (then `color` is used)
    std::vector<uint32_t> indices;     // triangle list, counter-clockwise front faces
    glm::vec3 color{1.0f};             // the surface colour without a texture
    int texture = -1;                  // index returned by Scene::add_texture, or -1
    Wrap wrap = Wrap::kRepeat;
};

struct Hit {
    bool hit = false;
    float t = 0.0f;
    glm::vec3 position{0.0f};
    glm::vec3 geometric_normal{0.0f};  // unit, from counter-clockwise winding
    glm::vec3 shading_normal{0.0f};    // unit, interpolated; flipped toward the ray's origin on back faces
    bool front_face = true;
    glm::vec2 texcoord{0.0f};
    int mesh = -1;
};

// An Embree scene. Build it with add_texture/add_mesh, then commit() once;
// after that every const member is safe to call from many threads.
class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    int add_texture(Texture texture);
    int add_mesh(Mesh mesh);
    void commit();

    // The nearest hit with t in (t_near, inf); t is in units of |direction|
    // (hit.position = origin + t * direction). A zero direction hits nothing.
    Hit intersect(glm::vec3 origin, glm::vec3 direction, float t_near = 0.0f) const;

    // Whether any surface, front or back face, lies along the ray with t in
    // (t_near, t_far); t in units of |direction|, as for intersect(). Embree's
    // occlusion query decides, so shadows share no math with the module.
    bool occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const;

    // The colour of the nearest surface along the ray: its texture sampled at
    // the hit's texcoord, or its colour. Black when nothing is hit.
    glm::vec3 color_along(glm::vec3 origin, glm::vec3 direction, float t_near = 0.0f) const;

    // The same colour for a hit this scene's intersect() returned.
    glm::vec3 color_at(const Hit& hit) const;

    const Mesh& mesh(int index) const;

    // The diagonal of the committed scene's bounding box (0 when empty): the
    // scale that rays leaving a surface of this scene offset their start by.
    float extent() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct View {
    glm::mat4 view_projection{1.0f};  // world to clip, as the GL test draws with
    glm::vec3 eye{0.0f};              // world-space camera position
    uint32_t width = 0, height = 0;
};

// A traced image: linear RGB in [0, 1] per pixel, top row first (image
// order, like lc_platform_read_rgba8), and a mask of the pixels whose primary
// ray hit a surface.
struct Image {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> rgb;
    std::vector<uint8_t> mask;
    // RGBA8 (rounded, alpha 255), top row first.
    std::vector<uint8_t> rgba8() const;
};

struct Light;

// The environment as a lit draw shows it: each surface the secondary ray
// hits is its colour times (ambient + color * max(N.L, 0) * visibility), N
// its shading normal, the visibility light_visibility()'s through the
// environment itself. Nothing hit is black, as without it.
struct Lighting {
    const Light* light = nullptr;  // required
    glm::vec3 color{1.0f};
    glm::vec3 ambient{0.0f};
};

// What to follow after the primary ray hits a surface of `surfaces`.
struct SecondaryRay {
    enum class Kind {
        kReflection,    // reflect(D, N), traced in the environment
        kRefraction,    // one interface: refract(D, N, eta) from the hit, traced in the
                        // environment; total internal reflection gives the reflection
        kTwoInterfaces  // a solid: refract in, find the exit through `surfaces`, refract
                        // out (internal reflections followed up to max_bounces), then trace
    };
    Kind kind = Kind::kReflection;
    // Index of refraction of the surface's inside relative to the side the
    // camera is on: entering through a front face uses eta = 1 / ior, leaving
    // through a back face eta = ior. 1.33 water, 1.5 glass.
    float ior = 1.0f;
    // Chromatic dispersion as glTF's KHR_materials_dispersion defines it:
    // 20 / the Abbe number (0 = none; about 0.3 crown glass, 0.6 flint).
    // With dispersion > 0 refraction traces red, green and blue each with its
    // own index, (ior - s, ior, ior + s) with the half spread
    // s = (ior - 1) * 0.025 * dispersion (the red kept at least 1 where ior
    // is), and each channel keeps its own colour channel of what its ray sees. 0 is one trace, as without it.
    // Refraction and two interfaces only; reflection ignores it. trace()
    // throws std::invalid_argument for a negative dispersion.
    float dispersion = 0.0f;
    int max_bounces = 8;
    const Lighting* lighting = nullptr;  // null: the environment's colours as they are (unlit)
    // Where a reflected or (one-interface) refracted ray starts, in world
    // units along it from the shaded point: 0 = at the point, right when
    // `environment` does not hold the surface; a hair (1e-4 of the scene's
    // extent, say) when it does, so the ray does not meet its own surface at
    // t = 0 and surfaces that reflect each other can share one scene.
    float start_offset = 0.0f;
};

// For every pixel centre: the primary ray from `view.eye` through it (the
// pixel's far-plane point un-projected), its nearest hit in `surfaces`, then
// the colour the secondary ray sees in `environment`. Pixels that miss
// `surfaces` are black with mask 0. Runs on all hardware threads.
Image trace(const Scene& surfaces, const Scene& environment, const View& view, const SecondaryRay& ray);

// The colour the primary rays see directly (no secondary ray); for checks.
Image trace_primary(const Scene& scene, const View& view);

// Which mesh of `scene` (Scene::add_mesh's index) each pixel's primary ray
// hits first, -1 where it hits none; top row first, like Image. With it a
// truth traced once per material can be put together pixel by pixel.
std::vector<int> primary_meshes(const Scene& scene, const View& view);

// The truth of a glossy reflection. A glossy pixel here is the mean colour
// seen along the reflected directions of GGX microfacet normals with
// alpha = roughness^2: half vectors h importance-sampled from D(h) (h.n),
// each reflecting the view ray into reflect(D, h) and weighted equally, as a
// filter of the cubemap over that lobe weighs it. Directions that reflect
// below the surface (r.n <= 0) are left out (no light from inside); no
// Fresnel or Smith factor (the module's reflectivity and roughness are
// those of this lobe alone). The samples are a Fibonacci lattice of
// `samples` points on [0, 1)^2 (so noise falls faster than 1/sqrt(n)),
// shifted per pixel by a hash of (seed, pixel): images of different seeds are
// independent estimates of the same mean, and two of them measure its noise.
struct GlossyRay {
    float roughness = 0.0f;  // GGX alpha = roughness^2; 0 = the mirror direction only
    int samples = 256;       // reflected directions per pixel, >= 1
    uint32_t seed = 1;
    float start_offset = 0.0f;  // as SecondaryRay::start_offset (without a proxy)
};

// An axis-aligned box proxy and the capture point inside it.
struct BoxProxy {
    glm::vec3 box_min{0.0f}, box_max{0.0f}, capture{0.0f};
};

// The glossy truth of every pixel whose primary ray hits `surfaces`, each
// sampled direction traced in `environment` (the real scene). With `proxy`,
// each sampled ray is instead intersected with the proxy's box at Q and
// `environment` is read from the capture point along C->Q: what a perfect
// filter of an ideal (unlimited resolution) cubemap gives through that
// proxy, so the proxy's error and the filtering's error can be told apart.
// Throws std::invalid_argument for samples < 1 or roughness outside [0, 1].
// Runs on all hardware threads.
Image trace_glossy(const Scene& surfaces, const Scene& environment, const View& view, const GlossyRay& ray,
                   const BoxProxy* proxy = nullptr);

// A light for visibility queries: a point, or a sphere of `radius` sampled
// over the disc it presents to the shaded point.
struct Light {
    glm::vec3 position{0.0f};
    float radius = 0.0f;  // 0 = point light (hard shadows)
    int samples = 256;    // with radius > 0: stratified, deterministic samples of that disc
};

// The fraction of `light` that `point` sees past `occluders` (0..1). Shadow
// rays start a little off the surface along `normal` (flipped toward the light
// if it faces away; scaled by occluders.extent()) and stop just before the
// light sample. Visibility is geometric only: it does not include N.L.
// Throws std::invalid_argument for a negative radius, or radius > 0 with
// samples < 1.
float light_visibility(const Scene& occluders, glm::vec3 point, glm::vec3 normal, const Light& light);

// Per pixel of a view, what a lit draw of `receivers` needs from the truth:
// where the primary ray hits, max(N.L, 0) with the shading normal, and the
// light's visibility there through `occluders`. Top row first, like Image.
// The primary rays and hits are trace()'s; visibility is light_visibility()
// at the hit with its geometric normal, which leaves the flat triangle
// cleanly where an interpolated normal may point into it.
struct LightImage {
    uint32_t width = 0, height = 0;
    std::vector<float> visibility;    // 0..1; 0 where mask is 0
    std::vector<float> n_dot_l;       // max(dot(N, unit(L - P)), 0); 0 where mask is 0
    std::vector<glm::vec3> position;  // world-space hit point
    std::vector<uint8_t> mask;        // 1 where the primary ray hit `receivers`
    // The diffuse term a white surface, white light of intensity 1 and no ambient give:
    // n_dot_l * visibility, per pixel.
    std::vector<float> diffuse() const;
    // That term as grey RGBA8 (rounded, alpha 255), top row first: what a
    // white lit draw writes, to compare with it.
    std::vector<uint8_t> diffuse_rgba8() const;
};
LightImage trace_light(const Scene& receivers, const Scene& occluders, const View& view, const Light& light);

// Six RGBA8 cubemap faces of size x size (GL face order +X -X +Y -Y +Z -Z
// and orientation, row 0 first) of `environment` seen from `capture`. Each
// texel averages samples_per_axis^2 rays spread over its footprint (1 = the
// texel centre only). Runs on all hardware threads.
std::vector<std::vector<uint8_t>> render_cubemap(const Scene& environment, glm::vec3 capture, int size,
                                                 int samples_per_axis = 1);

// The world direction of point (s, t) in [0, 1]^2 of a cubemap face.
glm::vec3 cube_face_direction(int face, float s, float t);

}  // namespace lc_ref
