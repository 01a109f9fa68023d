// The sphere proxy (LC_PROXY_SPHERE) against the Embree ground truth in a
// round room: the inside of a textured sphere (support's Dome) seen from a
// capture point off its centre. The sphere probe must meet the box room's
// thresholds (RoomTest's: mean <= 1, p99 <= 16); the controls, the box that
// encloses the sphere, the cube inscribed in it (the two ends of the boxes
// one would try; both reported) and the infinite probe, must each be at
// least kControlRatio (5) times worse.
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "support/room_test.h"

namespace lc_test {
namespace {

const Dome kDome{};

const lc_ref::Scene& dome_environment() {
    static const lc_ref::Scene* scene = [] {
        auto* s = new lc_ref::Scene();
        add_dome_walls(kDome, s);
        return s;
    }();
    return *scene;
}

enum class Proxy { kSphere, kEnclosingBox, kInscribedBox, kInfinite };
constexpr int kProxies = 4;
const char* const kProxyNames[] = {"sphere", "enclosing box", "inscribed box", "infinite"};

// A wall mirror inside the dome, cut into a grid as dome_floor_mirror is, so
// a box probe's per-vertex clamp follows its box closely (the header's
// advice), for every probe alike.
lc_ref::Mesh dome_wall() { return subdivided(quad({2.2f, 0.5f, -1.2f}, {0, 0, 2.4f}, {0, 1.8f, 0}), 16); }

// RoomTest's fixture (its thresholds and drawing) with the dome's cubemap
// and four probes of it.
class SphereReflection : public RoomTest {
protected:
    static const std::vector<std::vector<uint8_t>>& dome_cubemap_faces() {
        static const auto faces = lc_ref::render_cubemap(dome_environment(), kDome.capture, kCubemapSize, 2);
        return faces;
    }

    void SetUp() override {
        RoomTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_EQ(create_module_cubemap(ctx_, dome_cubemap_faces(), kCubemapSize, &dome_cubemap_), LC_OK)
            << log_.errors();
        for (int proxy = 0; proxy < kProxies; ++proxy)
            ASSERT_EQ(lc_probe_create(ctx_, &probe_desc(Proxy(proxy)), &probes_[proxy]), LC_OK) << log_.errors();
    }

    lc_probe_desc& probe_desc(Proxy proxy) {
        static lc_probe_desc d;
        d = lc_probe_desc{};
        d.cubemap = dome_cubemap_;
        d.label = kProxyNames[int(proxy)];
        std::copy_n(glm::value_ptr(kDome.capture), 3, d.position);
        if (proxy == Proxy::kSphere) {
            d.proxy = LC_PROXY_SPHERE;
            std::copy_n(glm::value_ptr(kDome.centre), 3, d.sphere_center);
            d.sphere_radius = kDome.radius;
        } else if (proxy != Proxy::kInfinite) {
            d.proxy = LC_PROXY_BOX;
            const float half = proxy == Proxy::kEnclosingBox ? kDome.radius : kDome.radius / std::sqrt(3.0f);
            std::copy_n(glm::value_ptr(kDome.centre - glm::vec3(half)), 3, d.box_min);
            std::copy_n(glm::value_ptr(kDome.centre + glm::vec3(half)), 3, d.box_max);
        }
        return d;
    }

    // One view: the sphere meets the thresholds, every control is kControlRatio worse.
    void expect_sphere_beats_controls(const std::string& view, const lc_ref::Mesh& surface, const Camera& camera,
                                      lc_correction correction = LC_CORRECTION_PER_FRAGMENT) {
        std::vector<NamedProbe> probes;
        for (int proxy = 0; proxy < kProxies; ++proxy) probes.push_back({kProxyNames[proxy], probes_[proxy]});
        expect_candidate_beats_controls(view, dome_environment(), surface, camera, probes, correction);
    }

    lc_cubemap dome_cubemap_{0};
    lc_probe probes_[kProxies] = {};
};

TEST_P(SphereReflection, FloorMirrorInARoundRoomMatchesGroundTruth) {
    expect_sphere_beats_controls("floor/front", dome_floor_mirror(kDome), {{0.4f, 2.2f, 1.9f}, {0.0f, 0.2f, -0.8f}});
    expect_sphere_beats_controls("floor/low", dome_floor_mirror(kDome), {{-1.6f, 0.9f, -0.4f}, {1.0f, 0.2f, 0.3f}});
}

TEST_P(SphereReflection, WallMirrorInARoundRoomMatchesGroundTruth) {
    expect_sphere_beats_controls("wall/facing", dome_wall(), {{-1.2f, 1.6f, 0.3f}, {2.2f, 1.4f, -0.2f}});
}

TEST_P(SphereReflection, SphereInARoundRoomMatchesGroundTruth) {
    const glm::vec3 centre(-0.6f, 1.3f, 0.5f);
    expect_sphere_beats_controls("sphere/side", sphere(centre, 0.55f), {{1.2f, 1.8f, 1.6f}, centre, 45.0f});
}

// Per-vertex correction on the fine sphere: the sphere's clamp and lookup in
// the vertex stage, held to the same thresholds.
TEST_P(SphereReflection, PerVertexSphereInARoundRoomMatchesGroundTruth) {
    const glm::vec3 centre(-0.6f, 1.3f, 0.5f);
    expect_sphere_beats_controls("sphere/pervertex", sphere(centre, 0.55f), {{1.2f, 1.8f, 1.6f}, centre, 45.0f},
                                 LC_CORRECTION_PER_VERTEX);
}

// The sphere probe blended (LC_BLENDING_INFLUENCES, LC_BLEND_SHAPES) with an
// interior influence of its own sphere, against the enclosing box blended
// with its box: the blend's sphere lookup meets the thresholds the probe
// meets alone. Beside the blend partner (RoomTest), below the floor, so the
// draw really blends.
TEST_P(SphereReflection, BlendedSphereProbeInARoundRoomMatchesGroundTruth) {
    make_blend_partner({0.0f, -1.0f, 0.0f});
    lc_probe blended[2] = {};
    for (Proxy proxy : {Proxy::kSphere, Proxy::kEnclosingBox}) {
        lc_probe_desc& d = probe_desc(proxy);
        if (proxy == Proxy::kSphere) {
            d.influence.shape = LC_INFLUENCE_SPHERE;
            std::copy_n(d.sphere_center, 3, d.influence.sphere_center);
            d.influence.sphere_radius = d.sphere_radius;
        } else {
            d.influence.shape = LC_INFLUENCE_BOX;
            std::copy_n(d.box_min, 3, d.influence.box_min);
            std::copy_n(d.box_max, 3, d.influence.box_max);
        }
        d.influence.interior = 1;
        ASSERT_EQ(lc_probe_create(ctx_, &d, &blended[proxy == Proxy::kSphere ? 0 : 1]), LC_OK) << log_.errors();
    }
    expect_candidate_beats_controls("blended floor/front", dome_environment(), dome_floor_mirror(kDome),
                                    {{0.4f, 2.2f, 1.9f}, {0.0f, 0.2f, -0.8f}},
                                    {{"sphere", blended[0], true}, {"enclosing box", blended[1], true}});
}

LC_INSTANTIATE_GL_TEST(SphereReflection);

// The shader's sphere lookup (debug output, floats) against the C++ mirror's
// sphere_lookup_direction on every fragment of the test sphere, as
// ObbShaderMirror holds the OBB's.
class SphereShaderMirror : public SphereReflection {
protected:
    SphereShaderMirror() { color_format_ = LC_PLATFORM_COLOR_RGBA32F; }
};

TEST_P(SphereShaderMirror, ShaderDirectionEqualsCppMirror) {
    const glm::vec3 centre(-0.6f, 1.3f, 0.5f);
    lc_mesh mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, sphere(centre, 0.55f), &mesh), LC_OK) << log_.errors();
    const Camera camera{{1.2f, 1.8f, 1.6f}, centre, 45.0f};
    lc_draw_desc d{};
    d.mesh = mesh;
    d.material.reflectivity = 1.0f;
    d.material.environment = probes_[int(Proxy::kSphere)];
    const glm::mat4 vp = camera.view_projection();
    std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    expect_draw_equals_mirror(d, nullptr, &kDome);  // the box's bounds
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

LC_INSTANTIATE_GL_TEST(SphereShaderMirror);

}  // namespace
}  // namespace lc_test
