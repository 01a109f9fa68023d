// Variant keys and the sources they assemble: a feature's code is present
// exactly when its bit is set.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "shaders/shader_library.h"

namespace lc::detail {
namespace {

TEST(Variants, EnumerationHoldsEveryValidKeyOnce) {
    const HostVector<VariantKey> keys = all_variants();
    ASSERT_FALSE(keys.empty());
    const std::set<VariantKey> unique(keys.begin(), keys.end());
    EXPECT_EQ(unique.size(), keys.size());
    EXPECT_TRUE(unique.count(0)) << "the plain base-colour variant";
    EXPECT_TRUE(unique.count(kVariantEnvironment));
    for (VariantKey key : keys) EXPECT_TRUE(is_valid_variant(key)) << key;
}

// all_variants() walks the table's rows in order, which finds every valid
// key only if each row's requirements are rows before it.
TEST(Variants, RequirementsComeFirst) {
    VariantKey earlier = 0;
    for (int i = 0; i < kVariantFeatureCount; ++i) {
        const VariantFeature& f = kVariantFeatures[i];
        EXPECT_EQ(f.requires & ~earlier, 0u) << f.define << " requires a later row";
        EXPECT_EQ(f.requires_any & ~earlier, 0u) << f.define << " requires any of a later row";
        earlier |= f.bit;
    }
}

// The walk against its definition: every subset of the known bits that
// is_valid_variant accepts, once each.
TEST(Variants, EnumerationIsEverySubsetThatIsValid) {
    VariantKey bits = 0;
    for (int i = 0; i < kVariantFeatureCount; ++i) bits |= kVariantFeatures[i].bit;
    std::vector<VariantKey> expected;
    for (VariantKey key = bits;; key = (key - 1) & bits) {
        if (is_valid_variant(key)) expected.push_back(key);
        if (key == 0) break;
    }
    const HostVector<VariantKey> keys = all_variants();
    EXPECT_EQ(std::vector<VariantKey>(keys.begin(), keys.end()), expected);
}

TEST(Variants, UnknownBitsAreInvalid) {
    EXPECT_FALSE(is_valid_variant(1u << 31));
    EXPECT_TRUE(is_valid_variant(0));
}

TEST(Variants, NamesSayWhatIsIn) {
    EXPECT_STREQ(variant_name(0).c_str(), "base");
    EXPECT_STREQ(variant_name(kVariantEnvironment).c_str(), "env");
}

TEST(Variants, SourcesDefineOnlyTheFeaturesUsed) {
    for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment}) {
        const std::string base = variant_source(0, stage).c_str();
        const std::string reflect = variant_source(kVariantEnvironment, stage).c_str();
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

// The LC_* macros a stage's files test in #if / #ifdef / #ifndef / #elif lines.
std::set<std::string> macros_tested(ShaderStage stage) {
    std::set<std::string> macros;
    const std::regex conditional(R"(^\s*#\s*(if|ifdef|ifndef|elif)\b(.*))"), macro(R"(\bLC_[A-Z0-9_]+\b)");
    for (const char* file : stage_files(stage)) {
        std::istringstream text(embedded_shader(file));
        for (std::string line; std::getline(text, line);) {
            std::smatch m;
            if (!std::regex_search(line, m, conditional)) continue;
            const std::string rest = m[2];
            for (auto it = std::sregex_iterator(rest.begin(), rest.end(), macro); it != std::sregex_iterator(); ++it)
                macros.insert(it->str());
        }
    }
    return macros;
}

// Every feature macro the shaders test is a row of the variant table whose
// flag says the stage reads it, and every row a stage is flagged for is
// tested there: a missing row would be dead code, a wrong flag a needless
// recompile (or a feature silently off in that stage).
TEST(Variants, ShaderMacrosAreTheVariantTableWithItsStageFlags) {
    // Set by the stability tests' fp16 emulation, by a host's mediump build
    // of the library, by the source assembly (which stage it is), by
    // lc_proxy.glsl (some proxy shape corrects) and by lc_blend.glsl (how
    // many probes, from the count bits), not by variant bits.
    const std::set<std::string> not_variant_bits = {"LC_EMULATE_FP16",   "LC_MEDIUMP",     "LC_VERTEX_STAGE",
                                                    "LC_FRAGMENT_STAGE", "LC_LOCAL_PROXY", "LC_BLEND_COUNT",
                                                    "LC_SOLID"};
    for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment}) {
        const char* stage_name = stage == ShaderStage::kVertex ? "vertex" : "fragment";
        const std::set<std::string> tested = macros_tested(stage);
        std::set<std::string> flagged;
        for (int i = 0; i < kVariantFeatureCount; ++i) {
            const VariantFeature& f = kVariantFeatures[i];
            if (stage == ShaderStage::kVertex ? f.vertex_stage : f.fragment_stage) flagged.insert(f.define);
        }
        for (const std::string& name : tested)
            EXPECT_TRUE(flagged.count(name) || not_variant_bits.count(name))
                << name << " is tested in the " << stage_name << " stage but is no row flagged for it";
        for (const std::string& name : flagged)
            EXPECT_TRUE(tested.count(name))
                << name << " is flagged for the " << stage_name << " stage, which never tests it";
    }
}

TEST(Variants, StageKeysKeepOnlyTheBitsAStageReads) {
    // Fresnel only changes the fragment stage: two programs share one vertex stage.
    const VariantKey refract = kVariantEnvironment | kVariantRefraction;
    EXPECT_EQ(stage_key(refract | kVariantFresnel, ShaderStage::kVertex), stage_key(refract, ShaderStage::kVertex));
    EXPECT_NE(stage_key(refract | kVariantFresnel, ShaderStage::kFragment), stage_key(refract, ShaderStage::kFragment));
    for (VariantKey key : all_variants())
        for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment})
            EXPECT_STREQ(variant_source(key, stage).c_str(), variant_source(stage_key(key, stage), stage).c_str())
                << variant_name(key).c_str();
}

}  // namespace
}  // namespace lc::detail
