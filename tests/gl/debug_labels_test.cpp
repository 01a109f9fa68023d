// KHR_debug: where the context has it, the module's GL objects carry labels
// ("localcube cubemap 'room'") and each call's GL work is a debug group
// ("localcube lc_draw"), so a frame capture shows them by name. The groups
// are balanced (the host's stack depth is what it was) and a host's full
// stack is left alone. Both backends' Mesa contexts (ES 3.2, desktop 4.5)
// have KHR_debug in core; a context without it gets neither, silently.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "core/context.h"
#include "render/draw.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

// The entry points the test reads labels and messages with (ES 3.2 and desktop 4.3 names).
using GetObjectLabelFn = void(GL_APIENTRYP)(GLenum, GLuint, GLsizei, GLsizei*, GLchar*);
using DebugCallbackFn = void(GL_APIENTRYP)(GLenum, GLenum, GLuint, GLenum, GLsizei, const GLchar*, const void*);
using DebugMessageCallbackFn = void(GL_APIENTRYP)(DebugCallbackFn, const void*);
constexpr GLenum kDebugOutput = 0x92E0, kDebugTypePushGroup = 0x8269, kDebugGroupStackDepth = 0x826D;

class DebugLabels : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        if (!ctx_->gl.ObjectLabel || !ctx_->gl.PushDebugGroup) GTEST_SKIP() << "this context has no KHR_debug";
        get_label_ = reinterpret_cast<GetObjectLabelFn>(lc_platform_get_proc_address(platform_, "glGetObjectLabel"));
        set_callback_ =
            reinterpret_cast<DebugMessageCallbackFn>(lc_platform_get_proc_address(platform_, "glDebugMessageCallback"));
        ASSERT_TRUE(get_label_ && set_callback_);
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_), LC_OK) << log_.errors();
    }

    std::string label_of(GLenum identifier, GLuint name) {
        char text[256] = {};
        GLsizei length = 0;
        get_label_(identifier, name, GLsizei(sizeof text), &length, text);
        return std::string(text, size_t(length));
    }

    static void GL_APIENTRY collect(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message,
                                    const void* user) {
        if (type == kDebugTypePushGroup)
            static_cast<std::vector<std::string>*>(const_cast<void*>(user))->emplace_back(message, size_t(length));
    }

    // The groups pushed while `work` runs, debug output on only meanwhile.
    template <typename Work>
    std::vector<std::string> groups_during(Work&& work) {
        std::vector<std::string> groups;
        const lc::detail::GlApi& gl = ctx_->gl;
        set_callback_(collect, &groups);
        gl.Enable(kDebugOutput);
        work();
        gl.Disable(kDebugOutput);
        set_callback_(nullptr, nullptr);
        return groups;
    }

    GetObjectLabelFn get_label_ = nullptr;
    DebugMessageCallbackFn set_callback_ = nullptr;
    MirrorSphere scene_;
};

TEST_P(DebugLabels, TheModulesObjectsCarryTheirLabels) {
    uint32_t texture = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, scene_.cubemap, &texture), LC_OK);
    const std::string cubemap_label = ctx_->cubemaps.get(scene_.cubemap.id)->label.c_str();
    EXPECT_EQ(label_of(GL_TEXTURE, texture), "localcube cubemap '" + cubemap_label + "'");
    const lc::detail::Mesh& mesh = *ctx_->meshes.get(scene_.mesh.id);
    EXPECT_EQ(label_of(lc::detail::kGlDebugLabelVertexArray, mesh.vertex_array),
              "localcube mesh '" + std::string(mesh.label.c_str()) + "'");
    EXPECT_EQ(label_of(lc::detail::kGlDebugLabelBuffer, mesh.vertex_buffer),
              "localcube mesh vertices '" + std::string(mesh.label.c_str()) + "'");
    // The program a draw links is named by its variant.
    ASSERT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK) << log_.errors();
    const lc::detail::VariantKey key = lc::detail::variant_for(ctx_, scene_.draw);
    const lc::detail::SurfaceProgram* program = nullptr;
    ASSERT_EQ(ctx_->programs.get(ctx_->gl, ctx_->log, key, &program), LC_OK);  // built: no GL call
    EXPECT_EQ(label_of(lc::detail::kGlDebugLabelProgram, program->program),
              std::string("localcube program '") + lc::detail::variant_name(key).c_str() + "'");
}

TEST_P(DebugLabels, EachCallIsADebugGroupAndTheStackIsLeftAsItWas) {
    const lc::detail::GlApi& gl = ctx_->gl;
    const std::vector<std::string> single = groups_during([&] { ASSERT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK); });
    EXPECT_EQ(single, std::vector<std::string>{"localcube lc_draw"});
    const std::vector<std::string> pass = groups_during([&] {
        ASSERT_EQ(lc_begin(ctx_), LC_OK);
        ASSERT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK);
        ASSERT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK);
        ASSERT_EQ(lc_end(ctx_), LC_OK);
    });
    EXPECT_EQ(pass, (std::vector<std::string>{"localcube lc_draw", "localcube lc_draw"}))
        << "a pass opens no group of its own (the host's groups may interleave with it); each draw does";
    GLint depth = -1;
    gl.GetIntegerv(kDebugGroupStackDepth, &depth);
    EXPECT_EQ(depth, 1) << "balanced: the default group alone";

    // A host whose group stack is full: the module pushes nothing, and pops none of the host's.
    const std::vector<std::string> full = groups_during([&] {
        for (GLint k = 1; k < gl.max_debug_group_depth; ++k)
            gl.PushDebugGroup(lc::detail::kGlDebugSourceApplication, 0, -1, "host");
        ASSERT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK) << log_.errors();
        gl.GetIntegerv(kDebugGroupStackDepth, &depth);
        for (GLint k = 1; k < gl.max_debug_group_depth; ++k) gl.PopDebugGroup();
    });
    EXPECT_EQ(depth, gl.max_debug_group_depth) << "the host's groups are all still there";
    EXPECT_EQ(std::count(full.begin(), full.end(), std::string("localcube lc_draw")), 0);
    EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
}

LC_INSTANTIATE_GL_TEST(DebugLabels);

}  // namespace
}  // namespace lc_test
