// No first-draw hitch: lc_prepare builds the programs a list of draws needs,
// so those draws compile nothing, and the program-binary cache carries the
// built programs to a later context, which then compiles nothing either.
// Counts come from lc_context_get_stats; the draws are checked against the
// mirror sphere's CPU lookup, with the unreflected ray as the control.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "localcube/localcube.h"
#include "shaders/program_blob.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

// draw_test.cpp's thresholds for this scene (0-255 units): the draws here
// are the same draw, built another way.
constexpr double kMaxMean = 1.0, kMaxP99 = 3.0, kPixelThreshold = 4.0, kMaxFractionOver = 0.002;

// A loader without glProgramBinary: a driver that lists no binary format.
lc_gl_proc loader_without_binaries(void* user, const char* name) {
    if (std::strcmp(name, "glProgramBinary") == 0 || std::strcmp(name, "glGetProgramBinary") == 0) return nullptr;
    return lc_platform_get_proc_address(user, name);
}

class ProgramsAhead : public GlTest {
protected:
    // The mirror sphere and, beside its draw, draws of other variants: a box
    // probe, rough; refraction; lit by a light with cubemap shadows and a
    // shadow map that has not been rendered yet.
    void make_scene() {
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_), LC_OK) << log_.errors();
        lc_probe_desc box{};
        box.cubemap = scene_.cubemap;
        box.proxy = LC_PROXY_BOX;
        for (int i = 0; i < 3; ++i) {
            box.box_min[i] = -4.0f;
            box.box_max[i] = 4.0f;
        }
        ASSERT_EQ(lc_probe_create(ctx_, &box, &box_probe_), LC_OK) << log_.errors();
        lc_light_desc light{};
        light.position[0] = light.position[1] = light.position[2] = 10.0f;
        light.shadow_probe = box_probe_;
        light.shadow_map_size = 64;
        ASSERT_EQ(lc_light_create(ctx_, &light, &light_), LC_OK) << log_.errors();
        draws_ = {scene_.draw};
        lc_draw_desc rough = scene_.draw;
        rough.material.environment = box_probe_;
        rough.material.roughness = 0.3f;
        draws_.push_back(rough);
        lc_draw_desc refraction = rough;
        refraction.material.ior = 1.33f;
        draws_.push_back(refraction);
        lc_draw_desc lit = rough;
        lit.light = light_;
        draws_.push_back(lit);
    }

    // Each draw as a frame draws it: the light's shadow map first.
    void draw_all() {
        lc_shadow_caster caster{};
        caster.mesh = scene_.mesh;
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light_, &caster, 1), LC_OK) << log_.errors();
        for (const lc_draw_desc& d : draws_) ASSERT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    }

    // The mirror sphere alone, into a cleared target.
    RgbaImage draw_sphere() {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK) << log_.errors();
        return RgbaImage{kSize, kSize, read_rgba8()};
    }

    // `actual` is the mirror sphere's reflection, not its unreflected ray.
    void expect_right(const RgbaImage& actual) {
        std::vector<uint8_t> mask, control_mask;
        const RgbaImage expected = expected_mirror_sphere(scene_, kSize, true, &mask);
        const RgbaImage unreflected = expected_mirror_sphere(scene_, kSize, false, &control_mask);
        const ImageError error = compare_rgb(actual, expected, mask, kPixelThreshold);
        const ImageError control = compare_rgb(actual, unreflected, mask, kPixelThreshold);
        ASSERT_GT(error.pixels, kSize * kSize / 4);
        EXPECT_TRUE(error.mean <= kMaxMean && error.p99 <= kMaxP99 && error.fraction_over <= kMaxFractionOver)
            << describe(error) << "; images in " << write_failure_images(current_test_file_name(), actual, expected);
        EXPECT_GT(control.mean, 10 * kMaxMean) << "control: " << describe(control);
    }

    lc_context_stats stats() {
        lc_context_stats s{};
        EXPECT_EQ(lc_context_get_stats(ctx_, &s), LC_OK);
        return s;
    }

    // The blob of every program built so far (the driver must list a format).
    std::vector<uint8_t> save() {
        size_t size = 0;
        EXPECT_EQ(lc_program_cache_save(ctx_, nullptr, 0, &size), LC_OK) << log_.errors();
        std::vector<uint8_t> blob(size);
        EXPECT_EQ(lc_program_cache_save(ctx_, blob.data(), blob.size(), &size), LC_OK) << log_.errors();
        EXPECT_EQ(size, blob.size());
        return blob;
    }

    // A fresh GL context and a module context on it, with the scene again, as
    // the next run of the host would have.
    void start_over(lc_get_proc_address_fn loader = nullptr) {
        lc_context_destroy(ctx_);
        ctx_ = nullptr;
        ASSERT_TRUE(replace_platform());
        ASSERT_TRUE(make_context(0, loader));
        make_scene();
        log_.clear();
    }

    // Starts a context, builds the scene's programs and saves them; skips
    // where the driver lists no binary format (Mesa with its shader cache off).
    std::vector<uint8_t> saved_blob() {
        EXPECT_TRUE(make_context());
        make_scene();
        if (!driver_lists_binary_formats()) return {};
        EXPECT_EQ(lc_prepare(ctx_, draws_.data(), uint32_t(draws_.size())), LC_OK) << log_.errors();
        return save();
    }

    MirrorSphere scene_;
    lc_probe box_probe_{0};
    lc_light light_{0};
    std::vector<lc_draw_desc> draws_;
};

TEST_P(ProgramsAhead, AfterPrepareTheDrawsCompileNothing) {
    ASSERT_TRUE(make_context());
    make_scene();
    // Control: without lc_prepare the same draws compile, so the count can tell.
    draw_all();
    const lc_context_stats unprepared = stats();
    EXPECT_GE(unprepared.programs_linked, draws_.size()) << "each draw is a variant of its own";
    EXPECT_GT(unprepared.shaders_compiled, 0u);

    start_over();
    // Its warm-up draws go to a target of its own: the host's framebuffer keeps every pixel.
    lc_platform_clear(platform_, 0.25f, 0.5f, 0.75f, 1.0f);
    const std::vector<uint8_t> before = read_rgba8();
    ASSERT_EQ(lc_prepare(ctx_, draws_.data(), uint32_t(draws_.size())), LC_OK) << log_.errors();
    EXPECT_EQ(read_rgba8(), before) << "lc_prepare drew into the host's framebuffer";
    const lc_context_stats prepared = stats();
    EXPECT_EQ(prepared.programs_linked, unprepared.programs_linked) << "the same programs, the depth pass among them";
    EXPECT_EQ(prepared.programs, prepared.programs_linked);
    ASSERT_EQ(lc_prepare(ctx_, draws_.data(), uint32_t(draws_.size())), LC_OK) << log_.errors();
    EXPECT_EQ(stats().programs_linked, prepared.programs_linked) << "a second lc_prepare builds nothing";

    draw_all();
    const lc_context_stats drawn = stats();
    EXPECT_EQ(drawn.programs_linked, prepared.programs_linked);
    EXPECT_EQ(drawn.shaders_compiled, prepared.shaders_compiled);
    expect_right(draw_sphere());
    EXPECT_EQ(lc_prepare(ctx_, nullptr, 0), LC_OK) << "nothing to prepare";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(ProgramsAhead, ABadDescIsOneLineNamingItsIndexAndNothingIsBuilt) {
    ASSERT_TRUE(make_context());
    make_scene();
    log_.clear();
    std::vector<lc_draw_desc> bad = draws_;
    bad[2].model[0] = std::numeric_limits<float>::quiet_NaN();
    expect_rejected(lc_prepare(ctx_, bad.data(), uint32_t(bad.size())), LC_ERROR_INVALID_ARGUMENT,
                    {"lc_prepare: draws[2]: ", "model matrix"});
    bad = draws_;
    bad[3].light = lc_light{light_.id ^ 0x10000u};
    expect_rejected(lc_prepare(ctx_, bad.data(), uint32_t(bad.size())), LC_ERROR_INVALID_HANDLE, {"draws[3]", "light"});
    expect_rejected(lc_prepare(ctx_, nullptr, 2), LC_ERROR_INVALID_ARGUMENT, {"lc_prepare", "draws is NULL"});
    EXPECT_EQ(lc_prepare(nullptr, draws_.data(), 1), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(stats().programs_linked, 0u) << "draws[0] and [1] were good, yet nothing was built";
    // Nothing registered was lost: the scene still draws.
    expect_right(draw_sphere());
}

TEST_P(ProgramsAhead, ABinaryCacheRoundTripDrawsTheSamePixelsWithoutCompiling) {
    const std::vector<uint8_t> blob = saved_blob();
    if (blob.empty()) GTEST_SKIP() << "the driver lists no program binary format";
    const uint32_t programs = stats().programs;
    const RgbaImage compiled = draw_sphere();
    expect_right(compiled);

    start_over();
    uint32_t loaded = 0;
    ASSERT_EQ(lc_program_cache_load(ctx_, blob.data(), blob.size(), &loaded), LC_OK) << log_.errors();
    EXPECT_EQ(loaded, programs);
    EXPECT_EQ(log_.count(LC_LOG_WARNING) + log_.count(LC_LOG_ERROR), 0) << log_.errors();
    draw_all();
    const RgbaImage from_cache = draw_sphere();
    const lc_context_stats s = stats();
    EXPECT_EQ(s.programs_loaded, programs);
    EXPECT_EQ(s.programs_linked, 0u) << "every draw's program came from the blob";
    EXPECT_EQ(s.shaders_compiled, 0u);
    EXPECT_EQ(differing_pixels(from_cache, compiled), 0u)
        << "largest difference " << largest_difference(from_cache, compiled);
    expect_right(from_cache);
}

// Every way a blob can be wrong: each is one warning line, nothing taken, and
// the draw still right (compiled instead).
TEST_P(ProgramsAhead, AForeignStaleOrCorruptBlobIsOneLineAndTheDrawIsCompiled) {
    const std::vector<uint8_t> blob = saved_blob();
    if (blob.empty()) GTEST_SKIP() << "the driver lists no program binary format";
    lc::detail::HostVector<lc::detail::BlobEntry> entries;
    lc::detail::Reason why;
    // The blob of `entries` for a driver, as bytes.
    auto written = [&](uint64_t driver_hash) {
        lc::detail::HostBuffer out;
        EXPECT_TRUE(lc::detail::write_program_blob(lc::detail::default_host_allocator(), driver_hash, entries.data(),
                                                   entries.size(), &out));
        return std::vector<uint8_t>(out.begin(), out.end());
    };
    // The driver's hash as the module computes it is in the header; a blob
    // of the same entries for another driver, and one whose first entry was
    // built from other sources.
    uint64_t driver = 0;
    std::memcpy(&driver, blob.data() + 16, sizeof driver);
    ASSERT_EQ(lc::detail::read_program_blob(blob.data(), blob.size(), driver, &entries, &why), LC_OK) << why.c_str();
    const std::vector<uint8_t> other_driver = written(driver ^ 1);
    entries[0].source_hash ^= 1;
    const std::vector<uint8_t> other_sources = written(driver);
    std::vector<uint8_t> flipped = blob;
    flipped[blob.size() - 7] ^= 0x20;
    std::vector<uint8_t> truncated(blob.begin(), blob.begin() + long(blob.size() / 2));
    std::vector<uint8_t> longer = blob;
    longer.push_back(0);
    std::vector<uint8_t> other_version = blob;
    other_version[8] ^= 1;  // LC_API_VERSION; its checksum made right again
    const uint64_t checksum = lc::detail::fnv1a(other_version.data(), 24);
    std::memcpy(other_version.data() + 24, &checksum, sizeof checksum);
    const std::vector<uint8_t> foreign(300, 0x5A);

    struct Case {
        const char* what;
        const std::vector<uint8_t>& bytes;
        const char* says;
    };
    const Case cases[] = {{"another driver", other_driver, "another GL driver"},
                          {"other sources", other_sources, "other shader sources"},
                          {"another module version", other_version, "another localcube version"},
                          {"a flipped byte", flipped, "corrupt"},
                          {"truncated", truncated, "truncated"},
                          {"a byte too many", longer, "after its last entry"},
                          {"not a blob", foreign, "not a localcube program cache"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        start_over();
        uint32_t loaded = 99;
        EXPECT_EQ(lc_program_cache_load(ctx_, c.bytes.data(), c.bytes.size(), &loaded), LC_OK);
        EXPECT_EQ(loaded, 0u);
        ASSERT_EQ(log_.lines.size(), 1u) << log_.errors();
        EXPECT_EQ(log_.lines[0].first, LC_LOG_WARNING);
        EXPECT_NE(log_.lines[0].second.find(c.says), std::string::npos) << log_.lines[0].second;
        EXPECT_EQ(stats().programs, 0u);
        expect_right(draw_sphere());
        EXPECT_GT(stats().programs_linked, 0u) << "compiled instead";
    }
}

// A fuzz-ish loop: every cut of the blob within its header and first entry,
// then every 37th, and a flipped bit every 11th byte; each one rejected
// whole (nothing taken, one line), never a crash, and the draw still right.
TEST_P(ProgramsAhead, EveryTruncationAndFlipIsRejected) {
    const std::vector<uint8_t> blob = saved_blob();
    if (blob.empty()) GTEST_SKIP() << "the driver lists no program binary format";
    start_over();
    std::vector<std::vector<uint8_t>> bad;
    for (size_t cut = 1; cut < blob.size(); cut += cut < 96 ? 1 : 37)
        bad.emplace_back(blob.begin(), blob.begin() + long(cut));
    for (size_t at = 0; at < blob.size(); at += 11) {
        bad.push_back(blob);
        bad.back()[at] ^= uint8_t(1u << (at % 8));
    }
    for (const std::vector<uint8_t>& bytes : bad) {
        uint32_t loaded = 99;
        ASSERT_EQ(lc_program_cache_load(ctx_, bytes.data(), bytes.size(), &loaded), LC_OK);
        ASSERT_EQ(loaded, 0u) << bytes.size() << " bytes";
        ASSERT_EQ(log_.count(LC_LOG_WARNING), 1) << bytes.size() << " bytes: " << log_.errors();
        log_.clear();
    }
    EXPECT_EQ(stats().programs, 0u);
    expect_right(draw_sphere());
}

// Without a listed format save says so, and load is a no-op with one line.
TEST_P(ProgramsAhead, WithoutABinaryFormatSaveIsUnsupportedAndLoadDoesNothing) {
    ASSERT_TRUE(make_context(0, loader_without_binaries));
    make_scene();
    ASSERT_EQ(lc_prepare(ctx_, draws_.data(), 1), LC_OK) << log_.errors();
    log_.clear();
    size_t size = 99;
    expect_rejected(lc_program_cache_save(ctx_, nullptr, 0, &size), LC_ERROR_UNSUPPORTED,
                    {"lc_program_cache_save", "no program binary format"});
    EXPECT_EQ(size, 0u);
    const std::vector<uint8_t> bytes(64, 1);
    uint32_t loaded = 99;
    EXPECT_EQ(lc_program_cache_load(ctx_, bytes.data(), bytes.size(), &loaded), LC_OK);
    EXPECT_EQ(loaded, 0u);
    ASSERT_EQ(log_.lines.size(), 1u) << log_.errors();
    EXPECT_NE(log_.lines[0].second.find("no program binary format"), std::string::npos) << log_.lines[0].second;
    log_.clear();
    expect_rejected(lc_program_cache_save(ctx_, nullptr, 0, nullptr), LC_ERROR_INVALID_ARGUMENT, "out_size is NULL");
    expect_rejected(lc_program_cache_load(ctx_, nullptr, 4, nullptr), LC_ERROR_INVALID_ARGUMENT, "data is NULL");
    expect_rejected(lc_program_cache_load(ctx_, bytes.data(), 0, nullptr), LC_ERROR_INVALID_ARGUMENT, "size is 0");
    expect_right(draw_sphere());
}

TEST_P(ProgramsAhead, ASmallBufferIsRefusedWithTheSizeItNeeds) {
    const std::vector<uint8_t> blob = saved_blob();
    if (blob.empty()) GTEST_SKIP() << "the driver lists no program binary format";
    log_.clear();
    std::vector<uint8_t> small(blob.size() - 1, 0xEE);
    size_t size = 0;
    expect_rejected(lc_program_cache_save(ctx_, small.data(), small.size(), &size), LC_ERROR_INVALID_ARGUMENT,
                    {"lc_program_cache_save", "capacity"});
    EXPECT_EQ(size, blob.size());
    EXPECT_EQ(small, std::vector<uint8_t>(blob.size() - 1, 0xEE)) << "nothing written";
}

LC_INSTANTIATE_GL_TEST(ProgramsAhead);

}  // namespace
}  // namespace lc_test
