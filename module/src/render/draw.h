// The draw behind lc_draw, with the hooks the tests use.
#pragma once

#include "localcube/localcube.h"
#include "shaders/shader_library.h"

namespace lc::detail {

struct DrawOptions {
    VariantKey extra_bits = 0;  // e.g. kVariantDebugOutput, added to the material's key
    int debug_output = 0;       // with kVariantDebugOutput: which value to write (see surface.frag)
};

lc_result draw_surface(lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options);

// The variant a draw's material needs: nothing it does not use.
VariantKey variant_for(const lc_context* ctx, const lc_draw_desc& desc);

}  // namespace lc::detail
