// Solid glass (issue 17): two interfaces through the object's own back
// faces and through the sphere and slab thickness models, and dispersion, against the Embree ground truth that
// refracts in and out of the real solid (internal reflections followed)
// and traces each colour channel at its own index.
#include <GLES3/gl3.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "chess_room/queen_profile.h"
#include "support/glass_solids.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

lc_ref::SecondaryRay two_interfaces(float dispersion = 0.0f) {
    lc_ref::SecondaryRay ray{lc_ref::SecondaryRay::Kind::kTwoInterfaces, 1.5f};
    ray.dispersion = dispersion;
    return ray;
}

class SolidGlass : public RoomTest {
protected:
    // One method's image of `solid` against `truth`, printed as `name`.
    ImageError measure(const char* name, const lc_ref::Mesh& solid, const lc_material& m, const Expected& truth,
                       const Camera& camera) {
        const RgbaImage image = draw(solid, m, true, camera);
        const ImageError e = compare_rgb(image, truth.image, truth.mask, kPixelThreshold);
        std::printf("[ measured ] %-44s %s\n", name, describe(e).c_str());
        if (std::getenv("LC_TEST_WRITE_IMAGES"))
            write_failure_images(current_test_file_name() + "." + name, image, truth.image);
        size_t black = 0;  // what a NaN would have become
        for (size_t i = 0; i < truth.mask.size(); ++i)
            if (truth.mask[i]) black += image.pixels[i * 4] + image.pixels[i * 4 + 1] + image.pixels[i * 4 + 2] == 0;
        EXPECT_EQ(black, 0u) << name;
        return e;
    }
};

const glm::vec3 kSphereCentre(0.9f, 1.0f, 0.6f);
constexpr float kSphereRadius = 0.55f;
const Camera kSphereCamera{{-1.5f, 1.5f, 1.6f}, kSphereCentre, 45.0f};

// The sphere model is exact for a sphere of its diameter: only the mesh's
// tessellation and the cubemap's resolution are left (the glass sphere
// measured mean 0.58, p99 11, against one interface's 39, p99 200).
TEST_P(SolidGlass, SphereModelMatchesTheTwoInterfaceTruthOfASphere) {
    const lc_ref::Mesh ball = sphere(kSphereCentre, kSphereRadius);
    const Expected truth = trace(ball, two_interfaces(), kSphereCamera);
    const ImageError sphere_model =
        measure("sphere/sphere model", ball, solid_glass(LC_SOLID_SPHERE, 2 * kSphereRadius), truth, kSphereCamera);
    measure("sphere/slab model", ball, solid_glass(LC_SOLID_SLAB, 2 * kSphereRadius), truth, kSphereCamera);
    const ImageError one = measure("sphere/one interface", ball, solid_glass(LC_SOLID_NONE, 0), truth, kSphereCamera);
    EXPECT_GT(sphere_model.pixels, 1000u);
    EXPECT_LE(sphere_model.mean, 1.5);
    EXPECT_LE(sphere_model.p99, kMaxP99);
    EXPECT_GE(one.mean, kControlRatio * sphere_model.mean) << "control: one interface";
}

const glm::vec3 kCubeCentre = kSphereCentre;
constexpr float kCubeHalf = 0.45f;

// The back-face method (LC_SOLID_BACK_FACES) on the sphere and on a cube
// turned 30 degrees about y and 20 about x (whose refracted rays often
// reflect totally at the first face they meet): the target, mean
// <= 6, and one interface at least 5x worse. Measured: the sphere mean
// 1.15 (p99 22), the cube 4.66 (p99 89: the cube's edges and the rays the
// march loses after a total internal reflection); one interface 39 and 40.
TEST_P(SolidGlass, BackFacesMatchTheTwoInterfaceTruth) {
    const struct {
        const char* name;
        lc_ref::Mesh solid;
        float chord;  // the march's length: the solid's longest chord
    } solids[] = {
        {"sphere", sphere(kSphereCentre, kSphereRadius), 2 * kSphereRadius},
        {"cube", glass_cube(kCubeCentre, kCubeHalf, rotation_y_then_x(30.0f, 20.0f)), 2 * std::sqrt(3.0f) * kCubeHalf}};
    for (const auto& s : solids) {
        const Expected truth = trace(s.solid, two_interfaces(), kSphereCamera);
        const std::string name(s.name);
        const ImageError back = measure((name + "/back faces").c_str(), s.solid,
                                        solid_glass(LC_SOLID_BACK_FACES, s.chord), truth, kSphereCamera);
        const ImageError one =
            measure((name + "/one interface").c_str(), s.solid, solid_glass(LC_SOLID_NONE, 0), truth, kSphereCamera);
        EXPECT_GT(back.pixels, 1000u) << name;
        EXPECT_LE(back.mean, 6.0) << name;
        EXPECT_GE(one.mean, kControlRatio * back.mean) << "control: " << name << " through one interface";
    }
}

// The back-face pass inside an lc_begin/lc_end pass (which saved the host's
// state once, and no framebuffer), and after a draw at another viewport size
// (the target made anew twice), draws exactly what a lone draw does: the
// draw itself always goes to the host's framebuffer and viewport.
TEST_P(SolidGlass, BackFacesDrawTheSameInAPassAndAfterAResize) {
    const lc_ref::Mesh cube = glass_cube(kCubeCentre, kCubeHalf, rotation_y_then_x(30.0f, 20.0f));
    const lc_material m = solid_glass(LC_SOLID_BACK_FACES, 2 * std::sqrt(3.0f) * kCubeHalf);
    const RgbaImage alone = draw(cube, m, true, kSphereCamera);
    ASSERT_EQ(lc_begin(ctx_), LC_OK);
    const RgbaImage in_pass = draw(cube, m, true, kSphereCamera);
    ASSERT_EQ(lc_end(ctx_), LC_OK);
    EXPECT_EQ(in_pass.pixels, alone.pixels) << "in a pass";
    const auto viewport = reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei)>(
        lc_platform_get_proc_address(platform_, "glViewport"));
    ASSERT_NE(viewport, nullptr);
    viewport(0, 0, GLsizei(size_ / 2), GLsizei(size_ / 2));
    const RgbaImage shrunk = draw(cube, m, true, kSphereCamera);
    viewport(0, 0, GLsizei(size_), GLsizei(size_));
    const RgbaImage again = draw(cube, m, true, kSphereCamera);
    EXPECT_EQ(again.pixels, alone.pixels) << "after a draw at half the viewport";
    EXPECT_NE(shrunk.pixels, alone.pixels) << "control: the half-viewport draw is another picture";
}

// The thickness models on solids they do not fit, and every method on the
// queen (concave, so rays leave and enter again, which the back-face layer
// does not see): figures stated, held
// only to finite and bounded.
TEST_P(SolidGlass, ThicknessModelsOnATurnedCube) {
    const lc_ref::Mesh cube = glass_cube(kCubeCentre, kCubeHalf, rotation_y_then_x(30.0f, 20.0f));
    const Expected truth = trace(cube, two_interfaces(), kSphereCamera);
    for (const auto& [name, solid, thickness] :
         {std::tuple{"cube/sphere model", LC_SOLID_SPHERE, 0.9f}, std::tuple{"cube/slab model", LC_SOLID_SLAB, 0.9f},
          std::tuple{"cube/one interface", LC_SOLID_NONE, 0.0f}})
        EXPECT_LE(measure(name, cube, solid_glass(solid, thickness), truth, kSphereCamera).mean, 100.0) << name;
}

TEST_P(SolidGlass, EveryMethodOnTheQueen) {
    const lc_ref::Mesh piece = queen({0.9f, 0.0f, 0.6f}, 1.0f);
    const Camera camera{{-1.2f, 1.4f, 2.2f}, {0.9f, 0.8f, 0.6f}, 50.0f};
    const Expected truth = trace(piece, two_interfaces(), camera);
    for (const auto& [name, solid, thickness] :
         {std::tuple{"queen/back faces", LC_SOLID_BACK_FACES, cr_queen_longest_chord()},
          std::tuple{"queen/sphere model", LC_SOLID_SPHERE, cr_queen_body_diameter()},
          std::tuple{"queen/slab model", LC_SOLID_SLAB, cr_queen_body_diameter()},
          std::tuple{"queen/one interface", LC_SOLID_NONE, 0.0f}})
        EXPECT_LE(measure(name, piece, solid_glass(solid, thickness), truth, camera).mean, 100.0) << name;
}

// Against the truth traced at three indices, for one interface and for
// two: the render with dispersion within the usual thresholds, the same
// render without it (the control) clearly worse. Dispersion 1 is an Abbe
// number of 20 (dense flint); 3 is exaggerated, as artists may.
TEST_P(SolidGlass, DispersionMatchesTheThreeIndexTruth) {
    const lc_ref::Mesh ball = sphere(kSphereCentre, kSphereRadius);
    for (float dispersion : {1.0f, 3.0f}) {
        lc_ref::SecondaryRay one_interface{lc_ref::SecondaryRay::Kind::kRefraction, 1.5f};
        one_interface.dispersion = dispersion;
        const struct {
            const char* name;
            lc_solid solid;
            float thickness;
            lc_ref::SecondaryRay ray;
            double max_mean, max_p99, control_ratio;  // the method's own error, without dispersion, sets them
        } cases[] = {
            {"one interface", LC_SOLID_NONE, 0.0f, one_interface, 1.5, kMaxP99, kControlRatio},
            {"sphere model", LC_SOLID_SPHERE, 2 * kSphereRadius, two_interfaces(dispersion), 1.5, kMaxP99,
             kControlRatio},
            // Its own error is mean 1.15, p99 22 (BackFacesMatchTheTwoInterfaceTruth); measured 1.16-1.19, p99
            // 23-24 with dispersion, 4.7 and 11.7 without.
            {"back faces", LC_SOLID_BACK_FACES, 2 * kSphereRadius, two_interfaces(dispersion), 2.0, 32.0, 3.0}};
        for (const auto& c : cases) {
            const Expected truth = trace(ball, c.ray, kSphereCamera);
            const std::string name = std::string(c.name) + " dispersion " + std::to_string(int(dispersion));
            const ImageError with = measure((name + ": with").c_str(), ball,
                                            solid_glass(c.solid, c.thickness, dispersion), truth, kSphereCamera);
            const ImageError without =
                measure((name + ": without").c_str(), ball, solid_glass(c.solid, c.thickness), truth, kSphereCamera);
            EXPECT_LE(with.mean, c.max_mean) << name;
            EXPECT_LE(with.p99, c.max_p99) << name;
            EXPECT_GE(without.mean, c.control_ratio * with.mean) << "control: " << name << " without dispersion";
        }
    }
}

LC_INSTANTIATE_GL_TEST(SolidGlass);

}  // namespace
}  // namespace lc_test
