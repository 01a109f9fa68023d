// Every variant compiles and links on each backend's driver, and a shader
// that does not is reported with its variant's name and the driver's log.
#include <cstdio>
#include <set>

#include "shaders/program_cache.h"
#include "support/gl_fixture.h"

namespace lc_test {
namespace {

using lc::detail::GlApi;
using lc::detail::Logger;

class ProgramBuild : public GlTest {
protected:
    bool load(GlApi* gl) {
        const char* missing = nullptr;
        const bool ok = lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, gl, &missing);
        EXPECT_TRUE(ok) << missing;
        return ok;
    }
    Logger logger() { return Logger{LogCapture::callback, &log_}; }
};

// Every variant links, through the module's cache, and the cache compiles
// each distinct stage once: far fewer stages than programs.
TEST_P(ProgramBuild, EveryVariantLinksFromStagesCompiledOnce) {
    using lc::detail::ShaderStage;
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    lc::detail::ProgramCache cache;
    std::set<lc::detail::VariantKey> vertex_keys, fragment_keys;
    const lc::detail::HostVector<lc::detail::VariantKey> keys = lc::detail::all_variants();
    ASSERT_FALSE(keys.empty());
    for (lc::detail::VariantKey key : keys) {
        const lc::detail::SurfaceProgram* program = nullptr;
        EXPECT_EQ(cache.get(gl, logger(), key, &program), LC_OK)
            << lc::detail::variant_name(key).c_str() << ": " << log_.errors();
        vertex_keys.insert(lc::detail::stage_key(key, ShaderStage::kVertex));
        fragment_keys.insert(lc::detail::stage_key(key, ShaderStage::kFragment));
    }
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    std::printf("[ measured ] %zu programs from %zu vertex and %zu fragment stages\n", keys.size(),
                cache.compiled_stage_count(ShaderStage::kVertex), cache.compiled_stage_count(ShaderStage::kFragment));
    EXPECT_EQ(cache.compiled_stage_count(ShaderStage::kVertex), vertex_keys.size());
    EXPECT_EQ(cache.compiled_stage_count(ShaderStage::kFragment), fragment_keys.size());
    // Control: the sharing is real (a cache per program would compile one of each per program).
    EXPECT_LT(vertex_keys.size() * 4, keys.size());
    cache.destroy(gl);
}

TEST_P(ProgramBuild, CompileFailureNamesTheVariantAndCarriesTheDriverLog) {
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    const lc::detail::HostString vertex = lc::detail::variant_source(0, lc::detail::ShaderStage::kVertex);
    const std::string broken =
        "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = undeclared_thing; }\n";
    EXPECT_EQ(lc::detail::link_program(gl, logger(), "test-broken", vertex.c_str(), broken.c_str()), 0u);
    ASSERT_EQ(log_.count(LC_LOG_ERROR), 1);
    const std::string line = log_.errors();
    EXPECT_NE(line.find("'test-broken'"), std::string::npos) << line;
    EXPECT_NE(line.find("fragment stage failed to compile"), std::string::npos) << line;
    EXPECT_NE(line.find("undeclared_thing"), std::string::npos) << "the driver's info log: " << line;
}

LC_INSTANTIATE_GL_TEST(ProgramBuild);

}  // namespace
}  // namespace lc_test
