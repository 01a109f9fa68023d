// The first end-to-end draw: an infinite-cubemap mirror sphere, checked pixel
// by pixel against the same lookup computed on the CPU.
#include <cmath>
#include <cstdio>

#include "gl/gl_api.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

class InfiniteReflection : public GlTest {};

// Thresholds in 0-255 units. What is left is 8-bit quantization, bilinear
// filtering of the encoded directions and the sphere's tessellation:
// measured on llvmpipe with 64^2 faces, mean 0.20, p99 1, max 1 (both backends).
constexpr double kMaxMean = 1.0, kMaxP99 = 3.0, kPixelThreshold = 4.0, kMaxFractionOver = 0.002;

TEST_P(InfiniteReflection, MatchesCpuLookupAndNotTheUnreflectedRay) {
    ASSERT_TRUE(make_context());
    MirrorSphere scene;
    ASSERT_EQ(create_mirror_sphere(ctx_, &scene), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
    const RgbaImage actual{kSize, kSize, read_rgba8()};

    std::vector<uint8_t> mask, control_mask;
    const RgbaImage expected = expected_mirror_sphere(scene, kSize, true, &mask);
    // Control: the lookup along the view ray itself (no reflection) must be
    // far off, so the comparison cannot pass by accident.
    const RgbaImage unreflected = expected_mirror_sphere(scene, kSize, false, &control_mask);
    const ImageError error = compare_rgb(actual, expected, mask, kPixelThreshold);
    const ImageError control = compare_rgb(actual, unreflected, mask, kPixelThreshold);
    std::printf("[ measured ] vs CPU lookup: %s\n[ measured ] control, unreflected ray: %s\n", describe(error).c_str(),
                describe(control).c_str());

    ASSERT_GT(error.pixels, kSize * kSize / 4) << "the sphere should cover a good part of the view";
    const bool ok = error.mean <= kMaxMean && error.p99 <= kMaxP99 && error.fraction_over <= kMaxFractionOver;
    EXPECT_TRUE(ok) << "against the CPU lookup: " << describe(error) << "; images in "
                    << write_failure_images(current_test_file_name(), actual, expected);
    EXPECT_GT(control.mean, 10 * kMaxMean) << "control: " << describe(control);
    EXPECT_GT(control.fraction_over, 0.5) << "control: " << describe(control);
}

TEST_P(InfiniteReflection, ZeroReflectivityDrawsBaseColourWithTheBaseVariant) {
    ASSERT_TRUE(make_context());
    MirrorSphere scene;
    ASSERT_EQ(create_mirror_sphere(ctx_, &scene), LC_OK) << log_.errors();
    scene.draw.material.reflectivity = 0.0f;
    scene.draw.material.base_color[0] = 1.0f;
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
    const std::vector<uint8_t> pixels = read_rgba8();
    const uint8_t* centre = &pixels[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
    EXPECT_EQ(centre[0], 255);
    EXPECT_EQ(centre[1], 0);
    EXPECT_EQ(centre[2], 0);
    // Only the variant without cubemap code was built.
    bool built_reflection = false;
    for (const auto& line : log_.lines) built_reflection |= line.second.find("'env") != std::string::npos;
    EXPECT_FALSE(built_reflection);
}

LC_INSTANTIATE_GL_TEST(InfiniteReflection);

// A light's zeros: a zero-initialised desc still means a white light of
// intensity 1 with the default shadow-map bias, and the flags say "this zero
// is meant": a black light, a light switched off, a bias of zero.
class LightDefaults : public GlTest {
protected:
    // A context with `flags` and the mirror sphere on it.
    void start(uint32_t flags = 0) {
        ASSERT_TRUE(make_context(flags));
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_), LC_OK) << log_.errors();
    }
    // The mirror sphere drawn lit with `light` and no environment: every
    // covered pixel, and how many there are.
    struct Lit {
        std::vector<uint8_t> pixels;
        size_t covered = 0;
    };
    Lit draw_lit(const lc_light_desc& light_desc) {
        lc_light light{0};
        EXPECT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors();
        lc_draw_desc d = scene_.draw;
        d.material.environment = lc_probe{0};
        d.material.reflectivity = 0.0f;
        std::copy_n(kBase, 3, d.material.base_color);
        std::copy_n(kAmbient, 3, d.ambient);
        d.light = light;
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        Lit lit{read_rgba8(), 0};
        for (size_t i = 0; i < lit.pixels.size(); i += 4) lit.covered += lit.pixels[i] != 0;
        EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
        return lit;
    }
    // Covered pixels that are exactly the ambient term, base * ambient (within rounding).
    static size_t ambient_only(const Lit& lit) {
        size_t n = 0;
        for (size_t i = 0; i < lit.pixels.size(); i += 4) {
            if (lit.pixels[i] == 0) continue;
            bool same = true;
            for (int c = 0; c < 3; ++c)
                same &= std::abs(int(lit.pixels[i + c]) - int(std::lround(255.0f * kBase[c] * kAmbient[c]))) <= 1;
            n += same;
        }
        return n;
    }
    static lc_light_desc in_front() {
        lc_light_desc d{};
        d.position[0] = 1.0f;  // beside the camera (0.4, 0.7, 3): most of the visible half is lit
        d.position[1] = 2.0f;
        d.position[2] = 6.0f;
        return d;
    }
    static constexpr float kBase[3] = {0.8f, 0.6f, 0.4f}, kAmbient[3] = {0.25f, 0.25f, 0.25f};
    MirrorSphere scene_;
};

TEST_P(LightDefaults, ZeroColourAndIntensityStillMeanAWhiteLightOfOne) {
    ASSERT_NO_FATAL_FAILURE(start());
    const Lit zero = draw_lit(in_front());
    lc_light_desc white = in_front();
    white.color[0] = white.color[1] = white.color[2] = 1.0f;
    white.intensity = 1.0f;
    const Lit explicit_white = draw_lit(white);
    ASSERT_GT(zero.covered, size_t(kSize) * kSize / 4);
    EXPECT_EQ(zero.pixels, explicit_white.pixels) << "a zero-initialised light is white, intensity 1, as before";
    EXPECT_LT(ambient_only(zero), zero.covered / 4) << "and it lights the sphere";
}

TEST_P(LightDefaults, FlagsMakeABlackOrSwitchedOffLightExpressible) {
    ASSERT_NO_FATAL_FAILURE(start());
    lc_light_desc black = in_front();
    black.flags = LC_LIGHT_EXPLICIT_COLOR;
    const Lit lit_black = draw_lit(black);
    lc_light_desc off = in_front();
    off.color[0] = off.color[1] = off.color[2] = 1.0f;
    off.flags = LC_LIGHT_EXPLICIT_INTENSITY;
    const Lit lit_off = draw_lit(off);
    ASSERT_GT(lit_black.covered, size_t(kSize) * kSize / 4);
    EXPECT_EQ(ambient_only(lit_black), lit_black.covered) << "a black light adds nothing to the ambient term";
    EXPECT_EQ(ambient_only(lit_off), lit_off.covered) << "a light of intensity 0 adds nothing either";
    // A flag with a non-zero value changes nothing: the value is used as given.
    lc_light_desc half = in_front();
    half.intensity = 0.5f;
    const Lit plain = draw_lit(half);
    half.flags = LC_LIGHT_EXPLICIT_INTENSITY | LC_LIGHT_EXPLICIT_COLOR;
    half.color[0] = half.color[1] = half.color[2] = 1.0f;
    EXPECT_EQ(draw_lit(half).pixels, plain.pixels);
}

// The shadow map's depth bias reaches glPolygonOffset as given: seen
// through a context that leaves its GL state behind.
TEST_P(LightDefaults, AZeroShadowMapBiasIsExpressible) {
    ASSERT_NO_FATAL_FAILURE(start(LC_CONTEXT_SKIP_STATE_RESTORE));
    lc::detail::GlApi gl;
    const char* missing = nullptr;
    ASSERT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl, &missing)) << missing;
    auto offset_after_render = [&](const lc_light_desc& d) {
        lc_light light{0};
        EXPECT_EQ(lc_light_create(ctx_, &d, &light), LC_OK) << log_.errors();
        lc_shadow_caster caster{};
        caster.mesh = scene_.mesh;
        EXPECT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
        glm::vec2 factor_units(-1.0f);
        gl.GetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor_units.x);
        gl.GetFloatv(GL_POLYGON_OFFSET_UNITS, &factor_units.y);
        EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
        return factor_units;
    };
    lc_light_desc d = in_front();
    d.shadow_map_size = 64;
    EXPECT_EQ(offset_after_render(d), glm::vec2(2.0f, 4.0f)) << "zero still means the defaults";
    d.flags = LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS;
    EXPECT_EQ(offset_after_render(d), glm::vec2(2.0f, 0.0f));
    d.flags = LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS | LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS;
    EXPECT_EQ(offset_after_render(d), glm::vec2(0.0f, 0.0f));
    d.shadow_map_bias = 1.5f;
    d.shadow_map_slope_bias = 0.5f;
    EXPECT_EQ(offset_after_render(d), glm::vec2(0.5f, 1.5f)) << "non-zero values are used as given, flag or not";
}

LC_INSTANTIATE_GL_TEST(LightDefaults);

}  // namespace
}  // namespace lc_test
