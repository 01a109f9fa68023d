// The generation stage: the module bakes the textured room into a cubemap,
// and the faces, the alpha convention and the reflections drawn from it are
// held to the Embree reference.
#include <cstdio>
#include <cstring>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "math/half.h"
#include "support/gl_entry_hook.h"
#include "support/module_room.h"
#include "support/read_pixels_counter.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

// Level 0 of a cubemap's faces, from the module's CPU copy (white-box: the
// public API has no readback, and the copy is what gets uploaded).
std::vector<std::vector<uint8_t>> faces_of(lc_context* ctx, lc_cubemap cubemap) {
    std::vector<std::vector<uint8_t>> faces;
    const lc::detail::Cubemap* c = ctx->cubemaps.get(cubemap.id);
    if (!c) return faces;
    for (const auto& face : c->faces) faces.emplace_back(face[0].begin(), face[0].end());
    return faces;
}

// Per-channel RGB error over all six faces, and the alpha values seen.
ImageError compare_faces(const std::vector<std::vector<uint8_t>>& actual,
                         const std::vector<std::vector<uint8_t>>& expected, int size) {
    RgbaImage a{uint32_t(size), uint32_t(size * 6), {}}, e = a;
    for (int f = 0; f < 6; ++f) {
        a.pixels.insert(a.pixels.end(), actual[size_t(f)].begin(), actual[size_t(f)].end());
        e.pixels.insert(e.pixels.end(), expected[size_t(f)].begin(), expected[size_t(f)].end());
    }
    return compare_rgb(a, e, std::vector<uint8_t>(size_t(size) * size * 6, 1), 24.0);
}

class Bake : public RoomTest {
protected:
    // A bake of the registered room's items from `position`, RGBA8, no mips.
    static lc_bake_desc room_bake(const ModuleRoom& room, glm::vec3 position, int size) {
        lc_bake_desc d{};
        std::copy_n(glm::value_ptr(position), 3, d.position);
        d.size = uint32_t(size);
        d.items = room.items.data();
        d.item_count = uint32_t(room.items.size());
        d.label = "room bake";
        return d;
    }

    lc_result bake(const ModuleRoom& room, glm::vec3 position, int size, lc_cubemap* out) {
        const lc_bake_desc d = room_bake(room, position, size);
        return lc_cubemap_bake(ctx_, &d, out);
    }
};

TEST_P(Bake, FacesMatchTheReferenceCubemap) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr int kSize = 128;
    lc_cubemap baked;
    ASSERT_EQ(bake(room, room_.capture, kSize, &baked), LC_OK) << log_.errors();
    const auto expected = lc_ref::render_cubemap(environment(), room_.capture, kSize, 1);
    const ImageError e = compare_faces(faces_of(ctx_, baked), expected, kSize);
    // Control: the same room baked from the wrong place (its centre).
    lc_cubemap elsewhere;
    ASSERT_EQ(bake(room, 0.5f * (room_.box_min + room_.box_max), kSize, &elsewhere), LC_OK);
    const ImageError control = compare_faces(faces_of(ctx_, elsewhere), expected, kSize);
    std::printf("[ measured ] baked faces vs reference: %s\n[ measured ] baked from the centre instead: %s\n",
                describe(e).c_str(), describe(control).c_str());
    // Both sample the wall textures bilinearly at each texel centre's
    // direction; what differs is rasterization at the walls' seams
    // (measured: mean 0.02, p99 1, max 56 on a few seam texels).
    EXPECT_LE(e.mean, 0.25);
    EXPECT_LE(e.p99, 4.0);
    EXPECT_GE(control.mean, 10 * e.mean);
    size_t not_opaque = 0;  // a closed room: opaque everywhere
    for (const auto& face : faces_of(ctx_, baked))
        for (size_t i = 3; i < face.size(); i += 4) not_opaque += face[i] != 255;
    EXPECT_EQ(not_opaque, 0u);
}

TEST_P(Bake, ReflectionsFromTheBakedProbeMeetTheReflectionThresholds) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    lc_cubemap baked;
    ASSERT_EQ(bake(room, room_.capture, kCubemapSize, &baked), LC_OK) << log_.errors();
    use_cubemap(baked);
    const lc_material mirror = [] {
        lc_material m{};
        m.reflectivity = 1.0f;
        return m;
    }();
    const lc_ref::SecondaryRay reflection{lc_ref::SecondaryRay::Kind::kReflection};
    expect_local_beats_infinite("baked/floor", floor_mirror(room_), mirror, reflection,
                                {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}});
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    expect_local_beats_infinite("baked/sphere", sphere(centre, 0.55f), mirror, reflection,
                                {{-1.5f, 1.5f, 1.6f}, centre, 45.0f});
}

// The seed's convention: opaque geometry 1, semi-transparent its opacity,
// openings and background 0.
TEST_P(Bake, AlphaIsTheScenesTransparency) {
    ModuleRoom room;
    register_room(ctx_, room_, &room, /*skip_wall=*/0);  // no +X wall: an opening
    // A pane of 30% transparency in front of the -Z wall.
    lc_ref::Mesh pane;
    const float z = room_.box_min.z + 0.3f;
    pane.positions = {{-1.0f, 0.5f, z}, {1.5f, 0.5f, z}, {1.5f, 2.0f, z}, {-1.0f, 2.0f, z}};
    pane.normals.assign(4, glm::vec3(0, 0, 1));
    pane.indices = {0, 1, 2, 0, 2, 3};
    lc_mesh pane_mesh;
    ASSERT_EQ(create_module_mesh(ctx_, pane, &pane_mesh), LC_OK);
    lc_bake_item item{};
    item.mesh = pane_mesh;
    item.material.base_color[1] = 1.0f;
    item.material.transparency = 0.3f;
    room.items.push_back(item);
    constexpr int kSize = 32;
    lc_cubemap baked;
    ASSERT_EQ(bake(room, room_.capture, kSize, &baked), LC_OK) << log_.errors();
    const auto faces = faces_of(ctx_, baked);
    auto alpha_at = [&](int face, int x, int y) { return int(faces[size_t(face)][size_t(y * kSize + x) * 4 + 3]); };
    EXPECT_EQ(alpha_at(LC_FACE_POSITIVE_X, kSize / 2, kSize / 2), 0) << "the opening";
    EXPECT_EQ(alpha_at(LC_FACE_POSITIVE_Y, kSize / 2, kSize / 2), 255) << "the opaque ceiling";
    EXPECT_NEAR(alpha_at(LC_FACE_NEGATIVE_Z, kSize / 2, kSize / 2), 179, 1) << "the pane: 1 - 0.3";
}

TEST_P(Bake, HostCallbackDrawsTheSameAsRegisteredItems) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr int kSize = 48;
    lc_cubemap by_module;
    ASSERT_EQ(bake(room, room_.capture, kSize, &by_module), LC_OK) << log_.errors();

    struct Host {
        lc_context* ctx;
        const ModuleRoom* room;
        int faces = 0;
        lc_result result = LC_OK;
    } host{ctx_, &room};
    lc_bake_desc d{};
    std::copy_n(glm::value_ptr(room_.capture), 3, d.position);
    d.size = kSize;
    d.draw_user = &host;
    d.draw_face = [](lc_cube_face, const float view[16], const float projection[16], void* user) {
        Host* h = static_cast<Host*>(user);
        ++h->faces;
        const glm::mat4 vp = glm::make_mat4(projection) * glm::make_mat4(view);
        for (const lc_bake_item& item : h->room->items) {
            lc_draw_desc draw{};
            draw.mesh = item.mesh;
            draw.material = item.material;
            std::copy_n(glm::value_ptr(vp), 16, draw.view_projection);
            if (lc_result r = lc_draw(h->ctx, &draw)) h->result = r;
        }
    };
    lc_cubemap by_host;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &by_host), LC_OK) << log_.errors();
    EXPECT_EQ(host.faces, 6);
    EXPECT_EQ(host.result, LC_OK) << log_.errors();
    EXPECT_EQ(faces_of(ctx_, by_host), faces_of(ctx_, by_module));
}

TEST_P(Bake, ProgressAndContextLoss) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    std::vector<std::pair<std::string, uint32_t>> calls;
    lc_bake_desc d = room_bake(room, room_.capture, 32);
    d.mips = LC_MIPS_GENERATE;
    d.progress_user = &calls;
    d.progress = [](const char* stage, uint32_t done, uint32_t total, void* user) {
        static_cast<std::vector<std::pair<std::string, uint32_t>>*>(user)->emplace_back(stage, done * 100 / total);
    };
    lc_cubemap baked;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &baked), LC_OK) << log_.errors();
    ASSERT_GE(calls.size(), 7u);
    EXPECT_EQ(calls[0].first, "bake faces");
    EXPECT_EQ(calls[5].second, 100u) << "six faces";
    EXPECT_EQ(calls.back().second, 100u);

    const auto before = faces_of(ctx_, baked);
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    uint32_t texture = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, baked, &texture), LC_OK);
    EXPECT_NE(texture, 0u) << "re-uploaded from the CPU copy, not re-baked";
    EXPECT_EQ(faces_of(ctx_, baked), before);
}

// A half-float bake holds the same scene: within 8-bit rounding of the RGBA8 bake.
TEST_P(Bake, HalfFloatBakeMatchesTheRgba8Bake) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr int kSize = 32;
    lc_cubemap rgba8, half;
    ASSERT_EQ(bake(room, room_.capture, kSize, &rgba8), LC_OK) << log_.errors();
    lc_bake_desc d = room_bake(room, room_.capture, kSize);
    d.format = LC_FORMAT_RGBA16F;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &half), LC_OK) << log_.errors();
    const auto bytes = faces_of(ctx_, rgba8), halves = faces_of(ctx_, half);
    ASSERT_EQ(halves.size(), 6u);
    ASSERT_EQ(halves[0].size(), bytes[0].size() * 2) << "8 bytes a texel";
    double worst = 0;
    for (int f = 0; f < 6; ++f) {
        for (size_t i = 0; i < bytes[size_t(f)].size(); ++i) {
            uint16_t h;
            std::memcpy(&h, &halves[size_t(f)][2 * i], 2);
            worst = std::max(worst, std::abs(double(lc::detail::half_to_float(h)) * 255.0 - bytes[size_t(f)][i]));
        }
    }
    EXPECT_LE(worst, 1.0);
}

// LC_BAKE_ON_GPU ----------------------------------------------------------

// The largest and the mean difference of two cubemaps' CPU copies, level by
// level (RGBA8 bytes).
struct LevelDifference {
    int largest = 0;
    double mean = 0.0;
};
std::vector<LevelDifference> level_differences(const lc::detail::Cubemap& a, const lc::detail::Cubemap& b) {
    std::vector<LevelDifference> out;
    for (uint32_t level = 0; level < std::min(a.mip_levels, b.mip_levels); ++level) {
        LevelDifference d;
        size_t count = 0;
        for (int f = 0; f < 6; ++f) {
            const lc::detail::HostBuffer &x = a.faces[f][level], &y = b.faces[f][level];
            for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
                const int e = std::abs(int(x[i]) - int(y[i]));
                d.largest = std::max(d.largest, e);
                d.mean += e;
                ++count;
            }
        }
        d.mean /= double(std::max<size_t>(count, 1));
        out.push_back(d);
    }
    return out;
}

// The faces rendered into the texture are the faces the CPU path reads back,
// and glGenerateMipmap's chain is the CPU's box chain within rounding.
TEST_P(Bake, OnTheGpuTheFacesAreTheCpuPathsAndTheBoxChainWithinRounding) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    lc_bake_desc d = room_bake(room, room_.capture, 64);
    d.mips = LC_MIPS_GENERATE;
    lc_cubemap cpu, gpu;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &cpu), LC_OK) << log_.errors();
    d.flags = LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &gpu), LC_OK) << log_.errors();
    const lc::detail::Cubemap& a = *ctx_->cubemaps.get(cpu.id);
    const lc::detail::Cubemap& b = *ctx_->cubemaps.get(gpu.id);
    ASSERT_EQ(b.mip_levels, a.mip_levels);
    ASSERT_EQ(b.mip_levels, 7u);
    const std::vector<LevelDifference> diff = level_differences(a, b);
    for (size_t level = 0; level < diff.size(); ++level) {
        std::printf("[ measured ] level %zu: GPU bake vs CPU bake, largest %d, mean %.3f (0-255)\n", level,
                    diff[level].largest, diff[level].mean);
        // Both make each level from the one before, rounded to 8 bits, by a
        // 2x2 box: their rounding may differ by 1/2 a level (measured: largest
        // 1, 2, 2, 2, 2, 3 and mean 0.06-1.4 from level 1 to 6).
        if (level == 0) {
            EXPECT_EQ(diff[level].largest, 0) << "the same draws into the same format";
        } else {
            EXPECT_LE(diff[level].largest, 1 + int(level) / 2) << "level " << level;
            EXPECT_LE(diff[level].mean, 0.3 * double(level)) << "level " << level;
        }
    }
    // Control: the same comparison tells chains apart (the CPU chain against
    // the GPU chain one level down, the nearest thing to a wrong filter).
    const lc::detail::HostBuffer& level1 = a.faces[0][1];
    const lc::detail::HostBuffer& level0 = b.faces[0][0];
    int control = 0;
    for (uint32_t y = 0; y < 32; ++y)
        for (uint32_t x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c)
                control = std::max(
                    control, std::abs(int(level1[(y * 32 + x) * 4 + c]) - int(level0[((2 * y) * 64 + 2 * x) * 4 + c])));
    EXPECT_GT(control, 8) << "a texel of level 0 is not its 2x2 box";
}

// No read-back, no CPU copy: the cubemap is its texture; it draws what the
// CPU-path bake draws, its saves are refused, and after a context loss it
// is lost until baked again. With LC_BAKE_KEEP_CPU_COPY, one read-back a
// face and level, and it survives the loss.
TEST_P(Bake, OnTheGpuNothingIsReadBackUnlessTheHostAsks) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    lc_bake_desc d = room_bake(room, room_.capture, kCubemapSize);
    d.mips = LC_MIPS_GENERATE;
    lc_cubemap cpu, gpu, kept;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &cpu), LC_OK) << log_.errors();
    lc_result baked, baked_kept;
    int reads_without_copy, reads_with_copy;
    {
        const ReadPixelsCounter reads(ctx_);
        d.flags = LC_BAKE_ON_GPU;
        baked = lc_cubemap_bake(ctx_, &d, &gpu);
        reads_without_copy = reads.calls();
        d.flags = LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY;
        baked_kept = lc_cubemap_bake(ctx_, &d, &kept);
        reads_with_copy = reads.calls() - reads_without_copy;
    }
    ASSERT_EQ(baked, LC_OK) << log_.errors();
    ASSERT_EQ(baked_kept, LC_OK) << log_.errors();
    EXPECT_EQ(reads_without_copy, 0);
    const uint32_t levels = ctx_->cubemaps.get(kept.id)->mip_levels;
    EXPECT_EQ(reads_with_copy, int(6 * levels)) << "one read-back a face and level";
    EXPECT_TRUE(ctx_->cubemaps.get(gpu.id)->faces[0].empty()) << "no CPU copy";

    const lc_material mirror = [] {
        lc_material m{};
        m.reflectivity = 1.0f;
        return m;
    }();
    const Camera camera{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};
    const lc_ref::Mesh floor = floor_mirror(room_);
    use_cubemap(cpu);
    const RgbaImage from_cpu = draw(floor, mirror, true, camera);
    use_cubemap(gpu);
    const RgbaImage from_gpu = draw(floor, mirror, true, camera);
    const ImageError e = compare_rgb(from_gpu, from_cpu, std::vector<uint8_t>(size_t(size_) * size_, 1), 2.0);
    std::printf("[ measured ] floor mirror, GPU-baked probe vs CPU-baked: %s\n", describe(e).c_str());
    // Level 0 is the same; where the mirror's footprint reaches level 1 or
    // 2 the chains' rounding shows (measured: mean 0.07, max 2).
    EXPECT_LE(e.mean, 0.2);
    EXPECT_LE(e.max, 3.0);

    const std::string path = (std::string(LC_TEST_OUTPUT_DIR) + "/" + current_test_file_name() + ".ktx");
    lc_ktx_save_desc save{};
    save.path = path.c_str();
    log_.clear();
    EXPECT_EQ(lc_cubemap_save_ktx(ctx_, gpu, &save), LC_ERROR_UNSUPPORTED);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
    EXPECT_EQ(lc_cubemap_save_ktx(ctx_, kept, &save), LC_OK) << log_.errors();

    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    uint32_t texture = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, kept, &texture), LC_OK);
    EXPECT_NE(texture, 0u) << "re-uploaded from the copy it was asked to keep";
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, gpu, &texture), LC_OK);
    EXPECT_EQ(texture, 0u) << "nothing to re-upload: baked again, or re-supplied";
}

// A re-bake a face a step: until its last step every draw reads the old
// cubemap, texel for texel, and from then on exactly what a bake from the
// new place makes; the texture being filled is neither in between (the
// double buffer is what keeps it out of sight). No step reads back.
TEST_P(Bake, AnUpdateSpreadOverStepsIsNeverSeenHalfDone) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr uint32_t kSize = 32;
    const glm::vec3 moved = room_.capture + glm::vec3(0.8f, -0.3f, 0.5f);
    lc_bake_desc d = room_bake(room, room_.capture, kSize);
    d.mips = LC_MIPS_GENERATE;
    d.flags = LC_BAKE_ON_GPU;
    lc_cubemap probe, fresh;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &probe), LC_OK) << log_.errors();
    lc_bake_desc next = room_bake(room, moved, kSize);
    next.mips = LC_MIPS_GENERATE;
    next.flags = LC_BAKE_ON_GPU;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &next, &fresh), LC_OK) << log_.errors();
    const lc::detail::GlApi& gl = ctx_->gl;
    const uint32_t levels = ctx_->cubemaps.get(probe.id)->mip_levels;
    auto contents = [&](lc_cubemap c) {
        uint32_t texture = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, c, &texture), LC_OK);
        return read_texture(gl, texture, kSize, levels);
    };
    const std::vector<uint8_t> before = contents(probe), after = contents(fresh);
    ASSERT_NE(before, after) << "the move must show";

    ASSERT_EQ(lc_cubemap_update_begin(ctx_, probe, &next), LC_OK) << log_.errors();
    const lc_update_budget one_face{1, 0};
    int complete = 0, steps = 0, reads = 0;
    while (!complete && steps < 10) {
        lc_result r;
        {
            const ReadPixelsCounter counter(ctx_);
            r = lc_cubemap_update_step(ctx_, probe, &one_face, &complete);
            reads += counter.calls();
        }
        ASSERT_EQ(r, LC_OK) << log_.errors();
        ++steps;
        if (!complete) {
            EXPECT_EQ(contents(probe), before) << "step " << steps << ": a draw would see the update half done";
            const std::vector<uint8_t> filling = read_texture(gl, ctx_->cubemaps.get(probe.id)->update.back, kSize, 1);
            const std::vector<uint8_t> before0(before.begin(), before.begin() + filling.size()),
                after0(after.begin(), after.begin() + filling.size());
            EXPECT_NE(filling, before0) << "step " << steps << ": the control, the texture being filled";
            EXPECT_NE(filling, after0) << "step " << steps;
        }
    }
    EXPECT_EQ(steps, 6) << "one face a step";
    EXPECT_EQ(reads, 0) << "no read-back in a step";
    EXPECT_EQ(contents(probe), after) << "complete: what a bake from the new place makes";

    // Two faces a step: three steps; the second update reuses the textures.
    ASSERT_EQ(lc_cubemap_update_begin(ctx_, probe, &d), LC_OK) << log_.errors();
    const lc_update_budget two_faces{2, 0};
    for (steps = 0, complete = 0; !complete && steps < 10; ++steps)
        ASSERT_EQ(lc_cubemap_update_step(ctx_, probe, &two_faces, &complete), LC_OK) << log_.errors();
    EXPECT_EQ(steps, 3);
    EXPECT_EQ(contents(probe), before) << "back where it was baked first";

    // After a context loss it has no texture (no CPU copy): an update bakes it again.
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    uint32_t texture = 1;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, probe, &texture), LC_OK);
    EXPECT_EQ(texture, 0u);
    ASSERT_EQ(lc_cubemap_update_begin(ctx_, probe, &next), LC_OK) << log_.errors();
    const lc_update_budget all_faces{6, 0};
    ASSERT_EQ(lc_cubemap_update_step(ctx_, probe, &all_faces, &complete), LC_OK) << log_.errors();
    EXPECT_EQ(complete, 1) << "six faces in one step";
    EXPECT_EQ(contents(probe), after);
}

// Refuses the next `refusals` framebuffer completeness checks made through
// a module context's GL table, as a core ES 3.0 driver without
// EXT_color_buffer_half_float refuses a half-float colour attachment.
class FramebufferRefuser {
public:
    FramebufferRefuser(lc_context* ctx, int refusals) : hook_(ctx, refusing, refusals) {}

private:
    using Hook = GlEntryHook<&lc::detail::GlApi::CheckFramebufferStatus>;  // its counter: refusals left
    static GLenum GL_APIENTRY refusing(GLenum target) {
        const GLenum status = Hook::real()(target);
        if (Hook::counter() <= 0) return status;
        --Hook::counter();
        return GL_FRAMEBUFFER_UNSUPPORTED;
    }

    Hook hook_;
};

// Where the driver cannot render RGBA16F, a GPU bake asked for it is RGBA8,
// said in one warning, and texel for texel the RGBA8 bake; the control, the
// same bake where it can, stays RGBA16F. Where even RGBA8 is refused, the
// bake fails with one line and registers nothing.
TEST_P(Bake, OnTheGpuHalfFloatFallsBackToRgba8WhereItCannotBeRendered) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr uint32_t kSize = 32;
    lc_bake_desc d = room_bake(room, room_.capture, kSize);
    d.mips = LC_MIPS_GENERATE;
    d.flags = LC_BAKE_ON_GPU;
    lc_cubemap rgba8, half, fallen_back;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &rgba8), LC_OK) << log_.errors();
    d.format = LC_FORMAT_RGBA16F;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &half), LC_OK) << log_.errors();
    EXPECT_EQ(ctx_->cubemaps.get(half.id)->format, LC_FORMAT_RGBA16F) << "the control: renderable here";
    EXPECT_EQ(log_.count(LC_LOG_WARNING), 0);
    {
        const FramebufferRefuser no_half_float(ctx_, 1);
        ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &fallen_back), LC_OK) << log_.errors();
    }
    ASSERT_EQ(log_.count(LC_LOG_WARNING), 1);
    EXPECT_NE(log_.lines.back().second.find("baked as RGBA8"), std::string::npos) << log_.lines.back().second;
    const lc::detail::Cubemap& c = *ctx_->cubemaps.get(fallen_back.id);
    EXPECT_EQ(c.format, LC_FORMAT_RGBA8);
    const uint32_t levels = c.mip_levels;
    EXPECT_EQ(read_texture(ctx_->gl, c.texture, kSize, levels),
              read_texture(ctx_->gl, ctx_->cubemaps.get(rgba8.id)->texture, kSize, levels));
    // An update of it gives the format it has.
    EXPECT_EQ(lc_cubemap_update_begin(ctx_, fallen_back, &d), LC_ERROR_INVALID_ARGUMENT);
    d.format = LC_FORMAT_RGBA8;
    EXPECT_EQ(lc_cubemap_update_begin(ctx_, fallen_back, &d), LC_OK) << log_.errors();
    log_.clear();

    d.format = LC_FORMAT_RGBA16F;
    lc_cubemap none{9};
    {
        const FramebufferRefuser nothing_renders(ctx_, 2);
        const lc_result r = lc_cubemap_bake(ctx_, &d, &none);
        EXPECT_EQ(log_.count(LC_LOG_WARNING), 1) << "the fallback said, then its failure";
        expect_rejected(r, LC_ERROR_UNSUPPORTED, "cannot render to an RGBA8");
    }
    EXPECT_EQ(none.id, 0u);
}

// Misuse: its error and one line each; the cubemap draws as before.
TEST_P(Bake, UpdateMisuseIsRefusedWithOneLineEach) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    lc_bake_desc d = room_bake(room, room_.capture, 16);
    lc_cubemap on_cpu, on_gpu;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &on_cpu), LC_OK) << log_.errors();
    d.flags = LC_BAKE_ON_GPU;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &on_gpu), LC_OK) << log_.errors();
    const lc_update_budget budget{1, 0};
    int complete = 0;
    lc_bake_desc bigger = d;
    bigger.size = 32;
    struct Case {  // each LC_ERROR_INVALID_ARGUMENT
        const char* what;
        lc_result result;
        const char* says;
    };
    const Case cases[] = {
        {"a step before any begin", lc_cubemap_update_step(ctx_, on_gpu, &budget, &complete), "no update in progress"},
        {"a CPU-path bake", lc_cubemap_update_begin(ctx_, on_cpu, &d), "LC_BAKE_ON_GPU"},
        {"another size", lc_cubemap_update_begin(ctx_, on_gpu, &bigger), "the cubemap is 16^2"},
        {"no desc", lc_cubemap_update_begin(ctx_, on_gpu, nullptr), "desc is NULL"},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(c.result, LC_ERROR_INVALID_ARGUMENT) << c.what;
        EXPECT_NE(log_.errors().find(c.says), std::string::npos) << c.what << ": " << log_.errors();
    }
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 4) << "one line each:\n" << log_.errors();
    log_.clear();
    ASSERT_EQ(lc_cubemap_update_begin(ctx_, on_gpu, &d), LC_OK) << log_.errors();
    EXPECT_EQ(lc_cubemap_update_step(ctx_, on_gpu, nullptr, &complete), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
}

// LC_MIPS_FILTERED on the GPU: the lobe's shader against the CPU filter,
// level by level, within the GPU filter's own tolerances (gpu_mips_test.cpp:
// the GPU rounds each level to 8 bits, the CPU once), and an update of a
// filtered probe a budget of texels a step, a face of a level at a time,
// never seen half done.
TEST_P(Bake, OnTheGpuTheFilteredChainIsTheCpuFiltersAndUpdatesATexelBudgetAtATime) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    constexpr uint32_t kSize = 32;
    lc_bake_desc d = room_bake(room, room_.capture, kSize);
    d.mips = LC_MIPS_FILTERED;
    lc_cubemap cpu, gpu;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &cpu), LC_OK) << log_.errors();
    d.flags = LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &gpu), LC_OK) << log_.errors();
    const std::vector<LevelDifference> diff =
        level_differences(*ctx_->cubemaps.get(cpu.id), *ctx_->cubemaps.get(gpu.id));
    ASSERT_EQ(diff.size(), 6u);
    for (size_t level = 0; level < diff.size(); ++level) {
        std::printf("[ measured ] filtered level %zu: GPU bake vs CPU bake, largest %d, mean %.3f (0-255)\n", level,
                    diff[level].largest, diff[level].mean);
        EXPECT_LE(diff[level].largest, level ? 2 : 0) << "level " << level;
        EXPECT_LE(diff[level].mean, 0.6) << "level " << level;
    }

    d.flags = LC_BAKE_ON_GPU;
    lc_cubemap probe, fresh;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &probe), LC_OK) << log_.errors();
    lc_bake_desc next = room_bake(room, room_.capture + glm::vec3(-0.6f, 0.4f, 0.3f), kSize);
    next.mips = LC_MIPS_FILTERED;
    next.flags = LC_BAKE_ON_GPU;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &next, &fresh), LC_OK) << log_.errors();
    auto contents = [&](lc_cubemap c) {
        uint32_t texture = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, c, &texture), LC_OK);
        return read_texture(ctx_->gl, texture, kSize, 6);
    };
    const std::vector<uint8_t> before = contents(probe), after = contents(fresh);
    ASSERT_NE(before, after);
    ASSERT_EQ(lc_cubemap_update_begin(ctx_, probe, &next), LC_OK) << log_.errors();
    // 16^2 texels a step, one face of level 1: the faces and level 1's
    // first face, its five others a step each, four faces of level 2 (8^2
    // each), then its last two and levels 3-5 (96 + 24 + 6 texels): 8 steps.
    const lc_update_budget budget{6, 16 * 16};
    int complete = 0, steps = 0;
    while (!complete && steps < 12) {
        ASSERT_EQ(lc_cubemap_update_step(ctx_, probe, &budget, &complete), LC_OK) << log_.errors();
        ++steps;
        if (!complete) EXPECT_EQ(contents(probe), before) << "step " << steps;
    }
    EXPECT_EQ(steps, 8);
    EXPECT_EQ(contents(probe), after) << "what a filtered bake from the new place makes";
}

TEST_P(Bake, BadDescriptionsAreRejected) {
    lc_bake_desc d{};
    lc_cubemap out{5};
    EXPECT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(log_.errors().find("nothing to draw"), std::string::npos) << log_.errors();
    EXPECT_EQ(out.id, 0u);
    log_.clear();
    lc_bake_item item{};
    item.mesh = lc_mesh{12345};
    d.items = &item;
    d.item_count = 1;
    EXPECT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_HANDLE);
    log_.clear();
    d.format = LC_FORMAT_ASTC_4x4;
    EXPECT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(log_.errors().find("RGBA8 or RGBA16F"), std::string::npos) << log_.errors();
    d.format = LC_FORMAT_RGBA8;
    d.draw_face = [](lc_cube_face, const float*, const float*, void*) {};
    d.items = nullptr;
    d.item_count = 0;
    for (uint32_t flags : {uint32_t(LC_BAKE_KEEP_CPU_COPY), 1u << 7}) {
        log_.clear();
        d.flags = flags;
        EXPECT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT) << flags;
        EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
        EXPECT_NE(log_.errors().find("flags"), std::string::npos) << log_.errors();
    }
}

// The planes and the background are checked after their defaults: NaN, or a
// near plane beyond the default far one, would make a face's projection meaningless.
TEST_P(Bake, PlanesAndBackgroundAreChecked) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    lc_bake_desc d = room_bake(room, room_.capture, 8);
    lc_cubemap out{5};
    const float nan = std::numeric_limits<float>::quiet_NaN();
    d.near_plane = nan;
    expect_rejected(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT, {"lc_cubemap_bake(room bake)", "near"});
    d.near_plane = 2000.0f;  // beyond the default far plane, 1000
    expect_rejected(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT, "near_plane and far_plane");
    d.near_plane = 0.0f;
    d.far_plane = std::numeric_limits<float>::infinity();
    expect_rejected(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT, "near_plane and far_plane");
    d.far_plane = 0.0f;
    d.background[1] = nan;
    expect_rejected(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT, "background holds NaN");
    EXPECT_EQ(out.id, 0u);
    d.background[1] = 0.0f;
    d.near_plane = 5.0f;  // with the default far plane
    EXPECT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_OK) << log_.errors();
}

// A bad item is the host's input like any other: one error line that names
// it, and nothing drawn (every item is checked before the first face).
TEST_P(Bake, EveryItemIsValidatedBeforeAnythingIsDrawn) {
    ModuleRoom room;
    register_room(ctx_, room_, &room);
    ASSERT_EQ(room.items.size(), 6u);
    int faces_drawn = 0;
    lc_bake_desc d = room_bake(room, room_.capture, 16);
    d.draw_user = &faces_drawn;
    d.draw_face = [](lc_cube_face, const float*, const float*, void* user) { ++*static_cast<int*>(user); };
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    lc_cubemap out{5};
    auto expect_item_rejected = [&](lc_result expected, std::initializer_list<std::string> words) {
        d.items = room.items.data();
        expect_rejected(lc_cubemap_bake(ctx_, &d, &out), expected, words);
        EXPECT_EQ(out.id, 0u);
        EXPECT_EQ(faces_drawn, 0) << "nothing is drawn before every item is checked";
    };

    room.items[3].material.base_color[1] = nan;
    expect_item_rejected(LC_ERROR_INVALID_ARGUMENT, {"lc_cubemap_bake(room bake)", "item 3", "base_color"});
    room.items[3].material.base_color[1] = 1.0f;
    room.items[5].model[10] = inf;  // the last item: the five before it would be drawn first
    expect_item_rejected(LC_ERROR_INVALID_ARGUMENT, {"item 5", "model"});
    room.items[5].model[10] = 0.0f;
    room.items[4].material.transparency = 1.5f;
    expect_item_rejected(LC_ERROR_INVALID_ARGUMENT, {"item 4", "transparency"});
    room.items[4].material.transparency = 0.0f;
    const lc_texture texture = room.items[2].material.base_texture;
    ASSERT_EQ(lc_texture_destroy(ctx_, texture), LC_OK);
    expect_item_rejected(LC_ERROR_INVALID_HANDLE, {"item 2", "base_texture"});
    room.items[2].material.base_texture = lc_texture{0};
    // A lit item's light, ambient and shadows (lc_draw's checks).
    lc_light_desc light_desc{};
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors();
    room.items[1].light = lc_light{light.id + 7};
    expect_item_rejected(LC_ERROR_INVALID_HANDLE, {"item 1", "light"});
    room.items[1].light = light;
    room.items[1].ambient[2] = -0.5f;
    expect_item_rejected(LC_ERROR_INVALID_ARGUMENT, {"item 1", "ambient"});
    room.items[1].ambient[2] = 0.25f;
    room.items[1].shadows = 1u << 7;
    expect_item_rejected(LC_ERROR_INVALID_ARGUMENT, {"item 1", "shadows"});
    room.items[1].shadows = LC_SHADOWS_NO_CUBEMAP;

    // The corrected items bake (item 1 lit), and every face is drawn.
    d.items = room.items.data();
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &out), LC_OK) << log_.errors();
    EXPECT_EQ(faces_drawn, 6);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

LC_INSTANTIATE_GL_TEST(Bake);

}  // namespace
}  // namespace lc_test
