#include "support/module_room.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace lc_test {

void register_room(lc_context* ctx, const Room& room, ModuleRoom* out, int skip_wall) {
    const std::vector<lc_ref::Mesh> walls = room_walls(room);
    for (int w = 0; w < 6; ++w) {
        if (w == skip_wall) continue;  // an opening
        lc_mesh mesh;
        ASSERT_EQ(create_module_mesh(ctx, walls[size_t(w)], &mesh), LC_OK);
        const lc_ref::Texture t = wall_texture(w);
        lc_texture_desc texture_desc{};
        texture_desc.image = lc_image{t.width, t.height, t.rgba8.data()};
        texture_desc.clamp = 1;  // as the reference samples the walls
        lc_texture texture;
        ASSERT_EQ(lc_texture_create(ctx, &texture_desc, &texture), LC_OK);
        lc_bake_item item{};
        item.mesh = mesh;
        item.material.base_color[0] = item.material.base_color[1] = item.material.base_color[2] = 1.0f;
        item.material.base_texture = texture;
        out->meshes.push_back(mesh);
        out->textures.push_back(texture);
        out->items.push_back(item);
    }
}

std::vector<uint8_t> read_texture(const lc::detail::GlApi& gl, GLuint texture, uint32_t size, uint32_t levels) {
    std::vector<uint8_t> bytes;
    GLuint framebuffer = 0;
    gl.GenFramebuffers(1, &framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    for (uint32_t level = 0; level < levels; ++level) {
        const uint32_t s = std::max(1u, size >> level);
        for (int face = 0; face < 6; ++face) {
            gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face),
                                    texture, GLint(level));
            std::vector<uint8_t> texels(size_t(s) * s * 4);
            gl.ReadPixels(0, 0, GLsizei(s), GLsizei(s), GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            bytes.insert(bytes.end(), texels.begin(), texels.end());
        }
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteFramebuffers(1, &framebuffer);
    return bytes;
}

}  // namespace lc_test
