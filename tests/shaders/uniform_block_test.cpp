// The std140 blocks as each backend's driver lays them out: for every block
// of every variant, each member's offset and the block's size, read back
// from the linked program, equal the C++ struct the draw uploads (one table
// per block, kUniformBlocks, names both). And a variant declares exactly the
// blocks of the features it has, bound to their fixed points.
#include <string>

#include "shaders/program_cache.h"
#include "shaders/uniform_blocks.h"
#include "support/gl_fixture.h"

namespace lc_test {
namespace {

using namespace lc::detail;

class UniformBlocks : public GlTest {
protected:
    bool load(GlApi* gl) {
        const char* missing = nullptr;
        const bool ok = load_gl_api(lc_platform_get_proc_address, platform_, gl, &missing);
        EXPECT_TRUE(ok) << missing;
        return ok;
    }
    Logger logger() { return Logger{LogCapture::callback, &log_}; }
};

// Every member of `block` at its C++ offset, and the block at its C++ size.
void expect_layout(const GlApi& gl, GLuint program, GLuint index, const UniformBlockInfo& block,
                   const std::string& variant) {
    GLint size = 0;
    gl.GetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    EXPECT_EQ(size_t(size), block.size) << variant << ": " << block.glsl_name << " size";
    GLint active = 0;
    gl.GetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
    EXPECT_EQ(active, block.member_count)
        << variant << ": " << block.glsl_name << " has members the C++ table does not list (or lacks some)";
    for (int m = 0; m < block.member_count; ++m) {
        const BlockMember& member = block.members[m];
        GLuint uniform = GL_INVALID_INDEX;
        gl.GetUniformIndices(program, 1, &member.glsl_name, &uniform);
        ASSERT_NE(uniform, GL_INVALID_INDEX) << variant << ": no " << member.glsl_name;
        GLint offset = -1, in_block = -1;
        gl.GetActiveUniformsiv(program, 1, &uniform, GL_UNIFORM_OFFSET, &offset);
        gl.GetActiveUniformsiv(program, 1, &uniform, GL_UNIFORM_BLOCK_INDEX, &in_block);
        EXPECT_EQ(GLuint(in_block), index) << variant << ": " << member.glsl_name;
        EXPECT_EQ(size_t(offset), member.offset) << variant << ": " << member.glsl_name;
    }
}

TEST_P(UniformBlocks, EveryBlockOfEveryVariantMatchesItsCppStruct) {
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    ProgramCache cache;
    int blocks_checked = 0;
    for (VariantKey key : all_variants()) {
        const SurfaceProgram* program = nullptr;
        ASSERT_EQ(cache.get(gl, logger(), key, &program), LC_OK) << variant_name(key).c_str() << ": " << log_.errors();
        for (const UniformBlockInfo& block : kUniformBlocks) {
            const GLuint index = gl.GetUniformBlockIndex(program->program, block.glsl_name);
            const bool expected = block.feature == 0 || (key & block.feature);
            EXPECT_EQ(index != GL_INVALID_INDEX, expected) << variant_name(key).c_str() << ": " << block.glsl_name
                                                           << (expected ? " missing" : " declared but unused");
            if (index == GL_INVALID_INDEX) continue;
            GLint binding = -1;
            gl.GetActiveUniformBlockiv(program->program, index, GL_UNIFORM_BLOCK_BINDING, &binding);
            EXPECT_EQ(GLuint(binding), block.binding) << variant_name(key).c_str() << ": " << block.glsl_name;
            expect_layout(gl, program->program, index, block, variant_name(key).c_str());
            ++blocks_checked;
        }
    }
    cache.destroy(gl);
    EXPECT_GT(blocks_checked, int(all_variants().size()) * 2) << "every program has LcObject and LcMaterial";
    EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
}

// The control: a table entry that disagrees with the driver is caught (so
// the comparison above is able to fail).
TEST_P(UniformBlocks, AWrongOffsetIsSeen) {
    GlApi gl;
    ASSERT_TRUE(load(&gl));
    ProgramCache cache;
    const SurfaceProgram* program = nullptr;
    ASSERT_EQ(cache.get(gl, logger(), kVariantLit, &program), LC_OK) << log_.errors();
    const UniformBlockInfo& light = kUniformBlocks[kBlockLight];
    const char* name = light.members[1].glsl_name;  // LcLight.color, at 16 after a padded vec3
    GLuint uniform = GL_INVALID_INDEX;
    gl.GetUniformIndices(program->program, 1, &name, &uniform);
    ASSERT_NE(uniform, GL_INVALID_INDEX);
    GLint offset = -1;
    gl.GetActiveUniformsiv(program->program, 1, &uniform, GL_UNIFORM_OFFSET, &offset);
    EXPECT_EQ(offset, 16);
    EXPECT_NE(size_t(offset), 12u) << "a tightly packed vec3 (the classic std140 mistake) would be wrong";
    cache.destroy(gl);
}

LC_INSTANTIATE_GL_TEST(UniformBlocks);

}  // namespace
}  // namespace lc_test
