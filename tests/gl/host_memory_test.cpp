// Memory the host controls: the module's bulk CPU memory comes from the
// host's lc_allocation_callbacks, running out of it is LC_ERROR_OUT_OF_MEMORY
// with one log line and nothing lost, a cubemap may keep no CPU copy, and
// lc_context_get_stats counts the bytes each kind of object holds.
#include <stb/stb_image_write.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "support/counting_allocator.h"
#include "support/gl_fixture.h"

namespace lc_test {
namespace {

namespace fs = std::filesystem;

uint64_t fnv1a(const std::vector<uint8_t>& bytes) {
    uint64_t h = 1469598103934665603ull;
    for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
    return h;
}

void append_bytes(void* context, void* data, int size) {
    auto& out = *static_cast<std::vector<uint8_t>*>(context);
    out.insert(out.end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

constexpr uint32_t kFace = 4;  // small: every allocation is tried, many times

// Six faces of kFace^2 RGBA8, one colour and a gradient each.
std::vector<uint8_t> face_pixels(int face) {
    std::vector<uint8_t> pixels(kFace * kFace * 4);
    for (uint32_t i = 0; i < kFace * kFace; ++i) {
        pixels[4 * i + 0] = uint8_t(40 * face + 10 * (i % kFace));
        pixels[4 * i + 1] = uint8_t(250 - 40 * face);
        pixels[4 * i + 2] = uint8_t(16 * (i / kFace) + 20);
        pixels[4 * i + 3] = 255;
    }
    return pixels;
}

lc_cubemap_desc cubemap_desc(const std::vector<uint8_t> (&faces)[6], lc_mip_mode mips, const char* label) {
    lc_cubemap_desc d{};
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{kFace, kFace, faces[f].data()};
    d.mips = mips;
    d.label = label;
    return d;
}

lc_probe_desc box_probe(lc_cubemap cubemap) {
    lc_probe_desc d{};
    d.cubemap = cubemap;
    d.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        d.box_min[i] = -4.0f;
        d.box_max[i] = 4.0f;
    }
    d.box_min[1] = 0.0f;
    d.position[1] = 1.5f;
    return d;
}

// A floor quad from (-0.5, 0, -0.5) to (0.5, 0, 0.5), with texcoords. Vertex
// 1's normal is zero, so lc_mesh_create's repair (and its scratch) runs: it
// becomes the triangles' +y, the others' normal.
struct Floor {
    float positions[12] = {-0.5f, 0, 0.5f, 0.5f, 0, 0.5f, 0.5f, 0, -0.5f, -0.5f, 0, -0.5f};
    float normals[12] = {0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0};
    float texcoords[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    uint32_t indices[6] = {0, 1, 2, 0, 2, 3};

    lc_mesh_desc desc() const {
        lc_mesh_desc d{};
        d.positions = positions;
        d.normals = normals;
        d.texcoords = texcoords;
        d.vertex_count = 4;
        d.indices = indices;
        d.index_count = 6;
        d.label = "floor";
        return d;
    }
};

class HostMemory : public GlTest {
protected:
    // A context on the fixture's platform whose bulk memory comes from `allocator`.
    lc_result create_context(CountingAllocator* allocator, lc_context** out) {
        lc_context_desc desc{};
        desc.get_proc_address = lc_platform_get_proc_address;
        desc.loader_user = platform_;
        desc.log = LogCapture::callback;
        desc.log_user = &log_;
        desc.flags = LC_CONTEXT_CHECK_GL_ERRORS;
        desc.allocator = allocator->callbacks();
        return lc_context_create(&desc, out);
    }
};

// The objects the scripted sequence makes; {0} until made.
struct Scene {
    lc_context* ctx = nullptr;
    CountingAllocator* allocator = nullptr;  // ctx's
    lc_mesh floor{0};
    lc_texture texture{0};
    lc_light light{0};
    // From pixels (filtered mips), baked, a PNG cross, a KTX file, six PNG files, ASTC KTX bytes.
    lc_cubemap cubemaps[6] = {};
    lc_probe probes[6] = {};
};

// Each step of the sequence: one or two public calls that make (or change,
// or destroy) objects, returning the first result that is not LC_OK.
using Step = std::function<lc_result(Scene&)>;

// The draws of every object of the scene, a floor each, side by side.
std::vector<lc_draw_desc> scene_draws(const Scene& s) {
    std::vector<lc_draw_desc> draws;
    if (!s.floor.id) return draws;
    lc_draw_desc d{};
    d.mesh = s.floor;
    const float view_projection[16] = {0.2f, 0, 0, 0, 0, 0, -0.1f, 0, 0, -0.5f, 0, 0, 0, 0, 0, 1};
    for (int i = 0; i < 16; ++i) d.view_projection[i] = view_projection[i];
    d.camera_position[1] = 2.5f;
    d.model[0] = d.model[5] = d.model[10] = d.model[15] = 1.0f;
    auto draw_at = [&](float x, lc_draw_desc draw) {
        draw.model[12] = x;
        draws.push_back(draw);
    };
    lc_draw_desc base = d;
    base.material.base_color[0] = base.material.base_color[1] = base.material.base_color[2] = 0.8f;
    base.material.base_texture = s.texture;
    base.light = s.light;
    base.ambient[0] = base.ambient[1] = base.ambient[2] = 0.2f;
    draw_at(-4.0f, base);
    for (int i = 0; i < 6; ++i) {
        if (!s.probes[i].id) continue;
        lc_draw_desc mirror = d;
        mirror.material.environment = s.probes[i];
        mirror.material.reflectivity = 1.0f;
        mirror.material.roughness = i == 0 ? 0.4f : 0.0f;  // the filtered chain's levels too
        draw_at(-2.5f + float(i), mirror);
    }
    return draws;
}

// Every object of the scene drawn into the platform's image, and its hash:
// equal hashes mean every object still draws exactly as it did.
uint64_t draw_scene(lc_platform* platform, uint32_t size, const Scene& s, std::string* error) {
    lc_platform_clear(platform, 0, 0, 0, 1);
    if (!s.floor.id) return 0;
    for (const lc_draw_desc& draw : scene_draws(s)) {
        const lc_result r = lc_draw(s.ctx, &draw);
        if (r != LC_OK)
            *error +=
                std::string("a draw at x = ") + std::to_string(draw.model[12]) + ": " + lc_result_string(r) + "\n";
    }
    std::vector<uint8_t> pixels(size_t(size) * size * 4);
    lc_platform_read_rgba8(platform, pixels.data());
    return fnv1a(pixels);
}

void destroy_scene(Scene& s) {
    for (lc_probe p : s.probes) lc_probe_destroy(s.ctx, p);
    for (lc_cubemap c : s.cubemaps) lc_cubemap_destroy(s.ctx, c);
    lc_light_destroy(s.ctx, s.light);
    lc_texture_destroy(s.ctx, s.texture);
    lc_mesh_destroy(s.ctx, s.floor);
    lc_context_destroy(s.ctx);
    s = Scene{};
}

// A failing allocator for every k: each call of a scripted sequence returns
// LC_OK or LC_ERROR_OUT_OF_MEMORY, a refusal is one error line and loses
// nothing (every earlier object draws the same image), the same call then
// succeeds, and alloc and free calls balance once the context is destroyed.
TEST_P(HostMemory, EveryAllocationMayFailAndLosesNothing) {
    const fs::path dir = fs::path(LC_TEST_OUTPUT_DIR) / current_test_file_name();
    fs::create_directories(dir);
    const std::string ktx_path = (dir / "from_pixels.ktx").string();
    const std::string astc_path = (dir / "from_pixels_astc.ktx").string();
    const std::string faces_prefix = (dir / "baked").string();
    const char* const suffixes[6] = {"_px.png", "_nx.png", "_py.png", "_ny.png", "_pz.png", "_nz.png"};
    std::string face_paths[6];
    for (int f = 0; f < 6; ++f) face_paths[f] = faces_prefix + suffixes[f];

    std::vector<uint8_t> faces[6];
    for (int f = 0; f < 6; ++f) faces[f] = face_pixels(f);
    // A horizontal cross of those faces as a PNG in memory (+Y -X +Z +X -Z -Y cells).
    std::vector<uint8_t> cross(size_t(4 * kFace) * (3 * kFace) * 4, 0);
    const int cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; ++f)
        for (uint32_t y = 0; y < kFace; ++y)
            for (uint32_t x = 0; x < kFace; ++x)
                for (int c = 0; c < 4; ++c)
                    cross[((cells[f][1] * kFace + y) * 4 * kFace + cells[f][0] * kFace + x) * 4 + c] =
                        faces[f][(y * kFace + x) * 4 + c];
    std::vector<uint8_t> png;
    ASSERT_NE(stbi_write_png_to_func(append_bytes, &png, 4 * kFace, 3 * kFace, 4, cross.data(), 16 * kFace), 0);
    const uint8_t texels[16] = {255, 255, 255, 255, 90, 90, 90, 255, 90, 90, 90, 255, 255, 255, 255, 255};
    const Floor floor;

    // Cubemap i of the scene gets its box probe, probe i.
    auto with_probe = [](Scene& s, int i) {
        const lc_probe_desc p = box_probe(s.cubemaps[i]);
        return lc_probe_create(s.ctx, &p, &s.probes[i]);
    };
    const Step make_mesh = [&](Scene& s) {
        const lc_mesh_desc d = floor.desc();
        return lc_mesh_create(s.ctx, &d, &s.floor);
    };
    const Step make_cubemap = [&](Scene& s) {
        const lc_cubemap_desc d = cubemap_desc(faces, LC_MIPS_FILTERED, "pixels");
        const lc_result r = lc_cubemap_create(s.ctx, &d, &s.cubemaps[0]);
        return r ? r : with_probe(s, 0);
    };
    const Step make_texture = [&](Scene& s) {
        lc_texture_desc d{};
        d.image = lc_image{2, 2, texels};
        d.mips = LC_MIPS_GENERATE;
        return lc_texture_create(s.ctx, &d, &s.texture);
    };
    const Step make_light = [&](Scene& s) {
        lc_light_desc d{};
        d.position[1] = 5.0f;
        d.shadow_map_size = 16;
        return lc_light_create(s.ctx, &d, &s.light);
    };
    const Step bake = [&](Scene& s) {
        lc_bake_item item{};
        item.mesh = s.floor;
        item.material.base_color[0] = 0.9f;
        item.material.base_texture = s.texture;
        lc_bake_desc d{};
        d.position[1] = 1.0f;
        d.size = kFace;
        d.mips = LC_MIPS_GENERATE;
        d.items = &item;
        d.item_count = 1;
        d.background[2] = 0.5f;
        const lc_result r = lc_cubemap_bake(s.ctx, &d, &s.cubemaps[1]);
        return r ? r : with_probe(s, 1);
    };
    const Step load_png = [&](Scene& s) {
        lc_cubemap_file_desc d{};
        d.layout = LC_LAYOUT_HORIZONTAL_CROSS;
        d.cross_data = png.data();
        d.cross_size = png.size();
        d.mips = LC_MIPS_GENERATE;
        const lc_result r = lc_cubemap_load(s.ctx, &d, &s.cubemaps[2]);
        return r ? r : with_probe(s, 2);
    };
    const Step save_and_load_ktx = [&](Scene& s) {
        lc_ktx_save_desc save{};
        save.path = ktx_path.c_str();
        if (lc_result r = lc_cubemap_save_ktx(s.ctx, s.cubemaps[0], &save)) return r;
        lc_ktx_load_desc d{};
        d.path = ktx_path.c_str();
        const lc_result r = lc_cubemap_load_ktx(s.ctx, &d, &s.cubemaps[3]);
        return r ? r : with_probe(s, 3);
    };
    // The PNG encoder and six decodes from paths.
    const Step save_and_load_png_faces = [&](Scene& s) {
        if (lc_result r = lc_cubemap_save_png_faces(s.ctx, s.cubemaps[1], faces_prefix.c_str())) return r;
        lc_cubemap_file_desc d{};
        d.layout = LC_LAYOUT_SIX_FILES;
        for (int f = 0; f < 6; ++f) d.face_paths[f] = face_paths[f].c_str();
        const lc_result r = lc_cubemap_load(s.ctx, &d, &s.cubemaps[4]);
        return r ? r : with_probe(s, 4);
    };
    // The ASTC encoder (a build without one saves the file as it is), and a KTX load from memory.
    const Step save_astc_and_load_bytes = [&](Scene& s) {
        lc_ktx_save_desc save{};
        save.path = astc_path.c_str();
        save.encoding = LC_TEST_WITH_ASTCENC ? LC_KTX_ASTC_4x4 : LC_KTX_AS_IS;
        if (lc_result r = lc_cubemap_save_ktx(s.ctx, s.cubemaps[0], &save)) return r;
        std::ifstream file(astc_path, std::ios::binary);
        const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
        lc_ktx_load_desc d{};
        d.data = bytes.data();
        d.size = bytes.size();
        const lc_result r = lc_cubemap_load_ktx(s.ctx, &d, &s.cubemaps[5]);
        return r ? r : with_probe(s, 5);
    };
    // One update a step: an update copies its label, so either may fail.
    const Step update_probe = [&](Scene& s) {
        lc_probe_desc p = box_probe(s.cubemaps[1]);
        p.position[1] = 1.0f;
        return lc_probe_update(s.ctx, s.probes[0], &p);
    };
    const Step update_light = [&](Scene& s) {
        lc_light_desc d{};
        d.position[1] = 6.0f;
        d.shadow_map_size = 32;
        return lc_light_update(s.ctx, s.light, &d);
    };
    const Step destroy = [&](Scene& s) {
        if (lc_result r = lc_probe_destroy(s.ctx, s.probes[2])) return r;
        s.probes[2] = lc_probe{0};
        const lc_result r = lc_cubemap_destroy(s.ctx, s.cubemaps[2]);
        s.cubemaps[2] = lc_cubemap{0};
        return r;
    };
    // The program cache's calls: programs built ahead for the scene's draws,
    // and their binaries saved and taken by a second context (where none is
    // built yet, so that each is loaded). They change no object, so their
    // pictures are the step's before.
    const Step prepare = [&](Scene& s) {
        const std::vector<lc_draw_desc> draws = scene_draws(s);
        return lc_prepare(s.ctx, draws.data(), uint32_t(draws.size()));
    };
    const Step save_and_load_programs = [&](Scene& s) {
        size_t size = 0;
        if (lc_result r = lc_program_cache_save(s.ctx, nullptr, 0, &size)) return r;
        std::vector<uint8_t> blob(size);
        if (lc_result r = lc_program_cache_save(s.ctx, blob.data(), blob.size(), &size)) return r;
        lc_context* other = nullptr;
        if (lc_result r = create_context(s.allocator, &other)) return r;
        uint32_t loaded = 0;
        const lc_result r = lc_program_cache_load(other, blob.data(), blob.size(), &loaded);
        if (r == LC_OK) EXPECT_GT(loaded, 1u) << "the surface programs and the depth pass";
        lc_context_destroy(other);
        return r;
    };
    const std::set<std::string> keep_the_picture = {"lc_prepare (the scene's draws)",
                                                    "lc_program_cache_save + lc_program_cache_load (a second context)"};

    std::vector<std::pair<const char*, Step>> steps = {
        {"lc_mesh_create", make_mesh},
        {"lc_cubemap_create (filtered mips) + lc_probe_create", make_cubemap},
        {"lc_texture_create", make_texture},
        {"lc_light_create", make_light},
        {"lc_cubemap_bake + lc_probe_create", bake},
        {"lc_cubemap_load (a PNG cross in memory) + lc_probe_create", load_png},
        {"lc_cubemap_save_ktx + lc_cubemap_load_ktx (a file) + lc_probe_create", save_and_load_ktx},
        {"lc_cubemap_save_png_faces + lc_cubemap_load (six PNG files) + lc_probe_create", save_and_load_png_faces},
        {"lc_cubemap_save_ktx (ASTC 4x4 where astcenc is built) + lc_cubemap_load_ktx (in memory) + lc_probe_create",
         save_astc_and_load_bytes},
        {"lc_probe_update", update_probe},
        {"lc_light_update", update_light},
        {"lc_prepare (the scene's draws)", prepare},
        {"lc_probe_destroy + lc_cubemap_destroy", destroy},
    };
    // Only where the driver gives program binaries out (Mesa with its shader cache on).
    if (driver_lists_binary_formats())
        steps.insert(steps.end() - 1,
                     {"lc_program_cache_save + lc_program_cache_load (a second context)", save_and_load_programs});

    // The run with nothing refused: its allocation count and, after each step, the scene's image.
    CountingAllocator reference;
    Scene scene;
    scene.allocator = &reference;
    ASSERT_EQ(create_context(&reference, &scene.ctx), LC_OK) << log_.errors();
    std::string error;
    std::vector<uint64_t> images = {draw_scene(platform_, size_, scene, &error)};
    std::vector<uint64_t> requests_after = {reference.requests};
    for (const auto& [name, step] : steps) {
        ASSERT_EQ(step(scene), LC_OK) << name << ": " << log_.errors();
        images.push_back(draw_scene(platform_, size_, scene, &error));
        requests_after.push_back(reference.requests);
        ASSERT_EQ(error, "") << name;
    }
    // Each step changes the picture, so comparing pictures checks every object.
    for (size_t i = 1; i < images.size(); ++i) {
        if (keep_the_picture.count(steps[i - 1].first))
            EXPECT_EQ(images[i], images[i - 1]) << steps[i - 1].first;
        else
            EXPECT_NE(images[i], images[i - 1]) << steps[i - 1].first;
    }
    destroy_scene(scene);
    ASSERT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    EXPECT_FALSE(reference.bad_alignment);
    EXPECT_EQ(reference.allocations, reference.frees) << "every block is freed by lc_context_destroy";
    // Every step that keeps pixels, arrays or decodes asks the allocator (the context once, the
    // mesh 4 arrays and its repair, the filtered cubemap 6 faces and its chain): not a test of nothing.
    // The refused runs draw nothing between the steps (a draw builds
    // programs, which the steps after it would then not build), so a run of
    // the steps alone counts their allocations.
    CountingAllocator steps_only;
    Scene alone;
    alone.allocator = &steps_only;
    ASSERT_EQ(create_context(&steps_only, &alone.ctx), LC_OK) << log_.errors();
    for (const auto& [name, step] : steps) ASSERT_EQ(step(alone), LC_OK) << name << ": " << log_.errors();
    destroy_scene(alone);
    const uint64_t total = steps_only.requests;
    ASSERT_GE(requests_after[1] - requests_after[0], 4u + 2u);  // and the normal repair's two
    ASSERT_GE(requests_after[2] - requests_after[1], 6u + 6u * 2u);
    for (size_t i : {3, 5, 6, 7, 8, 9})  // the texture, the bake, the PNG, the KTX file, the PNG faces, the ASTC
        EXPECT_GT(requests_after[i] - requests_after[i - 1], 0u) << steps[i - 1].first << " allocates nothing";
    std::printf("[ measured ] the sequence asks the allocator %llu times\n", static_cast<unsigned long long>(total));

    uint64_t absorbed = 0;  // refusals that failed no call
    for (uint64_t k = 1; k <= total; ++k) {
        SCOPED_TRACE("allocation " + std::to_string(k) + " refused");
        log_.clear();
        CountingAllocator allocator;
        allocator.fail_at = k;
        Scene s;
        s.allocator = &allocator;
        const lc_result created = create_context(&allocator, &s.ctx);
        size_t failed_step = steps.size();  // none
        if (created == LC_OK) {
            for (size_t i = 0; i < steps.size() && failed_step == steps.size(); ++i) {
                const lc_result r = steps[i].second(s);
                if (r == LC_OK) continue;
                ASSERT_EQ(r, LC_ERROR_OUT_OF_MEMORY) << steps[i].first << ": " << log_.errors();
                failed_step = i;
            }
        } else {
            ASSERT_EQ(created, LC_ERROR_OUT_OF_MEMORY);
            ASSERT_EQ(s.ctx, nullptr);
        }
        if (created == LC_OK && failed_step == steps.size()) {
            // A refusal the code that asked did without, which should not
            // be: even stb_image's JPEG probe, which takes a refused JPEG
            // decoder for "not a JPEG" and reads on, fails the load. Nothing
            // failed, so nothing is logged, and the scene is the reference's.
            ++absorbed;
            std::string draw_error;
            EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
            EXPECT_EQ(draw_scene(platform_, size_, s, &draw_error), images.back());
            EXPECT_EQ(draw_error, "");
            destroy_scene(s);
            EXPECT_EQ(allocator.allocations, allocator.frees) << "a block leaked";
            continue;
        }
        ASSERT_EQ(log_.count(LC_LOG_ERROR), 1) << "one line per refusal:\n" << log_.errors();
        EXPECT_NE(log_.errors().find("out of memory"), std::string::npos) << log_.errors();
        EXPECT_NE(log_.errors().find("bytes"), std::string::npos) << "the line gives the size: " << log_.errors();
        if (created == LC_OK) {
            // Nothing registered before is lost or changed ...
            std::string draw_error;
            EXPECT_EQ(draw_scene(platform_, size_, s, &draw_error), images[failed_step]) << steps[failed_step].first;
            EXPECT_EQ(draw_error, "");
            // ... and the same call succeeds now that memory is there.
            EXPECT_EQ(steps[failed_step].second(s), LC_OK) << steps[failed_step].first << ": " << log_.errors();
            EXPECT_EQ(draw_scene(platform_, size_, s, &draw_error), images[failed_step + 1])
                << steps[failed_step].first;
            destroy_scene(s);
        }
        EXPECT_EQ(allocator.allocations, allocator.frees) << "a block leaked";
        if (HasFatalFailure() || HasNonfatalFailure()) break;  // one k's story is enough
    }
    std::printf("[ measured ] %llu of the %llu refusals failed no call\n", static_cast<unsigned long long>(absorbed),
                static_cast<unsigned long long>(total));
    EXPECT_EQ(absorbed, 0u) << "every refusal is an error, stb_image's JPEG probe's too";
}

// Floors with the probes of `probes` as mirrors, side by side; LC_OK or the first draw's error.
lc_result draw_mirrors(lc_context* ctx, lc_mesh floor, std::initializer_list<lc_probe> probes) {
    lc_draw_desc d{};
    d.mesh = floor;
    const float view_projection[16] = {0.5f, 0, 0, 0, 0, 0, -0.1f, 0, 0, -0.9f, 0, 0, 0, 0, 0, 1};
    for (int i = 0; i < 16; ++i) d.view_projection[i] = view_projection[i];
    d.camera_position[1] = 2.5f;
    d.model[0] = d.model[5] = d.model[10] = d.model[15] = 1.0f;
    d.material.reflectivity = 1.0f;
    float x = -0.6f;
    for (lc_probe probe : probes) {
        d.material.environment = probe;
        d.model[12] = x;
        x += 1.2f;
        if (lc_result r = lc_draw(ctx, &d)) return r;
    }
    return LC_OK;
}

// LC_CUBEMAP_NO_CPU_COPY: no CPU bytes once uploaded; after a context loss
// its draws are LC_ERROR_CONTEXT_LOST until lc_cubemap_resupply, then the
// same picture; a cubemap that keeps its copy (the control) needs nothing.
TEST_P(HostMemory, CubemapWithoutCpuCopyIsResuppliedAfterALoss) {
    ASSERT_TRUE(make_context());
    std::vector<uint8_t> faces[6], inverted[6];
    for (int f = 0; f < 6; ++f) {
        faces[f] = face_pixels(f);
        inverted[f] = faces[f];
        for (size_t i = 0; i < inverted[f].size(); ++i)
            if (i % 4 != 3) inverted[f][i] = uint8_t(255 - inverted[f][i]);
    }
    const Floor floor_arrays;
    const lc_mesh_desc mesh_desc = floor_arrays.desc();
    lc_mesh floor;
    ASSERT_EQ(lc_mesh_create(ctx_, &mesh_desc, &floor), LC_OK) << log_.errors();
    lc_cubemap_desc d = cubemap_desc(faces, LC_MIPS_GENERATE, "kept");
    lc_cubemap kept, no_copy;
    ASSERT_EQ(lc_cubemap_create(ctx_, &d, &kept), LC_OK) << log_.errors();
    d.label = "no copy";
    d.flags = LC_CUBEMAP_NO_CPU_COPY;
    ASSERT_EQ(lc_cubemap_create(ctx_, &d, &no_copy), LC_OK) << log_.errors();
    d.flags = 1u << 5;
    lc_cubemap unused;
    expect_rejected(lc_cubemap_create(ctx_, &d, &unused), LC_ERROR_INVALID_ARGUMENT, "flags");
    lc_probe kept_probe, no_copy_probe;
    const lc_probe_desc kept_desc = box_probe(kept), no_copy_desc = box_probe(no_copy);
    ASSERT_EQ(lc_probe_create(ctx_, &kept_desc, &kept_probe), LC_OK);
    ASSERT_EQ(lc_probe_create(ctx_, &no_copy_desc, &no_copy_probe), LC_OK);

    const uint64_t chain_bytes = 6 * (16 + 4 + 1) * 4;  // 4^2, 2^2, 1^2 RGBA8 on six faces
    lc_context_stats stats;
    ASSERT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
    EXPECT_EQ(stats.cpu_bytes_cubemaps, chain_bytes) << "only the kept cubemap's copy";
    EXPECT_EQ(stats.gpu_bytes_cubemaps, 2 * chain_bytes);

    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(draw_mirrors(ctx_, floor, {kept_probe, no_copy_probe}), LC_OK) << log_.errors();
    const std::vector<uint8_t> before = read_rgba8();
    lc_ktx_save_desc save{};
    save.path = "unused.ktx";
    expect_rejected(lc_cubemap_save_ktx(ctx_, no_copy, &save), LC_ERROR_UNSUPPORTED, "LC_CUBEMAP_NO_CPU_COPY");
    expect_rejected(lc_cubemap_save_png_faces(ctx_, no_copy, "unused"), LC_ERROR_UNSUPPORTED, "LC_CUBEMAP_NO_CPU_COPY");
    d.flags = 0;
    expect_rejected(lc_cubemap_resupply(ctx_, kept, &d), LC_ERROR_INVALID_ARGUMENT, "keeps this cubemap's CPU copy");

    // Re-supplied while not lost: the new pixels replace the texture ...
    const lc_cubemap_desc other = cubemap_desc(inverted, LC_MIPS_GENERATE, "ignored");
    ASSERT_EQ(lc_cubemap_resupply(ctx_, no_copy, &other), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(draw_mirrors(ctx_, floor, {kept_probe, no_copy_probe}), LC_OK) << log_.errors();
    EXPECT_NE(read_rgba8(), before) << "the draw reads the re-supplied pixels";

    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    expect_rejected(lc_cubemap_resupply(ctx_, no_copy, &d), LC_ERROR_CONTEXT_LOST, "lc_context_restored");
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    ASSERT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
    EXPECT_EQ(stats.gpu_bytes_cubemaps, chain_bytes) << "the no-copy cubemap has no texture yet";
    lc_platform_clear(platform_, 0, 0, 0, 1);
    EXPECT_EQ(draw_mirrors(ctx_, floor, {kept_probe}), LC_OK) << "the control: " << log_.errors();
    expect_rejected(draw_mirrors(ctx_, floor, {no_copy_probe}), LC_ERROR_CONTEXT_LOST,
                    {"no copy", "lc_cubemap_resupply"});

    // ... and must match the cubemap: size, format and mip mode.
    const std::vector<uint8_t> small(2 * 2 * 4, 200);
    lc_cubemap_desc wrong = cubemap_desc(faces, LC_MIPS_NONE, "wrong");
    expect_rejected(lc_cubemap_resupply(ctx_, no_copy, &wrong), LC_ERROR_INVALID_ARGUMENT, "mip mode");
    for (auto& face : wrong.faces) face = lc_image{2, 2, small.data()};
    wrong.mips = LC_MIPS_GENERATE;
    expect_rejected(lc_cubemap_resupply(ctx_, no_copy, &wrong), LC_ERROR_INVALID_ARGUMENT, "2x2");
    wrong.faces[3].pixels = nullptr;
    expect_rejected(lc_cubemap_resupply(ctx_, no_copy, &wrong), LC_ERROR_INVALID_ARGUMENT, "face 3");
    expect_rejected(lc_cubemap_resupply(ctx_, lc_cubemap{0}, &d), LC_ERROR_INVALID_HANDLE, "not a live cubemap");

    d.flags = LC_CUBEMAP_NO_CPU_COPY;
    ASSERT_EQ(lc_cubemap_resupply(ctx_, no_copy, &d), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(draw_mirrors(ctx_, floor, {kept_probe, no_copy_probe}), LC_OK) << log_.errors();
    EXPECT_EQ(read_rgba8(), before) << "the same picture as before the loss";
    ASSERT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
    EXPECT_EQ(stats.cpu_bytes_cubemaps, chain_bytes);
    EXPECT_EQ(stats.gpu_bytes_cubemaps, 2 * chain_bytes);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

// lc_context_get_stats' bytes follow the objects: each kind's CPU copy and
// GPU estimate appear with it, leave with it, and the GPU ones are 0 while
// the context is lost and back once it is restored.
TEST_P(HostMemory, StatsCountTheBytesOfEachKindAsObjectsComeAndGo) {
    ASSERT_TRUE(make_context());
    lc_context_stats s;
    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    const lc_context_stats zero{};
    EXPECT_EQ(std::memcmp(&s, &zero, sizeof s), 0) << "a new context holds nothing";

    const Floor floor_arrays;
    const lc_mesh_desc mesh_desc = floor_arrays.desc();
    lc_mesh floor;
    ASSERT_EQ(lc_mesh_create(ctx_, &mesh_desc, &floor), LC_OK);
    const uint64_t mesh_bytes = 4 * (3 + 3 + 2) * sizeof(float) + 6 * sizeof(uint32_t);
    std::vector<uint8_t> faces[6];
    for (int f = 0; f < 6; ++f) faces[f] = face_pixels(f);
    const lc_cubemap_desc cube = cubemap_desc(faces, LC_MIPS_NONE, "one level");
    lc_cubemap cubemap;
    ASSERT_EQ(lc_cubemap_create(ctx_, &cube, &cubemap), LC_OK);
    const uint64_t cube_bytes = 6 * kFace * kFace * 4;
    const uint8_t texels[16] = {};
    lc_texture_desc texture_desc{};
    texture_desc.image = lc_image{2, 2, texels};
    lc_texture texture;
    ASSERT_EQ(lc_texture_create(ctx_, &texture_desc, &texture), LC_OK);
    lc_light_desc light_desc{};
    light_desc.position[1] = 3.0f;
    light_desc.shadow_map_size = 32;
    lc_light light;
    ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK);
    lc_probe probe;
    const lc_probe_desc probe_desc = box_probe(cubemap);
    ASSERT_EQ(lc_probe_create(ctx_, &probe_desc, &probe), LC_OK);
    ASSERT_EQ(draw_mirrors(ctx_, floor, {probe}), LC_OK) << log_.errors();

    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    EXPECT_EQ(s.cpu_bytes_meshes, mesh_bytes);
    EXPECT_EQ(s.gpu_bytes_meshes, mesh_bytes);
    EXPECT_EQ(s.cpu_bytes_cubemaps, cube_bytes);
    EXPECT_EQ(s.gpu_bytes_cubemaps, cube_bytes);
    EXPECT_EQ(s.cpu_bytes_textures, 16u);
    EXPECT_EQ(s.gpu_bytes_textures, 16u);
    EXPECT_EQ(s.gpu_bytes_lights, 32u * 32u * 4u);
    EXPECT_GE(s.programs, 1u) << "the draw built its program";

    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    EXPECT_EQ(s.gpu_bytes_meshes + s.gpu_bytes_cubemaps + s.gpu_bytes_textures + s.gpu_bytes_lights, 0u);
    EXPECT_EQ(s.cpu_bytes_meshes + s.cpu_bytes_cubemaps + s.cpu_bytes_textures, mesh_bytes + cube_bytes + 16u)
        << "the copies stay for the restore";
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    EXPECT_EQ(s.gpu_bytes_meshes + s.gpu_bytes_cubemaps + s.gpu_bytes_textures + s.gpu_bytes_lights,
              mesh_bytes + cube_bytes + 16u + 32u * 32u * 4u);

    ASSERT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
    ASSERT_EQ(lc_cubemap_destroy(ctx_, cubemap), LC_OK);
    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    EXPECT_EQ(s.cpu_bytes_cubemaps + s.gpu_bytes_cubemaps, 0u);
    EXPECT_EQ(s.cpu_bytes_meshes, mesh_bytes) << "the others stay";
    ASSERT_EQ(lc_mesh_destroy(ctx_, floor), LC_OK);
    ASSERT_EQ(lc_texture_destroy(ctx_, texture), LC_OK);
    ASSERT_EQ(lc_light_destroy(ctx_, light), LC_OK);
    ASSERT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
    EXPECT_EQ(
        s.cpu_bytes_meshes + s.cpu_bytes_textures + s.gpu_bytes_meshes + s.gpu_bytes_textures + s.gpu_bytes_lights, 0u);
}

// A zeroed lc_allocation_callbacks is malloc; half of one is refused.
TEST_P(HostMemory, AllocatorNeedsBothCallbacksOrNeither) {
    lc_context_desc desc{};
    desc.get_proc_address = lc_platform_get_proc_address;
    desc.loader_user = platform_;
    desc.log = LogCapture::callback;
    desc.log_user = &log_;
    CountingAllocator allocator;
    desc.allocator = allocator.callbacks();
    desc.allocator.free_fn = nullptr;
    lc_context* ctx = nullptr;
    expect_rejected(lc_context_create(&desc, &ctx), LC_ERROR_INVALID_ARGUMENT, {"allocator.alloc_fn", "both"});
    EXPECT_EQ(ctx, nullptr);
    desc.allocator = allocator.callbacks();
    desc.allocator.alloc_fn = nullptr;
    expect_rejected(lc_context_create(&desc, &ctx), LC_ERROR_INVALID_ARGUMENT, {"allocator.free_fn", "both"});
    EXPECT_EQ(allocator.requests, 0u);
}

LC_INSTANTIATE_GL_TEST(HostMemory);

}  // namespace
}  // namespace lc_test
