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
        // The assembled stages of a variant with the row's bit carry the selection file.
        const VariantKey key = kVariantEnvironment | shape.variant_bit;
        for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment})
            EXPECT_NE(variant_source(key, stage).find(shape.glsl_lookup), std::string::npos) << shape.name;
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
    EXPECT_EQ(box.validate(d), "");
    lc_probe_desc inverted = d;
    inverted.box_min[1] = 2.0f;
    EXPECT_NE(box.validate(inverted).find("box_min.y"), std::string::npos);
    lc_probe_desc nan = d;
    nan.box_max[2] = NAN;
    EXPECT_NE(box.validate(nan).find("NaN"), std::string::npos);
    lc_probe_desc outside = d;
    outside.position[0] = 3.0f;
    EXPECT_NE(box.validate(outside).find("outside the box"), std::string::npos);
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

}  // namespace
}  // namespace lc::detail
