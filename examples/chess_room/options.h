/*
 * options.h — the command line shared by chess_room (offscreen) and
 * chess_viewer (SDL2): options, their usage text, what --quality means, and
 * the terminal progress bar shown while the probe bakes.
 */
#ifndef CHESS_ROOM_OPTIONS_H
#define CHESS_ROOM_OPTIONS_H

#include <stdint.h>

#include "localcube/platform.h"
#include "scene.h"

/* The effects --effects and the viewer's keys turn on and off. */
enum {
    CR_REFLECTIONS = 1u << 0,      /* the floor (and the lacquered piece) reflect the probe */
    CR_REFRACTION = 1u << 1,       /* the glass piece refracts it; off: drawn as frosted, lit */
    CR_CUBEMAP_SHADOWS = 1u << 2,  /* the room's soft shadows from the probe's alpha */
    CR_SHADOW_MAP = 1u << 3,       /* the moving piece's shadow-map shadow */
    CR_LOCAL_CORRECTION = 1u << 4, /* box probe; off: the same cubemap as if infinitely far */
    CR_BLENDING = 1u << 5,         /* the floors blend the room's and the alcove's probes; off: the room's alone */
    CR_REALTIME_PROBE = 1u << 6,   /* the floors reflect the realtime probe (the pawn in it); off: the static one */
    CR_LIT_BAKE = 1u << 7,         /* the realtime probe is a lit bake; off: unlit, at the static one's exposure */
    CR_EFFECT_COUNT = 8,
    CR_ALL_EFFECTS = (1u << CR_EFFECT_COUNT) - 1
};

/* "reflections", "refraction", "cubemap-shadows", "shadow-map", "local-correction", "blending",
 * "realtime-probe", "lit-bake". */
const char* cr_effect_name(uint32_t effect_index);

typedef enum cr_quality { CR_QUALITY_LOW, CR_QUALITY_MEDIUM, CR_QUALITY_HIGH } cr_quality;

/* Which program is parsing: each accepts only its own options. */
typedef enum cr_program { CR_PROGRAM_OFFSCREEN, CR_PROGRAM_VIEWER } cr_program;

typedef struct cr_options {
    uint32_t width, height;      /* --size, 640x480 */
    uint32_t frames;             /* --frames; offscreen 36, viewer 0 = until closed */
    const char* out_dir;         /* --out, offscreen only: "out/chess_room" */
    lc_platform_backend backend; /* --backend, offscreen only: auto */
    uint32_t cubemap_size;       /* --cubemap; 0 = the quality's */
    cr_quality quality;          /* --quality, medium */
    uint32_t effects;            /* --effects, all (less realtime-probe with no realtime probe) */
    uint32_t probe_budget;       /* --probe-budget: the realtime probe's faces a frame, 2; 0 = none */
    int no_realtime_probe;       /* --no-realtime-probe: as --probe-budget 0 */
    const char* screenshot;      /* --screenshot, viewer only: PNG of the last frame */
    cr_glass glass;              /* --glass and --dispersion: sphere, crown glass's dispersion */
} cr_options;

/* Parses argv into `out`. Returns 0 to run, 1 when --help was printed (exit
 * 0), 2 after printing what was wrong and the usage to stderr (exit 2). */
int cr_options_parse(cr_program program, int argc, char** argv, cr_options* out);

/* The speed/accuracy knobs a quality and --cubemap set for the scene. */
void cr_options_scene_settings(const cr_options* options, cr_scene_settings* out);

/* An lc_progress_fn drawing one bar per stage on stderr (`user` unused):
 * redrawn in place on a terminal, printed once when done otherwise. */
void cr_show_progress(const char* stage, uint32_t done, uint32_t total, void* user);

#endif
