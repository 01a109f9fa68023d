/*
 * first_frame — the smallest whole use of localcube: start an offscreen
 * context, register a sphere and a procedural cubemap, draw the sphere as an
 * infinite-cubemap mirror, and write the frame as a PNG.
 *
 *   first_frame [--backend auto|egl-surfaceless|egl-device|osmesa] [--size N] [--out PATH]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "localcube/localcube.h"
#include "localcube/platform.h"

#define SPHERE_RINGS 48
#define SPHERE_SEGMENTS 96
#define FACE_SIZE 128

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

/* A unit UV sphere: (rings+1) x (segments+1) vertices, normals = positions. */
static void make_sphere(float* positions, uint32_t* indices) {
    const float pi = 3.14159265358979f;
    float* p = positions;
    for (int r = 0; r <= SPHERE_RINGS; ++r) {
        const float theta = pi * (float)r / SPHERE_RINGS;
        for (int s = 0; s <= SPHERE_SEGMENTS; ++s) {
            const float phi = 2.0f * pi * (float)s / SPHERE_SEGMENTS;
            *p++ = sinf(theta) * cosf(phi);
            *p++ = cosf(theta);
            *p++ = -sinf(theta) * sinf(phi);
        }
    }
    uint32_t* i = indices;
    for (int r = 0; r < SPHERE_RINGS; ++r) {
        for (int s = 0; s < SPHERE_SEGMENTS; ++s) {
            const uint32_t a = (uint32_t)(r * (SPHERE_SEGMENTS + 1) + s), b = a + SPHERE_SEGMENTS + 1;
            *i++ = a; *i++ = b; *i++ = a + 1;
            *i++ = a + 1; *i++ = b; *i++ = b + 1;
        }
    }
}

/* A room-like environment: each face its own hue, with a grid of lines, so
 * the reflection's orientation can be read off the picture. */
static void make_face(int face, uint8_t* pixels) {
    static const uint8_t hues[6][3] = {{200, 70, 60}, {60, 160, 80}, {235, 230, 210},
                                       {90, 70, 50}, {70, 90, 200}, {210, 180, 60}};
    for (int y = 0; y < FACE_SIZE; ++y) {
        for (int x = 0; x < FACE_SIZE; ++x) {
            const int line = (x % 32) < 2 || (y % 32) < 2;
            uint8_t* t = pixels + 4 * (y * FACE_SIZE + x);
            for (int c = 0; c < 3; ++c) t[c] = line ? 20 : hues[face][c];
            t[3] = 255;
        }
    }
}

/* Column-major perspective * look-at, written out to stay dependency-free. */
static void view_projection(const float eye[3], float aspect, float out[16]) {
    const float f = 1.0f / tanf(0.5f * 0.9f), near = 0.1f, far = 100.0f;
    float z[3] = {eye[0], eye[1], eye[2]}; /* looking at the origin, up +Y */
    float len = sqrtf(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);
    for (int i = 0; i < 3; ++i) z[i] /= len;
    float x[3] = {z[2], 0.0f, -z[0]};
    len = sqrtf(x[0] * x[0] + x[2] * x[2]);
    x[0] /= len; x[2] /= len;
    const float y[3] = {z[1] * x[2], z[2] * x[0] - z[0] * x[2], -z[1] * x[0]};
    const float view[16] = {x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
                            -(x[0] * eye[0] + x[1] * eye[1] + x[2] * eye[2]),
                            -(y[0] * eye[0] + y[1] * eye[1] + y[2] * eye[2]),
                            -(z[0] * eye[0] + z[1] * eye[1] + z[2] * eye[2]), 1};
    const float proj[16] = {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1,
                            0, 0, 2 * far * near / (near - far), 0};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            float sum = 0;
            for (int k = 0; k < 4; ++k) sum += proj[k * 4 + r] * view[c * 4 + k];
            out[c * 4 + r] = sum;
        }
}

static int usage(const char* program) {
    fprintf(stderr, "usage: %s [--backend auto|egl-surfaceless|egl-device|osmesa] [--size N] [--out PATH]\n", program);
    return 2;
}

int main(int argc, char** argv) {
    lc_platform_desc platform_desc = {0};
    const char* out_path = "out/first_frame.png";
    platform_desc.width = platform_desc.height = 512;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--backend") && i + 1 < argc) {
            if (!lc_platform_backend_from_name(argv[++i], &platform_desc.backend)) return usage(argv[0]);
        } else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            const int size = atoi(argv[++i]);
            if (size < 16 || size > 4096) return usage(argv[0]);
            platform_desc.width = platform_desc.height = (uint32_t)size;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
            out_path = argv[++i];
        } else {
            return usage(argv[0]);
        }
    }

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
        fprintf(stderr, "first_frame: lc_context_create: %s\n", lc_result_string(result));
        lc_platform_destroy(platform);
        return 1;
    }

    static float positions[(SPHERE_RINGS + 1) * (SPHERE_SEGMENTS + 1) * 3];
    static uint32_t indices[SPHERE_RINGS * SPHERE_SEGMENTS * 6];
    make_sphere(positions, indices);
    lc_mesh_desc mesh_desc = {0};
    mesh_desc.positions = positions;
    mesh_desc.normals = positions;
    mesh_desc.vertex_count = (SPHERE_RINGS + 1) * (SPHERE_SEGMENTS + 1);
    mesh_desc.indices = indices;
    mesh_desc.index_count = SPHERE_RINGS * SPHERE_SEGMENTS * 6;
    mesh_desc.label = "sphere";
    lc_mesh sphere;
    result = lc_mesh_create(ctx, &mesh_desc, &sphere);

    static uint8_t faces[6][FACE_SIZE * FACE_SIZE * 4];
    lc_cubemap_desc cubemap_desc = {0};
    for (int f = 0; f < 6; ++f) {
        make_face(f, faces[f]);
        cubemap_desc.faces[f].width = cubemap_desc.faces[f].height = FACE_SIZE;
        cubemap_desc.faces[f].pixels = faces[f];
    }
    cubemap_desc.mips = LC_MIPS_GENERATE;
    cubemap_desc.label = "procedural room";
    lc_cubemap room;
    if (result == LC_OK) result = lc_cubemap_create(ctx, &cubemap_desc, &room);
    lc_probe_desc probe_desc = {0}; /* no proxy: an infinite cubemap */
    probe_desc.cubemap = room;
    lc_probe probe;
    if (result == LC_OK) result = lc_probe_create(ctx, &probe_desc, &probe);

    if (result == LC_OK) {
        lc_draw_desc draw = {0};
        const float eye[3] = {0.0f, 0.8f, 3.0f};
        draw.mesh = sphere;
        draw.material.base_color[0] = draw.material.base_color[1] = draw.material.base_color[2] = 0.1f;
        draw.material.environment = probe;
        draw.material.reflectivity = 0.9f;
        view_projection(eye, 1.0f, draw.view_projection);
        memcpy(draw.camera_position, eye, sizeof eye);
        lc_platform_clear(platform, 0.02f, 0.02f, 0.03f, 1.0f);
        result = lc_draw(ctx, &draw);
    }
    if (result != LC_OK) {
        fprintf(stderr, "first_frame: %s\n", lc_result_string(result));
        lc_context_destroy(ctx);
        lc_platform_destroy(platform);
        return 1;
    }

    const uint32_t w = lc_platform_width(platform), h = lc_platform_height(platform);
    uint8_t* pixels = malloc((size_t)w * h * 4);
    int ok = pixels && lc_platform_read_rgba8(platform, pixels);
    const char* slash = strrchr(out_path, '/');
    if (ok && slash) { /* make the output folder, one level, as `out/` needs */
        char folder[512];
        snprintf(folder, sizeof folder, "%.*s", (int)(slash - out_path), out_path);
        mkdir(folder, 0755);
    }
    ok = ok && lc_platform_write_png(out_path, w, h, pixels);
    free(pixels);
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    if (!ok) {
        fprintf(stderr, "first_frame: could not read back or write %s\n", out_path);
        return 1;
    }
    printf("wrote %s (%ux%u)\n", out_path, w, h);
    return 0;
}
