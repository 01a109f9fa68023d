// Calls that need no GL at all: versions, result names, and the argument
// checks that happen before any GL call.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "localcube/localcube.h"

namespace {

struct Lines {
    std::vector<std::string> errors;
    static void log(lc_log_level level, const char* message, void* user) {
        if (level == LC_LOG_ERROR) static_cast<Lines*>(user)->errors.emplace_back(message);
    }
};

lc_gl_proc loader_without_gl(void*, const char*) { return nullptr; }

TEST(ContextArgs, VersionMatchesHeader) { EXPECT_EQ(lc_api_version(), uint32_t(LC_API_VERSION)); }

TEST(ContextArgs, EveryResultHasItsOwnName) {
    for (int r = 0; r < LC_RESULT_COUNT; ++r) {
        const std::string name = lc_result_string(lc_result(r));
        EXPECT_EQ(name.rfind("LC_", 0), 0u) << r;
        for (int other = 0; other < r; ++other) EXPECT_NE(name, lc_result_string(lc_result(other)));
    }
    EXPECT_STREQ(lc_result_string(lc_result(999)), "unknown lc_result");
}

TEST(ContextArgs, NullDescOrOutIsInvalid) {
    lc_context* ctx = reinterpret_cast<lc_context*>(1);
    EXPECT_EQ(lc_context_create(nullptr, &ctx), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(ctx, nullptr) << "out is cleared on failure";
    Lines lines;
    lc_context_desc desc{};
    desc.get_proc_address = loader_without_gl;
    desc.log = Lines::log;
    desc.log_user = &lines;
    EXPECT_EQ(lc_context_create(&desc, nullptr), LC_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(lines.errors.size(), 1u);
    EXPECT_NE(lines.errors[0].find("out is NULL"), std::string::npos) << lines.errors[0];
}

TEST(ContextArgs, MissingLoaderIsInvalidAndLogged) {
    Lines lines;
    lc_context_desc desc{};
    desc.log = Lines::log;
    desc.log_user = &lines;
    lc_context* ctx = nullptr;
    EXPECT_EQ(lc_context_create(&desc, &ctx), LC_ERROR_INVALID_ARGUMENT);
    ASSERT_EQ(lines.errors.size(), 1u);
    EXPECT_NE(lines.errors[0].find("get_proc_address"), std::string::npos) << lines.errors[0];
}

TEST(ContextArgs, LoaderWithoutGlIsUnsupportedAndNamesTheFunction) {
    Lines lines;
    lc_context_desc desc{};
    desc.get_proc_address = loader_without_gl;
    desc.log = Lines::log;
    desc.log_user = &lines;
    lc_context* ctx = nullptr;
    EXPECT_EQ(lc_context_create(&desc, &ctx), LC_ERROR_UNSUPPORTED);
    EXPECT_EQ(ctx, nullptr);
    ASSERT_EQ(lines.errors.size(), 1u);
    EXPECT_NE(lines.errors[0].find("glActiveTexture is missing"), std::string::npos) << lines.errors[0];
}

TEST(ContextArgs, WithoutALoggerFailuresAreSilentAndStillReported) {
    lc_context_desc desc{};
    desc.get_proc_address = loader_without_gl;
    lc_context* ctx = nullptr;
    EXPECT_EQ(lc_context_create(&desc, &ctx), LC_ERROR_UNSUPPORTED);
}

TEST(ContextArgs, NullContextIsInvalidEverywhere) {
    lc_mesh mesh{0};
    lc_cubemap cubemap{0};
    lc_mesh_desc mesh_desc{};
    lc_cubemap_desc cubemap_desc{};
    lc_draw_desc draw{};
    uint32_t name = 0;
    EXPECT_EQ(lc_context_lost(nullptr), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_context_restored(nullptr), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_mesh_create(nullptr, &mesh_desc, &mesh), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_mesh_destroy(nullptr, mesh), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_cubemap_create(nullptr, &cubemap_desc, &cubemap), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_cubemap_destroy(nullptr, cubemap), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_cubemap_gl_texture(nullptr, cubemap, &name), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_cubemap_resupply(nullptr, cubemap, &cubemap_desc), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_draw(nullptr, &draw), LC_ERROR_INVALID_ARGUMENT);
    lc_context_destroy(nullptr);  // ignored, no crash
}

}  // namespace
