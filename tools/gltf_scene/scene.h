// A glTF 2.0 scene as the tool holds it, independent of GL and of Embree:
// what load_gltf() reads, what module_scene.h draws with the module and what
// reference_scene.h traces with the ground truth. Every primitive is a
// triangle list (strips and fans unrolled, counter-clockwise front faces in
// object space, as glTF defines them); each node that holds a mesh becomes
// one Instance per primitive, with its world matrix (the node hierarchy's
// matrices and TRS composed), a mirroring one included.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lc_gltf {

struct Texture {
    uint32_t width = 0, height = 0;
    // width * height * 4, row 0 first (glTF's top row, at t = 0); RGB linear
    // (the file's sRGB texels decoded), alpha as stored
    std::vector<uint8_t> rgba8;
};

// glTF's metallic-roughness material, and how the module reads it (the
// mapping is documented in tools/gltf_scene/README.md).
struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};  // baseColorFactor, linear
    int base_texture = -1;       // into Scene::textures; -1 = none
    float metallic = 1.0f, roughness = 1.0f;
    bool double_sided = false;
    // The module's reflectivity (the environment's weight over the base colour).
    float reflectivity() const;
    // Whether it reflects at all: what the tool draws with an environment,
    // and --measure compares with the traced reflection.
    bool reflects() const { return reflectivity() > 0.0f; }
    // The module's GGX roughness: glTF's, which is the same parameter.
    float module_roughness() const { return roughness; }
};

struct Mesh {
    std::string name;                  // "mesh name/primitive index"
    std::vector<glm::vec3> positions;  // object space
    std::vector<glm::vec3> normals;    // per vertex; computed from the faces when the file has none
    std::vector<glm::vec2> texcoords;  // TEXCOORD_0; empty = none
    std::vector<uint32_t> indices;     // triangle list
    int material = -1;                 // into Scene::materials; -1 = glTF's default material
};

struct Instance {
    int mesh = -1;
    glm::mat4 model{1.0f};  // object to world
    std::string node;       // the node's name, for messages
};

struct Scene {
    std::vector<Texture> textures;
    std::vector<Material> materials;
    std::vector<Mesh> meshes;
    std::vector<Instance> instances;
    glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};  // world space, of every instance
    std::vector<std::string> warnings;             // one line each (e.g. points or lines skipped)

    // The material an instance is drawn with (glTF's default for -1).
    const Material& material_of(const Instance& instance) const;
};

// Reads a .gltf (with its buffers and images, external or embedded) or a
// .glb. Returns false with one line in *error (which names the file and what
// is wrong: not glTF, truncated, an index out of range, a NaN or infinite
// value, no triangles) and leaves *out empty. What it skips (primitives of
// points or lines) it names in Scene::warnings.
bool load_gltf(const std::string& path, Scene* out, std::string* error);

}  // namespace lc_gltf
