// OSMesa backend: a desktop core-profile context (llvmpipe) that runs the
// module's `#version 300 es` shaders through GL_ARB_ES3_compatibility.
// libOSMesa is opened at run time.
#include <dlfcn.h>

#include <GL/osmesa.h>

#include <vector>

#include "backend.h"

namespace lc::platform {

namespace {

using CreateContextAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyContextFn = void (*)(OSMesaContext);
using GetProcAddressFn = OSMESAproc (*)(const char*);

class OsmesaBackend final : public Backend {
public:
    void* library = nullptr;
    CreateContextAttribsFn create_context = nullptr;
    MakeCurrentFn make_current_fn = nullptr;
    DestroyContextFn destroy_context = nullptr;
    GetProcAddressFn get_proc = nullptr;
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;  // the default framebuffer OSMesa insists on
    GLsizei width = 0, height = 0;

    // No dlclose of `library`: see EglLibrary.
    ~OsmesaBackend() override {
        if (context) destroy_context(context);
    }
    bool make_current() override { return make_current_fn(context, buffer.data(), GL_UNSIGNED_BYTE, width, height); }
    lc_gl_proc get_proc_address(const char* name) override { return reinterpret_cast<lc_gl_proc>(get_proc(name)); }
};

}  // namespace

std::unique_ptr<Backend> create_osmesa(uint32_t width, uint32_t height, std::string* error) {
    auto b = std::make_unique<OsmesaBackend>();
    for (const char* soname : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
        if ((b->library = dlopen(soname, RTLD_NOW | RTLD_LOCAL))) break;
    if (!b->library) {
        *error = std::string("osmesa: cannot open libOSMesa.so.8 (") + dlerror() + ")";
        return nullptr;
    }
    b->create_context = reinterpret_cast<CreateContextAttribsFn>(dlsym(b->library, "OSMesaCreateContextAttribs"));
    b->make_current_fn = reinterpret_cast<MakeCurrentFn>(dlsym(b->library, "OSMesaMakeCurrent"));
    b->destroy_context = reinterpret_cast<DestroyContextFn>(dlsym(b->library, "OSMesaDestroyContext"));
    b->get_proc = reinterpret_cast<GetProcAddressFn>(dlsym(b->library, "OSMesaGetProcAddress"));
    if (!b->create_context || !b->make_current_fn || !b->destroy_context || !b->get_proc) {
        *error = "osmesa: libOSMesa lacks OSMesaCreateContextAttribs (need Mesa >= 12)";
        return nullptr;
    }
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    b->context = b->create_context(attributes, nullptr);
    if (!b->context) {
        *error = "osmesa: OSMesaCreateContextAttribs could not make a core profile 3.3 context";
        return nullptr;
    }
    b->width = GLsizei(width);
    b->height = GLsizei(height);
    b->buffer.resize(size_t(width) * height * 4);
    if (!b->make_current()) {
        *error = "osmesa: OSMesaMakeCurrent failed";
        return nullptr;
    }
    return b;
}

}  // namespace lc::platform
