// The GL function table of one context, loaded through the host's loader.
#pragma once

#include <GLES3/gl3.h>

#include "localcube/localcube.h"

namespace lc::detail {

// Desktop-only enums the module needs when it runs on a core profile.
constexpr GLenum kGlTextureCubeMapSeamless = 0x884F;

struct GlApi {
#define LC_GL_FUNCTION(type, name) type name = nullptr;
#include "gl/gl_functions.h"
#undef LC_GL_FUNCTION

    // Optional: program binaries (core in ES 3.0 and desktop 4.1, an extension
    // before that); null where the loader has none. has_program_binaries()
    // says whether they can be used.
    PFNGLGETPROGRAMBINARYPROC GetProgramBinary = nullptr;
    PFNGLPROGRAMBINARYPROC ProgramBinary = nullptr;
    PFNGLPROGRAMPARAMETERIPROC ProgramParameteri = nullptr;

    // Optional: KHR_debug's object labels and debug groups (core in ES 3.2
    // and desktop 4.3, GL_KHR_debug before); null where the context has
    // neither. A frame capture then shows the module's objects and calls by name.
    using ObjectLabelFn = void(GL_APIENTRYP)(GLenum identifier, GLuint name, GLsizei length, const GLchar* label);
    using PushDebugGroupFn = void(GL_APIENTRYP)(GLenum source, GLuint id, GLsizei length, const GLchar* message);
    using PopDebugGroupFn = void(GL_APIENTRYP)();
    ObjectLabelFn ObjectLabel = nullptr;
    PushDebugGroupFn PushDebugGroup = nullptr;
    PopDebugGroupFn PopDebugGroup = nullptr;
    GLint max_debug_group_depth = 0;

    bool is_gles = true;  // false on a desktop core profile (OSMesa, desktop hosts)
    int major = 0;
    int minor = 0;
};

// Loads every entry point. On failure returns false and sets *missing to the
// first name the loader could not find (or "GL version" when the context is
// older than ES 3.0 / desktop 3.3).
bool load_gl_api(lc_get_proc_address_fn loader, void* user, GlApi* api, const char** missing);

// Whether the current context lists the extension (glGetStringi).
bool has_gl_extension(const GlApi& gl, const char* name);

// KHR_debug's enums (the same values in ES 3.2, desktop 4.3 and the extension).
constexpr GLenum kGlDebugLabelBuffer = 0x82E0, kGlDebugLabelShader = 0x82E1, kGlDebugLabelProgram = 0x82E2,
                 kGlDebugLabelVertexArray = 0x8074, kGlDebugSourceApplication = 0x824A,
                 kGlDebugGroupStackDepth = 0x826D, kGlMaxDebugGroupStackDepth = 0x826C;

// Names an existing GL object "localcube <what>" for frame captures and
// debug messages, where KHR_debug is there; nothing otherwise. `identifier`:
// GL_TEXTURE, GL_FRAMEBUFFER, GL_RENDERBUFFER or a kGlDebugLabel* value.
void label_gl_object(const GlApi& gl, GLenum identifier, GLuint name, const char* what, const char* label = nullptr);

// Whether program binaries can be got and given back: the entry points are
// there and the driver lists at least one format (GL_NUM_PROGRAM_BINARY_FORMATS).
bool has_program_binaries(const GlApi& gl);

}  // namespace lc::detail
