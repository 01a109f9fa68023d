#include "shaders/shader_library.h"

#include <cstring>
#include <iterator>

namespace lc::detail {

// A table aligned by hand, so clang-format leaves it alone.
// clang-format off
const VariantFeature kVariantFeatures[] = {
    // bit                   define               name          requires             excludes       vertex fragment
    //                                                                                              requires any
    {kVariantEnvironment,   "LC_ENVIRONMENT",    "env",        0,                   0,             true,  true,  0},
    {kVariantRefraction,    "LC_REFRACTION",     "refract",    kVariantEnvironment, 0,             true,  true,  0},
    {kVariantFresnel,       "LC_FRESNEL",        "fresnel",    kVariantRefraction,  0,             false, true,  0},
    // One proxy shape at most: each excludes the others.
    {kVariantLocalBox,      "LC_LOCAL_BOX",      "box",        kVariantEnvironment,
                                                               kVariantLocalProxies & ~kVariantLocalBox,
                                                                                                   true,  true,  0},
    {kVariantLocalObb,      "LC_LOCAL_OBB",      "obb",        kVariantEnvironment,
                                                               kVariantLocalProxies & ~kVariantLocalObb,
                                                                                                   true,  true,  0},
    {kVariantLocalSphere,   "LC_LOCAL_SPHERE",   "sphere",     kVariantEnvironment,
                                                               kVariantLocalProxies & ~kVariantLocalSphere,
                                                                                                   true,  true,  0},
    // Correct at the vertices: no debug output of the fragment's correction then.
    {kVariantPerVertex,     "LC_PER_VERTEX",     "pervertex",  kVariantEnvironment, kVariantDebugOutput,
                                                                                                   true,  true,
                                                                                      kVariantLocalProxies},
    {kVariantRoughness,     "LC_ROUGHNESS",      "rough",      kVariantEnvironment, 0,             false, true,  0},
    // Distance-based roughness: a per-fragment LOD from the proxy's exact hit,
    // so a local proxy corrected per fragment.
    {kVariantDistanceRoughness, "LC_DISTANCE_ROUGHNESS", "distance", kVariantRoughness, kVariantPerVertex,
                                                                                                   false, true,
                                                                                      kVariantLocalProxies},
    {kVariantBaseTexture,   "LC_BASE_TEXTURE",   "tex",        0,                   0,             true,  true,  0},
    // The debug output replaces the colour, so lighting under it is dead code.
    {kVariantDebugOutput,   "LC_DEBUG_OUTPUT",   "debug",      kVariantEnvironment, kVariantLit,   false, true,
                                                                                      kVariantLocalProxies},
    {kVariantLit,           "LC_LIT",            "lit",        0,                   0,             true,  true,  0},
    {kVariantCubemapShadow, "LC_CUBEMAP_SHADOW", "cubeshadow", kVariantLit,         0,             true,  true,  0},
    {kVariantShadowMap,     "LC_SHADOW_MAP",     "shadowmap",  kVariantLit,         0,             true,  true,  0},
    {kVariantPcf4,          "LC_PCF4",           "pcf4",       kVariantShadowMap,   kVariantPcf16, false, true,  0},
    {kVariantPcf16,         "LC_PCF16",          "pcf16",      kVariantShadowMap,   kVariantPcf4,  false, true,  0},
    {kVariantShadowLodPerVertex, "LC_SHADOW_LOD_PER_VERTEX", "lodpervertex", kVariantCubemapShadow, 0,
                                                                                                   true,  true,  0},
    // Blending corrects each probe's lookups itself (per fragment): no proxy
    // bit of the single-probe path with it, so no per-vertex or debug output.
    {kVariantBlend,         "LC_BLEND",          "blend",      kVariantEnvironment, kVariantLocalProxies,
                                                                                                   true,  true,  0},
    {kVariantBlendTwo,      "LC_BLEND_TWO",      "x2",         kVariantBlend,       kVariantBlendThree | kVariantBlendFour,
                                                                                                   false, true,  0},
    {kVariantBlendThree,    "LC_BLEND_THREE",    "x3",         kVariantBlend,       kVariantBlendTwo | kVariantBlendFour,
                                                                                                   false, true,  0},
    {kVariantBlendFour,     "LC_BLEND_FOUR",     "x4",         kVariantBlend,       kVariantBlendTwo | kVariantBlendThree,
                                                                                                   false, true,  0},
    // Only where some blended probe is not an axis-aligned box or some
    // influence is turned: the turn per slot and the sphere lookup.
    {kVariantBlendShapes,   "LC_BLEND_SHAPES",   "shapes",     kVariantBlend,       0,             false, true,  0},
};
// clang-format on
const int kVariantFeatureCount = int(sizeof(kVariantFeatures) / sizeof(kVariantFeatures[0]));

namespace {

VariantKey known_bits() {
    VariantKey bits = 0;
    for (const VariantFeature& f : kVariantFeatures) bits |= f.bit;
    return bits;
}

// The files each stage is made of, in order: shared functions, then the stage.
// The host library's files come first (the vertex stage has no use for
// blending's), then what only the module's stages read: the blocks hold the
// library's structs.
const char* const kVertexFiles[] = {"lc_local_correction.glsl", "lc_proxy.glsl",  "lc_cubemap_shadow.glsl",
                                    "lc_normal.glsl",           "lc_blocks.glsl", "surface.vert"};
const char* const kFragmentFiles[] = {
    "lc_local_correction.glsl", "lc_proxy.glsl", "lc_cubemap_shadow.glsl", "lc_blend.glsl", "lc_normal.glsl",
    "lc_blocks.glsl",           "surface.frag"};

}  // namespace

const char* embedded_shader(const char* name) {
    for (int i = 0; i < kEmbeddedShaderCount; ++i)
        if (std::strcmp(kEmbeddedShaders[i].name, name) == 0) return kEmbeddedShaders[i].text;
    return nullptr;
}

bool is_valid_variant(VariantKey key) {
    if (key & ~known_bits()) return false;
    for (const VariantFeature& f : kVariantFeatures)
        if ((key & f.bit) &&
            ((key & f.requires) != f.requires || (key & f.excludes) || (f.requires_any && !(key & f.requires_any))))
            return false;
    return true;
}

std::string variant_name(VariantKey key) {
    std::string name;
    for (const VariantFeature& f : kVariantFeatures) {
        if (!(key & f.bit)) continue;
        if (!name.empty()) name += '+';
        name += f.short_name;
    }
    return name.empty() ? "base" : name;
}

std::vector<VariantKey> all_variants() {
    std::vector<VariantKey> keys;
    const VariantKey bits = known_bits();
    // Every subset of the known bits, walked as submasks from all bits down to none.
    for (VariantKey key = bits;; key = (key - 1) & bits) {
        if (is_valid_variant(key)) keys.push_back(key);
        if (key == 0) break;
    }
    return keys;
}

VariantKey stage_key(VariantKey key, ShaderStage stage) {
    VariantKey bits = 0;
    for (const VariantFeature& f : kVariantFeatures)
        if (stage == ShaderStage::kVertex ? f.vertex_stage : f.fragment_stage) bits |= f.bit;
    return key & bits;
}

std::vector<const char*> stage_files(ShaderStage stage) {
    if (stage == ShaderStage::kVertex) return {std::begin(kVertexFiles), std::end(kVertexFiles)};
    return {std::begin(kFragmentFiles), std::end(kFragmentFiles)};
}

const char* const kHostLibraryFiles[kHostLibraryFileCount] = {"lc_local_correction.glsl", "lc_proxy.glsl",
                                                              "lc_cubemap_shadow.glsl", "lc_blend.glsl"};

const std::string& host_library_source() {
    static const std::string text = [] {
        std::string s =
            "// localcube's GLSL ES 3.00 library (localcube.h: \"The correction in the host's own shaders\")\n";
        for (const char* file : kHostLibraryFiles) s += std::string("// ---- ") + file + "\n" + embedded_shader(file);
        return s;
    }();
    return text;
}

std::string variant_source(VariantKey key, ShaderStage stage) {
    std::string source = "#version 300 es\n";
    // The module's own surface shaders run highp; mediump behaviour is held
    // to its bounds by the fp16 emulation of the stability tests.
    source += "precision highp float;\nprecision highp int;\n";
    // lc_blocks.glsl declares each block only in the stages that read it.
    source += stage == ShaderStage::kVertex ? "#define LC_VERTEX_STAGE 1\n" : "#define LC_FRAGMENT_STAGE 1\n";
    for (const VariantFeature& f : kVariantFeatures)
        if (stage_key(key, stage) & f.bit) source += std::string("#define ") + f.define + " 1\n";
    // Each file starts with "#line 1 N", so a driver's "N:line" in an info
    // log names file N of this list (1-based).
    const std::vector<const char*> files = stage_files(stage);
    for (size_t i = 0; i < files.size(); ++i)
        source += "// source string " + std::to_string(i + 1) + ": " + files[i] + "\n";
    for (size_t i = 0; i < files.size(); ++i) {
        source += "#line 1 " + std::to_string(i + 1) + "\n";
        source += embedded_shader(files[i]);
    }
    return source;
}

}  // namespace lc::detail
