// lc_prepare's work: the programs a list of draws will need, built ahead of
// the first frame that draws them.
#pragma once

#include "localcube/localcube.h"

namespace lc::detail {

// Resolves every desc as lc_draw does (render/draw.h's resolve_variant, with
// a light's shadow map counted as rendered); if one fails, logs one line
// naming its index and builds nothing. Then builds each variant's program,
// and the shadow depth pass where a draw's light has a shadow map.
lc_result prepare_draws(lc_context* ctx, const lc_draw_desc* draws, uint32_t count);

}  // namespace lc::detail
