// The host example's renderer (examples/host_shader/host_renderer.h) in a
// GL test: made on the fixture's platform, and a reference mesh drawn
// through it. Header-only: only the suites that link host_renderer use it.
#pragma once

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>

#include "host_renderer.h"
#include "localcube/platform.h"
#include "reference/reference.h"

namespace lc_test {

class ExampleRenderer {
public:
    // Loads GL from `platform` and compiles the example's stages; "" or why not.
    std::string init(lc_platform* platform) {
        char error[512] = "";
        return hs_renderer_init(&renderer_, lc_platform_get_proc_address, platform, HS_SHADER_DIR, error, sizeof error)
                   ? error
                   : "";
    }
    // Deletes its GL objects: call it while the context lives (the
    // fixture's TearDown, before the base's).
    void destroy() { hs_renderer_destroy(&renderer_); }

    const hs_gl& gl() const { return renderer_.gl; }

    // Uploads `surface` as the host's mesh, draws it, and deletes it.
    void draw(lc_context* ctx, const lc_ref::Mesh& surface, const hs_material& material, const hs_view& view,
              lc_probe probe, GLuint probe_cubemap) {
        const hs_mesh_data data{glm::value_ptr(surface.positions[0]),
                                glm::value_ptr(surface.normals[0]),
                                nullptr,
                                uint32_t(surface.positions.size()),
                                surface.indices.data(),
                                uint32_t(surface.indices.size())};
        hs_mesh mesh{};
        EXPECT_EQ(hs_mesh_create(&renderer_, &data, &mesh), 0);
        EXPECT_EQ(hs_draw(&renderer_, ctx, &mesh, nullptr, &material, &view, probe, probe_cubemap), LC_OK);
        hs_mesh_destroy(&renderer_, &mesh);
        EXPECT_EQ(renderer_.gl.GetError(), GLenum(GL_NO_ERROR));
    }

private:
    hs_renderer renderer_{};
};

}  // namespace lc_test
