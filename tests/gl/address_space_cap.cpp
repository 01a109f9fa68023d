// A 16384^2 cubemap under a 2 GiB address-space cap (RLIMIT_AS), the case
// issue 15 found aborting with std::bad_alloc: lc_cubemap_create must return
// LC_ERROR_OUT_OF_MEMORY with one log line, before the GL driver sees any
// of it (no texture is generated or filled), and the context must go on
// working. A program of its own, not a gtest: the cap is for the whole
// process, and forking one that has started EGL is not safe. Run by ctest
// once per backend: address_space_cap <backend name>. Exit 0 = passed.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "localcube/localcube.h"
#include "localcube/platform.h"

namespace {

constexpr size_t kCap = size_t(2) << 30;  // 2 GiB
constexpr uint32_t kSize = LC_MAX_IMAGE_SIZE;

struct Log {
    std::vector<std::string> errors;
    static void callback(lc_log_level level, const char* message, void* user) {
        if (level == LC_LOG_ERROR) static_cast<Log*>(user)->errors.push_back(message);
    }
};

// The GL calls that would make or fill a texture, counted on their way to
// the driver: the refusal must come before any of them.
int g_texture_calls = 0;
lc_platform* g_platform = nullptr;
using GenTextures = void (*)(int, uint32_t*);
using TexImage2D = void (*)(uint32_t, int, int, int, int, int, uint32_t, uint32_t, const void*);
using TexStorage2D = void (*)(uint32_t, int, uint32_t, int, int);
GenTextures g_gen_textures;
TexImage2D g_tex_image_2d;
TexStorage2D g_tex_storage_2d;

void counting_gen_textures(int n, uint32_t* names) {
    ++g_texture_calls;
    g_gen_textures(n, names);
}
void counting_tex_image_2d(uint32_t target, int level, int internal, int w, int h, int border, uint32_t format,
                           uint32_t type, const void* pixels) {
    ++g_texture_calls;
    g_tex_image_2d(target, level, internal, w, h, border, format, type, pixels);
}
void counting_tex_storage_2d(uint32_t target, int levels, uint32_t internal, int w, int h) {
    ++g_texture_calls;
    g_tex_storage_2d(target, levels, internal, w, h);
}

lc_gl_proc counting_loader(void* user, const char* name) {
    lc_gl_proc real = lc_platform_get_proc_address(user, name);
    if (!real) return nullptr;
    if (std::strcmp(name, "glGenTextures") == 0) {
        g_gen_textures = reinterpret_cast<GenTextures>(real);
        return reinterpret_cast<lc_gl_proc>(&counting_gen_textures);
    }
    if (std::strcmp(name, "glTexImage2D") == 0) {
        g_tex_image_2d = reinterpret_cast<TexImage2D>(real);
        return reinterpret_cast<lc_gl_proc>(&counting_tex_image_2d);
    }
    if (std::strcmp(name, "glTexStorage2D") == 0) {
        g_tex_storage_2d = reinterpret_cast<TexStorage2D>(real);
        return reinterpret_cast<lc_gl_proc>(&counting_tex_storage_2d);
    }
    return real;
}

int fail(const char* why) {
    std::fprintf(stderr, "FAILED: %s\n", why);
    return 1;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define LC_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LC_UNDER_ASAN 1
#endif
#endif

int main(int argc, char** argv) {
    lc_platform_desc platform_desc{};
    if (argc != 2 || !lc_platform_backend_from_name(argv[1], &platform_desc.backend)) {
        std::fprintf(stderr, "usage: %s <egl-surfaceless|osmesa|...>\n", argv[0]);
        return 2;
    }
#ifdef LC_UNDER_ASAN
    // AddressSanitizer reserves terabytes of shadow memory at start: no
    // address-space cap leaves room for anything else. The main build runs it.
    std::printf("skipped: an address-space cap and AddressSanitizer's shadow memory exclude each other\n");
    return 77;
#endif
    const rlimit cap{kCap, kCap};
    if (setrlimit(RLIMIT_AS, &cap) != 0) return fail("setrlimit(RLIMIT_AS)");
    platform_desc.width = platform_desc.height = 16;
    char error[512] = "";
    g_platform = lc_platform_create(&platform_desc, error, sizeof error);
    if (!g_platform) {
        std::fprintf(stderr, "%s: cannot start under the cap: %s\n", argv[1], error);
        return std::getenv("CI") && std::strcmp(std::getenv("CI"), "true") == 0 ? 1 : 77;  // 77: skipped
    }
    Log log;
    lc_context_desc desc{};
    desc.get_proc_address = counting_loader;
    desc.loader_user = g_platform;
    desc.log = Log::callback;
    desc.log_user = &log;
    lc_context* ctx = nullptr;
    if (lc_context_create(&desc, &ctx) != LC_OK) return fail("lc_context_create");

    // The host's faces: one 1 GiB image for all six (what fits beside the
    // module under the cap); the module's copy of them cannot.
    const size_t face_bytes = size_t(kSize) * kSize * 4;
    uint8_t* face = static_cast<uint8_t*>(std::malloc(face_bytes));
    if (!face) return fail("the host's 1 GiB face does not fit under the cap; the test needs it");
    std::memset(face, 128, face_bytes);
    lc_cubemap_desc cube{};
    for (auto& f : cube.faces) f = lc_image{kSize, kSize, face};
    cube.label = "huge";
    lc_cubemap cubemap{1};
    g_texture_calls = 0;
    const lc_result r = lc_cubemap_create(ctx, &cube, &cubemap);
    std::printf("lc_cubemap_create of %ux%u faces under a %zu MiB cap: %s, %zu error line(s)%s%s, %d texture calls\n",
                kSize, kSize, kCap >> 20, lc_result_string(r), log.errors.size(), log.errors.empty() ? "" : ": ",
                log.errors.empty() ? "" : log.errors[0].c_str(), g_texture_calls);
    if (r != LC_ERROR_OUT_OF_MEMORY) return fail("not LC_ERROR_OUT_OF_MEMORY");
    if (cubemap.id != 0) return fail("*out is not {0}");
    if (log.errors.size() != 1 || log.errors[0].find("out of memory") == std::string::npos ||
        log.errors[0].find("bytes") == std::string::npos)
        return fail("not one line naming the size");
    if (g_texture_calls != 0) return fail("the GL driver was reached before the refusal");
    std::free(face);

    // The context goes on: a small cubemap is made as ever, and the count
    // sees its texture (the control: the counting loader does count).
    const uint8_t texel[4] = {10, 20, 30, 255};
    for (auto& f : cube.faces) f = lc_image{1, 1, texel};
    if (lc_cubemap_create(ctx, &cube, &cubemap) != LC_OK || cubemap.id == 0) return fail("a 1x1 cubemap afterwards");
    if (g_texture_calls == 0) return fail("the loader counted no texture call for the 1x1 cubemap");
    lc_cubemap_destroy(ctx, cubemap);
    lc_context_destroy(ctx);
    lc_platform_destroy(g_platform);
    std::printf("passed\n");
    return 0;
}
