/*
 * host_renderer.h — a small renderer of the host's own, as an engine with
 * its own materials has one: its GLSL (host_surface.vert/.frag), its vertex
 * arrays and buffers, its uniform blocks. localcube draws nothing here: the
 * host's fragment stage calls the module's GLSL library, and
 * lc_probe_get_shader_params() fills the block those calls read.
 *
 * The example program (host_shader.c) and its image tests against the ray
 * traced truth (tests/gl/host_example_test.cpp) both draw through it.
 */
#ifndef HOST_SHADER_HOST_RENDERER_H
#define HOST_SHADER_HOST_RENDERER_H

#include <stddef.h>
#include <stdint.h>

#include "host_gl.h"
#include "localcube/localcube.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct hs_renderer {
    hs_gl gl;
    GLuint program;
    GLuint frame_block, probe_block, light_block; /* uniform buffers at bindings 0, 1 and 2 */
    GLuint white;                                 /* the albedo of materials with no texture */
    GLint u_model, u_albedo, u_probe, u_shadow_cubemap, u_shadowed, u_albedo_color, u_look, u_reflectivity, u_ior,
        u_corrected;
} hs_renderer;

/* A mesh in the host's own layout: one interleaved buffer (position, normal,
 * uv) and 32-bit indices, in a vertex array of its own. */
typedef struct hs_mesh {
    GLuint vertex_array, vertices, indices;
    GLsizei index_count;
} hs_mesh;

typedef struct hs_mesh_data {
    const float* positions; /* xyz per vertex */
    const float* normals;   /* xyz per vertex */
    const float* uvs;       /* uv per vertex; NULL = 0 */
    uint32_t vertex_count;
    const uint32_t* indices;
    uint32_t index_count;
} hs_mesh_data;

typedef enum hs_look { HS_MATTE, HS_MIRROR, HS_WATER } hs_look;

typedef struct hs_material {
    hs_look look;
    float albedo_color[3]; /* times the texture */
    GLuint albedo;         /* the host's 2D texture; 0 = white */
    float reflectivity;    /* HS_MIRROR: the reflection's weight over the lit albedo */
    float ior;             /* HS_WATER: the index of refraction (0 = 1.33) */
    int uncorrected;       /* 1: the probe's ray looked up as it is (a control, not a look) */
} hs_material;

typedef struct hs_view {
    float view_projection[16]; /* column-major, world to clip */
    float eye[3];              /* world */
    float light[3];            /* the host's point light, world */
    float light_color[3];
    float ambient[3];
    lc_light shadow_light; /* the module's light at `light`, for its cubemap shadows; {0} = none */
    GLuint shadow_cubemap; /* its shadow probe's cubemap (GL texture) */
} hs_view;

/* Loads GL through `get_proc_address` (the loader the module is given too),
 * compiles the host's stages from `shader_dir` with the module's library
 * before each, and makes the blocks. Returns 0, or 1 with a message in
 * `error`. Needs a current GL ES 3.0 context. */
int hs_renderer_init(hs_renderer* r, lc_get_proc_address_fn get_proc_address, void* user, const char* shader_dir,
                     char* error, size_t error_size);
void hs_renderer_destroy(hs_renderer* r);

/* Uploads `data` into a new mesh. Returns 0, or 1 on a GL error. */
int hs_mesh_create(hs_renderer* r, const hs_mesh_data* data, hs_mesh* out);
void hs_mesh_destroy(hs_renderer* r, hs_mesh* mesh);

/* Draws `mesh` with `model` (column-major; NULL = identity) into the bound
 * framebuffer, its environment read from `probe` (a box probe of `ctx`) and
 * `probe_cubemap` (its GL texture), its light shadowed by view->shadow_light's
 * cubemap shadows. Returns lc_probe_get_shader_params' or
 * lc_light_get_shader_params' result. It leaves its program and its textures (units 0 to 2) bound and
 * no vertex array: a host's renderer sets its state per draw. */
lc_result hs_draw(hs_renderer* r, lc_context* ctx, const hs_mesh* mesh, const float* model, const hs_material* material,
                  const hs_view* view, lc_probe probe, GLuint probe_cubemap);

#ifdef __cplusplus
}
#endif

#endif
