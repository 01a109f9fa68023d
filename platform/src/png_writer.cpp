#include <stb/stb_image_write.h>

#include "localcube/platform.h"

extern "C" int lc_platform_write_png(const char* path, uint32_t width, uint32_t height, const uint8_t* rgba8) {
    if (!path || !rgba8 || width == 0 || height == 0) return 0;
    return stbi_write_png(path, int(width), int(height), 4, rgba8, int(width * 4)) != 0;
}
