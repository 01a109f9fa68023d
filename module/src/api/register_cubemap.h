// The last step of every call that makes a cubemap (create, load, load_ktx,
// bake), declared for the tests that register a hand-made CPU image.
#pragma once

#include "core/context.h"

namespace lc::detail {

// Registers a cubemap whose CPU image is complete (size, format, mip_levels,
// faces of the right byte sizes): checks that the GL context can sample the
// format, uploads it and hands out a handle. `call` names the public entry
// point for log lines.
lc_result register_cubemap(lc_context* ctx, HostPtr<Cubemap> cubemap, const char* call, lc_cubemap* out);

}  // namespace lc::detail
