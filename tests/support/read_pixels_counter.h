// Counts the glReadPixels calls made through a module context's GL table:
// while a counter lives, the table's entry is a counting one, so a test can
// hold a call to "no read-back" (and show, by reading back itself, that the
// counter counts).
#pragma once

#include "core/context.h"

namespace lc_test {

class ReadPixelsCounter {
public:
    explicit ReadPixelsCounter(lc_context* ctx) : ctx_(ctx) {
        real() = ctx->gl.ReadPixels;
        count() = 0;
        ctx->gl.ReadPixels = counting;
    }
    ~ReadPixelsCounter() { ctx_->gl.ReadPixels = real(); }
    ReadPixelsCounter(const ReadPixelsCounter&) = delete;
    ReadPixelsCounter& operator=(const ReadPixelsCounter&) = delete;

    // Calls since the counter was made.
    int calls() const { return count(); }

private:
    // One counter at a time: a GL entry point carries no user pointer.
    static int& count() {
        static int calls = 0;
        return calls;
    }
    static PFNGLREADPIXELSPROC& real() {
        static PFNGLREADPIXELSPROC entry = nullptr;
        return entry;
    }
    static void GL_APIENTRY counting(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* out) {
        ++count();
        real()(x, y, w, h, format, type, out);
    }

    lc_context* ctx_;
};

}  // namespace lc_test
