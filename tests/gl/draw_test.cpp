// The first end-to-end draw: an infinite-cubemap mirror sphere, checked pixel
// by pixel against the same lookup computed on the CPU.
#include <cstdio>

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

}  // namespace
}  // namespace lc_test
