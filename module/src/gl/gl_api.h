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

// Whether program binaries can be got and given back: the entry points are
// there and the driver lists at least one format (GL_NUM_PROGRAM_BINARY_FORMATS).
bool has_program_binaries(const GlApi& gl);

}  // namespace lc::detail
