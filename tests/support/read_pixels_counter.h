// Counts the glReadPixels calls made through a module context's GL table:
// while a counter lives, the table's entry is a counting one, so a test can
// hold a call to "no read-back" (and show, by reading back itself, that the
// counter counts).
#pragma once

#include "support/gl_entry_hook.h"

namespace lc_test {

class ReadPixelsCounter {
public:
    explicit ReadPixelsCounter(lc_context* ctx) : hook_(ctx, counting) {}

    // Calls since the counter was made.
    int calls() const { return Hook::counter(); }

private:
    using Hook = GlEntryHook<&lc::detail::GlApi::ReadPixels>;
    static void GL_APIENTRY counting(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* out) {
        ++Hook::counter();
        Hook::real()(x, y, w, h, format, type, out);
    }

    Hook hook_;
};

}  // namespace lc_test
