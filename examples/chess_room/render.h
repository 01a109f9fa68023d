/*
 * render.h — one frame of the chess room, the same for the offscreen demo
 * and the viewer: move the light and the pawn to a state, render the pawn's
 * shadow map, draw the room, the pieces and the light's marker with the
 * state's effects, into whatever framebuffer the host has bound.
 */
#ifndef CHESS_ROOM_RENDER_H
#define CHESS_ROOM_RENDER_H

#include <stdint.h>

#include "localcube/localcube.h"
#include "scene.h"

/* The module draws; the few GL calls a frame needs beside it (clear,
 * viewport, finish, read back) come through the host's loader too. */
typedef struct cr_renderer {
    cr_scene* scene;
    /* 1: the next frame re-bakes the realtime probe whole, for its own
     * state and effects, rather than a budget's step (then back to 0): for
     * a picture that must show the pawn where it stands. */
    int realtime_whole;
    /* A close-up: the part of the frame centred on (x, y) (fractions of its
     * width and height from the top left) a fraction `size` of the frame
     * wide and high, shown filling the frame (the same camera, a narrower
     * view); all zero = the whole frame. */
    float close_up[3];
    void (*clear_color)(float r, float g, float b, float a);
    void (*clear)(uint32_t mask);
    void (*viewport)(int32_t x, int32_t y, int32_t width, int32_t height);
    void (*finish)(void);
    void (*read_pixels)(int32_t x, int32_t y, int32_t width, int32_t height, uint32_t format, uint32_t type,
                        void* pixels);
} cr_renderer;

/* Returns 1, or 0 after printing which GL entry point is missing. */
int cr_renderer_init(cr_renderer* renderer, cr_scene* scene, lc_get_proc_address_fn get_proc_address, void* user);

/* Renders one frame of `state` at width x height into the bound framebuffer.
 * Returns the first failing call's result (printed with its name). */
lc_result cr_render_frame(cr_renderer* renderer, const cr_state* state, uint32_t width, uint32_t height);

/* The most draws a frame makes: every room part's meshes, the queen, the
 * pawn and the sun. */
#define CR_MAX_FRAME_DRAWS (CR_ROOM_PARTS * CR_FLOOR_TILES + 3)

/* The draws cr_render_frame makes for `state` at width x height, in order,
 * into out[] (and what[], if not NULL: "room", "queen", ...); returns how
 * many. For lc_prepare: the same list, drawn later. */
uint32_t cr_frame_draws(const cr_scene* scene, const cr_state* state, uint32_t width, uint32_t height,
                        lc_draw_desc out[CR_MAX_FRAME_DRAWS], const char* what[CR_MAX_FRAME_DRAWS]);

/* glFinish: frame times are measured up to the GPU's end of the frame. */
void cr_render_finish(cr_renderer* renderer);

/* Reads the bound framebuffer's colour as RGBA8, top row first. */
void cr_render_read(cr_renderer* renderer, uint32_t width, uint32_t height, uint8_t* rgba8);

/* The point on the floor seen at pixel (x, y) (top-left origin) of a
 * width x height frame; returns 0 when that pixel looks above the horizon. */
int cr_render_floor_point(uint32_t width, uint32_t height, float x, float y, float out_xz[2]);

/* The side-by-side comparisons: each panel is the frame with some effects
 * forced on and some off. */
#define CR_MAX_PANELS 4
typedef struct cr_comparison {
    const char* file; /* e.g. "local_vs_infinite.png" */
    const char* what; /* a line for the summary */
    uint32_t panel_count;
    struct {
        const char* label;     /* drawn on the panel (capitals, digits, + - /) */
        uint32_t on, off;      /* CR_* effects forced on and off */
        const cr_glass* glass; /* the queen's glass; NULL = the options' */
    } panels[CR_MAX_PANELS];
    /* A region of the frame (x, y, width, height, as fractions of its size)
     * shown enlarged 2x in each panel's bottom left corner, where the
     * difference is small on screen; all zero = none. */
    float detail[4];
    float time;        /* the moment of the animation shown, in [0, 1); 0 = the pawn in the sun (0.72) */
    float close_up[3]; /* what each panel shows (see cr_renderer.close_up); all zero = the whole frame */
} cr_comparison;
extern const cr_comparison cr_comparisons[];
extern const uint32_t cr_comparison_count;

#endif
