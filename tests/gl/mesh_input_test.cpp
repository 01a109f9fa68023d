// Meshes as engines hold them: 8/16/32-bit indices, interleaved vertex
// buffers with stride and offset, mirrored nodes, and zero-length normals.
// Every form draws exactly like the same triangles given as packed floats
// with uint32 indices; the mirrored node is also held to the Embree truth,
// with the unflipped draw (what the module did before) as the control.
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

// The ways a host may hand over the same triangles.
enum class Form { kPacked32, kIndex16, kIndex8, kInterleaved, kInterleavedUnaligned, kInterleavedAsPacked };

const char* form_name(Form f) {
    switch (f) {
        case Form::kPacked32: return "packed, uint32 indices";
        case Form::kIndex16: return "uint16 indices";
        case Form::kIndex8: return "uint8 indices";
        case Form::kInterleaved: return "interleaved, stride 32";
        case Form::kInterleavedUnaligned: return "interleaved, stride 37, odd offsets";
        case Form::kInterleavedAsPacked: return "interleaved, layout left zero (the control)";
    }
    return "?";
}

// `m` registered in `form`. The arrays are copied by the call, so they live only here.
lc_result create_in_form(lc_context* ctx, const lc_ref::Mesh& m, Form form, lc_mesh* out) {
    lc_mesh_desc d{};
    d.positions = &m.positions[0].x;
    d.normals = &m.normals[0].x;
    d.texcoords = &m.texcoords[0].x;
    d.vertex_count = uint32_t(m.positions.size());
    d.index_count = uint32_t(m.indices.size());
    d.label = form_name(form);
    const std::vector<uint16_t> index16(m.indices.begin(), m.indices.end());
    const std::vector<uint8_t> index8(m.indices.begin(), m.indices.end());
    // One vertex after another: position, normal, texcoord, behind `pad` bytes, `stride` bytes each.
    std::vector<unsigned char> interleaved;
    auto interleave = [&](uint32_t stride, uint32_t pad) {
        interleaved.assign(size_t(stride) * m.positions.size() + pad, 0);
        for (size_t i = 0; i < m.positions.size(); ++i) {
            unsigned char* v = &interleaved[pad + i * stride];
            std::memcpy(v, &m.positions[i].x, 12);
            std::memcpy(v + 12, &m.normals[i].x, 12);
            std::memcpy(v + 24, &m.texcoords[i].x, 8);
        }
        d.positions = d.normals = d.texcoords = reinterpret_cast<const float*>(interleaved.data());
        d.layout.position = {stride, pad};
        d.layout.normal = {stride, pad + 12};
        d.layout.texcoord = {stride, pad + 24};
    };
    switch (form) {
        case Form::kPacked32: d.indices = m.indices.data(); break;
        case Form::kIndex16:
            d.index_data = index16.data();
            d.index_type = LC_INDEX_UINT16;
            break;
        case Form::kIndex8:
            d.index_data = index8.data();
            d.index_type = LC_INDEX_UINT8;
            break;
        case Form::kInterleaved:
            interleave(32, 0);
            d.indices = m.indices.data();
            break;
        case Form::kInterleavedUnaligned:  // every float off its 4-byte alignment
            interleave(37, 1);
            d.indices = m.indices.data();
            break;
        case Form::kInterleavedAsPacked:
            interleave(32, 0);
            d.layout = lc_vertex_layout{};
            d.indices = m.indices.data();
            break;
    }
    return lc_mesh_create(ctx, &d, out);
}

size_t covered_pixels(const RgbaImage& image) {
    size_t n = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4)
        n += image.pixels[i] || image.pixels[i + 1] || image.pixels[i + 2];
    return n;
}

// `m` mirrored across x = 0, positions and normals, with each triangle's
// winding turned back: the object a glTF node with scale (-1, 1, 1) holds
// to show `m`, counter-clockwise outside in its own space.
lc_ref::Mesh mirrored_object(const lc_ref::Mesh& m) {
    lc_ref::Mesh o = m;
    for (glm::vec3& p : o.positions) p.x = -p.x;
    for (glm::vec3& n : o.normals) n.x = -n.x;
    for (size_t t = 0; t < o.indices.size(); t += 3) std::swap(o.indices[t + 1], o.indices[t + 2]);
    return o;
}

class MeshInput : public RoomTest {
protected:
    void SetUp() override {
        RoomTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        lc_light_desc light{};
        light.position[0] = -1.0f;  // beside the camera of kSide
        light.position[1] = 2.2f;
        light.position[2] = 1.9f;
        ASSERT_EQ(lc_light_create(ctx_, &light, &light_), LC_OK) << log_.errors();
        // An 8x8 checker of white and dark blue: wrong texcoords show.
        std::vector<uint8_t> texels;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                texels.insert(texels.end(), (x + y) % 2 ? std::initializer_list<uint8_t>{255, 255, 255, 255}
                                                        : std::initializer_list<uint8_t>{40, 60, 160, 255});
        lc_texture_desc t{};
        t.image = lc_image{8, 8, texels.data()};
        ASSERT_EQ(lc_texture_create(ctx_, &t, &texture_), LC_OK) << log_.errors();
    }

    // Every attribute counts: lit (normals), textured (texcoords), half
    // reflecting the box probe, culled single-sided.
    lc_material lit_textured_mirror() const {
        lc_material m{};
        m.base_color[0] = 0.9f;
        m.base_color[1] = 0.7f;
        m.base_color[2] = 0.5f;
        m.base_texture = texture_;
        m.environment = box_probe_;
        m.reflectivity = 0.5f;
        return m;
    }

    RgbaImage render(lc_mesh mesh, const glm::mat4& model, const lc_material& material, const Camera& camera,
                     bool lit = true) {
        lc_draw_desc d{};
        d.mesh = mesh;
        d.material = material;
        std::copy_n(glm::value_ptr(model), 16, d.model);
        const glm::mat4 vp = camera.view_projection();
        std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
        std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
        if (lit) d.light = light_;
        d.ambient[0] = d.ambient[1] = d.ambient[2] = 0.2f;
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        return RgbaImage{size_, size_, read_rgba8()};
    }

    // Registers `m` in `form`, draws it and destroys it.
    RgbaImage render_form(const lc_ref::Mesh& m, Form form, const lc_material& material, const Camera& camera) {
        lc_mesh mesh{0};
        EXPECT_EQ(create_in_form(ctx_, m, form, &mesh), LC_OK) << form_name(form) << ": " << log_.errors();
        const RgbaImage image = render(mesh, glm::mat4(1.0f), material, camera);
        EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
        return image;
    }

    static constexpr glm::vec3 kCentre{0.9f, 1.0f, 0.6f};
    const Camera kSide{{-1.5f, 1.5f, 1.6f}, kCentre, 45.0f};  // the "sphere/side" view of the reflection tests

    lc_light light_{0};
    lc_texture texture_{0};
};

TEST_P(MeshInput, EveryIndexWidthAndLayoutDrawsLikePackedUint32) {
    // 11 x 21 = 231 vertices: fits 8-bit indices.
    const lc_ref::Mesh ball = sphere(kCentre, 0.55f, 10, 20);
    ASSERT_LE(ball.positions.size(), 256u);
    const RgbaImage packed = render_form(ball, Form::kPacked32, lit_textured_mirror(), kSide);
    ASSERT_GT(covered_pixels(packed), size_t(size_) * size_ / 8) << "the sphere should fill a good part of the view";
    for (Form form : {Form::kIndex16, Form::kIndex8, Form::kInterleaved, Form::kInterleavedUnaligned}) {
        const RgbaImage image = render_form(ball, form, lit_textured_mirror(), kSide);
        EXPECT_EQ(differing_pixels(image, packed), 0u)
            << form_name(form) << " draws unlike the packed form; images in "
            << write_failure_images(current_test_file_name() + "." + std::to_string(int(form)), image, packed);
    }
    // Control: the comparison sees a layout read wrongly.
    const RgbaImage wrong = render_form(ball, Form::kInterleavedAsPacked, lit_textured_mirror(), kSide);
    EXPECT_GT(differing_pixels(wrong, packed), size_t(size_) * size_ / 20) << "control: interleaved read as packed";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

// A node with scale -1 on x (a mirrored part of a glTF scene), drawn
// single-sided: the mirrored object with the mirroring model matrix draws
// as the world-space mesh itself does, and as the Embree truth sees it.
TEST_P(MeshInput, MirroredNodeDrawsLikeTheTruthAndTheUnflippedDrawDoesNot) {
    const lc_ref::Mesh ball = sphere(kCentre, 0.55f);  // world space
    lc_material mirror{};
    mirror.reflectivity = 1.0f;
    mirror.environment = box_probe_;
    // Object space: mirrored, and moved so that the node's matrix is more than a mirror.
    const glm::vec3 shift(0.25f, -0.5f, 0.125f);
    lc_ref::Mesh object = mirrored_object(ball);
    for (glm::vec3& p : object.positions) p -= shift;
    const glm::mat4 node = glm::translate(glm::mat4(1.0f), shift * glm::vec3(-1, 1, 1)) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
    // What the old code drew for that node: the same world triangles, clockwise outside, front taken as
    // counter-clockwise. The mirrored object under an unmirrored matrix gives exactly that.
    lc_ref::Mesh inside_out = ball;
    for (size_t t = 0; t < inside_out.indices.size(); t += 3)
        std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);

    lc_mesh world_mesh{0}, object_mesh{0}, inside_out_mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, ball, &world_mesh), LC_OK) << log_.errors();
    ASSERT_EQ(create_module_mesh(ctx_, object, &object_mesh), LC_OK) << log_.errors();
    ASSERT_EQ(create_module_mesh(ctx_, inside_out, &inside_out_mesh), LC_OK) << log_.errors();
    const Expected expected = trace(ball, lc_ref::SecondaryRay{lc_ref::SecondaryRay::Kind::kReflection}, kSide);
    const RgbaImage world = render(world_mesh, glm::mat4(1.0f), mirror, kSide, false);
    const RgbaImage mirrored = render(object_mesh, node, mirror, kSide, false);
    const RgbaImage unflipped = render(inside_out_mesh, glm::mat4(1.0f), mirror, kSide, false);
    const ImageError e_mirrored = compare_rgb(mirrored, expected.image, expected.mask, kPixelThreshold);
    const ImageError e_unflipped = compare_rgb(unflipped, expected.image, expected.mask, kPixelThreshold);
    std::printf("[ measured ] mirrored node  %s\n[ measured ] unflipped      %s\n", describe(e_mirrored).c_str(),
                describe(e_unflipped).c_str());

    ASSERT_GT(e_mirrored.pixels, size_t(size_) * size_ / 20) << "the sphere should fill a good part of the view";
    EXPECT_TRUE(e_mirrored.mean <= kMaxMean && e_mirrored.p99 <= kMaxP99)
        << "mirrored node vs ground truth: " << describe(e_mirrored) << "; images in "
        << write_failure_images(current_test_file_name() + ".mirrored", mirrored, expected.image);
    // As the world-space mesh draws, up to rounding: each triangle's corners come in the other order, and
    // the rasterizer's interpolation rounds differently (measured: 4 pixels by 1, with or without the shift).
    auto expect_like_world = [&](const RgbaImage& node_image, const RgbaImage& world_image, const char* what) {
        const size_t differing = differing_pixels(node_image, world_image);
        const int largest = largest_difference(node_image, world_image);
        std::printf("[ measured ] %s vs the world-space mesh: %zu pixels differ, by up to %d\n", what, differing,
                    largest);
        EXPECT_LE(largest, 1) << what;
        EXPECT_LE(differing, size_t(size_) * size_ / 1000) << what;
    };
    expect_like_world(mirrored, world, "mirror");
    // Control: without the flip the near side is culled and the far side's inside shows.
    EXPECT_GE(e_unflipped.mean, kControlRatio * e_mirrored.mean) << describe(e_unflipped);
    EXPECT_TRUE(e_unflipped.mean > kMaxMean || e_unflipped.p99 > kMaxP99) << describe(e_unflipped);

    // Lit and textured too (gl_FrontFacing picks the normal's side).
    expect_like_world(render(object_mesh, node, lit_textured_mirror(), kSide),
                      render(world_mesh, glm::mat4(1.0f), lit_textured_mirror(), kSide), "lit, textured");
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    for (lc_mesh m : {world_mesh, object_mesh, inside_out_mesh}) EXPECT_EQ(lc_mesh_destroy(ctx_, m), LC_OK);
}

// Zero-length normals (an ordinary asset defect) are repaired from the
// triangles around them, with one warning naming the first: a flat floor
// with three of them draws exactly as with its true normals.
TEST_P(MeshInput, ZeroNormalsAreRepairedFromTheirTrianglesWithOneWarning) {
    const lc_ref::Mesh floor = subdivided(floor_mirror(room_), 4);  // 5 x 5 vertices, normals +y
    const Camera view{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};
    lc_light_desc above{};
    above.position[0] = 0.5f;
    above.position[1] = 2.0f;
    ASSERT_EQ(lc_light_update(ctx_, light_, &above), LC_OK) << log_.errors();
    const RgbaImage good = render_form(floor, Form::kPacked32, lit_textured_mirror(), view);
    ASSERT_GT(covered_pixels(good), size_t(size_) * size_ / 8);

    lc_ref::Mesh broken = floor;
    for (size_t v : {6u, 7u, 12u}) broken.normals[v] = glm::vec3(0.0f);
    broken.normals[18] = glm::vec3(0.0f, 1e-7f, 0.0f);  // too short to normalise safely: repaired too
    log_.clear();
    lc_mesh mesh{0};
    ASSERT_EQ(create_in_form(ctx_, broken, Form::kIndex16, &mesh), LC_OK) << log_.errors();
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    EXPECT_EQ(log_.count(LC_LOG_WARNING), 1);
    for (const auto& line : log_.lines)
        if (line.first == LC_LOG_WARNING)
            EXPECT_NE(line.second.find("4 normal(s) shorter than 1e-6, the first at vertex 6"), std::string::npos)
                << line.second;
    const RgbaImage repaired = render(mesh, glm::mat4(1.0f), lit_textured_mirror(), view);
    EXPECT_EQ(differing_pixels(repaired, good), 0u)
        << "images in " << write_failure_images(current_test_file_name(), repaired, good);

    // What was stored: +y, as the floor's own normal; and +z for a vertex only a triangle of no area uses.
    const lc::detail::Mesh* stored = ctx_->meshes.get(mesh.id);
    ASSERT_TRUE(stored);
    for (size_t v : {6u, 7u, 12u, 18u}) EXPECT_EQ(glm::make_vec3(&stored->normals[v * 3]), glm::vec3(0, 1, 0)) << v;
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
    const float degenerate[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2};  // three points on a line
    const float zero[9] = {};
    lc_mesh_desc d{};
    d.positions = degenerate;
    d.normals = zero;
    d.vertex_count = 3;
    ASSERT_EQ(lc_mesh_create(ctx_, &d, &mesh), LC_OK) << log_.errors();
    stored = ctx_->meshes.get(mesh.id);
    for (size_t v = 0; v < 3; ++v) EXPECT_EQ(glm::make_vec3(&stored->normals[v * 3]), glm::vec3(0, 0, 1)) << v;
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
    // A two-sided sheet: the triangle and its reverse cancel, so the first one's normal (-z) is taken.
    const float corner[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const float normals[9] = {0, 0, 0, 0, 0, 1, 0, 0, 1};
    const uint8_t both_sides[6] = {0, 2, 1, 0, 1, 2};
    d.positions = corner;
    d.normals = normals;
    d.index_data = both_sides;
    d.index_type = LC_INDEX_UINT8;
    d.index_count = 6;
    ASSERT_EQ(lc_mesh_create(ctx_, &d, &mesh), LC_OK) << log_.errors();
    EXPECT_EQ(glm::make_vec3(&ctx_->meshes.get(mesh.id)->normals[0]), glm::vec3(0, 0, -1));
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

LC_INSTANTIATE_GL_TEST(MeshInput);

}  // namespace
}  // namespace lc_test
