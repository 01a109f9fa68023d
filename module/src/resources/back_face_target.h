// The context's target for solid glass's back-face pass (LC_SOLID_BACK_FACES,
// render/back_faces.h): one, grown or shrunk to the viewport of the draw that
// needs it; no GL objects until the first such draw.
#pragma once

#include "gl/gl_api.h"

namespace lc::detail {

struct BackFaceTarget {
    GLuint framebuffer = 0;
    GLuint texture = 0;  // RGBA32UI: the nearest back face's outward normal and NDC depth, as float bits
    GLuint depth = 0;    // a depth renderbuffer for the pass's own depth test
    int width = 0, height = 0;

    void destroy_gl(const GlApi& gl) {
        if (framebuffer) gl.DeleteFramebuffers(1, &framebuffer);
        if (texture) gl.DeleteTextures(1, &texture);
        if (depth) gl.DeleteRenderbuffers(1, &depth);
        forget_gl();
    }
    void forget_gl() { *this = {}; }
};

}  // namespace lc::detail
