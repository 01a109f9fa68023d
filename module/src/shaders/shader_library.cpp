#include "shaders/shader_library.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>

namespace lc::detail {

// A table aligned by hand, so clang-format leaves it alone.
// clang-format off
constexpr VariantFeature kVariantFeatures[] = {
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
    // Solid glass and dispersion refract per fragment (no per-vertex
    // lookups), from one probe (no blending), and glass has no diffuse
    // term (no light): the bits multiply every variant they may join.
    {kVariantSolidSphere,   "LC_SOLID_SPHERE",   "solidsphere", kVariantRefraction,
                            kVariantPerVertex | kVariantBlend | kVariantDebugOutput | kVariantLit | (kVariantSolids & ~kVariantSolidSphere),
                                                                                                   false, true,  0},
    {kVariantSolidSlab,     "LC_SOLID_SLAB",     "solidslab",  kVariantRefraction,
                            kVariantPerVertex | kVariantBlend | kVariantDebugOutput | kVariantLit | (kVariantSolids & ~kVariantSolidSlab),
                                                                                                   false, true,  0},
    {kVariantSolidBackFaces, "LC_SOLID_BACK_FACES", "solidback", kVariantRefraction,
                            kVariantPerVertex | kVariantBlend | kVariantDebugOutput | kVariantLit | (kVariantSolids & ~kVariantSolidBackFaces),
                                                                                                   false, true,  0},
    {kVariantDispersion,    "LC_DISPERSION",     "dispersion", kVariantRefraction,
                            kVariantPerVertex | kVariantBlend | kVariantDebugOutput | kVariantLit,
                                                                                                   false, true,  0},
};
// clang-format on
const int kVariantFeatureCount = int(sizeof(kVariantFeatures) / sizeof(kVariantFeatures[0]));

namespace {

constexpr size_t length(const char* text) {
    size_t n = 0;
    while (text[n]) ++n;
    return n;
}

// The longest name: every short name, joined by '+', and its NUL.
constexpr size_t longest_variant_name() {
    size_t size = 0;
    for (const VariantFeature& f : kVariantFeatures) size += length(f.short_name) + 1;
    return size;
}
static_assert(longest_variant_name() <= kVariantNameCapacity, "VariantName holds every name");

VariantKey known_bits() {
    VariantKey bits = 0;
    for (const VariantFeature& f : kVariantFeatures) bits |= f.bit;
    return bits;
}

// The files each stage is made of, in order: shared functions, then the stage.
// The host library's files come first (the vertex stage has no use for
// blending's), then what only the module's stages read: the blocks hold the
// library's structs.
constexpr const char* kVertexFiles[] = {"lc_local_correction.glsl", "lc_proxy.glsl",  "lc_cubemap_shadow.glsl",
                                        "lc_normal.glsl",           "lc_blocks.glsl", "surface.vert"};
constexpr const char* kFragmentFiles[] = {
    "lc_local_correction.glsl", "lc_proxy.glsl", "lc_cubemap_shadow.glsl", "lc_blend.glsl", "lc_normal.glsl",
    "lc_blocks.glsl",           "surface.frag"};

// What a surface stage's preamble holds at most: its fixed lines, every
// feature's #define and, per file, the line naming it and its "#line" (the
// longest of each line stands for it in the sum).
constexpr const char kVersionLines[] = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
constexpr const char kStageDefine[] = "#define LC_FRAGMENT_STAGE 1\n";
constexpr const char kFileLine[] = "// source string 99: \n";
constexpr const char kLineDirective[] = "#line 1 99\n";
constexpr size_t file_lines(const char* const* files, size_t count) {
    size_t size = 0;
    for (size_t i = 0; i < count; ++i) size += sizeof kFileLine + length(files[i]) + sizeof kLineDirective;
    return size;
}
constexpr size_t longest_preamble() {
    size_t size = sizeof kVersionLines + sizeof kStageDefine;
    for (const VariantFeature& f : kVariantFeatures) size += sizeof "#define  1\n" + length(f.define);
    return size + std::max(file_lines(kVertexFiles, std::size(kVertexFiles)),
                           file_lines(kFragmentFiles, std::size(kFragmentFiles)));
}

// Strings written printf-style one after the other into a fixed buffer,
// each NUL-terminated. The buffer is sized for the longest preamble
// (checked at compile time), so nothing is ever cut.
class Preamble {
public:
    Preamble(char* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) { buffer_[0] = '\0'; }
    // The string being written.
    const char* start() const { return buffer_ + start_; }
    // Starts the next string, after the current one's NUL.
    void next() { start_ = used_ = used_ + 1; }
    // Appends to the current string.
    void add(const char* format, ...) __attribute__((format(printf, 2, 3)));

private:
    char* buffer_;
    size_t capacity_, used_ = 0, start_ = 0;
};

void Preamble::add(const char* format, ...) {
    va_list args;
    va_start(args, format);
    const int written = std::vsnprintf(buffer_ + used_, capacity_ - used_, format, args);
    va_end(args);
    if (written > 0) used_ += size_t(written);
}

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

VariantName variant_name(VariantKey key) {
    VariantName name{};
    size_t used = 0;
    for (const VariantFeature& f : kVariantFeatures) {
        if (!(key & f.bit)) continue;
        if (used) name.text[used++] = '+';
        std::memcpy(name.text + used, f.short_name, length(f.short_name));
        used += length(f.short_name);
    }
    if (!used) std::memcpy(name.text, "base", sizeof "base");
    return name;
}

namespace {

// Depth first over the table's rows, in order: a row's bit joins only when
// what it requires is in already and nothing in excludes it. Every row's
// requirements come earlier in the table (Variants.RequirementsComeFirst), so
// this walks valid keys only, not all 2^N subsets (2^26 cost every test
// process most of a second). False when `keys` cannot grow.
bool add_variants(int row, VariantKey key, VariantKey excluded, HostVector<VariantKey>* keys) {
    if (row == kVariantFeatureCount) return !is_valid_variant(key) || keys->push_back(key);
    if (!add_variants(row + 1, key, excluded, keys)) return false;
    const VariantFeature& f = kVariantFeatures[row];
    const bool joins = !(excluded & f.bit) && !(key & f.excludes) && (key & f.requires) == f.requires &&
                       (!f.requires_any || (key & f.requires_any));
    return !joins || add_variants(row + 1, key | f.bit, excluded | f.excludes, keys);
}

}  // namespace

HostVector<VariantKey> all_variants(const HostAllocator& allocator) {
    HostVector<VariantKey> keys(allocator);
    if (!add_variants(0, 0, 0, &keys)) return HostVector<VariantKey>(allocator);
    std::sort(keys.begin(), keys.end(), std::greater<VariantKey>());  // the largest first, as ever
    return keys;
}

VariantKey stage_key(VariantKey key, ShaderStage stage) {
    VariantKey bits = 0;
    for (const VariantFeature& f : kVariantFeatures)
        if (stage == ShaderStage::kVertex ? f.vertex_stage : f.fragment_stage) bits |= f.bit;
    return key & bits;
}

FileList stage_files(ShaderStage stage) {
    if (stage == ShaderStage::kVertex) return {kVertexFiles, std::size(kVertexFiles)};
    return {kFragmentFiles, std::size(kFragmentFiles)};
}

StageSource::StageSource(VariantKey key, ShaderStage stage) {
    static_assert(longest_preamble() <= sizeof preamble_, "the preamble is never cut");
    static_assert(std::size(kFragmentFiles) <= kMaxFiles && std::size(kVertexFiles) <= kMaxFiles, "strings_ fits");
    Preamble text(preamble_, sizeof preamble_);
    // The module's own surface shaders run highp; mediump behaviour is held
    // to its bounds by the fp16 emulation of the stability tests.
    text.add("%s", kVersionLines);
    // lc_blocks.glsl declares each block only in the stages that read it.
    text.add("#define LC_%s_STAGE 1\n", stage == ShaderStage::kVertex ? "VERTEX" : "FRAGMENT");
    for (const VariantFeature& f : kVariantFeatures)
        if (stage_key(key, stage) & f.bit) text.add("#define %s 1\n", f.define);
    // Each file starts with "#line 1 N", so a driver's "N:line" in an info
    // log names file N of this list (1-based).
    const FileList files = stage_files(stage);
    for (size_t i = 0; i < files.size(); ++i) text.add("// source string %zu: %s\n", i + 1, files.names[i]);
    add(text.start());
    for (size_t i = 0; i < files.size(); ++i) {
        text.next();
        text.add("#line 1 %zu\n", i + 1);
        add(text.start());
        add(embedded_shader(files.names[i]));
    }
}

const FixedPassInfo kFixedPasses[kFixedPassCount] = {
    {"shadow depth", "shadow_depth.vert", "shadow_depth.frag"},
    {"filter lobe", "filter_lobe.vert", "filter_lobe.frag"},
    {"back faces", "back_faces.vert", "back_faces.frag"},
};

StageSource::StageSource(FixedPass pass, ShaderStage stage) {
    add("#version 300 es\nprecision highp float;\n");
    const FixedPassInfo& info = fixed_pass(pass);
    add(embedded_shader(stage == ShaderStage::kVertex ? info.vertex_file : info.fragment_file));
}

HostString StageSource::text(const HostAllocator& allocator) const {
    HostString joined(allocator);
    for (int i = 0; i < count_; ++i)
        if (!joined.append(strings_[i])) return HostString(allocator);
    return joined;
}

HostString variant_source(VariantKey key, ShaderStage stage, const HostAllocator& allocator) {
    return StageSource(key, stage).text(allocator);
}

}  // namespace lc::detail
