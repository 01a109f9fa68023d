// The six faces of a cubemap: one table of names and orientations, used by
// the filter, the bake's face cameras and every log line that names a face.
// Plain floats, so the GL-free and GLM-free parts (the KTX parser) can use it.
#pragma once

#include "localcube/localcube.h"

namespace lc::detail {

// Face f's texel at (s, t) in [-1, 1]^2 looks along n + s * u + t * v
// (OpenGL ES 3.0 table 3.21; row 0 of a face is t = -1). A camera that
// renders a face looks along n with v as its up vector, so that window
// pixel (x, y), y from the bottom as glReadPixels returns it, is texel (s, t).
struct CubeFace {
    const char* name;  // "+X", used in log lines
    float n[3], u[3], v[3];
};
inline constexpr CubeFace kCubeFaces[LC_FACE_COUNT] = {
    {"+X", {1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {"-X", {-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
    {"+Y", {0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {"-Y", {0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
    {"+Z", {0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {"-Z", {0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
};

}  // namespace lc::detail
