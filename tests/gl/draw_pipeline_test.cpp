// The draw pipeline's GL side: the uniform blocks go through buffers bound to
// the module's binding points, and those bindings are the host's again after
// the call (a host with its own uniform buffers bound loses nothing).
#include <GLES3/gl3.h>

#include "gl/gl_api.h"
#include "render/draw.h"
#include "shaders/uniform_blocks.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

using namespace lc::detail;

class DrawPipeline : public GlTest {
protected:
    struct Bindings {
        GLint generic = 0, buffer[8] = {};
        GLint64 start[8] = {}, size[8] = {};
        bool operator==(const Bindings& o) const {
            for (int i = 0; i < 8; ++i)
                if (buffer[i] != o.buffer[i] || start[i] != o.start[i] || size[i] != o.size[i]) return false;
            return generic == o.generic;
        }
    };
    Bindings bindings() const {
        Bindings b;
        gl_.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &b.generic);
        for (GLuint i = 0; i < 8; ++i) {
            gl_.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, i, &b.buffer[i]);
            gl_.GetInteger64i_v(GL_UNIFORM_BUFFER_START, i, &b.start[i]);
            gl_.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, i, &b.size[i]);
        }
        return b;
    }
    // The host's own uniform buffers: a range on every binding the module
    // uses, a whole buffer on one it does not, another on the generic point.
    void bind_host_buffers() {
        const char* missing = nullptr;
        ASSERT_TRUE(load_gl_api(lc_platform_get_proc_address, platform_, &gl_, &missing)) << missing;
        gl_.GenBuffers(3, host_);
        for (GLuint b : host_) {
            gl_.BindBuffer(GL_UNIFORM_BUFFER, b);
            gl_.BufferData(GL_UNIFORM_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
        }
        GLint alignment = 256;
        gl_.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
        for (GLuint i = 0; i < kBlockCount; ++i)
            gl_.BindBufferRange(GL_UNIFORM_BUFFER, i, host_[0], GLintptr(alignment) * (i % 4), 256);
        gl_.BindBufferBase(GL_UNIFORM_BUFFER, 7, host_[1]);
        gl_.BindBuffer(GL_UNIFORM_BUFFER, host_[2]);
    }
    void draw_sphere(MirrorSphere* scene) {
        ASSERT_EQ(create_mirror_sphere(ctx_, scene), LC_OK) << log_.errors();
        ASSERT_EQ(lc_draw(ctx_, &scene->draw), LC_OK) << log_.errors();
    }

    GlApi gl_;
    GLuint host_[3] = {};
};

TEST_P(DrawPipeline, TheHostsUniformBufferBindingsAreRestored) {
    ASSERT_TRUE(make_context());
    bind_host_buffers();
    const Bindings before = bindings();
    MirrorSphere scene;
    draw_sphere(&scene);
    EXPECT_TRUE(before == bindings());
    EXPECT_EQ(gl_.GetError(), GLenum(GL_NO_ERROR));
}

// Control: without the restore the module's buffers are left bound, so the
// comparison above can see a change.
TEST_P(DrawPipeline, WithoutRestoreTheModulesBlocksStayBound) {
    ASSERT_TRUE(make_context(LC_CONTEXT_SKIP_STATE_RESTORE));
    bind_host_buffers();
    const Bindings before = bindings();
    MirrorSphere scene;
    draw_sphere(&scene);
    const Bindings after = bindings();
    EXPECT_FALSE(before == after);
    EXPECT_NE(after.buffer[kBlockObject], GLint(host_[0])) << "the module's LcObject buffer";
    EXPECT_EQ(after.size[kBlockObject], 0) << "bound whole (glBindBufferBase)";
    EXPECT_EQ(after.buffer[7], GLint(host_[1])) << "a binding the module does not use is not touched";
}

LC_INSTANTIATE_GL_TEST(DrawPipeline);

}  // namespace
}  // namespace lc_test
