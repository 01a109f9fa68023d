/*
 * chess_room — the main job: the chess room, offscreen.
 *
 * Bakes the room's and the alcove's probes once, then renders an animation
 * in which the light moves outside the windows (no re-bake: the cubemap
 * shadows follow it) and the pawn crosses the floor casting a shadow-map
 * shadow, reflected in the floor through the realtime probe (a lit bake,
 * re-baked a few faces a frame, so the walls' sun patches move in it too).
 * Writes every frame, a contact sheet of some of them, and six
 * side-by-side comparisons (infinite cubemap vs local correction; no
 * shadows vs cubemap shadows vs both; the room's probe alone vs the room's
 * and the alcove's blended; the static probe vs the realtime one; the
 * realtime probe baked unlit vs lit; the glass queen close up, one
 * refracting interface vs two (the sphere model) vs two (out through her
 * back faces) vs those with dispersion) as PNG files, and
 * prints what it ran
 * on and how long things took, the frame with and without the realtime
 * probe.
 *
 *   chess_room [--size WxH] [--frames N] [--out DIR] [--backend NAME]
 *              [--cubemap N] [--quality low|medium|high] [--effects LIST]
 *              [--probe-budget FACES] [--no-realtime-probe]
 *              [--glass one|sphere|slab|back] [--dispersion X]
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, also under a strict -std=c99 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "image.h"
#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "options.h"
#include "render.h"
#include "scene.h"

/* The moment of the animation the comparisons show: the pawn in the sun. */
static const float comparison_time = 0.72f;

static double now_seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

static int compare_doubles(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

/* The label scale that reads well on a frame of this height. */
static uint32_t label_scale(uint32_t height) { return height >= 360 ? 2 : 1; }

/* The median of n values (sorted in place). */
static double median(double* values, uint32_t n) {
    qsort(values, n, sizeof(double), compare_doubles);
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/* Renders frame i of the animation with `effects`; *ms: its time to
 * glFinish (the realtime probe's step included). */
static int render_timed(cr_renderer* renderer, const cr_options* o, uint32_t i, uint32_t effects, double* ms) {
    cr_state state;
    state.effects = effects;
    cr_state_animate(&state, (float)i / (float)o->frames);
    const double t0 = now_seconds();
    const int ok = cr_render_frame(renderer, &state, o->width, o->height) == LC_OK;
    cr_render_finish(renderer);
    *ms = 1e3 * (now_seconds() - t0);
    return ok;
}

/* Renders the animation: every frame to DIR/frame_NNN.png, some into the
 * contact sheet. Fills frame_ms with each frame's time to glFinish and, if
 * static_ms is not NULL, static_ms with the same frame's drawn once more
 * without the realtime probe (not written): the frames in turn, so that the
 * load of a shared machine weighs on both alike. */
static int render_animation(cr_renderer* renderer, const cr_options* o, cr_image* frame, double* frame_ms,
                            double* static_ms) {
    /* A grid of up to 3x3 frames spread evenly over the animation, at half size. */
    const uint32_t cells = o->frames < 9 ? o->frames : 9, columns = cells < 3 ? cells : 3;
    const uint32_t rows = (cells + columns - 1) / columns, gap = 4, factor = 2;
    const uint32_t cell_w = o->width / factor, cell_h = o->height / factor;
    cr_image sheet;
    if (!cr_image_create(&sheet, columns * cell_w + (columns + 1) * gap, rows * cell_h + (rows + 1) * gap, 24, 24, 28))
        return 0;
    uint32_t next_cell = 0;
    int ok = 1;
    for (uint32_t i = 0; i < o->frames && ok; ++i) {
        ok = render_timed(renderer, o, i, o->effects, &frame_ms[i]);
        if (!ok) break;
        cr_render_read(renderer, o->width, o->height, frame->pixels);
        /* A frame without the probe's step leaves its re-bake where it was. */
        if (static_ms && !render_timed(renderer, o, i, o->effects & ~(uint32_t)CR_REALTIME_PROBE, &static_ms[i])) {
            ok = 0;
            break;
        }
        char path[1100];
        snprintf(path, sizeof path, "%s/frame_%03u.png", o->out_dir, i);
        ok = cr_image_write(frame, path);
        /* Cell k shows frame k * (frames - 1) / (cells - 1). */
        if (next_cell < cells && i == (cells > 1 ? next_cell * (o->frames - 1) / (cells - 1) : 0)) {
            const uint32_t x = gap + (next_cell % columns) * (cell_w + gap),
                           y = gap + (next_cell / columns) * (cell_h + gap);
            cr_image_blit(&sheet, x, y, frame, factor);
            char label[32];
            snprintf(label, sizeof label, "FRAME %u", i);
            cr_image_label(&sheet, x + 4, y + 4, label, 1);
            ++next_cell;
        }
        cr_show_progress("frames", i + 1, o->frames, NULL);
    }
    if (ok) {
        char path[1100];
        snprintf(path, sizeof path, "%s/contact_sheet.png", o->out_dir);
        ok = cr_image_write(&sheet, path);
    }
    cr_image_destroy(&sheet);
    return ok;
}

/* Each comparison: the same moment, once per panel's effects (and glass),
 * side by side, close up where it says. Each panel re-bakes the realtime
 * probe whole, so that its pawn stands where the pawn does and it is lit
 * as the panel's effects say; the realtime probe's own comparisons are
 * left out where there is none. */
static int render_comparisons(cr_renderer* renderer, const cr_options* o, cr_image* frame) {
    const uint32_t gap = 4;
    cr_scene* scene = renderer->scene;
    for (uint32_t c = 0; c < cr_comparison_count; ++c) {
        const cr_comparison* cmp = &cr_comparisons[c];
        cr_state moment;
        cr_state_animate(&moment, cmp->time > 0.0f ? cmp->time : comparison_time);
        if ((cmp->panels[cmp->panel_count - 1].on & CR_REALTIME_PROBE) && !scene->probe_realtime.id) {
            printf("  (no %s: --probe-budget 0, no realtime probe)\n", cmp->file);
            continue;
        }
        cr_image image;
        if (!cr_image_create(&image, cmp->panel_count * o->width + (cmp->panel_count - 1) * gap, o->height, 255, 255,
                             255))
            return 0;
        int ok = 1;
        for (uint32_t p = 0; p < cmp->panel_count && ok; ++p) {
            cr_state state = moment;
            state.effects = (o->effects | cmp->panels[p].on) & ~cmp->panels[p].off;
            renderer->realtime_whole = 1;
            /* The panel's glass and view for this frame only. */
            scene->glass = cmp->panels[p].glass ? *cmp->panels[p].glass : o->glass;
            memcpy(renderer->close_up, cmp->close_up, sizeof renderer->close_up);
            ok = cr_render_frame(renderer, &state, o->width, o->height) == LC_OK;
            scene->glass = o->glass;
            memset(renderer->close_up, 0, sizeof renderer->close_up);
            if (!ok) break;
            cr_render_read(renderer, o->width, o->height, frame->pixels);
            const uint32_t x = p * (o->width + gap), scale = label_scale(o->height);
            cr_image_blit(&image, x, 0, frame, 1);
            if (cmp->detail[2] > 0.0f) {
                const uint32_t zoom = 2, border = scale;
                const uint32_t sx = (uint32_t)(cmp->detail[0] * (float)o->width),
                               sy = (uint32_t)(cmp->detail[1] * (float)o->height),
                               sw = (uint32_t)(cmp->detail[2] * (float)o->width),
                               sh = (uint32_t)(cmp->detail[3] * (float)o->height);
                cr_image_zoom(&image, x, o->height - sh * zoom - 2 * border, frame, sx, sy, sw, sh, zoom, border);
            }
            cr_image_label(&image, x + 4 * scale, 4 * scale, cmp->panels[p].label, scale);
        }
        char path[1100];
        snprintf(path, sizeof path, "%s/%s", o->out_dir, cmp->file);
        if (ok) ok = cr_image_write(&image, path);
        cr_image_destroy(&image);
        if (!ok) return 0;
        printf("  %s: %s\n", path, cmp->what);
    }
    return 1;
}

int main(int argc, char** argv) {
    const double start = now_seconds();
    cr_options o;
    const int parsed = cr_options_parse(CR_PROGRAM_OFFSCREEN, argc, argv, &o);
    if (parsed) return parsed == 1 ? 0 : 2;

    lc_platform_desc pd = {0};
    pd.backend = o.backend;
    pd.width = o.width;
    pd.height = o.height;
    char error[512];
    lc_platform* platform = lc_platform_create(&pd, error, sizeof error);
    if (!platform) {
        fprintf(stderr, "chess_room: %s\n", error);
        return 1;
    }
    const char* backend = lc_platform_backend_name(lc_platform_get_backend(platform));
    printf("chess room: %ux%u, %u frames, on %s: %s (%s)\n", o.width, o.height, o.frames, backend,
           lc_platform_renderer(platform), lc_platform_gl_version(platform));

    lc_context_desc cd = {0};
    cd.get_proc_address = lc_platform_get_proc_address;
    cd.loader_user = platform;
    cd.log = print_log;
    lc_context* ctx = NULL;
    lc_result r = lc_context_create(&cd, &ctx);
    if (r != LC_OK) {
        fprintf(stderr, "chess_room: lc_context_create: %s\n", lc_result_string(r));
        lc_platform_destroy(platform);
        return 1;
    }

    int status = 1;
    cr_scene scene;
    cr_renderer renderer;
    cr_image frame = {0};
    /* Each frame's time, then (comparing) each frame's without the realtime probe. */
    double* frame_ms = malloc(2 * (size_t)o.frames * sizeof(double));
    double* static_ms = frame_ms ? frame_ms + o.frames : NULL;
    const int compare = (o.effects & CR_REALTIME_PROBE) != 0;
    cr_scene_settings settings;
    cr_options_scene_settings(&o, &settings);
    printf("baking the probes: %u^2 faces (the alcove's half that), %s mips; shadow map %u^2, %u PCF taps\n",
           settings.cubemap_size, settings.mips == LC_MIPS_FILTERED ? "filtered" : "box-filtered",
           settings.shadow_map_size, settings.shadow_map_taps);
    fflush(stdout);
    if (!frame_ms || !cr_image_create(&frame, o.width, o.height, 0, 0, 0) ||
        cr_scene_create(ctx, &settings, &scene) != LC_OK) {
        free(frame_ms);
        cr_image_destroy(&frame);
        lc_context_destroy(ctx);
        lc_platform_destroy(platform);
        return 1;
    }
    printf("  baked in %.3f s (room) + %.3f s (alcove)\n", scene.bake_seconds, scene.alcove_bake_seconds);
    if (scene.probe_realtime.id)
        printf(
            "  realtime probe: %u^2 faces on the GPU, box-filtered mips, baked in %.3f s; re-baked %u face%s a "
            "frame\n",
            settings.cubemap_size, scene.realtime_bake_seconds, settings.realtime_faces,
            settings.realtime_faces == 1 ? "" : "s");
    else
        printf("  no realtime probe (--probe-budget 0): the floors reflect the static probe\n");
    printf("rendering %u frames into %s/\n", o.frames, o.out_dir);
    fflush(stdout);

    if (cr_renderer_init(&renderer, &scene, lc_platform_get_proc_address, platform) && cr_make_directories(o.out_dir) &&
        render_animation(&renderer, &o, &frame, frame_ms, compare ? static_ms : NULL)) {
        const double median_ms = median(frame_ms, o.frames);
        const double static_median_ms = compare ? median(static_ms, o.frames) : 0.0;
        printf("wrote:\n  %s/frame_000.png .. frame_%03u.png: the animation\n", o.out_dir, o.frames - 1);
        printf("  %s/contact_sheet.png: %u of its frames\n", o.out_dir, o.frames < 9 ? o.frames : 9);
        if (render_comparisons(&renderer, &o, &frame)) {
            printf("summary: backend %s, renderer %s\n", backend, lc_platform_renderer(platform));
            printf("  bake %.3f s + alcove %.3f s, median frame %.1f ms (to glFinish, %ux%u), total %.1f s\n",
                   scene.bake_seconds, scene.alcove_bake_seconds, median_ms, o.width, o.height, now_seconds() - start);
            if (compare)
                printf(
                    "  median frame %.1f ms with the realtime probe (%u face%s a frame), %.1f ms without "
                    "(the static probe, the same %u frames)\n",
                    median_ms, o.probe_budget, o.probe_budget == 1 ? "" : "s", static_median_ms, o.frames);
            status = 0;
        }
    }
    cr_scene_destroy(&scene);
    cr_image_destroy(&frame);
    free(frame_ms);
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    return status;
}
