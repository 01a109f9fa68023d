// The variant key of a resolved draw, without a GL context: draws built by
// hand from plain objects (no GL names needed), every bit checked, and the
// rule that a feature a draw does not use is not in its key.
#include <gtest/gtest.h>

#include "render/draw.h"
#include "resources/cubemap.h"
#include "resources/light.h"
#include "resources/probe.h"
#include "resources/texture.h"

namespace lc::detail {
namespace {

class VariantKeyTest : public testing::Test {
protected:
    VariantKeyTest() {
        box.proxy = LC_PROXY_BOX;
        obb.proxy = LC_PROXY_OBB;
        sphere.proxy = LC_PROXY_SPHERE;
        infinite.proxy = LC_PROXY_INFINITE;
        draw.desc.material.reflectivity = 1.0f;
    }
    // The environment term of `probe` (as resolve sets it for reflectivity > 0).
    ResolvedDraw with_environment(const Probe& probe) const {
        ResolvedDraw d = draw;
        d.probe = &probe;
        d.cubemap = &cubemap;
        return d;
    }
    ResolvedDraw lit() const {
        ResolvedDraw d = draw;
        d.light = &light;
        return d;
    }

    ResolvedDraw draw;
    Probe box, obb, sphere, infinite;
    Cubemap cubemap;
    Texture texture;
    Light light;
};

TEST_F(VariantKeyTest, ABaseColourDrawIsTheBaseVariant) { EXPECT_EQ(variant_key(draw), 0u); }

TEST_F(VariantKeyTest, EachFeatureSetsItsBit) {
    ResolvedDraw d = draw;
    d.base_texture = &texture;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantBaseTexture));

    EXPECT_EQ(variant_key(with_environment(infinite)), VariantKey(kVariantEnvironment)) << "no proxy bit";
    EXPECT_EQ(variant_key(with_environment(box)), VariantKey(kVariantEnvironment | kVariantLocalBox));

    d = with_environment(box);
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalBox | kVariantPerVertex));

    // The oriented box: its own bit, not the box's, and per vertex as any local proxy.
    EXPECT_EQ(variant_key(with_environment(obb)), VariantKey(kVariantEnvironment | kVariantLocalObb));
    d = with_environment(obb);
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalObb | kVariantPerVertex));
    EXPECT_TRUE(is_valid_variant(variant_key(d)));
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantPerVertex)) << "per vertex needs a local proxy";
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantLocalBox | kVariantLocalObb)) << "one shape";

    // The sphere: its own bit, excluding the boxes', and per vertex as any local proxy.
    EXPECT_EQ(variant_key(with_environment(sphere)), VariantKey(kVariantEnvironment | kVariantLocalSphere));
    d = with_environment(sphere);
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalSphere | kVariantPerVertex));
    EXPECT_TRUE(is_valid_variant(variant_key(d)));
    EXPECT_TRUE(is_valid_variant(kVariantEnvironment | kVariantLocalSphere | kVariantDebugOutput));
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantLocalBox | kVariantLocalSphere)) << "one shape";
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantLocalObb | kVariantLocalSphere)) << "one shape";
    EXPECT_STREQ(variant_name(kVariantEnvironment | kVariantLocalSphere).c_str(), "env+sphere");

    d = with_environment(infinite);
    d.desc.material.roughness = 0.5f;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRoughness));

    // Distance-based roughness: its bit with a local proxy, roughness and per-fragment correction only.
    for (const Probe* probe : {&box, &obb}) {
        d = with_environment(*probe);
        d.desc.material.roughness = 0.3f;
        d.desc.material.glossy = LC_GLOSSY_DISTANCE;
        const VariantKey shape = probe == &box ? kVariantLocalBox : kVariantLocalObb;
        EXPECT_EQ(variant_key(d),
                  VariantKey(kVariantEnvironment | shape | kVariantRoughness | kVariantDistanceRoughness));
        EXPECT_TRUE(is_valid_variant(variant_key(d)));
        d.desc.material.glossy = LC_GLOSSY_FILTERED_LEVEL;
        EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | shape | kVariantRoughness));
    }
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantRoughness | kVariantDistanceRoughness))
        << "distance-based roughness needs a local proxy";
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantLocalBox | kVariantDistanceRoughness))
        << "... and roughness";

    d = with_environment(infinite);
    d.desc.material.ior = 1.5f;
    d.desc.material.fresnel = LC_FRESNEL_SCHLICK;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRefraction | kVariantFresnel));
    d.desc.material.fresnel = LC_FRESNEL_NONE;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRefraction));

    EXPECT_EQ(variant_key(lit()), VariantKey(kVariantLit));

    d = lit();
    d.shadow_probe = &box;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantLit | kVariantCubemapShadow));
    light.radius = 0.25f;  // the area-light rule is a uniform branch: the same program
    EXPECT_EQ(variant_key(d), VariantKey(kVariantLit | kVariantCubemapShadow));
    light.radius = 0.0f;

    d = lit();
    d.shadow_map = true;
    light.shadow_map_taps = 1;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantLit | kVariantShadowMap));
    light.shadow_map_taps = 4;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantLit | kVariantShadowMap | kVariantPcf4));
    light.shadow_map_taps = 16;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantLit | kVariantShadowMap | kVariantPcf16));

    d = with_environment(box);
    d.options.extra_bits = kVariantDebugOutput;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalBox | kVariantDebugOutput));
}

// Values a draw sets for a feature it does not use leave no bit behind.
TEST_F(VariantKeyTest, FeaturesADrawDoesNotUseAreNotInItsKey) {
    ResolvedDraw d = draw;
    d.desc.material.ior = 1.5f;  // refraction, Fresnel ...
    d.desc.material.fresnel = LC_FRESNEL_SCHLICK;
    d.desc.material.roughness = 0.7f;                       // ... roughness ...
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;  // ... and the correction knob, all without a probe
    d.desc.ambient[0] = 0.3f;                               // ambient without a light
    EXPECT_EQ(variant_key(d), 0u);

    d = with_environment(infinite);
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;  // nothing to correct against an infinite probe
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment));

    d = with_environment(infinite);
    d.desc.material.fresnel = LC_FRESNEL_SCHLICK;  // Fresnel mixes refraction: none without an ior
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment));

    // Distance-based roughness without what it needs: no bit (the plain level, or the mirror).
    d = with_environment(infinite);
    d.desc.material.roughness = 0.3f;
    d.desc.material.glossy = LC_GLOSSY_DISTANCE;  // no proxy hit to measure
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRoughness));
    d = with_environment(box);
    d.desc.material.glossy = LC_GLOSSY_DISTANCE;  // roughness 0: a mirror
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalBox));
    d.desc.material.roughness = 0.3f;
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;  // the lookups come from the vertices
    EXPECT_EQ(variant_key(d),
              VariantKey(kVariantEnvironment | kVariantLocalBox | kVariantRoughness | kVariantPerVertex));
    d = draw;  // blended probes are read at the plain level
    d.blend_count = 1;
    d.blend_probes[0] = &box;
    d.blend_cubemaps[0] = &cubemap;
    d.desc.material.roughness = 0.3f;
    d.desc.material.glossy = LC_GLOSSY_DISTANCE;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRoughness | kVariantBlend));

    light.radius = 0.5f;         // the area-light rule without a shadow probe ...
    light.shadow_map_taps = 16;  // ... PCF taps without a rendered shadow map
    EXPECT_EQ(variant_key(lit()), VariantKey(kVariantLit));
}

TEST_F(VariantKeyTest, EveryKeyOfEveryCombinationIsAValidVariant) {
    const Probe* probes[] = {nullptr, &infinite, &box};
    for (const Probe* probe : probes)
        for (int bits = 0; bits < 64; ++bits) {
            ResolvedDraw d = probe ? with_environment(*probe) : draw;
            if (bits & 1) d.base_texture = &texture;
            if (bits & 2) d.light = &light;
            if ((bits & 4) && d.light) d.shadow_probe = &box;
            if ((bits & 8) && d.light) d.shadow_map = true;
            d.desc.material.ior = (bits & 16) ? 1.33f : 0.0f;
            d.desc.material.correction = (bits & 32) ? LC_CORRECTION_PER_VERTEX : LC_CORRECTION_PER_FRAGMENT;
            EXPECT_TRUE(is_valid_variant(variant_key(d))) << variant_name(variant_key(d)).c_str();
        }
}

}  // namespace
}  // namespace lc::detail
