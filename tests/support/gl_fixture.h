// Test harness for GL tests: every test runs once per offscreen backend,
// with the backend in its name (".../egl_surfaceless", ".../osmesa").
// Under CI=true a backend that cannot start fails the test; elsewhere the
// test is skipped with the backend's reason.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "localcube/localcube.h"
#include "localcube/platform.h"

namespace lc_test {

// Backends every GL test runs on: egl-surfaceless and osmesa, or the
// comma-separated backend names in the environment variable LC_TEST_BACKENDS
// (e.g. "egl-device" on a machine with a GPU, as bench/gpu_check.sh runs the
// stability tests); an unknown name there exits with a message.
const std::vector<lc_platform_backend>& gl_test_backends();

// "egl_surfaceless" for LC_PLATFORM_EGL_SURFACELESS: a valid gtest name.
std::string backend_test_name(const testing::TestParamInfo<lc_platform_backend>& info);

bool running_in_ci();

// The name of the running test with '/' replaced, for output files.
std::string current_test_file_name();

// Log lines the module sent to the test's logger.
struct LogCapture {
    std::vector<std::pair<lc_log_level, std::string>> lines;
    int count(lc_log_level level) const;
    std::string errors() const;  // every error line, newline-separated
    void clear() { lines.clear(); }
    static void callback(lc_log_level level, const char* message, void* user);
};

class GlTest : public testing::TestWithParam<lc_platform_backend> {
protected:
    static constexpr uint32_t kSize = 96;

    void SetUp() override;
    void TearDown() override;

    // A module context with `flags` on the platform SetUp started, loading
    // GL through `loader` (called with the platform; 0 = the platform's own).
    // Returns NULL (test failed) when it cannot.
    lc_context* make_context(uint32_t flags = 0, lc_get_proc_address_fn loader = nullptr);

    // Destroys the platform's GL context and starts a new one like it, as
    // Android does on a context loss, and points the module's loader at it.
    // Call lc_context_lost() first. Returns false (test failed) if it cannot.
    bool replace_platform();

    // `result` must be `expected`, with exactly one error line that contains
    // every one of `words`; the log is cleared for the next check.
    void expect_rejected(lc_result result, lc_result expected, std::initializer_list<std::string> words);
    void expect_rejected(lc_result result, lc_result expected, const std::string& words) {
        expect_rejected(result, expected, {words});
    }

    // Whether the driver lists a program binary format (not Mesa with its
    // shader cache off): lc_program_cache_save works.
    bool driver_lists_binary_formats() const;

    // The offscreen image, top row first.
    std::vector<uint8_t> read_rgba8();
    std::vector<float> read_rgba32f();  // needs color_format_ = RGBA32F

    // Set in a derived fixture's constructor to change what SetUp makes.
    uint32_t size_ = kSize;
    lc_platform_color_format color_format_ = LC_PLATFORM_COLOR_RGBA8;

    lc_platform_desc platform_desc() const;  // what SetUp and replace_platform create

    lc_platform* platform_ = nullptr;
    lc_context* ctx_ = nullptr;
    LogCapture log_;
};

#define LC_INSTANTIATE_GL_TEST(suite)                                                         \
    INSTANTIATE_TEST_SUITE_P(Backends, suite, testing::ValuesIn(lc_test::gl_test_backends()), \
                             lc_test::backend_test_name)

}  // namespace lc_test
