// Variant keys and the sources they assemble: a feature's code is present
// exactly when its bit is set.
#include <gtest/gtest.h>

#include <set>

#include "shaders/shader_library.h"

namespace lc::detail {
namespace {

TEST(Variants, EnumerationHoldsEveryValidKeyOnce) {
    const std::vector<VariantKey> keys = all_variants();
    const std::set<VariantKey> unique(keys.begin(), keys.end());
    EXPECT_EQ(unique.size(), keys.size());
    EXPECT_TRUE(unique.count(0)) << "the plain base-colour variant";
    EXPECT_TRUE(unique.count(kVariantEnvironment));
    for (VariantKey key : keys) EXPECT_TRUE(is_valid_variant(key)) << key;
}

TEST(Variants, UnknownBitsAreInvalid) {
    EXPECT_FALSE(is_valid_variant(1u << 31));
    EXPECT_TRUE(is_valid_variant(0));
}

TEST(Variants, NamesSayWhatIsIn) {
    EXPECT_EQ(variant_name(0), "base");
    EXPECT_EQ(variant_name(kVariantEnvironment), "env");
}

TEST(Variants, SourcesDefineOnlyTheFeaturesUsed) {
    for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment}) {
        const std::string base = variant_source(0, stage);
        const std::string reflect = variant_source(kVariantEnvironment, stage);
        EXPECT_EQ(base.rfind("#version 300 es\n", 0), 0u) << "the #version line comes first";
        EXPECT_EQ(base.find("#define LC_ENVIRONMENT"), std::string::npos);
        EXPECT_NE(reflect.find("#define LC_ENVIRONMENT 1"), std::string::npos);
    }
}

TEST(Variants, EveryStageFileIsEmbedded) {
    for (const char* name : {"surface.vert", "surface.frag", "lc_local_correction.glsl"})
        EXPECT_NE(embedded_shader(name), nullptr) << name;
    EXPECT_EQ(embedded_shader("no_such_file.glsl"), nullptr);
}

}  // namespace
}  // namespace lc::detail
