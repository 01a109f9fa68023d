// Bad calls: each returns its documented result, logs exactly one line that
// says what was wrong, and leaves everything registered before untouched.
#include <cmath>
#include <limits>

#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

class ApiErrors : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_, 16), LC_OK) << log_.errors();
        before_ = render();
        log_.clear();
    }

    std::vector<uint8_t> render() {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &scene_.draw), LC_OK) << log_.errors();
        return read_rgba8();
    }

    void TearDown() override {
        if (ctx_ && !HasFailure()) EXPECT_EQ(render(), before_) << "the scene registered before the errors changed";
        GlTest::TearDown();
    }

    MirrorSphere scene_;
    std::vector<uint8_t> before_;
};

const float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST_P(ApiErrors, MeshDescriptionsAreValidated) {
    float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    float normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    uint32_t indices[3] = {0, 1, 3};
    lc_mesh mesh{12345};
    expect_rejected(lc_mesh_create(ctx_, nullptr, &mesh), LC_ERROR_INVALID_ARGUMENT, "desc is NULL");
    EXPECT_EQ(mesh.id, 0u) << "out is cleared on failure";

    lc_mesh_desc d{};
    d.normals = normals;
    d.vertex_count = 3;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "positions is NULL");
    d.positions = positions;
    d.vertex_count = 0;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "vertex_count is 0");
    d.vertex_count = 3;
    positions[4] = kNaN;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "position is NaN");
    positions[4] = 0;
    d.indices = indices;
    d.index_count = 3;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "index 3 at position 2 is out of range");
    indices[2] = 2;
    d.index_count = 2;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "multiple of 3");
    d.index_count = 3;
    d.label = "triangle";
    EXPECT_EQ(lc_mesh_create(ctx_, &d, &mesh), LC_OK) << "the corrected desc is accepted: " << log_.errors();
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

TEST_P(ApiErrors, MeshIndexTypesAndLayoutsAreValidated) {
    // One interleaved triangle: position, normal (24 bytes a vertex).
    float vertices[18] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
    lc_mesh_desc d{};
    d.positions = vertices;
    d.normals = vertices;
    d.vertex_count = 3;
    d.layout.position = {24, 0};
    d.layout.normal = {24, 12};
    lc_mesh mesh{12345};

    d.layout.position.stride = 8;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "layout.position.stride 8 is smaller than the value (12 bytes)");
    EXPECT_EQ(mesh.id, 0u) << "out is cleared on failure";
    d.layout.position.stride = LC_MAX_VERTEX_STRIDE + 4;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "layout.position.stride 2052 is over LC_MAX_VERTEX_STRIDE");
    d.layout.position.stride = 24;
    d.layout.normal.offset = 16;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "layout.normal.offset 16 puts the 12-byte value outside its 24-byte stride");
    d.layout.normal.offset = 12;
    float texcoords[6] = {0, 0, 1, 0, 0, 1};
    d.texcoords = texcoords;
    d.layout.texcoord.offset = 4;  // packed (stride 0): no room for an offset
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "layout.texcoord.offset 4 puts the 8-byte value outside its 8-byte stride");
    d.layout.texcoord.offset = 0;
    vertices[17] = kNaN;  // the last normal's z: only read where the layout puts it
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "a normal is NaN");
    vertices[17] = 1;

    const uint8_t index8[3] = {0, 1, 3};
    const uint16_t index16[3] = {0, 1, 3};
    const uint32_t index32[3] = {0, 1, 3};
    d.index_count = 3;
    d.index_data = index8;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "index_type 0 is not LC_INDEX_UINT8, _UINT16 or _UINT32");
    d.index_type = lc_index_type(42);
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "index_type 42 is not");
    const std::pair<lc_index_type, const void*> widths[] = {
        {LC_INDEX_UINT8, index8}, {LC_INDEX_UINT16, index16}, {LC_INDEX_UINT32, index32}};
    for (const auto& [type, data] : widths) {
        d.index_type = type;
        d.index_data = data;
        expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                        "index 3 at position 2 is out of range (vertex_count 3)");
    }
    d.indices = index32;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT, "both indices and index_data are set");
    d.indices = nullptr;
    d.index_data = nullptr;
    expect_rejected(lc_mesh_create(ctx_, &d, &mesh), LC_ERROR_INVALID_ARGUMENT,
                    "index_type is set but index_data is NULL");

    const uint16_t good[3] = {0, 1, 2};
    d.index_data = good;
    d.index_type = LC_INDEX_UINT16;
    d.label = "interleaved";
    EXPECT_EQ(lc_mesh_create(ctx_, &d, &mesh), LC_OK) << "the corrected desc is accepted: " << log_.errors();
    EXPECT_TRUE(log_.lines.empty()) << "no warning either: every normal is fine";
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

TEST_P(ApiErrors, MalformedCubemapFacesAreRejectedNamingTheFace) {
    std::vector<uint8_t> texels(8 * 8 * 4, 255);
    lc_cubemap_desc d{};
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{8, 8, texels.data()};
    d.label = "room";
    lc_cubemap cube{777};

    d.faces[3].pixels = nullptr;
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT,
                    "lc_cubemap_create(room): face 3 (-Y) has no pixels");
    EXPECT_EQ(cube.id, 0u);
    d.faces[3].pixels = texels.data();
    d.faces[2].height = 4;
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT, "face 2 (+Y) is 8x4, not square");
    d.faces[2] = lc_image{4, 4, texels.data()};
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT,
                    "face 2 (+Y) is 4x4 but face 0 (+X) is 8x8");
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{0, 0, texels.data()};
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT, "face 0 (+X) is 0x0");
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{8, 8, texels.data()};
    d.format = lc_pixel_format(42);
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT, "unknown format 42");
    // RGBA16F: 0xFFFF is a NaN half; 8x8 RGBA8 bytes are half the 16F size, so use a bigger buffer.
    std::vector<uint16_t> halves(8 * 8 * 4, 0x3C00);  // 1.0
    halves[17] = 0x7E00;
    d.format = LC_FORMAT_RGBA16F;
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{8, 8, halves.data()};
    expect_rejected(lc_cubemap_create(ctx_, &d, &cube), LC_ERROR_INVALID_ARGUMENT, "face 0 (+X) holds a NaN");
    halves[17] = 0x3C00;
    EXPECT_EQ(lc_cubemap_create(ctx_, &d, &cube), LC_OK) << log_.errors();
    EXPECT_EQ(lc_cubemap_destroy(ctx_, cube), LC_OK);
}

TEST_P(ApiErrors, StaleAndForeignHandlesAreDetected) {
    float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    lc_mesh_desc d{};
    d.positions = d.normals = positions;
    d.vertex_count = 3;
    lc_mesh doomed;
    ASSERT_EQ(lc_mesh_create(ctx_, &d, &doomed), LC_OK);
    ASSERT_EQ(lc_mesh_destroy(ctx_, doomed), LC_OK);
    expect_rejected(lc_mesh_destroy(ctx_, doomed), LC_ERROR_INVALID_HANDLE, "is not a live mesh");

    lc_draw_desc draw = scene_.draw;
    draw.mesh = doomed;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_HANDLE, "lc_draw (mesh)");
    draw.mesh = lc_mesh{0};
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "give exactly one of mesh and host_geometry");

    // A second context on the same GL context: its handles mean nothing here.
    LogCapture other_log;
    lc_context_desc other_desc{};
    other_desc.get_proc_address = lc_platform_get_proc_address;
    other_desc.loader_user = platform_;
    other_desc.log = LogCapture::callback;
    other_desc.log_user = &other_log;
    lc_context* other = nullptr;
    ASSERT_EQ(lc_context_create(&other_desc, &other), LC_OK);
    MirrorSphere foreign;
    ASSERT_EQ(create_mirror_sphere(other, &foreign, 8), LC_OK);
    draw = scene_.draw;
    draw.mesh = foreign.mesh;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_HANDLE, "is not a live mesh of this context");
    draw = scene_.draw;
    draw.material.environment = foreign.probe;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_HANDLE, "material.environment");
    expect_rejected(lc_cubemap_destroy(ctx_, foreign.cubemap), LC_ERROR_INVALID_HANDLE, "is not a live cubemap");
    lc_context_destroy(other);
    lc_platform_make_current(platform_);
}

TEST_P(ApiErrors, DrawDescriptionsAreValidated) {
    expect_rejected(lc_draw(ctx_, nullptr), LC_ERROR_INVALID_ARGUMENT, "desc is NULL");
    lc_draw_desc d = scene_.draw;
    d.model[5] = kNaN;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "model matrix holds NaN");
    d = scene_.draw;
    std::fill_n(d.view_projection, 16, 0.0f);
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "view_projection is all zero");
    d = scene_.draw;
    d.material.reflectivity = 2.0f;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "reflectivity is outside [0, 1]");
    d.material.reflectivity = kNaN;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "reflectivity is outside [0, 1]");
    d = scene_.draw;
    d.camera_position[1] = std::numeric_limits<float>::infinity();
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "camera_position holds NaN or inf");
}

TEST_P(ApiErrors, ProbeDescriptionsAreValidated) {
    lc_probe_desc d{};
    d.cubemap = scene_.cubemap;
    d.proxy = LC_PROXY_BOX;
    d.label = "room";
    const float lo[3] = {-1, 0, -2}, hi[3] = {1, 2, 2};
    auto reset = [&] {
        d.proxy = LC_PROXY_BOX;
        for (float& q : d.orientation) q = 0.0f;
        d.sphere_radius = 0.0f;
        for (int i = 0; i < 3; ++i) {
            d.sphere_center[i] = 0.0f;
            d.box_min[i] = lo[i];
            d.box_max[i] = hi[i];
            d.position[i] = 0.5f * (lo[i] + hi[i]);
        }
    };
    lc_probe probe{99};
    reset();
    d.box_min[1] = 2.0f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT,
                    "lc_probe_create(room): box_min.y 2 is not below box_max.y 2");
    EXPECT_EQ(probe.id, 0u);
    reset();
    d.box_max[2] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "box holds NaN or inf");
    reset();
    d.position[0] = 1.5f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "outside the box");
    reset();
    d.box_max[0] = -1.0f + 1e-7f;
    d.position[0] = -1.0f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "longer than it is thin");
    reset();
    d.proxy = lc_proxy(7);
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "unknown proxy type");
    // The oriented box: the box's checks, and a finite orientation (any proxy).
    reset();
    d.proxy = LC_PROXY_OBB;
    d.position[0] = 1.5f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "outside the box");
    reset();
    d.orientation[3] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "orientation holds NaN or inf");
    // The sphere: finite fields (any proxy), a radius above zero, the capture point inside.
    reset();
    d.sphere_center[2] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "sphere holds NaN or inf");
    reset();
    d.proxy = LC_PROXY_SPHERE;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT,
                    "lc_probe_create(room): sphere_radius 0 is not above zero");
    reset();
    d.proxy = LC_PROXY_SPHERE;
    d.sphere_radius = 0.5f;  // the capture point (0, 1, 0) is 1 from the centre
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "outside the sphere");
    reset();
    d.cubemap = lc_cubemap{0};
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_HANDLE, "is not a live cubemap");

    // A capture point on a face is allowed; an update that fails keeps the old probe.
    reset();
    d.cubemap = scene_.cubemap;
    d.position[0] = hi[0];
    ASSERT_EQ(lc_probe_create(ctx_, &d, &probe), LC_OK) << log_.errors();
    d.box_min[0] = 5.0f;
    expect_rejected(lc_probe_update(ctx_, probe, &d), LC_ERROR_INVALID_ARGUMENT, "lc_probe_update(room)");
    lc_draw_desc draw = scene_.draw;
    draw.material.environment = probe;
    EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << "the probe still holds its valid box: " << log_.errors();
    EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
    expect_rejected(lc_probe_destroy(ctx_, probe), LC_ERROR_INVALID_HANDLE, "is not a live probe");
}

TEST_P(ApiErrors, InfluencesAndBlendingDrawsAreValidated) {
    lc_probe_desc d{};
    d.cubemap = scene_.cubemap;
    d.proxy = LC_PROXY_BOX;
    d.label = "hall";
    auto reset = [&] {
        d.proxy = LC_PROXY_BOX;
        d.influence = lc_influence{};
        d.influence.shape = LC_INFLUENCE_BOX;
        for (int i = 0; i < 3; ++i) {
            d.box_min[i] = d.influence.box_min[i] = -2.0f;
            d.box_max[i] = d.influence.box_max[i] = 2.0f;
            d.position[i] = 0.0f;
        }
    };
    lc_probe probe{99};
    reset();
    d.influence.shape = lc_influence_shape(9);
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT,
                    "lc_probe_create(hall): influence.shape is unknown");
    EXPECT_EQ(probe.id, 0u);
    reset();
    d.influence.sphere_center[1] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "influence holds NaN or inf");
    reset();
    d.influence.blend_distance[3] = -1.0f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "blend_distance is negative");
    reset();
    d.influence.blend_distance[0] = d.influence.blend_distance[1] = 2.5f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "add up to more than the box");
    reset();
    d.influence.box_max[2] = -2.0f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "influence.box_min is not below");
    reset();
    d.influence.shape = LC_INFLUENCE_SPHERE;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "sphere_radius is not above 0");
    reset();
    d.influence.shape = LC_INFLUENCE_OBB;
    d.influence.orientation[3] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "influence holds NaN or inf");
    reset();
    d.influence.shape = LC_INFLUENCE_OBB;
    d.influence.blend_distance[4] = d.influence.blend_distance[5] = 2.5f;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, "add up to more than the box");
    reset();
    d.proxy = LC_PROXY_INFINITE;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT,
                    "an LC_PROXY_INFINITE probe cannot have an influence");
    // Every local proxy may blend, with an influence of any shape.
    for (lc_proxy proxy : {LC_PROXY_OBB, LC_PROXY_SPHERE}) {
        reset();
        d.proxy = proxy;
        d.sphere_radius = 2.0f;
        d.influence.shape = LC_INFLUENCE_OBB;
        d.influence.orientation[1] = 1.0f;  // half a turn about y: any non-zero length
        lc_probe shaped{0};
        ASSERT_EQ(lc_probe_create(ctx_, &d, &shaped), LC_OK) << log_.errors();
        EXPECT_EQ(lc_probe_destroy(ctx_, shaped), LC_OK);
    }
    d.sphere_radius = 0.0f;

    // Two good ones; a failed update keeps the influence, so blending still finds the probe.
    reset();
    lc_probe hall{0}, plain{0};
    ASSERT_EQ(lc_probe_create(ctx_, &d, &hall), LC_OK) << log_.errors();
    d.influence.blend_distance[0] = -1.0f;
    expect_rejected(lc_probe_update(ctx_, hall, &d), LC_ERROR_INVALID_ARGUMENT, "lc_probe_update(hall)");
    reset();
    d.influence.shape = LC_INFLUENCE_NONE;
    ASSERT_EQ(lc_probe_create(ctx_, &d, &plain), LC_OK) << log_.errors();

    lc_draw_desc draw = scene_.draw;  // its environment: an infinite probe, a valid fallback
    draw.material.blending = LC_BLENDING_INFLUENCES;
    draw.blend_probes[0] = hall;
    EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
    draw.blend_probes[1] = hall;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "blend_probes names a probe twice");
    draw.blend_probes[1] = plain;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "a probe of blend_probes has no influence");
    draw.blend_probes[1] = lc_probe{12345};
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_HANDLE, "lc_draw (blend_probes)");
    draw.blend_probes[1] = lc_probe{0};
    draw.material.environment = hall;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "is not an LC_PROXY_INFINITE probe");
    draw = scene_.draw;
    draw.material.blending = lc_blending(5);
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "material.blending is unknown");
    EXPECT_EQ(lc_probe_destroy(ctx_, hall), LC_OK);
    EXPECT_EQ(lc_probe_destroy(ctx_, plain), LC_OK);
}

// The header says "every value finite" whatever the proxy: an infinite
// probe does not use its box, but a NaN there is still a host's mistake.
TEST_P(ApiErrors, InfiniteProbeBoxMustBeFiniteToo) {
    lc_probe_desc d{};
    d.cubemap = scene_.cubemap;
    d.proxy = LC_PROXY_INFINITE;
    d.label = "sky";
    const std::string why = "box holds NaN or inf";
    lc_probe probe{99};
    d.box_min[0] = kNaN;
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, {"lc_probe_create(sky)", why});
    EXPECT_EQ(probe.id, 0u);
    d.box_min[0] = 0.0f;
    d.box_max[2] = std::numeric_limits<float>::infinity();
    expect_rejected(lc_probe_create(ctx_, &d, &probe), LC_ERROR_INVALID_ARGUMENT, {"lc_probe_create(sky)", why});
    d.box_max[2] = 0.0f;
    ASSERT_EQ(lc_probe_create(ctx_, &d, &probe), LC_OK) << "a zero box is fine without a box proxy: " << log_.errors();
    d.box_min[1] = -kNaN;
    expect_rejected(lc_probe_update(ctx_, probe, &d), LC_ERROR_INVALID_ARGUMENT, {"lc_probe_update(sky)", why});
    EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
}

// Cubemap shadows are the axis-aligned box's alone (the header's
// LC_PROXY_OBB and LC_PROXY_SPHERE): a light names neither as its shadow
// probe, and a box shadow probe changed into a sphere fails the draw, once,
// while the light and the probe stay registered.
TEST_P(ApiErrors, OnlyABoxProbeCastsCubemapShadows) {
    lc_probe_desc pd{};
    pd.cubemap = scene_.cubemap;
    pd.proxy = LC_PROXY_SPHERE;
    pd.label = "dome";
    pd.sphere_radius = 2.0f;
    lc_probe dome{}, hall{}, room{};
    ASSERT_EQ(lc_probe_create(ctx_, &pd, &dome), LC_OK) << log_.errors();
    pd.proxy = LC_PROXY_OBB;
    pd.label = "hall";
    for (int i = 0; i < 3; ++i) {
        pd.box_min[i] = -1.0f;
        pd.box_max[i] = 1.0f;
    }
    ASSERT_EQ(lc_probe_create(ctx_, &pd, &hall), LC_OK) << log_.errors();
    pd.proxy = LC_PROXY_BOX;
    pd.label = "room";
    ASSERT_EQ(lc_probe_create(ctx_, &pd, &room), LC_OK) << log_.errors();

    lc_light_desc d{};
    d.label = "sun";
    d.position[1] = 5.0f;
    lc_light light{3};
    for (lc_probe probe : {dome, hall}) {
        d.shadow_probe = probe;
        expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT,
                        {"lc_light_create(sun)", "shadow_probe is not an LC_PROXY_BOX probe"});
        EXPECT_EQ(light.id, 0u);
    }
    d.shadow_probe = room;
    ASSERT_EQ(lc_light_create(ctx_, &d, &light), LC_OK) << log_.errors();
    d.shadow_probe = dome;
    expect_rejected(lc_light_update(ctx_, light, &d), LC_ERROR_INVALID_ARGUMENT, "lc_light_update(sun)");

    // The box probe turned into a sphere after the light took it.
    pd.proxy = LC_PROXY_SPHERE;
    pd.label = "room";
    ASSERT_EQ(lc_probe_update(ctx_, room, &pd), LC_OK) << log_.errors();
    lc_draw_desc draw = scene_.draw;
    draw.light = light;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "no longer an LC_PROXY_BOX probe");
    draw.shadows = LC_SHADOWS_NO_CUBEMAP;
    EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << "the light itself is still there: " << log_.errors();
    EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
    for (lc_probe probe : {dome, hall, room}) EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
}

TEST_P(ApiErrors, LightFlagsOutsideTheEnumAreRejected) {
    lc_light_desc d{};
    d.label = "sun";
    d.flags = LC_LIGHT_EXPLICIT_COLOR | (1u << 9);
    lc_light light{3};
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, {"lc_light_create(sun)", "flags"});
    EXPECT_EQ(light.id, 0u);
    d.flags = LC_LIGHT_EXPLICIT_COLOR | LC_LIGHT_EXPLICIT_INTENSITY | LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS |
              LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS;
    ASSERT_EQ(lc_light_create(ctx_, &d, &light), LC_OK) << "every flag together is fine: " << log_.errors();
    d.flags = 1u << 31;
    expect_rejected(lc_light_update(ctx_, light, &d), LC_ERROR_INVALID_ARGUMENT, {"lc_light_update(sun)", "flags"});
    EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
}

TEST_P(ApiErrors, MaterialValuesOutOfRangeAreRejected) {
    lc_draw_desc d = scene_.draw;
    d.material.ior = 0.1f;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.ior is neither 0 nor in [0.25, 4]");
    d.material.ior = 1.33f;
    d.material.fresnel = lc_fresnel(9);
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.fresnel is unknown");
    d = scene_.draw;
    d.material.base_color[2] = 1.5f;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.base_color is outside [0, 1]");
    d = scene_.draw;
    d.material.roughness = -0.5f;
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.roughness is outside [0, 1]");
    d = scene_.draw;
    d.material.correction = lc_correction(7);
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.correction is unknown");
    d = scene_.draw;
    d.material.glossy = lc_glossy(5);
    expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, "material.glossy is unknown");
}

// Solid glass and dispersion: each misuse is one line, and the draw that
// fixes it goes through.
TEST_P(ApiErrors, SolidGlassMisuseIsRejected) {
    lc_draw_desc glass = scene_.draw;
    glass.material.ior = 1.5f;
    glass.material.solid = LC_SOLID_SPHERE;
    glass.material.thickness = 0.5f;
    glass.material.dispersion = 0.4f;
    glass.light.id = 0;
    ASSERT_EQ(lc_draw(ctx_, &glass), LC_OK) << log_.errors();
    const struct {
        void (*spoil)(lc_draw_desc*);
        const char* why;
    } cases[] = {
        {[](lc_draw_desc* d) { d->material.solid = lc_solid(9); }, "material.solid is unknown"},
        {[](lc_draw_desc* d) { d->material.thickness = 0.0f; }, "material.thickness is not positive"},
        {[](lc_draw_desc* d) { d->material.thickness = NAN; }, "material.thickness is not positive"},
        {[](lc_draw_desc* d) { d->material.solid = LC_SOLID_NONE; }, "material.thickness is set"},
        {[](lc_draw_desc* d) { d->material.dispersion = -1.0f; }, "material.dispersion is outside [0, 10]"},
        {[](lc_draw_desc* d) { d->material.ior = 0.0f; }, "without an ior"},
        {[](lc_draw_desc* d) { d->material.correction = LC_CORRECTION_PER_VERTEX; }, "LC_CORRECTION_PER_VERTEX"},
        {[](lc_draw_desc* d) { d->material.blending = LC_BLENDING_INFLUENCES; }, "LC_BLENDING_INFLUENCES"},
    };
    for (const auto& c : cases) {
        lc_draw_desc d = glass;
        c.spoil(&d);
        expect_rejected(lc_draw(ctx_, &d), LC_ERROR_INVALID_ARGUMENT, c.why);
    }
    lc_light_desc light_desc{};
    light_desc.label = "lamp";
    lc_draw_desc lit = glass;
    ASSERT_EQ(lc_light_create(ctx_, &light_desc, &lit.light), LC_OK) << log_.errors();
    expect_rejected(lc_draw(ctx_, &lit), LC_ERROR_INVALID_ARGUMENT, "no diffuse term: no light");
    EXPECT_EQ(lc_light_destroy(ctx_, lit.light), LC_OK);
    EXPECT_EQ(lc_draw(ctx_, &glass), LC_OK) << "nothing lost: " << log_.errors();
}

// Destroying the zero handle is a no-op, like free(NULL): OK, no log line.
TEST_P(ApiErrors, DestroyingTheZeroHandleDoesNothing) {
    log_.clear();
    EXPECT_EQ(lc_mesh_destroy(ctx_, lc_mesh{0}), LC_OK);
    EXPECT_EQ(lc_cubemap_destroy(ctx_, lc_cubemap{0}), LC_OK);
    EXPECT_EQ(lc_texture_destroy(ctx_, lc_texture{0}), LC_OK);
    EXPECT_EQ(lc_probe_destroy(ctx_, lc_probe{0}), LC_OK);
    EXPECT_EQ(lc_light_destroy(ctx_, lc_light{0}), LC_OK);
    EXPECT_TRUE(log_.lines.empty());
    // A stale non-zero handle is still an error (see StaleAndForeignHandlesAreDetected).
    expect_rejected(lc_mesh_destroy(ctx_, lc_mesh{0x00010001u}), LC_ERROR_INVALID_HANDLE, "is not a live mesh");
}

LC_INSTANTIATE_GL_TEST(ApiErrors);

}  // namespace
}  // namespace lc_test
