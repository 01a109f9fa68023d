// lc_light_render_shadow_map's pass.
#pragma once

#include "core/context.h"

namespace lc::detail {

// Renders the casters' depth into the light's shadow map (the API checked
// every argument: the light has a map, every caster's mesh is live and its
// model matrix finite). No casters, or a light inside their bounding
// sphere, leaves the map empty.
lc_result render_shadow_map(lc_context* ctx, Light* light, const lc_shadow_caster* casters, uint32_t caster_count);

}  // namespace lc::detail
