// The proxy-shape table without a GL context: one row per lc_proxy value,
// each naming a GLSL lookup function that lc_proxy.glsl defines and selects
// under the row's variant bit, and validating its own fields.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "render/proxy_shapes.h"

namespace lc::detail {
namespace {

TEST(ProxyShapes, OneRowPerProxyValueInOrder) {
    for (int i = 0; i < LC_PROXY_COUNT; ++i) {
        EXPECT_EQ(int(kProxyShapes[i].proxy), i);
        EXPECT_EQ(&proxy_shape(lc_proxy(i)), &kProxyShapes[i]);
    }
    EXPECT_EQ(proxy_shape(LC_PROXY_INFINITE).variant_bit, 0u) << "no correction, no correction code";
    EXPECT_FALSE(proxy_shape(LC_PROXY_INFINITE).casts_cubemap_shadows);
    EXPECT_EQ(proxy_shape(LC_PROXY_BOX).variant_bit, VariantKey(kVariantLocalBox));
    EXPECT_TRUE(proxy_shape(LC_PROXY_BOX).casts_cubemap_shadows) << "the shadow lookup is the box's";
    EXPECT_EQ(proxy_shape(LC_PROXY_OBB).variant_bit, VariantKey(kVariantLocalObb));
    EXPECT_FALSE(proxy_shape(LC_PROXY_OBB).casts_cubemap_shadows) << "the shadow lookup is axis-aligned";
    EXPECT_EQ(proxy_shape(LC_PROXY_SPHERE).variant_bit, VariantKey(kVariantLocalSphere));
    EXPECT_FALSE(proxy_shape(LC_PROXY_SPHERE).casts_cubemap_shadows) << "cubemap shadows are the box's";
}

TEST(ProxyShapes, EachRowsBitIsAVariantFeatureReadByBothStages) {
    for (const ProxyShape& shape : kProxyShapes) {
        if (!shape.variant_bit) continue;
        bool found = false;
        for (int i = 0; i < kVariantFeatureCount; ++i)
            if (kVariantFeatures[i].bit == shape.variant_bit)
                found = kVariantFeatures[i].vertex_stage && kVariantFeatures[i].fragment_stage;
        EXPECT_TRUE(found) << shape.name;
    }
}

// The GLSL side of each row: its two functions, each with the one signature,
// and the selections that make them lc_proxy_shaded_point and
// lc_proxy_lookup_direction under the row's define.
TEST(ProxyShapes, EachRowsGlslFunctionIsDefinedAndSelected) {
    const std::string glsl = embedded_shader("lc_proxy.glsl");
    for (const ProxyShape& shape : kProxyShapes) {
        EXPECT_NE(glsl.find(std::string("vec3 ") + shape.glsl_lookup + "(vec3 p, vec3 ray, lc_proxy proxy)"),
                  std::string::npos)
            << shape.name;
        EXPECT_NE(glsl.find(std::string("#define lc_proxy_lookup_direction ") + shape.glsl_lookup), std::string::npos)
            << shape.name;
        EXPECT_NE(glsl.find(std::string("vec3 ") + shape.glsl_shaded_point + "(vec3 p, lc_proxy proxy)"),
                  std::string::npos)
            << shape.name;
        EXPECT_NE(glsl.find(std::string("#define lc_proxy_shaded_point ") + shape.glsl_shaded_point), std::string::npos)
            << shape.name;
        // Every local shape supplies its exact hit, all that distance-based roughness reads.
        if (shape.variant_bit) {
            ASSERT_NE(shape.glsl_hit, nullptr) << shape.name;
            EXPECT_NE(glsl.find(std::string("vec3 ") + shape.glsl_hit +
                                "(vec3 p, vec3 ray, lc_proxy proxy, out float distance)"),
                      std::string::npos)
                << shape.name;
            EXPECT_NE(glsl.find(std::string("#define lc_proxy_hit ") + shape.glsl_hit), std::string::npos)
                << shape.name;
        }
        // The assembled stages of a variant with the row's bit carry the selection file.
        const VariantKey key = kVariantEnvironment | shape.variant_bit;
        for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment})
            EXPECT_NE(std::strstr(variant_source(key, stage).c_str(), shape.glsl_lookup), nullptr) << shape.name;
    }
}

TEST(ProxyShapes, TheBoxRowValidatesItsFields) {
    lc_probe_desc d{};
    d.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        d.box_min[i] = -1.0f;
        d.box_max[i] = 1.0f;
    }
    const ProxyShape& box = proxy_shape(LC_PROXY_BOX);
    EXPECT_EQ(std::string(box.validate(d).c_str()), "");
    lc_probe_desc inverted = d;
    inverted.box_min[1] = 2.0f;
    EXPECT_NE(std::string(box.validate(inverted).c_str()).find("box_min.y"), std::string::npos);
    lc_probe_desc nan = d;
    nan.box_max[2] = NAN;
    EXPECT_NE(std::string(box.validate(nan).c_str()).find("NaN"), std::string::npos);
    lc_probe_desc outside = d;
    outside.position[0] = 3.0f;
    EXPECT_NE(std::string(box.validate(outside).c_str()).find("outside the box"), std::string::npos);
}

// A probe of the box [-1, 3] x [-2, 2] x [-4, 4] captured at (1, 0, 0).
Probe box_probe(lc_proxy proxy) {
    Probe probe;
    probe.proxy = proxy;
    probe.position = glm::dvec3(1.0, 0.0, 0.0);
    probe.box_min = glm::dvec3(-1.0, -2.0, -4.0);
    probe.box_max = glm::dvec3(3.0, 2.0, 4.0);
    return probe;
}

TEST(ProxyShapes, TheBoxRowsBlockIsItsProbeSpace) {
    const Probe probe = box_probe(LC_PROXY_BOX);
    const ProxyShape& box = proxy_shape(LC_PROXY_BOX);
    const ProbeSpace space = box.space(probe);
    ProxyStd140 block;
    box.set_block(space, &block);
    // One scale for every axis: the largest half-extent, 4.
    EXPECT_FLOAT_EQ(block.box_min[0], -0.5f);  // (-1 - 1) / 4
    EXPECT_FLOAT_EQ(block.box_max[0], 0.5f);
    EXPECT_FLOAT_EQ(block.box_min[1], -0.5f);
    EXPECT_FLOAT_EQ(block.box_max[2], 1.0f);
    EXPECT_LT(block.clamp_max[0], block.box_max[0]) << "the shaded point is clamped a hair inside";
}

// The oriented box's block is the box's, in the turned frame: the same box
// about the capture point, and the rotation back to world orientation.
TEST(ProxyShapes, TheObbRowsBlockIsTheBoxTurned) {
    Probe probe = box_probe(LC_PROXY_OBB);
    const float quarter_turn_about_y[4] = {0.0f, 0.70710678f, 0.0f, 0.70710678f};
    probe.orientation = obb_orientation(quarter_turn_about_y);
    const ProxyShape& obb = proxy_shape(LC_PROXY_OBB);
    const ProbeSpace space = obb.space(probe);
    ProxyStd140 block;
    obb.set_block(space, &block);
    EXPECT_FLOAT_EQ(block.box_min[0], -0.5f);  // as the box's: (-1 - 1) / 4
    EXPECT_FLOAT_EQ(block.box_max[2], 1.0f);
    // A quarter turn about y takes the box's x axis to world -z.
    EXPECT_NEAR(block.probe_to_world[0][2], -1.0f, 1e-6f);
    EXPECT_NEAR(block.probe_to_world[1][1], 1.0f, 1e-6f);
    // The world point at the box's +x face, turned: C + R (2, 0, 0) = (1, 0, -2).
    EXPECT_NEAR(space.to_probe(glm::dvec3(1.0, 0.0, -2.0)).x, 0.5, 1e-12);
    // A zero orientation is the identity: the oriented box is the box.
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    probe.orientation = obb_orientation(zero);
    ProxyStd140 unturned, box;
    obb.set_block(obb.space(probe), &unturned);
    proxy_shape(LC_PROXY_BOX).set_block(proxy_shape(LC_PROXY_BOX).space(probe), &box);
    EXPECT_EQ(std::memcmp(&unturned, &box, sizeof box), 0);
}

TEST(ProxyShapes, TheSphereRowValidatesItsFields) {
    lc_probe_desc d{};
    d.proxy = LC_PROXY_SPHERE;
    d.sphere_center[1] = 2.0f;
    d.sphere_radius = 3.0f;
    const ProxyShape& sphere = proxy_shape(LC_PROXY_SPHERE);
    EXPECT_EQ(std::string(sphere.validate(d).c_str()), "") << "the capture point at the origin, 2 from the centre";
    lc_probe_desc on = d;
    on.position[1] = 5.0f;  // on the sphere's top
    EXPECT_EQ(std::string(sphere.validate(on).c_str()), "");
    lc_probe_desc outside = d;
    outside.position[1] = -1.5f;
    EXPECT_NE(std::string(sphere.validate(outside).c_str()).find("outside the sphere (3.5 from its centre, radius 3)"),
              std::string::npos);
    for (float radius : {0.0f, -1.0f}) {
        lc_probe_desc flat = d;
        flat.sphere_radius = radius;
        EXPECT_NE(std::string(sphere.validate(flat).c_str()).find("is not above zero"), std::string::npos) << radius;
    }
}

// The sphere's block: the unit sphere of its probe space, seen from the
// capture point (not the centre), and the clamp radius a hair inside it.
TEST(ProxyShapes, TheSphereRowsBlockIsTheUnitSphereAboutTheCapturePoint) {
    Probe probe;
    probe.proxy = LC_PROXY_SPHERE;
    probe.position = glm::dvec3(1e5 + 1.0, 0.0, 0.0);
    probe.sphere_center = glm::dvec3(1e5, 0.0, 2.0);
    probe.sphere_radius = 4.0;
    const ProxyShape& sphere = proxy_shape(LC_PROXY_SPHERE);
    const ProbeSpace space = sphere.space(probe);
    ProxyStd140 block;
    sphere.set_block(space, &block);
    EXPECT_FLOAT_EQ(block.sphere_center[0], -0.25f);  // (centre - capture) / radius
    EXPECT_FLOAT_EQ(block.sphere_center[1], 0.0f);
    EXPECT_FLOAT_EQ(block.sphere_center[2], 0.5f);
    EXPECT_FLOAT_EQ(block.sphere_clamp_radius, 1.0f - kInsideMargin);
    EXPECT_DOUBLE_EQ(space.largest_half_extent, 4.0);
    // The world point on the sphere's far side along x maps to the unit sphere.
    const glm::dvec3 far_side = space.to_probe(glm::dvec3(1e5 + 4.0, 0.0, 2.0));
    EXPECT_NEAR(glm::length(far_side - space.sphere_center), 1.0, 1e-12);
}

}  // namespace
}  // namespace lc::detail
