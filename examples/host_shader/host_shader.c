/*
 * host_shader — a host with its own renderer drawing through localcube's
 * GLSL library: the module draws nothing here.
 *
 * The host has its own shaders (host_surface.vert/.frag: its Lambert light
 * and albedo texture), vertex arrays, buffers and uniform blocks
 * (host_renderer.c). It renders its room into a cubemap of its own from a
 * capture point, hands that texture to the module (lc_cubemap_import) with
 * the room's box as the probe's proxy, and registers the sun outside the
 * room's window as a light whose cubemap shadows read that probe (its alpha:
 * walls 1, the window 0). Then it captures the room again, lit through the
 * window, and draws it with a mirror tile and a water pool: its fragment
 * stage calls the library for the corrected lookups and the soft shadows,
 * the values coming from lc_probe_get_shader_params() and
 * lc_light_get_shader_params().
 *
 *   host_shader [--size N] [--out PATH] [--backend NAME] [--uncorrected] [--help]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "host_renderer.h"
#include "localcube/platform.h"

#define PROBE_SIZE 256
#define PROBE_LEVELS 9 /* the full chain: soft shadows read the blurred levels */
#define TEXTURE_SIZE 64

static const float room_min[3] = {-3.0f, 0.0f, -3.0f};
static const float room_max[3] = {3.0f, 3.0f, 3.0f};
static const float capture[3] = {0.0f, 1.5f, 0.0f};
static const float sun[3] = {6.0f, 4.2f, 1.2f};                                 /* outside the +x wall's window */
static const float window_min[2] = {-1.0f, 1.0f}, window_max[2] = {1.0f, 2.2f}; /* z, y */

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

/* Column-major perspective (vertical fov in radians) * look-at. */
static void look(const float eye[3], const float forward[3], const float up[3], float fov, float aspect,
                 float out[16]) {
    float z[3], x[3], y[3];
    float len = sqrtf(forward[0] * forward[0] + forward[1] * forward[1] + forward[2] * forward[2]);
    for (int i = 0; i < 3; ++i) z[i] = -forward[i] / len;
    x[0] = up[1] * z[2] - up[2] * z[1];
    x[1] = up[2] * z[0] - up[0] * z[2];
    x[2] = up[0] * z[1] - up[1] * z[0];
    len = sqrtf(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int i = 0; i < 3; ++i) x[i] /= len;
    y[0] = z[1] * x[2] - z[2] * x[1];
    y[1] = z[2] * x[0] - z[0] * x[2];
    y[2] = z[0] * x[1] - z[1] * x[0];
    const float f = 1.0f / tanf(0.5f * fov), near = 0.05f, far = 50.0f;
    const float* axes[3] = {x, y, z};
    const float scale[3] = {f / aspect, f, (far + near) / (near - far)};
    memset(out, 0, 16 * sizeof(float));
    for (int r = 0; r < 3; ++r) {
        const float* a = axes[r];
        const float t = -(a[0] * eye[0] + a[1] * eye[1] + a[2] * eye[2]);
        for (int c = 0; c < 3; ++c) out[c * 4 + r] = scale[r] * a[c]; /* rows x, y scaled; z row below */
        out[12 + r] = scale[r] * t;
    }
    /* Clip z = scale_z * z_view + 2 far near / (near - far); clip w = -z_view. */
    out[14] += 2.0f * far * near / (near - far);
    for (int c = 0; c < 3; ++c) out[c * 4 + 3] = -z[c];
    out[15] = z[0] * eye[0] + z[1] * eye[1] + z[2] * eye[2];
}

/* A quad from corner `o` along `u` and `v`, facing u x v, into `mesh`. */
static int make_quad(hs_renderer* r, const float o[3], const float u[3], const float v[3], float uv_scale,
                     hs_mesh* mesh) {
    float positions[12], normals[12];
    const float uvs[8] = {0, 0, uv_scale, 0, uv_scale, uv_scale, 0, uv_scale};
    const uint32_t indices[6] = {0, 1, 2, 0, 2, 3};
    float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; ++i) {
        n[i] /= len;
        positions[0 + i] = o[i];
        positions[3 + i] = o[i] + u[i];
        positions[6 + i] = o[i] + u[i] + v[i];
        positions[9 + i] = o[i] + v[i];
        for (int k = 0; k < 4; ++k) normals[3 * k + i] = n[i];
    }
    const hs_mesh_data data = {positions, normals, uvs, 4, indices, 6};
    return hs_mesh_create(r, &data, mesh);
}

/* The host's albedo texture: warm tiles with dark grout. */
static GLuint make_tiles(const hs_gl* gl) {
    static uint8_t texels[TEXTURE_SIZE * TEXTURE_SIZE * 4];
    for (int y = 0; y < TEXTURE_SIZE; ++y)
        for (int x = 0; x < TEXTURE_SIZE; ++x) {
            uint8_t* t = texels + 4 * (y * TEXTURE_SIZE + x);
            const int grout = x % 32 < 2 || y % 32 < 2, odd = (x / 32 + y / 32) % 2;
            t[0] = grout ? 40 : odd ? 230 : 190;
            t[1] = grout ? 40 : odd ? 210 : 150;
            t[2] = grout ? 40 : odd ? 180 : 110;
            t[3] = 255;
        }
    GLuint texture = 0;
    gl->GenTextures(1, &texture);
    gl->BindTexture(GL_TEXTURE_2D, texture);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEXTURE_SIZE, TEXTURE_SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    gl->GenerateMipmap(GL_TEXTURE_2D);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->BindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

enum { WALLS = 9 }; /* five whole walls, the +x wall in four pieces round its window */

typedef struct scene {
    hs_mesh walls[WALLS], mirror, water;
    hs_material wall_look[WALLS], mirror_look, water_look;
} scene;

static int make_scene(hs_renderer* r, GLuint tiles, scene* s) {
    const float* lo = room_min;
    const float* hi = room_max;
    const float ex = hi[0] - lo[0], ey = hi[1] - lo[1], ez = hi[2] - lo[2];
    const float x = hi[0], z0 = window_min[0], z1 = window_max[0], y0 = window_min[1], y1 = window_max[1];
    /* Corner, u, v of each wall, facing inward (u x v), and its tint. */
    const float walls[WALLS][4][3] = {
        {{x, lo[1], lo[2]}, {0, 0, ez}, {0, y0 - lo[1], 0}, {1.0f, 0.55f, 0.5f}},   /* +x, below the window */
        {{x, y1, lo[2]}, {0, 0, ez}, {0, hi[1] - y1, 0}, {1.0f, 0.55f, 0.5f}},      /* above it */
        {{x, y0, lo[2]}, {0, 0, z0 - lo[2]}, {0, y1 - y0, 0}, {1.0f, 0.55f, 0.5f}}, /* beside it */
        {{x, y0, z1}, {0, 0, hi[2] - z1}, {0, y1 - y0, 0}, {1.0f, 0.55f, 0.5f}},
        {{lo[0], lo[1], lo[2]}, {0, ey, 0}, {0, 0, ez}, {0.55f, 1.0f, 0.6f}},
        {{lo[0], hi[1], lo[2]}, {ex, 0, 0}, {0, 0, ez}, {1, 1, 1}},
        {{lo[0], lo[1], lo[2]}, {0, 0, ez}, {ex, 0, 0}, {0.9f, 0.8f, 0.7f}},
        {{lo[0], lo[1], hi[2]}, {0, ey, 0}, {ex, 0, 0}, {0.5f, 0.6f, 1.0f}},
        {{lo[0], lo[1], lo[2]}, {ex, 0, 0}, {0, ey, 0}, {1.0f, 0.9f, 0.5f}},
    };
    for (int w = 0; w < WALLS; ++w) {
        if (make_quad(r, walls[w][0], walls[w][1], walls[w][2], 3.0f, &s->walls[w])) return 1;
        s->wall_look[w] = (hs_material){.look = HS_MATTE, .albedo = tiles};
        memcpy(s->wall_look[w].albedo_color, walls[w][3], sizeof walls[w][3]);
    }
    /* A polished tile on the left half of the floor, a hair above it; a
     * pool's water on the right half, 0.3 above the floor. */
    const float mirror_o[3] = {-2.8f, 0.01f, 2.8f}, water_o[3] = {0.2f, 0.3f, 2.8f};
    const float u[3] = {2.6f, 0, 0}, v[3] = {0, 0, -5.6f};
    if (make_quad(r, mirror_o, u, v, 1.0f, &s->mirror) || make_quad(r, water_o, u, v, 1.0f, &s->water)) return 1;
    s->mirror_look = (hs_material){.look = HS_MIRROR, .albedo_color = {0.1f, 0.1f, 0.12f}, .reflectivity = 0.85f};
    s->water_look = (hs_material){.look = HS_WATER, .ior = 1.33f};
    return 0;
}

static void destroy_scene(hs_renderer* r, scene* s) {
    for (int w = 0; w < WALLS; ++w) hs_mesh_destroy(r, &s->walls[w]);
    hs_mesh_destroy(r, &s->mirror);
    hs_mesh_destroy(r, &s->water);
}

/* The host's light: the sun outside, and the sky's ambient. */
static void set_light(hs_view* view) {
    const float color[3] = {1.0f, 0.95f, 0.8f}, ambient[3] = {0.45f, 0.47f, 0.52f};
    memcpy(view->light, sun, sizeof sun);
    memcpy(view->light_color, color, sizeof color);
    memcpy(view->ambient, ambient, sizeof ambient);
}

/* The host renders its own walls into a new cubemap of its own from
 * `capture`, with the GL cube-face conventions (each face looks down its
 * axis with -y, or for the y faces +-z, as up): the sky (alpha 0) where no
 * wall is, and the whole mip chain. `light` {0}: lit without shadows. */
static GLuint capture_room(hs_renderer* r, lc_context* ctx, lc_probe probe, scene* s, lc_light light,
                           GLuint shadow_cubemap) {
    static const float forward[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const float up[6][3] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    const hs_gl* gl = &r->gl;
    GLint host_framebuffer = 0, host_viewport[4];
    gl->GetIntegerv(GL_FRAMEBUFFER_BINDING, &host_framebuffer);
    gl->GetIntegerv(GL_VIEWPORT, host_viewport);
    GLuint cubemap = 0, framebuffer = 0, depth = 0;
    gl->GenTextures(1, &cubemap);
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, cubemap);
    for (GLenum f = 0; f < 6; ++f)
        gl->TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, PROBE_SIZE, PROBE_SIZE, 0, GL_RGBA,
                       GL_UNSIGNED_BYTE, NULL);
    gl->TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl->TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, 0);
    gl->GenRenderbuffers(1, &depth);
    gl->BindRenderbuffer(GL_RENDERBUFFER, depth);
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, PROBE_SIZE, PROBE_SIZE);
    gl->GenFramebuffers(1, &framebuffer);
    gl->BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    gl->Viewport(0, 0, PROBE_SIZE, PROBE_SIZE);
    gl->Enable(GL_DEPTH_TEST);
    hs_view view;
    memset(&view, 0, sizeof view);
    memcpy(view.eye, capture, sizeof capture);
    set_light(&view);
    view.shadow_light = light;
    view.shadow_cubemap = shadow_cubemap;
    for (GLenum f = 0; f < 6; ++f) {
        gl->FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, cubemap, 0);
        gl->ClearColor(0.55f, 0.7f, 0.95f, 0.0f); /* the sky; its alpha 0: open */
        gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        look(capture, forward[f], up[f], 1.5707963f, 1.0f, view.view_projection);
        for (int w = 0; w < WALLS; ++w) hs_draw(r, ctx, &s->walls[w], NULL, &s->wall_look[w], &view, probe, 0);
    }
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, cubemap);
    gl->GenerateMipmap(GL_TEXTURE_CUBE_MAP);
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, 0);
    gl->Disable(GL_DEPTH_TEST);
    gl->BindFramebuffer(GL_FRAMEBUFFER, (GLuint)host_framebuffer);
    gl->Viewport(host_viewport[0], host_viewport[1], host_viewport[2], host_viewport[3]);
    gl->DeleteFramebuffers(1, &framebuffer);
    gl->DeleteRenderbuffers(1, &depth);
    return cubemap;
}

int main(int argc, char** argv) {
    uint32_t size = 480;
    const char* out_path = "out/host_shader.png";
    const char* shader_dir = HS_SHADER_DIR;
    int uncorrected = 0;
    lc_platform_desc platform_desc = {0};
    const ex_option options[] = {
        {.name = "size",
         .value_name = "N",
         .help = "image size in pixels, 16..4096 (default 480)",
         .parse = ex_parse_uint,
         .target = &size,
         .min = 16,
         .max = 4096},
        {.name = "out",
         .value_name = "PATH",
         .help = "the PNG written (default out/host_shader.png)",
         .parse = ex_parse_string,
         .target = &out_path},
        EX_BACKEND_OPTION(&platform_desc.backend),
        {.name = "shaders",
         .value_name = "DIR",
         .help = "where host_surface.vert/.frag are (default: the source folder)",
         .parse = ex_parse_string,
         .target = &shader_dir},
        {.name = "uncorrected",
         .help = "look the rays up uncorrected, to see what the correction does",
         .parse = ex_parse_flag,
         .target = &uncorrected},
    };
    const int parsed = ex_parse_options(argc, argv,
                                        "Draws a room with a mirror tile and a water pool through a renderer of the\n"
                                        "host's own, its shaders calling localcube's GLSL library.",
                                        options, EX_COUNT(options));
    if (parsed) return parsed == 1 ? 0 : 2;
    platform_desc.width = platform_desc.height = size;

    char error[1024];
    lc_platform* platform = lc_platform_create(&platform_desc, error, sizeof error);
    if (!platform) {
        fprintf(stderr, "host_shader: %s\n", error);
        return 1;
    }
    lc_context_desc context_desc = {0};
    context_desc.get_proc_address = lc_platform_get_proc_address;
    context_desc.loader_user = platform;
    context_desc.log = print_log;
    lc_context* ctx = NULL;
    hs_renderer r;
    if (lc_context_create(&context_desc, &ctx) != LC_OK ||
        hs_renderer_init(&r, lc_platform_get_proc_address, platform, shader_dir, error, sizeof error)) {
        if (ctx) fprintf(stderr, "host_shader: %s\n", error);
        lc_context_destroy(ctx);
        lc_platform_destroy(platform);
        return 1;
    }

    int status = 1;
    scene s;
    memset(&s, 0, sizeof s);
    const GLuint tiles = make_tiles(&r.gl);
    GLuint room_cubemap = 0;
    lc_cubemap cubemap = {0};
    lc_probe probe = {0};
    lc_light light = {0};
    if (make_scene(&r, tiles, &s)) {
        fprintf(stderr, "host_shader: a GL error while making the scene\n");
        goto done;
    }
    /* The probe's cubemap is the host's: an empty texture imported first (the
     * probe's values are what the host's capture draws need), filled next. */
    GLuint texture = 0;
    r.gl.GenTextures(1, &texture);
    lc_cubemap_import_desc import = {
        .gl_texture = texture, .size = PROBE_SIZE, .mip_levels = PROBE_LEVELS, .label = "host's room"};
    lc_probe_desc probe_desc = {0};
    memcpy(probe_desc.position, capture, sizeof capture);
    memcpy(probe_desc.box_min, room_min, sizeof room_min);
    memcpy(probe_desc.box_max, room_max, sizeof room_max);
    probe_desc.proxy = LC_PROXY_BOX;
    lc_result result = lc_cubemap_import(ctx, &import, &cubemap);
    if (result == LC_OK) {
        probe_desc.cubemap = cubemap;
        result = lc_probe_create(ctx, &probe_desc, &probe);
    }
    r.gl.DeleteTextures(1, &texture);
    if (result != LC_OK) {
        fprintf(stderr, "host_shader: registering the probe: %s\n", lc_result_string(result));
        goto done;
    }
    /* First the room's opacity (lit without shadows), then the sun, whose
     * soft shadows read it (the area-light rule), then the room again, lit
     * through its window, for the reflections. */
    const lc_light none = {0};
    const GLuint unlit = capture_room(&r, ctx, probe, &s, none, 0);
    result = lc_cubemap_set_import(ctx, cubemap, unlit);
    lc_light_desc light_desc = {0};
    memcpy(light_desc.position, sun, sizeof sun);
    light_desc.shadow_probe = probe;
    light_desc.radius = 0.4f;
    light_desc.label = "sun";
    if (result == LC_OK) result = lc_light_create(ctx, &light_desc, &light);
    if (result == LC_OK) {
        room_cubemap = capture_room(&r, ctx, probe, &s, light, unlit);
        result = lc_cubemap_set_import(ctx, cubemap, room_cubemap);
    }
    r.gl.DeleteTextures(1, &unlit);
    if (result != LC_OK) {
        fprintf(stderr, "host_shader: %s\n", lc_result_string(result));
        goto done;
    }

    hs_view view;
    memset(&view, 0, sizeof view);
    const float eye[3] = {-0.2f, 2.6f, 2.9f}, forward[3] = {0.1f, -0.75f, -1.0f}, up[3] = {0, 1, 0};
    memcpy(view.eye, eye, sizeof eye);
    look(eye, forward, up, 1.4f, 1.0f, view.view_projection);
    set_light(&view);
    view.shadow_light = light;
    view.shadow_cubemap = room_cubemap;
    lc_platform_clear(platform, 0.55f, 0.7f, 0.95f, 1); /* the sky, through the window */
    r.gl.Enable(GL_DEPTH_TEST);
    for (int w = 0; w < WALLS; ++w)
        result = result ? result : hs_draw(&r, ctx, &s.walls[w], NULL, &s.wall_look[w], &view, probe, room_cubemap);
    s.mirror_look.uncorrected = s.water_look.uncorrected = uncorrected;
    if (result == LC_OK) result = hs_draw(&r, ctx, &s.mirror, NULL, &s.mirror_look, &view, probe, room_cubemap);
    if (result == LC_OK) result = hs_draw(&r, ctx, &s.water, NULL, &s.water_look, &view, probe, room_cubemap);
    r.gl.Disable(GL_DEPTH_TEST);
    uint8_t* image = malloc((size_t)size * size * 4);
    if (result != LC_OK || !image || !lc_platform_read_rgba8(platform, image)) {
        fprintf(stderr, "host_shader: drawing: %s\n", result ? lc_result_string(result) : "no image");
    } else {
        mkdir("out", 0755);
        if (lc_platform_write_png(out_path, size, size, image)) {
            printf("wrote %s (%ux%u, %s)\n", out_path, size, size, uncorrected ? "uncorrected" : "corrected");
            status = 0;
        } else {
            fprintf(stderr, "host_shader: cannot write %s\n", out_path);
        }
    }
    free(image);
done:
    if (light.id) lc_light_destroy(ctx, light);
    if (probe.id) lc_probe_destroy(ctx, probe);
    if (cubemap.id) lc_cubemap_destroy(ctx, cubemap);
    r.gl.DeleteTextures(1, &room_cubemap);
    r.gl.DeleteTextures(1, &tiles);
    destroy_scene(&r, &s);
    hs_renderer_destroy(&r);
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    return status;
}
