// The host's view: set sentinel values on every piece of state the header
// lists, call every GL-touching entry point, and find every value unchanged.
#include <GLES3/gl3.h>

#include <cstring>
#include <filesystem>

#include "gl/gl_api.h"
#include "shaders/program_cache.h"
#include "support/gl_fixture.h"
#include "support/images.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

// GL calls the test needs beyond the module's table, to set host state.
struct HostGl {
    PFNGLGENSAMPLERSPROC GenSamplers;
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
    PFNGLSCISSORPROC Scissor;
    PFNGLDELETESAMPLERSPROC DeleteSamplers;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers;
};

// Every value of the list in localcube.h "The host's GL state".
struct StateSnapshot {
    GLint ints[64] = {};
    GLboolean bools[16] = {};
    GLfloat floats[2] = {};
    int n_ints = 0, n_bools = 0;

    static StateSnapshot take(const lc::detail::GlApi& gl) {
        StateSnapshot s;
        auto get = [&](GLenum name) { gl.GetIntegerv(name, &s.ints[s.n_ints++]); };
        auto enabled = [&](GLenum cap) { s.bools[s.n_bools++] = gl.IsEnabled(cap); };
        get(GL_CURRENT_PROGRAM);
        get(GL_VERTEX_ARRAY_BINDING);
        get(GL_ARRAY_BUFFER_BINDING);
        get(GL_ACTIVE_TEXTURE);
        GLint active = 0;
        gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
        for (int unit = 0; unit < LC_MAX_TEXTURE_UNITS; ++unit) {
            gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            get(GL_TEXTURE_BINDING_2D);
            get(GL_TEXTURE_BINDING_CUBE_MAP);
            get(GL_SAMPLER_BINDING);
        }
        gl.ActiveTexture(GLenum(active));
        get(GL_DRAW_FRAMEBUFFER_BINDING);
        get(GL_READ_FRAMEBUFFER_BINDING);
        for (int i = 0; i < 4; ++i) s.ints[s.n_ints + i] = 0;
        gl.GetIntegerv(GL_VIEWPORT, &s.ints[s.n_ints]);
        s.n_ints += 4;
        enabled(GL_DEPTH_TEST);
        get(GL_DEPTH_FUNC);
        gl.GetBooleanv(GL_DEPTH_WRITEMASK, &s.bools[s.n_bools++]);
        enabled(GL_BLEND);
        enabled(GL_CULL_FACE);
        get(GL_CULL_FACE_MODE);
        get(GL_FRONT_FACE);
        enabled(GL_POLYGON_OFFSET_FILL);
        gl.GetFloatv(GL_POLYGON_OFFSET_FACTOR, &s.floats[0]);
        gl.GetFloatv(GL_POLYGON_OFFSET_UNITS, &s.floats[1]);
        enabled(GL_STENCIL_TEST);
        enabled(GL_SCISSOR_TEST);
        gl.GetBooleanv(GL_COLOR_WRITEMASK, &s.bools[s.n_bools]);
        s.n_bools += 4;
        if (!gl.is_gles) enabled(lc::detail::kGlTextureCubeMapSeamless);
        for (GLenum p : {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                         GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                         GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES, GL_PIXEL_PACK_BUFFER_BINDING,
                         GL_PIXEL_UNPACK_BUFFER_BINDING})
            get(p);
        return s;
    }
    bool operator==(const StateSnapshot& o) const {
        return n_ints == o.n_ints && n_bools == o.n_bools && !std::memcmp(ints, o.ints, sizeof ints) &&
               !std::memcmp(bools, o.bools, sizeof bools) && !std::memcmp(floats, o.floats, sizeof floats);
    }
    std::string differences(const StateSnapshot& o) const {
        std::string text;
        for (int i = 0; i < n_ints; ++i)
            if (ints[i] != o.ints[i])
                text += "int #" + std::to_string(i) + ": " + std::to_string(ints[i]) + " -> " + std::to_string(o.ints[i]) + "\n";
        for (int i = 0; i < n_bools; ++i)
            if (bools[i] != o.bools[i]) text += "bool #" + std::to_string(i) + " changed\n";
        for (int i = 0; i < 2; ++i)
            if (floats[i] != o.floats[i]) text += "polygon offset #" + std::to_string(i) + " changed\n";
        return text;
    }
};

class HostGlState : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        const char* missing = nullptr;
        ASSERT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl_, &missing)) << missing;
#define LC_HOST_GL(name) host_.name = reinterpret_cast<decltype(host_.name)>(lc_platform_get_proc_address(platform_, "gl" #name))
        LC_HOST_GL(GenSamplers);
        LC_HOST_GL(GenFramebuffers);
        LC_HOST_GL(Scissor);
        LC_HOST_GL(DeleteSamplers);
        LC_HOST_GL(DeleteFramebuffers);
#undef LC_HOST_GL
    }

    // Odd values everywhere, each different from what the module sets.
    void set_sentinel_state() {
        const lc::detail::GlApi& gl = gl_;
        const std::string vs = "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n";
        const std::string fs = "#version 300 es\nprecision mediump float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n";
        lc::detail::Logger quiet;
        program_ = lc::detail::link_program(gl, quiet, "host", vs, fs);
        gl.UseProgram(program_);
        gl.GenVertexArrays(1, &vao_);
        gl.BindVertexArray(vao_);
        gl.GenBuffers(4, buffers_);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[1]);
        gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers_[2]);
        gl.GenTextures(8, textures_);
        host_.GenSamplers(4, samplers_);
        for (int unit = 0; unit < LC_MAX_TEXTURE_UNITS; ++unit) {
            gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            gl.BindTexture(GL_TEXTURE_2D, textures_[unit]);
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, textures_[4 + unit]);
            gl.BindSampler(GLuint(unit), samplers_[unit]);
        }
        gl.ActiveTexture(GL_TEXTURE2);
        host_.GenFramebuffers(1, &framebuffer_);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);  // draw stays on the platform's
        gl.Viewport(3, 5, 40, 50);
        gl.Disable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_GREATER);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_BLEND);
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_FRONT);
        gl.FrontFace(GL_CW);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.5f, 3.0f);
        gl.Enable(GL_STENCIL_TEST);
        gl.Enable(GL_SCISSOR_TEST);
        host_.Scissor(1, 2, 3, 4);
        gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        if (!gl.is_gles) gl.Disable(lc::detail::kGlTextureCubeMapSeamless);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
        gl.PixelStorei(GL_PACK_ROW_LENGTH, 7);
        gl.PixelStorei(GL_PACK_SKIP_ROWS, 1);
        gl.PixelStorei(GL_PACK_SKIP_PIXELS, 2);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
        gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 5);
        gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 3);
        gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
        gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9);
        gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 2);
    }

    void TearDown() override {
        if (platform_ && program_) {
            gl_.DeleteProgram(program_);
            gl_.DeleteVertexArrays(1, &vao_);
            gl_.DeleteBuffers(4, buffers_);
            gl_.DeleteTextures(8, textures_);
            host_.DeleteSamplers(4, samplers_);
            host_.DeleteFramebuffers(1, &framebuffer_);
        }
        GlTest::TearDown();
    }

    // Every public entry point that touches GL, each once, and lc_draw with
    // the variant that binds the most (base texture, box probe, refraction,
    // cubemap shadows and a shadow map).
    void call_every_gl_entry_point() {
        MirrorSphere scene;
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene, 8), LC_OK) << log_.errors();
        ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
        scene.draw.material.reflectivity = 0.0f;
        ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();

        const std::vector<uint8_t> texel(8 * 8 * 4, 200);
        lc_texture_desc texture_desc{};
        texture_desc.image = lc_image{8, 8, texel.data()};
        texture_desc.mips = LC_MIPS_GENERATE;
        lc_texture texture;
        ASSERT_EQ(lc_texture_create(ctx_, &texture_desc, &texture), LC_OK) << log_.errors();
        const std::vector<std::string> paths = write_face_files();
        lc_cubemap_file_desc file_desc{};
        for (int f = 0; f < 6; ++f) file_desc.face_paths[f] = paths[size_t(f)].c_str();
        lc_cubemap loaded;
        ASSERT_EQ(lc_cubemap_load(ctx_, &file_desc, &loaded), LC_OK) << log_.errors();
        lc_probe_desc box{};
        box.cubemap = loaded;
        box.proxy = LC_PROXY_BOX;
        for (int i = 0; i < 3; ++i) {
            box.box_min[i] = -4.0f;
            box.box_max[i] = 4.0f;
        }
        lc_probe probe;
        ASSERT_EQ(lc_probe_create(ctx_, &box, &probe), LC_OK) << log_.errors();
        lc_draw_desc rich = scene.draw;
        rich.material.base_texture = texture;
        rich.material.environment = probe;
        rich.material.reflectivity = 0.5f;
        rich.material.ior = 1.33f;
        ASSERT_EQ(lc_draw(ctx_, &rich), LC_OK) << log_.errors();
        // A light with both kinds of shadow: its depth pass, then the draw
        // that binds all four texture units.
        lc_light_desc light_desc{};
        light_desc.position[0] = light_desc.position[1] = light_desc.position[2] = 10.0f;
        light_desc.shadow_probe = probe;
        light_desc.shadow_map_size = 64;
        lc_light light;
        ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors();
        lc_shadow_caster caster{};
        caster.mesh = scene.mesh;
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
        rich.light = light;
        ASSERT_EQ(lc_draw(ctx_, &rich), LC_OK) << log_.errors();
        light_desc.shadow_map_size = 32;
        ASSERT_EQ(lc_light_update(ctx_, light, &light_desc), LC_OK) << log_.errors();
        ASSERT_EQ(lc_light_destroy(ctx_, light), LC_OK);
        // A bake whose host callback leaves odd state of its own behind.
        lc_bake_item item{};
        item.mesh = scene.mesh;
        lc_bake_desc bake{};
        bake.size = 16;
        bake.items = &item;
        bake.item_count = 1;
        bake.draw_user = &gl_;
        bake.draw_face = [](lc_cube_face, const float*, const float*, void* user) {
            const lc::detail::GlApi& gl = *static_cast<const lc::detail::GlApi*>(user);
            gl.Enable(GL_BLEND);
            gl.Viewport(0, 0, 1, 1);
            gl.UseProgram(0);
        };
        lc_cubemap baked;
        ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked), LC_OK) << log_.errors();
        ASSERT_EQ(lc_cubemap_destroy(ctx_, baked), LC_OK);
        ASSERT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
        ASSERT_EQ(lc_cubemap_destroy(ctx_, loaded), LC_OK);
        ASSERT_EQ(lc_texture_destroy(ctx_, texture), LC_OK);
        ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
        ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
        ASSERT_EQ(lc_mesh_destroy(ctx_, scene.mesh), LC_OK);
        ASSERT_EQ(lc_cubemap_destroy(ctx_, scene.cubemap), LC_OK);
    }

    // Six 4x4 PNG faces for lc_cubemap_load.
    std::vector<std::string> write_face_files() {
        const std::filesystem::path folder = std::filesystem::path(LC_TEST_OUTPUT_DIR) / current_test_file_name();
        std::filesystem::create_directories(folder);
        std::vector<std::string> paths;
        const std::vector<uint8_t> texels(4 * 4 * 4, 128);
        for (int f = 0; f < 6; ++f) {
            paths.push_back((folder / ("face" + std::to_string(f) + ".png")).string());
            lc_platform_write_png(paths.back().c_str(), 4, 4, texels.data());
        }
        return paths;
    }

    lc::detail::GlApi gl_;
    HostGl host_{};
    GLuint program_ = 0, vao_ = 0, buffers_[4] = {}, textures_[8] = {}, samplers_[4] = {}, framebuffer_ = 0;
};

TEST_P(HostGlState, EveryListedStateIsRestored) {
    ASSERT_TRUE(make_context());
    set_sentinel_state();
    const StateSnapshot before = StateSnapshot::take(gl_);
    call_every_gl_entry_point();
    const StateSnapshot after = StateSnapshot::take(gl_);
    EXPECT_TRUE(before == after) << before.differences(after);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << "GL errors under the host's odd state: " << log_.errors();
}

// Control: with the opt-out flag the same calls do change the state, so the
// snapshot comparison above can see a change.
TEST_P(HostGlState, SkipRestoreFlagLeavesTheModulesState) {
    ASSERT_TRUE(make_context(LC_CONTEXT_SKIP_STATE_RESTORE));
    set_sentinel_state();
    const StateSnapshot before = StateSnapshot::take(gl_);
    call_every_gl_entry_point();
    const StateSnapshot after = StateSnapshot::take(gl_);
    EXPECT_FALSE(before == after);
    GLint program = 0;
    gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program);
    EXPECT_NE(GLuint(program), program_) << "lc_draw's program stays bound";
}

LC_INSTANTIATE_GL_TEST(HostGlState);

}  // namespace
}  // namespace lc_test
