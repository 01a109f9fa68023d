// Shader variants: which features a draw uses, and the GLSL ES 3.00 source
// for exactly those features, assembled from the files in shaders_gles/.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/host_memory.h"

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
    kVariantSolidSphere = 1u << 22,         // refract out of a sphere of the material's thickness too (two interfaces)
    kVariantSolidSlab = 1u << 23,           // ... out of a slab of it
    kVariantDispersion = 1u << 24,          // refract red, green and blue each at its own index: three lookups
    kVariantSolidBackFaces = 1u << 25,      // ... out of the object's own back faces (a pre-pass), found by a march
};

// The solid-glass models' bits: a variant holds at most one.
constexpr VariantKey kVariantSolids = kVariantSolidSphere | kVariantSolidSlab | kVariantSolidBackFaces;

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

// A variant's name, held in place: names are short and bounded (every
// short name joined fits, checked where the table is), so naming a variant
// in a log line never allocates.
constexpr size_t kVariantNameCapacity = 192;
struct VariantName {
    char text[kVariantNameCapacity];
    const char* c_str() const { return text; }
};

// "base" for the empty key, otherwise the short names of its bits joined by '+'.
VariantName variant_name(VariantKey key);

// Every valid key: the set the library can ever build (and the test suite
// validates). Empty if `allocator` refuses (only tests and tools ask).
HostVector<VariantKey> all_variants(const HostAllocator& allocator = default_host_allocator());

enum class ShaderStage { kVertex, kFragment };

// The bits of `key` that `stage` reads (kVariantFeatures' stage flags): two
// variants whose stage keys match share that stage's compiled shader.
VariantKey stage_key(VariantKey key, ShaderStage stage);

// A fixed list of names (a table of this file), for range-for.
struct FileList {
    const char* const* names;
    size_t count;
    const char* const* begin() const { return names; }
    const char* const* end() const { return names + count; }
    size_t size() const { return count; }
};

// The stage files of shaders_gles/ each stage is assembled from, in order.
FileList stage_files(ShaderStage stage);

// The module's passes that are one program each, outside the variant table:
// the shadow map's depth pass, the GPU mip filter's lobe and solid glass's
// back faces.
enum class FixedPass : uint32_t { kShadowDepth, kFilterLobe, kBackFaces };
constexpr int kFixedPassCount = 3;
struct FixedPassInfo {
    const char* name;  // what log lines and debug labels call it
    const char* vertex_file;
    const char* fragment_file;
};
extern const FixedPassInfo kFixedPasses[kFixedPassCount];
inline const FixedPassInfo& fixed_pass(FixedPass pass) { return kFixedPasses[int(pass)]; }

// The GLSL ES 3.00 source of one stage as the strings glShaderSource joins:
// a preamble (#version, precision, the variant's #defines, which source
// string is which file), then each file behind its "#line 1 N". Held in
// place: building a source never allocates. It points into itself, so it
// is neither copied nor moved.
class StageSource {
public:
    // A surface variant's stage; depends on stage_key(key, stage) only.
    StageSource(VariantKey key, ShaderStage stage);
    // A fixed pass's stage (its files in kFixedPasses).
    StageSource(FixedPass pass, ShaderStage stage);
    StageSource(const StageSource&) = delete;
    StageSource& operator=(const StageSource&) = delete;

    const char* const* strings() const { return strings_; }
    int count() const { return count_; }
    // The joined text (for tests and tools); empty if `allocator` refuses.
    HostString text(const HostAllocator& allocator) const;

private:
    static constexpr int kMaxFiles = 8;
    void add(const char* string) { strings_[count_++] = string; }

    char preamble_[2048];  // the preamble, then each "#line" line, each NUL-terminated
    const char* strings_[1 + 2 * kMaxFiles];
    int count_ = 0;
};

// Full GLSL ES 3.00 source of one stage of a variant, #version line first
// (StageSource joined), for tests and tools; empty if `allocator` refuses.
HostString variant_source(VariantKey key, ShaderStage stage, const HostAllocator& allocator = default_host_allocator());

// The files of shaders_gles/ that hosts' own shaders take
// (lc_shader_library_source, installed as localcube/glsl/): the correction
// (reflection and refraction), the proxy shapes, cubemap shadows and the
// blending weights, the same text the surface stages include.
constexpr int kHostLibraryFileCount = 4;
extern const char* const kHostLibraryFiles[kHostLibraryFileCount];
// Their text, one after the other, behind a comment naming them: no
// #version, precision, uniform or block (the host's own). Joined at build
// time (cmake/embed_shaders.cmake), so it is static and never allocated.
extern const char* const kHostLibrarySource;

}  // namespace lc::detail
