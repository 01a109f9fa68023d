#include "gl/gl_api.h"

#include <cstdio>
#include <cstring>

namespace lc::detail {

namespace {

// "OpenGL ES 3.2 Mesa 22.3.6" or "4.5 (Core Profile) Mesa 22.3.6".
void parse_version(const char* text, GlApi* api) {
    const char* es_prefix = "OpenGL ES ";
    api->is_gles = std::strncmp(text, es_prefix, std::strlen(es_prefix)) == 0;
    if (api->is_gles) text += std::strlen(es_prefix);
    if (std::sscanf(text, "%d.%d", &api->major, &api->minor) != 2) api->major = api->minor = 0;
}

// KHR_debug's labels and groups, where the context has them: core in ES 3.2
// and desktop 4.3 (no suffix), else the extension (a KHR suffix on ES only).
void load_debug_functions(lc_get_proc_address_fn loader, void* user, GlApi* api) {
    const int version = api->major * 10 + api->minor;
    const bool core = api->is_gles ? version >= 32 : version >= 43;
    if (!core && !has_gl_extension(*api, "GL_KHR_debug")) return;
    const char* suffix = core || !api->is_gles ? "" : "KHR";
    auto get = [&](const char* name) {
        char suffixed[64];
        std::snprintf(suffixed, sizeof suffixed, "%s%s", name, suffix);
        return loader(user, suffixed);
    };
    api->ObjectLabel = reinterpret_cast<GlApi::ObjectLabelFn>(get("glObjectLabel"));
    api->PushDebugGroup = reinterpret_cast<GlApi::PushDebugGroupFn>(get("glPushDebugGroup"));
    api->PopDebugGroup = reinterpret_cast<GlApi::PopDebugGroupFn>(get("glPopDebugGroup"));
    if (!api->PushDebugGroup || !api->PopDebugGroup) api->PushDebugGroup = nullptr, api->PopDebugGroup = nullptr;
    if (api->PushDebugGroup) api->GetIntegerv(kGlMaxDebugGroupStackDepth, &api->max_debug_group_depth);
}

}  // namespace

bool load_gl_api(lc_get_proc_address_fn loader, void* user, GlApi* api, const char** missing) {
    GlApi loaded;
#define LC_GL_FUNCTION(type, name)                                  \
    loaded.name = reinterpret_cast<type>(loader(user, "gl" #name)); \
    if (!loaded.name) {                                             \
        *missing = "gl" #name;                                      \
        return false;                                               \
    }
#include "gl/gl_functions.h"
#undef LC_GL_FUNCTION
    loaded.GetProgramBinary = reinterpret_cast<PFNGLGETPROGRAMBINARYPROC>(loader(user, "glGetProgramBinary"));
    loaded.ProgramBinary = reinterpret_cast<PFNGLPROGRAMBINARYPROC>(loader(user, "glProgramBinary"));
    loaded.ProgramParameteri = reinterpret_cast<PFNGLPROGRAMPARAMETERIPROC>(loader(user, "glProgramParameteri"));

    const char* version = reinterpret_cast<const char*>(loaded.GetString(GL_VERSION));
    if (!version) {
        *missing = "GL version (glGetString(GL_VERSION) returned NULL: no current context?)";
        return false;
    }
    parse_version(version, &loaded);
    const int needed_major = 3, needed_minor = loaded.is_gles ? 0 : 3;
    if (loaded.major * 10 + loaded.minor < needed_major * 10 + needed_minor) {
        *missing = loaded.is_gles ? "GL version (need OpenGL ES 3.0)" : "GL version (need desktop core 3.3)";
        return false;
    }
    load_debug_functions(loader, user, &loaded);
    *api = loaded;
    return true;
}

bool has_gl_extension(const GlApi& gl, const char* name) {
    GLint count = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const char* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e && std::strcmp(e, name) == 0) return true;
    }
    return false;
}

void label_gl_object(const GlApi& gl, GLenum identifier, GLuint name, const char* what, const char* label) {
    if (!gl.ObjectLabel || !name) return;
    // GL_MAX_LABEL_LENGTH is at least 256: longer labels are cut, never allocated.
    char text[256];
    const int length = label ? std::snprintf(text, sizeof text, "localcube %s '%s'", what, label)
                             : std::snprintf(text, sizeof text, "localcube %s", what);
    if (length > 0) gl.ObjectLabel(identifier, name, -1, text);
}

bool has_program_binaries(const GlApi& gl) {
    if (!gl.GetProgramBinary || !gl.ProgramBinary || !gl.ProgramParameteri) return false;
    GLint formats = 0;
    gl.GetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
    return formats > 0;
}

}  // namespace lc::detail
