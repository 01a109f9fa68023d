// Every variant compiles and links on each backend's driver, and a shader
// that does not is reported with its variant's name and the driver's log.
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

TEST_P(ProgramBuild, EveryVariantLinks) {
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    for (lc::detail::VariantKey key : lc::detail::all_variants()) {
        const GLuint program = lc::detail::build_program(gl, logger(), key);
        EXPECT_NE(program, 0u) << lc::detail::variant_name(key) << ": " << log_.errors();
        if (program) gl.DeleteProgram(program);
    }
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(ProgramBuild, CompileFailureNamesTheVariantAndCarriesTheDriverLog) {
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    const std::string vertex = lc::detail::variant_source(0, lc::detail::ShaderStage::kVertex);
    const std::string broken = "#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = undeclared_thing; }\n";
    EXPECT_EQ(lc::detail::link_program(gl, logger(), "test-broken", vertex, broken), 0u);
    ASSERT_EQ(log_.count(LC_LOG_ERROR), 1);
    const std::string line = log_.errors();
    EXPECT_NE(line.find("'test-broken'"), std::string::npos) << line;
    EXPECT_NE(line.find("fragment stage failed to compile"), std::string::npos) << line;
    EXPECT_NE(line.find("undeclared_thing"), std::string::npos) << "the driver's info log: " << line;
}

LC_INSTANTIATE_GL_TEST(ProgramBuild);

}  // namespace
}  // namespace lc_test
