#include "gltf_writer.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <stb/stb_image_write.h>

namespace lc_gltf {

namespace {

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
    return out;
}

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* const kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                           (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
        out += kDigits[n >> 18 & 63];
        out += kDigits[n >> 12 & 63];
        out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
    }
    return out;
}

void append_u32(std::vector<uint8_t>* out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out->push_back(uint8_t(v >> (8 * i)));
}

void append_png(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

int GltfWriter::add_view(const void* data, size_t bytes, uint32_t stride) {
    while (buffer_.size() % 4) buffer_.push_back(0);
    const size_t offset = buffer_.size();
    buffer_.insert(buffer_.end(), static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + bytes);
    std::ostringstream json;
    json << "{\"buffer\":0,\"byteOffset\":" << offset << ",\"byteLength\":" << bytes;
    if (stride) json << ",\"byteStride\":" << stride;
    json << "}";
    views_.push_back(json.str());
    return int(views_.size()) - 1;
}

int GltfWriter::add_accessor(int view, size_t offset, int component, size_t count, const std::string& type,
                             bool normalized) {
    std::ostringstream json;
    json << "{\"bufferView\":" << view << ",\"byteOffset\":" << offset << ",\"componentType\":" << component
         << ",\"count\":" << count << ",\"type\":\"" << type << "\"" << (normalized ? ",\"normalized\":true" : "")
         << "}";
    accessors_.push_back(json.str());
    return int(accessors_.size()) - 1;
}

int GltfWriter::add_vec3(const std::vector<glm::vec3>& values) {
    return add_accessor(add_view(values), 0, kGltfFloat, values.size(), "VEC3");
}

int GltfWriter::add_vec2(const std::vector<glm::vec2>& values) {
    return add_accessor(add_view(values), 0, kGltfFloat, values.size(), "VEC2");
}

int GltfWriter::add_texture(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba8) {
    std::vector<uint8_t> png;
    stbi_write_png_to_func(append_png, &png, int(width), int(height), 4, rgba8.data(), int(width * 4));
    const int view = add_view(png.data(), png.size());
    images_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"mimeType\":\"image/png\"}");
    textures_.push_back("{\"source\":" + std::to_string(images_.size() - 1) + "}");
    return int(textures_.size()) - 1;
}

int GltfWriter::add_material(const std::string& json) {
    materials_.push_back(json);
    return int(materials_.size()) - 1;
}

int GltfWriter::add_mesh(const std::string& json) {
    meshes_.push_back(json);
    return int(meshes_.size()) - 1;
}

int GltfWriter::add_node(const std::string& json) {
    nodes_.push_back(json);
    return int(nodes_.size()) - 1;
}

std::string GltfWriter::primitive(int position, int normal, int texcoord, int indices, int material, int mode) {
    std::ostringstream json;
    json << "{\"attributes\":{\"POSITION\":" << position;
    if (normal >= 0) json << ",\"NORMAL\":" << normal;
    if (texcoord >= 0) json << ",\"TEXCOORD_0\":" << texcoord;
    json << "}";
    if (indices >= 0) json << ",\"indices\":" << indices;
    if (material >= 0) json << ",\"material\":" << material;
    json << ",\"mode\":" << mode << "}";
    return json.str();
}

std::string GltfWriter::json(bool embedded_buffer) const {
    std::ostringstream json;
    std::vector<std::string> roots;
    for (int r : roots_) roots.push_back(std::to_string(r));
    json << "{\"asset\":{\"version\":\"2.0\",\"generator\":\"localcube tests\"},\"scene\":0,\"scenes\":[{\"nodes\":["
         << join(roots) << "]}],\"nodes\":[" << join(nodes_) << "],\"meshes\":[" << join(meshes_) << "]";
    if (!materials_.empty()) json << ",\"materials\":[" << join(materials_) << "]";
    if (!textures_.empty()) json << ",\"textures\":[" << join(textures_) << "],\"images\":[" << join(images_) << "]";
    json << ",\"accessors\":[" << join(accessors_) << "],\"bufferViews\":[" << join(views_) << "]";
    json << ",\"buffers\":[{\"byteLength\":" << buffer_.size();
    if (embedded_buffer) json << ",\"uri\":\"data:application/octet-stream;base64," << base64(buffer_) << "\"";
    json << "}]}";
    return json.str();
}

std::vector<uint8_t> GltfWriter::glb() const {
    std::string text = json(false);
    while (text.size() % 4) text += ' ';
    std::vector<uint8_t> bin = buffer_;
    while (bin.size() % 4) bin.push_back(0);
    std::vector<uint8_t> out;
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    append_u32(&out, 2);
    append_u32(&out, uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    append_u32(&out, uint32_t(text.size()));
    append_u32(&out, 0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    append_u32(&out, uint32_t(bin.size()));
    append_u32(&out, 0x004E4942u);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

bool write_file(const std::string& path, const std::string& bytes) {
    std::ofstream file(path, std::ios::binary);
    file.write(bytes.data(), std::streamsize(bytes.size()));
    return bool(file);
}

bool GltfWriter::write_gltf(const std::string& path) const { return write_file(path, json(true)); }

bool GltfWriter::write_glb(const std::string& path) const {
    const std::vector<uint8_t> bytes = glb();
    return write_file(path, std::string(bytes.begin(), bytes.end()));
}

namespace {

// A quad's corners counter-clockwise seen from the side it faces.
struct Quad {
    glm::vec3 a, b, c, d;
};

glm::vec3 normal_of(const Quad& q) { return glm::normalize(glm::cross(q.b - q.a, q.d - q.a)); }

// Quads as one indexed triangle list (16-bit indices), texcoords 0..1 on each.
int add_quads(GltfWriter* w, const std::vector<Quad>& quads, int material, const std::string& name) {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texcoords;
    std::vector<uint16_t> indices;
    for (const Quad& q : quads) {
        const uint16_t base = uint16_t(positions.size());
        positions.insert(positions.end(), {q.a, q.b, q.c, q.d});
        normals.insert(normals.end(), 4, normal_of(q));
        texcoords.insert(texcoords.end(), {{0, 1}, {1, 1}, {1, 0}, {0, 0}});
        indices.insert(indices.end(),
                       {base, uint16_t(base + 1), uint16_t(base + 2), base, uint16_t(base + 2), uint16_t(base + 3)});
    }
    const std::string p = GltfWriter::primitive(w->add_vec3(positions), w->add_vec3(normals), w->add_vec2(texcoords),
                                                w->add_indices(indices, kGltfU16), material);
    return w->add_mesh("{\"name\":\"" + name + "\",\"primitives\":[" + p + "]}");
}

// A wall of `columns` cells along a -> b (bottom) and up to height h, as a
// strip (or the list of its triangles), no normals (the loader computes them).
int add_strip_wall(GltfWriter* w, glm::vec3 a, glm::vec3 b, float h, int columns, int material, bool as_list) {
    std::vector<glm::vec3> positions;
    for (int i = 0; i <= columns; ++i) {
        const glm::vec3 p = glm::mix(a, b, float(i) / float(columns));
        // Strip order: top then bottom at each column, counter-clockwise from the front.
        positions.push_back(p + glm::vec3(0, h, 0));
        positions.push_back(p);
    }
    std::vector<uint16_t> strip;
    for (size_t i = 0; i < positions.size(); ++i) strip.push_back(uint16_t(i));
    std::vector<uint16_t> list;
    for (size_t i = 0; i + 2 < strip.size(); ++i) {
        if (i % 2 == 0) {
            list.insert(list.end(), {strip[i], strip[i + 1], strip[i + 2]});
        } else {
            list.insert(list.end(), {strip[i], strip[i + 2], strip[i + 1]});
        }
    }
    const int indices = w->add_indices(as_list ? list : strip, kGltfU16);
    const std::string p =
        GltfWriter::primitive(w->add_vec3(positions), -1, -1, indices, material, as_list ? kGltfTriangles : kGltfStrip);
    return w->add_mesh("{\"name\":\"back wall\",\"primitives\":[" + p + "]}");
}

// The ceiling as a fan about its centre (or the fan's triangles as a list), 8-bit indices.
int add_fan_ceiling(GltfWriter* w, float half, float y, int material, bool as_list) {
    // Seen from below (the room), counter-clockwise: around the centre.
    std::vector<glm::vec3> positions = {{0, y, 0},       {-half, y, -half}, {half, y, -half},
                                        {half, y, half}, {-half, y, half},  {-half, y, -half}};
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0, -1, 0));
    std::vector<uint8_t> fan = {0, 1, 2, 3, 4, 5};
    std::vector<uint8_t> list;
    for (size_t i = 0; i + 2 < fan.size(); ++i) list.insert(list.end(), {fan[i + 1], fan[i + 2], fan[0]});
    const int indices = w->add_indices(as_list ? list : fan, kGltfU8);
    const std::string p = GltfWriter::primitive(w->add_vec3(positions), w->add_vec3(normals), -1, indices, material,
                                                as_list ? kGltfTriangles : kGltfFan);
    return w->add_mesh("{\"name\":\"ceiling\",\"primitives\":[" + p + "]}");
}

// The panel: a box of size (0.8, 0.6, 0.1) about the origin, interleaved
// position, normal, texcoord (32 bytes a vertex), 8-bit indices.
int add_panel(GltfWriter* w, int material) {
    const glm::vec3 h(0.4f, 0.3f, 0.05f);
    struct Vertex {
        glm::vec3 position, normal;
        glm::vec2 texcoord;
    };
    std::vector<Vertex> vertices;
    std::vector<uint8_t> indices;
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign = -1; sign <= 1; sign += 2) {
            glm::vec3 n(0.0f);
            n[axis] = float(sign);
            const glm::vec3 u = axis == 0   ? glm::vec3(0, 0, -sign)
                                : axis == 1 ? glm::vec3(1, 0, 0)
                                            : glm::vec3(sign, 0, 0);
            const glm::vec3 v = glm::cross(n, u);
            const uint8_t base = uint8_t(vertices.size());
            const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (const glm::vec2& c : corners) {
                vertices.push_back({(n + c.x * u + c.y * v) * h, n, glm::vec2(0.5f + 0.5f * c.x, 0.5f - 0.5f * c.y)});
            }
            indices.insert(indices.end(),
                           {base, uint8_t(base + 1), uint8_t(base + 2), base, uint8_t(base + 2), uint8_t(base + 3)});
        }
    }
    const int view = w->add_view(vertices.data(), vertices.size() * sizeof(Vertex), sizeof(Vertex));
    const int position = w->add_accessor(view, 0, kGltfFloat, vertices.size(), "VEC3");
    const int normal = w->add_accessor(view, 12, kGltfFloat, vertices.size(), "VEC3");
    const int texcoord = w->add_accessor(view, 24, kGltfFloat, vertices.size(), "VEC2");
    const std::string p = GltfWriter::primitive(position, normal, texcoord, w->add_indices(indices, kGltfU8), material);
    return w->add_mesh("{\"name\":\"panel\",\"primitives\":[" + p + "]}");
}

std::string colour_material(const char* name, glm::vec3 c, float metallic = 0.0f, float roughness = 1.0f) {
    std::ostringstream json;
    json << "{\"name\":\"" << name << "\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[" << c.r << "," << c.g << ","
         << c.b << ",1],\"metallicFactor\":" << metallic << ",\"roughnessFactor\":" << roughness << "}}";
    return json.str();
}

// An 8 x 8 texture whose quadrants differ, so a mirrored panel looks mirrored.
std::vector<uint8_t> quadrant_texture() {
    std::vector<uint8_t> out;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const bool right = x >= 4, bottom = y >= 4;
            const uint8_t r = right ? 230 : 40, g = bottom ? 200 : 60, b = (x + y) % 2 ? 180 : 90;
            out.insert(out.end(), {r, g, b, 255});
        }
    }
    return out;
}

}  // namespace

GltfWriter make_example_scene(bool triangle_lists, float floor_roughness) {
    GltfWriter w;
    const float s = 2.0f, top = 3.0f;
    const int mirror = w.add_material(colour_material("mirror floor", glm::vec3(0.2f), 1.0f, floor_roughness));
    const int red = w.add_material(colour_material("red", {0.8f, 0.25f, 0.2f}));
    const int green = w.add_material(colour_material("green", {0.3f, 0.75f, 0.3f}));
    const int blue = w.add_material(colour_material("blue", {0.25f, 0.35f, 0.85f}));
    const int yellow = w.add_material(colour_material("yellow", {0.85f, 0.8f, 0.3f}));
    const int grey = w.add_material(colour_material("ceiling grey", glm::vec3(0.7f)));
    const int texture = w.add_texture(8, 8, quadrant_texture());
    const int panel_material = w.add_material(
        "{\"name\":\"panel\",\"pbrMetallicRoughness\":{\"baseColorTexture\":"
        "{\"index\":" +
        std::to_string(texture) + "},\"metallicFactor\":0}}");

    std::vector<int> roots;
    auto node = [&](const std::string& json) {
        roots.push_back(w.add_node(json));
        return roots.back();
    };
    auto mesh_node = [&](const char* name, int mesh) {
        node("{\"name\":\"" + std::string(name) + "\",\"mesh\":" + std::to_string(mesh) + "}");
    };
    mesh_node("floor", add_quads(&w, {{{-s, 0, s}, {s, 0, s}, {s, 0, -s}, {-s, 0, -s}}}, mirror, "floor"));
    mesh_node("ceiling", add_fan_ceiling(&w, s, top, grey, triangle_lists));
    mesh_node("back wall", add_strip_wall(&w, {-s, 0, -s}, {s, 0, -s}, top, 4, red, triangle_lists));
    mesh_node("front wall", add_quads(&w, {{{s, 0, s}, {-s, 0, s}, {-s, top, s}, {s, top, s}}}, green, "front wall"));
    mesh_node("left wall", add_quads(&w, {{{-s, 0, s}, {-s, 0, -s}, {-s, top, -s}, {-s, top, s}}}, blue, "left wall"));
    // The +x wall around a window at y 1..2, z -0.8..0.8.
    const float w0 = -0.8f, w1 = 0.8f, y0 = 1.0f, y1 = 2.0f;
    mesh_node("window wall", add_quads(&w,
                                       {{{s, 0, -s}, {s, 0, s}, {s, y0, s}, {s, y0, -s}},
                                        {{s, y1, -s}, {s, y1, s}, {s, top, s}, {s, top, -s}},
                                        {{s, y0, -s}, {s, y0, w0}, {s, y1, w0}, {s, y1, -s}},
                                        {{s, y0, w1}, {s, y0, s}, {s, y1, s}, {s, y1, w1}}},
                                       yellow, "window wall"));
    const int panel = add_panel(&w, panel_material);
    // A TRS parent (turned 10 degrees about z) with a matrix child (0.3 m along x, 1.2x wider) holding the panel.
    const int child = w.add_node("{\"name\":\"panel child\",\"mesh\":" + std::to_string(panel) +
                                 ",\"matrix\":[1.2,0,0,0, 0,1,0,0, 0,0,1,0, 0.3,0,0,1]}");
    node(
        "{\"name\":\"panel parent\",\"translation\":[-0.3,1.5,-1.9],\"rotation\":[0,0,0.0871557,0.9961947],"
        "\"scale\":[1,1,1],\"children\":[" +
        std::to_string(child) + "]}");
    // The same panel on the -x wall, turned to face +x and mirrored.
    node("{\"name\":\"" + std::string(kMirroredNode) + "\",\"mesh\":" + std::to_string(panel) +
         ",\"translation\":[-1.9,1.4,0.6],\"rotation\":[0,0.7071068,0,0.7071068],\"scale\":[-1,1,1]}");
    // Points, which the loader skips.
    std::vector<glm::vec3> points = {{0, 1, 0}, {0.5f, 1, 0}};
    const int points_mesh = w.add_mesh("{\"name\":\"points\",\"primitives\":[" +
                                       GltfWriter::primitive(w.add_vec3(points), -1, -1, -1, -1, kGltfPoints) + "]}");
    mesh_node("points", points_mesh);
    w.set_scene_nodes(roots);
    return w;
}

GltfWriter make_triangle_file(int mode, const std::string& node, uint32_t bad_index, float bad_position) {
    GltfWriter w;
    std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    if (bad_position != 0.0f) positions[1].x = bad_position;
    std::vector<uint16_t> indices = {0, 1, 2};
    if (bad_index) indices[2] = uint16_t(bad_index);
    const std::string p =
        GltfWriter::primitive(w.add_vec3(positions), -1, -1, w.add_indices(indices, kGltfU16), -1, mode);
    w.add_mesh("{\"name\":\"triangle\",\"primitives\":[" + p + "]}");
    w.add_node(node.empty() ? "{\"name\":\"triangle\",\"mesh\":0}" : node);
    w.set_scene_nodes({0});
    return w;
}

}  // namespace lc_gltf
