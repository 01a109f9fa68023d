/*
 * options.c — the options of both programs (parsed by examples/common/cli.c),
 * what a quality means, and the progress bar.
 */
#define _POSIX_C_SOURCE 200809L /* isatty, fileno, also under a strict -std=c99 */

#include "options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static const char* const effect_names[CR_EFFECT_COUNT] = {"reflections",    "refraction",       "cubemap-shadows",
                                                          "shadow-map",     "local-correction", "blending",
                                                          "realtime-probe", "lit-bake"};

/* The realtime probe's faces a frame unless --probe-budget says otherwise.
 * The offscreen animation's frames are a tenth of a second of the pawn's
 * walk apart (36 a loop): a re-bake over three of them would leave its
 * reflection behind it, so there the whole probe is re-baked every frame.
 * The viewer runs at tens of frames a second: a re-bake every third frame
 * keeps up at a third of the cost a frame. */
#define OFFSCREEN_PROBE_BUDGET 6
#define VIEWER_PROBE_BUDGET 2

const char* cr_effect_name(uint32_t effect_index) {
    return effect_index < CR_EFFECT_COUNT ? effect_names[effect_index] : "?";
}

/* "WxH" into a frame size within 16..4096 each (the target: cr_options). */
static int parse_size(const char* const* values, const ex_option* option) {
    const char* s = values[0];
    cr_options* o = (cr_options*)option->target;
    char* end;
    const long a = strtol(s, &end, 10);
    if (*end != 'x' && *end != 'X') return 0;
    const long b = strtol(end + 1, &end, 10);
    if (*end || a < 16 || b < 16 || a > 4096 || b > 4096) return 0;
    o->width = (uint32_t)a;
    o->height = (uint32_t)b;
    return 1;
}

static int parse_quality(const char* const* values, const ex_option* option) {
    static const char* const names[3] = {"low", "medium", "high"};
    for (int q = 0; q < 3; ++q)
        if (!strcmp(values[0], names[q])) {
            *(cr_quality*)option->target = (cr_quality)q;
            return 1;
        }
    return 0;
}

/* A comma list of effect names, "all", "none" and "no-NAME". */
static int parse_effects(const char* const* values, const ex_option* option) {
    const char* list = values[0];
    uint32_t* out = (uint32_t*)option->target;
    uint32_t on = 0, off = 0;
    int any_plain = 0;
    const char* p = list;
    while (*p) {
        const char* comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        int negated = len > 3 && !strncmp(p, "no-", 3);
        const char* name = negated ? p + 3 : p;
        const size_t name_len = negated ? len - 3 : len;
        uint32_t bits = 0;
        if (name_len == 3 && !strncmp(name, "all", 3)) bits = CR_ALL_EFFECTS;
        if (name_len == 4 && !strncmp(name, "none", 4)) bits = CR_ALL_EFFECTS, negated = !negated;
        for (uint32_t i = 0; i < CR_EFFECT_COUNT; ++i)
            if (strlen(effect_names[i]) == name_len && !strncmp(name, effect_names[i], name_len)) bits = 1u << i;
        if (!bits) {
            fprintf(stderr, "unknown effect '%.*s'\n", (int)len, p);
            return 0;
        }
        if (negated) {
            off |= bits;
            on &= ~bits;
        } else {
            on |= bits;
            off &= ~bits;
            any_plain = 1;
        }
        p = comma ? comma + 1 : p + len;
    }
    *out = ((any_plain ? 0u : (uint32_t)CR_ALL_EFFECTS) | on) & ~off;
    return 1;
}

/* --glass's names of the queen's lc_solid, in its order. A new lc_solid
 * without a name here fails to compile (C99 has no static_assert). */
static const char* const glass_names[] = {"one", "sphere", "slab", "back"};
typedef char every_solid_named[EX_COUNT(glass_names) == LC_SOLID_COUNT ? 1 : -1];

static int parse_glass(const char* const* values, const ex_option* option) {
    for (int i = 0; i < EX_COUNT(glass_names); ++i)
        if (!strcmp(values[0], glass_names[i])) {
            *(lc_solid*)option->target = (lc_solid)i;
            return 1;
        }
    return 0;
}

/* A number in lc_material.dispersion's range, [0, 10]. */
static int parse_dispersion(const char* const* values, const ex_option* option) {
    char* end;
    const float x = strtof(values[0], &end);
    if (end == values[0] || *end || !(x >= 0.0f && x <= 10.0f)) return 0;
    *(float*)option->target = x;
    return 1;
}

static const char about_offscreen[] =
    "Bakes the chess room's probes, renders an animation offscreen (the light moving\n"
    "outside the windows, the pawn crossing the floor) and writes the frames, a\n"
    "contact sheet and six comparisons as PNG files.";
static const char about_viewer[] =
    "Opens a window on the chess room. Arrow keys or WASD move the light (left/right\n"
    "around the room, up/down in height), a mouse drag on the floor moves the pawn,\n"
    "1-8 toggle reflections, refraction, cubemap shadows, shadow map, local\n"
    "correction, blending, the realtime probe and its lit bake, space pauses or\n"
    "resumes the animation, Esc or Q quits.\n"
    "The window title shows the frame time and the effects that are on.";

int cr_options_parse(cr_program program, int argc, char** argv, cr_options* out) {
    const int offscreen = program == CR_PROGRAM_OFFSCREEN;
    memset(out, 0, sizeof *out);
    out->width = 640;
    out->height = 480;
    out->frames = offscreen ? 36 : 0;
    out->out_dir = "out/chess_room";
    out->quality = CR_QUALITY_MEDIUM;
    out->effects = CR_ALL_EFFECTS;
    out->probe_budget = offscreen ? OFFSCREEN_PROBE_BUDGET : VIEWER_PROBE_BUDGET;
    out->glass.solid = LC_SOLID_BACK_FACES;
    out->glass.dispersion = 0.0f;
    const ex_option size = {.name = "size",
                            .value_name = "WxH",
                            .help = "frame size (default 640x480)",
                            .parse = parse_size,
                            .target = out};
    const ex_option common[] = {
        {.name = "cubemap",
         .value_name = "N",
         .help = "probe face size in pixels, 16..2048 (default: the quality's)",
         .parse = ex_parse_uint,
         .target = &out->cubemap_size,
         .min = 16,
         .max = 2048},
        {.name = "quality",
         .value_name = "Q",
         .help = "low, medium or high (default medium):\n"
                 "  low:    128^2 probe, box-filtered mips, 512^2 shadow map, 1 PCF tap,\n"
                 "          reflections and refraction corrected per vertex\n"
                 "  medium: 256^2 probe, filtered mips (soft shadows by angle),\n"
                 "          1024^2 shadow map, 4 PCF taps, corrected per fragment\n"
                 "  high:   512^2 probe, filtered mips, 2048^2 shadow map, 16 PCF taps",
         .parse = parse_quality,
         .target = &out->quality},
        {.name = "effects",
         .value_name = "LIST",
         .help = "comma-separated effects to draw: reflections, refraction,\n"
                 "cubemap-shadows, shadow-map, local-correction, blending\n"
                 "(of the room's and the alcove's probes), realtime-probe\n"
                 "(the floors reflect it; off: the static probe), lit-bake\n"
                 "(the realtime probe lit as the room is drawn; off: unlit,\n"
                 "at a guessed exposure), or all, none;\n"
                 "a name prefixed no- turns that one off (a list of only no-\n"
                 "names starts from all), e.g. --effects no-shadow-map",
         .parse = parse_effects,
         .target = &out->effects},
        {.name = "probe-budget",
         .value_name = "FACES",
         .help = offscreen ? "faces of the realtime probe re-baked a frame, 0..6 (default 6:\n"
                             "the whole probe every frame); 0: no realtime probe, the\n"
                             "floors reflect the static probe as the pieces do"
                           : "faces of the realtime probe re-baked a frame, 0..6 (default 2:\n"
                             "the whole probe every 3 frames); 0: no realtime probe, the\n"
                             "floors reflect the static probe as the pieces do",
         .parse = ex_parse_uint,
         .target = &out->probe_budget,
         .min = 0,
         .max = 6},
        {.name = "no-realtime-probe",
         .help = "as --probe-budget 0",
         .parse = ex_parse_flag,
         .target = &out->no_realtime_probe},
        {.name = "glass",
         .value_name = "MODEL",
         .help = "how the glass queen refracts: one, sphere, slab or back\n"
                 "(default back):\n"
                 "  one:    one interface, the front face\n"
                 "  sphere: two, through a sphere of her body's diameter (0.41 m)\n"
                 "  slab:   two, through a pane that thick\n"
                 "  back:   two, out through her own back faces (marched over\n"
                 "          her longest chord, 1.62 m): the closest to a traced\n"
                 "          queen, 2 to 4 ms a frame more than the sphere here\n"
                 "solid or dispersive glass is corrected per fragment at every\n"
                 "quality (the module takes no other)",
         .parse = parse_glass,
         .target = &out->glass.solid},
        {.name = "dispersion",
         .value_name = "X",
         .help = "the queen's dispersion, 20 / Abbe number, 0..10 (default 0:\n"
                 "none, one lookup; crown glass's 0.33 spreads her colours by\n"
                 "less than a pixel at 640x480 and triples her lookups)",
         .parse = parse_dispersion,
         .target = &out->glass.dispersion},
    };
    ex_option options[12];
    int n = 0;
    options[n++] = size;
    if (offscreen) {
        options[n++] = (ex_option){.name = "frames",
                                   .value_name = "N",
                                   .help = "frames of animation to render (default 36)",
                                   .parse = ex_parse_uint,
                                   .target = &out->frames,
                                   .min = 1,
                                   .max = 100000};
        options[n++] = (ex_option){.name = "out",
                                   .value_name = "DIR",
                                   .help = "where the PNG files go (default out/chess_room)",
                                   .parse = ex_parse_string,
                                   .target = &out->out_dir};
        options[n++] = (ex_option)EX_BACKEND_OPTION(&out->backend);
    } else {
        options[n++] = (ex_option){.name = "frames",
                                   .value_name = "N",
                                   .help = "render N animated frames, then exit (default 0: until closed)",
                                   .parse = ex_parse_uint,
                                   .target = &out->frames,
                                   .min = 0,
                                   .max = 100000};
        options[n++] = (ex_option){.name = "screenshot",
                                   .value_name = "FILE",
                                   .help = "write the last frame shown as a PNG on exit",
                                   .parse = ex_parse_string,
                                   .target = &out->screenshot};
    }
    for (int i = 0; i < EX_COUNT(common); ++i) options[n++] = common[i];
    const int parsed = ex_parse_options(argc, argv, offscreen ? about_offscreen : about_viewer, options, n);
    if (out->no_realtime_probe) out->probe_budget = 0;
    if (!out->probe_budget) out->effects &= ~(uint32_t)CR_REALTIME_PROBE; /* there is none to draw with */
    return parsed;
}

void cr_options_scene_settings(const cr_options* options, cr_scene_settings* out) {
    /* The glass is the options', below. */
    static const cr_scene_settings by_quality[3] = {
        {128, LC_MIPS_GENERATE, 512, 1, LC_CORRECTION_PER_VERTEX, 0, 0, 0, {LC_SOLID_NONE, 0.0f}},
        {256, LC_MIPS_FILTERED, 1024, 4, LC_CORRECTION_PER_FRAGMENT, 0, 0, 0, {LC_SOLID_NONE, 0.0f}},
        {512, LC_MIPS_FILTERED, 2048, 16, LC_CORRECTION_PER_FRAGMENT, 0, 0, 0, {LC_SOLID_NONE, 0.0f}},
    };
    *out = by_quality[options->quality];
    if (options->cubemap_size) out->cubemap_size = options->cubemap_size;
    out->realtime_faces = options->probe_budget;
    out->glass = options->glass;
    out->progress = cr_show_progress;
}

void cr_show_progress(const char* stage, uint32_t done, uint32_t total, void* user) {
    static int last = -1;
    (void)user;
    const int width = 30, filled = total ? (int)((uint64_t)done * (uint64_t)width / total) : width;
    const int terminal = isatty(fileno(stderr));
    if (done != total && (!terminal || filled == last)) return;
    last = done == total ? -1 : filled;
    fprintf(stderr, "%s  %-12s [%.*s%*s] %u/%u%s", terminal ? "\r" : "", stage, filled,
            "##############################", width - filled, "", done, total, done == total ? "\n" : "");
}
