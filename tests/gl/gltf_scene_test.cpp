// The glTF scene tool (tools/gltf_scene): its loader on files the tests
// generate (support/gltf_writer.h) and on Debian's assimp-testmodels, its
// module draw against the Embree truth, and the program itself.
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gltf_writer.h"
#include "module_scene.h"
#include "reference_scene.h"
#include "scene.h"
#include "support/gl_fixture.h"
#include "support/images.h"
#include "support/room_scene.h"
#include "support/shadow_room.h"

namespace lc_test {
namespace {

using namespace lc_gltf;  // the writer of the files the tests load (tools/gltf_scene/gltf_writer.h)

// The reflection tests' thresholds (room_test.h), in 0-255 units.
constexpr double kMaxMean = 1.0, kMaxP99 = 16.0, kPixelThreshold = 24.0, kControlRatio = 5.0;
// A primary (unlit) frame: the draw tests' thresholds (draw_test.cpp).
constexpr double kPrimaryMaxMean = 1.0, kPrimaryMaxP99 = 3.0;
constexpr uint32_t kCubeSize = 128;

std::string output_dir() {
    const std::string dir = std::string(LC_TEST_OUTPUT_DIR) + "/gltf";
    mkdir(LC_TEST_OUTPUT_DIR, 0755);
    mkdir(dir.c_str(), 0755);
    return dir;
}

// Files are named after the running test: ctest runs tests side by side.
std::string write_bytes(const std::string& name, const std::string& bytes) {
    const std::string path = output_dir() + "/" + current_test_file_name() + "." + name;
    EXPECT_TRUE(write_file(path, bytes)) << path;
    return path;
}

std::string glb_bytes(const GltfWriter& w) {
    const std::vector<uint8_t> glb = w.glb();
    return std::string(glb.begin(), glb.end());
}

// The generated scene as .gltf (embedded buffer) and .glb.
std::string scene_gltf() { return write_bytes("scene.gltf", make_example_scene().json(true)); }
std::string scene_glb() { return write_bytes("scene.glb", glb_bytes(make_example_scene())); }

lc_gltf::Scene load_or_fail(const std::string& path) {
    lc_gltf::Scene scene;
    std::string error;
    EXPECT_TRUE(lc_gltf::load_gltf(path, &scene, &error)) << error;
    return scene;
}

const lc_gltf::Instance* find_instance(const lc_gltf::Scene& scene, const std::string& node) {
    for (const lc_gltf::Instance& instance : scene.instances) {
        if (instance.node == node) return &instance;
    }
    return nullptr;
}

const lc_gltf::Mesh* find_mesh(const lc_gltf::Scene& scene, const std::string& name) {
    for (const lc_gltf::Mesh& mesh : scene.meshes) {
        if (mesh.name == name) return &mesh;
    }
    return nullptr;
}

TEST(GltfLoader, GeneratedSceneLoadsAsGltfAndGlb) {
    for (const std::string& path : {scene_gltf(), scene_glb()}) {
        SCOPED_TRACE(path);
        const lc_gltf::Scene scene = load_or_fail(path);
        ASSERT_EQ(scene.instances.size(), size_t(kExampleSceneInstances));
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(scene.bounds_min[axis], axis == 1 ? 0.0f : -2.0f, 1e-5f);
            EXPECT_NEAR(scene.bounds_max[axis], axis == 1 ? 3.0f : 2.0f, 1e-5f);
        }
        // Only the mirrored node's matrix mirrors; the TRS parent and matrix child compose.
        for (const lc_gltf::Instance& instance : scene.instances) {
            const float det = glm::determinant(glm::mat3(instance.model));
            if (instance.node == kMirroredNode) {
                EXPECT_NEAR(det, -1.0f, 1e-5f);
            } else {
                EXPECT_GT(det, 0.0f) << instance.node;
            }
        }
        const lc_gltf::Instance* child = find_instance(scene, "panel child");
        ASSERT_NE(child, nullptr);
        const glm::mat4 parent = glm::translate(glm::mat4(1.0f), glm::vec3(-0.3f, 1.5f, -1.9f)) *
                                 glm::rotate(glm::mat4(1.0f), glm::radians(10.0f), glm::vec3(0, 0, 1));
        const glm::mat4 expected =
            parent * glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0, 0)), glm::vec3(1.2f, 1, 1));
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(child->model[c][r], expected[c][r], 1e-5f);
        }
        // The interleaved, 8-bit indexed panel: 6 faces of 4 vertices, its texture decoded.
        const lc_gltf::Mesh* panel = find_mesh(scene, "panel/0");
        ASSERT_NE(panel, nullptr);
        EXPECT_EQ(panel->positions.size(), 24u);
        EXPECT_EQ(panel->indices.size(), 36u);
        EXPECT_EQ(panel->texcoords.size(), 24u);
        ASSERT_EQ(scene.textures.size(), 1u);
        EXPECT_EQ(scene.textures[0].width, 8u);
        // The top-left texel's red (row 0 first), 40 in the file, decoded from sRGB.
        EXPECT_EQ(scene.textures[0].rgba8[0], std::lround(255.0 * std::pow((40.0 / 255.0 + 0.055) / 1.055, 2.4)));
        // The points primitive is skipped, with one warning.
        ASSERT_EQ(scene.warnings.size(), 1u);
        EXPECT_NE(scene.warnings[0].find("points or lines"), std::string::npos) << scene.warnings[0];
        // The mirror floor's material maps to a mirror.
        const lc_gltf::Instance* floor = find_instance(scene, "floor");
        ASSERT_NE(floor, nullptr);
        EXPECT_EQ(scene.material_of(*floor).reflectivity(), 1.0f);
        EXPECT_EQ(scene.material_of(*floor).module_roughness(), 0.0f);
    }
}

// A triangle as its three corners, rotated so the smallest corner comes
// first: the same triangle with the same winding compares equal.
using Triangle = std::array<std::array<float, 3>, 3>;
std::multiset<Triangle> triangles_of(const lc_gltf::Mesh& mesh) {
    std::multiset<Triangle> out;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.positions[mesh.indices[i + size_t(k)]];
            t[size_t(k)] = {p.x, p.y, p.z};
        }
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        out.insert(t);
    }
    return out;
}

TEST(GltfLoader, StripsAndFansGiveTheTrianglesOfTheirLists) {
    const lc_gltf::Scene unrolled = load_or_fail(write_bytes("strips.gltf", make_example_scene(false).json(true)));
    const lc_gltf::Scene lists = load_or_fail(write_bytes("lists.gltf", make_example_scene(true).json(true)));
    for (const char* name : {kStripMesh, kFanMesh}) {
        const lc_gltf::Mesh* a = find_mesh(unrolled, name);
        const lc_gltf::Mesh* b = find_mesh(lists, name);
        ASSERT_TRUE(a && b) << name;
        EXPECT_FALSE(a->indices.empty());
        EXPECT_EQ(triangles_of(*a), triangles_of(*b)) << name;
        // Every triangle keeps the front the room sees: the normals point into the room.
        for (const glm::vec3& n : a->normals) EXPECT_LT(glm::dot(n, a->positions[0]), 0.0f) << name;
    }
}

// Texcoords as normalized 8 and 16-bit integers in strided views (a
// vertex's value every 4 and 8 bytes), read as glTF defines them.
TEST(GltfLoader, NormalizedTexcoordsWithStrideAreRead) {
    for (const int component : {int(kGltfU8), int(kGltfU16)}) {
        GltfWriter w = make_triangle_file();
        const double max = component == kGltfU8 ? 255.0 : 65535.0;
        const uint32_t size = component == kGltfU8 ? 1 : 2, stride = 4 * size;
        const uint32_t values[3][2] = {{0, 0}, {uint32_t(max), 0}, {uint32_t(max) / 3, uint32_t(max)}};
        std::vector<uint8_t> bytes(3 * stride, 0xEE);  // the padding between values is never read
        for (int v = 0; v < 3; ++v) {
            for (int c = 0; c < 2; ++c) std::memcpy(&bytes[size_t(v) * stride + size_t(c) * size], &values[v][c], size);
        }
        const int texcoord =
            w.add_accessor(w.add_view(bytes.data(), bytes.size(), stride), 0, component, 3, "VEC2", true);
        std::string json = w.json(true);
        const std::string attributes = "\"attributes\":{";
        json.replace(json.find(attributes), attributes.size(),
                     attributes + "\"TEXCOORD_0\":" + std::to_string(texcoord) + ",");
        const lc_gltf::Scene scene = load_or_fail(write_bytes("texcoords" + std::to_string(component) + ".gltf", json));
        ASSERT_EQ(scene.meshes.size(), 1u);
        // Without normals the triangle is flat-shaded: its three corners in order.
        const lc_gltf::Mesh& mesh = scene.meshes[0];
        ASSERT_EQ(mesh.texcoords.size(), 3u);
        for (int v = 0; v < 3; ++v) {
            EXPECT_FLOAT_EQ(mesh.texcoords[size_t(v)].x, float(values[v][0] / max)) << component;
            EXPECT_FLOAT_EQ(mesh.texcoords[size_t(v)].y, float(values[v][1] / max)) << component;
        }
    }
}

// A .gltf with its buffer in a .bin beside it; the same .bin cut short is truncated.
TEST(GltfLoader, ExternalBufferLoadsAndAShortOneIsTruncated) {
    const GltfWriter w = make_example_scene();
    std::string json = w.json(false);
    const std::string buffer = "\"buffers\":[{\"byteLength\":" + std::to_string(w.buffer().size());
    const std::string bin_name = current_test_file_name() + ".scene.bin";
    json.replace(json.rfind(buffer), buffer.size(), buffer + ",\"uri\":\"" + bin_name + "\"");
    const std::string path = write_bytes("external.gltf", json);
    write_file(output_dir() + "/" + bin_name, std::string(w.buffer().begin(), w.buffer().end()));
    EXPECT_EQ(load_or_fail(path).instances.size(), size_t(kExampleSceneInstances));

    write_file(output_dir() + "/" + bin_name, std::string(w.buffer().begin(), w.buffer().end() - 100));
    lc_gltf::Scene scene;
    std::string error;
    EXPECT_FALSE(lc_gltf::load_gltf(path, &scene, &error));
    std::printf("[ measured ] short .bin -> %s\n", error.c_str());
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

struct Malformed {
    const char* file;
    std::string bytes;
    const char* words;  // what the one error line must say
};

std::vector<Malformed> malformed_files() {
    const GltfWriter scene = make_example_scene();
    const std::string json = scene.json(true);
    const std::string glb = glb_bytes(scene);
    std::string short_buffer = json;
    const std::string length = "\"byteLength\":" + std::to_string(scene.buffer().size()) + ",\"uri\"";
    short_buffer.replace(short_buffer.find(length), length.size(),
                         "\"byteLength\":" + std::to_string(scene.buffer().size() + 64) + ",\"uri\"");
    std::string png = "\x89PNG\r\n\x1a\n";
    png += std::string(64, '\0');
    std::string random;
    for (int i = 0; i < 256; ++i) random += char((i * 37 + 11) % 251);
    const std::string infinite_scale = "{\"name\":\"triangle\",\"mesh\":0,\"scale\":[1e300,1,1]}";
    const std::string overflow = "{\"name\":\"triangle\",\"mesh\":0,\"translation\":[1e999,0,0]}";
    return {
        {"png.gltf", png, "not a glTF file"},
        {"random.glb", random, "not a glTF file"},
        {"cut.glb", glb.substr(0, glb.size() / 2), "truncated"},
        {"cut.gltf", json.substr(0, json.size() / 2), "truncated or malformed JSON"},
        {"short_buffer.gltf", short_buffer, "truncated"},
        {"index.gltf", make_triangle_file(kGltfTriangles, "", 3).json(true), "index out of range"},
        {"nan.gltf", make_triangle_file(kGltfTriangles, "", 0, NAN).json(true), "POSITION 1 is NaN or infinite"},
        {"scale.gltf", make_triangle_file(kGltfTriangles, infinite_scale).json(true), "NaN or infinite matrix"},
        {"overflow.gltf", make_triangle_file(kGltfTriangles, overflow).json(true), "NaN or infinite"},
        {"lines.gltf", make_triangle_file(kGltfLines).json(true), "no triangles"},
    };
}

TEST(GltfLoader, MalformedFilesAreRejectedWithOneLine) {
    for (const Malformed& m : malformed_files()) {
        const std::string path = write_bytes(m.file, m.bytes);
        lc_gltf::Scene scene;
        std::string error;
        EXPECT_FALSE(lc_gltf::load_gltf(path, &scene, &error)) << m.file;
        std::printf("[ measured ] %-18s -> %s\n", m.file, error.c_str());
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << "the line names the file: " << error;
        EXPECT_NE(error.find(m.words), std::string::npos) << m.file << ": " << error;
        EXPECT_TRUE(scene.instances.empty() && scene.meshes.empty()) << m.file;
    }
}

// The module's draw of a loaded scene on one backend, read back as floats
// (a NaN would show), and the truth of the same view.
class GltfDraw : public GlTest {
protected:
    static constexpr uint32_t kImage = 128;
    GltfDraw() {
        size_ = kImage;
        color_format_ = LC_PLATFORM_COLOR_RGBA32F;
    }

    // Draws `view` with `settings` (prepare() first); the image, its NaN count in *nans.
    RgbaImage draw(lc_gltf::ModuleScene* module, const lc_gltf::Camera& camera, const lc_gltf::Settings& settings,
                   lc_gltf::View view, size_t* nans) {
        std::string error;
        EXPECT_TRUE(module->prepare(settings, &error)) << error;
        lc_platform_clear(platform_, 0.0f, 0.0f, 0.0f, 0.0f);
        EXPECT_TRUE(module->draw(camera, settings, view, &error)) << error;
        const std::vector<float> rgba = read_rgba32f();
        RgbaImage out{size_, size_, std::vector<uint8_t>(rgba.size())};
        *nans = 0;
        for (size_t i = 0; i < rgba.size(); ++i) {
            if (!std::isfinite(rgba[i])) ++*nans;
            out.pixels[i] = uint8_t(std::clamp(std::isfinite(rgba[i]) ? rgba[i] : 0.0f, 0.0f, 1.0f) * 255.0f + 0.5f);
        }
        return out;
    }

    lc_ref::View reference_view(const lc_gltf::Scene& scene, const lc_gltf::Camera& camera) const {
        lc_ref::View view;
        view.view_projection = camera.view_projection(scene);
        view.eye = camera.eye;
        view.width = view.height = size_;
        return view;
    }
};

// The mirror floor reflecting the room: the box probe agrees with the
// traced reflection within the reflection tests' thresholds, the infinite
// one (the control) is far off.
TEST_P(GltfDraw, MirrorFloorMatchesTheTracedReflection) {
    ASSERT_NE(make_context(), nullptr);
    const lc_gltf::Scene scene = load_or_fail(scene_glb());
    lc_gltf::ModuleScene module;
    std::string error;
    ASSERT_TRUE(module.create(ctx_, scene, lc_gltf::fit_probe(scene), nullptr, &error)) << error;
    lc_gltf::Camera camera;
    camera.eye = glm::vec3(0.4f, 2.2f, 1.7f);
    camera.target = glm::vec3(-0.2f, 0.0f, -0.6f);

    const auto environment = lc_gltf::reference_environment(scene);
    const auto mirrors = lc_gltf::reference_mirrors(scene);
    lc_ref::SecondaryRay reflection{lc_ref::SecondaryRay::Kind::kReflection};
    reflection.start_offset = lc_gltf::reflection_start_offset(*environment);
    const lc_ref::Image traced = lc_ref::trace(*mirrors, *environment, reference_view(scene, camera), reflection);
    const RgbaImage truth{size_, size_, traced.rgba8()};
    const std::vector<uint8_t> floor = erode(traced.mask, size_, size_);
    // The box proxy stands for the room's walls: what the floor reflects of
    // the panels, 5-15 cm in front of them, is off by that parallax (the
    // technique's limit, printed), so the thresholds hold where the
    // reflection meets the walls: not where it meets a panel (or a pixel beside).
    lc_gltf::Scene panels = scene;
    panels.instances.clear();
    for (const lc_gltf::Instance& instance : scene.instances) {
        if (instance.node == kMirroredNode || instance.node == "panel child") panels.instances.push_back(instance);
    }
    const lc_ref::Image on_panels =
        lc_ref::trace(*mirrors, *lc_gltf::reference_environment(panels), reference_view(scene, camera),
                      lc_ref::SecondaryRay{lc_ref::SecondaryRay::Kind::kReflection});
    std::vector<uint8_t> off_panels(floor.size());
    for (size_t i = 0; i < off_panels.size(); ++i) off_panels[i] = on_panels.rgb[i] == glm::vec3(0.0f);
    std::vector<uint8_t> mask = erode(off_panels, size_, size_);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && floor[i];

    lc_gltf::Settings settings;
    settings.cube_size = kCubeSize;
    settings.mips = LC_MIPS_NONE;  // a mirror reads level 0
    ImageError errors[3];
    const lc_proxy proxies[3] = {LC_PROXY_BOX, LC_PROXY_SPHERE, LC_PROXY_INFINITE};
    const char* names[3] = {"box", "sphere", "infinite"};
    for (int i = 0; i < 3; ++i) {
        settings.proxy = proxies[i];
        size_t nans = 0;
        const RgbaImage image = draw(&module, camera, settings, lc_gltf::View::kMirrors, &nans);
        EXPECT_EQ(nans, 0u) << names[i];
        errors[i] = compare_rgb(image, truth, mask, kPixelThreshold);
        std::printf("[ measured ] glTF mirror floor, %3u^2 probe, %-8s %s\n", kCubeSize, names[i],
                    describe(errors[i]).c_str());
        std::printf("[ measured ]   ... the whole floor, panels too       %s\n",
                    describe(compare_rgb(image, truth, floor, kPixelThreshold)).c_str());
        if (i == 0 && !(errors[0].mean <= kMaxMean && errors[0].p99 <= kMaxP99)) {
            ADD_FAILURE() << "box probe vs truth: " << describe(errors[0]) << "; images in "
                          << write_failure_images(current_test_file_name() + ".box", image, truth);
        }
    }
    ASSERT_GT(errors[0].pixels, size_t(size_) * size_ / 10) << "the floor should fill a good part of the view";
    EXPECT_GE(errors[2].mean, kControlRatio * errors[0].mean) << "control: the infinite probe should be far worse";
}

// The mirrored panel (scale -1 on x), single-sided, drawn unlit: the same
// picture as the truth's primary rays, which see the world-space triangles.
// Control: the truth of the panel not mirrored is a different picture.
TEST_P(GltfDraw, MirroredNodeMatchesTheTruth) {
    ASSERT_NE(make_context(), nullptr);
    const lc_gltf::Scene scene = load_or_fail(scene_gltf());
    lc_gltf::ModuleScene module;
    std::string error;
    ASSERT_TRUE(module.create(ctx_, scene, lc_gltf::fit_probe(scene), nullptr, &error)) << error;
    lc_gltf::Camera camera;
    camera.eye = glm::vec3(-0.6f, 1.5f, 0.4f);
    camera.target = glm::vec3(-1.9f, 1.4f, 0.6f);
    lc_gltf::Settings settings;
    settings.cube_size = 16;  // no mirror in this view: the probe's size does not matter
    settings.mips = LC_MIPS_NONE;
    size_t nans = 0;
    const RgbaImage image = draw(&module, camera, settings, lc_gltf::View::kFrame, &nans);
    EXPECT_EQ(nans, 0u);

    // Compared where the truth's primary rays hit something that does not reflect.
    const lc_ref::View view = reference_view(scene, camera);
    const lc_ref::Image primary = lc_ref::trace_primary(*lc_gltf::reference_environment(scene), view);
    const lc_ref::Image mirrors = lc_ref::trace_primary(*lc_gltf::reference_mirrors(scene), view);
    std::vector<uint8_t> mask = erode(primary.mask, size_, size_);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && !mirrors.mask[i];
    const RgbaImage truth{size_, size_, primary.rgba8()};
    mask = away_from_edges(truth, mask, 24);
    const ImageError e = compare_rgb(image, truth, mask, kPixelThreshold);

    lc_gltf::Scene unmirrored = scene;
    for (lc_gltf::Instance& instance : unmirrored.instances) {
        if (instance.node == kMirroredNode) instance.model = glm::scale(instance.model, glm::vec3(-1, 1, 1));
    }
    const RgbaImage control_truth{size_, size_,
                                  lc_ref::trace_primary(*lc_gltf::reference_environment(unmirrored), view).rgba8()};
    const ImageError control = compare_rgb(image, control_truth, mask, kPixelThreshold);
    std::printf("[ measured ] glTF mirrored node, unlit     %s\n[ measured ] ... against the unmirrored truth %s\n",
                describe(e).c_str(), describe(control).c_str());
    ASSERT_GT(e.pixels, size_t(size_) * size_ / 4);
    EXPECT_TRUE(e.mean <= kPrimaryMaxMean && e.p99 <= kPrimaryMaxP99)
        << describe(e) << "; images in " << write_failure_images(current_test_file_name(), image, truth);
    EXPECT_GE(control.mean, kControlRatio * std::max(e.mean, 0.1)) << "control: " << describe(control);
}

// The shadowed diffuse term (View::kDiffuse) of a light outside the room,
// shining through its window onto the -x wall and the floor: lit and
// shadowed pixels as the traced visibility says, with hard cubemap shadows
// and with the shadow map. Control: the same pixels all lit (no shadows)
// agree far less, so the view holds enough of both to tell.
TEST_P(GltfDraw, SunThroughTheWindowMatchesTheTracedVisibility) {
    ASSERT_NE(make_context(), nullptr);
    const lc_gltf::Scene scene = load_or_fail(scene_glb());
    lc_gltf::ModuleScene module;
    std::string error;
    lc_gltf::Light light;
    light.position = glm::vec3(6.0f, 2.5f, 0.3f);
    ASSERT_TRUE(module.create(ctx_, scene, lc_gltf::fit_probe(scene), &light, &error)) << error;
    lc_gltf::Camera camera;
    camera.eye = glm::vec3(1.5f, 1.8f, 0.0f);
    camera.target = glm::vec3(-2.0f, 0.8f, 0.3f);

    const auto environment = lc_gltf::reference_environment(scene);
    const lc_ref::LightImage truth =
        lc_ref::trace_light(*environment, *environment, reference_view(scene, camera), lc_ref::Light{light.position});
    // The control: every pixel lit, N.L alone.
    RgbaImage all_lit{size_, size_, std::vector<uint8_t>(size_t(size_) * size_ * 4, 255)};
    for (size_t i = 0; i < truth.n_dot_l.size(); ++i) {
        for (int c = 0; c < 3; ++c) all_lit.pixels[i * 4 + size_t(c)] = uint8_t(std::lround(truth.n_dot_l[i] * 255.0f));
    }
    const Agreement control = classify(all_lit, truth);

    lc_gltf::Settings settings;
    settings.cube_size = kCubeSize;
    settings.mips = LC_MIPS_NONE;
    settings.softness = 0.0f;  // hard: the truth's point light
    for (const lc_gltf::Shadows shadows : {lc_gltf::Shadows::kCubemapSoftness, lc_gltf::Shadows::kShadowMap}) {
        settings.shadows = shadows;
        const char* name = shadows == lc_gltf::Shadows::kShadowMap ? "shadow map" : "cubemap";
        size_t nans = 0;
        const RgbaImage image = draw(&module, camera, settings, lc_gltf::View::kDiffuse, &nans);
        EXPECT_EQ(nans, 0u) << name;
        const Agreement a = classify(image, truth);
        std::printf(
            "[ measured ] glTF sun patch, %-10s %.1f%% of %zu pixels classified as the truth (%.0f%% lit); "
            "all lit: %.1f%%\n",
            name, 100.0 * a.fraction, a.judged, 100.0 * a.truth_lit, 100.0 * control.fraction);
        EXPECT_GT(a.judged, size_t(size_) * size_ / 4) << name;
        EXPECT_GE(a.fraction, 0.97) << name << "; images in "
                                    << write_failure_images(current_test_file_name() + "." + name, image, all_lit);
    }
    EXPECT_LE(control.fraction, 0.75) << "the control must be far worse";
}

// Debian's assimp-testmodels: its glTF 2.0 samples.
std::string assimp_dir() { return std::string(LC_ASSIMP_MODELS_DIR) + "/glTF2"; }

bool assimp_models_present() {
    struct stat st {};
    return stat(assimp_dir().c_str(), &st) == 0;
}

TEST_P(GltfDraw, AssimpSamplesDrawFinite) {
    if (!assimp_models_present()) GTEST_SKIP() << assimp_dir() << " is missing (Debian's assimp-testmodels)";
    ASSERT_NE(make_context(), nullptr);
    const char* samples[] = {"BoxTextured-glTF/BoxTextured.gltf",
                             "BoxTextured-glTF-Binary/BoxTextured.glb",
                             "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                             "2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
                             "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf",
                             "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf",
                             "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf",
                             "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_12.gltf"};
    for (const char* sample : samples) {
        SCOPED_TRACE(sample);
        const lc_gltf::Scene scene = load_or_fail(assimp_dir() + "/" + sample);
        if (scene.instances.empty()) continue;
        lc_gltf::ModuleScene module;
        std::string error;
        const lc_gltf::ProbePlacement probe = lc_gltf::fit_probe(scene);
        ASSERT_TRUE(module.create(ctx_, scene, probe, nullptr, &error)) << error;
        lc_gltf::Settings settings;
        settings.cube_size = 64;
        size_t nans = 0;
        const RgbaImage image =
            draw(&module, lc_gltf::default_camera(scene, probe), settings, lc_gltf::View::kFrame, &nans);
        size_t drawn = 0;
        for (size_t i = 3; i < image.pixels.size(); i += 4) drawn += image.pixels[i] > 0;
        std::printf("[ measured ] %-70s %zu instances, %zu pixels drawn\n", sample, scene.instances.size(), drawn);
        EXPECT_EQ(nans, 0u);
        EXPECT_GT(drawn, size_t(size_) * size_ / 50) << "the sample should show";
    }
}

TEST(GltfLoader, AssimpMalformedSamplesAreRejectedWithOneLine) {
    if (!assimp_models_present()) GTEST_SKIP() << assimp_dir() << " is missing (Debian's assimp-testmodels)";
    const std::pair<const char*, const char*> samples[] = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", "index out of range"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "index out of range"},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "NaN or infinite"},
        {"SchemaFailures/sceneWrongType.gltf", "not valid glTF"},
        {"MissingBin/BoxTextured.gltf", "not valid glTF"},
    };
    for (const auto& [sample, words] : samples) {
        const std::string path = assimp_dir() + "/" + sample;
        lc_gltf::Scene scene;
        std::string error;
        EXPECT_FALSE(lc_gltf::load_gltf(path, &scene, &error)) << sample;
        std::printf("[ measured ] %s\n", error.c_str());
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
        EXPECT_NE(error.find(words), std::string::npos) << error;
    }
}

LC_INSTANTIATE_GL_TEST(GltfDraw);

// The program: its exit status and its stderr.
struct ToolRun {
    int status = -1;
    std::vector<std::string> lines;  // stderr
};

ToolRun run_tool(const std::string& arguments) {
    const std::string err = output_dir() + "/" + current_test_file_name() + ".stderr.txt";
    const std::string command = std::string("'") + LC_GLTF_SCENE_EXE + "' " + arguments + " >/dev/null 2>'" + err + "'";
    ToolRun out;
    const int raw = std::system(command.c_str());
    out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream file(err);
    for (std::string line; std::getline(file, line);) out.lines.push_back(line);
    return out;
}

bool file_exists(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && st.st_size > 0;
}

TEST(GltfProgram, RendersAGeneratedSceneIntoPngs) {
    const std::string file = scene_glb();
    for (const char* backend : {"egl", "osmesa"}) {
        const std::string out = output_dir() + "/" + current_test_file_name() + ".frames_" + backend;
        const ToolRun run = run_tool("'" + file + "' --out '" + out +
                                     "' --size 64 --frames 2 --cube 32 --light 5,2.2,0.3 --backend " + backend);
        std::string all;
        for (const std::string& line : run.lines) all += line + "\n";
        if (run.status != 0 && all.find("no offscreen GL") != std::string::npos && !running_in_ci()) {
            std::printf("[ skipped  ] %s: %s", backend, all.c_str());
            continue;
        }
        EXPECT_EQ(run.status, 0) << all;
        EXPECT_TRUE(file_exists(out + "/frame_000.png") && file_exists(out + "/frame_001.png")) << all;
        EXPECT_NE(all.find("baking"), std::string::npos) << all;
        EXPECT_NE(all.find("frame 2/2"), std::string::npos) << all;
    }
}

// summary.csv's rows as maps of column to field (no quoted commas in what is read here).
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& line) {
        std::vector<std::string> fields;
        std::stringstream ss(line);
        for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
        return fields;
    };
    std::string line;
    if (!std::getline(in, line)) return rows;
    const std::vector<std::string> header = split(line);
    while (std::getline(in, line)) {
        const std::vector<std::string> fields = split(line);
        std::map<std::string, std::string> row;
        for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

// --measure on the example scene (written by --write-example): every
// setting timed against the infinite cubemap, its error against the truth,
// the CSV, the plots and a recommendation. The figures must say what the
// techniques are for: local correction far better than the infinite
// cubemap, and shadows far better than none.
TEST(GltfProgram, MeasureWritesTheTradeAndARecommendation) {
    const std::string file = output_dir() + "/" + current_test_file_name() + ".example.glb";
    ASSERT_EQ(run_tool("--write-example '" + file + "'").status, 0);
    for (const char* backend : {"egl", "osmesa"}) {
        const std::string out = output_dir() + "/" + current_test_file_name() + ".measure_" + backend;
        const ToolRun run = run_tool("'" + file + "' --measure --quick --size 64 --budget 8/255 --light 5,2.2,0.3,0.2" +
                                     " --camera 1.6,2.2,1.6,-0.5,0.3,-0.8 --out '" + out + "' --backend " + backend);
        std::string all;
        for (const std::string& line : run.lines) all += line + "\n";
        if (run.status != 0 && all.find("no offscreen GL") != std::string::npos && !running_in_ci()) {
            std::printf("[ skipped  ] %s: %s", backend, all.c_str());
            continue;
        }
        ASSERT_EQ(run.status, 0) << all;
        std::map<std::string, double> error;  // by technique + setting
        std::map<std::string, double> ratio;
        for (const auto& row : read_csv(out + "/summary.csv")) {
            const std::string id = row.at("technique") + " " + row.at("setting");
            if (!row.at("mean_err").empty()) error[id] = std::stod(row.at("mean_err"));
            if (!row.at("ratio").empty()) ratio[id] = std::stod(row.at("ratio"));
        }
        for (const char* id : {"infinite cube=256", "local_box cube=64", "local_box cube=256", "local_sphere cube=256",
                               "local_box per_vertex cube=256", "local_box glossy_distance cube=256",
                               "unshadowed lit without shadows", "cubemap_soft cube=256 softness=1.5",
                               "cubemap_area_light cube=256 radius rule", "shadow_map map=1024 pcf=4 cached"}) {
            EXPECT_TRUE(error.count(id) && ratio.count(id)) << id << " missing from summary.csv";
            EXPECT_GT(ratio[id], 0.0) << id;
        }
        EXPECT_EQ(ratio["infinite cube=256"], 1.0) << "the baseline of every ratio";
        const double box = error["local_box cube=256"], infinite = error["infinite cube=256"];
        const double area = error["cubemap_area_light cube=256 radius rule"],
                     none = error["unshadowed lit without shadows"];
        std::printf("[ measured ] %s: box %.2f, infinite %.2f; area-light shadows %.2f, none %.2f\n", backend, box,
                    infinite, area, none);
        EXPECT_LT(box, 10.0);
        EXPECT_GT(infinite, 4.0 * box) << "the control: the infinite cubemap, no local correction";
        EXPECT_LT(area, 4.0);
        EXPECT_GT(none, 10.0 * area) << "the control: no shadows";
        std::ifstream md(out + "/summary.md");
        const std::string report((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
        EXPECT_NE(report.find("the cheapest setting within the budget of 8/255"), std::string::npos) << report;
        EXPECT_TRUE(file_exists(out + "/images/truth_reflection.png") &&
                    file_exists(out + "/images/00_reflection_inf.png"))
            << "the pictures behind the figures";
        if (all.find("plots skipped") == std::string::npos) {
            EXPECT_TRUE(file_exists(out + "/pareto_reflection.png") && file_exists(out + "/pareto_shadows.png")) << all;
        }
    }
}

TEST(GltfProgram, MeasureOptionsAreChecked) {
    const std::string good = scene_gltf();
    for (const std::string& arguments :
         {"'" + good + "' --measure --budget -1", "'" + good + "' --measure --budget x/255", "'" + good + "' --quick",
          std::string("--write-example")}) {
        const ToolRun run = run_tool(arguments);
        EXPECT_EQ(run.status, 1) << arguments;
        EXPECT_EQ(run.lines.size(), 1u) << arguments;
    }
}

TEST(GltfProgram, HelpExitsZero) {
    const ToolRun run = run_tool("--help");
    EXPECT_EQ(run.status, 0);
    EXPECT_TRUE(run.lines.empty());
}

TEST(GltfProgram, BadFilesAndOptionsExitOneWithOneLine) {
    const std::string bad = write_bytes("program_bad.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[");
    const std::string good = scene_gltf();
    for (const std::string& arguments :
         {"'" + bad + "'", "'" + good + "' --size 0", "'" + good + "' --bogus 1", std::string("--size 64"),
          "'" + good + "' --light 1,2", "'" + good + "' --probe 3,1,0,-2,0,-2,2,3,2"}) {
        const ToolRun run = run_tool(arguments);
        EXPECT_EQ(run.status, 1) << arguments;
        // The progress line "loading" comes first for a file; then exactly one error line.
        size_t errors = 0;
        for (const std::string& line : run.lines) errors += line.find("loading") == std::string::npos;
        EXPECT_EQ(errors, 1u) << arguments;
    }
}

}  // namespace
}  // namespace lc_test
