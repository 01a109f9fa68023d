// Tests of the Embree reference renderer against values worked out by hand
// or analytically (no Embree on the expected side).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "reference/reference.h"

namespace {

using lc_ref::Hit;
using lc_ref::Image;
using lc_ref::Light;
using lc_ref::LightImage;
using lc_ref::Mesh;
using lc_ref::Scene;
using lc_ref::SecondaryRay;
using lc_ref::Texture;
using lc_ref::View;
using lc_ref::Wrap;

constexpr float kRoomHalf = 2.0f;

// Wall colours in GL face order +X -X +Y -Y +Z -Z; exact in 8 bits.
const glm::vec3 kWallColors[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
const glm::vec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

// A parallelogram centre +- u +- v facing cross(u, v), texcoords (0,0)..(1,1) from corner -u-v.
Mesh quad(glm::vec3 centre, glm::vec3 u, glm::vec3 v, glm::vec3 color = glm::vec3(1.0f)) {
    Mesh mesh;
    mesh.positions = {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
    mesh.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.color = color;
    return mesh;
}

// A square of half size `half` at `centre` facing `normal` (a unit axis or any unit vector).
Mesh square_facing(glm::vec3 centre, glm::vec3 normal, float half, glm::vec3 color) {
    const glm::vec3 helper = std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::normalize(glm::cross(helper, normal)) * half;
    return quad(centre, u, glm::cross(normal, u), color);  // |v| = half, cross(u, v) = normal * half^2
}

// A closed box room of half size `half` around `centre`; wall f (outward axis kAxes[f]) faces inward.
void add_room(Scene& scene, glm::vec3 centre = glm::vec3(0.0f), float half = kRoomHalf) {
    for (int f = 0; f < 6; ++f)
        scene.add_mesh(square_facing(centre + half * kAxes[f], -kAxes[f], half, kWallColors[f]));
}

// The room with its far (-Z) wall in 4 x 4 tiles of distinct colours, so that rays bent a little
// further toward or away from the far wall see a different colour.
void add_tiled_room(Scene& scene) {
    for (int f = 0; f < 5; ++f)
        scene.add_mesh(square_facing(kRoomHalf * kAxes[f], -kAxes[f], kRoomHalf, kWallColors[f]));
    const float tile_half = kRoomHalf / 4.0f;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            const glm::vec3 centre(-kRoomHalf + (2.0f * float(i) + 1.0f) * tile_half,
                                   -kRoomHalf + (2.0f * float(j) + 1.0f) * tile_half, -kRoomHalf);
            const glm::vec3 color(float(i + 1) / 5.0f, float(j + 1) / 5.0f, 0.5f);
            scene.add_mesh(quad(centre, {tile_half, 0, 0}, {0, tile_half, 0}, color));  // faces +z, into the room
        }
    }
}

// The wall of the room (half size kRoomHalf at the origin) that a ray from `origin` inside it hits, or -1 when
// the hit point lies within `margin` of an edge of the wall.
int room_wall_hit(glm::vec3 origin, glm::vec3 direction, float margin = 0.01f, glm::vec3* point = nullptr) {
    float nearest = INFINITY;
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
        if (direction[a] == 0.0f) continue;
        const float t = ((direction[a] > 0 ? kRoomHalf : -kRoomHalf) - origin[a]) / direction[a];
        if (t < nearest) nearest = t, axis = a;
    }
    const glm::vec3 p = origin + nearest * direction;
    for (int a = 0; a < 3; ++a) {
        if (a != axis && std::abs(p[a]) > kRoomHalf - margin) return -1;
    }
    if (point) *point = p;
    return 2 * axis + (direction[axis] > 0 ? 0 : 1);
}

// The colour a ray from inside add_tiled_room's room sees, worked out analytically; false when its hit lies
// within `margin` of a seam between walls or tiles.
bool tiled_room_color(glm::vec3 origin, glm::vec3 direction, glm::vec3* color, float margin = 0.02f) {
    glm::vec3 p;
    const int wall = room_wall_hit(origin, direction, margin, &p);
    if (wall < 0) return false;
    if (wall != 5) {
        *color = kWallColors[wall];
        return true;
    }
    const float tile = kRoomHalf / 2.0f;  // 4 tiles across the wall
    const glm::vec2 in_tiles = (glm::vec2(p) + kRoomHalf) / tile;
    const glm::vec2 index = glm::floor(in_tiles), from_seam = glm::min(in_tiles - index, index + 1.0f - in_tiles);
    if (std::min(from_seam.x, from_seam.y) * tile < margin) return false;
    *color = glm::vec3((index.x + 1.0f) / 5.0f, (index.y + 1.0f) / 5.0f, 0.5f);
    return true;
}

// Among the pixels of `image` whose expected colour `expected(x, y, &colour)` can call, the fraction that
// match it (to float rounding); `callable` gets their number.
template <typename Expected>
double fraction_matching(const Image& image, const Expected& expected, int* callable) {
    int match = 0;
    *callable = 0;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            glm::vec3 color;
            if (!expected(x, y, &color)) continue;
            ++*callable;
            const glm::vec3 actual = image.rgb[size_t(y) * image.width + x];
            match += glm::all(glm::lessThan(glm::abs(actual - color), glm::vec3(1e-5f)));
        }
    }
    return *callable ? double(match) / *callable : 0.0;
}

View look_at(glm::vec3 eye, glm::vec3 target, float fov_degrees, uint32_t size) {
    View view;
    view.eye = eye;
    view.width = view.height = size;
    view.view_projection =
        glm::perspective(glm::radians(fov_degrees), 1.0f, 0.1f, 20.0f) * glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    return view;
}

// The documented primary ray of pixel (x, y), written out again on the test side.
glm::vec3 pixel_direction(const View& view, uint32_t x, uint32_t y) {
    const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(view.width) - 1.0f,
                        1.0f - 2.0f * (float(y) + 0.5f) / float(view.height));
    const glm::vec4 far_point = glm::inverse(view.view_projection) * glm::vec4(ndc, 1.0f, 1.0f);
    return glm::normalize(glm::vec3(far_point) / far_point.w - view.eye);
}

size_t masked_count(const Image& image) {
    size_t count = 0;
    for (uint8_t m : image.mask) count += m;
    return count;
}

void expect_vec3_near(glm::vec3 actual, glm::vec3 expected, float tolerance, const char* what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

Texture texture_2x2() {
    // Row 0 (t = 0) first: texel (i, j) at bytes ((j * 2 + i) * 4).
    return Texture{2, 2, {0, 10, 20, 255, 100, 110, 120, 255, 200, 210, 220, 255, 40, 50, 60, 255}};
}

glm::vec3 texel_2x2(int i, int j) {
    const Texture t = texture_2x2();
    const uint8_t* p = &t.rgba8[size_t(j * 2 + i) * 4];
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

TEST(SampleLinear, TexelCentresAverageAndWrapModes) {
    const Texture texture = texture_2x2();
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            const glm::vec2 centre((float(i) + 0.5f) / 2.0f, (float(j) + 0.5f) / 2.0f);
            for (Wrap wrap : {Wrap::kClampToEdge, Wrap::kRepeat}) {
                expect_vec3_near(lc_ref::sample_linear(texture, centre, wrap), texel_2x2(i, j), 1e-6f, "centre");
            }
        }
    }
    const glm::vec3 average = (texel_2x2(0, 0) + texel_2x2(1, 0) + texel_2x2(0, 1) + texel_2x2(1, 1)) / 4.0f;
    expect_vec3_near(lc_ref::sample_linear(texture, {0.5f, 0.5f}, Wrap::kRepeat), average, 1e-6f, "middle");
    // At the corner the footprint spans texels -1 and 0: clamp repeats texel 0, repeat wraps -1 to 1.
    expect_vec3_near(lc_ref::sample_linear(texture, {0.0f, 0.0f}, Wrap::kClampToEdge), texel_2x2(0, 0), 1e-6f,
                     "clamp corner");
    expect_vec3_near(lc_ref::sample_linear(texture, {0.0f, 0.0f}, Wrap::kRepeat), average, 1e-6f, "repeat corner");
    // Repeat is periodic in both directions, negative coordinates included.
    expect_vec3_near(lc_ref::sample_linear(texture, {-1.75f, 2.25f}, Wrap::kRepeat), texel_2x2(0, 0), 1e-6f,
                     "repeat period");
}

TEST(Intersect, QuadHitsBackFacesMissesAndInterpolation) {
    Mesh mesh = quad({0, 0, -2}, {1, 0, 0}, {0, 1, 0});  // faces +z
    const glm::vec3 normals[4] = {{0, 0, 1},
                                  glm::normalize(glm::vec3(1, 0, 1)),
                                  glm::normalize(glm::vec3(0, 1, 1)),
                                  glm::normalize(glm::vec3(-1, 0, 1))};
    mesh.normals.assign(normals, normals + 4);
    Scene scene;
    scene.add_mesh(mesh);
    scene.commit();

    const Hit front = scene.intersect({0, 0, 0}, {0, 0, -1});
    ASSERT_TRUE(front.hit);
    EXPECT_FLOAT_EQ(front.t, 2.0f);
    expect_vec3_near(front.position, {0, 0, -2}, 1e-6f, "front position");
    expect_vec3_near(front.geometric_normal, {0, 0, 1}, 1e-6f, "front geometric normal");
    EXPECT_TRUE(front.front_face);
    EXPECT_EQ(front.mesh, 0);

    const Hit back = scene.intersect({0.5f, -0.5f, -4}, {0, 0, 1});
    ASSERT_TRUE(back.hit);
    EXPECT_FLOAT_EQ(back.t, 2.0f);
    EXPECT_FALSE(back.front_face);
    expect_vec3_near(back.geometric_normal, {0, 0, 1}, 1e-6f, "back geometric normal (unflipped)");
    EXPECT_LT(back.shading_normal.z, 0.0f) << "flipped toward the ray origin";

    EXPECT_FALSE(scene.intersect({0, 0, 0}, {0, 0, 1}).hit);
    EXPECT_FALSE(scene.intersect({3, 0, 0}, {0, 0, -1}).hit);
    EXPECT_FALSE(scene.intersect({0, 0, 0}, {0, 0, -1}, 2.5f).hit) << "t_near past the quad";

    // (0.5, -0.5) lies in triangle (0, 1, 2): p = p0 + 0.5 (p1 - p0) + 0.25 (p2 - p0), so weights
    // 0.25, 0.5, 0.25 for vertices 0, 1, 2.
    const Hit inner = scene.intersect({0, 0, 0}, glm::vec3(0.5f, -0.5f, -2.0f));
    ASSERT_TRUE(inner.hit);
    EXPECT_FLOAT_EQ(inner.t, 1.0f);
    const glm::vec3 expected_normal = glm::normalize(0.25f * normals[0] + 0.5f * normals[1] + 0.25f * normals[2]);
    expect_vec3_near(inner.shading_normal, expected_normal, 1e-5f, "interpolated normal");
    EXPECT_NEAR(inner.texcoord.x, 0.75f, 1e-6f);
    EXPECT_NEAR(inner.texcoord.y, 0.25f, 1e-6f);

    const Hit inner_back = scene.intersect({0.5f, -0.5f, -3}, {0, 0, 1});
    ASSERT_TRUE(inner_back.hit);
    expect_vec3_near(inner_back.shading_normal, -expected_normal, 1e-5f, "flipped interpolated normal");
}

TEST(ColorAlong, TextureAtTheHitTexcoordOrFlatColour) {
    Scene scene;
    Mesh textured = quad({0, 0, -2}, {1, 0, 0}, {0, 1, 0});
    textured.texture = scene.add_texture(texture_2x2());
    textured.wrap = Wrap::kClampToEdge;
    scene.add_mesh(textured);
    scene.add_mesh(quad({0, 0, 2}, {0, 1, 0}, {1, 0, 0}, {0.25f, 0.5f, 0.75f}));  // faces -z, no texture
    scene.commit();

    const glm::vec3 direction(0.5f, -0.25f, -2.0f);  // texcoord (0.75, 0.375): u = 1.0, v = 0.25 in texels
    const Hit hit = scene.intersect({0, 0, 0}, direction);
    ASSERT_TRUE(hit.hit);
    const glm::vec3 color = scene.color_along({0, 0, 0}, direction);
    expect_vec3_near(color, lc_ref::sample_linear(texture_2x2(), hit.texcoord, Wrap::kClampToEdge), 1e-6f,
                     "sample at texcoord");
    expect_vec3_near(color, 0.75f * texel_2x2(1, 0) + 0.25f * texel_2x2(1, 1), 1e-5f, "by hand");
    expect_vec3_near(scene.color_along({0, 0, 0}, {0, 0, 1}), {0.25f, 0.5f, 0.75f}, 0.0f, "flat colour");
    expect_vec3_near(scene.color_along({0, 0, 0}, {1, 0, 0}), {0, 0, 0}, 0.0f, "miss is black");
}

// Table 3.21 forwards (direction to face and s, t), to check cube_face_direction is its inverse.
void face_and_st(glm::vec3 r, int* face, float* s, float* t) {
    const glm::vec3 m = glm::abs(r);
    float sc, tc, ma;
    if (m.x >= m.y && m.x >= m.z) {
        *face = r.x > 0 ? 0 : 1, sc = r.x > 0 ? -r.z : r.z, tc = -r.y, ma = m.x;
    } else if (m.y >= m.z) {
        *face = r.y > 0 ? 2 : 3, sc = r.x, tc = r.y > 0 ? r.z : -r.z, ma = m.y;
    } else {
        *face = r.z > 0 ? 4 : 5, sc = r.z > 0 ? r.x : -r.x, tc = -r.y, ma = m.z;
    }
    *s = 0.5f * (sc / ma + 1.0f);
    *t = 0.5f * (tc / ma + 1.0f);
}

TEST(CubeFaceDirection, InvertsTable321) {
    const glm::vec3 d = lc_ref::cube_face_direction(0, 0.75f, 0.25f);
    expect_vec3_near(d, {1.0f, 0.5f, -0.5f}, 0.0f, "+X at (0.75, 0.25)");
    for (int f = 0; f < 6; ++f) {
        expect_vec3_near(lc_ref::cube_face_direction(f, 0.5f, 0.5f), kAxes[f], 0.0f, "face centre");
        for (glm::vec2 st : {glm::vec2(0.75f, 0.25f), glm::vec2(0.1f, 0.8f), glm::vec2(0.9f, 0.6f)}) {
            int face;
            float s, t;
            face_and_st(lc_ref::cube_face_direction(f, st.x, st.y), &face, &s, &t);
            EXPECT_EQ(face, f);
            EXPECT_NEAR(s, st.x, 1e-6f) << "face " << f;
            EXPECT_NEAR(t, st.y, 1e-6f) << "face " << f;
        }
    }
    EXPECT_THROW(lc_ref::cube_face_direction(6, 0.5f, 0.5f), std::out_of_range);
}

TEST(RenderCubemap, EachFaceIsItsWall) {
    const glm::vec3 capture(0.5f, -0.25f, 1.0f);  // off the origin: the room is centred on the capture point
    Scene room;
    add_room(room, capture, 1.0f);
    room.commit();
    const int size = 8;
    const auto faces = lc_ref::render_cubemap(room, capture, size, 2);
    ASSERT_EQ(faces.size(), 6u);
    for (int f = 0; f < 6; ++f) {
        ASSERT_EQ(faces[f].size(), size_t(size * size * 4));
        int wrong = 0;
        for (int i = 0; i < size * size; ++i) {
            const uint8_t* p = &faces[f][size_t(i) * 4];
            for (int c = 0; c < 3; ++c) wrong += p[c] != uint8_t(kWallColors[f][c] * 255.0f);
            wrong += p[3] != 255;
        }
        EXPECT_EQ(wrong, 0) << "face " << f;
    }
}

TEST(RenderCubemap, RowZeroIsTZero) {
    // The -Z wall split in two: its upper half (y > 0) blue, its lower half red. On face -Z, t < 0.5 looks up
    // (direction y = -tc > 0), so rows 0 .. size/2 - 1 are blue.
    Scene scene;
    scene.add_mesh(quad({0, 0.5f, -1}, {1, 0, 0}, {0, 0.5f, 0}, {0, 0, 1}));
    scene.add_mesh(quad({0, -0.5f, -1}, {1, 0, 0}, {0, 0.5f, 0}, {1, 0, 0}));
    scene.commit();
    const int size = 4;
    const auto faces = lc_ref::render_cubemap(scene, glm::vec3(0.0f), size, 3);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const uint8_t* p = &faces[5][size_t(y * size + x) * 4];
            EXPECT_EQ(p[0], y < size / 2 ? 0 : 255) << "row " << y;
            EXPECT_EQ(p[2], y < size / 2 ? 255 : 0) << "row " << y;
        }
    }
}

TEST(ImageRgba8, RoundsAndClamps) {
    Image image;
    image.width = 2;
    image.height = 1;
    image.rgb = {{0.0f, 0.5f, 1.0f}, {-1.0f, 2.0f, 0.2f}};
    image.mask = {1, 0};
    const std::vector<uint8_t> expected = {0, 128, 255, 255, 0, 255, 51, 255};
    EXPECT_EQ(image.rgba8(), expected);
}

// The mirror floor scene: a mirror at y = -1 (x, z in [-1, 1]) facing up, in the room, seen from above at 45°.
struct MirrorFloor {
    Scene mirror, room;
    MirrorFloor() {
        mirror.add_mesh(square_facing({0, -1, 0}, {0, 1, 0}, 1.0f, glm::vec3(0.5f)));
        mirror.commit();
        add_room(room);
        room.commit();
    }
    static View view(uint32_t size) { return look_at({0, 1, 2}, {0, -1, 0}, 60.0f, size); }
};

TEST(Trace, ReflectionOffAMirrorFloor) {
    const MirrorFloor scene;
    const View view = MirrorFloor::view(64);
    const Image image = lc_ref::trace(scene.mirror, scene.room, view, SecondaryRay{});
    ASSERT_EQ(image.rgb.size(), 64u * 64u);

    int checked = 0, walls_seen = 0, misses = 0;
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const size_t pixel = size_t(y) * view.width + x;
            const glm::vec3 d = pixel_direction(view, x, y);
            const glm::vec3 p = view.eye + ((-1.0f - view.eye.y) / d.y) * d;  // on the mirror's plane
            const float inside = 1.0f - std::max(std::abs(p.x), std::abs(p.z));
            if (d.y >= 0.0f || inside < -0.01f) {
                EXPECT_EQ(image.mask[pixel], 0) << x << "," << y;
                EXPECT_EQ(image.rgb[pixel], glm::vec3(0.0f));
                ++misses;
                continue;
            }
            if (inside < 0.01f) continue;  // too close to the mirror's edge to call
            EXPECT_EQ(image.mask[pixel], 1) << x << "," << y;
            const int wall = room_wall_hit(p, glm::vec3(d.x, -d.y, d.z));
            if (wall < 0) continue;  // near a seam between walls
            walls_seen |= 1 << wall;
            ++checked;
            expect_vec3_near(image.rgb[pixel], kWallColors[wall], 1e-6f, "reflected wall");
        }
    }
    EXPECT_GT(checked, 500);
    EXPECT_GT(misses, 100);
    EXPECT_EQ(walls_seen, (1 << 0) | (1 << 1) | (1 << 2) | (1 << 5)) << "side walls, ceiling and the far wall";

    const Image again = lc_ref::trace(scene.mirror, scene.room, view, SecondaryRay{});
    EXPECT_EQ(again.rgb, image.rgb) << "deterministic whatever the thread schedule";

    const Image primary = lc_ref::trace_primary(scene.mirror, view);
    EXPECT_EQ(primary.mask, image.mask);
    for (size_t i = 0; i < primary.rgb.size(); ++i) {
        if (primary.mask[i]) {
            ASSERT_EQ(primary.rgb[i], glm::vec3(0.5f)) << "mirror's own colour, pixel " << i;
        }
    }
}

// A mirror traced in a scene that holds the mirror itself: from the point
// itself (start_offset 0) the reflected ray meets its own floor at t = 0 and
// sees the floor's colour; started a hair along it, it sees what it sees in
// the room without the mirror, so surfaces that reflect each other can share
// one scene.
TEST(Trace, StartOffsetLetsTheEnvironmentHoldTheMirror) {
    const MirrorFloor scene;
    Scene room_and_mirror;
    add_room(room_and_mirror);
    room_and_mirror.add_mesh(square_facing({0, -1, 0}, {0, 1, 0}, 1.0f, glm::vec3(0.5f)));
    room_and_mirror.commit();
    const View view = MirrorFloor::view(64);
    const Image alone = lc_ref::trace(scene.mirror, scene.room, view, SecondaryRay{});
    const Image from_point = lc_ref::trace(scene.mirror, room_and_mirror, view, SecondaryRay{});
    SecondaryRay offset;
    offset.start_offset = 1e-4f * room_and_mirror.extent();
    const Image started_past = lc_ref::trace(scene.mirror, room_and_mirror, view, offset);
    lc_ref::GlossyRay glossy;
    glossy.roughness = 0.3f;
    glossy.samples = 16;
    const Image glossy_alone = lc_ref::trace_glossy(scene.mirror, scene.room, view, glossy);
    glossy.start_offset = offset.start_offset;
    const Image glossy_past = lc_ref::trace_glossy(scene.mirror, room_and_mirror, view, glossy);
    int pixels = 0, self_hits = 0;
    for (size_t i = 0; i < alone.rgb.size(); ++i) {
        if (!alone.mask[i]) continue;
        ++pixels;
        self_hits += from_point.rgb[i] == glm::vec3(0.5f);
        expect_vec3_near(started_past.rgb[i], alone.rgb[i], 1e-6f, "started past the mirror");
        expect_vec3_near(glossy_past.rgb[i], glossy_alone.rgb[i], 1e-6f, "glossy, started past the mirror");
    }
    EXPECT_GT(pixels, 500);
    EXPECT_GT(self_hits, pixels / 2) << "the control: from the point itself the ray meets its own mirror";
}

// primary_meshes names the nearest mesh a pixel's ray hits: a small square
// in front of a larger one hides it where they overlap, and both match the
// mask trace_primary gives.
TEST(Trace, PrimaryMeshesNameTheNearestHit) {
    Scene scene;
    scene.add_mesh(square_facing({0, -1, 0}, {0, 1, 0}, 1.0f, glm::vec3(0.5f)));
    scene.add_mesh(square_facing({0, -0.5f, 0}, {0, 1, 0}, 0.25f, glm::vec3(0.25f)));
    scene.commit();
    const View view = MirrorFloor::view(64);
    const std::vector<int> meshes = lc_ref::primary_meshes(scene, view);
    const Image primary = lc_ref::trace_primary(scene, view);
    ASSERT_EQ(meshes.size(), primary.mask.size());
    int counts[3] = {0, 0, 0};
    for (size_t i = 0; i < meshes.size(); ++i) {
        ASSERT_GE(meshes[i], -1);
        ASSERT_LE(meshes[i], 1);
        EXPECT_EQ(meshes[i] >= 0, primary.mask[i] != 0) << "pixel " << i;
        if (meshes[i] >= 0) {
            EXPECT_EQ(primary.rgb[i], glm::vec3(meshes[i] == 0 ? 0.5f : 0.25f)) << "pixel " << i;
        }
        ++counts[meshes[i] + 1];
    }
    EXPECT_GT(counts[0], 100) << "misses";
    EXPECT_GT(counts[1], 500) << "the large square around the small one";
    EXPECT_GT(counts[2], 50) << "the small square, nearer, in front of the large one";
}

// With lighting, the reflected wall is lit: inside the closed room a point
// light lights each wall by its cosine, worked out here from the wall's
// plane; outside it, the walls shut it out and only the ambient is left.
TEST(Trace, ReflectionOfALitRoom) {
    const MirrorFloor scene;
    const View view = MirrorFloor::view(48);
    lc_ref::Light light;
    lc_ref::Lighting lighting;
    lighting.light = &light;
    lighting.color = glm::vec3(0.8f);
    lighting.ambient = glm::vec3(0.1f);
    SecondaryRay lit;
    lit.lighting = &lighting;
    for (const glm::vec3 at : {glm::vec3(0.3f, 0.5f, -0.4f), glm::vec3(5.0f, 0.5f, 0.0f)}) {
        light.position = at;
        const bool inside = std::abs(at.x) < kRoomHalf;
        const Image image = lc_ref::trace(scene.mirror, scene.room, view, lit);
        int checked = 0, lit_by_the_light = 0;
        for (uint32_t y = 0; y < view.height; ++y) {
            for (uint32_t x = 0; x < view.width; ++x) {
                const size_t pixel = size_t(y) * view.width + x;
                if (!image.mask[pixel]) continue;
                const glm::vec3 d = pixel_direction(view, x, y);
                const glm::vec3 p = view.eye + ((-1.0f - view.eye.y) / d.y) * d;
                glm::vec3 q;
                const int wall = room_wall_hit(p, glm::vec3(d.x, -d.y, d.z), 0.01f, &q);
                if (wall < 0) continue;
                const float n_dot_l = std::max(glm::dot(-kAxes[wall], glm::normalize(at - q)), 0.0f);
                const float direct = inside ? n_dot_l : 0.0f;
                expect_vec3_near(image.rgb[pixel], kWallColors[wall] * (lighting.ambient + lighting.color * direct),
                                 1e-4f, "lit wall");
                ++checked;
                lit_by_the_light += direct > 0.05f;
            }
        }
        EXPECT_GT(checked, 300);
        if (inside) {
            EXPECT_GT(lit_by_the_light, checked / 2) << "the control: the light must show";
        }
    }
}

// A water surface at y = 0 (x, z in [-1.9, 1.9]) facing up, inside the room.
struct WaterPlane {
    Scene water, room;
    WaterPlane() {
        water.add_mesh(square_facing({0, 0, 0}, {0, 1, 0}, 1.9f, glm::vec3(1.0f)));
        water.commit();
        add_tiled_room(room);
        room.commit();
    }
};

SecondaryRay refraction(float ior, SecondaryRay::Kind kind = SecondaryRay::Kind::kRefraction) {
    SecondaryRay ray;
    ray.kind = kind;
    ray.ior = ior;
    return ray;
}

// Pixels of `image` whose colour differs from what `surfaces` then `environment` show along the primary ray
// unbent; `masked` gets the number of masked pixels.
int differs_from_straight_through(const Image& image, const Scene& surfaces, const Scene& environment, const View& view,
                                  int* masked) {
    int differ = 0;
    *masked = 0;
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const size_t pixel = size_t(y) * view.width + x;
            const glm::vec3 d = pixel_direction(view, x, y);
            const Hit hit = surfaces.intersect(view.eye, d);
            EXPECT_EQ(image.mask[pixel], hit.hit ? 1 : 0);
            if (!hit.hit) continue;
            ++*masked;
            differ += image.rgb[pixel] != environment.color_along(hit.position, d);
        }
    }
    return differ;
}

TEST(Trace, RefractionThroughAWaterSurface) {
    const WaterPlane scene;
    // From above, at a shallow angle so bending toward the normal moves rays from the far wall to the floor.
    const View above = look_at({0, 0.5f, 1.8f}, {0, 0, -1}, 60.0f, 48);
    int masked = 0;
    const Image straight = lc_ref::trace(scene.water, scene.room, above, refraction(1.0f));
    EXPECT_EQ(differs_from_straight_through(straight, scene.water, scene.room, above, &masked), 0);
    EXPECT_GT(masked, 500);
    const Image water = lc_ref::trace(scene.water, scene.room, above, refraction(1.33f));
    EXPECT_GT(differs_from_straight_through(water, scene.water, scene.room, above, &masked), masked / 5);
    // Snell's law at the plane, worked out on the test side.
    int callable = 0;
    const double matching = fraction_matching(
        water,
        [&](uint32_t x, uint32_t y, glm::vec3* color) {
        const glm::vec3 d = pixel_direction(above, x, y);
        if (d.y >= 0.0f) return false;
        const glm::vec3 p = above.eye + (-above.eye.y / d.y) * d;
        if (std::max(std::abs(p.x), std::abs(p.z)) > 1.85f) return false;  // near or past the water's edge
        return tiled_room_color(p, glm::refract(d, glm::vec3(0, 1, 0), 1.0f / 1.33f), color);
        },
        &callable);
    EXPECT_GT(callable, 500);
    EXPECT_EQ(matching, 1.0);

    // From below, every ray that reaches the surface meets it under 30° of elevation, i.e. more than 60° from
    // the normal, past the critical angle asin(1 / 1.33) = 48.75°: total internal reflection everywhere.
    const glm::vec3 eye(0, -1, 1.5f);
    const float elevation = glm::radians(15.0f);
    const View below = look_at(eye, eye + glm::vec3(0, std::sin(elevation), -std::cos(elevation)), 30.0f, 48);
    const Image under = lc_ref::trace(scene.water, scene.room, below, refraction(1.33f));
    const Image mirror =
        lc_ref::trace(scene.water, scene.room, below, refraction(1.0f, SecondaryRay::Kind::kReflection));
    const Image through = lc_ref::trace(scene.water, scene.room, below, refraction(1.0f));
    ASSERT_GT(masked_count(under), 200u);
    EXPECT_EQ(under.mask, mirror.mask);
    int differ_from_through = 0;
    for (size_t i = 0; i < under.rgb.size(); ++i) {
        if (!under.mask[i]) continue;
        EXPECT_EQ(under.rgb[i], mirror.rgb[i]) << "pixel " << i;
        differ_from_through += under.rgb[i] != through.rgb[i];
    }
    EXPECT_GT(differ_from_through, int(masked_count(under)) / 2) << "the reflection is not the view through";
}

// A UV sphere (stacks x slices) with smooth normals, counter-clockwise seen from outside.
Mesh uv_sphere(glm::vec3 centre, float radius, int stacks, int slices) {
    Mesh mesh;
    for (int i = 0; i <= stacks; ++i) {
        const float theta = glm::pi<float>() * float(i) / float(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float phi = 2.0f * glm::pi<float>() * float(j) / float(slices);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            mesh.positions.push_back(centre + radius * n);
            mesh.normals.push_back(n);
        }
    }
    auto vertex = [&](int i, int j) { return uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const uint32_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
            if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, d, c});  // the rows at the poles are fans
            if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {a, c, b});
        }
    }
    return mesh;
}

TEST(Trace, TwoInterfacesThroughAGlassSphere) {
    const Mesh sphere = uv_sphere({0, 0, 0}, 0.5f, 32, 64);
    for (size_t i = 0; i < sphere.indices.size(); i += 3) {
        const glm::vec3 &p0 = sphere.positions[sphere.indices[i]], &p1 = sphere.positions[sphere.indices[i + 1]],
                        &p2 = sphere.positions[sphere.indices[i + 2]];
        ASSERT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), p0 + p1 + p2), 0.0f) << "triangle " << i / 3 << " faces in";
    }
    Scene glass, room;
    glass.add_mesh(sphere);
    glass.commit();
    add_tiled_room(room);
    room.commit();
    const View view = look_at({0, 0.3f, 2.2f}, {0, 0, 0}, 40.0f, 48);
    const SecondaryRay::Kind kind = SecondaryRay::Kind::kTwoInterfaces;

    int masked = 0;
    const Image straight = lc_ref::trace(glass, room, view, refraction(1.0f, kind));
    EXPECT_EQ(differs_from_straight_through(straight, glass, room, view, &masked), 0);
    EXPECT_GT(masked, 300);

    const Image lens = lc_ref::trace(glass, room, view, refraction(1.5f, kind));
    EXPECT_EQ(lens.mask, straight.mask);
    int black = 0, differ = 0;
    for (size_t i = 0; i < lens.rgb.size(); ++i) {
        if (!lens.mask[i]) continue;
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(std::isfinite(lens.rgb[i][c]) && lens.rgb[i][c] >= 0.0f && lens.rgb[i][c] <= 1.0f) << i;
        }
        black += lens.rgb[i] == glm::vec3(0.0f);  // internal reflections ran out: no wall is black
        differ += lens.rgb[i] != straight.rgb[i];
    }
    EXPECT_LT(black, masked / 50) << "a sphere of ior > 1 has no total internal reflection to speak of";
    EXPECT_GT(differ, masked / 5) << "the sphere inverts the view behind it";

    // The path through a perfect sphere, worked out on the test side: refract in, cross the chord, refract out.
    // The tessellated sphere bends rays a little differently, so compare away from the silhouette and allow a few
    // pixels whose far-wall hit lands on the other side of a seam.
    int callable = 0;
    const double matching = fraction_matching(
        lens,
        [&](uint32_t x, uint32_t y, glm::vec3* color) {
        const glm::vec3 d = pixel_direction(view, x, y);
        const float b = glm::dot(view.eye, d), c = glm::dot(view.eye, view.eye) - 0.25f;
        if (b * b - c <= 0.0f) return false;
        const glm::vec3 entry = view.eye + (-b - std::sqrt(b * b - c)) * d;
        const glm::vec3 entry_normal = entry / 0.5f;
        if (-glm::dot(entry_normal, d) < 0.3f) return false;  // too near the silhouette
        const glm::vec3 inside = glm::refract(d, entry_normal, 1.0f / 1.5f);
        const glm::vec3 exit = entry - 2.0f * glm::dot(entry, inside) * inside;
        const glm::vec3 out = glm::refract(inside, -exit / 0.5f, 1.5f);
        return tiled_room_color(exit, out, color, 0.05f);
        },
        &callable);
    EXPECT_GT(callable, 200);
    EXPECT_GT(matching, 0.99);
}

// A quad with one edge through `edge_point` along the unit `along`, reaching `size` either way along it and
// 2 * size from the edge in the unit direction `across`: an opaque half-plane for shadows.
Mesh half_plane(glm::vec3 edge_point, glm::vec3 along, glm::vec3 across, float size) {
    return quad(edge_point + size * across, size * along, size * across);
}

const glm::vec3 kUp(0, 1, 0);

// A glass prism with its edges along y: three side planes dot(n, p) = inradius and two caps, and the
// wall of narrow vertical stripes behind it where the light it bends lands.
struct GlassPrism {
    static constexpr float kInradius = 0.3f, kHalfHeight = 0.6f;
    static constexpr float kWallZ = -3.0f, kWallX0 = -2.0f, kWallX1 = 6.0f, kStripe = 0.05f;
    glm::vec3 normals[5];  // outward: the three sides, then the caps +y, -y
    float offsets[5];      // dot(normals[i], p) = offsets[i] on face i
    Scene glass, wall;

    GlassPrism() {
        // The face toward the camera turned 48.6° about y, near minimum deviation for ior 1.5 and a 60° apex;
        // the other two sides 120° further round.
        const float face = glm::radians(48.6f);
        for (int i = 0; i < 3; ++i) {
            const float a = face + glm::radians(120.0f) * float(i);
            normals[i] = glm::vec3(-std::sin(a), 0.0f, std::cos(a));
            offsets[i] = kInradius;
        }
        normals[3] = kUp, normals[4] = -kUp;
        offsets[3] = offsets[4] = kHalfHeight;
        glass.add_mesh(mesh());
        glass.commit();
        const int stripes = int(std::lround((kWallX1 - kWallX0) / kStripe));
        for (int k = 0; k < stripes; ++k) {
            const float x = kWallX0 + (float(k) + 0.5f) * kStripe;
            wall.add_mesh(quad({x, 0, kWallZ}, {kStripe / 2, 0, 0}, {0, 3, 0}, stripe_color(k)));
        }
        wall.commit();
    }

    // Neighbouring stripes differ in every channel (3, 5 and 7 are odd, so k * m mod 8 steps every time).
    static glm::vec3 stripe_color(int k) {
        return glm::vec3(float(k * 3 % 8), float(k * 5 % 8), float(k * 7 % 8)) / 7.0f;
    }

    Mesh mesh() const {
        // Corner k of the cross-section is where sides k and k + 1 meet.
        glm::vec3 corners[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = normals[k], b = normals[(k + 1) % 3];
            const float det = a.x * b.z - a.z * b.x;
            corners[k] = kInradius * glm::vec3((b.z - a.z) / det, 0.0f, (a.x - b.x) / det);
        }
        Mesh prism;
        auto add_face = [&](std::vector<glm::vec3> polygon, glm::vec3 outward) {
            if (glm::dot(glm::cross(polygon[1] - polygon[0], polygon[2] - polygon[0]), outward) < 0.0f)
                std::reverse(polygon.begin(), polygon.end());
            const uint32_t first = uint32_t(prism.positions.size());
            prism.positions.insert(prism.positions.end(), polygon.begin(), polygon.end());
            for (uint32_t i = 1; i + 1 < polygon.size(); ++i)
                prism.indices.insert(prism.indices.end(), {first, first + i, first + i + 1});
        };
        const glm::vec3 up(0, kHalfHeight, 0);
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 from = corners[(k + 2) % 3], to = corners[k];
            add_face({from - up, to - up, to + up, from + up}, normals[k]);
        }
        add_face({corners[0] + up, corners[1] + up, corners[2] + up}, kUp);
        add_face({corners[0] - up, corners[1] - up, corners[2] - up}, -kUp);
        return prism;
    }

    // Where a ray from `origin` along `direction` crosses the prism's boundary (entering from outside, or
    // leaving from inside): its point and face. False when it misses, or crosses within `margin` of an edge.
    bool crossing(glm::vec3 origin, glm::vec3 direction, bool leaving, glm::vec3* point, int* face,
                  float margin = 1e-3f) const {
        float t_in = 0.0f, t_out = INFINITY;
        int face_in = -1, face_out = -1;
        for (int i = 0; i < 5; ++i) {
            const float along = glm::dot(normals[i], direction);
            const float t = (offsets[i] - glm::dot(normals[i], origin)) / along;
            if (along < 0.0f && t > t_in) t_in = t, face_in = i;
            if (along > 0.0f && t < t_out) t_out = t, face_out = i;
        }
        *face = leaving ? face_out : face_in;
        if (*face < 0 || (!leaving && t_in > t_out)) return false;
        *point = origin + (leaving ? t_out : t_in) * direction;
        for (int i = 0; i < 5; ++i) {
            if (i != *face && offsets[i] - glm::dot(normals[i], *point) < margin) return false;
        }
        return true;
    }

    // The stripe a ray through the prism with index `ior` lands on, by Snell's law at its two planes; -1 when
    // it cannot be called (misses, crosses near an edge, reflects totally, or lands near a seam or off the wall).
    int stripe_seen(glm::vec3 eye, glm::vec3 d, float ior) const {
        glm::vec3 entry, exit;
        int in_face, out_face;
        if (!crossing(eye, d, false, &entry, &in_face)) return -1;
        const glm::vec3 inside = glm::refract(d, normals[in_face], 1.0f / ior);
        if (!crossing(entry, inside, true, &exit, &out_face)) return -1;
        const glm::vec3 out = glm::refract(inside, -normals[out_face], ior);
        if (out == glm::vec3(0.0f) || out.z >= 0.0f) return -1;
        const glm::vec3 p = exit + ((kWallZ - exit.z) / out.z) * out;
        const float in_stripes = (p.x - kWallX0) / kStripe, from_seam = in_stripes - std::floor(in_stripes);
        if (std::abs(p.y) > 2.9f || p.x < kWallX0 || p.x > kWallX1 || std::min(from_seam, 1.0f - from_seam) < 0.02f)
            return -1;
        return int(std::floor(in_stripes));
    }
};

TEST(Trace, DispersionSplitsTheChannelsThroughAGlassPrism) {
    const GlassPrism prism;
    const View view = look_at({0, 0, 3}, {0, 0, 0}, 16.0f, 48);
    const SecondaryRay::Kind two = SecondaryRay::Kind::kTwoInterfaces;
    SecondaryRay dispersed = refraction(1.5f, two);
    dispersed.dispersion = 1.0f;  // Abbe number 20: half spread (1.5 - 1) * 0.025 = 0.0125
    const float channel_iors[3] = {1.4875f, 1.5f, 1.5125f};

    const Image plain = lc_ref::trace(prism.glass, prism.wall, view, refraction(1.5f, two));
    SecondaryRay zero = refraction(1.5f, two);
    zero.dispersion = 0.0f;
    EXPECT_EQ(lc_ref::trace(prism.glass, prism.wall, view, zero).rgb, plain.rgb) << "dispersion 0 is one trace";
    const Image image = lc_ref::trace(prism.glass, prism.wall, view, dispersed);
    ASSERT_EQ(image.mask, plain.mask);
    ASSERT_GT(masked_count(image), 400u);

    // Each channel is its own single-index trace's channel, one interface or two.
    for (const SecondaryRay::Kind kind : {two, SecondaryRay::Kind::kRefraction}) {
        SecondaryRay ray = dispersed;
        ray.kind = kind;
        const Image split = kind == two ? image : lc_ref::trace(prism.glass, prism.wall, view, ray);
        const Image one_index = lc_ref::trace(prism.glass, prism.wall, view, refraction(1.5f, kind));
        int differ_from_one_index = 0;
        for (int c = 0; c < 3; ++c) {
            const Image single = lc_ref::trace(prism.glass, prism.wall, view, refraction(channel_iors[c], kind));
            for (size_t i = 0; i < split.rgb.size(); ++i) {
                ASSERT_EQ(split.rgb[i][c], single.rgb[i][c])
                    << "kind " << int(kind) << " channel " << c << " pixel " << i;
                differ_from_one_index += split.rgb[i][c] != one_index.rgb[i][c];
            }
        }
        std::printf("[ measured ] prism, dispersion 1, kind %d: %d channels of %zu pixels differ from ior 1.5 alone\n",
                    int(kind), differ_from_one_index, masked_count(image));
        EXPECT_GT(differ_from_one_index, int(masked_count(image)) / 2) << "the control: dispersion must show";
    }

    // Snell's law at the prism's planes, per channel, worked out on the test side.
    int split_stripes = 0;
    int callable = 0;
    const double matching = fraction_matching(
        image,
        [&](uint32_t x, uint32_t y, glm::vec3* color) {
        const glm::vec3 d = pixel_direction(view, x, y);
        int stripes[3];
        for (int c = 0; c < 3; ++c) {
            stripes[c] = prism.stripe_seen(view.eye, d, channel_iors[c]);
            if (stripes[c] < 0) return false;
            (*color)[c] = GlassPrism::stripe_color(stripes[c])[c];
        }
        split_stripes += stripes[0] != stripes[2];
        return true;
        },
        &callable);
    std::printf(
        "[ measured ] prism, dispersion 1: %d pixels callable by Snell's law, %.4f match, red and blue on "
        "different stripes in %d\n",
        callable, matching, split_stripes);
    EXPECT_GT(callable, 200);
    EXPECT_EQ(matching, 1.0);
    EXPECT_GT(split_stripes, callable / 2) << "the channels see different stripes";

    // Reflection ignores dispersion; a negative one is refused.
    SecondaryRay mirror = dispersed;
    mirror.kind = SecondaryRay::Kind::kReflection;
    EXPECT_EQ(lc_ref::trace(prism.glass, prism.wall, view, mirror).rgb,
              lc_ref::trace(prism.glass, prism.wall, view, refraction(1.5f, SecondaryRay::Kind::kReflection)).rgb);
    dispersed.dispersion = -0.1f;
    EXPECT_THROW(lc_ref::trace(prism.glass, prism.wall, view, dispersed), std::invalid_argument);
}

TEST(LightVisibility, PointLightBehindAnOpaqueQuadOrBesideIt) {
    // The quad at y = 1 (x, z in [-1, 1]) either way up: shadow rays must stop at back faces too.
    for (const glm::vec3 facing : {kUp, -kUp}) {
        Scene occluders;
        occluders.add_mesh(square_facing({0, 1, 0}, facing, 1.0f, glm::vec3(1.0f)));
        occluders.commit();
        const Light light{{0, 2, 0}};
        EXPECT_EQ(lc_ref::light_visibility(occluders, {0, 0, 0}, kUp, light), 0.0f) << "behind the quad";
        // The ray to the light crosses y = 1 halfway, at x = 0.95 (on the quad) and x = 1.05 (past its edge).
        EXPECT_EQ(lc_ref::light_visibility(occluders, {1.9f, 0, 0}, kUp, light), 0.0f) << "just inside the shadow";
        EXPECT_EQ(lc_ref::light_visibility(occluders, {2.1f, 0, 0}, kUp, light), 1.0f) << "just beside it";
        EXPECT_EQ(lc_ref::light_visibility(occluders, {3, 0, 0}, kUp, light), 1.0f) << "beside it";
        // Shadow rays end at the light: a quad beyond it, or the one it sits on, casts nothing.
        EXPECT_EQ(lc_ref::light_visibility(occluders, {0, 0, 0}, kUp, Light{{0, 0.9f, 0}}), 1.0f) << "light before";
        EXPECT_EQ(lc_ref::light_visibility(occluders, {0, 0, 0}, kUp, Light{{0, 1, 0}}), 1.0f) << "light on the quad";
    }
}

TEST(LightVisibility, SphereLightHalfBehindAQuadEdgeIsHalfVisible) {
    // A quad across the middle of the line from the point to the light's centre, its edge crossing that line,
    // hides half the light's disc; the quad on the other side of the edge hides the other half.
    struct Case {
        glm::vec3 point, light, edge;
    };
    const Case cases[] = {{{0, 0, 0}, {0, 2, 0}, {0, 0, 1}},
                          {{0.3f, 0, -0.2f}, {-0.5f, 2.5f, 0.4f}, {1, 0, 1}}};  // oblique, off the axes
    for (const Case& c : cases) {
        const glm::vec3 axis = glm::normalize(c.light - c.point);
        const glm::vec3 along = glm::normalize(c.edge - glm::dot(c.edge, axis) * axis);
        const glm::vec3 across = glm::cross(axis, along);
        float halves[2];
        for (int side = 0; side < 2; ++side) {
            Scene occluders;
            occluders.add_mesh(half_plane(0.5f * (c.point + c.light), along, side ? -across : across, 3.0f));
            occluders.commit();
            halves[side] = lc_ref::light_visibility(occluders, c.point, kUp, Light{c.light, 1.0f, 256});
            EXPECT_NEAR(halves[side], 0.5f, 0.05f) << "side " << side;
        }
        EXPECT_NEAR(halves[0] + halves[1], 1.0f, 1.5f / 256.0f) << "the two halves make the whole disc";
    }
}

TEST(LightVisibility, GrowsMonotonicallyOutOfThePenumbra) {
    // Light (radius 0.5) at (0, 3, 0), an opaque half-plane x < 0 at y = 1, receivers (x, 0, 0). The ray to
    // the disc point at offset s along x crosses y = 1 at x + (s - x) / 3, so it gets past iff s >= -2x: the
    // penumbra spans x in [-0.25, 0.25], and the visible fraction is the part of the disc with s >= -2x.
    Scene occluders;
    occluders.add_mesh(half_plane({0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, 4.0f));
    occluders.commit();
    const Light light{{0, 3, 0}, 0.5f, 256};
    const auto disc_fraction_beyond = [](float h) {  // of the unit disc, the part with s >= h
        h = glm::clamp(h, -1.0f, 1.0f);
        return (std::acos(h) - h * std::sqrt(1.0f - h * h)) / glm::pi<float>();
    };
    float previous = -1.0f;
    for (int i = 0; i <= 40; ++i) {
        const float x = -0.4f + 0.02f * float(i);
        const float visibility = lc_ref::light_visibility(occluders, {x, 0, 0}, kUp, light);
        EXPECT_GE(visibility, previous) << "x = " << x;
        EXPECT_NEAR(visibility, disc_fraction_beyond(-2.0f * x / light.radius), 0.03f) << "x = " << x;
        previous = visibility;
    }
    EXPECT_EQ(lc_ref::light_visibility(occluders, {-0.3f, 0, 0}, kUp, light), 0.0f) << "umbra";
    EXPECT_EQ(lc_ref::light_visibility(occluders, {0.3f, 0, 0}, kUp, light), 1.0f) << "fully lit";
}

TEST(LightVisibility, WindowLetsLightOntoTheFloorWhereGeometrySays) {
    // A wall at x = 0 (y in [0, 4.5], z in [-3, 3]) with a window y in [1, 2], |z| < 0.5, built from four quads
    // around it; a point light outside at (-1, 4, 0); the floor y = 0 inside (x in [0, 3]), which is an occluder
    // too, so a shadow ray that hit its own start would show.
    Scene occluders;
    const auto wall_piece = [&](float y0, float y1, float z0, float z1) {
        occluders.add_mesh(
            quad({0, 0.5f * (y0 + y1), 0.5f * (z0 + z1)}, {0, 0.5f * (y1 - y0), 0}, {0, 0, 0.5f * (z1 - z0)}));
    };
    wall_piece(0, 1, -3, 3);
    wall_piece(2, 4.5f, -3, 3);
    wall_piece(1, 2, -3, -0.5f);
    wall_piece(1, 2, 0.5f, 3);
    occluders.add_mesh(quad({1.5f, 0, 0}, {0, 0, 3}, {1.5f, 0, 0}));  // faces +y
    occluders.commit();
    const Light light{{-1, 4, 0}};

    int lit = 0, dark = 0;
    const float margin = 0.01f;
    for (float x = 0.05f; x < 3.0f; x += 0.05f) {
        for (float z = -2.0f; z <= 2.0f; z += 0.05f) {
            // Where the segment from the floor point to the light crosses x = 0.
            const float s = x / (1.0f + x);
            const float y_wall = 4.0f * s, z_wall = z * (1.0f - s);
            const float inside = std::min({y_wall - 1.0f, 2.0f - y_wall, 0.5f - std::abs(z_wall)});
            if (std::abs(inside) < margin) continue;  // too near the window's edge to call
            const float visibility = lc_ref::light_visibility(occluders, {x, 0, z}, kUp, light);
            EXPECT_EQ(visibility, inside > 0.0f ? 1.0f : 0.0f) << "floor point " << x << ", " << z;
            (inside > 0.0f ? lit : dark)++;
        }
    }
    EXPECT_GT(lit, 100);
    EXPECT_GT(dark, 1000);
}

TEST(TraceLight, SurfaceFacingAwayKeepsItsGeometricVisibility) {
    // A floor facing up, lit from below through a small occluder at y = -0.5: N.L is 0 everywhere, but the
    // visibility is still the occluder's shadow (|x|, |z| < 0.5 from the point light), not the floor's own.
    Scene floor, occluders;
    floor.add_mesh(square_facing({0, 0, 0}, kUp, 1.0f, glm::vec3(1.0f)));
    floor.commit();
    occluders.add_mesh(square_facing({0, 0, 0}, kUp, 1.0f, glm::vec3(1.0f)));
    occluders.add_mesh(square_facing({0, -0.5f, 0}, kUp, 0.25f, glm::vec3(1.0f)));
    occluders.commit();
    const Light light{{0, -1, 0}};
    const View view = look_at({0, 2, 1.5f}, {0, 0, 0}, 60.0f, 32);
    const LightImage image = lc_ref::trace_light(floor, occluders, view, light);

    int shadowed = 0, lit = 0;
    for (size_t i = 0; i < image.mask.size(); ++i) {
        if (!image.mask[i]) continue;
        EXPECT_EQ(image.n_dot_l[i], 0.0f) << "pixel " << i;
        const glm::vec3 p = image.position[i];
        const float outside = std::max(std::abs(p.x), std::abs(p.z)) - 0.5f;
        if (std::abs(outside) < 0.01f) continue;
        EXPECT_EQ(image.visibility[i], outside < 0.0f ? 0.0f : 1.0f) << "pixel " << i;
        (outside < 0.0f ? shadowed : lit)++;
    }
    EXPECT_GT(shadowed, 30);
    EXPECT_GT(lit, 100);
    // A sphere light the same: the occluder's umbra under it, full light out at the floor's corner.
    const Light sphere{{0, -1, 0}, 0.1f, 64};
    EXPECT_EQ(lc_ref::light_visibility(occluders, {0, 0, 0}, kUp, sphere), 0.0f);
    EXPECT_EQ(lc_ref::light_visibility(occluders, {0.9f, 0, 0.9f}, kUp, sphere), 1.0f);
}

TEST(TraceLight, MatchesLightVisibilityAtItsPixels) {
    // The floor y = 0 (|x|, |z| < 2) wound to face down, with normals tilted off the vertical: seen from above
    // it is a back face, so the shading normal N.L uses is the flipped interpolated one.
    Mesh floor_mesh = square_facing({0, 0, 0}, -kUp, 2.0f, glm::vec3(1.0f));
    floor_mesh.normals.assign(4, glm::normalize(glm::vec3(0.3f, -1, 0)));
    const glm::vec3 shading_normal = glm::normalize(glm::vec3(-0.3f, 1, 0));
    Scene floor, occluders;
    floor.add_mesh(floor_mesh);
    floor.commit();
    occluders.add_mesh(floor_mesh);
    occluders.add_mesh(square_facing({0, 1, 0}, kUp, 0.4f, glm::vec3(1.0f)));
    occluders.commit();
    const Light light{{0.5f, 3, 0}, 0.4f, 64};
    const View view = look_at({0, 3, 3}, {0, 0, 0}, 60.0f, 24);
    const LightImage image = lc_ref::trace_light(floor, occluders, view, light);
    ASSERT_EQ(image.width, 24u);
    ASSERT_EQ(image.height, 24u);
    const std::vector<float> diffuse = image.diffuse();
    ASSERT_EQ(diffuse.size(), image.mask.size());

    int umbra = 0, penumbra = 0, lit = 0;
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const size_t pixel = size_t(y) * view.width + x;
            const glm::vec3 d = pixel_direction(view, x, y);
            const glm::vec3 p = view.eye + (-view.eye.y / d.y) * d;  // on the floor's plane
            const float inside = 2.0f - std::max(std::abs(p.x), std::abs(p.z));
            if (std::abs(inside) < 0.01f) continue;
            ASSERT_EQ(image.mask[pixel], inside > 0.0f ? 1 : 0) << x << "," << y;
            if (!image.mask[pixel]) {
                EXPECT_EQ(image.visibility[pixel], 0.0f);
                EXPECT_EQ(image.n_dot_l[pixel], 0.0f);
                EXPECT_EQ(diffuse[pixel], 0.0f);
                continue;
            }
            expect_vec3_near(image.position[pixel], p, 1e-4f, "hit position");
            const float n_dot_l = std::max(glm::dot(shading_normal, glm::normalize(light.position - p)), 0.0f);
            EXPECT_NEAR(image.n_dot_l[pixel], n_dot_l, 1e-5f) << x << "," << y;
            const float visibility = lc_ref::light_visibility(occluders, image.position[pixel], kUp, light);
            EXPECT_EQ(image.visibility[pixel], visibility) << x << "," << y;
            EXPECT_EQ(diffuse[pixel], image.n_dot_l[pixel] * visibility);
            umbra += visibility == 0.0f;
            penumbra += visibility > 0.0f && visibility < 1.0f;
            lit += visibility == 1.0f;
        }
    }
    EXPECT_GT(umbra, 3);
    EXPECT_GT(penumbra, 10);
    EXPECT_GT(lit, 100);
    EXPECT_EQ(lc_ref::trace_light(floor, occluders, view, light).visibility, image.visibility)
        << "deterministic whatever the thread schedule";
    EXPECT_THROW(lc_ref::trace_light(floor, occluders, view, Light{{0, 3, 0}, -1.0f}), std::invalid_argument);
    EXPECT_THROW(lc_ref::light_visibility(occluders, {0, 0, 0}, kUp, Light{{0, 3, 0}, 0.5f, 0}), std::invalid_argument);
}

// square_facing cut into n x n quads in one mesh: the same surface in 2 n^2 triangles.
Mesh tessellated_square(glm::vec3 centre, glm::vec3 normal, float half, int n) {
    const Mesh unit = square_facing(glm::vec3(0.0f), normal, 1.0f, glm::vec3(1.0f));
    const glm::vec3 u = 0.5f * (unit.positions[1] - unit.positions[0]);
    const glm::vec3 v = 0.5f * (unit.positions[3] - unit.positions[0]);
    const float cell = half / float(n);
    Mesh mesh;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Mesh piece =
                quad(centre + cell * (float(2 * i + 1 - n) * u + float(2 * j + 1 - n) * v), cell * u, cell * v);
            const uint32_t first = uint32_t(mesh.positions.size());
            mesh.positions.insert(mesh.positions.end(), piece.positions.begin(), piece.positions.end());
            for (uint32_t index : piece.indices) mesh.indices.push_back(first + index);
        }
    }
    return mesh;
}

// trace_glossy against the GGX lobe worked out analytically: a floor seen
// straight down reflects into a lobe around the normal, and the fraction of
// it that a white disc of angular radius beta overhead takes is
// P(2 theta_h < beta) = t^2 / (alpha^2 + t^2) with t = tan(beta / 2) (GGX's
// half-vector law, the view along the normal), over the fraction that stays
// above the floor, 1 / (1 + alpha^2).
struct DiscOverFloor {
    Scene floor, disc;
    static constexpr float kHeight = 2.0f, kRadius = 0.5f;
    DiscOverFloor() {
        floor.add_mesh(square_facing({0, 0, 0}, {0, 1, 0}, 1.0f, glm::vec3(0.5f)));
        floor.commit();
        Mesh fan;  // 512 segments facing down
        fan.positions.push_back({0, kHeight, 0});
        const int n = 512;
        for (int i = 0; i < n; ++i) {
            const float a = 2.0f * 3.14159265f * float(i) / float(n);
            fan.positions.push_back({kRadius * std::cos(a), kHeight, kRadius * std::sin(a)});
        }
        for (int i = 0; i < n; ++i) {
            const uint32_t a = 1 + uint32_t(i), b = 1 + uint32_t((i + 1) % n);
            fan.indices.insert(fan.indices.end(), {0, a, b});  // counter-clockwise seen from below
        }
        fan.color = glm::vec3(1.0f);
        disc.add_mesh(fan);
        disc.commit();
    }
    // 33^2 from straight above the floor's centre (the eye is off the disc's
    // plane, so it does not block): the centre pixel looks straight down.
    static View view() {
        View v;
        v.eye = {0, 1.0f, 0};
        v.width = v.height = 33;
        v.view_projection = glm::perspective(glm::radians(20.0f), 1.0f, 0.1f, 20.0f) *
                            glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0, 0, -1));
        return v;
    }
};

TEST(TraceGlossy, CentrePixelSeesTheGgxFractionOfADiscOverhead) {
    const DiscOverFloor scene;
    const View view = DiscOverFloor::view();
    const size_t centre = 16 * 33 + 16;
    const float beta = std::atan(DiscOverFloor::kRadius / DiscOverFloor::kHeight);
    for (float roughness : {0.2f, 0.3f, 0.5f, 0.7f}) {
        lc_ref::GlossyRay ray{roughness, 4096, 1};
        const Image image = lc_ref::trace_glossy(scene.floor, scene.disc, view, ray);
        ASSERT_EQ(image.mask[centre], 1);
        const float alpha = roughness * roughness, t = std::tan(0.5f * beta);
        // Half vectors past 45 degrees reflect below the floor and are left out: divide by P(tan theta_h < 1).
        const float expected = t * t / (alpha * alpha + t * t) * (alpha * alpha + 1.0f);
        EXPECT_NEAR(image.rgb[centre].x, expected, 0.005f) << "roughness " << roughness;
    }
    // Roughness 0 is the mirror: the disc is seen whole.
    const Image mirror = lc_ref::trace_glossy(scene.floor, scene.disc, view, lc_ref::GlossyRay{0.0f, 16, 1});
    EXPECT_EQ(mirror.rgb[centre], glm::vec3(1.0f));
    EXPECT_THROW(lc_ref::trace_glossy(scene.floor, scene.disc, view, lc_ref::GlossyRay{0.3f, 0, 1}),
                 std::invalid_argument);
}

TEST(TraceGlossy, SeedsAreIndependentAndTheSameSeedRepeats) {
    const MirrorFloor scene;
    const View view = MirrorFloor::view(48);
    const lc_ref::GlossyRay a{0.4f, 64, 1}, b{0.4f, 64, 2};
    const Image first = lc_ref::trace_glossy(scene.mirror, scene.room, view, a);
    EXPECT_EQ(lc_ref::trace_glossy(scene.mirror, scene.room, view, a).rgb, first.rgb) << "deterministic";
    const Image other = lc_ref::trace_glossy(scene.mirror, scene.room, view, b);
    double differ = 0.0, count = 0.0;
    for (size_t i = 0; i < first.rgb.size(); ++i)
        if (first.mask[i]) differ += first.rgb[i] != other.rgb[i], ++count;
    EXPECT_GT(differ / count, 0.2) << "another seed shifts the samples";
}

// Through a proxy that is exactly the room, the proxy-only truth is the real one.
TEST(TraceGlossy, ThroughAnExactProxyEqualsTheRealScene) {
    const MirrorFloor scene;  // the mirror is a little inside the room's floor (y = -1 > -2)
    const View view = MirrorFloor::view(48);
    const lc_ref::BoxProxy box{glm::vec3(-kRoomHalf), glm::vec3(kRoomHalf), {0.3f, 0.2f, -0.4f}};
    const lc_ref::GlossyRay ray{0.4f, 64, 1};
    const Image real = lc_ref::trace_glossy(scene.mirror, scene.room, view, ray);
    const Image proxy = lc_ref::trace_glossy(scene.mirror, scene.room, view, ray, &box);
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < real.rgb.size(); ++i) {
        if (!real.mask[i]) continue;
        const glm::vec3 d = glm::abs(real.rgb[i] - proxy.rgb[i]);
        sum += d.x + d.y + d.z;
        ++count;
    }
    ASSERT_GT(count, 500u);
    EXPECT_LT(sum / (3.0 * count), 2e-3) << "only rays that meet a wall seam may differ";
    // A proxy that is not the room (half its height) reads the wrong places.
    const lc_ref::BoxProxy low{glm::vec3(-kRoomHalf), {kRoomHalf, 0.0f, kRoomHalf}, {0.3f, -0.5f, -0.4f}};
    const Image wrong = lc_ref::trace_glossy(scene.mirror, scene.room, view, ray, &low);
    double wrong_sum = 0.0;
    for (size_t i = 0; i < real.rgb.size(); ++i)
        if (real.mask[i]) wrong_sum += glm::dot(glm::abs(real.rgb[i] - wrong.rgb[i]), glm::vec3(1.0f));
    EXPECT_GT(wrong_sum / (3.0 * count), 0.05);
}

TEST(Performance, PrintsTimings) {
    const MirrorFloor scene;
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const Image image = lc_ref::trace(scene.mirror, scene.room, MirrorFloor::view(128), SecondaryRay{});
    const auto t1 = clock::now();
    const auto faces = lc_ref::render_cubemap(scene.room, glm::vec3(0.0f), 64, 2);
    const auto t2 = clock::now();
    const auto ms = [](clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf("trace 128x128 (mirror floor, reflection): %.2f ms\n", ms(t1 - t0));
    std::printf("render_cubemap 6 x 64x64, 2x2 samples: %.2f ms\n", ms(t2 - t1));
    EXPECT_GT(masked_count(image), 0u);
    EXPECT_EQ(faces.size(), 6u);
}

TEST(Performance, TraceLightInARoom) {
    // The room's walls in 6 x 6 quads each and a sphere on the floor: 656 triangles, receivers and occluders alike.
    Scene room;
    for (int f = 0; f < 6; ++f) room.add_mesh(tessellated_square(kRoomHalf * kAxes[f], -kAxes[f], kRoomHalf, 6));
    room.add_mesh(uv_sphere({0, -kRoomHalf + 0.6f, 0}, 0.6f, 8, 16));
    room.commit();
    const View view = look_at({0, 0.5f, 1.9f}, {0, -kRoomHalf, 0}, 70.0f, 128);
    const Light light{{0.3f, 1.5f, 0.2f}, 0.3f, 256};
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const LightImage image = lc_ref::trace_light(room, room, view, light);
    const auto t1 = clock::now();
    std::printf("trace_light 128x128, 256 samples, 656 triangles: %.2f ms\n",
                std::chrono::duration<double, std::milli>(t1 - t0).count());
    int masked = 0, penumbra = 0;
    for (size_t i = 0; i < image.mask.size(); ++i) {
        masked += image.mask[i];
        penumbra += image.visibility[i] > 0.0f && image.visibility[i] < 1.0f;
    }
    EXPECT_EQ(masked, 128 * 128) << "a closed room fills the view";
    EXPECT_GT(penumbra, 200) << "the sphere's soft shadow";
}

}  // namespace
