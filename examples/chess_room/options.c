/*
 * options.c — parsing, usage and the progress bar for both programs.
 */
#define _POSIX_C_SOURCE 200809L /* isatty, fileno, also under a strict -std=c99 */

#include "options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char* const effect_names[CR_EFFECT_COUNT] = {"reflections", "refraction",       "cubemap-shadows",
                                                          "shadow-map",  "local-correction", "blending"};

const char* cr_effect_name(uint32_t effect_index) {
    return effect_index < CR_EFFECT_COUNT ? effect_names[effect_index] : "?";
}

static void print_usage(cr_program program, const char* name, FILE* to) {
    const int offscreen = program == CR_PROGRAM_OFFSCREEN;
    fprintf(to, "usage: %s [options]\n\n", name);
    if (offscreen)
        fprintf(to,
                "Bakes the chess room's probes, renders an animation offscreen (the light moving\n"
                "outside the windows, the pawn crossing the floor) and writes the frames, a\n"
                "contact sheet and three comparisons as PNG files.\n\n");
    else
        fprintf(to,
                "Opens a window on the chess room. Arrow keys or WASD move the light (left/right\n"
                "around the room, up/down in height), a mouse drag on the floor moves the pawn,\n"
                "1-6 toggle reflections, refraction, cubemap shadows, shadow map, local\n"
                "correction and blending, space pauses or resumes the animation, Esc or Q quits.\n"
                "The window title shows the frame time and the effects that are on.\n\n");
    fprintf(to, "  --size WxH          frame size (default 640x480)\n");
    if (offscreen) {
        fprintf(to, "  --frames N          frames of animation to render (default 36)\n");
        fprintf(to, "  --out DIR           where the PNG files go (default out/chess_room)\n");
        fprintf(to,
                "  --backend NAME      auto, egl-surfaceless, egl-device or osmesa (default auto:\n"
                "                      LC_PLATFORM if set, else the first that starts)\n");
    } else {
        fprintf(to, "  --frames N          render N animated frames, then exit (default 0: until closed)\n");
        fprintf(to, "  --screenshot FILE   write the last frame shown as a PNG on exit\n");
    }
    fprintf(to,
            "  --cubemap N         probe face size in pixels, 16..2048 (default: the quality's)\n"
            "  --quality Q         low, medium or high (default medium):\n"
            "                        low:    128^2 probe, box-filtered mips, 512^2 shadow map, 1 PCF tap,\n"
            "                                reflections and refraction corrected per vertex\n"
            "                        medium: 256^2 probe, filtered mips (soft shadows by angle),\n"
            "                                1024^2 shadow map, 4 PCF taps, corrected per fragment\n"
            "                        high:   512^2 probe, filtered mips, 2048^2 shadow map, 16 PCF taps\n"
            "  --effects LIST      comma-separated effects to draw: reflections, refraction,\n"
            "                      cubemap-shadows, shadow-map, local-correction, blending\n"
            "                      (of the room's and the alcove's probes), or all, none;\n"
            "                      a name prefixed no- turns that one off (a list of only no-\n"
            "                      names starts from all), e.g. --effects no-shadow-map\n"
            "  --help              this text\n");
}

/* Parses "WxH" into a frame size within 16..4096 each. */
static int parse_size(const char* s, uint32_t* w, uint32_t* h) {
    char* end;
    const long a = strtol(s, &end, 10);
    if (*end != 'x' && *end != 'X') return 0;
    const long b = strtol(end + 1, &end, 10);
    if (*end || a < 16 || b < 16 || a > 4096 || b > 4096) return 0;
    *w = (uint32_t)a;
    *h = (uint32_t)b;
    return 1;
}

static int parse_count(const char* s, long lo, long hi, uint32_t* out) {
    char* end;
    const long v = strtol(s, &end, 10);
    if (end == s || *end || v < lo || v > hi) return 0;
    *out = (uint32_t)v;
    return 1;
}

/* A comma list of effect names, "all", "none" and "no-NAME". */
static int parse_effects(const char* list, uint32_t* out) {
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

int cr_options_parse(cr_program program, int argc, char** argv, cr_options* out) {
    const int offscreen = program == CR_PROGRAM_OFFSCREEN;
    memset(out, 0, sizeof *out);
    out->width = 640;
    out->height = 480;
    out->frames = offscreen ? 36 : 0;
    out->out_dir = "out/chess_room";
    out->quality = CR_QUALITY_MEDIUM;
    out->effects = CR_ALL_EFFECTS;
    const char* name = argc > 0 ? argv[0] : "chess_room";
    for (int i = 1; i < argc; ++i) {
        const char* opt = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : NULL;
        int ok = 1;
        if (!strcmp(opt, "--help") || !strcmp(opt, "-h")) {
            print_usage(program, name, stdout);
            return 1;
        }
        if (!strcmp(opt, "--size") && value) {
            ok = parse_size(value, &out->width, &out->height);
        } else if (!strcmp(opt, "--frames") && value) {
            ok = parse_count(value, offscreen ? 1 : 0, 100000, &out->frames);
        } else if (!strcmp(opt, "--out") && value && offscreen) {
            out->out_dir = value;
        } else if (!strcmp(opt, "--backend") && value && offscreen) {
            ok = lc_platform_backend_from_name(value, &out->backend);
        } else if (!strcmp(opt, "--screenshot") && value && !offscreen) {
            out->screenshot = value;
        } else if (!strcmp(opt, "--cubemap") && value) {
            ok = parse_count(value, 16, 2048, &out->cubemap_size);
        } else if (!strcmp(opt, "--quality") && value) {
            if (!strcmp(value, "low"))
                out->quality = CR_QUALITY_LOW;
            else if (!strcmp(value, "medium"))
                out->quality = CR_QUALITY_MEDIUM;
            else if (!strcmp(value, "high"))
                out->quality = CR_QUALITY_HIGH;
            else
                ok = 0;
        } else if (!strcmp(opt, "--effects") && value) {
            ok = parse_effects(value, &out->effects);
        } else {
            fprintf(stderr, "%s: unknown option or missing value: %s\n", name, opt);
            print_usage(program, name, stderr);
            return 2;
        }
        if (!ok) {
            fprintf(stderr, "%s: bad value for %s: %s\n", name, opt, value);
            print_usage(program, name, stderr);
            return 2;
        }
        ++i; /* every option but --help takes a value */
    }
    return 0;
}

void cr_options_scene_settings(const cr_options* options, cr_scene_settings* out) {
    static const cr_scene_settings by_quality[3] = {
        {128, LC_MIPS_GENERATE, 512, 1, LC_CORRECTION_PER_VERTEX, 0, 0},
        {256, LC_MIPS_FILTERED, 1024, 4, LC_CORRECTION_PER_FRAGMENT, 0, 0},
        {512, LC_MIPS_FILTERED, 2048, 16, LC_CORRECTION_PER_FRAGMENT, 0, 0},
    };
    *out = by_quality[options->quality];
    if (options->cubemap_size) out->cubemap_size = options->cubemap_size;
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
