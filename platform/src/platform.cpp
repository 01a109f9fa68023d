// lc_platform_*: picks and starts a backend, then gives it an offscreen
// framebuffer and readback. GL calls go through the backend's loader.
#define GL_GLES_PROTOTYPES 0
#include <GLES3/gl3.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "backend.h"

namespace {

// The few GL functions the platform itself calls.
struct PlatformGl {
    PFNGLGETSTRINGPROC GetString;
    PFNGLGETSTRINGIPROC GetStringi;
    PFNGLGETINTEGERVPROC GetIntegerv;
    PFNGLGETERRORPROC GetError;
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
    PFNGLGENRENDERBUFFERSPROC GenRenderbuffers;
    PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers;
    PFNGLBINDRENDERBUFFERPROC BindRenderbuffer;
    PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus;
    PFNGLVIEWPORTPROC Viewport;
    PFNGLREADPIXELSPROC ReadPixels;
    PFNGLPIXELSTOREIPROC PixelStorei;
    PFNGLFINISHPROC Finish;
    PFNGLCLEARCOLORPROC ClearColor;
    PFNGLCLEARDEPTHFPROC ClearDepthf;
    PFNGLCLEARPROC Clear;
    PFNGLDEPTHMASKPROC DepthMask;
    PFNGLCOLORMASKPROC ColorMask;
    PFNGLDISABLEPROC Disable;
};

}  // namespace

struct lc_platform {
    lc_platform_backend backend = LC_PLATFORM_AUTO;
    std::unique_ptr<lc::platform::Backend> impl;
    PlatformGl gl{};
    uint32_t width = 0, height = 0;
    lc_platform_color_format color_format = LC_PLATFORM_COLOR_RGBA8;
    GLuint framebuffer = 0, color = 0, depth = 0;
    std::string renderer, version;
};

namespace {

const char* const kBackendNames[LC_PLATFORM_BACKEND_COUNT] = {"auto", "egl-surfaceless", "egl-device", "osmesa"};

void set_error(char* error, size_t size, const std::string& text) {
    if (error && size) std::snprintf(error, size, "%s", text.c_str());
}

bool load_gl(lc_platform* p, std::string* error) {
    bool ok = true;
#define LC_PLATFORM_GL(name)                                                                    \
    p->gl.name = reinterpret_cast<decltype(p->gl.name)>(p->impl->get_proc_address("gl" #name)); \
    ok = ok && p->gl.name;
    LC_PLATFORM_GL(GetString)
    LC_PLATFORM_GL(GetStringi)
    LC_PLATFORM_GL(GetIntegerv)
    LC_PLATFORM_GL(GetError)
    LC_PLATFORM_GL(GenFramebuffers)
    LC_PLATFORM_GL(DeleteFramebuffers)
    LC_PLATFORM_GL(BindFramebuffer)
    LC_PLATFORM_GL(GenRenderbuffers)
    LC_PLATFORM_GL(DeleteRenderbuffers)
    LC_PLATFORM_GL(BindRenderbuffer)
    LC_PLATFORM_GL(RenderbufferStorage)
    LC_PLATFORM_GL(FramebufferRenderbuffer)
    LC_PLATFORM_GL(CheckFramebufferStatus)
    LC_PLATFORM_GL(Viewport)
    LC_PLATFORM_GL(ReadPixels)
    LC_PLATFORM_GL(PixelStorei)
    LC_PLATFORM_GL(Finish)
    LC_PLATFORM_GL(ClearColor)
    LC_PLATFORM_GL(ClearDepthf)
    LC_PLATFORM_GL(Clear)
    LC_PLATFORM_GL(DepthMask)
    LC_PLATFORM_GL(ColorMask)
    LC_PLATFORM_GL(Disable)
#undef LC_PLATFORM_GL
    if (!ok) *error = std::string(kBackendNames[p->backend]) + ": a GL ES 3.0 framebuffer function is missing";
    return ok;
}

bool has_gl_extension(const PlatformGl& gl, const char* name) {
    GLint count = 0;
    gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const char* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e && std::strcmp(e, name) == 0) return true;
    }
    return false;
}

bool create_framebuffer(lc_platform* p, std::string* error) {
    const PlatformGl& gl = p->gl;
    const char* name = kBackendNames[p->backend];
    while (gl.GetError() != GL_NO_ERROR) {
    }
    gl.GenRenderbuffers(1, &p->color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, p->color);
    const bool float_color = p->color_format == LC_PLATFORM_COLOR_RGBA32F;
    gl.RenderbufferStorage(GL_RENDERBUFFER, float_color ? GL_RGBA32F : GL_RGBA8, GLsizei(p->width), GLsizei(p->height));
    gl.GenRenderbuffers(1, &p->depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, p->depth);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(p->width), GLsizei(p->height));
    gl.GenFramebuffers(1, &p->framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, p->framebuffer);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p->color);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, p->depth);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char text[160];
        std::snprintf(text, sizeof text, "%s: offscreen %s framebuffer is incomplete (status 0x%04x)%s", name,
                      float_color ? "RGBA32F" : "RGBA8", unsigned(status),
                      float_color ? "; EXT_color_buffer_float missing?" : "");
        *error = text;
        return false;
    }
    gl.Viewport(0, 0, GLsizei(p->width), GLsizei(p->height));
    return true;
}

std::unique_ptr<lc::platform::Backend> start(lc_platform_backend backend, const lc_platform_desc& d,
                                             bool explicit_choice, std::string* error) {
    switch (backend) {
        case LC_PLATFORM_EGL_SURFACELESS: return lc::platform::create_egl_surfaceless(error);
        case LC_PLATFORM_EGL_DEVICE: return lc::platform::create_egl_device(explicit_choice, error);
        case LC_PLATFORM_OSMESA: return lc::platform::create_osmesa(d.width, d.height, error);
        default: *error = "unknown backend"; return nullptr;
    }
}

// Starts one backend and readies its framebuffer; nullptr and *error on failure.
lc_platform* create_with(lc_platform_backend backend, const lc_platform_desc& d, bool explicit_choice,
                         std::string* error) {
    auto p = std::make_unique<lc_platform>();
    p->backend = backend;
    p->width = d.width;
    p->height = d.height;
    p->color_format = d.color_format;
    p->impl = start(backend, d, explicit_choice, error);
    if (!p->impl || !load_gl(p.get(), error)) return nullptr;
    const char* version = reinterpret_cast<const char*>(p->gl.GetString(GL_VERSION));
    const char* renderer = reinterpret_cast<const char*>(p->gl.GetString(GL_RENDERER));
    p->version = version ? version : "";
    p->renderer = renderer ? renderer : "";
    if (backend == LC_PLATFORM_OSMESA && !has_gl_extension(p->gl, "GL_ARB_ES3_compatibility")) {
        *error = "osmesa: GL_ARB_ES3_compatibility missing, so #version 300 es shaders would not compile (" +
                 p->version + ")";
        return nullptr;
    }
    if (!create_framebuffer(p.get(), error)) {
        lc_platform_destroy(p.release());
        return nullptr;
    }
    return p.release();
}

}  // namespace

extern "C" {

const char* lc_platform_backend_name(lc_platform_backend backend) {
    return unsigned(backend) < LC_PLATFORM_BACKEND_COUNT ? kBackendNames[backend] : "unknown";
}

int lc_platform_backend_from_name(const char* name, lc_platform_backend* out) {
    if (!name || !out) return 0;
    for (int i = 0; i < LC_PLATFORM_BACKEND_COUNT; ++i) {
        if (std::strcmp(name, kBackendNames[i]) == 0) {
            *out = lc_platform_backend(i);
            return 1;
        }
    }
    return 0;
}

lc_platform* lc_platform_create(const lc_platform_desc* desc, char* error, size_t error_size) {
    lc_platform_desc d = desc ? *desc : lc_platform_desc{};
    if (d.width == 0) d.width = 256;
    if (d.height == 0) d.height = 256;
    if (d.width > 16384 || d.height > 16384) {
        set_error(error, error_size, "lc_platform_create: size over 16384");
        return nullptr;
    }
    if (unsigned(d.color_format) > LC_PLATFORM_COLOR_RGBA32F || unsigned(d.backend) >= LC_PLATFORM_BACKEND_COUNT) {
        set_error(error, error_size, "lc_platform_create: unknown backend or colour format");
        return nullptr;
    }
    lc_platform_backend backend = d.backend;
    if (backend == LC_PLATFORM_AUTO) {
        const char* env = std::getenv("LC_PLATFORM");
        if (env && *env && !lc_platform_backend_from_name(env, &backend)) {
            set_error(error, error_size,
                      std::string("LC_PLATFORM=") + env + " is not one of auto, egl-surfaceless, egl-device, osmesa");
            return nullptr;
        }
    }
    std::string why;
    if (backend != LC_PLATFORM_AUTO) {
        lc_platform* p = create_with(backend, d, true, &why);
        if (!p) set_error(error, error_size, why);
        return p;
    }
    // auto: a hardware device first, then Mesa's surfaceless, then OSMesa.
    std::string reasons;
    for (lc_platform_backend candidate : {LC_PLATFORM_EGL_DEVICE, LC_PLATFORM_EGL_SURFACELESS, LC_PLATFORM_OSMESA}) {
        if (lc_platform* p = create_with(candidate, d, false, &why)) return p;
        reasons += (reasons.empty() ? "" : "; ") + why;
    }
    set_error(error, error_size, "no offscreen backend started: " + reasons);
    return nullptr;
}

void lc_platform_destroy(lc_platform* p) {
    if (!p) return;
    if (p->impl && p->gl.DeleteFramebuffers && p->impl->make_current()) {
        if (p->framebuffer) p->gl.DeleteFramebuffers(1, &p->framebuffer);
        if (p->color) p->gl.DeleteRenderbuffers(1, &p->color);
        if (p->depth) p->gl.DeleteRenderbuffers(1, &p->depth);
    }
    delete p;
}

int lc_platform_make_current(lc_platform* p) {
    if (!p || !p->impl->make_current()) return 0;
    p->gl.BindFramebuffer(GL_FRAMEBUFFER, p->framebuffer);
    p->gl.Viewport(0, 0, GLsizei(p->width), GLsizei(p->height));
    return 1;
}

void lc_platform_clear(lc_platform* p, float r, float g, float b, float a) {
    if (!p) return;
    const PlatformGl& gl = p->gl;
    gl.BindFramebuffer(GL_FRAMEBUFFER, p->framebuffer);
    gl.Disable(GL_SCISSOR_TEST);  // a clear is clipped by the scissor box
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.ClearColor(r, g, b, a);
    gl.ClearDepthf(1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

lc_platform_backend lc_platform_get_backend(const lc_platform* p) { return p ? p->backend : LC_PLATFORM_AUTO; }
const char* lc_platform_renderer(const lc_platform* p) { return p ? p->renderer.c_str() : ""; }
const char* lc_platform_gl_version(const lc_platform* p) { return p ? p->version.c_str() : ""; }
uint32_t lc_platform_framebuffer(const lc_platform* p) { return p ? p->framebuffer : 0; }
uint32_t lc_platform_width(const lc_platform* p) { return p ? p->width : 0; }
uint32_t lc_platform_height(const lc_platform* p) { return p ? p->height : 0; }

lc_gl_proc lc_platform_get_proc_address(void* user, const char* name) {
    lc_platform* p = static_cast<lc_platform*>(user);
    return p && name ? p->impl->get_proc_address(name) : nullptr;
}

}  // extern "C"

namespace {

// Reads the framebuffer as `type` into `out` (4 components per pixel),
// restoring the read binding and pack alignment, then flips it top-down.
template <typename T>
int read_pixels(lc_platform* p, GLenum type, T* out) {
    const PlatformGl& gl = p->gl;
    GLint read_framebuffer = 0, alignment = 4;
    gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer);
    gl.GetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    gl.Finish();
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, p->framebuffer);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    while (gl.GetError() != GL_NO_ERROR) {
    }
    gl.ReadPixels(0, 0, GLsizei(p->width), GLsizei(p->height), GL_RGBA, type, out);
    const bool ok = gl.GetError() == GL_NO_ERROR;
    gl.PixelStorei(GL_PACK_ALIGNMENT, alignment);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_framebuffer));
    const size_t row = size_t(p->width) * 4;
    std::vector<T> swap(row);
    for (uint32_t y = 0; y < p->height / 2; ++y) {
        T* a = out + size_t(y) * row;
        T* b = out + size_t(p->height - 1 - y) * row;
        std::memcpy(swap.data(), a, row * sizeof(T));
        std::memcpy(a, b, row * sizeof(T));
        std::memcpy(b, swap.data(), row * sizeof(T));
    }
    return ok ? 1 : 0;
}

}  // namespace

extern "C" int lc_platform_read_rgba8(lc_platform* p, uint8_t* rgba8) {
    if (!p || !rgba8 || p->color_format != LC_PLATFORM_COLOR_RGBA8) return 0;
    return read_pixels(p, GL_UNSIGNED_BYTE, rgba8);
}

extern "C" int lc_platform_read_rgba32f(lc_platform* p, float* rgba32f) {
    if (!p || !rgba32f || p->color_format != LC_PLATFORM_COLOR_RGBA32F) return 0;
    return read_pixels(p, GL_FLOAT, rgba32f);
}
