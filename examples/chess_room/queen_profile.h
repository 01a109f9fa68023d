/*
 * queen_profile.h — the queen's lathe profile and the pieces it is built
 * from, in one place for the chess room (scene.c) and the tests' glass queen.
 * Static inline functions only, so it is C99 and C++ alike and every file
 * that includes it makes the same points.
 */
#ifndef CR_QUEEN_PROFILE_H
#define CR_QUEEN_PROFILE_H

#include <math.h>

#define CR_PROFILE_PI 3.14159265358979f

/* A lathe profile: (radius, height) points from the bottom centre up to the
 * top centre, made of straight runs and circular arcs. */
#define CR_PROFILE_MAX 128
typedef struct cr_profile {
    float r[CR_PROFILE_MAX], y[CR_PROFILE_MAX];
    int count;
} cr_profile;

static inline void cr_profile_point(cr_profile* p, float r, float y) {
    if (p->count < CR_PROFILE_MAX) {
        p->r[p->count] = r;
        p->y[p->count] = y;
        ++p->count;
    }
}

/* An arc around (cr, cy) from angle a0 to a1 in degrees (0 = outward). */
static inline void cr_profile_arc(cr_profile* p, float cr, float cy, float radius, float a0, float a1, int steps) {
    for (int i = 0; i <= steps; ++i) {
        const float a = (a0 + (a1 - a0) * (float)i / (float)steps) * CR_PROFILE_PI / 180.0f;
        cr_profile_point(p, fmaxf(cr + radius * cosf(a), 0.0f), cy + radius * sinf(a));
    }
}

/* A base common to the pieces: a foot with two rounded mouldings. */
static inline void cr_piece_base(cr_profile* p, float radius) {
    cr_profile_point(p, 0.0f, 0.0f);
    cr_profile_point(p, radius, 0.0f);
    cr_profile_arc(p, radius, 0.08f, 0.05f, -90, 90, 8);
    cr_profile_point(p, radius * 0.82f, 0.15f);
    cr_profile_arc(p, radius * 0.78f, 0.19f, 0.04f, -90, 90, 6);
}

/* The queen, 1.55 m tall (her crown's ball, centred at 1.45 m) on a base of
 * radius 0.46 m, standing at the origin. */
static inline void cr_queen_profile(cr_profile* p) {
    cr_piece_base(p, 0.46f);
    cr_profile_point(p, 0.27f, 0.32f);
    cr_profile_point(p, 0.18f, 0.60f);
    cr_profile_point(p, 0.14f, 0.88f);
    cr_profile_point(p, 0.26f, 0.91f);
    cr_profile_arc(p, 0.25f, 0.94f, 0.03f, -90, 90, 4);
    cr_profile_point(p, 0.14f, 1.00f);
    cr_profile_point(p, 0.16f, 1.12f);
    cr_profile_point(p, 0.25f, 1.28f);
    cr_profile_arc(p, 0.29f, 1.35f, 0.03f, -120, 90, 6);
    cr_profile_point(p, 0.10f, 1.36f);
    cr_profile_arc(p, 0.0f, 1.45f, 0.10f, -65, 90, 10);
}

/* The mean of a profile's diameter over the heights y0..y1, each height
 * weighted alike (the runs there taken as straight, arcs by their points). */
static inline float cr_profile_mean_diameter(const cr_profile* p, float y0, float y1) {
    float area = 0.0f; /* of the half-silhouette between y0 and y1 */
    for (int i = 0; i + 1 < p->count; ++i) {
        const float a = p->y[i], b = p->y[i + 1];
        const float lo = fmaxf(fminf(a, b), y0), hi = fminf(fmaxf(a, b), y1);
        if (hi <= lo) continue;
        const float t0 = (lo - a) / (b - a), t1 = (hi - a) / (b - a);
        const float r0 = p->r[i] + (p->r[i + 1] - p->r[i]) * t0, r1 = p->r[i] + (p->r[i + 1] - p->r[i]) * t1;
        area += 0.5f * (r0 + r1) * (hi - lo);
    }
    return 2.0f * area / (y1 - y0);
}

/* The queen's body, from the top of the base's upper moulding (0.23 m) to
 * where her crown flares (1.28 m): what most rays through her cross. */
#define CR_QUEEN_BODY_BOTTOM 0.23f
#define CR_QUEEN_BODY_TOP 1.28f

/* Her body's typical diameter (0.41 m): the thickness of solid glass
 * modelled as a sphere touching her surface (LC_SOLID_SPHERE). */
static inline float cr_queen_body_diameter(void) {
    cr_profile p = {{0}, {0}, 0};
    cr_queen_profile(&p);
    return cr_profile_mean_diameter(&p, CR_QUEEN_BODY_BOTTOM, CR_QUEEN_BODY_TOP);
}

/* A profile's longest chord: the farthest apart two of its points are once
 * revolved, which is on opposite sides of the axis in one plane. */
static inline float cr_profile_longest_chord(const cr_profile* p) {
    float longest = 0.0f;
    for (int i = 0; i < p->count; ++i)
        for (int j = i; j < p->count; ++j) longest = fmaxf(longest, hypotf(p->r[i] + p->r[j], p->y[i] - p->y[j]));
    return longest;
}

/* Her longest chord (1.62 m, from her base's rim to her crown's top): how
 * far a refracted ray may travel inside her, so how far
 * LC_SOLID_BACK_FACES marches. */
static inline float cr_queen_longest_chord(void) {
    cr_profile p = {{0}, {0}, 0};
    cr_queen_profile(&p);
    return cr_profile_longest_chord(&p);
}

/* The segments the chess room revolves every piece's profile into. */
#define CR_LATHE_SEGMENTS 64

#endif
