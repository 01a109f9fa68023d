#include "support/gl_fixture.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lc_test {

std::string backend_test_name(const testing::TestParamInfo<lc_platform_backend>& info) {
    std::string name = lc_platform_backend_name(info.param);
    for (char& c : name)
        if (c == '-') c = '_';
    return name;
}

const std::vector<lc_platform_backend>& gl_test_backends() {
    static const std::vector<lc_platform_backend> backends = [] {
        const char* names = std::getenv("LC_TEST_BACKENDS");
        if (!names || !*names) return std::vector<lc_platform_backend>{LC_PLATFORM_EGL_SURFACELESS, LC_PLATFORM_OSMESA};
        std::vector<lc_platform_backend> chosen;
        std::string list = names;
        for (size_t start = 0; start <= list.size();) {
            const size_t comma = std::min(list.find(',', start), list.size());
            const std::string name = list.substr(start, comma - start);
            lc_platform_backend backend;
            if (!lc_platform_backend_from_name(name.c_str(), &backend) || backend == LC_PLATFORM_AUTO) {
                std::fprintf(stderr, "LC_TEST_BACKENDS: unknown backend \"%s\"\n", name.c_str());
                std::exit(2);
            }
            chosen.push_back(backend);
            start = comma + 1;
        }
        return chosen;
    }();
    return backends;
}

bool running_in_ci() {
    const char* ci = std::getenv("CI");
    return ci && std::strcmp(ci, "true") == 0;
}

std::string current_test_file_name() {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : name)
        if (c == '/') c = '_';
    return name;
}

int LogCapture::count(lc_log_level level) const {
    int n = 0;
    for (const auto& line : lines) n += line.first == level;
    return n;
}

std::string LogCapture::errors() const {
    std::string text;
    for (const auto& line : lines)
        if (line.first == LC_LOG_ERROR) text += line.second + "\n";
    return text;
}

void LogCapture::callback(lc_log_level level, const char* message, void* user) {
    static_cast<LogCapture*>(user)->lines.emplace_back(level, message);
}

lc_platform_desc GlTest::platform_desc() const {
    lc_platform_desc desc{};
    desc.backend = GetParam();
    desc.width = desc.height = size_;
    desc.color_format = color_format_;
    return desc;
}

void GlTest::SetUp() {
    const lc_platform_desc desc = platform_desc();
    char error[512] = "";
    platform_ = lc_platform_create(&desc, error, sizeof error);
    if (!platform_) {
        if (running_in_ci()) FAIL() << "backend cannot start under CI=true: " << error;
        GTEST_SKIP() << "backend unavailable here: " << error;
    }
}

void GlTest::TearDown() {
    if (ctx_) lc_context_destroy(ctx_);
    ctx_ = nullptr;
    lc_platform_destroy(platform_);
    platform_ = nullptr;
}

lc_context* GlTest::make_context(uint32_t flags, lc_get_proc_address_fn loader) {
    lc_context_desc desc{};
    desc.get_proc_address = loader ? loader : lc_platform_get_proc_address;
    desc.loader_user = platform_;
    desc.log = LogCapture::callback;
    desc.log_user = &log_;
    desc.flags = flags | LC_CONTEXT_CHECK_GL_ERRORS;
    const lc_result r = lc_context_create(&desc, &ctx_);
    EXPECT_EQ(r, LC_OK) << log_.errors();
    return ctx_;
}

bool GlTest::replace_platform() {
    lc_platform_destroy(platform_);
    const lc_platform_desc desc = platform_desc();
    char error[512] = "";
    platform_ = lc_platform_create(&desc, error, sizeof error);
    if (!platform_) {
        ADD_FAILURE() << "a new platform after the loss: " << error;
        return false;
    }
    if (ctx_ && lc_context_set_loader(ctx_, lc_platform_get_proc_address, platform_) != LC_OK) {
        ADD_FAILURE() << "lc_context_set_loader: " << log_.errors();
        return false;
    }
    return true;
}

void GlTest::expect_rejected(lc_result result, lc_result expected, std::initializer_list<std::string> words) {
    EXPECT_EQ(result, expected) << lc_result_string(result) << " instead of " << lc_result_string(expected);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
    for (const std::string& word : words)
        EXPECT_NE(log_.errors().find(word), std::string::npos) << "wanted '" << word << "' in: " << log_.errors();
    log_.clear();
}

bool GlTest::driver_lists_binary_formats() const {
    const auto get_integer =
        reinterpret_cast<void (*)(uint32_t, int32_t*)>(lc_platform_get_proc_address(platform_, "glGetIntegerv"));
    int32_t formats = 0;
    get_integer(0x87FE /* GL_NUM_PROGRAM_BINARY_FORMATS */, &formats);
    return formats > 0;
}

std::vector<uint8_t> GlTest::read_rgba8() {
    std::vector<uint8_t> pixels(size_t(size_) * size_ * 4);
    EXPECT_TRUE(lc_platform_read_rgba8(platform_, pixels.data()));
    return pixels;
}

std::vector<float> GlTest::read_rgba32f() {
    std::vector<float> pixels(size_t(size_) * size_ * 4);
    EXPECT_TRUE(lc_platform_read_rgba32f(platform_, pixels.data()));
    return pixels;
}

}  // namespace lc_test
