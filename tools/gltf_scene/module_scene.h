// A loaded glTF scene in the module: its meshes, textures and a probe baked
// by the module's generation stage (lc_cubemap_bake), drawn with the knobs a
// user chooses between. The scene tool's frames and its --measure mode both
// draw through this one class, so what is measured is what is shown.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "scene.h"

namespace lc_gltf {

// Where the probe is and what its proxy is.
struct ProbePlacement {
    glm::vec3 capture{0.0f};
    glm::vec3 box_min{0.0f}, box_max{0.0f};  // the proxy box (world space)
};

// The probe fitted to the scene: the box of the static geometry's bounds
// (grown by a hair so every surface lies inside), captured at its centre.
ProbePlacement fit_probe(const Scene& scene);

// A point or sphere light (--light), outside the probe's box for cubemap
// shadows to apply (sunlight through a scene's openings).
struct Light {
    glm::vec3 position{0.0f};
    float radius = 0.0f;  // 0 = a point light
};

// How the light's shadows are drawn.
enum class Shadows {
    kNone,              // lit, no shadow (--measure's control)
    kCubemapSoftness,   // the probe's alpha, LOD by lc_light_desc.softness
    kCubemapAreaLight,  // the probe's alpha, LOD by the light's radius (needs a radius)
    kShadowMap,         // every instance a shadow-map caster
    kBoth               // cubemap shadows (softness) and the shadow map, the darker
};

// The knobs of one way of drawing the scene: one row of --measure.
struct Settings {
    uint32_t cube_size = 256;             // the probe's face size
    lc_mip_mode mips = LC_MIPS_FILTERED;  // the probe's chain
    lc_proxy proxy = LC_PROXY_BOX;        // INFINITE, BOX or SPHERE (the box's circumsphere)
    lc_correction correction = LC_CORRECTION_PER_FRAGMENT;
    lc_glossy glossy = LC_GLOSSY_FILTERED_LEVEL;  // for rough materials
    bool roughness = true;                        // false: every material a mirror (roughness 0)
    Shadows shadows = Shadows::kCubemapSoftness;  // with a light
    float softness = LC_DEFAULT_SOFTNESS;
    uint32_t shadow_map_size = 1024;
};

// What draw() shows.
enum class View {
    kFrame,    // every instance with its material (lit, with shadows, if there is a light)
    kMirrors,  // the environment term alone (reflectivity 1) on every instance whose material
               // reflects (reflectivity > 0), nothing else: what --measure compares with the
               // traced reflection
    kDiffuse   // every instance white and lit, no environment: the shadowed diffuse term
               // --measure compares with the traced light's visibility times N.L
};

struct Camera {
    glm::vec3 eye{0.0f}, target{0.0f, 0.0f, -1.0f};
    float fov_degrees = 60.0f;
    // World to clip for a square image, near and far planes fitted to `scene`.
    glm::mat4 view_projection(const Scene& scene) const;
};

// The tool's default view: the probe's capture point seen from outside the
// scene's bounds, above and to one side (--camera puts it inside a room).
Camera default_camera(const Scene& scene, const ProbePlacement& probe);

class ModuleScene {
public:
    ModuleScene() = default;
    ModuleScene(const ModuleScene&) = delete;  // it owns the module's handles
    ModuleScene& operator=(const ModuleScene&) = delete;
    // Uploads every mesh and texture; logs through ctx's log. Returns false
    // with one line in *error on the module's first failing call.
    // `light` may be null (no light: the frames are unlit).
    bool create(lc_context* ctx, const Scene& scene, const ProbePlacement& probe, const Light* light,
                std::string* error);
    ~ModuleScene();

    // Makes what `settings` draw with, unless an earlier call made it: the
    // probe's cubemap baked at its size and mip mode, its probes (box,
    // infinite, sphere), and with a light, a light of its shadows (its shadow
    // map rendered once, every instance a caster: the scene is static).
    // Everything prepared is kept until the scene is destroyed, so draws of
    // several settings can follow each other without a re-bake (what
    // --measure's round-robin timing needs). Returns false with *error.
    bool prepare(const Settings& settings, std::string* error);

    // Draws `view` of every instance into the bound framebuffer with the
    // host's viewport (the caller clears it), with what prepare(settings)
    // made; false with *error if it was not prepared, or a draw fails.
    bool draw(const Camera& camera, const Settings& settings, View view, std::string* error);

    // The draws draw() makes, for lc_prepare (and timing); empty where
    // prepare(settings) was not called.
    std::vector<lc_draw_desc> draws(const Camera& camera, const Settings& settings, View view) const;

private:
    // A cubemap baked at one size and mip mode, and its probes.
    struct Bake {
        uint32_t size = 0;
        lc_mip_mode mips = LC_MIPS_NONE;
        lc_cubemap cubemap{0};
        lc_probe box{0};  // also the lights' shadow probe: cubemap shadows need a box
        lc_probe infinite{0}, sphere{0};
        lc_probe probe(lc_proxy proxy) const;
    };
    // A light with one way of casting shadows, over one bake's box probe.
    struct LightSetup {
        Shadows shadows = Shadows::kNone;
        float softness = 0.0f;
        uint32_t map_size = 0;
        size_t bake = 0;
        lc_light light{0};
    };

    lc_material base_material(const Instance& instance) const;  // colour, texture, sidedness
    const Bake* find_bake(const Settings& settings) const;
    const LightSetup* find_light(const Settings& settings) const;
    bool bake(const Settings& settings, std::string* error);
    bool make_light(const Settings& settings, std::string* error);

    lc_context* ctx_ = nullptr;
    const Scene* scene_ = nullptr;
    ProbePlacement placement_;
    std::vector<lc_mesh> meshes_;
    std::vector<lc_texture> textures_;
    std::vector<Bake> bakes_;
    std::vector<LightSetup> lights_;
    bool has_light_ = false;
    Light light_desc_;
};

}  // namespace lc_gltf
