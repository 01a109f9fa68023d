#include "module_scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lc_gltf {

namespace {

// The ambient light of a lit frame: enough to show what the light misses.
constexpr float kAmbient = 0.2f;

glm::vec3 centre(const Scene& scene) { return 0.5f * (scene.bounds_min + scene.bounds_max); }
float diagonal(const Scene& scene) { return glm::length(scene.bounds_max - scene.bounds_min); }

bool check(lc_result result, const char* call, std::string* error) {
    if (result == LC_OK) return true;
    *error = std::string(call) + " failed: " + lc_result_string(result);
    return false;
}

void copy_matrix(const glm::mat4& m, float out[16]) { std::copy_n(glm::value_ptr(m), 16, out); }
void copy_vec3(glm::vec3 v, float out[3]) { std::copy_n(glm::value_ptr(v), 3, out); }

}  // namespace

ProbePlacement fit_probe(const Scene& scene) {
    // Grown by a thousandth of the diagonal: surfaces on the bounds (a room's
    // walls) lie inside the box rather than on its faces.
    const glm::vec3 margin(1e-3f * std::max(diagonal(scene), 1e-6f));
    ProbePlacement p;
    p.box_min = scene.bounds_min - margin;
    p.box_max = scene.bounds_max + margin;
    p.capture = centre(scene);
    return p;
}

glm::mat4 Camera::view_projection(const Scene& scene) const {
    glm::vec3 forward = target - eye;
    if (glm::length(forward) <= 0.0f) forward = glm::vec3(0, 0, -1);
    forward = glm::normalize(forward);
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    // Near and far from the farthest corner of the bounds: every surface in
    // front of the eye between them, with depth precision for the scene's scale.
    float farthest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? scene.bounds_max.x : scene.bounds_min.x,
                          (corner & 2) ? scene.bounds_max.y : scene.bounds_min.y,
                          (corner & 4) ? scene.bounds_max.z : scene.bounds_min.z);
        farthest = std::max(farthest, glm::length(p - eye));
    }
    const float far_plane = std::max(farthest * 1.01f, 1e-3f);
    const float near_plane = far_plane * 1e-4f;
    return glm::perspective(glm::radians(fov_degrees), 1.0f, near_plane, far_plane) *
           glm::lookAt(eye, eye + forward, up);
}

Camera default_camera(const Scene& scene, const ProbePlacement& probe) {
    // From outside the bounds, above and to one side, at the distance where
    // the bounding sphere fills the 60 degree view.
    Camera camera;
    camera.target = probe.capture;
    const float radius = std::max(0.5f * diagonal(scene), 1e-3f);
    camera.eye = camera.target + glm::normalize(glm::vec3(0.6f, 0.5f, 1.0f)) * (radius * 2.1f);
    return camera;
}

bool ModuleScene::create(lc_context* ctx, const Scene& scene, const ProbePlacement& probe, const Light* light,
                         std::string* error) {
    ctx_ = ctx;
    scene_ = &scene;
    placement_ = probe;
    has_light_ = light != nullptr;
    if (light) light_desc_ = *light;
    for (const Mesh& mesh : scene.meshes) {
        lc_mesh_desc desc{};
        desc.positions = glm::value_ptr(mesh.positions[0]);
        desc.normals = glm::value_ptr(mesh.normals[0]);
        desc.texcoords = mesh.texcoords.empty() ? nullptr : glm::value_ptr(mesh.texcoords[0]);
        desc.vertex_count = uint32_t(mesh.positions.size());
        desc.indices = mesh.indices.data();
        desc.index_count = uint32_t(mesh.indices.size());
        desc.label = mesh.name.c_str();
        lc_mesh handle{};
        if (!check(lc_mesh_create(ctx, &desc, &handle), "lc_mesh_create", error)) return false;
        meshes_.push_back(handle);
    }
    for (const Texture& texture : scene.textures) {
        lc_texture_desc desc{};
        desc.image = {texture.width, texture.height, texture.rgba8.data()};
        desc.label = "glTF base colour";
        lc_texture handle{};
        if (!check(lc_texture_create(ctx, &desc, &handle), "lc_texture_create", error)) return false;
        textures_.push_back(handle);
    }
    return true;
}

ModuleScene::~ModuleScene() {
    if (!ctx_) return;
    for (const LightSetup& l : lights_) lc_light_destroy(ctx_, l.light);
    for (const Bake& b : bakes_) {
        for (lc_probe p : {b.box, b.infinite, b.sphere})
            if (p.id) lc_probe_destroy(ctx_, p);
        lc_cubemap_destroy(ctx_, b.cubemap);
    }
    for (lc_texture t : textures_) lc_texture_destroy(ctx_, t);
    for (lc_mesh m : meshes_) lc_mesh_destroy(ctx_, m);
}

lc_probe ModuleScene::Bake::probe(lc_proxy proxy) const {
    return proxy == LC_PROXY_INFINITE ? infinite : proxy == LC_PROXY_SPHERE ? sphere : box;
}

lc_material ModuleScene::base_material(const Instance& instance) const {
    const Material& m = scene_->material_of(instance);
    lc_material out{};
    copy_vec3(glm::vec3(m.base_color), out.base_color);
    if (m.base_texture >= 0) out.base_texture = textures_[size_t(m.base_texture)];
    out.double_sided = m.double_sided;
    return out;
}

const ModuleScene::Bake* ModuleScene::find_bake(const Settings& settings) const {
    for (const Bake& b : bakes_)
        if (b.size == settings.cube_size && b.mips == settings.mips) return &b;
    return nullptr;
}

const ModuleScene::LightSetup* ModuleScene::find_light(const Settings& settings) const {
    const Bake* bake = find_bake(settings);
    for (const LightSetup& l : lights_) {
        if (l.shadows != settings.shadows || (bake && l.bake != size_t(bake - bakes_.data()))) continue;
        const bool soft = settings.shadows == Shadows::kCubemapSoftness || settings.shadows == Shadows::kBoth;
        const bool mapped = settings.shadows == Shadows::kShadowMap || settings.shadows == Shadows::kBoth;
        if ((!soft || l.softness == settings.softness) && (!mapped || l.map_size == settings.shadow_map_size))
            return &l;
    }
    return nullptr;
}

bool ModuleScene::bake(const Settings& settings, std::string* error) {
    std::vector<lc_bake_item> items;
    for (const Instance& instance : scene_->instances) {
        lc_bake_item item{};
        item.mesh = meshes_[size_t(instance.mesh)];
        item.material = base_material(instance);
        copy_matrix(instance.model, item.model);
        items.push_back(item);
    }
    const float scale = std::max(diagonal(*scene_), 1e-3f);
    lc_bake_desc desc{};
    copy_vec3(placement_.capture, desc.position);
    desc.size = settings.cube_size;
    desc.mips = settings.mips;
    desc.items = items.data();
    desc.item_count = uint32_t(items.size());
    desc.near_plane = scale * 1e-4f;
    desc.far_plane = scale * 2.0f;
    desc.label = "glTF scene probe";
    Bake b;
    b.size = settings.cube_size;
    b.mips = settings.mips;
    if (!check(lc_cubemap_bake(ctx_, &desc, &b.cubemap), "lc_cubemap_bake", error)) return false;
    bakes_.push_back(b);  // destroyed with the scene from here on, probes included
    Bake& kept = bakes_.back();

    lc_probe_desc box{};
    box.cubemap = kept.cubemap;
    box.proxy = LC_PROXY_BOX;
    copy_vec3(placement_.capture, box.position);
    copy_vec3(placement_.box_min, box.box_min);
    copy_vec3(placement_.box_max, box.box_max);
    box.label = "glTF scene probe (box)";
    lc_probe_desc infinite = box;
    infinite.proxy = LC_PROXY_INFINITE;
    infinite.label = "glTF scene probe (infinite)";
    lc_probe_desc sphere = box;  // the box's circumsphere
    sphere.proxy = LC_PROXY_SPHERE;
    copy_vec3(0.5f * (placement_.box_min + placement_.box_max), sphere.sphere_center);
    sphere.sphere_radius = 0.5f * glm::length(placement_.box_max - placement_.box_min);
    sphere.label = "glTF scene probe (sphere)";
    return check(lc_probe_create(ctx_, &box, &kept.box), "lc_probe_create", error) &&
           check(lc_probe_create(ctx_, &infinite, &kept.infinite), "lc_probe_create", error) &&
           check(lc_probe_create(ctx_, &sphere, &kept.sphere), "lc_probe_create", error);
}

bool ModuleScene::make_light(const Settings& settings, std::string* error) {
    const Bake* bake = find_bake(settings);
    const bool cubemap_shadows = settings.shadows == Shadows::kCubemapSoftness ||
                                 settings.shadows == Shadows::kCubemapAreaLight || settings.shadows == Shadows::kBoth;
    const bool shadow_map = settings.shadows == Shadows::kShadowMap || settings.shadows == Shadows::kBoth;
    LightSetup setup;
    setup.shadows = settings.shadows;
    setup.softness = settings.softness;
    setup.map_size = shadow_map ? settings.shadow_map_size : 0;
    setup.bake = size_t(bake - bakes_.data());
    lc_light_desc desc{};
    copy_vec3(light_desc_.position, desc.position);
    if (cubemap_shadows) desc.shadow_probe = bake->box;
    desc.softness = settings.softness;
    if (settings.shadows == Shadows::kCubemapAreaLight) {
        if (light_desc_.radius <= 0.0f) {
            *error = "area-light shadows need a light radius (--light x,y,z,radius)";
            return false;
        }
        desc.radius = light_desc_.radius;
    }
    desc.shadow_map_size = setup.map_size;
    desc.label = "glTF scene light";
    if (!check(lc_light_create(ctx_, &desc, &setup.light), "lc_light_create", error)) return false;
    lights_.push_back(setup);
    if (!shadow_map) return true;
    std::vector<lc_shadow_caster> casters;
    for (const Instance& instance : scene_->instances) {
        lc_shadow_caster caster{};
        caster.mesh = meshes_[size_t(instance.mesh)];
        copy_matrix(instance.model, caster.model);
        casters.push_back(caster);
    }
    return check(lc_light_render_shadow_map(ctx_, setup.light, casters.data(), uint32_t(casters.size())),
                 "lc_light_render_shadow_map", error);
}

bool ModuleScene::prepare(const Settings& settings, std::string* error) {
    if (!ctx_) {
        *error = "ModuleScene::prepare before create";
        return false;
    }
    if (!find_bake(settings) && !bake(settings, error)) return false;
    return !has_light_ || find_light(settings) || make_light(settings, error);
}

std::vector<lc_draw_desc> ModuleScene::draws(const Camera& camera, const Settings& settings, View view) const {
    std::vector<lc_draw_desc> out;
    const Bake* bake = scene_ ? find_bake(settings) : nullptr;
    const LightSetup* light = has_light_ ? find_light(settings) : nullptr;
    if (!bake || (has_light_ && !light)) return out;
    const glm::mat4 view_projection = camera.view_projection(*scene_);
    for (const Instance& instance : scene_->instances) {
        const Material& m = scene_->material_of(instance);
        lc_draw_desc d{};
        d.mesh = meshes_[size_t(instance.mesh)];
        d.material = base_material(instance);
        lc_material& material = d.material;
        const bool reflects = m.reflects();
        if (view == View::kMirrors && !reflects) continue;
        if (reflects && view != View::kDiffuse) {
            material.environment = bake->probe(settings.proxy);
            material.reflectivity = view == View::kMirrors ? 1.0f : m.reflectivity();
            material.roughness = settings.roughness ? m.module_roughness() : 0.0f;
            material.correction = settings.correction;
            material.glossy = settings.glossy;
        }
        if (view == View::kDiffuse) {
            material.base_color[0] = material.base_color[1] = material.base_color[2] = 1.0f;
            material.base_texture = lc_texture{0};
        }
        if (has_light_ && view != View::kMirrors) {
            d.light = light->light;
            if (view == View::kFrame) d.ambient[0] = d.ambient[1] = d.ambient[2] = kAmbient;
        }
        copy_matrix(instance.model, d.model);
        copy_matrix(view_projection, d.view_projection);
        copy_vec3(camera.eye, d.camera_position);
        out.push_back(d);
    }
    return out;
}

bool ModuleScene::draw(const Camera& camera, const Settings& settings, View view, std::string* error) {
    if (!find_bake(settings) || (has_light_ && !find_light(settings))) {
        *error = "ModuleScene::draw of settings not prepared";
        return false;
    }
    if (!check(lc_begin(ctx_), "lc_begin", error)) return false;
    bool ok = true;
    for (const lc_draw_desc& d : draws(camera, settings, view)) {
        if (!check(lc_draw(ctx_, &d), "lc_draw", error)) {
            ok = false;
            break;
        }
    }
    const lc_result end = lc_end(ctx_);
    return ok && check(end, "lc_end", error);
}

}  // namespace lc_gltf
