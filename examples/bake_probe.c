/*
 * bake_probe — the generation stage as an offline tool.
 *
 * Bakes a cubemap of a built-in scene (a box room with textured walls, a
 * window opening and a half-transparent pane) from a capture point, or loads
 * six face images, then writes it as KTX (as baked, then ASTC 4x4 and 8x8)
 * and as six PNG faces, with a progress bar, and prints sizes and times.
 *
 *   bake_probe [--size N] [--mips none|box|filtered] [--out DIR]
 *              [--load PX NX PY NY PZ NZ] [--backend NAME] [--help]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cli.h"
#include "localcube/localcube.h"
#include "localcube/platform.h"

#define WALL_TEXTURE 64

static const float room_min[3] = {-3.0f, 0.0f, -3.0f};
static const float room_max[3] = {3.0f, 3.0f, 3.0f};
static const float capture[3] = {0.5f, 1.2f, -0.4f};

static double now_seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

/* A one-line progress bar per stage, redrawn in place when it grows. */
static void show_progress(const char* stage, uint32_t done, uint32_t total, void* user) {
    static int last_filled = -1;
    (void)user;
    const int width = 30, filled = total ? (int)((uint64_t)done * width / total) : width;
    if (filled == last_filled && done != total) return;
    last_filled = done == total ? -1 : filled;
    fprintf(stderr, "\r  %-12s [%.*s%*s] %u/%u", stage, filled, "##############################", width - filled, "",
            done, total);
    if (done == total) fputc('\n', stderr);
}

/* Wall w's texture: its own hue and a grid, so the faces are easy to read. */
static void make_wall_texture(int wall, uint8_t* texels) {
    static const uint8_t hues[6][3] = {{200, 70, 60},  {60, 160, 80}, {235, 230, 210},
                                       {150, 120, 90}, {70, 90, 200}, {210, 180, 60}};
    for (int y = 0; y < WALL_TEXTURE; ++y)
        for (int x = 0; x < WALL_TEXTURE; ++x) {
            const int line = x % 16 < 1 || y % 16 < 1;
            uint8_t* t = texels + 4 * (y * WALL_TEXTURE + x);
            for (int c = 0; c < 3; ++c) t[c] = line ? 30 : hues[wall][c];
            t[3] = 255;
        }
}

/* A quad from corner `o` along `u` and `v`, front face toward u x v. */
static lc_result make_quad(lc_context* ctx, const float o[3], const float u[3], const float v[3], lc_mesh* out) {
    float positions[12], normals[12];
    const float texcoords[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    const uint32_t indices[6] = {0, 1, 2, 0, 2, 3};
    const float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (int i = 0; i < 3; ++i) {
        positions[0 + i] = o[i];
        positions[3 + i] = o[i] + u[i];
        positions[6 + i] = o[i] + u[i] + v[i];
        positions[9 + i] = o[i] + v[i];
        for (int k = 0; k < 4; ++k) normals[3 * k + i] = n[i];
    }
    lc_mesh_desc d = {0};
    d.positions = positions;
    d.normals = normals;
    d.texcoords = texcoords;
    d.vertex_count = 4;
    d.indices = indices;
    d.index_count = 6;
    return lc_mesh_create(ctx, &d, out);
}

/* The built-in scene as bake items: five textured walls, the +X wall with
 * a window (left as an opening), and a green pane, 60% transparent. */
static lc_result build_scene(lc_context* ctx, lc_bake_item* items, uint32_t* count) {
    const float* lo = room_min;
    const float* hi = room_max;
    const float ex = hi[0] - lo[0], ey = hi[1] - lo[1], ez = hi[2] - lo[2];
    /* Each wall: corner, u, v (inward normal = u x v), and whether it is whole. */
    const float walls[6][3][3] = {
        {{hi[0], lo[1], lo[2]}, {0, 0, ez}, {0, ey, 0}}, {{lo[0], lo[1], lo[2]}, {0, ey, 0}, {0, 0, ez}},
        {{lo[0], hi[1], lo[2]}, {ex, 0, 0}, {0, 0, ez}}, {{lo[0], lo[1], lo[2]}, {0, 0, ez}, {ex, 0, 0}},
        {{lo[0], lo[1], hi[2]}, {0, ey, 0}, {ex, 0, 0}}, {{lo[0], lo[1], lo[2]}, {ex, 0, 0}, {0, ey, 0}},
    };
    static uint8_t texels[6][WALL_TEXTURE * WALL_TEXTURE * 4];
    uint32_t n = 0;
    for (int w = 0; w < 6; ++w) {
        lc_result r;
        if (w == 0) {
            /* The +X wall: a frame of four quads around a window opening. */
            const float x = hi[0];
            const float parts[4][3][3] = {
                {{x, lo[1], lo[2]}, {0, 0, ez}, {0, 1.0f, 0}},         /* below the window */
                {{x, 2.2f, lo[2]}, {0, 0, ez}, {0, hi[1] - 2.2f, 0}},  /* above */
                {{x, 1.0f, lo[2]}, {0, 0, 2.0f}, {0, 1.2f, 0}},        /* left */
                {{x, 1.0f, 1.0f}, {0, 0, hi[2] - 1.0f}, {0, 1.2f, 0}}, /* right */
            };
            make_wall_texture(w, texels[w]);
            lc_texture_desc td = {0};
            td.image.width = td.image.height = WALL_TEXTURE;
            td.image.pixels = texels[w];
            lc_texture texture;
            if ((r = lc_texture_create(ctx, &td, &texture)) != LC_OK) return r;
            for (int p = 0; p < 4; ++p, ++n) {
                memset(&items[n], 0, sizeof items[n]);
                if ((r = make_quad(ctx, parts[p][0], parts[p][1], parts[p][2], &items[n].mesh)) != LC_OK) return r;
                items[n].material.base_color[0] = items[n].material.base_color[1] = items[n].material.base_color[2] = 1;
                items[n].material.base_texture = texture;
            }
            continue;
        }
        memset(&items[n], 0, sizeof items[n]);
        if ((r = make_quad(ctx, walls[w][0], walls[w][1], walls[w][2], &items[n].mesh)) != LC_OK) return r;
        make_wall_texture(w, texels[w]);
        lc_texture_desc td = {0};
        td.image.width = td.image.height = WALL_TEXTURE;
        td.image.pixels = texels[w];
        if ((r = lc_texture_create(ctx, &td, &items[n].material.base_texture)) != LC_OK) return r;
        items[n].material.base_color[0] = items[n].material.base_color[1] = items[n].material.base_color[2] = 1;
        ++n;
    }
    /* The pane, in front of the -Z wall, double-sided. */
    const float o[3] = {-1.5f, 0.4f, lo[2] + 0.8f}, u[3] = {2.5f, 0, 0}, v[3] = {0, 1.8f, 0};
    memset(&items[n], 0, sizeof items[n]);
    lc_result r = make_quad(ctx, o, u, v, &items[n].mesh);
    if (r != LC_OK) return r;
    items[n].material.base_color[1] = 0.8f;
    items[n].material.transparency = 0.6f;
    items[n].material.double_sided = 1;
    *count = n + 1;
    return LC_OK;
}

static long file_size(const char* path) {
    struct stat s;
    return stat(path, &s) == 0 ? (long)s.st_size : -1;
}

/* --mips: none, box or filtered. */
static int parse_mips(const char* const* values, const ex_option* option) {
    static const struct {
        const char* name;
        lc_mip_mode mode;
    } modes[3] = {{"none", LC_MIPS_NONE}, {"box", LC_MIPS_GENERATE}, {"filtered", LC_MIPS_FILTERED}};
    for (int i = 0; i < 3; ++i)
        if (!strcmp(values[0], modes[i].name)) {
            *(lc_mip_mode*)option->target = modes[i].mode;
            return 1;
        }
    return 0;
}

int main(int argc, char** argv) {
    uint32_t size = 256;
    lc_mip_mode mips = LC_MIPS_FILTERED;
    const char* out_dir = "out/bake";
    const char* load[6] = {0};
    lc_platform_desc platform_desc = {0};
    platform_desc.width = platform_desc.height = 16;
    const ex_option options[] = {
        {.name = "size",
         .value_name = "N",
         .help = "face size in pixels, 1..4096 (default 256)",
         .parse = ex_parse_uint,
         .target = &size,
         .min = 1,
         .max = 4096},
        {.name = "mips",
         .value_name = "MODE",
         .help = "none, box or filtered (default filtered)",
         .parse = parse_mips,
         .target = &mips},
        {.name = "out",
         .value_name = "DIR",
         .help = "where the KTX and PNG files go (default out/bake)",
         .parse = ex_parse_string,
         .target = &out_dir},
        {.name = "load",
         .value_name = "PX NX PY NY PZ NZ",
         .help = "load six face images instead of baking the built-in room",
         .parse = ex_parse_strings,
         .target = load,
         .values = 6},
        EX_BACKEND_OPTION(&platform_desc.backend),
    };
    const int parsed = ex_parse_options(argc, argv,
                                        "Bakes a cubemap of a built-in room (or loads six faces) and writes it as\n"
                                        "KTX (as baked, ASTC 4x4 and 8x8) and as six PNG faces.",
                                        options, EX_COUNT(options));
    if (parsed) return parsed == 1 ? 0 : 2;

    char error[512];
    lc_platform* platform = lc_platform_create(&platform_desc, error, sizeof error);
    if (!platform) {
        fprintf(stderr, "bake_probe: %s\n", error);
        return 1;
    }
    lc_context_desc context_desc = {0};
    context_desc.get_proc_address = lc_platform_get_proc_address;
    context_desc.loader_user = platform;
    context_desc.log = print_log;
    lc_context* ctx = NULL;
    if (lc_context_create(&context_desc, &ctx) != LC_OK) {
        lc_platform_destroy(platform);
        return 1;
    }
    mkdir("out", 0755);
    mkdir(out_dir, 0755);

    lc_cubemap cubemap = {0};
    lc_result r;
    double t0 = now_seconds();
    if (load[0]) {
        lc_cubemap_file_desc d = {0};
        memcpy(d.face_paths, load, sizeof d.face_paths);
        d.mips = mips;
        printf("loading six faces (%s ...)\n", load[0]);
        fflush(stdout);
        r = lc_cubemap_load(ctx, &d, &cubemap);
    } else {
        lc_bake_item items[16];
        uint32_t count = 0;
        r = build_scene(ctx, items, &count);
        lc_bake_desc d = {0};
        memcpy(d.position, capture, sizeof capture);
        d.size = size;
        d.mips = mips;
        d.items = items;
        d.item_count = count;
        d.background[0] = 0.55f;
        d.background[1] = 0.7f;
        d.background[2] = 0.95f; /* sky, seen through the window; its alpha is 0 */
        d.progress = show_progress;
        d.label = "built-in room";
        printf("baking the built-in room, %u^2 faces, from (%.1f, %.1f, %.1f)\n", size, capture[0], capture[1],
               capture[2]);
        fflush(stdout);
        if (r == LC_OK) r = lc_cubemap_bake(ctx, &d, &cubemap);
    }
    const double bake_seconds = now_seconds() - t0;
    if (r != LC_OK) {
        fprintf(stderr, "bake_probe: %s\n", lc_result_string(r));
        lc_context_destroy(ctx);
        lc_platform_destroy(platform);
        return 1;
    }
    printf("  %s in %.3f s\n", load[0] ? "loaded" : "baked", bake_seconds);

    static const struct {
        const char* file;
        lc_ktx_encoding encoding;
    } outputs[] = {
        {"probe.ktx", LC_KTX_AS_IS}, {"probe_astc4x4.ktx", LC_KTX_ASTC_4x4}, {"probe_astc8x8.ktx", LC_KTX_ASTC_8x8}};
    int status = 0;
    for (size_t i = 0; i < sizeof outputs / sizeof outputs[0] && status == 0; ++i) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", out_dir, outputs[i].file);
        lc_ktx_save_desc save = {0};
        save.path = path;
        save.encoding = outputs[i].encoding;
        save.progress = show_progress;
        printf("saving %s\n", outputs[i].file);
        fflush(stdout);
        t0 = now_seconds();
        r = lc_cubemap_save_ktx(ctx, cubemap, &save);
        if (r != LC_OK) {
            fprintf(stderr, "bake_probe: saving %s: %s\n", path, lc_result_string(r));
            status = 1;
        } else {
            printf("  wrote %s: %ld bytes in %.3f s\n", path, file_size(path), now_seconds() - t0);
        }
    }
    if (status == 0) {
        char prefix[1024];
        snprintf(prefix, sizeof prefix, "%s/face", out_dir);
        r = lc_cubemap_save_png_faces(ctx, cubemap, prefix);
        if (r == LC_OK)
            printf("  wrote %s_{px,nx,py,ny,pz,nz}.png\n", prefix);
        else
            fprintf(stderr, "bake_probe: PNG faces: %s\n", lc_result_string(r)), status = 1;
    }
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    return status;
}
