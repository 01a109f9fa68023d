// A host's own GL objects, as an engine with its own materials has them:
// a program whose stages take the module's GLSL library as a host does
// (lc_shader_library_source, after its own #version and precision), and
// its own vertex array and buffers of a mesh. Used by the tests of the
// correction in the host's shaders (host_shader_test.cpp, shadow_test.cpp).
#pragma once

#include <string>

#include "gl/gl_api.h"
#include "reference/reference.h"

namespace lc_test {

// Links "#version 300 es", highp, the library and `vertex` / `fragment` (the
// host's own text). Returns 0 after a test failure carrying the driver's log.
GLuint host_program(const lc::detail::GlApi& gl, const char* vertex, const char* fragment);

// `mesh` in the host's own layout: interleaved position and normal at
// locations 0 and 1, indexed.
struct HostMesh {
    GLuint vertex_array = 0;
    GLuint buffers[2] = {};  // vertices, indices
    GLsizei count = 0;       // indices

    HostMesh(const lc::detail::GlApi& gl, const lc_ref::Mesh& mesh);
    void draw(const lc::detail::GlApi& gl) const;  // binds its vertex array, leaves it bound
    void destroy(const lc::detail::GlApi& gl);
};

}  // namespace lc_test
