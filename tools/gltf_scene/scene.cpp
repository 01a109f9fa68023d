// The glTF loader: tinygltf (Debian's shared libtinygltf) parses the file and
// decodes its images; everything after that (accessors, strips and fans, the
// node hierarchy, the checks for values the module or the truth cannot use)
// is here, so each defect is reported as one line naming the file.
#include "scene.h"

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lc_gltf {

namespace {

// A defect found while converting: the message (without the file name) ends
// up as the one error line.
struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& what) { throw LoadError(what); }

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
}

// glTF's base colour textures hold sRGB-encoded colour; the module shades in
// linear RGB: each 8-bit value decoded (rounded back to 8 bits).
uint8_t srgb_to_linear(uint8_t v) {
    static const std::array<uint8_t, 256> table = [] {
        std::array<uint8_t, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            const double linear = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
            t[size_t(i)] = uint8_t(std::lround(linear * 255.0));
        }
        return t;
    }();
    return table[v];
}

const Material& default_material() {
    static const Material material;  // glTF's: white, metallic 1, roughness 1, single-sided
    return material;
}

// What the first bytes say the file is.
enum class FileKind { kBinary, kJson, kNeither };

FileKind sniff(const std::string& bytes) {
    if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) return FileKind::kBinary;
    for (char c : bytes) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
        return c == '{' ? FileKind::kJson : FileKind::kNeither;
    }
    return FileKind::kNeither;
}

uint32_t read_u32(const std::string& bytes, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;  // glTF is little-endian, as every platform the tool builds on
}

// The GLB container's own lengths, checked before tinygltf reads it: a cut
// file is "truncated" rather than whatever its parser makes of the rest.
void check_glb_lengths(const std::string& bytes) {
    if (bytes.size() < 20)
        fail("truncated: a .glb header needs 20 bytes, the file has " + std::to_string(bytes.size()));
    const uint32_t total = read_u32(bytes, 8);
    if (total > bytes.size()) {
        fail("truncated: the .glb header says " + std::to_string(total) + " bytes, the file has " +
             std::to_string(bytes.size()));
    }
    size_t at = 12;
    while (at + 8 <= total) {
        const uint32_t chunk = read_u32(bytes, at);
        if (at + 8 + size_t(chunk) > total) {
            fail("truncated: a .glb chunk of " + std::to_string(chunk) + " bytes runs past the file's end");
        }
        at += 8 + size_t(chunk);
    }
}

// Reads one accessor's elements as floats (normalized integers mapped to
// [0, 1] or [-1, 1], as glTF defines them), honouring byteStride.
class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, int index, const std::string& what) {
        if (index < 0 || size_t(index) >= model.accessors.size()) fail(what + " names no accessor");
        accessor_ = &model.accessors[size_t(index)];
        if (accessor_->sparse.isSparse) fail(what + ": sparse accessors are not supported");
        components_ = tinygltf::GetNumComponentsInType(uint32_t(accessor_->type));
        component_size_ = tinygltf::GetComponentSizeInBytes(uint32_t(accessor_->componentType));
        if (components_ <= 0 || component_size_ <= 0)
            fail(what + ": accessor " + std::to_string(index) + " has no valid type");
        if (accessor_->bufferView < 0) return;  // all zeros, as glTF says
        if (size_t(accessor_->bufferView) >= model.bufferViews.size()) fail(what + " names no buffer view");
        const tinygltf::BufferView& view = model.bufferViews[size_t(accessor_->bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) fail(what + " names no buffer");
        const std::vector<unsigned char>& buffer = model.buffers[size_t(view.buffer)].data;
        const int stride = accessor_->ByteStride(view);
        if (stride <= 0) fail(what + ": accessor " + std::to_string(index) + " has an invalid byteStride");
        stride_ = size_t(stride);
        const size_t element = size_t(components_) * size_t(component_size_);
        const size_t start = view.byteOffset + accessor_->byteOffset;
        const size_t end = accessor_->count == 0 ? start : start + (accessor_->count - 1) * stride_ + element;
        if (end > view.byteOffset + view.byteLength || end > buffer.size()) {
            fail("truncated: " + what + " (accessor " + std::to_string(index) + ") reads past the end of buffer " +
                 std::to_string(view.buffer));
        }
        data_ = buffer.data() + start;
    }

    size_t count() const { return accessor_->count; }
    int components() const { return components_; }
    int component_type() const { return accessor_->componentType; }

    double component(size_t element, int c) const {
        if (!data_) return 0.0;
        const unsigned char* p = data_ + element * stride_ + size_t(c) * size_t(component_size_);
        const bool normalized = accessor_->normalized;
        switch (accessor_->componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return scaled(load<uint8_t>(p), normalized, 255.0);
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return scaled(load<uint16_t>(p), normalized, 65535.0);
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return double(load<uint32_t>(p));
            case TINYGLTF_COMPONENT_TYPE_BYTE: return signed_scaled(load<int8_t>(p), normalized, 127.0);
            case TINYGLTF_COMPONENT_TYPE_SHORT: return signed_scaled(load<int16_t>(p), normalized, 32767.0);
            default: return 0.0;
        }
    }

    template <int N>
    glm::vec<N, float> vec(size_t element) const {
        glm::vec<N, float> v(0.0f);
        for (int c = 0; c < N && c < components_; ++c) v[c] = float(component(element, c));
        return v;
    }

private:
    template <typename T>
    static T load(const unsigned char* p) {
        T v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static double scaled(double v, bool normalized, double max) { return normalized ? v / max : v; }
    static double signed_scaled(double v, bool normalized, double max) {
        return normalized ? std::max(v / max, -1.0) : v;
    }

    const tinygltf::Accessor* accessor_ = nullptr;
    const unsigned char* data_ = nullptr;
    size_t stride_ = 0;
    int components_ = 0, component_size_ = 0;
};

// Strips and fans into lists, as glTF defines them: strip triangle i is
// (v_i, v_{i+1+i%2}, v_{i+2-i%2}), which turns every other one over so all
// keep the strip's front; fan triangle i is (v_{i+1}, v_{i+2}, v_0).
std::vector<uint32_t> triangle_list(int mode, const std::vector<uint32_t>& v) {
    std::vector<uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.assign(v.begin(), v.end() - std::ptrdiff_t(v.size() % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < v.size(); ++i) {
            out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (size_t i = 0; i + 2 < v.size(); ++i) out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
    return out;
}

// glTF asks for flat normals where a primitive has none: every triangle
// gets its own three vertices and its face normal.
void flat_normals(Mesh* mesh) {
    Mesh flat;
    for (size_t i = 0; i < mesh->indices.size(); i += 3) {
        const uint32_t a = mesh->indices[i], b = mesh->indices[i + 1], c = mesh->indices[i + 2];
        const glm::vec3 cross =
            glm::cross(mesh->positions[b] - mesh->positions[a], mesh->positions[c] - mesh->positions[a]);
        const float length = glm::length(cross);
        // A triangle of no area is never drawn; its normal only has to be a unit one.
        const glm::vec3 normal = length > 0.0f && std::isfinite(length) ? cross / length : glm::vec3(0, 0, 1);
        for (uint32_t v : {a, b, c}) {
            flat.indices.push_back(uint32_t(flat.positions.size()));
            flat.positions.push_back(mesh->positions[v]);
            flat.normals.push_back(normal);
            if (!mesh->texcoords.empty()) flat.texcoords.push_back(mesh->texcoords[v]);
        }
    }
    mesh->positions = std::move(flat.positions);
    mesh->normals = std::move(flat.normals);
    mesh->texcoords = std::move(flat.texcoords);
    mesh->indices = std::move(flat.indices);
}

class Converter {
public:
    explicit Converter(const tinygltf::Model& model) : model_(model) {}

    Scene convert() {
        Scene scene;
        for (size_t i = 0; i < model_.textures.size(); ++i) scene.textures.push_back(texture(int(i)));
        for (const tinygltf::Material& m : model_.materials) scene.materials.push_back(material(m));
        // Each (mesh, primitive) that holds triangles becomes one Mesh.
        std::vector<std::vector<int>> meshes_of(model_.meshes.size());
        for (size_t m = 0; m < model_.meshes.size(); ++m) {
            for (size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
                Mesh mesh = primitive(int(m), int(p));
                if (mesh.indices.empty()) continue;
                meshes_of[m].push_back(int(scene.meshes.size()));
                scene.meshes.push_back(std::move(mesh));
            }
        }
        if (skipped_primitives_ > 0) {
            scene.warnings.push_back(std::to_string(skipped_primitives_) +
                                     " primitive(s) of points or lines skipped (only triangles are drawn)");
        }
        for (int root : roots()) visit(root, glm::mat4(1.0f), meshes_of, &scene, 0);
        if (scene.instances.empty()) {
            fail(skipped_primitives_ > 0 ? "no triangles: the scene's primitives are points or lines"
                                         : "no triangles: no node of the scene draws a triangle primitive");
        }
        bounds(&scene);
        return scene;
    }

private:
    Texture texture(int index) {
        const tinygltf::Texture& t = model_.textures[size_t(index)];
        const std::string what = "texture " + std::to_string(index);
        if (t.source < 0 || size_t(t.source) >= model_.images.size()) fail(what + " names no image");
        const tinygltf::Image& image = model_.images[size_t(t.source)];
        if (image.width <= 0 || image.height <= 0 || image.component < 1 || image.component > 4 ||
            (image.bits != 8 && image.bits != 16)) {
            fail(what + ": its image could not be decoded");
        }
        const size_t texels = size_t(image.width) * size_t(image.height);
        const size_t bytes = size_t(image.bits / 8);
        if (image.image.size() < texels * size_t(image.component) * bytes) fail(what + ": its image is truncated");
        Texture out;
        out.width = uint32_t(image.width);
        out.height = uint32_t(image.height);
        out.rgba8.resize(texels * 4);
        for (size_t i = 0; i < texels; ++i) {
            uint8_t c[4] = {0, 0, 0, 255};
            for (int k = 0; k < image.component; ++k) {
                // 16-bit channels are little-endian from stb: the high byte is the 8-bit value.
                c[k] = image.image[(i * size_t(image.component) + size_t(k)) * bytes + bytes - 1];
            }
            if (image.component <= 2) {  // grey (and alpha)
                c[3] = image.component == 2 ? c[1] : 255;
                c[1] = c[2] = c[0];
            }
            for (int k = 0; k < 3; ++k) c[k] = srgb_to_linear(c[k]);
            std::memcpy(&out.rgba8[i * 4], c, 4);
        }
        return out;
    }

    Material material(const tinygltf::Material& m) {
        Material out;
        out.name = m.name;
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        for (int i = 0; i < 4 && i < int(pbr.baseColorFactor.size()); ++i)
            out.base_color[i] = float(pbr.baseColorFactor[size_t(i)]);
        out.base_texture = pbr.baseColorTexture.index;
        if (out.base_texture >= int(model_.textures.size())) fail("material '" + m.name + "' names no texture");
        out.metallic = float(pbr.metallicFactor);
        out.roughness = float(pbr.roughnessFactor);
        out.double_sided = m.doubleSided;
        const bool in_range = out.metallic >= 0.0f && out.metallic <= 1.0f && out.roughness >= 0.0f &&
                              out.roughness <= 1.0f &&
                              glm::all(glm::greaterThanEqual(out.base_color, glm::vec4(0.0f))) &&
                              glm::all(glm::lessThanEqual(out.base_color, glm::vec4(1.0f)));
        if (!in_range) fail("material '" + m.name + "' has a factor outside [0, 1] (or NaN)");
        return out;
    }

    Mesh primitive(int mesh_index, int primitive_index) {
        const tinygltf::Mesh& gm = model_.meshes[size_t(mesh_index)];
        const tinygltf::Primitive& p = gm.primitives[size_t(primitive_index)];
        Mesh mesh;
        mesh.name =
            (gm.name.empty() ? "mesh " + std::to_string(mesh_index) : gm.name) + "/" + std::to_string(primitive_index);
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++skipped_primitives_;
            return mesh;
        }
        const auto position = p.attributes.find("POSITION");
        if (position == p.attributes.end()) fail(mesh.name + " has no POSITION");
        const AccessorReader positions(model_, position->second, mesh.name + " POSITION");
        if (positions.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT || positions.components() != 3) {
            fail(mesh.name + " POSITION is not float VEC3");
        }
        const size_t count = positions.count();
        for (size_t i = 0; i < count; ++i) {
            mesh.positions.push_back(positions.vec<3>(i));
            if (!finite(mesh.positions.back()))
                fail(mesh.name + " POSITION " + std::to_string(i) + " is NaN or infinite");
        }
        if (const auto n = p.attributes.find("NORMAL"); n != p.attributes.end()) {
            const AccessorReader normals(model_, n->second, mesh.name + " NORMAL");
            if (normals.count() != count) fail(mesh.name + " NORMAL has a different count than POSITION");
            for (size_t i = 0; i < count; ++i) {
                mesh.normals.push_back(normals.vec<3>(i));
                if (!finite(mesh.normals.back()))
                    fail(mesh.name + " NORMAL " + std::to_string(i) + " is NaN or infinite");
            }
        }
        if (const auto t = p.attributes.find("TEXCOORD_0"); t != p.attributes.end()) {
            const AccessorReader texcoords(model_, t->second, mesh.name + " TEXCOORD_0");
            if (texcoords.count() != count) fail(mesh.name + " TEXCOORD_0 has a different count than POSITION");
            for (size_t i = 0; i < count; ++i) {
                const glm::vec2 st = texcoords.vec<2>(i);
                if (!std::isfinite(st.x) || !std::isfinite(st.y)) {
                    fail(mesh.name + " TEXCOORD_0 " + std::to_string(i) + " is NaN or infinite");
                }
                mesh.texcoords.push_back(st);
            }
        }
        std::vector<uint32_t> vertices;  // in the primitive's order, before unrolling
        if (p.indices >= 0) {
            const AccessorReader indices(model_, p.indices, mesh.name + " indices");
            const int type = indices.component_type();
            if (indices.components() != 1 ||
                (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                 type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
                fail(mesh.name + " indices are not unsigned 8, 16 or 32-bit scalars");
            }
            for (size_t i = 0; i < indices.count(); ++i) {
                const double v = indices.component(i, 0);
                if (v >= double(count)) {
                    fail("index out of range: " + mesh.name + " index " + std::to_string(i) + " is " +
                         std::to_string(uint64_t(v)) + ", the primitive has " + std::to_string(count) + " vertices");
                }
                vertices.push_back(uint32_t(v));
            }
        } else {
            for (size_t i = 0; i < count; ++i) vertices.push_back(uint32_t(i));
        }
        mesh.indices = triangle_list(mode, vertices);
        if (mesh.indices.empty()) return mesh;
        if (mesh.normals.empty()) flat_normals(&mesh);
        mesh.material = p.material;
        if (mesh.material >= int(model_.materials.size())) fail(mesh.name + " names no material");
        return mesh;
    }

    std::vector<int> roots() const {
        const int chosen = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        if (size_t(chosen) < model_.scenes.size()) return model_.scenes[size_t(chosen)].nodes;
        // No scene: every node no other node holds.
        std::set<int> children;
        for (const tinygltf::Node& node : model_.nodes) children.insert(node.children.begin(), node.children.end());
        std::vector<int> out;
        for (int i = 0; i < int(model_.nodes.size()); ++i) {
            if (!children.count(i)) out.push_back(i);
        }
        return out;
    }

    glm::mat4 local_matrix(const tinygltf::Node& node, const std::string& name) const {
        glm::mat4 m(1.0f);
        // Finite as floats, which is what is drawn: 1e300 is a finite double but not a float.
        auto all_finite = [](const std::vector<double>& values) {
            for (double v : values) {
                if (!std::isfinite(float(v))) return false;
            }
            return true;
        };
        if (!all_finite(node.matrix) || !all_finite(node.translation) || !all_finite(node.rotation) ||
            !all_finite(node.scale)) {
            fail("node '" + name + "' has a NaN or infinite matrix, translation, rotation or scale");
        }
        if (node.matrix.size() == 16) {
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);  // column-major, as glTF
            return m;
        }
        if (node.translation.size() == 3) {
            m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
        }
        if (node.rotation.size() == 4) {
            const glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                              float(node.rotation[2]));  // glTF: x, y, z, w; glm: w, x, y, z
            m *= glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
        return m;
    }

    void visit(int index, const glm::mat4& parent, const std::vector<std::vector<int>>& meshes_of, Scene* scene,
               size_t depth) {
        if (index < 0 || size_t(index) >= model_.nodes.size()) fail("a scene or node names no node");
        // glTF's nodes form trees: deeper than there are nodes means a cycle.
        if (depth > model_.nodes.size()) fail("the node hierarchy has a cycle");
        const tinygltf::Node& node = model_.nodes[size_t(index)];
        const std::string name = node.name.empty() ? "node " + std::to_string(index) : node.name;
        const glm::mat4 world = parent * local_matrix(node, name);
        if (node.mesh >= int(model_.meshes.size())) fail("node '" + name + "' names no mesh");
        if (node.mesh >= 0) {
            for (int mesh : meshes_of[size_t(node.mesh)]) scene->instances.push_back(Instance{mesh, world, name});
        }
        for (int child : node.children) visit(child, world, meshes_of, scene, depth + 1);
    }

    static void bounds(Scene* scene) {
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (const Instance& instance : scene->instances) {
            for (const glm::vec3& p : scene->meshes[size_t(instance.mesh)].positions) {
                const glm::vec3 w = glm::vec3(instance.model * glm::vec4(p, 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
        }
        if (!finite(lo) || !finite(hi)) fail("the world bounds are not finite (a node's transform overflows)");
        scene->bounds_min = lo;
        scene->bounds_max = hi;
    }

    const tinygltf::Model& model_;
    int skipped_primitives_ = 0;
};

}  // namespace

float Material::reflectivity() const { return metallic; }

const Material& Scene::material_of(const Instance& instance) const {
    const int m = meshes[size_t(instance.mesh)].material;
    return m >= 0 ? materials[size_t(m)] : default_material();
}

bool load_gltf(const std::string& path, Scene* out, std::string* error) {
    *out = Scene{};
    auto reject = [&](const std::string& what) {
        *error = path + ": " + what;
        return false;
    };
    std::ifstream file(path, std::ios::binary);
    if (!file) return reject("cannot be opened");
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const FileKind kind = sniff(bytes);
    if (kind == FileKind::kNeither) return reject("not a glTF file (neither glTF JSON nor a .glb container)");
    try {
        if (kind == FileKind::kBinary) check_glb_lengths(bytes);
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string err, warn;
        const std::string base_dir = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
        const bool ok =
            kind == FileKind::kBinary
                ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              unsigned(bytes.size()), base_dir)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base_dir);
        if (!ok) {
            // tinygltf may quote a whole data URI: one line of readable length.
            std::string reason = first_line(err.empty() ? warn : err);
            if (reason.size() > 160) reason = reason.substr(0, 157) + "...";
            // tinygltf's words for JSON that stops early, and for a buffer shorter than it says.
            if (reason.find("JSON") != std::string::npos || reason.find("parse") != std::string::npos) {
                return reject("truncated or malformed JSON: " + reason);
            }
            if (reason.find("overflow") != std::string::npos) return reject("a number is NaN or infinite: " + reason);
            if (reason.find("size mismatch") != std::string::npos || reason.find("decode 'uri'") != std::string::npos ||
                reason.find("byteLength") != std::string::npos) {
                return reject("truncated: a buffer's data is shorter than its byteLength");
            }
            return reject("not valid glTF: " + reason);
        }
        *out = Converter(model).convert();
    } catch (const LoadError& e) {
        *out = Scene{};
        return reject(e.what());
    }
    return true;
}

}  // namespace lc_gltf
