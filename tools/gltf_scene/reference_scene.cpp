#include "reference_scene.h"

#include <map>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>

namespace lc_gltf {

namespace {

// The base texture times the base colour factor, as the module's unlit draw
// multiplies them (the truth's meshes show a texture or a colour, not both).
lc_ref::Texture tinted(const Texture& texture, glm::vec3 factor) {
    lc_ref::Texture out;
    out.width = texture.width;
    out.height = texture.height;
    out.rgba8 = texture.rgba8;
    for (size_t i = 0; i < out.rgba8.size(); i += 4) {
        for (int c = 0; c < 3; ++c)
            out.rgba8[i + size_t(c)] = uint8_t(float(out.rgba8[i + size_t(c)]) * factor[c] + 0.5f);
    }
    return out;
}

lc_ref::Mesh world_mesh(const Mesh& mesh, const glm::mat4& model) {
    lc_ref::Mesh out;
    const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(model));
    for (const glm::vec3& p : mesh.positions) out.positions.push_back(glm::vec3(model * glm::vec4(p, 1.0f)));
    for (const glm::vec3& n : mesh.normals) out.normals.push_back(normal_matrix * n);
    out.texcoords = mesh.texcoords;
    out.indices = mesh.indices;
    // A mirroring matrix turns the winding over: swap two corners so the
    // faces counter-clockwise in object space stay the front in world space.
    if (glm::determinant(glm::mat3(model)) < 0.0f) {
        for (size_t i = 0; i + 2 < out.indices.size(); i += 3) std::swap(out.indices[i + 1], out.indices[i + 2]);
    }
    return out;
}

enum class Which { kAll, kMirrors };

std::unique_ptr<lc_ref::Scene> build(const Scene& scene, Which which) {
    auto out = std::make_unique<lc_ref::Scene>();
    std::map<std::pair<int, const Material*>, int> textures;  // (texture, material) -> truth's texture
    for (const Instance& instance : scene.instances) {
        const Material& material = scene.material_of(instance);
        if (which == Which::kMirrors && !material.reflects()) continue;
        const Mesh& mesh = scene.meshes[size_t(instance.mesh)];
        lc_ref::Mesh world = world_mesh(mesh, instance.model);
        world.color = glm::vec3(material.base_color);
        if (material.base_texture >= 0 && !mesh.texcoords.empty()) {
            const auto key = std::make_pair(material.base_texture, &material);
            auto found = textures.find(key);
            if (found == textures.end()) {
                const int added = out->add_texture(tinted(scene.textures[size_t(material.base_texture)], world.color));
                found = textures.emplace(key, added).first;
            }
            world.texture = found->second;
        }
        out->add_mesh(std::move(world));
    }
    out->commit();
    return out;
}

}  // namespace

std::vector<size_t> mirror_instances(const Scene& scene) {
    std::vector<size_t> out;
    for (size_t i = 0; i < scene.instances.size(); ++i)
        if (scene.material_of(scene.instances[i]).reflects()) out.push_back(i);
    return out;
}

std::unique_ptr<lc_ref::Scene> reference_environment(const Scene& scene) { return build(scene, Which::kAll); }

std::unique_ptr<lc_ref::Scene> reference_mirrors(const Scene& scene) { return build(scene, Which::kMirrors); }

float reflection_start_offset(const lc_ref::Scene& environment) { return 1e-4f * environment.extent(); }

}  // namespace lc_gltf
