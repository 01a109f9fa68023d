// What each offscreen backend provides to platform.cpp.
#pragma once

#include <memory>
#include <string>

#include "localcube/platform.h"

namespace lc::platform {

class Backend {
public:
    virtual ~Backend() = default;
    virtual bool make_current() = 0;
    virtual lc_gl_proc get_proc_address(const char* name) = 0;
};

// Each returns nullptr and sets *error ("egl-surfaceless: ...") on failure.
// `allow_software` lets egl-device pick Mesa's software device.
std::unique_ptr<Backend> create_egl_surfaceless(std::string* error);
std::unique_ptr<Backend> create_egl_device(bool allow_software, std::string* error);
std::unique_ptr<Backend> create_osmesa(uint32_t width, uint32_t height, std::string* error);

}  // namespace lc::platform
