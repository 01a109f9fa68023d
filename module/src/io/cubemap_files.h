// Cubemap images as files: decoded face images and crosses, PNG faces and
// KTX 1.1. Each function logs one line, "<lc_* call>(<label>): why", through
// `log` when it fails, and returns the lc_result the call returns. Saves
// write temporary files and rename them, so a failure leaves nothing behind.
#pragma once

#include "core/log.h"
#include "image/cubemap_image.h"

namespace lc::detail {

// lc_cubemap_load: level 0 of six face files or one cross image (an RGBA8
// image, or RGBA16F if the files are HDR). `desc.layout` is valid.
lc_result read_image_files(const Logger& log, const lc_cubemap_file_desc& desc, const char* label, CubemapImage* out);

// lc_cubemap_save_png_faces: level 0 of an RGBA8 image as
// "<path_prefix>_px.png" ... "_nz.png".
lc_result write_png_faces(const Logger& log, const CubemapImage& image, const char* label, const char* path_prefix);

// lc_cubemap_save_ktx: the image as KTX 1.1, compressed to ASTC first if
// `desc.encoding` asks (`desc.path` is set and the encoding valid).
lc_result write_ktx_file(const Logger& log, const CubemapImage& image, const char* label, const lc_ktx_save_desc& desc);

// lc_cubemap_load_ktx: a KTX 1.1 cubemap file. `generate_mips` says the file
// asks the reader to build the chain (numberOfMipmapLevels 0).
lc_result read_ktx_file(const Logger& log, const char* path, const char* label, CubemapImage* out, bool* generate_mips);

}  // namespace lc::detail
