/*
 * scene.c — the chess room's geometry, textures, materials, bake and light.
 * Everything is generated here, nothing is loaded.
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, also under a strict -std=c99 */

#include "scene.h"
#include "queen_profile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979f

const float cr_room_min[3] = {-4.0f, 0.0f, -4.0f};
const float cr_room_max[3] = {4.0f, 3.0f, 4.0f};
/* The alcove's extents, also as constants for the tables below: 1.3 m wide,
 * 2.2 m high and deep, its open end the room's -Z wall. */
#define AX0 -2.2f
#define AX1 -0.9f
#define AY1 2.2f
#define AZ0 -6.2f
#define AZ1 -4.0f
const float cr_alcove_min[3] = {AX0, 0.0f, AZ0};
const float cr_alcove_max[3] = {AX1, AY1, AZ1};
/* Back in the corner opposite the windows, far enough left that the doorway
 * shows clear of the queen. */
const float cr_camera_eye[3] = {-3.6f, 2.05f, 3.5f};
const float cr_camera_target[3] = {0.85f, 0.55f, -0.95f};
const float cr_camera_fov_y = 1.0f;
const float cr_queen_position[3] = {-1.0f, 0.0f, -1.5f};
const float cr_pawn_color[3] = {0.62f, 0.1f, 0.07f};
const float cr_ambient[3] = {0.32f, 0.34f, 0.4f};

/* The capture point: the room's middle, at eye height, where nothing of the
 * static scene stands (the technique's one requirement on it). */
static const float capture[3] = {0.0f, 1.5f, 0.0f};
/* The alcove's: its middle, a little toward the back, so it sees the room
 * through the doorway as well as the alcove's own walls. */
static const float alcove_capture[3] = {-1.55f, 1.2f, -5.3f};

/* The blend band: the alcove probe's weight rises from 0 to 1 across it,
 * 0.15 m either side of the doorway's plane (z = -4). Narrow, since each
 * probe is read a little outside its own box there. */
static const float band_room_side = -3.85f, band_alcove_side = -4.15f;
/* How far the room's influence reaches past its walls, floor and ceiling
 * (but not the doorway's wall): more than a floor tile's bounding radius. */
static const float influence_margin = 2.0f;

/* The light circles the room's axis well outside it (the room's half
 * diagonal is 5.7 m), so it is always outside the box, as the cubemap
 * shadows want. */
static const float light_orbit = 10.0f;

/* Holes in the walls as rectangles on their wall, in the wall's own (u, v)
 * metres (see room_parts below): windows, each split into 2x2 panes by
 * mullions, and the doorway into the alcove (u from x = -4: the alcove's
 * width; v: its height), one open rectangle. */
typedef struct window {
    int part;
    float u0, u1, v0, v1;
    int mullions;
} window;
static const window windows[] = {
    {CR_WALL_POS_X, 1.3f, 2.9f, 0.9f, 2.4f, 1},
    {CR_WALL_POS_X, 4.3f, 5.9f, 0.9f, 2.4f, 1},
    {CR_WALL_NEG_Z, 5.2f, 6.8f, 0.9f, 2.4f, 1},
    {CR_WALL_NEG_Z, AX0 + 4.0f, AX1 + 4.0f, 0.0f, AY1, 0}, /* the -Z wall's u runs from x = -4 */
};
#define WINDOW_COUNT (sizeof windows / sizeof windows[0])
#define MULLION 0.08f

static double now_seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* One failed module call: say which, and pass the result on. */
static lc_result check(lc_result r, const char* what) {
    if (r != LC_OK) fprintf(stderr, "chess_room: %s: %s\n", what, lc_result_string(r));
    return r;
}

/* ------------------------------------------------------------------------ */
/* Geometry: a growing triangle list, uploaded as one mesh                  */
/* ------------------------------------------------------------------------ */

typedef struct geometry {
    float* positions;
    float* normals;
    float* texcoords;
    uint32_t* indices;
    uint32_t vertex_count, index_count, vertex_capacity, index_capacity;
    int out_of_memory;
} geometry;

/* Room for `needed` vertices in all three arrays (one capacity for all). */
static int reserve_vertices(geometry* g, uint32_t needed) {
    if (needed <= g->vertex_capacity) return 1;
    uint32_t c = g->vertex_capacity ? 2 * g->vertex_capacity : 256;
    while (c < needed) c *= 2;
    float* p = realloc(g->positions, c * 3 * sizeof(float));
    if (!p) return 0;
    g->positions = p;
    if (!(p = realloc(g->normals, c * 3 * sizeof(float)))) return 0;
    g->normals = p;
    if (!(p = realloc(g->texcoords, c * 2 * sizeof(float)))) return 0;
    g->texcoords = p;
    g->vertex_capacity = c;
    return 1;
}

/* Appends a vertex; returns its index. Allocation failures are remembered
 * and reported once, by upload(). */
static uint32_t add_vertex(geometry* g, const float p[3], const float n[3], float s, float t) {
    if (g->out_of_memory || !reserve_vertices(g, g->vertex_count + 1)) {
        g->out_of_memory = 1;
        return 0;
    }
    memcpy(g->positions + 3 * g->vertex_count, p, 3 * sizeof(float));
    memcpy(g->normals + 3 * g->vertex_count, n, 3 * sizeof(float));
    g->texcoords[2 * g->vertex_count] = s;
    g->texcoords[2 * g->vertex_count + 1] = t;
    return g->vertex_count++;
}

static void add_triangle(geometry* g, uint32_t a, uint32_t b, uint32_t c) {
    if (g->out_of_memory) return;
    if (g->index_count + 3 > g->index_capacity) {
        const uint32_t capacity = g->index_capacity ? 2 * g->index_capacity : 768;
        uint32_t* p = realloc(g->indices, capacity * sizeof(uint32_t));
        if (!p) {
            g->out_of_memory = 1;
            return;
        }
        g->indices = p;
        g->index_capacity = capacity;
    }
    g->indices[g->index_count++] = a;
    g->indices[g->index_count++] = b;
    g->indices[g->index_count++] = c;
}

static lc_result upload(lc_context* ctx, geometry* g, const char* label, lc_mesh* out) {
    lc_result r = LC_ERROR_OUT_OF_MEMORY;
    if (!g->out_of_memory) {
        lc_mesh_desc d = {0};
        d.positions = g->positions;
        d.normals = g->normals;
        d.texcoords = g->texcoords;
        d.vertex_count = g->vertex_count;
        d.indices = g->indices;
        d.index_count = g->index_count;
        d.label = label;
        r = lc_mesh_create(ctx, &d, out);
    }
    free(g->positions);
    free(g->normals);
    free(g->texcoords);
    free(g->indices);
    memset(g, 0, sizeof *g);
    return check(r, label);
}

/* ------------------------------------------------------------------------ */
/* The room: six planes, the walls with window holes                        */
/* ------------------------------------------------------------------------ */

/* Each part is a rectangle from `origin` along unit axes u and v (u x v is
 * the inward normal), `size` metres long on each; texcoords are
 * `texture_origin` plus metres times `texture_scale`, so a texture tile
 * spans 1 / texture_scale metres (the alcove's floor carries the room's
 * chessboard on through the doorway). */
typedef struct room_part {
    const char* label;
    float origin[3], u[3], v[3];
    float size[2];
    float texture_scale;
    float texture_origin[2];
} room_part;

static const room_part room_parts[CR_ROOM_PARTS] = {
    [CR_FLOOR] = {"floor", {-4, 0, -4}, {0, 0, 1}, {1, 0, 0}, {8, 8}, 1.0f / 8.0f, {0, 0}},
    [CR_CEILING] = {"ceiling", {-4, 3, -4}, {1, 0, 0}, {0, 0, 1}, {8, 8}, 1.0f, {0, 0}},
    [CR_WALL_POS_X] = {"wall +X", {4, 0, -4}, {0, 0, 1}, {0, 1, 0}, {8, 3}, 1.0f, {0, 0}},
    [CR_WALL_NEG_X] = {"wall -X", {-4, 0, 4}, {0, 0, -1}, {0, 1, 0}, {8, 3}, 1.0f, {0, 0}},
    [CR_WALL_POS_Z] = {"wall +Z", {4, 0, 4}, {-1, 0, 0}, {0, 1, 0}, {8, 3}, 1.0f, {0, 0}},
    [CR_WALL_NEG_Z] = {"wall -Z", {-4, 0, -4}, {1, 0, 0}, {0, 1, 0}, {8, 3}, 1.0f, {0, 0}},
    [CR_ALCOVE_FLOOR] = {"alcove floor",
                         {AX0, 0, AZ0},
                         {0, 0, 1},
                         {1, 0, 0},
                         {AZ1 - AZ0, AX1 - AX0},
                         1.0f / 8.0f,
                         {(AZ0 + 4) / 8, (AX0 + 4) / 8}},
    [CR_ALCOVE_CEILING] =
        {"alcove ceiling", {AX0, AY1, AZ0}, {1, 0, 0}, {0, 0, 1}, {AX1 - AX0, AZ1 - AZ0}, 1.0f, {0, 0}},
    [CR_ALCOVE_BACK] = {"alcove back", {AX0, 0, AZ0}, {1, 0, 0}, {0, 1, 0}, {AX1 - AX0, AY1}, 1.0f, {0, 0}},
    [CR_ALCOVE_WALL_NEG_X] = {"alcove -X", {AX0, 0, AZ1}, {0, 0, -1}, {0, 1, 0}, {AZ1 - AZ0, AY1}, 1.0f, {0, 0}},
    [CR_ALCOVE_WALL_POS_X] = {"alcove +X", {AX1, 0, AZ0}, {0, 0, 1}, {0, 1, 0}, {AZ1 - AZ0, AY1}, 1.0f, {0, 0}},
};

/* A hue per part, so each wall's reflection can be told from the others.
 * The alcove has no window: it gets only the bounce light the room's shaded
 * places get (cr_ambient), so it is drawn unlit with that light
 * folded into its tints, and baked as it is drawn. */
#define ALCOVE_LIGHT 0.36f
static const float room_tints[CR_ROOM_PARTS][3] = {
    [CR_FLOOR] = {1.0f, 1.0f, 1.0f},
    [CR_CEILING] = {0.95f, 0.95f, 0.92f},
    [CR_WALL_POS_X] = {0.95f, 0.85f, 0.7f},
    [CR_WALL_NEG_X] = {0.6f, 0.75f, 0.95f},
    [CR_WALL_POS_Z] = {0.7f, 0.9f, 0.7f},
    [CR_WALL_NEG_Z] = {0.95f, 0.7f, 0.65f},
    [CR_ALCOVE_FLOOR] = {ALCOVE_LIGHT, ALCOVE_LIGHT, ALCOVE_LIGHT},
    [CR_ALCOVE_CEILING] = {0.95f * ALCOVE_LIGHT, 0.95f * ALCOVE_LIGHT, 0.92f * ALCOVE_LIGHT},
    [CR_ALCOVE_BACK] = {0.8f * ALCOVE_LIGHT, 0.65f * ALCOVE_LIGHT, 0.95f * ALCOVE_LIGHT},
    [CR_ALCOVE_WALL_NEG_X] = {0.95f * ALCOVE_LIGHT, 0.9f * ALCOVE_LIGHT, 0.5f * ALCOVE_LIGHT},
    [CR_ALCOVE_WALL_POS_X] = {0.95f * ALCOVE_LIGHT, 0.9f * ALCOVE_LIGHT, 0.5f * ALCOVE_LIGHT},
};

static int sort_floats(const void* a, const void* b) {
    const float x = *(const float*)a, y = *(const float*)b;
    return (x > y) - (x < y);
}

/* Whether (u, v) lies in a pane of one of this part's windows. */
static int in_pane(int part, float u, float v) {
    for (size_t w = 0; w < WINDOW_COUNT; ++w) {
        const window* win = &windows[w];
        if (win->part != part || u < win->u0 || u > win->u1 || v < win->v0 || v > win->v1) continue;
        if (!win->mullions) return 1;
        const float mid_u = 0.5f * (win->u0 + win->u1), mid_v = 0.5f * (win->v0 + win->v1);
        if (fabsf(u - mid_u) > 0.5f * MULLION && fabsf(v - mid_v) > 0.5f * MULLION) return 1;
    }
    return 0;
}

/* Floor cells a side (see make_room_part). */
#define FLOOR_CELLS 48

/* A room part as a grid of cells cut at every window and mullion edge, the
 * panes left out: real holes, so the bake stores alpha 0 there and light
 * reaches the room through them. Only the cells of one tile of a
 * tiles x tiles split of the part go into `g`. */
static void make_room_part(int part, int tile, int tiles, geometry* g) {
    const room_part* rp = &room_parts[part];
    float cuts[2][2 + 4 * WINDOW_COUNT + FLOOR_CELLS];
    int counts[2] = {0, 0};
    for (int axis = 0; axis < 2; ++axis) {
        cuts[axis][counts[axis]++] = 0.0f;
        cuts[axis][counts[axis]++] = rp->size[axis];
    }
    for (size_t w = 0; w < WINDOW_COUNT; ++w) {
        const window* win = &windows[w];
        if (win->part != part) continue;
        const float lo[2] = {win->u0, win->v0}, hi[2] = {win->u1, win->v1};
        for (int axis = 0; axis < 2; ++axis) {
            const float mid = 0.5f * (lo[axis] + hi[axis]);
            cuts[axis][counts[axis]++] = lo[axis];
            cuts[axis][counts[axis]++] = hi[axis];
            if (!win->mullions) continue;
            cuts[axis][counts[axis]++] = mid - 0.5f * MULLION;
            cuts[axis][counts[axis]++] = mid + 0.5f * MULLION;
        }
    }
    /* The floor in a fine grid, so a per-vertex correction has vertices to
     * work with: across one large quad it would be plainly wrong. (The
     * alcove's floor blends probes, which corrects per fragment anyway.) */
    if (part == CR_FLOOR)
        for (int axis = 0; axis < 2; ++axis)
            for (int k = 1; k < FLOOR_CELLS; ++k) cuts[axis][counts[axis]++] = rp->size[axis] * (float)k / FLOOR_CELLS;
    for (int axis = 0; axis < 2; ++axis) qsort(cuts[axis], (size_t)counts[axis], sizeof(float), sort_floats);
    const float n[3] = {rp->u[1] * rp->v[2] - rp->u[2] * rp->v[1], rp->u[2] * rp->v[0] - rp->u[0] * rp->v[2],
                        rp->u[0] * rp->v[1] - rp->u[1] * rp->v[0]};
    for (int i = 0; i + 1 < counts[0]; ++i) {
        for (int j = 0; j + 1 < counts[1]; ++j) {
            const float u0 = cuts[0][i], u1 = cuts[0][i + 1], v0 = cuts[1][j], v1 = cuts[1][j + 1];
            if (u1 - u0 < 1e-5f || v1 - v0 < 1e-5f || in_pane(part, 0.5f * (u0 + u1), 0.5f * (v0 + v1))) continue;
            const int tile_u = (int)(0.5f * (u0 + u1) / rp->size[0] * (float)tiles),
                      tile_v = (int)(0.5f * (v0 + v1) / rp->size[1] * (float)tiles);
            if (tile_v * tiles + tile_u != tile) continue;
            const float corners[4][2] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
            uint32_t k[4];
            for (int c = 0; c < 4; ++c) {
                float p[3];
                for (int a = 0; a < 3; ++a) p[a] = rp->origin[a] + corners[c][0] * rp->u[a] + corners[c][1] * rp->v[a];
                k[c] = add_vertex(g, p, n, rp->texture_origin[0] + corners[c][0] * rp->texture_scale,
                                  rp->texture_origin[1] + corners[c][1] * rp->texture_scale);
            }
            add_triangle(g, k[0], k[1], k[2]);
            add_triangle(g, k[0], k[2], k[3]);
        }
    }
}

/* ------------------------------------------------------------------------ */
/* Chess pieces: surfaces of revolution                                     */
/* ------------------------------------------------------------------------ */

/* Revolves a profile around y. Normals are smooth along the profile except
 * where it turns by more than 40 degrees (a crease: the ring is emitted
 * twice, once for each side), so flat tops stay flat. */
static void make_lathe(const cr_profile* p, int segments, geometry* g) {
    float seg_n[CR_PROFILE_MAX][2]; /* outward normal of segment i -> i+1, in (r, y) */
    for (int i = 0; i + 1 < p->count; ++i) {
        const float dr = p->r[i + 1] - p->r[i], dy = p->y[i + 1] - p->y[i];
        const float len = sqrtf(dr * dr + dy * dy);
        seg_n[i][0] = len > 0 ? dy / len : 0;
        seg_n[i][1] = len > 0 ? -dr / len : 0;
    }
    uint32_t previous_ring = 0;
    int have_previous = 0;
    for (int i = 0; i < p->count; ++i) {
        /* One normal per side of this profile point; equal where it is smooth. */
        float sides[2][2];
        int ring_count = 1;
        const float* below = i > 0 ? seg_n[i - 1] : seg_n[i];
        const float* above = i + 1 < p->count ? seg_n[i] : seg_n[i - 1];
        if (below[0] * above[0] + below[1] * above[1] < cosf(40.0f * PI / 180.0f)) {
            memcpy(sides[0], below, sizeof sides[0]);
            memcpy(sides[1], above, sizeof sides[1]);
            ring_count = 2;
        } else {
            const float n[2] = {below[0] + above[0], below[1] + above[1]};
            const float len = sqrtf(n[0] * n[0] + n[1] * n[1]);
            sides[0][0] = len > 0 ? n[0] / len : 0;
            sides[0][1] = len > 0 ? n[1] / len : 1;
        }
        for (int side = 0; side < ring_count; ++side) {
            const uint32_t ring = g->vertex_count;
            for (int s = 0; s <= segments; ++s) {
                const float phi = 2.0f * PI * (float)s / (float)segments, c = cosf(phi), sn = sinf(phi);
                const float pos[3] = {p->r[i] * sn, p->y[i], p->r[i] * c};
                const float nrm[3] = {sides[side][0] * sn, sides[side][1], sides[side][0] * c};
                add_vertex(g, pos, nrm, (float)s / (float)segments, p->y[i]);
            }
            /* Counter-clockwise seen from outside (phi grows toward +x at +z). */
            if (have_previous && side == 0) {
                for (int s = 0; s < segments; ++s) {
                    const uint32_t a = previous_ring + (uint32_t)s, b = a + 1;
                    const uint32_t c = ring + (uint32_t)s + 1, d = ring + (uint32_t)s;
                    add_triangle(g, a, b, c);
                    add_triangle(g, a, c, d);
                }
            }
            previous_ring = ring;
            have_previous = 1;
        }
    }
}

static void pawn_profile(cr_profile* p) {
    cr_piece_base(p, 0.38f);
    cr_profile_point(p, 0.22f, 0.30f);
    cr_profile_point(p, 0.15f, 0.46f);
    cr_profile_point(p, 0.13f, 0.56f);
    cr_profile_point(p, 0.23f, 0.58f);
    cr_profile_arc(p, 0.22f, 0.61f, 0.03f, -90, 90, 4);
    cr_profile_point(p, 0.12f, 0.65f);
    cr_profile_arc(p, 0.0f, 0.80f, 0.17f, -62, 90, 14);
}

/* The light's marker is the light: a ball of the radius its soft shadows
 * are computed for. */
#define SUN_RADIUS 0.4f
static void sun_profile(cr_profile* p) { cr_profile_arc(p, 0.0f, 0.0f, SUN_RADIUS, -90, 90, 12); }

/* ------------------------------------------------------------------------ */
/* Textures, generated                                                      */
/* ------------------------------------------------------------------------ */

/* A repeatable hash of integer coordinates in [0, 1). */
static float hash(int x, int y, int seed) {
    uint32_t h = (uint32_t)x * 374761393u + (uint32_t)y * 668265263u + (uint32_t)seed * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return (float)((h ^ (h >> 16)) & 0xFFFFu) / 65536.0f;
}

static void put(uint8_t* texel, float r, float g, float b) {
    const float c[3] = {r, g, b};
    for (int i = 0; i < 3; ++i) texel[i] = (uint8_t)(fminf(fmaxf(c[i], 0.0f), 1.0f) * 255.0f + 0.5f);
    texel[3] = 255;
}

/* The floor: 8x8 squares of light and dark wood over the whole floor, with
 * grain along each square and a thin dark joint between squares. */
#define FLOOR_TEXTURE 512
static void floor_texel(int x, int y, uint8_t* texel) {
    const int square = FLOOR_TEXTURE / 8, sx = x / square, sy = y / square, fx = x % square, fy = y % square;
    const int dark = (sx + sy) % 2;
    if (fx < 2 || fy < 2) {
        put(texel, 0.08f, 0.06f, 0.05f);
        return;
    }
    /* Grain runs across alternate squares, as a parquet's does. */
    const int along = (sx + sy) % 2 ? fx : fy, across = (sx + sy) % 2 ? fy : fx;
    const float grain = 0.8f + 0.12f * sinf((float)across * 0.9f + 3.0f * hash(along / 16, sx * 8 + sy, 1)) +
                        0.08f * hash(across, along / 4, 2);
    if (dark)
        put(texel, 0.30f * grain, 0.18f * grain, 0.11f * grain);
    else
        put(texel, 0.88f * grain, 0.80f * grain, 0.64f * grain);
}

/* Walls: 1 m tiles of wallpaper with vertical stripes, a diamond in each
 * stripe, and a dark grid line at the tile's edges: straight lines where a
 * wrongly corrected reflection would bend or slide. */
#define WALL_TEXTURE 256
static void wall_texel(int x, int y, uint8_t* texel) {
    const int stripe = WALL_TEXTURE / 4, fx = x % stripe, fy = y % stripe;
    if (x < 3 || y < 3 || x >= WALL_TEXTURE - 3 || y >= WALL_TEXTURE - 3) {
        put(texel, 0.12f, 0.1f, 0.1f);
        return;
    }
    const float dx = fabsf((float)fx - stripe / 2.0f), dy = fabsf((float)fy - stripe / 2.0f);
    const float shade = (x / stripe) % 2 ? 0.78f : 0.9f;
    if (dx + dy < stripe * 0.28f)
        put(texel, shade * 0.55f, shade * 0.5f, shade * 0.45f);
    else
        put(texel, shade, shade, shade * 0.97f);
}

/* Ceiling: plain panels in a 1 m grid. */
#define CEILING_TEXTURE 128
static void ceiling_texel(int x, int y, uint8_t* texel) {
    const int edge = x < 3 || y < 3 || x >= CEILING_TEXTURE - 3 || y >= CEILING_TEXTURE - 3;
    const float v = edge ? 0.45f : 0.92f - 0.04f * hash(x / 8, y / 8, 3);
    put(texel, v, v, v);
}

static lc_result make_texture(lc_context* ctx, int size, void (*texel)(int, int, uint8_t*), const char* label,
                              lc_texture* out) {
    uint8_t* pixels = malloc((size_t)size * (size_t)size * 4);
    if (!pixels) return check(LC_ERROR_OUT_OF_MEMORY, label);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) texel(x, y, pixels + 4 * ((size_t)y * (size_t)size + (size_t)x));
    lc_texture_desc d = {0};
    d.image.width = d.image.height = (uint32_t)size;
    d.image.pixels = pixels;
    d.mips = LC_MIPS_GENERATE; /* the floor is seen at grazing angles */
    d.label = label;
    const lc_result r = lc_texture_create(ctx, &d, out);
    free(pixels);
    return check(r, label);
}

/* ------------------------------------------------------------------------ */
/* The scene                                                                */
/* ------------------------------------------------------------------------ */

/* The static probe is an unlit bake: its alpha is the room's transparency,
 * which the light's cubemap shadows read, whatever the light. Drawn as it
 * is, it is baked at roughly the brightness the lit room shows on average. */
static const float bake_exposure = 0.5f;

/* A lit surface's bake item colour and light: lit as it is drawn, or with
 * no light unlit, at bake_exposure. */
static void light_item(lc_bake_item* item, const float color[3], const cr_bake_lighting* lighting) {
    const float exposure = lighting->light.id ? 1.0f : bake_exposure;
    for (int c = 0; c < 3; ++c) item->material.base_color[c] = color[c] * exposure;
    if (!lighting->light.id) return;
    item->light = lighting->light;
    memcpy(item->ambient, cr_ambient, sizeof item->ambient);
    item->shadows = lighting->shadows;
}

/* The static scene, room and alcove both, as bake items, its lit parts
 * lit by `lighting`; without the floors if `floors` is 0. */
#define STATIC_ITEMS (CR_ROOM_PARTS - 1 + CR_FLOOR_TILES)
static uint32_t static_items(const cr_scene* s, int floors, const cr_bake_lighting* lighting,
                             lc_bake_item items[STATIC_ITEMS]) {
    memset(items, 0, STATIC_ITEMS * sizeof *items);
    uint32_t count = 0;
    for (int i = 0; i < CR_ROOM_PARTS; ++i) {
        if (!floors && (i == CR_FLOOR || i == CR_ALCOVE_FLOOR)) continue;
        for (uint32_t m = 0; m < s->room[i].mesh_count; ++m, ++count) {
            items[count].mesh = s->room[i].mesh[m];
            items[count].material.base_texture = s->room[i].texture;
            if (s->room[i].lit)
                light_item(&items[count], s->room[i].tint, lighting);
            else /* as it is drawn */
                memcpy(items[count].material.base_color, s->room[i].tint, sizeof items[count].material.base_color);
        }
    }
    return count;
}

/* What every bake of the scene shares (its items left to the caller):
 * from `at`, the sky behind the windows, the planes. */
static lc_bake_desc scene_bake(const cr_scene_settings* settings, const float at[3], uint32_t size, const char* label) {
    lc_bake_desc d = {0};
    memcpy(d.position, at, sizeof d.position);
    d.size = size;
    d.mips = settings->mips;
    /* The sky seen through the windows (alpha 0 there: the light gets in). */
    d.background[0] = 0.62f;
    d.background[1] = 0.76f;
    d.background[2] = 0.95f;
    d.near_plane = 0.05f;
    d.far_plane = 50.0f;
    d.progress = settings->progress;
    d.progress_user = settings->progress_user;
    d.label = label;
    return d;
}

/* Bakes `d` into a new cubemap, timed. */
static lc_result timed_bake(cr_scene* s, const lc_bake_desc* d, lc_cubemap* out, double* seconds) {
    const double t0 = now_seconds();
    const lc_result r = check(lc_cubemap_bake(s->ctx, d, out), "lc_cubemap_bake");
    *seconds = now_seconds() - t0;
    return r;
}

/* Bakes the static scene, unlit, from `at` (each probe sees the other
 * space through the doorway). */
static lc_result bake_from(cr_scene* s, const cr_scene_settings* settings, const float at[3], uint32_t size,
                           const char* label, lc_cubemap* out, double* seconds) {
    static const cr_bake_lighting unlit = {{0}, 0};
    lc_bake_item items[STATIC_ITEMS];
    lc_bake_desc d = scene_bake(settings, at, size, label);
    d.items = items;
    d.item_count = static_items(s, 1, &unlit, items);
    return timed_bake(s, &d, out, seconds);
}

/* The realtime probe's items: the static scene's but the floors (only the
 * floors read it, and no floor reflects a floor), and the pawn where
 * `state` puts it, lit as it is drawn (out of the shadow map, as there). */
static uint32_t realtime_items(const cr_scene* s, const cr_state* state, const cr_bake_lighting* lighting,
                               lc_bake_item items[STATIC_ITEMS + 1]) {
    const uint32_t n = static_items(s, 0, lighting, items);
    memset(&items[n], 0, sizeof items[n]);
    items[n].mesh = s->pawn;
    cr_bake_lighting pawn = *lighting;
    pawn.shadows |= LC_SHADOWS_NO_SHADOW_MAP;
    light_item(&items[n], cr_pawn_color, &pawn);
    cr_state_pawn_model(state, items[n].model);
    return n + 1;
}

/* A box probe of `cubemap` captured at `at`, its proxy [lo, hi]. */
static lc_probe_desc box_probe(lc_cubemap cubemap, const float at[3], const float lo[3], const float hi[3],
                               const char* label) {
    lc_probe_desc p = {0};
    p.cubemap = cubemap;
    p.proxy = LC_PROXY_BOX;
    memcpy(p.position, at, sizeof p.position);
    memcpy(p.box_min, lo, sizeof p.box_min);
    memcpy(p.box_max, hi, sizeof p.box_max);
    p.label = label;
    return p;
}

/* The room's probe of `cubemap`: its box, and its influence. The room's
 * influence is its box reaching across the band, hard-edged, and out past
 * its other walls (nothing is drawn there) far enough that the floor tiles
 * away from the doorway lie wholly inside it and read the room's probe
 * alone; the alcove's is its box reaching back across the band, its weight
 * rising over it (the smaller volume takes its weight first). Both are
 * interior: what the two leave goes back to them, never to a sky. */
static lc_probe_desc room_probe(lc_cubemap cubemap, const float at[3], const float box_min[3], const char* label) {
    lc_probe_desc room = box_probe(cubemap, at, box_min, cr_room_max, label);
    room.influence.shape = LC_INFLUENCE_BOX;
    for (int a = 0; a < 3; ++a) {
        room.influence.box_min[a] = cr_room_min[a] - influence_margin;
        room.influence.box_max[a] = cr_room_max[a] + influence_margin;
    }
    room.influence.box_min[2] = band_alcove_side;
    room.influence.interior = 1;
    return room;
}

/* The realtime probe: baked whole once here, lit, with the pawn and the
 * light where the animation starts (no shadow map yet: none is rendered),
 * then re-baked a step a frame, on the GPU (no read-back,
 * no CPU copy), at the static probe's face size, with a box-filtered chain:
 * the GPU's lobe filter costs a software rasteriser tens of milliseconds a
 * level, and the floor, nearly a mirror, reads the sharp levels.
 *
 * Its capture point is the camera's mirror image under the floor, its box
 * the room's reaching down to it. Every ray a floor reflects toward the
 * camera comes from that point, so a corrected lookup from there is a
 * mirror's: the pawn's image lands under the pawn (from the room's middle
 * the box would paste it onto the wall behind). The rays the floor reflects
 * rise, so they meet the deeper box where they meet the room's; with the
 * floors left out of the bake, the capture point sees up into the room.
 * The camera is fixed here; a moving one would move the capture point with
 * each re-bake. */
static lc_result bake_realtime(cr_scene* s, const cr_scene_settings* settings) {
    if (!settings->realtime_faces) return LC_OK;
    const float mirrored_eye[3] = {cr_camera_eye[0], -cr_camera_eye[1], cr_camera_eye[2]};
    const float box_min[3] = {cr_room_min[0], mirrored_eye[1], cr_room_min[2]};
    s->realtime_bake = scene_bake(settings, mirrored_eye, settings->cubemap_size, "chess room (realtime)");
    s->realtime_bake.mips = LC_MIPS_GENERATE;
    s->realtime_bake.flags = LC_BAKE_ON_GPU;
    s->realtime_bake.progress = NULL; /* one pass, no filter stage to show */
    s->realtime_budget.faces = settings->realtime_faces;
    cr_state start;
    cr_state_animate(&start, 0.0f);
    lc_bake_item items[STATIC_ITEMS + 1];
    lc_bake_desc d = s->realtime_bake;
    d.items = items;
    const cr_bake_lighting lit = {s->light, LC_SHADOWS_NO_SHADOW_MAP};
    d.item_count = realtime_items(s, &start, &lit, items);
    lc_result r = timed_bake(s, &d, &s->realtime_cubemap, &s->realtime_bake_seconds);
    if (r != LC_OK) return r;
    const lc_probe_desc p = room_probe(s->realtime_cubemap, mirrored_eye, box_min, "room (realtime)");
    return check(lc_probe_create(s->ctx, &p, &s->probe_realtime), "lc_probe_create");
}

static lc_result bake(cr_scene* s, const cr_scene_settings* settings) {
    lc_result r = bake_from(s, settings, capture, settings->cubemap_size, "chess room", &s->cubemap, &s->bake_seconds);
    /* The alcove is small and seen from afar: half the room's face size. */
    const uint32_t alcove_size = settings->cubemap_size / 2 < 16 ? 16 : settings->cubemap_size / 2;
    if (r == LC_OK)
        r = bake_from(s, settings, alcove_capture, alcove_size, "alcove", &s->alcove_cubemap, &s->alcove_bake_seconds);
    if (r != LC_OK) return r;

    const lc_probe_desc room = room_probe(s->cubemap, capture, cr_room_min, "room (box)");
    r = check(lc_probe_create(s->ctx, &room, &s->probe_box), "lc_probe_create");
    if (r != LC_OK) return r;

    lc_probe_desc alcove = box_probe(s->alcove_cubemap, alcove_capture, cr_alcove_min, cr_alcove_max, "alcove (box)");
    alcove.influence.shape = LC_INFLUENCE_BOX;
    memcpy(alcove.influence.box_min, cr_alcove_min, sizeof alcove.influence.box_min);
    memcpy(alcove.influence.box_max, cr_alcove_max, sizeof alcove.influence.box_max);
    alcove.influence.box_max[2] = band_room_side;
    alcove.influence.blend_distance[5] = band_room_side - band_alcove_side; /* its +z face: rises across the band */
    alcove.influence.interior = 1;
    r = check(lc_probe_create(s->ctx, &alcove, &s->probe_alcove), "lc_probe_create");
    if (r != LC_OK) return r;

    /* The comparison's infinite probe: the room's cubemap, no box. */
    lc_probe_desc infinite = box_probe(s->cubemap, capture, cr_room_min, cr_room_max, "room (infinite)");
    infinite.proxy = LC_PROXY_INFINITE;
    return check(lc_probe_create(s->ctx, &infinite, &s->probe_infinite), "lc_probe_create");
}

static lc_result create_light(cr_scene* s, const cr_scene_settings* settings) {
    cr_state start;
    cr_state_animate(&start, 0.0f);
    lc_light_desc d = {0};
    cr_state_light_position(&start, d.position);
    d.color[0] = 1.0f;
    d.color[1] = 0.9f;
    d.color[2] = 0.74f;
    d.intensity = 1.35f;
    d.shadow_probe = s->probe_box;
    /* Soft shadows from the light's size (the area-light rule): a sill's
     * shadow is sharp next to it and blurred across the room, with the
     * penumbra a ball of this radius casts; no softness factor to tune. */
    d.radius = SUN_RADIUS;
    d.shadow_map_size = settings->shadow_map_size;
    d.shadow_map_taps = settings->shadow_map_taps;
    d.label = "sun";
    return check(lc_light_create(s->ctx, &d, &s->light), "lc_light_create");
}

lc_result cr_scene_create(lc_context* ctx, const cr_scene_settings* settings, cr_scene* out) {
    memset(out, 0, sizeof *out);
    out->ctx = ctx;
    out->correction = settings->correction;
    out->glass = settings->glass;
    out->queen_diameter = cr_queen_body_diameter();
    out->queen_chord = cr_queen_longest_chord();
    lc_texture floor_texture = {0}, wall_texture = {0}, ceiling_texture = {0};
    lc_result r = make_texture(ctx, FLOOR_TEXTURE, floor_texel, "chessboard", &floor_texture);
    if (r == LC_OK) r = make_texture(ctx, WALL_TEXTURE, wall_texel, "wallpaper", &wall_texture);
    if (r == LC_OK) r = make_texture(ctx, CEILING_TEXTURE, ceiling_texel, "ceiling", &ceiling_texture);
    for (int i = 0; i < CR_ROOM_PARTS; ++i) { /* before anything can fail, so destroy finds them */
        const int floor = i == CR_FLOOR || i == CR_ALCOVE_FLOOR, ceiling = i == CR_CEILING || i == CR_ALCOVE_CEILING;
        out->room[i].texture = floor ? floor_texture : ceiling ? ceiling_texture : wall_texture;
        memcpy(out->room[i].tint, room_tints[i], sizeof out->room[i].tint);
        out->room[i].lit = i < CR_ALCOVE_FLOOR;
        out->room[i].mesh_count = i == CR_FLOOR ? CR_FLOOR_TILES : 1;
    }
    for (int i = 0; i < CR_ROOM_PARTS && r == LC_OK; ++i) {
        const int tiles = i == CR_FLOOR ? CR_FLOOR_TILES_A_SIDE : 1;
        for (uint32_t m = 0; m < out->room[i].mesh_count && r == LC_OK; ++m) {
            geometry g = {0};
            make_room_part(i, (int)m, tiles, &g);
            r = upload(ctx, &g, room_parts[i].label, &out->room[i].mesh[m]);
        }
    }
    static void (*const profiles[3])(cr_profile*) = {cr_queen_profile, pawn_profile, sun_profile};
    lc_mesh* const meshes[3] = {&out->queen, &out->pawn, &out->sun};
    static const char* const labels[3] = {"queen", "pawn", "sun"};
    for (int i = 0; i < 3 && r == LC_OK; ++i) {
        cr_profile p = {0};
        profiles[i](&p);
        geometry g = {0};
        make_lathe(&p, CR_LATHE_SEGMENTS, &g);
        r = upload(ctx, &g, labels[i], meshes[i]);
    }
    if (r == LC_OK) r = bake(out, settings);
    if (r == LC_OK) r = create_light(out, settings);
    if (r == LC_OK) r = bake_realtime(out, settings); /* a lit bake: after the light */
    if (r != LC_OK) cr_scene_destroy(out);
    return r;
}

/* Destroys what a (maybe half-built) scene made: a zero handle was never
 * made, and destroying it is a no-op, so one path serves both. */
#define DESTROY(fn, handle) check(fn(s->ctx, handle), #fn)

void cr_scene_destroy(cr_scene* s) {
    if (!s->ctx) return;
    DESTROY(lc_light_destroy, s->light);
    DESTROY(lc_probe_destroy, s->probe_box);
    DESTROY(lc_probe_destroy, s->probe_infinite);
    DESTROY(lc_probe_destroy, s->probe_alcove);
    DESTROY(lc_probe_destroy, s->probe_realtime);
    DESTROY(lc_cubemap_destroy, s->realtime_cubemap);
    DESTROY(lc_cubemap_destroy, s->cubemap);
    DESTROY(lc_cubemap_destroy, s->alcove_cubemap);
    DESTROY(lc_mesh_destroy, s->queen);
    DESTROY(lc_mesh_destroy, s->pawn);
    DESTROY(lc_mesh_destroy, s->sun);
    for (int i = 0; i < CR_ROOM_PARTS; ++i)
        for (uint32_t m = 0; m < s->room[i].mesh_count; ++m) DESTROY(lc_mesh_destroy, s->room[i].mesh[m]);
    /* Three textures, shared by the parts. */
    DESTROY(lc_texture_destroy, s->room[CR_FLOOR].texture);
    DESTROY(lc_texture_destroy, s->room[CR_CEILING].texture);
    DESTROY(lc_texture_destroy, s->room[CR_WALL_POS_X].texture);
    memset(s, 0, sizeof *s);
}

/* ------------------------------------------------------------------------ */
/* What moves                                                               */
/* ------------------------------------------------------------------------ */

void cr_state_animate(cr_state* state, float t) {
    /* The light sweeps from beyond the -Z wall round to beyond +X, sinking
     * as it goes (an afternoon), so the window patches travel across the
     * floor and up the walls, and stretch. */
    state->light_angle = -1.25f + 1.7f * t;
    state->light_height = 6.0f - 2.5f * t;
    /* The pawn walks a circle across the room; at t = 0.72 (the moment the
     * comparisons show) it stands in a window's sunlight, its shadow-map
     * shadow falling on the lit floor. */
    const float a = 2.0f * PI * (t - 0.72f);
    state->pawn[0] = 0.9f + 1.3f * cosf(a);
    state->pawn[1] = 1.0f + 1.3f * sinf(a);
    cr_state_clamp(state);
}

void cr_state_clamp(cr_state* state) {
    state->light_height = fminf(fmaxf(state->light_height, 1.0f), 9.0f);
    const float margin = 0.6f; /* the pawn's foot, and a little air */
    for (int i = 0; i < 2; ++i)
        state->pawn[i] = fminf(fmaxf(state->pawn[i], cr_room_min[2 * i] + margin), cr_room_max[2 * i] - margin);
    /* Keep it out of the queen: push it to the edge of her circle. */
    const float dx = state->pawn[0] - cr_queen_position[0], dz = state->pawn[1] - cr_queen_position[2];
    const float d = sqrtf(dx * dx + dz * dz), keep = 0.9f;
    if (d < keep) {
        state->pawn[0] = cr_queen_position[0] + (d > 0 ? dx / d : 1.0f) * keep;
        state->pawn[1] = cr_queen_position[2] + (d > 0 ? dz / d : 0.0f) * keep;
    }
}

void cr_state_light_position(const cr_state* state, float out[3]) {
    out[0] = light_orbit * cosf(state->light_angle);
    out[1] = state->light_height;
    out[2] = light_orbit * sinf(state->light_angle);
}

void cr_state_pawn_model(const cr_state* state, float out[16]) {
    memset(out, 0, 16 * sizeof(float));
    out[0] = out[5] = out[10] = out[15] = 1.0f;
    out[12] = state->pawn[0];
    out[14] = state->pawn[1];
}

/* ------------------------------------------------------------------------ */
/* The realtime probe, frame by frame                                       */
/* ------------------------------------------------------------------------ */

/* Steps the re-bake within `budget`, beginning one from `state` if none is
 * under way; `whole`: step on until it completes. */
static lc_result update_realtime(cr_scene* s, const cr_state* state, const cr_bake_lighting* lighting,
                                 const lc_update_budget* budget, int whole) {
    if (!s->realtime_cubemap.id) return LC_OK;
    lc_result r = LC_OK;
    do {
        if (!s->realtime_updating) {
            lc_bake_item items[STATIC_ITEMS + 1];
            lc_bake_desc d = s->realtime_bake;
            d.items = items; /* copied by the module: the array need not outlive the call */
            d.item_count = realtime_items(s, state, lighting, items);
            r = check(lc_cubemap_update_begin(s->ctx, s->realtime_cubemap, &d), "lc_cubemap_update_begin");
            if (r != LC_OK) return r;
            s->realtime_updating = 1;
        }
        int complete = 0;
        r = check(lc_cubemap_update_step(s->ctx, s->realtime_cubemap, budget, &complete), "lc_cubemap_update_step");
        if (complete) s->realtime_updating = 0;
    } while (r == LC_OK && whole && s->realtime_updating);
    return r;
}

lc_result cr_scene_update_realtime(cr_scene* s, const cr_state* state, const cr_bake_lighting* lighting) {
    return update_realtime(s, state, lighting, &s->realtime_budget, 0);
}

lc_result cr_scene_refresh_realtime(cr_scene* s, const cr_state* state, const cr_bake_lighting* lighting) {
    const lc_update_budget all = {6, 0};
    s->realtime_updating = 0; /* the next begin drops the re-bake under way */
    return update_realtime(s, state, lighting, &all, 1);
}
