// EGL backends: surfaceless (Mesa) and device (a GPU without a display).
// libEGL is opened at run time; both share the context setup below.
#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <vector>

#include "backend.h"

namespace lc::platform {

namespace {

struct EglLibrary {
    void* handle = nullptr;
    PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
    PFNEGLQUERYSTRINGPROC QueryString = nullptr;
    PFNEGLGETERRORPROC GetError = nullptr;
    PFNEGLINITIALIZEPROC Initialize = nullptr;
    PFNEGLBINDAPIPROC BindAPI = nullptr;
    PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
    PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
    PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
    PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
    PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;
    PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceStringEXT = nullptr;

    // No dlclose: the driver stays loaded for the life of the process. Mesa
    // is not made to be unloaded, and leak reports need its symbols.
    bool open(const char* backend, std::string* error) {
        handle = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            *error = std::string(backend) + ": cannot open libEGL.so.1 (" + dlerror() + ")";
            return false;
        }
        GetProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(handle, "eglGetProcAddress"));
        if (!GetProcAddress) {
            *error = std::string(backend) + ": libEGL.so.1 has no eglGetProcAddress";
            return false;
        }
#define LC_EGL_LOAD(name) name = reinterpret_cast<decltype(name)>(GetProcAddress("egl" #name))
        LC_EGL_LOAD(QueryString);
        LC_EGL_LOAD(GetError);
        LC_EGL_LOAD(Initialize);
        LC_EGL_LOAD(BindAPI);
        LC_EGL_LOAD(ChooseConfig);
        LC_EGL_LOAD(CreateContext);
        LC_EGL_LOAD(DestroyContext);
        LC_EGL_LOAD(MakeCurrent);
        LC_EGL_LOAD(GetPlatformDisplayEXT);
        LC_EGL_LOAD(QueryDevicesEXT);
        LC_EGL_LOAD(QueryDeviceStringEXT);
#undef LC_EGL_LOAD
        if (!QueryString || !GetError || !Initialize || !BindAPI || !ChooseConfig || !CreateContext ||
            !DestroyContext || !MakeCurrent) {
            *error = std::string(backend) + ": libEGL.so.1 lacks an EGL 1.4 core function";
            return false;
        }
        return true;
    }
};

bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string hex(EGLint value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04x", unsigned(value));
    return text;
}

class EglBackend final : public Backend {
public:
    std::unique_ptr<EglLibrary> egl;
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;

    ~EglBackend() override { release(); }

    // The display is left initialized: an EGLDisplay is one per process and
    // platform, shared with anyone else in the process who opened it, so
    // eglTerminate here could pull it from under them (and Mesa would unload
    // its driver, hiding its symbols from leak reports).
    void release() {
        if (display != EGL_NO_DISPLAY) {
            egl->MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context != EGL_NO_CONTEXT) egl->DestroyContext(display, context);
        }
        display = EGL_NO_DISPLAY;
        context = EGL_NO_CONTEXT;
    }
    bool make_current() override { return egl->MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context); }
    lc_gl_proc get_proc_address(const char* name) override {
        return reinterpret_cast<lc_gl_proc>(egl->GetProcAddress(name));
    }

    // Initializes `display` and makes a current GLES 3 context on it, with no surface.
    bool start(const char* backend, std::string* error) {
        EGLint major = 0, minor = 0;
        if (!egl->Initialize(display, &major, &minor)) {
            *error = std::string(backend) + ": eglInitialize failed (EGL error " + hex(egl->GetError()) + ")";
            display = EGL_NO_DISPLAY;
            return false;
        }
        if (!has_extension(egl->QueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
            *error = std::string(backend) + ": EGL_KHR_surfaceless_context not supported by this display";
            return false;
        }
        if (!egl->BindAPI(EGL_OPENGL_ES_API)) {
            *error = std::string(backend) + ": eglBindAPI(EGL_OPENGL_ES_API) failed";
            return false;
        }
        // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT; 0 accepts configs with no surface at all.
        const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!egl->ChooseConfig(display, config_attributes, &config, 1, &count) || count == 0) {
            *error = std::string(backend) + ": no EGL config renders OpenGL ES 3";
            return false;
        }
        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
        context = egl->CreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
        if (context == EGL_NO_CONTEXT) {
            *error = std::string(backend) + ": eglCreateContext for OpenGL ES 3.0 failed (EGL error " +
                     hex(egl->GetError()) + ")";
            return false;
        }
        if (!make_current()) {
            *error = std::string(backend) + ": eglMakeCurrent failed (EGL error " + hex(egl->GetError()) + ")";
            return false;
        }
        return true;
    }
};

// Opens libEGL and checks the client extensions a platform display needs.
std::unique_ptr<EglBackend> open_egl(const char* backend, const char* platform_extension, std::string* error) {
    auto b = std::make_unique<EglBackend>();
    b->egl = std::make_unique<EglLibrary>();
    if (!b->egl->open(backend, error)) return nullptr;
    const char* client = b->egl->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_EXT_platform_base") || !b->egl->GetPlatformDisplayEXT) {
        *error = std::string(backend) + ": EGL_EXT_platform_base not supported by this EGL";
        return nullptr;
    }
    if (!has_extension(client, platform_extension)) {
        *error = std::string(backend) + ": " + platform_extension + " not supported by this EGL";
        return nullptr;
    }
    return b;
}

}  // namespace

std::unique_ptr<Backend> create_egl_surfaceless(std::string* error) {
    const char* name = "egl-surfaceless";
    auto b = open_egl(name, "EGL_MESA_platform_surfaceless", error);
    if (!b) return nullptr;
    b->display = b->egl->GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (b->display == EGL_NO_DISPLAY) {
        *error = std::string(name) + ": no surfaceless display (EGL error " + hex(b->egl->GetError()) + ")";
        return nullptr;
    }
    if (!b->start(name, error)) return nullptr;
    return b;
}

std::unique_ptr<Backend> create_egl_device(bool allow_software, std::string* error) {
    const char* name = "egl-device";
    auto b = open_egl(name, "EGL_EXT_platform_device", error);
    if (!b) return nullptr;
    if (!b->egl->QueryDevicesEXT || !b->egl->QueryDeviceStringEXT) {
        *error = std::string(name) + ": EGL_EXT_device_enumeration not supported by this EGL";
        return nullptr;
    }
    EGLint count = 0;
    b->egl->QueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(size_t(count > 0 ? count : 0));
    if (count > 0) b->egl->QueryDevicesEXT(count, devices.data(), &count);
    std::string last_error = std::string(name) + ": no EGL device found";
    for (EGLDeviceEXT device : devices) {
        const char* extensions = b->egl->QueryDeviceStringEXT(device, EGL_EXTENSIONS);
        if (!allow_software && has_extension(extensions, "EGL_MESA_device_software")) {
            last_error = std::string(name) + ": only a software EGL device is present";
            continue;
        }
        b->display = b->egl->GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (b->display == EGL_NO_DISPLAY) continue;
        if (b->start(name, &last_error)) return b;
        b->release();
    }
    *error = last_error;
    return nullptr;
}

}  // namespace lc::platform
