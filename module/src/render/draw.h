// The draw behind lc_draw (and each item of a bake), in three steps:
//   resolve(ctx, desc)  -> ResolvedDraw  every check and every handle lookup, once
//   variant_key(draw)   -> VariantKey    a pure function of what was resolved
//   apply(ctx, draw, key)                program, uniform blocks, textures, state, the draw call
#pragma once

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "shaders/shader_library.h"

struct lc_context;

namespace lc::detail {

struct Cubemap;
struct Light;
struct Mesh;
struct Probe;
struct Texture;

struct DrawOptions {
    VariantKey extra_bits = 0;  // e.g. kVariantDebugOutput, added to the material's key
    int debug_output = 0;       // with kVariantDebugOutput: which value to write (see surface.frag)
    // lc_prepare: a light's shadow map counts as rendered, as it will be by
    // the time the frame draws (the host renders it first).
    bool shadow_map_as_rendered = false;
    // lc_prepare: a pending cubemap (LC_BAKE_DEFERRED) counts as baked, so
    // the variant prepared is the one its probe's draws will need.
    bool pending_as_baked = false;
};

// The values cubemap shadows read (the LcCubemapShadow block, the public
// lc_light_shader_params) for an object drawn with `model` (object to world)
// lit by `light` through its shadow probe (a box) and that probe's cubemap:
// the one set-up of lc_draw's block and lc_light_get_shader_params, in double.
lc_light_shader_params cubemap_shadow_params(const Light& light, const Probe& shadow_probe,
                                             const Cubemap& shadow_cubemap, const glm::dmat4& model);

// The blended probes' values (the LcBlend block's slots, the public
// lc_blend_shader_params) for an object drawn with `model`, blending
// `count` probes in blend order at `roughness`, each read in its cubemap:
// the one set-up of lc_draw's block and lc_blend_get_shader_params, in
// double. Slots past `count` are zero.
lc_blend_shader_params blend_shader_params(const Probe* const* probes, const Cubemap* const* cubemaps, int count,
                                           float roughness, const glm::dmat4& model);

// Whether a probe's cubemap awaits its first bake (LC_BAKE_DEFERRED), so
// that lc_draw and the host's shader params leave the probe out. A probe
// whose cubemap is gone is not pending (its lookup reports that).
bool probe_pending(const lc_context* ctx, const Probe& probe);

// `desc` with every zero that stands for a default replaced by it: the one
// place the defaults of lc_draw_desc and its lc_material live. (A zero model
// is the identity; every other zero of both structs means what it says.)
lc_draw_desc draw_desc_defaults(const lc_draw_desc& desc);

// A checked draw: its desc with defaults filled in and the live objects it
// uses. An object the draw does not use is not looked up and stays null.
struct ResolvedDraw {
    lc_draw_desc desc{};
    DrawOptions options;
    const Mesh* mesh = nullptr;  // null: desc.host_geometry
    const Texture* base_texture = nullptr;
    const Light* light = nullptr;  // null: unlit
    // The environment term (an environment probe and reflectivity > 0). A
    // blending draw that reads one probe alone has it here; one that blends
    // has its fallback here (null: none).
    const Probe* probe = nullptr;
    const Cubemap* cubemap = nullptr;
    // LC_BLENDING_INFLUENCES with blending: the probes in blend order.
    int blend_count = 0;
    const Probe* blend_probes[LC_MAX_BLENDED_PROBES] = {};
    const Cubemap* blend_cubemaps[LC_MAX_BLENDED_PROBES] = {};
    // The light's shadows the draw uses (desc.shadows may leave them out).
    const Probe* shadow_probe = nullptr;  // cubemap shadows
    const Cubemap* shadow_cubemap = nullptr;
    bool shadow_map = false;  // the light's shadow map, rendered since it was made
};

// Checks `desc` and looks up every object it names that the draw uses.
// On failure logs one line ("lc_draw: ...") and returns the error.
lc_result resolve(const lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options, ResolvedDraw* out);

// The variant a resolved draw needs: the bits of the features it uses and
// nothing else. No GL, no context.
VariantKey variant_key(const ResolvedDraw& draw);

// resolve, then variant_key into *key: a valid variant, or
// LC_ERROR_INVALID_ARGUMENT after one log line. The one place a desc
// becomes the variant it draws with (lc_draw, bakes, lc_prepare).
lc_result resolve_variant(const lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options,
                          ResolvedDraw* out, VariantKey* key);

// Draws a resolved draw with the program of `key` (a valid variant).
lc_result apply(lc_context* ctx, const ResolvedDraw& draw, VariantKey key);

// resolve_variant, apply.
lc_result draw_surface(lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options);

// The variant `desc` would draw with: its objects resolved as resolve does
// (silently; 0 if one is not live), its values unchecked. For the tests and
// the bench, which ask about descs that are not drawn (no mesh, say).
VariantKey variant_for(const lc_context* ctx, const lc_draw_desc& desc);

}  // namespace lc::detail
