// Context loss as Android does it: the GL context and every object in it go
// away; after lc_context_restored() on a new context the same handles draw
// the same picture.
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

class ContextLoss : public GlTest {};

TEST_P(ContextLoss, HandlesSurviveAndDrawTheSameAfterRestore) {
    ASSERT_TRUE(make_context());
    MirrorSphere scene;
    ASSERT_EQ(create_mirror_sphere(ctx_, &scene, 32), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
    const std::vector<uint8_t> before = read_rgba8();
    uint32_t old_texture = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, scene.cubemap, &old_texture), LC_OK);

    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK) << "twice is harmless";
    // The GL context really goes: destroy it and start a new one.
    ASSERT_TRUE(replace_platform());
    log_.clear();
    EXPECT_EQ(lc_draw(ctx_, &scene.draw), LC_ERROR_CONTEXT_LOST);
    EXPECT_NE(log_.errors().find("lc_context_restored"), std::string::npos) << log_.errors();
    uint32_t lost_texture = 1;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, scene.cubemap, &lost_texture), LC_OK);
    EXPECT_EQ(lost_texture, 0u) << "no GL name while lost";

    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
    EXPECT_EQ(read_rgba8(), before);
}

// Solid glass's back-face target is the context's own GL object: forgotten
// with the context, made anew on the new one by the first draw that needs
// it, which draws the same picture. The mirror sphere drawn as solid glass
// through its own back faces.
TEST_P(ContextLoss, TheBackFaceTargetIsMadeAnewAfterRestore) {
    ASSERT_TRUE(make_context());
    MirrorSphere scene;
    ASSERT_EQ(create_mirror_sphere(ctx_, &scene, 32), LC_OK) << log_.errors();
    lc_draw_desc glass = scene.draw;
    glass.material.ior = 1.5f;
    glass.material.solid = LC_SOLID_BACK_FACES;
    glass.material.thickness = 2.0f;
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &glass), LC_OK) << log_.errors();
    const std::vector<uint8_t> before = read_rgba8();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &scene.draw), LC_OK) << log_.errors();
    EXPECT_NE(read_rgba8(), before) << "control: the mirror is another picture";

    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &glass), LC_OK) << log_.errors();
    EXPECT_EQ(read_rgba8(), before);
}

LC_INSTANTIATE_GL_TEST(ContextLoss);

}  // namespace
}  // namespace lc_test
