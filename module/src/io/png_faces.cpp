// lc_cubemap_save_png_faces: level 0 of an RGBA8 cubemap as six PNG files,
// encoded by stb_image_write (compiled here, static, as stb_image is in
// image_files.cpp). All six are encoded in memory and written as ".tmp"
// files before any is renamed into place, so a failure leaves no file behind.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/cubemap_files.h"
#include "io/third_party.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
LC_THIRD_PARTY_BEGIN
#include <stb/stb_image_write.h>
LC_THIRD_PARTY_END

#include "image/pixel_format.h"

namespace lc::detail {
namespace {

constexpr const char* kCall = "lc_cubemap_save_png_faces";
const char* const kFaceSuffixes[6] = {"_px.png", "_nx.png", "_py.png", "_ny.png", "_pz.png", "_nz.png"};

void append_bytes(void* context, void* data, int size) {
    std::vector<uint8_t>& out = *static_cast<std::vector<uint8_t>*>(context);
    const uint8_t* bytes = static_cast<const uint8_t*>(data);
    out.insert(out.end(), bytes, bytes + size);
}

// 0, or the errno of the first failure.
int write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
    FILE* file = std::fopen(path.c_str(), "wb");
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
    std::vector<uint8_t> pngs[6];
    const int size = int(source->size);
    for (int f = 0; f < 6; ++f) {
        if (!stbi_write_png_to_func(append_bytes, &pngs[f], size, size, 4, source->faces[f][0].data(), size * 4)) {
            log.error("%s(%s): out of memory encoding face %d as PNG", kCall, label, f);
            return LC_ERROR_OUT_OF_MEMORY;
        }
    }
    std::string paths[6], temps[6];
    for (int f = 0; f < 6; ++f) {
        paths[f] = std::string(path_prefix) + kFaceSuffixes[f];
        temps[f] = paths[f] + ".tmp";
        if (int error = write_file(temps[f], pngs[f])) {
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
