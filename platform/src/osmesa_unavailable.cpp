// The OSMesa backend of a build without OSMesa's header
// (LC_PLATFORM_OSMESA=OFF, the default when embedded by a host): it only
// says so, and auto falls through to it last as before.
#include "backend.h"

namespace lc::platform {

std::unique_ptr<Backend> create_osmesa(uint32_t, uint32_t, std::string* error) {
    *error = "osmesa: not built (configure with -DLC_PLATFORM_OSMESA=ON and OSMesa's GL/osmesa.h)";
    return nullptr;
}

}  // namespace lc::platform
