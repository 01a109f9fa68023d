// Writes the image fuzzer's seeds into the folder given: tiny PNG (RGBA,
// grey, odd size), JPEG and Radiance HDR files made by stb_image_write, of
// the kinds lc_cubemap_load reads.
#include <cstdio>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

namespace {

// Texels that vary, so the encoders' filters and run lengths have work.
std::vector<unsigned char> pattern(int width, int height, int channels) {
    std::vector<unsigned char> pixels(size_t(width) * height * channels);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = (unsigned char)(i * 37 + i / 5);
    return pixels;
}

std::vector<float> hdr_pattern(int width, int height) {
    std::vector<float> pixels(size_t(width) * height * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = float(i % 7) * 0.75f;  // up to 4.5: above 1
    return pixels;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
        return 2;
    }
    const std::string folder = argv[1];
    auto path = [&](const char* name) { return (folder + "/" + name); };
    const bool ok = stbi_write_png(path("rgba_8x8.png").c_str(), 8, 8, 4, pattern(8, 8, 4).data(), 8 * 4) &&
                    stbi_write_png(path("grey_5x3.png").c_str(), 5, 3, 1, pattern(5, 3, 1).data(), 5) &&
                    stbi_write_png(path("cross_4x3.png").c_str(), 4, 3, 3, pattern(4, 3, 3).data(), 4 * 3) &&
                    stbi_write_jpg(path("rgb_16x16.jpg").c_str(), 16, 16, 3, pattern(16, 16, 3).data(), 80) &&
                    stbi_write_jpg(path("grey_8x8.jpg").c_str(), 8, 8, 1, pattern(8, 8, 1).data(), 50) &&
                    stbi_write_hdr(path("rgb_8x8.hdr").c_str(), 8, 8, 3, hdr_pattern(8, 8).data()) &&
                    stbi_write_hdr(path("rgb_3x4.hdr").c_str(), 3, 4, 3, hdr_pattern(3, 4).data());
    if (!ok) std::perror(folder.c_str());
    return ok ? 0 : 1;
}
