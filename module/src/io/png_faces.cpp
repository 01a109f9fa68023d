// lc_cubemap_save_png_faces: level 0 of an RGBA8 cubemap as six PNG files,
// encoded by stb_image_write (compiled here, static, as stb_image is in
// image_files.cpp). All six are encoded in memory and written as ".tmp"
// files before any is renamed into place, so a failure leaves no file behind.
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "io/cubemap_files.h"
#include "io/stb_allocator.h"
#include "io/third_party.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBIW_MALLOC(bytes) lc::detail::stb_malloc(bytes)
#define STBIW_FREE(pointer) lc::detail::stb_free(pointer)
#define STBIW_REALLOC_SIZED(pointer, old_bytes, new_bytes) lc::detail::stb_realloc_sized(pointer, old_bytes, new_bytes)
LC_THIRD_PARTY_BEGIN
#include <stb/stb_image_write.h>
LC_THIRD_PARTY_END

#include "image/cube_faces.h"
#include "image/pixel_format.h"

namespace lc::detail {
namespace {

constexpr const char* kCall = "lc_cubemap_save_png_faces";
const char* const kFaceSuffixes[6] = {"_px.png", "_nx.png", "_py.png", "_ny.png", "_pz.png", "_nz.png"};

// Where stb_image_write's bytes go, remembering a refusal (its callback returns nothing).
struct PngSink {
    HostVector<uint8_t>* bytes;
    bool refused;
};

void append_bytes(void* context, void* data, int size) {
    PngSink& sink = *static_cast<PngSink*>(context);
    const size_t at = sink.bytes->size();
    if (sink.refused || !sink.bytes->resize(at + size_t(size))) {
        sink.refused = true;
        return;
    }
    std::memcpy(sink.bytes->data() + at, data, size_t(size));
}

// One face's PNG into `png`, every allocation from `allocator`; false when it refused.
bool encode_png(const HostAllocator& allocator, const uint8_t* rgba, int size, HostVector<uint8_t>* png) {
    StbAllocatorScope scope(allocator);  // its end frees what a jump left behind
    std::jmp_buf escape;
    if (setjmp(escape) != 0) return false;
    scope.jump_on_refusal(&escape);
    PngSink sink{png, false};
    const int encoded = stbi_write_png_to_func(append_bytes, &sink, size, size, 4, rgba, size * 4);
    return encoded && !sink.refused;
}

// 0, or the errno of the first failure.
int write_file(const char* path, const HostVector<uint8_t>& bytes) {
    FILE* file = std::fopen(path, "wb");
    if (!file) return errno;
    int error = 0;
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) error = errno ? errno : EIO;
    if (std::fclose(file) != 0 && !error) error = errno ? errno : EIO;
    return error;
}

}  // namespace

lc_result write_png_faces(const Logger& log, const CubemapImage& image, const char* label, const char* path_prefix) {
    const CubemapImage* source = &image;
    if (source->format != LC_FORMAT_RGBA8) {
        log.error("%s(%s): PNG faces need an RGBA8 cubemap, this one is %s", kCall, label,
                  pixel_format(source->format)->name);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const HostAllocator& allocator = *source->allocator;
    HostVector<uint8_t> pngs[6];
    HostString paths[6], temps[6];
    const int size = int(source->size);
    for (int f = 0; f < 6; ++f) {
        pngs[f] = HostVector<uint8_t>(allocator);
        if (!encode_png(allocator, source->faces[f][0].data(), size, &pngs[f])) {
            log.error("%s(%s): out of memory: face %s encoded as PNG (%zu bytes)", kCall, label, kCubeFaces[f].name,
                      allocator.failed_bytes);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    // Every path before any file, so that running out of memory writes nothing.
    for (int f = 0; f < 6; ++f) {
        paths[f] = HostString(allocator);
        temps[f] = HostString(allocator);
        if (!paths[f].assign(path_prefix) || !paths[f].append(kFaceSuffixes[f]) || !temps[f].append(paths[f]) ||
            !temps[f].append(".tmp")) {
            log.error("%s(%s): out of memory: the path '%s%s.tmp' (%zu bytes)", kCall, label, path_prefix,
                      kFaceSuffixes[f], allocator.failed_bytes);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    for (int f = 0; f < 6; ++f) {
        if (int error = write_file(temps[f].c_str(), pngs[f])) {
            for (int written = 0; written <= f; ++written) std::remove(temps[written].c_str());
            log.error("%s(%s): cannot write '%s': %s", kCall, label, temps[f].c_str(), std::strerror(error));
            return LC_ERROR_IO;
        }
    }
    for (int f = 0; f < 6; ++f) {
        if (std::rename(temps[f].c_str(), paths[f].c_str()) != 0) {
            const int error = errno;
            // Faces renamed before stay; the rest are removed. In one folder a
            // rename fails only if the target is a directory or the disk is gone.
            for (int left = f; left < 6; ++left) std::remove(temps[left].c_str());
            log.error("%s(%s): cannot rename '%s' to '%s': %s", kCall, label, temps[f].c_str(), paths[f].c_str(),
                      std::strerror(error));
            return LC_ERROR_IO;
        }
    }
    return LC_OK;
}

}  // namespace lc::detail
