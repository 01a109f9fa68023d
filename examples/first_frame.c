/*
 * first_frame — the smallest whole use of localcube, through its C API only.
 *
 * It starts an offscreen context, bakes a cubemap of a simple box room from a
 * capture point (procedurally: each texel is the wall its direction meets),
 * and draws a mirror sphere and a mirror floor twice: with the cubemap as if
 * it were infinitely far, and locally corrected against the room's box. The
 * two frames are written side by side (infinite left, local right) as a PNG.
 *
 *   first_frame [--backend auto|egl-surfaceless|egl-device|osmesa] [--size N] [--out PATH]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "localcube/localcube.h"
#include "localcube/platform.h"

#define SPHERE_RINGS 48
#define SPHERE_SEGMENTS 96
#define FACE_SIZE 256

/* The room: a box with the capture point off its centre. */
static const float room_min[3] = {-3.0f, 0.0f, -3.0f};
static const float room_max[3] = {3.0f, 3.0f, 3.0f};
static const float capture[3] = {0.0f, 1.5f, 0.0f};
static const float sphere_centre[3] = {1.4f, 0.9f, -0.6f};
static const float sphere_radius = 0.8f;
static const float eye[3] = {-1.8f, 1.9f, 2.4f};

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

/* A UV sphere around `sphere_centre`: positions, and unit normals. */
static void make_sphere(float* positions, float* normals, uint32_t* indices) {
    const float pi = 3.14159265358979f;
    for (int r = 0; r <= SPHERE_RINGS; ++r) {
        const float theta = pi * (float)r / SPHERE_RINGS;
        for (int s = 0; s <= SPHERE_SEGMENTS; ++s) {
            const float phi = 2.0f * pi * (float)s / SPHERE_SEGMENTS;
            const float n[3] = {sinf(theta) * cosf(phi), cosf(theta), -sinf(theta) * sinf(phi)};
            for (int i = 0; i < 3; ++i) {
                *normals++ = n[i];
                *positions++ = sphere_centre[i] + sphere_radius * n[i];
            }
        }
    }
    for (int r = 0; r < SPHERE_RINGS; ++r) {
        for (int s = 0; s < SPHERE_SEGMENTS; ++s) {
            const uint32_t a = (uint32_t)(r * (SPHERE_SEGMENTS + 1) + s), b = a + SPHERE_SEGMENTS + 1;
            *indices++ = a;
            *indices++ = b;
            *indices++ = a + 1;
            *indices++ = a + 1;
            *indices++ = b;
            *indices++ = b + 1;
        }
    }
}

/* The colour of the room's wall at point p on it: a hue per wall and a
 * dark line every half metre, so a misplaced reflection is easy to see. */
static void wall_color(const float p[3], int wall, uint8_t out[3]) {
    static const uint8_t hues[6][3] = {{200, 70, 60},  {60, 160, 80}, {235, 230, 210},
                                       {150, 120, 90}, {70, 90, 200}, {210, 180, 60}};
    int line = 0;
    for (int i = 0; i < 3; ++i) {
        const float f = p[i] * 2.0f - floorf(p[i] * 2.0f);
        if (i != wall / 2 && (f < 0.04f || f > 0.96f)) line = 1;
    }
    for (int c = 0; c < 3; ++c) out[c] = line ? 25 : hues[wall][c];
}

/* One cubemap face seen from `capture`: each texel's direction (the GL face
 * conventions) is followed to the wall it meets. This stands in for the
 * generation stage, which renders a real scene into the faces. */
static void bake_face(int face, uint8_t* pixels) {
    for (int y = 0; y < FACE_SIZE; ++y) {
        for (int x = 0; x < FACE_SIZE; ++x) {
            const float sc = 2.0f * ((float)x + 0.5f) / FACE_SIZE - 1.0f;
            const float tc = 2.0f * ((float)y + 0.5f) / FACE_SIZE - 1.0f;
            const float dirs[6][3] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                      {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
            const float* d = dirs[face];
            float t = 1e30f;
            int wall = 0;
            for (int i = 0; i < 3; ++i) { /* the wall ahead on each axis; the nearest one wins */
                if (d[i] == 0.0f) continue;
                const float ti = ((d[i] > 0 ? room_max[i] : room_min[i]) - capture[i]) / d[i];
                if (ti < t) {
                    t = ti;
                    wall = 2 * i + (d[i] < 0);
                }
            }
            const float p[3] = {capture[0] + t * d[0], capture[1] + t * d[1], capture[2] + t * d[2]};
            uint8_t* texel = pixels + 4 * (y * FACE_SIZE + x);
            wall_color(p, wall, texel);
            texel[3] = 255;
        }
    }
}

/* Column-major perspective * look-at, written out to stay dependency-free. */
static void view_projection(const float from[3], const float to[3], float aspect, float out[16]) {
    const float f = 1.0f / tanf(0.5f * 1.0f), near = 0.05f, far = 50.0f;
    float z[3] = {from[0] - to[0], from[1] - to[1], from[2] - to[2]};
    float len = sqrtf(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    for (int i = 0; i < 3; ++i) z[i] /= len;
    float x[3] = {z[2], 0.0f, -z[0]}; /* up is +Y */
    len = sqrtf(x[0] * x[0] + x[2] * x[2]);
    x[0] /= len;
    x[2] /= len;
    const float y[3] = {z[1] * x[2], z[2] * x[0] - z[0] * x[2], -z[1] * x[0]};
    const float view[16] = {x[0],
                            y[0],
                            z[0],
                            0,
                            x[1],
                            y[1],
                            z[1],
                            0,
                            x[2],
                            y[2],
                            z[2],
                            0,
                            -(x[0] * from[0] + x[1] * from[1] + x[2] * from[2]),
                            -(y[0] * from[0] + y[1] * from[1] + y[2] * from[2]),
                            -(z[0] * from[0] + z[1] * from[1] + z[2] * from[2]),
                            1};
    const float proj[16] = {
        f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, 2 * far * near / (near - far), 0};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            float sum = 0;
            for (int k = 0; k < 4; ++k) sum += proj[k * 4 + r] * view[c * 4 + k];
            out[c * 4 + r] = sum;
        }
}

/* The room's six walls as inward-facing quads (4 vertices each). */
static void make_walls(float* positions, float* normals, uint32_t* indices) {
    for (int wall = 0; wall < 6; ++wall) {
        const int axis = wall / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int at_max = wall % 2 == 0; /* +X, -X, +Y, ... as cubemap faces */
        const float inward = at_max ? -1.0f : 1.0f;
        /* Corners in (u, v) order; flipped on one side so both face inward. */
        const float us[4] = {0, 1, 1, 0}, vs[4] = {0, 0, 1, 1};
        for (int k = 0; k < 4; ++k) {
            const int c = at_max ? 3 - k : k;
            float* p = positions + (wall * 4 + k) * 3;
            float* n = normals + (wall * 4 + k) * 3;
            p[axis] = at_max ? room_max[axis] : room_min[axis];
            p[u] = us[c] ? room_max[u] : room_min[u];
            p[v] = vs[c] ? room_max[v] : room_min[v];
            n[0] = n[1] = n[2] = 0.0f;
            n[axis] = inward;
        }
        const uint32_t base = (uint32_t)wall * 4;
        const uint32_t quad[6] = {base, base + 1, base + 2, base, base + 2, base + 3};
        memcpy(indices + wall * 6, quad, sizeof quad);
    }
}

static int fail(const char* what, lc_result result) {
    fprintf(stderr, "first_frame: %s: %s\n", what, lc_result_string(result));
    return 1;
}

/* Registers the scene, draws it with each probe, copies each frame into its
 * half of `image` (2 * size wide). Returns 0 on success. */
static int render(lc_context* ctx, lc_platform* platform, uint8_t* image) {
    static float positions[(SPHERE_RINGS + 1) * (SPHERE_SEGMENTS + 1) * 3];
    static float normals[(SPHERE_RINGS + 1) * (SPHERE_SEGMENTS + 1) * 3];
    static uint32_t indices[SPHERE_RINGS * SPHERE_SEGMENTS * 6];
    make_sphere(positions, normals, indices);
    lc_mesh_desc sphere_desc = {0};
    sphere_desc.positions = positions;
    sphere_desc.normals = normals;
    sphere_desc.vertex_count = (SPHERE_RINGS + 1) * (SPHERE_SEGMENTS + 1);
    sphere_desc.indices = indices;
    sphere_desc.index_count = SPHERE_RINGS * SPHERE_SEGMENTS * 6;
    sphere_desc.label = "sphere";
    lc_mesh sphere;
    lc_result r = lc_mesh_create(ctx, &sphere_desc, &sphere);
    if (r != LC_OK) return fail("lc_mesh_create(sphere)", r);

    /* A mirror over most of the floor, a hair above it (inside the box). */
    const float floor_positions[12] = {-2.5f, 0.01f, 2.5f, 2.5f, 0.01f, 2.5f, 2.5f, 0.01f, -2.5f, -2.5f, 0.01f, -2.5f};
    const float floor_normals[12] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
    const uint32_t floor_indices[6] = {0, 1, 2, 0, 2, 3};
    lc_mesh_desc floor_desc = {0};
    floor_desc.positions = floor_positions;
    floor_desc.normals = floor_normals;
    floor_desc.vertex_count = 4;
    floor_desc.indices = floor_indices;
    floor_desc.index_count = 6;
    floor_desc.label = "floor";
    lc_mesh floor_mesh;
    r = lc_mesh_create(ctx, &floor_desc, &floor_mesh);
    if (r != LC_OK) return fail("lc_mesh_create(floor)", r);

    /* The walls are drawn from the cubemap itself: looking straight through
     * (ior 1) from a point on the box, corrected, reads the texel C->P, the
     * wall's own colour. Both halves of the picture show the same room. */
    float wall_positions[72], wall_normals[72];
    uint32_t wall_indices[36];
    make_walls(wall_positions, wall_normals, wall_indices);
    lc_mesh_desc walls_desc = {0};
    walls_desc.positions = wall_positions;
    walls_desc.normals = wall_normals;
    walls_desc.vertex_count = 24;
    walls_desc.indices = wall_indices;
    walls_desc.index_count = 36;
    walls_desc.label = "walls";
    lc_mesh walls;
    r = lc_mesh_create(ctx, &walls_desc, &walls);
    if (r != LC_OK) return fail("lc_mesh_create(walls)", r);

    static uint8_t faces[6][FACE_SIZE * FACE_SIZE * 4];
    lc_cubemap_desc cubemap_desc = {0};
    for (int f = 0; f < 6; ++f) {
        bake_face(f, faces[f]);
        cubemap_desc.faces[f].width = cubemap_desc.faces[f].height = FACE_SIZE;
        cubemap_desc.faces[f].pixels = faces[f];
    }
    cubemap_desc.label = "room";
    lc_cubemap room;
    r = lc_cubemap_create(ctx, &cubemap_desc, &room);
    if (r != LC_OK) return fail("lc_cubemap_create", r);

    lc_probe probes[2];
    for (int local = 0; local < 2; ++local) {
        lc_probe_desc probe_desc = {0};
        probe_desc.cubemap = room;
        probe_desc.proxy = local ? LC_PROXY_BOX : LC_PROXY_INFINITE;
        memcpy(probe_desc.position, capture, sizeof capture);
        memcpy(probe_desc.box_min, room_min, sizeof room_min);
        memcpy(probe_desc.box_max, room_max, sizeof room_max);
        r = lc_probe_create(ctx, &probe_desc, &probes[local]);
        if (r != LC_OK) return fail("lc_probe_create", r);
    }

    const uint32_t w = lc_platform_width(platform), h = lc_platform_height(platform);
    uint8_t* frame = malloc((size_t)w * h * 4);
    if (!frame) return fail("out of memory", LC_ERROR_OUT_OF_MEMORY);
    for (int local = 0; local < 2; ++local) {
        lc_draw_desc draw = {0};
        const float target[3] = {0.6f, 0.5f, -1.0f};
        view_projection(eye, target, (float)w / (float)h, draw.view_projection);
        memcpy(draw.camera_position, eye, sizeof eye);
        draw.material.environment = probes[local];
        lc_platform_clear(platform, 0.02f, 0.02f, 0.03f, 1.0f);
        draw.mesh = walls;
        draw.material.environment = probes[1];
        draw.material.reflectivity = 1.0f;
        draw.material.ior = 1.0f;
        draw.material.fresnel = LC_FRESNEL_NONE;
        r = lc_draw(ctx, &draw);
        draw.material.environment = probes[local];
        draw.material.ior = 0.0f;
        draw.mesh = floor_mesh;
        draw.material.base_color[0] = draw.material.base_color[1] = draw.material.base_color[2] = 0.15f;
        draw.material.reflectivity = 0.7f;
        if (r == LC_OK) r = lc_draw(ctx, &draw);
        draw.mesh = sphere;
        draw.material.reflectivity = 0.95f;
        if (r == LC_OK) r = lc_draw(ctx, &draw);
        if (r != LC_OK || !lc_platform_read_rgba8(platform, frame)) {
            free(frame);
            return fail("lc_draw", r);
        }
        for (uint32_t y = 0; y < h; ++y)
            memcpy(image + ((size_t)y * 2 * w + (size_t)local * w) * 4, frame + (size_t)y * w * 4, (size_t)w * 4);
    }
    free(frame);
    return 0;
}

int main(int argc, char** argv) {
    lc_platform_desc platform_desc = {0};
    const char* out_path = "out/first_frame.png";
    uint32_t size = 480;
    const ex_option options[] = {
        EX_BACKEND_OPTION(&platform_desc.backend),
        {.name = "size",
         .value_name = "N",
         .help = "each half's size in pixels, 16..4096 (default 480)",
         .parse = ex_parse_uint,
         .target = &size,
         .min = 16,
         .max = 4096},
        {.name = "out",
         .value_name = "PATH",
         .help = "the PNG written (default out/first_frame.png)",
         .parse = ex_parse_string,
         .target = &out_path},
    };
    const int parsed = ex_parse_options(argc, argv,
                                        "Draws a mirror floor and sphere in a box room twice, side by side: the\n"
                                        "infinite cubemap on the left, the locally corrected one on the right.",
                                        options, EX_COUNT(options));
    if (parsed) return parsed == 1 ? 0 : 2;
    platform_desc.width = platform_desc.height = size;

    char error[512];
    lc_platform* platform = lc_platform_create(&platform_desc, error, sizeof error);
    if (!platform) {
        fprintf(stderr, "first_frame: %s\n", error);
        return 1;
    }
    printf("backend: %s, %s (%s)\n", lc_platform_backend_name(lc_platform_get_backend(platform)),
           lc_platform_renderer(platform), lc_platform_gl_version(platform));

    lc_context_desc context_desc = {0};
    context_desc.get_proc_address = lc_platform_get_proc_address;
    context_desc.loader_user = platform;
    context_desc.log = print_log;
    lc_context* ctx = NULL;
    lc_result result = lc_context_create(&context_desc, &ctx);
    if (result != LC_OK) {
        lc_platform_destroy(platform);
        return fail("lc_context_create", result);
    }

    const uint32_t w = lc_platform_width(platform), h = lc_platform_height(platform);
    uint8_t* image = malloc((size_t)w * 2 * h * 4);
    int status = image ? render(ctx, platform, image) : fail("out of memory", LC_ERROR_OUT_OF_MEMORY);
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);

    const char* slash = strrchr(out_path, '/');
    if (status == 0 && slash) { /* make the output folder, one level, as `out/` needs */
        char folder[512];
        snprintf(folder, sizeof folder, "%.*s", (int)(slash - out_path), out_path);
        mkdir(folder, 0755);
    }
    if (status == 0 && !lc_platform_write_png(out_path, 2 * w, h, image)) {
        fprintf(stderr, "first_frame: could not write %s\n", out_path);
        status = 1;
    }
    free(image);
    if (status == 0) printf("wrote %s (%ux%u: infinite cubemap left, local correction right)\n", out_path, 2 * w, h);
    return status;
}
