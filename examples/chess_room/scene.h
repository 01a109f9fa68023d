/*
 * scene.h — the chess room, described once for the offscreen demo and the
 * viewer: a box room with windows (real holes), a chessboard floor, patterned
 * walls, an alcove through a doorway in the -Z wall, a glass queen and a
 * lacquered pawn that moves, and a light outside.
 *
 * The static room is baked into one probe (colour, and transparency in
 * alpha: 0 in the windows), which serves three things at once: the pieces'
 * reflections, the queen's refraction and, through the light, the room's
 * soft shadows. The alcove has a second, smaller probe of its own. The pawn
 * is dynamic, so it is not in those probes; it casts through the light's
 * shadow map instead, and a third probe, the realtime one, a lit bake
 * re-baked on the GPU a few faces a frame with the pawn where it stands, is
 * what the floors reflect, blended with the alcove's across the doorway.
 *
 * World units are metres, y up, the floor at y = 0.
 */
#ifndef CHESS_ROOM_SCENE_H
#define CHESS_ROOM_SCENE_H

#include <stdint.h>

#include "localcube/localcube.h"

/* The room's box: the probe's proxy volume, and the walls themselves. */
extern const float cr_room_min[3];
extern const float cr_room_max[3];

/* The alcove's box, behind the doorway in the room's -Z wall (its whole +z
 * end is the doorway): the alcove probe's proxy, and its walls. */
extern const float cr_alcove_min[3];
extern const float cr_alcove_max[3];

/* What the glass queen is made of (--glass, --dispersion). */
typedef struct cr_glass {
    lc_solid solid;   /* LC_SOLID_NONE: one interface; _SPHERE or _SLAB: two, her body's diameter apart;
                         _BACK_FACES: two, the second her own back faces */
    float dispersion; /* lc_material.dispersion: 20 / Abbe number; 0 = none */
} cr_glass;
#define CR_CROWN_GLASS_DISPERSION 0.33f /* an Abbe number of 60 */

/* Speed/accuracy knobs (see cr_options_scene_settings). */
typedef struct cr_scene_settings {
    uint32_t cubemap_size;    /* probe face size */
    lc_mip_mode mips;         /* LC_MIPS_FILTERED: softness is an angle; GENERATE: box-filtered */
    uint32_t shadow_map_size; /* texels a side */
    uint32_t shadow_map_taps; /* PCF taps: 1, 4 or 16 */
    lc_correction correction; /* per fragment, or per vertex (cheaper, needs fine meshes) */
    lc_progress_fn progress;  /* the bake's progress; 0 = none */
    void* progress_user;
    uint32_t realtime_faces; /* faces of the realtime probe re-baked a frame, 1..6; 0 = no realtime probe */
    cr_glass glass;          /* the queen's */
} cr_scene_settings;

/* The room's floor is drawn as 4x4 meshes of 2 m, so that only those near
 * the doorway blend probes: a draw is found to lie in one probe's influence
 * from its bounding sphere, which one 8 m floor would never fit in. */
#define CR_FLOOR_TILES_A_SIDE 4
#define CR_FLOOR_TILES (CR_FLOOR_TILES_A_SIDE * CR_FLOOR_TILES_A_SIDE)

/* One room part as it is drawn: walls, floor and ceiling. */
typedef struct cr_surface {
    lc_mesh mesh[CR_FLOOR_TILES];
    uint32_t mesh_count; /* CR_FLOOR_TILES for the room's floor, else 1 */
    lc_texture texture;
    float tint[3]; /* multiplies the texture */
    int lit;       /* lit by the light; 0: drawn unlit, its tint already the light it gets */
} cr_surface;

/* The room's six parts, then the alcove's five (its open end is the doorway). */
enum {
    CR_FLOOR,
    CR_CEILING,
    CR_WALL_POS_X,
    CR_WALL_NEG_X,
    CR_WALL_POS_Z,
    CR_WALL_NEG_Z,
    CR_ALCOVE_FLOOR,
    CR_ALCOVE_CEILING,
    CR_ALCOVE_BACK,
    CR_ALCOVE_WALL_NEG_X,
    CR_ALCOVE_WALL_POS_X,
    CR_ROOM_PARTS
};

typedef struct cr_scene {
    lc_context* ctx;
    cr_surface room[CR_ROOM_PARTS];
    lc_mesh queen, pawn, sun;   /* the glass piece, the moving piece, the light's marker */
    lc_cubemap cubemap;         /* baked from the room */
    lc_probe probe_box;         /* the cubemap corrected against the room's box; its influence: the room */
    lc_correction correction;   /* how the reflective and refractive draws correct */
    cr_glass glass;             /* the queen's, as the settings say (a comparison's panel sets its own) */
    float queen_diameter;       /* her body's typical diameter: the sphere's and the slab's thickness */
    float queen_chord;          /* her longest chord: how far LC_SOLID_BACK_FACES marches */
    lc_probe probe_infinite;    /* the same cubemap, uncorrected (for comparison) */
    lc_cubemap alcove_cubemap;  /* baked from inside the alcove, at half the room's face size */
    lc_probe probe_alcove;      /* corrected against the alcove's box; its influence rises across the doorway */
    lc_light light;             /* cubemap shadows from probe_box, a shadow map for the pawn */
    double bake_seconds;        /* the room's probe */
    double alcove_bake_seconds; /* the alcove's */
    /* The realtime probe (all zero without one): the room and the pawn, a
     * lit bake, on the GPU, re-baked in steps of `realtime_budget`; its probe
     * has probe_box's box and influence, so it blends with the alcove's as
     * probe_box does. realtime_bake holds what every re-bake shares (its
     * items are filled in when one begins). */
    lc_cubemap realtime_cubemap;
    lc_probe probe_realtime;
    lc_bake_desc realtime_bake;
    lc_update_budget realtime_budget;
    int realtime_updating;        /* a re-bake is begun and not yet complete */
    double realtime_bake_seconds; /* its first, whole bake */
} cr_scene;

/* Builds the room, the pieces and their textures, bakes the probes and
 * registers the light. On failure everything made so far is destroyed and
 * the failing call's result is returned (already printed, with its name). */
lc_result cr_scene_create(lc_context* ctx, const cr_scene_settings* settings, cr_scene* out);
void cr_scene_destroy(cr_scene* scene);

/* What changes from frame to frame: the light on its orbit outside, the pawn
 * on the floor, and which effects are on. */
typedef struct cr_state {
    float light_angle;  /* radians around the room's vertical axis; 0 = +X */
    float light_height; /* metres above the floor */
    float pawn[2];      /* the pawn's x and z on the floor */
    uint32_t effects;   /* CR_* bits of options.h */
} cr_state;

/* The animation: at t in [0, 1) the light sweeps past the windows and the
 * pawn walks a loop across the floor (effects are left alone). */
void cr_state_animate(cr_state* state, float t);

/* Keeps the light above the floor and outside the room, and the pawn on the
 * floor clear of the walls and of the queen. */
void cr_state_clamp(cr_state* state);

/* The light's world position for a state. */
void cr_state_light_position(const cr_state* state, float out[3]);

/* The pawn's model matrix (column-major) for a state. */
void cr_state_pawn_model(const cr_state* state, float out[16]);

/* How a re-bake of the realtime probe shows the room's lit parts and the
 * pawn: a lit bake, lit as they are drawn, by `light` (the scene's) with
 * the frame's lc_shadow_flags; or, light {0}, unlit at the static probe's
 * exposure guess. */
typedef struct cr_bake_lighting {
    lc_light light;
    uint32_t shadows;
} cr_bake_lighting;

/* One frame's share of the realtime probe's re-bake: a step within its
 * budget, first beginning a new re-bake from `state` (the pawn where it is
 * now, the light as it is set) when the last one has completed. A no-op
 * without a realtime probe. Returns the first failing call's result
 * (printed with its name). */
lc_result cr_scene_update_realtime(cr_scene* scene, const cr_state* state, const cr_bake_lighting* lighting);

/* Re-bakes the realtime probe from `state` at once, whole (dropping a
 * re-bake in progress): for a picture that must show the pawn where it is. */
lc_result cr_scene_refresh_realtime(cr_scene* scene, const cr_state* state, const cr_bake_lighting* lighting);

/* The fixed camera, and where the queen stands. */
extern const float cr_camera_eye[3];
extern const float cr_camera_target[3];
extern const float cr_camera_fov_y; /* radians */
extern const float cr_queen_position[3];
extern const float cr_pawn_color[3]; /* the lacquer's base colour */
/* Skylight from the windows and bounce light: what shadowed places get. */
extern const float cr_ambient[3];

#endif
