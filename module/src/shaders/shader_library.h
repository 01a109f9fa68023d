// Shader variants: which features a draw uses, and the GLSL ES 3.00 source
// for exactly those features, assembled from the files in shaders_gles/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lc::detail {

// One file of shaders_gles/, embedded at build time (embedded_shaders.cpp).
struct EmbeddedShader {
    const char* name;
    const char* text;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

// The text of an embedded file, or nullptr if there is none of that name.
const char* embedded_shader(const char* name);

// A draw's features as a bit set. Each bit becomes one #define (the name in
// kVariantFeatures) in the stages that read it; a key is valid when it only
// holds known bits, every bit's requirements are set too (all of `requires`,
// at least one of `requires_any`) and none of its exclusions.
using VariantKey = uint32_t;
enum VariantBit : VariantKey {
    kVariantEnvironment = 1u << 0,          // sample a probe's cubemap (the reflection)
    kVariantRefraction = 1u << 1,           // refract instead; reflection on total internal reflection
    kVariantFresnel = 1u << 2,              // mix reflection into refraction by Schlick's term
    kVariantLocalBox = 1u << 3,             // correct every lookup against the probe's box
    kVariantRoughness = 1u << 4,            // read the cubemap at an explicit LOD
    kVariantBaseTexture = 1u << 5,          // multiply the base colour by a 2D texture
    kVariantDebugOutput = 1u << 6,          // tests only: write intermediate values as colour
    kVariantLit = 1u << 7,                  // diffuse light from one point light, plus ambient
    kVariantCubemapShadow = 1u << 8,        // the light's visibility from a shadow probe's alpha
    kVariantShadowMap = 1u << 9,            // the light's visibility from its shadow map (1 tap)
    kVariantPcf4 = 1u << 10,                // ... from 4 taps
    kVariantPcf16 = 1u << 11,               // ... from 16 taps
    kVariantPerVertex = 1u << 12,           // correct the lookups per vertex and interpolate them
    kVariantShadowLodPerVertex = 1u << 13,  // the cubemap shadow's blur LOD per vertex, interpolated
    kVariantLocalObb = 1u << 14,            // correct every lookup against the probe's oriented box
    kVariantLocalSphere = 1u << 15,         // correct every lookup against the probe's sphere
    kVariantBlend = 1u << 16,               // blend probes by their influences (one alone: with the fallback)
    kVariantBlendTwo = 1u << 17,            // ... two of them
    kVariantBlendThree = 1u << 18,          // ... three
    kVariantBlendFour = 1u << 19,           // ... four
    kVariantDistanceRoughness = 1u << 20,   // the LOD per fragment from the proxy hit's distances
    kVariantBlendShapes = 1u << 21,         // blended probes of any shape: oriented boxes, spheres, turned influences
};

// The proxy shapes' bits: a variant holds at most one, and "some local
// proxy" is a requirement of any of them.
constexpr VariantKey kVariantLocalProxies = kVariantLocalBox | kVariantLocalObb | kVariantLocalSphere;

// How many probes a blending variant reads: kVariantBlend with at most one of these.
constexpr VariantKey kVariantBlendCounts = kVariantBlendTwo | kVariantBlendThree | kVariantBlendFour;

struct VariantFeature {
    VariantKey bit;
    const char* define;      // "LC_REFRACTION"
    const char* short_name;  // "refract", used in variant names
    VariantKey requires;     // bits that must be set with this one
    VariantKey excludes;     // bits that must not be
    bool vertex_stage;       // whether the vertex shader reads it
    bool fragment_stage;
    VariantKey requires_any;  // 0, or bits of which at least one must be set with this one
};
extern const VariantFeature kVariantFeatures[];
extern const int kVariantFeatureCount;

bool is_valid_variant(VariantKey key);

// "base" for the empty key, otherwise the short names of its bits joined by '+'.
std::string variant_name(VariantKey key);

// Every valid key: the set the library can ever build (and the test suite validates).
std::vector<VariantKey> all_variants();

enum class ShaderStage { kVertex, kFragment };

// The bits of `key` that `stage` reads (kVariantFeatures' stage flags): two
// variants whose stage keys match share that stage's compiled shader.
VariantKey stage_key(VariantKey key, ShaderStage stage);

// The stage files of shaders_gles/ each stage is assembled from, in order.
std::vector<const char*> stage_files(ShaderStage stage);

// Full GLSL ES 3.00 source of one stage of a variant, #version line first.
// Depends on stage_key(key, stage) only.
std::string variant_source(VariantKey key, ShaderStage stage);

// The files of shaders_gles/ that hosts' own shaders take
// (lc_shader_library_source, installed as localcube/glsl/): the correction
// (reflection and refraction), the proxy shapes, cubemap shadows and the
// blending weights, the same text the surface stages include.
constexpr int kHostLibraryFileCount = 4;
extern const char* const kHostLibraryFiles[kHostLibraryFileCount];
// Their text, one after the other, behind a comment naming them: no
// #version, precision, uniform or block (the host's own).
const std::string& host_library_source();

}  // namespace lc::detail
