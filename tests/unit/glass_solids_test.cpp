// The glass solids (tests/support/glass_solids.h) are closed and face
// outward: what two-interface refraction needs to find a ray's way out.
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "chess_room/queen_profile.h"
#include "support/glass_solids.h"
#include "support/room_scene.h"

namespace {

using Key = std::tuple<long, long, long>;

// A position welded to a 10 µm grid, so vertices a mesh repeats (a face's own corners, a crease's
// second ring) count as one point.
Key weld(glm::vec3 p) { return Key{std::lround(p.x * 1e5f), std::lround(p.y * 1e5f), std::lround(p.z * 1e5f)}; }

struct Closure {
    size_t edges = 0;             // undirected, between welded points
    size_t bad_edges = 0;         // not met exactly once in each direction
    double volume = 0.0;          // by the divergence theorem; positive when the triangles face outward
    float min_normal_dot = 1.0f;  // the least dot(vertex normal, its triangle's unit normal)
};

Closure closure(const lc_ref::Mesh& mesh) {
    std::map<std::pair<Key, Key>, int> directed;
    Closure c;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
        const glm::vec3 p[3] = {mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]};
        for (int k = 0; k < 3; ++k) ++directed[{weld(p[k]), weld(p[(k + 1) % 3])}];
        const glm::dvec3 p0(p[0]), p1(p[1]), p2(p[2]);
        c.volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
        const glm::vec3 face = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
        for (const uint32_t k : v) c.min_normal_dot = std::min(c.min_normal_dot, glm::dot(mesh.normals[k], face));
    }
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        const int back = reverse == directed.end() ? 0 : reverse->second;
        c.bad_edges += count != 1 || back != 1;
        c.edges += edge.first < edge.second || back == 0;
    }
    return c;
}

// Rays from `inside` in many directions all leave through back faces, and from far outside toward it
// all meet a front face first: Embree, which decides front and back from the winding, agrees that the
// triangles face outward. (Smooth normals may still tilt past a grazing ray; that is interpolation.)
void expect_inside_and_outside(const lc_ref::Mesh& mesh, glm::vec3 inside, const char* what) {
    lc_ref::Scene scene;
    scene.add_mesh(mesh);
    scene.commit();
    int rays = 0;
    for (int i = 0; i < 200; ++i) {
        // A Fibonacci sphere of directions.
        const float z = 1.0f - (2.0f * float(i) + 1.0f) / 200.0f, phi = 2.39996323f * float(i);
        const glm::vec3 d(std::sqrt(1.0f - z * z) * std::cos(phi), z, std::sqrt(1.0f - z * z) * std::sin(phi));
        const lc_ref::Hit out = scene.intersect(inside, d);
        ASSERT_TRUE(out.hit) << what << ": ray " << i << " from inside escapes through a gap";
        EXPECT_FALSE(out.front_face) << what << ": ray " << i << " from inside meets a front face";
        EXPECT_GT(glm::dot(out.geometric_normal, d), 0.0f) << what;
        const lc_ref::Hit in = scene.intersect(inside + 10.0f * d, -d);
        ASSERT_TRUE(in.hit) << what;
        EXPECT_TRUE(in.front_face) << what << ": ray " << i << " from outside meets a back face";
        ++rays;
    }
    EXPECT_EQ(rays, 200);
}

TEST(GlassSolids, TurnedCubeIsClosedOutwardAndOfItsVolume) {
    const glm::mat3 turn = lc_test::rotation_y_then_x(30.0f, 20.0f);
    EXPECT_NEAR(glm::determinant(turn), 1.0f, 1e-6f);
    const glm::vec3 centre(0.3f, 1.0f, -0.5f);
    const lc_ref::Mesh cube = lc_test::glass_cube(centre, 0.4f, turn);
    EXPECT_EQ(cube.positions.size(), 24u);
    EXPECT_EQ(cube.indices.size(), 36u);
    const Closure c = closure(cube);
    const double analytic = 0.8 * 0.8 * 0.8;
    std::printf(
        "[ measured ] cube: %zu edges, %zu not shared by two triangles, volume %.7f (analytic %.7f), "
        "least normal . face %.6f\n",
        c.edges, c.bad_edges, c.volume, analytic, c.min_normal_dot);
    EXPECT_EQ(c.edges, 18u);  // 12 cube edges and 6 face diagonals
    EXPECT_EQ(c.bad_edges, 0u);
    EXPECT_NEAR(c.volume, analytic, 1e-5 * analytic);
    EXPECT_GT(c.min_normal_dot, 0.99999f) << "flat normals are the faces' own";
    // The turn is real: no face normal lies along an axis (the control for the rotation).
    for (const glm::vec3& n : cube.normals) EXPECT_LT(std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)}), 0.99f);
    expect_inside_and_outside(cube, centre, "cube");

    // The control for the checks themselves: a cube with one face turned inside out fails both.
    lc_ref::Mesh broken = cube;
    std::swap(broken.indices[1], broken.indices[2]);
    std::swap(broken.indices[4], broken.indices[5]);
    const Closure b = closure(broken);
    EXPECT_GT(b.bad_edges, 0u);
    EXPECT_LT(b.volume, analytic * 0.9);
}

// The volume of the queen's profile revolved into a regular CR_LATHE_SEGMENTS-gon: each profile segment
// sweeps a frustum whose cross-sections are regular polygons, (n / 2) sin(2 pi / n) r^2 in area.
double lathe_volume(const cr_profile& p, int n) {
    const double pi = 3.14159265358979323846, polygon = 0.5 * n * std::sin(2.0 * pi / n);
    double volume = 0.0;
    for (int i = 0; i + 1 < p.count; ++i) {
        const double r0 = p.r[i], r1 = p.r[i + 1];
        volume += polygon * (double(p.y[i + 1]) - p.y[i]) * (r0 * r0 + r0 * r1 + r1 * r1) / 3.0;
    }
    return volume;
}

TEST(GlassSolids, QueenIsClosedOutwardAndOfItsProfilesVolume) {
    const glm::vec3 base(-0.2f, 0.1f, 0.4f);
    const float scale = 0.5f;
    const lc_ref::Mesh queen = lc_test::queen(base, scale);
    cr_profile profile{};
    cr_queen_profile(&profile);
    const Closure c = closure(queen);
    const double analytic = lathe_volume(profile, CR_LATHE_SEGMENTS) * scale * scale * scale;
    std::printf(
        "[ measured ] queen: %zu vertices, %zu triangles, %zu edges, %zu not shared by two triangles, "
        "volume %.7f (profile's %.7f), least normal . face %.4f\n",
        queen.positions.size(), queen.indices.size() / 3, c.edges, c.bad_edges, c.volume, analytic, c.min_normal_dot);
    EXPECT_EQ(queen.normals.size(), queen.positions.size());
    EXPECT_EQ(c.bad_edges, 0u);
    EXPECT_GT(c.edges, 1000u);
    EXPECT_NEAR(c.volume, analytic, 1e-4 * analytic);
    EXPECT_GT(c.min_normal_dot, 0.8f) << "smooth normals stay within the creases' 40 degrees of their faces";
    float top = 0.0f;
    for (const glm::vec3& p : queen.positions) top = std::max(top, p.y);
    EXPECT_NEAR(top, base.y + 1.55f * scale, 1e-4f) << "the crown's top, 1.45 + 0.10 m";
    // Inside: on the axis in her stem, which is 0.14 m across at its narrowest.
    expect_inside_and_outside(queen, base + glm::vec3(0.0f, 0.5f * scale, 0.0f), "queen");
}

}  // namespace

namespace {

// Whether two colours differ by more than an 8-bit step in some channel: rays that start on the glass
// instead of at the eye sample the walls' textures a float's rounding apart.
bool apart(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z}) > 1.0f / 255.0f;
}

// Through each solid in the box room, the two-interface truth: at ior 1 the view past it (the control),
// at ior 1.5 bent on most pixels and rarely trapped (black: internal reflections ran out; the queen's
// narrow crown traps the most, 26 of 1426 pixels), and split further by dispersion.
TEST(GlassSolids, TwoInterfaceTruthThroughEach) {
    const lc_test::Room room;
    lc_ref::Scene walls;
    lc_test::add_room_walls(room, &walls);
    const glm::vec3 centre(0.5f, 1.0f, -0.5f);
    const struct {
        const char* name;
        lc_ref::Mesh mesh;
    } solids[] = {{"cube", lc_test::glass_cube(centre, 0.4f, lc_test::rotation_y_then_x(30.0f, 20.0f))},
                  {"queen", lc_test::queen(centre - glm::vec3(0, 0.7f, 0), 1.0f)},
                  {"sphere", lc_test::sphere(centre, 0.45f)}};
    const lc_test::Camera camera{{0.5f, 1.3f, 1.6f}, centre, 40.0f};
    const lc_ref::View view = lc_test::reference_view(camera, 64);
    for (const auto& solid : solids) {
        lc_ref::Scene glass;
        glass.add_mesh(solid.mesh);
        glass.commit();
        lc_ref::SecondaryRay ray;
        ray.kind = lc_ref::SecondaryRay::Kind::kTwoInterfaces;
        ray.ior = 1.0f;
        const lc_ref::Image straight = lc_ref::trace(glass, walls, view, ray);
        ray.ior = 1.5f;
        const lc_ref::Image bent = lc_ref::trace(glass, walls, view, ray);
        ray.dispersion = 0.6f;  // a flint glass, Abbe number about 33
        const lc_ref::Image dispersed = lc_ref::trace(glass, walls, view, ray);
        int masked = 0, past = 0, differ = 0, black = 0, split = 0;
        for (uint32_t y = 0; y < view.height; ++y) {
            for (uint32_t x = 0; x < view.width; ++x) {
                const size_t i = size_t(y) * view.width + x;
                if (!straight.mask[i]) continue;
                ++masked;
                // The same pixel's primary ray, continued past the solid's surface as if it were not there.
                const glm::vec4 far = glm::inverse(view.view_projection) *
                                      glm::vec4(2.0f * (float(x) + 0.5f) / float(view.width) - 1.0f,
                                                1.0f - 2.0f * (float(y) + 0.5f) / float(view.height), 1.0f, 1.0f);
                past += !apart(straight.rgb[i], walls.color_along(view.eye, glm::vec3(far) / far.w - view.eye));
                differ += apart(bent.rgb[i], straight.rgb[i]);
                black += bent.rgb[i] == glm::vec3(0.0f);
                split += apart(dispersed.rgb[i], bent.rgb[i]);
            }
        }
        std::printf(
            "[ measured ] %s, ior 1.5: %d pixels, %d bent, %d trapped (black); dispersion 0.6 changes %d; "
            "ior 1 shows the wall past it in %d\n",
            solid.name, masked, differ, black, split, past);
        EXPECT_GT(masked, 300) << solid.name;
        // Invisible but at a few grazing pixels, where an interpolated normal tilts past the ray and GLSL's
        // refract(I, N, 1) then mirrors it (the queen: 2 of 1426).
        EXPECT_GE(past, masked - masked / 200) << solid.name << ": at ior 1 the solid must be invisible";
        EXPECT_GT(differ, masked * 3 / 4) << solid.name;
        EXPECT_LT(black, masked / 20) << solid.name;
        EXPECT_GT(split, masked / 10) << solid.name;
    }
}

}  // namespace
