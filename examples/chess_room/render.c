/*
 * render.c — one frame of the chess room through the module's API.
 */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "options.h"

/* The GL enums used here (the module's header has none, by design). */
#define GL_DEPTH_BUFFER_BIT 0x00000100u
#define GL_COLOR_BUFFER_BIT 0x00004000u
#define GL_RGBA 0x1908u
#define GL_UNSIGNED_BYTE 0x1401u

/* The sky behind the windows: the colour the bake stored there too. */
static const float sky[3] = {0.62f, 0.76f, 0.95f};
static const float near_plane = 0.05f, far_plane = 60.0f;

/* The glass comparison's four queens. The fourth's dispersion is an
 * artist's exaggeration: crown glass's (the queen's default) changes a
 * hundredth of a percent of this picture, too little to see. */
#define SHOWN_DISPERSION 3.0f
static const cr_glass one_interface = {LC_SOLID_NONE, 0.0f}, sphere_model = {LC_SOLID_SPHERE, 0.0f},
                      back_faces = {LC_SOLID_BACK_FACES, 0.0f},
                      back_faces_dispersion = {LC_SOLID_BACK_FACES, SHOWN_DISPERSION};

const cr_comparison cr_comparisons[] = {
    {"local_vs_infinite.png",
     "the same frame with an infinite cubemap (left) and local correction (right)",
     2,
     {{"INFINITE CUBEMAP", 0, CR_LOCAL_CORRECTION, NULL}, {"LOCAL CORRECTION", CR_LOCAL_CORRECTION, 0, NULL}},
     {0},
     0,
     {0}},
    {"shadows.png",
     "no shadows, cubemap shadows only, cubemap + shadow-map shadows",
     3,
     {{"NO SHADOWS", 0, CR_CUBEMAP_SHADOWS | CR_SHADOW_MAP, NULL},
      {"CUBEMAP SHADOWS", CR_CUBEMAP_SHADOWS, CR_SHADOW_MAP, NULL},
      {"CUBEMAP + SHADOW MAP", CR_CUBEMAP_SHADOWS | CR_SHADOW_MAP, 0, NULL}},
     {0},
     0,
     {0}},
    {"one_probe_vs_blended.png",
     "the room's probe alone on both floors (left) and the room's and the alcove's blended (right)",
     2,
     {{"ONE PROBE", CR_REFLECTIONS | CR_LOCAL_CORRECTION, CR_BLENDING, NULL},
      {"BLENDED", CR_REFLECTIONS | CR_LOCAL_CORRECTION | CR_BLENDING, 0, NULL}},
     {0.0f, 0.46f, 0.18f, 0.14f}, /* the doorway's floor, the alcove's and the room's */
     0,
     {0}},
    /* Both unlit bakes, so that only the pawn tells them apart. */
    {"realtime_probe.png",
     "the floor reflecting the static probe (left: no pawn in it) and the realtime probe (right: the pawn)",
     2,
     {{"STATIC PROBE", CR_REFLECTIONS | CR_LOCAL_CORRECTION, CR_REALTIME_PROBE | CR_LIT_BAKE, NULL},
      {"REALTIME PROBE", CR_REFLECTIONS | CR_LOCAL_CORRECTION | CR_REALTIME_PROBE, CR_LIT_BAKE, NULL}},
     {0},
     0,
     {0}},
    {"lit_bake.png",
     "the realtime probe baked unlit at a guessed exposure (left) and lit (right: the sun patches on the walls)",
     2,
     {{"UNLIT BAKE", CR_REFLECTIONS | CR_LOCAL_CORRECTION | CR_REALTIME_PROBE, CR_LIT_BAKE, NULL},
      {"LIT BAKE", CR_REFLECTIONS | CR_LOCAL_CORRECTION | CR_REALTIME_PROBE | CR_LIT_BAKE, 0, NULL}},
     {0.30f, 0.44f, 0.22f, 0.18f}, /* the floor under the -Z wall's window, reflecting its sun patch */
     0.95f,                        /* late, the sun low beyond -Z: a patch on that wall */
     {0}},
    /* The queen close up, her glass alone changed. */
    {"glass.png",
     "the queen close up: one refracting interface, two through the sphere model, two out through her own back "
     "faces, those with dispersion 3 (exaggerated)",
     4,
     {{"ONE INTERFACE", CR_REFRACTION | CR_LOCAL_CORRECTION, 0, &one_interface},
      {"TWO - SPHERE MODEL", CR_REFRACTION | CR_LOCAL_CORRECTION, 0, &sphere_model},
      {"TWO - BACK FACES", CR_REFRACTION | CR_LOCAL_CORRECTION, 0, &back_faces},
      {"BACK FACES + DISPERSION 3", CR_REFRACTION | CR_LOCAL_CORRECTION, 0, &back_faces_dispersion}},
     {0},
     0,
     {0.285f, 0.5f, 0.32f}}, /* her middle; she stands 0.28 of the frame high */
};
const uint32_t cr_comparison_count = sizeof cr_comparisons / sizeof cr_comparisons[0];

int cr_renderer_init(cr_renderer* renderer, cr_scene* scene, lc_get_proc_address_fn get_proc_address, void* user) {
    memset(renderer, 0, sizeof *renderer);
    renderer->scene = scene;
    static const char* const names[] = {"glClearColor", "glClear", "glViewport", "glFinish", "glReadPixels"};
    lc_gl_proc procs[5];
    for (int i = 0; i < 5; ++i) {
        procs[i] = get_proc_address(user, names[i]);
        if (!procs[i]) {
            fprintf(stderr, "chess_room: the GL context has no %s\n", names[i]);
            return 0;
        }
    }
    /* A function pointer cast back to its real type, as every GL loader does. */
    renderer->clear_color = (void (*)(float, float, float, float))procs[0];
    renderer->clear = (void (*)(uint32_t))procs[1];
    renderer->viewport = (void (*)(int32_t, int32_t, int32_t, int32_t))procs[2];
    renderer->finish = (void (*)(void))procs[3];
    renderer->read_pixels = (void (*)(int32_t, int32_t, int32_t, int32_t, uint32_t, uint32_t, void*))procs[4];
    return 1;
}

/* ------------------------------------------------------------------------ */
/* The camera                                                               */
/* ------------------------------------------------------------------------ */

/* The camera's unit axes: right, up, and forward (toward the target). */
static void camera_basis(float right[3], float up[3], float forward[3]) {
    float len = 0;
    for (int i = 0; i < 3; ++i) {
        forward[i] = cr_camera_target[i] - cr_camera_eye[i];
        len += forward[i] * forward[i];
    }
    len = sqrtf(len);
    for (int i = 0; i < 3; ++i) forward[i] /= len;
    right[0] = -forward[2]; /* forward x +Y */
    right[1] = 0;
    right[2] = forward[0];
    len = sqrtf(right[0] * right[0] + right[2] * right[2]);
    right[0] /= len;
    right[2] /= len;
    up[0] = right[1] * forward[2] - right[2] * forward[1];
    up[1] = right[2] * forward[0] - right[0] * forward[2];
    up[2] = right[0] * forward[1] - right[1] * forward[0];
}

/* Column-major perspective * look-at. */
static void view_projection(float aspect, float out[16]) {
    float x[3], y[3], f[3];
    camera_basis(x, y, f);
    const float* e = cr_camera_eye;
    const float view[16] = {x[0],
                            y[0],
                            -f[0],
                            0,
                            x[1],
                            y[1],
                            -f[1],
                            0,
                            x[2],
                            y[2],
                            -f[2],
                            0,
                            -(x[0] * e[0] + x[1] * e[1] + x[2] * e[2]),
                            -(y[0] * e[0] + y[1] * e[1] + y[2] * e[2]),
                            f[0] * e[0] + f[1] * e[1] + f[2] * e[2],
                            1};
    const float t = 1.0f / tanf(0.5f * cr_camera_fov_y), n = near_plane, fa = far_plane;
    const float proj[16] = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (fa + n) / (n - fa), -1, 0, 0, 2 * fa * n / (n - fa),
                            0};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            float sum = 0;
            for (int k = 0; k < 4; ++k) sum += proj[k * 4 + r] * view[c * 4 + k];
            out[c * 4 + r] = sum;
        }
}

int cr_render_floor_point(uint32_t width, uint32_t height, float x, float y, float out_xz[2]) {
    float right[3], up[3], forward[3], ray[3];
    camera_basis(right, up, forward);
    const float t = tanf(0.5f * cr_camera_fov_y), aspect = (float)width / (float)height;
    const float sx = (2.0f * x / (float)width - 1.0f) * t * aspect, sy = (1.0f - 2.0f * y / (float)height) * t;
    for (int i = 0; i < 3; ++i) ray[i] = forward[i] + sx * right[i] + sy * up[i];
    if (ray[1] >= -1e-4f) return 0;
    const float s = -cr_camera_eye[1] / ray[1];
    out_xz[0] = cr_camera_eye[0] + s * ray[0];
    out_xz[1] = cr_camera_eye[2] + s * ray[2];
    return 1;
}

/* A translation (and uniform scale) as a column-major model matrix. */
static void place(const float at[3], float scale, float out[16]) {
    memset(out, 0, 16 * sizeof(float));
    out[0] = out[5] = out[10] = scale;
    out[12] = at[0];
    out[13] = at[1];
    out[14] = at[2];
    out[15] = 1.0f;
}

/* ------------------------------------------------------------------------ */
/* One frame                                                                */
/* ------------------------------------------------------------------------ */

/* The lc_shadow_flags of the frame's lit draws. */
static uint32_t frame_shadows(uint32_t effects) {
    return (effects & CR_CUBEMAP_SHADOWS ? 0u : LC_SHADOWS_NO_CUBEMAP) |
           (effects & CR_SHADOW_MAP ? 0u : LC_SHADOWS_NO_SHADOW_MAP);
}

/* Whether the floors reflect the realtime probe: there is one, it is on,
 * and so is local correction (it is a box probe; without correction the
 * floors read the static cubemap as if infinitely far). */
static int floors_read_realtime(const cr_scene* s, uint32_t effects) {
    return (effects & CR_REALTIME_PROBE) && (effects & CR_LOCAL_CORRECTION) && s->probe_realtime.id;
}

uint32_t cr_frame_draws(const cr_scene* s, const cr_state* state, uint32_t width, uint32_t height,
                        lc_draw_desc out[CR_MAX_FRAME_DRAWS], const char* what[CR_MAX_FRAME_DRAWS]) {
    const uint32_t fx = state->effects;
    uint32_t n = 0;
#define CR_ADD(desc, name) (what ? (void)(what[n] = (name)) : (void)0, out[n++] = (desc))

    /* What every draw shares: the camera, the light, the shadows on. */
    lc_draw_desc base = {0};
    view_projection((float)width / (float)height, base.view_projection);
    memcpy(base.camera_position, cr_camera_eye, sizeof base.camera_position);
    base.light = s->light;
    memcpy(base.ambient, cr_ambient, sizeof base.ambient);
    base.shadows = frame_shadows(fx);
    const lc_probe environment = fx & CR_LOCAL_CORRECTION ? s->probe_box : s->probe_infinite;
    /* The floors reflect the realtime probe, the pawn in it, where it is on
     * (see floors_read_realtime); the pieces keep the static one, in which
     * the pawn is not there to reflect itself. */
    const lc_probe floor_environment = floors_read_realtime(s, fx) ? s->probe_realtime : environment;
    /* The floors blend the room's and the alcove's probes by their
     * influences (found from each floor's bounds). No fallback: both probes
     * are interior and cover both floors, so no weight is left over, and a
     * sky would be wrong indoors anyway. The two are named: the room's
     * static and realtime probes share one influence, and only one of them
     * may take part. */
    const int blend = (fx & CR_LOCAL_CORRECTION) && (fx & CR_BLENDING);

    /* The room, lit; the floors are polished and reflect the room. The
     * alcove is unlit: its tints hold the bounce light it gets, and the
     * room's cubemap shadows do not reach outside the room's box. */
    for (int i = 0; i < CR_ROOM_PARTS; ++i) {
        lc_draw_desc d = base;
        if (!s->room[i].lit) d.light.id = 0;
        d.material.base_texture = s->room[i].texture;
        memcpy(d.material.base_color, s->room[i].tint, sizeof d.material.base_color);
        if ((i == CR_FLOOR || i == CR_ALCOVE_FLOOR) && (fx & CR_REFLECTIONS)) {
            d.material.environment = blend ? (lc_probe){0} : floor_environment;
            d.material.blending = blend ? LC_BLENDING_INFLUENCES : LC_BLENDING_NONE;
            if (blend) {
                d.blend_probes[0] = floor_environment;
                d.blend_probes[1] = s->probe_alcove;
            }
            d.material.reflectivity = 0.3f;
            d.material.roughness = 0.04f;
            d.material.correction = s->correction; /* a blending draw corrects per fragment whatever this says */
        }
        for (uint32_t m = 0; m < s->room[i].mesh_count; ++m) {
            d.mesh = s->room[i].mesh[m];
            CR_ADD(d, "room");
        }
    }

    /* The glass queen: refraction, mixed with the reflection by Fresnel;
     * glass has no diffuse term, so it is drawn unlit. Solid (two
     * interfaces: out through her own back faces, or her body's diameter
     * apart) or through the front face alone, as s->glass says. Without
     * refraction: frosted, lit. */
    {
        lc_draw_desc d = base;
        d.mesh = s->queen;
        place(cr_queen_position, 1.0f, d.model);
        if (fx & CR_REFRACTION) {
            const lc_solid solid = s->glass.solid;
            d.light.id = 0;
            d.material.environment = environment;
            d.material.reflectivity = 0.95f;
            d.material.ior = 1.5f;
            d.material.solid = solid;
            d.material.thickness = solid == LC_SOLID_BACK_FACES ? s->queen_chord
                                   : solid != LC_SOLID_NONE     ? s->queen_diameter
                                                                : 0.0f;
            d.material.dispersion = s->glass.dispersion;
            /* The module corrects solid and dispersive glass per fragment
             * only (its exit point, its three lookups): so does the queen
             * then, at every quality; one interface follows the quality. */
            d.material.correction =
                solid != LC_SOLID_NONE || s->glass.dispersion > 0.0f ? LC_CORRECTION_PER_FRAGMENT : s->correction;
            d.material.base_color[0] = 0.85f;
            d.material.base_color[1] = 0.92f;
            d.material.base_color[2] = 1.0f;
        } else {
            d.material.base_color[0] = d.material.base_color[1] = 0.8f;
            d.material.base_color[2] = 0.85f;
        }
        CR_ADD(d, "queen");
    }

    /* The pawn: lacquered, lit, in the room's shadows; it casts into the
     * shadow map but leaves itself out of it, where its own depth would
     * speckle it (acne) and N.L already darkens its far side. */
    {
        lc_draw_desc d = base;
        d.mesh = s->pawn;
        cr_state_pawn_model(state, d.model);
        d.shadows |= LC_SHADOWS_NO_SHADOW_MAP;
        memcpy(d.material.base_color, cr_pawn_color, sizeof d.material.base_color);
        if (fx & CR_REFLECTIONS) {
            d.material.environment = environment;
            d.material.reflectivity = 0.18f;
            d.material.roughness = 0.1f;
            d.material.correction = s->correction;
        }
        CR_ADD(d, "pawn");
    }

    /* The light itself, a small bright ball outside, seen through windows. */
    {
        lc_draw_desc d = base;
        d.light.id = 0;
        d.shadows = 0;
        d.mesh = s->sun;
        float light[3];
        cr_state_light_position(state, light);
        place(light, 1.0f, d.model);
        d.material.base_color[0] = 1.0f;
        d.material.base_color[1] = 0.95f;
        d.material.base_color[2] = 0.8f;
        CR_ADD(d, "sun");
    }
#undef CR_ADD
    return n;
}

/* Narrows every draw's view to renderer->close_up: the window's centre
 * moved to the middle of clip space and scaled up to fill it. */
static void apply_close_up(const float close_up[3], lc_draw_desc* draws, uint32_t count) {
    if (close_up[2] <= 0.0f) return;
    const float cx = 2.0f * close_up[0] - 1.0f, cy = 1.0f - 2.0f * close_up[1], scale = 1.0f / close_up[2];
    for (uint32_t i = 0; i < count; ++i)
        for (int c = 0; c < 4; ++c) {
            float* column = &draws[i].view_projection[c * 4];
            column[0] = (column[0] - cx * column[3]) * scale;
            column[1] = (column[1] - cy * column[3]) * scale;
        }
}

lc_result cr_render_frame(cr_renderer* renderer, const cr_state* state, uint32_t width, uint32_t height) {
    cr_scene* s = renderer->scene;
    lc_context* ctx = s->ctx;

    /* Moving the light is a uniform change: the cubemap shadows follow with
     * no re-bake. The shadow map is re-rendered for the pawn's new place. */
    float light[3];
    cr_state_light_position(state, light);
    lc_result r = lc_light_set_position(ctx, s->light, light);
    if (r != LC_OK) {
        fprintf(stderr, "chess_room: lc_light_set_position: %s\n", lc_result_string(r));
        return r;
    }
    lc_shadow_caster caster = {0};
    caster.mesh = s->pawn;
    cr_state_pawn_model(state, caster.model);
    if (state->effects & CR_SHADOW_MAP) {
        r = lc_light_render_shadow_map(ctx, s->light, &caster, 1);
        if (r != LC_OK) {
            fprintf(stderr, "chess_room: lc_light_render_shadow_map: %s\n", lc_result_string(r));
            return r;
        }
    }

    /* The realtime probe's share of the frame, when the floors read it: a
     * few faces of its re-bake (the draws read the last complete one), lit
     * as the frame's draws are, by the light just moved and the shadow map
     * just rendered. */
    if (floors_read_realtime(s, state->effects)) {
        const cr_bake_lighting lighting = {state->effects & CR_LIT_BAKE ? s->light : (lc_light){0},
                                           frame_shadows(state->effects)};
        r = renderer->realtime_whole ? cr_scene_refresh_realtime(s, state, &lighting)
                                     : cr_scene_update_realtime(s, state, &lighting);
        renderer->realtime_whole = 0;
        if (r != LC_OK) return r;
    }

    renderer->viewport(0, 0, (int32_t)width, (int32_t)height);
    renderer->clear_color(sky[0], sky[1], sky[2], 1.0f);
    renderer->clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    lc_draw_desc draws[CR_MAX_FRAME_DRAWS];
    const char* what[CR_MAX_FRAME_DRAWS];
    const uint32_t count = cr_frame_draws(s, state, width, height, draws, what);
    apply_close_up(renderer->close_up, draws, count);
    for (uint32_t i = 0; i < count && r == LC_OK; ++i) {
        r = lc_draw(ctx, &draws[i]);
        if (r != LC_OK) fprintf(stderr, "chess_room: lc_draw(%s): %s\n", what[i], lc_result_string(r));
    }
    return r;
}

void cr_render_finish(cr_renderer* renderer) { renderer->finish(); }

void cr_render_read(cr_renderer* renderer, uint32_t width, uint32_t height, uint8_t* rgba8) {
    renderer->read_pixels(0, 0, (int32_t)width, (int32_t)height, GL_RGBA, GL_UNSIGNED_BYTE, rgba8);
    /* GL's rows run bottom up; images top down. */
    const size_t row = (size_t)width * 4;
    for (uint32_t y = 0; y < height / 2; ++y) {
        uint8_t* a = rgba8 + y * row;
        uint8_t* b = rgba8 + (height - 1 - y) * row;
        for (size_t i = 0; i < row; ++i) {
            const uint8_t t = a[i];
            a[i] = b[i];
            b[i] = t;
        }
    }
}
