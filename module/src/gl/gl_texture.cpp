#include "gl/gl_texture.h"

namespace lc::detail {

bool drain_out_of_memory(const GlApi& gl) {
    bool oom = false;
    for (GLenum error; (error = gl.GetError()) != GL_NO_ERROR;) oom |= error == GL_OUT_OF_MEMORY;
    return oom;
}

}  // namespace lc::detail
