// A small glTF 2.0 writer: the example scene `gltf_scene --write-example`
// writes, and the files the tool's tests generate at test time (valid scenes
// and each kind of malformed one) instead of checking binaries in. It writes
// JSON by hand, only what those need, with one binary buffer (base64 in a
// .gltf, the BIN chunk of a .glb).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lc_gltf {

// glTF's numbers for what the tests use.
enum GltfComponent : int { kGltfByte = 5120, kGltfU8 = 5121, kGltfU16 = 5123, kGltfU32 = 5125, kGltfFloat = 5126 };
enum GltfMode : int { kGltfPoints = 0, kGltfLines = 1, kGltfTriangles = 4, kGltfStrip = 5, kGltfFan = 6 };

class GltfWriter {
public:
    // Appends bytes to the buffer (4-byte aligned) as a bufferView; returns its index.
    int add_view(const void* data, size_t bytes, uint32_t stride = 0);
    template <typename T>
    int add_view(const std::vector<T>& values, uint32_t stride = 0) {
        return add_view(values.data(), values.size() * sizeof(T), stride);
    }
    // An accessor of `count` elements of `type` ("SCALAR", "VEC2", "VEC3") in `view` at `offset`.
    int add_accessor(int view, size_t offset, int component, size_t count, const std::string& type,
                     bool normalized = false);
    // Tightly packed floats: a view and its accessor.
    int add_vec3(const std::vector<glm::vec3>& values);
    int add_vec2(const std::vector<glm::vec2>& values);
    template <typename T>
    int add_indices(const std::vector<T>& values, int component) {
        return add_accessor(add_view(values), 0, component, values.size(), "SCALAR");
    }

    // A PNG of `rgba8` (width x height, row 0 first) as an image in the buffer, and a texture of it.
    int add_texture(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba8);

    // Raw JSON objects, appended as they are: a material, a mesh ({"primitives": [...]}), a node.
    int add_material(const std::string& json);
    int add_mesh(const std::string& json);
    int add_node(const std::string& json);
    void set_scene_nodes(const std::vector<int>& roots) { roots_ = roots; }

    // A primitive's JSON: attributes POSITION, NORMAL (-1 = none), TEXCOORD_0 (-1 = none).
    static std::string primitive(int position, int normal, int texcoord, int indices, int material,
                                 int mode = kGltfTriangles);

    std::string json(bool embedded_buffer) const;  // embedded: the buffer as a base64 data URI
    std::vector<uint8_t> glb() const;
    const std::vector<uint8_t>& buffer() const { return buffer_; }
    std::vector<uint8_t>& mutable_buffer() { return buffer_; }  // for tests that spoil it

    // Write the .gltf (embedded buffer) or .glb; false if the file cannot be written.
    bool write_gltf(const std::string& path) const;
    bool write_glb(const std::string& path) const;

private:
    std::vector<uint8_t> buffer_;
    std::vector<std::string> views_, accessors_, images_, textures_, materials_, meshes_, nodes_;
    std::vector<int> roots_;
};

bool write_file(const std::string& path, const std::string& bytes);

// The example scene (the tests' too), a 4 x 3 x 4 m room (-2..2, 0..3, -2..2) of
// single-sided walls facing in: a window in the +x wall, a mirror floor
// (metallic 1, roughness `floor_roughness`), the ceiling written as a TRIANGLE_FAN and the
// -z wall as a TRIANGLE_STRIP (or, with `triangle_lists`, both as plain lists
// of the same triangles), walls with 16-bit indices; a textured panel (a thin
// box) on the -z wall under a TRS parent node with a matrix child, its
// vertices interleaved (byteStride 32) with 8-bit indices; the same panel
// mirrored (scale -1 on x) on the -x wall; and a node of points, which the
// loader skips with a warning.
GltfWriter make_example_scene(bool triangle_lists = false, float floor_roughness = 0.0f);
constexpr int kExampleSceneInstances = 8;  // 6 walls and 2 panels
constexpr const char* kMirroredNode = "mirrored panel";
constexpr const char* kStripMesh = "back wall/0";
constexpr const char* kFanMesh = "ceiling/0";

// One triangle (a mesh of one primitive in one node), the base of the
// malformed files: `mode` its primitive's, `node` the node's JSON (empty: a
// plain node of mesh 0), `bad_index` (non-zero) the third index, and
// `bad_position` (non-zero) the second vertex's x.
GltfWriter make_triangle_file(int mode = kGltfTriangles, const std::string& node = "", uint32_t bad_index = 0,
                              float bad_position = 0.0f);

}  // namespace lc_gltf
