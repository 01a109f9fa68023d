// The offscreen platform: each backend starts, clears, reads back in both
// formats, writes PNGs, and fails with a reason that names it.
#include <stb/stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "support/gl_fixture.h"
#include "support/images.h"

namespace lc_test {
namespace {

class Platform : public GlTest {};

TEST_P(Platform, StartsTheBackendAskedFor) {
    EXPECT_EQ(lc_platform_get_backend(platform_), GetParam());
    EXPECT_EQ(lc_platform_width(platform_), kSize);
    EXPECT_NE(lc_platform_framebuffer(platform_), 0u);
    EXPECT_STRNE(lc_platform_renderer(platform_), "");
    const std::string version = lc_platform_gl_version(platform_);
    // scripts/cross_check.sh reads this line: its arm64 run must be on llvmpipe.
    std::printf("[ renderer ] %s: %s; %s\n", lc_platform_backend_name(GetParam()), lc_platform_renderer(platform_),
                version.c_str());
    if (GetParam() == LC_PLATFORM_OSMESA)
        EXPECT_NE(version.find("Core Profile"), std::string::npos) << version;
    else
        EXPECT_EQ(version.rfind("OpenGL ES 3", 0), 0u) << version;
}

TEST_P(Platform, ReadsBackWhatWasClearedTopRowFirst) {
    lc_platform_clear(platform_, 1.0f, 0.5f, 0.0f, 1.0f);
    const std::vector<uint8_t> pixels = read_rgba8();
    for (size_t i = 0; i < pixels.size(); i += 4) {
        ASSERT_EQ(pixels[i], 255);
        ASSERT_NEAR(pixels[i + 1], 128, 1);
        ASSERT_EQ(pixels[i + 2], 0);
        ASSERT_EQ(pixels[i + 3], 255);
    }
    float floats[4];
    EXPECT_FALSE(lc_platform_read_rgba32f(platform_, floats)) << "an RGBA8 buffer has no float readback";
}

TEST_P(Platform, FloatBufferReadsBackFloats) {
    lc_platform_desc desc{};
    desc.backend = GetParam();
    desc.width = desc.height = 8;
    desc.color_format = LC_PLATFORM_COLOR_RGBA32F;
    char error[512] = "";
    lc_platform* p = lc_platform_create(&desc, error, sizeof error);
    ASSERT_TRUE(p) << error;
    lc_platform_clear(p, -2.5f, 0.125f, 1000.0f, 1.0f);
    std::vector<float> pixels(8 * 8 * 4);
    ASSERT_TRUE(lc_platform_read_rgba32f(p, pixels.data()));
    EXPECT_EQ(pixels[0], -2.5f);
    EXPECT_EQ(pixels[1], 0.125f);
    EXPECT_EQ(pixels[2], 1000.0f);
    lc_platform_destroy(p);
}

TEST_P(Platform, WritesAPngThatReadsBackTheSame) {
    lc_platform_clear(platform_, 0.2f, 0.4f, 0.6f, 1.0f);
    const std::vector<uint8_t> pixels = read_rgba8();
    const std::filesystem::path folder = LC_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(folder);
    const std::string path = (folder / (current_test_file_name() + ".png")).string();
    ASSERT_TRUE(lc_platform_write_png(path.c_str(), kSize, kSize, pixels.data()));
    int w = 0, h = 0, n = 0;
    unsigned char* loaded = stbi_load(path.c_str(), &w, &h, &n, 4);
    ASSERT_TRUE(loaded);
    EXPECT_EQ(w, int(kSize));
    EXPECT_EQ(h, int(kSize));
    EXPECT_EQ(std::vector<uint8_t>(loaded, loaded + pixels.size()), pixels);
    stbi_image_free(loaded);
}

LC_INSTANTIATE_GL_TEST(Platform);

TEST(PlatformNames, RoundTripAndRejectUnknown) {
    for (int b = 0; b < LC_PLATFORM_BACKEND_COUNT; ++b) {
        lc_platform_backend parsed;
        ASSERT_TRUE(lc_platform_backend_from_name(lc_platform_backend_name(lc_platform_backend(b)), &parsed));
        EXPECT_EQ(parsed, b);
    }
    lc_platform_backend parsed;
    EXPECT_FALSE(lc_platform_backend_from_name("glx", &parsed));
}

TEST(PlatformEnv, UnknownBackendInEnvironmentIsAnErrorThatSaysSo) {
    setenv("LC_PLATFORM", "vulkan", 1);
    char error[512] = "";
    lc_platform* p = lc_platform_create(nullptr, error, sizeof error);
    unsetenv("LC_PLATFORM");
    EXPECT_EQ(p, nullptr);
    EXPECT_NE(std::string(error).find("LC_PLATFORM=vulkan"), std::string::npos) << error;
}

TEST(PlatformEnv, EnvironmentChoosesTheBackendForAuto) {
    setenv("LC_PLATFORM", "osmesa", 1);
    char error[512] = "";
    lc_platform* p = lc_platform_create(nullptr, error, sizeof error);
    unsetenv("LC_PLATFORM");
    if (!p) {
        if (running_in_ci()) FAIL() << error;
        GTEST_SKIP() << error;
    }
    EXPECT_EQ(lc_platform_get_backend(p), LC_PLATFORM_OSMESA);
    EXPECT_EQ(lc_platform_width(p), 256u) << "zero size means 256";
    lc_platform_destroy(p);
}

// egl-device needs a GPU, or Mesa's software device; absent either it must
// still fail with a reason that names the backend.
TEST(PlatformEglDevice, StartsOrSaysWhyNot) {
    lc_platform_desc desc{};
    desc.backend = LC_PLATFORM_EGL_DEVICE;
    desc.width = desc.height = 16;
    char error[512] = "";
    lc_platform* p = lc_platform_create(&desc, error, sizeof error);
    if (!p) {
        EXPECT_EQ(std::string(error).rfind("egl-device: ", 0), 0u) << error;
        GTEST_SKIP() << error;
    }
    EXPECT_EQ(lc_platform_get_backend(p), LC_PLATFORM_EGL_DEVICE);
    lc_platform_clear(p, 0, 1, 0, 1);
    std::vector<uint8_t> pixels(16 * 16 * 4);
    EXPECT_TRUE(lc_platform_read_rgba8(p, pixels.data()));
    EXPECT_EQ(pixels[1], 255);
    lc_platform_destroy(p);
}

}  // namespace
}  // namespace lc_test
