// The proxy shapes a probe's lookups are corrected against, one row each:
// everything the module knows about a shape outside its GLSL and its C++
// mirror. A new shape is a new lc_proxy value, a row here, a variant bit
// (shaders/shader_library.cpp), its fields in lc_proxy (uniform_blocks.h and
// shaders_gles/lc_proxy.glsl) and its functions in lc_proxy.glsl.
#pragma once

#include "core/log.h"

#include "localcube/localcube.h"
#include "math/probe_space.h"
#include "resources/probe.h"
#include "shaders/shader_library.h"
#include "shaders/uniform_blocks.h"

namespace lc::detail {

struct ProxyShape {
    lc_proxy proxy;
    const char* name;               // "LC_PROXY_BOX", for log lines
    VariantKey variant_bit;         // the correction's variant bit; 0 = no correction code at all
    const char* glsl_shaded_point;  // what lc_proxy_shaded_point is under that bit (lc_proxy.glsl)
    const char* glsl_lookup;        // what lc_proxy_lookup_direction is under that bit
    bool casts_cubemap_shadows;     // may be a light's shadow_probe (the shadow lookup is the box's)
    // The desc's proxy fields checked: an empty reason when sound, else why
    // not (the text of the one log line).
    Reason (*validate)(const lc_probe_desc& desc);
    // The probe's space (capture point at the origin, the shape scaled to
    // order 1) and the block fields of lc_proxy in it.
    ProbeSpace (*space)(const Probe& probe);
    void (*set_block)(const ProbeSpace& space, ProxyStd140* block);
    // What lc_proxy_hit is under the bit: the exact hit C->Q and |P - Q| that
    // distance-based roughness reads (lc_proxy.glsl). Every local shape has one.
    const char* glsl_hit = nullptr;
};

// The row of `proxy`, which must be below LC_PROXY_COUNT (the API checks it).
const ProxyShape& proxy_shape(lc_proxy proxy);

// Every row, in lc_proxy order (for the tests).
extern const ProxyShape kProxyShapes[LC_PROXY_COUNT];

}  // namespace lc::detail
