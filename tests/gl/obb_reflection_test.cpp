// The oriented-box proxy (LC_PROXY_OBB) against the Embree ground truth: the
// textured box room, its probe and every surface turned 30 degrees about the
// vertical through the capture point, so the truth is the turned room. The
// OBB probe must meet the axis-aligned room's thresholds (RoomTest's); the
// controls, the axis-aligned box that encloses the turned room and the
// infinite probe, must be at least kControlRatio (5) times worse.
#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "math/probe_space.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

constexpr double kTurnDegrees = 30.0;

const Room kRoom{};

// The turn about the vertical through the capture point, as lc_probe_desc
// holds it (x, y, z, w) and as the scene is turned with it.
const float kOrientation[4] = {0.0f, float(std::sin(0.5 * glm::radians(kTurnDegrees))), 0.0f,
                               float(std::cos(0.5 * glm::radians(kTurnDegrees)))};
glm::dmat3 turn() { return glm::mat3_cast(lc::detail::obb_orientation(kOrientation)); }
glm::vec3 turned_point(glm::vec3 p) {
    const glm::dvec3 c(kRoom.capture);
    return glm::vec3(c + turn() * (glm::dvec3(p) - c));
}
lc_ref::Mesh turned(lc_ref::Mesh mesh) {
    for (glm::vec3& p : mesh.positions) p = turned_point(p);
    for (glm::vec3& n : mesh.normals) n = glm::vec3(turn() * glm::dvec3(n));
    return mesh;
}

// The turned room's walls, textured as add_room_walls textures them.
const lc_ref::Scene& turned_environment() {
    static const lc_ref::Scene* scene = [] {
        auto* s = new lc_ref::Scene();
        const std::vector<lc_ref::Mesh> walls = room_walls(kRoom);
        for (int w = 0; w < 6; ++w) {
            lc_ref::Mesh wall = turned(walls[size_t(w)]);
            wall.texture = s->add_texture(wall_texture(w));
            wall.wrap = lc_ref::Wrap::kClampToEdge;
            s->add_mesh(wall);
        }
        s->commit();
        return s;
    }();
    return *scene;
}

enum class Proxy { kObb, kEnclosingBox, kInfinite };
const char* const kProxyNames[] = {"obb", "enclosing box", "infinite"};

// The axis-aligned room's fixture (its thresholds, its drawing), with the
// turned room's cubemap and three probes of it.
class ObbReflection : public RoomTest {
protected:
    // The turned room seen from the capture point (the cube's faces stay on
    // the world axes), at the axis-aligned room's size; made once per process.
    static const std::vector<std::vector<uint8_t>>& turned_cubemap_faces() {
        static const auto faces = lc_ref::render_cubemap(turned_environment(), kRoom.capture, kCubemapSize, 2);
        return faces;
    }

    void SetUp() override {
        RoomTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_EQ(create_module_cubemap(ctx_, turned_cubemap_faces(), kCubemapSize, &turned_cubemap_), LC_OK)
            << log_.errors();
        for (Proxy proxy : {Proxy::kObb, Proxy::kEnclosingBox, Proxy::kInfinite})
            ASSERT_EQ(lc_probe_create(ctx_, &probe_desc(proxy), &probes_[int(proxy)]), LC_OK) << log_.errors();
    }

    lc_probe_desc& probe_desc(Proxy proxy) {
        static lc_probe_desc d;
        d = lc_probe_desc{};
        d.cubemap = turned_cubemap_;
        d.label = kProxyNames[int(proxy)];
        std::copy_n(glm::value_ptr(kRoom.capture), 3, d.position);
        std::copy_n(glm::value_ptr(kRoom.box_min), 3, d.box_min);
        std::copy_n(glm::value_ptr(kRoom.box_max), 3, d.box_max);
        if (proxy == Proxy::kObb) {
            d.proxy = LC_PROXY_OBB;
            std::copy_n(kOrientation, 4, d.orientation);
        } else if (proxy == Proxy::kEnclosingBox) {
            // The axis-aligned box around the turned room's eight corners.
            d.proxy = LC_PROXY_BOX;
            glm::vec3 lo(INFINITY), hi(-INFINITY);
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 p = turned_point({corner & 1 ? kRoom.box_max.x : kRoom.box_min.x,
                                                  corner & 2 ? kRoom.box_max.y : kRoom.box_min.y,
                                                  corner & 4 ? kRoom.box_max.z : kRoom.box_min.z});
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            std::copy_n(glm::value_ptr(lo), 3, d.box_min);
            std::copy_n(glm::value_ptr(hi), 3, d.box_max);
        }
        return d;
    }

    // One view of a surface of the axis-aligned room, turned with the room:
    // the OBB meets the thresholds, both controls are kControlRatio worse.
    void expect_obb_beats_controls(const std::string& view, const lc_ref::Mesh& room_surface, Camera camera) {
        camera.eye = turned_point(camera.eye);
        camera.target = turned_point(camera.target);
        std::vector<NamedProbe> probes;
        for (Proxy proxy : {Proxy::kObb, Proxy::kEnclosingBox, Proxy::kInfinite})
            probes.push_back({kProxyNames[int(proxy)], probes_[int(proxy)]});
        expect_candidate_beats_controls(view, turned_environment(), turned(room_surface), camera, probes);
    }

    lc_cubemap turned_cubemap_{0};
    lc_probe probes_[3] = {};
};

// The axis-aligned room's floor, wall and sphere views (reflection_test.cpp), turned.
TEST_P(ObbReflection, FloorMirrorInATurnedRoomMatchesGroundTruth) {
    const lc_ref::Mesh floor = floor_mirror(kRoom);
    expect_obb_beats_controls("floor/front", floor, {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}});
    expect_obb_beats_controls("floor/corner", floor, {{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}});
}

TEST_P(ObbReflection, WallMirrorInATurnedRoomMatchesGroundTruth) {
    expect_obb_beats_controls("wall/facing", wall_mirror(kRoom), {{-1.5f, 1.3f, 0.0f}, {3.0f, 1.2f, -0.5f}});
}

TEST_P(ObbReflection, SphereInATurnedRoomMatchesGroundTruth) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    expect_obb_beats_controls("sphere/side", sphere(centre, 0.55f), {{-1.5f, 1.5f, 1.6f}, centre, 45.0f});
}

// The same probes blended (LC_BLENDING_INFLUENCES, LC_BLEND_SHAPES): each
// with an interior influence of its own proxy's box (the OBB's turned with
// it), so a blend that loses the turn anywhere (the influence's, the point's
// or the ray's) misses the thresholds the probe meets alone. Beside the
// blend partner (RoomTest), below the floor, so the draw really blends.
TEST_P(ObbReflection, BlendedObbProbeInATurnedRoomMatchesGroundTruth) {
    make_blend_partner(turned_point({0.5f, -1.0f, -0.5f}));
    lc_probe blended[2] = {};
    for (Proxy proxy : {Proxy::kObb, Proxy::kEnclosingBox}) {
        lc_probe_desc& d = probe_desc(proxy);
        d.influence.shape = proxy == Proxy::kObb ? LC_INFLUENCE_OBB : LC_INFLUENCE_BOX;
        std::copy_n(d.box_min, 3, d.influence.box_min);
        std::copy_n(d.box_max, 3, d.influence.box_max);
        std::copy_n(d.orientation, 4, d.influence.orientation);
        d.influence.interior = 1;
        ASSERT_EQ(lc_probe_create(ctx_, &d, &blended[int(proxy)]), LC_OK) << log_.errors();
    }
    const lc_ref::Mesh floor = floor_mirror(kRoom);
    for (const auto& [view, camera] :
         {std::pair<const char*, Camera>{"blended floor/front", {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}}},
          {"blended floor/corner", {{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}}}}) {
        const Camera turned_camera{turned_point(camera.eye), turned_point(camera.target)};
        expect_candidate_beats_controls(view, turned_environment(), turned(floor), turned_camera,
                                        {{"obb", blended[0], true}, {"enclosing box", blended[1], true}});
    }
}

LC_INSTANTIATE_GL_TEST(ObbReflection);

// The shader's OBB lookup (debug output, floats) against the C++ mirror's
// obb_lookup_direction on every fragment of the turned sphere, as the box's
// ReflectionMirror test holds the box's.
class ObbShaderMirror : public ObbReflection {
protected:
    ObbShaderMirror() { color_format_ = LC_PLATFORM_COLOR_RGBA32F; }
};

TEST_P(ObbShaderMirror, ShaderDirectionEqualsCppMirror) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    lc_mesh mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, turned(sphere(centre, 0.55f)), &mesh), LC_OK) << log_.errors();
    const Camera camera{turned_point({-1.5f, 1.5f, 1.6f}), turned_point(centre), 45.0f};
    lc_draw_desc d{};
    d.mesh = mesh;
    d.material.reflectivity = 1.0f;
    d.material.environment = probes_[int(Proxy::kObb)];
    const glm::mat4 vp = camera.view_projection();
    std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    const glm::dquat orientation = lc::detail::obb_orientation(kOrientation);  // as the module makes it
    expect_draw_equals_mirror(d, &orientation);                                // the box's bounds
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

LC_INSTANTIATE_GL_TEST(ObbShaderMirror);

}  // namespace
}  // namespace lc_test
