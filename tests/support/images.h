// Image comparison for GL tests, in 0-255 units, plus the small scenes the
// tests draw (a sphere, a cubemap whose texels encode their own direction).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "measure/image_error.h"

namespace lc_test {

// The image and its error against a truth: one implementation, shared with
// the bench and the scene tool (tools/measure/image_error.h).
using lc_measure::compare_rgb;
using lc_measure::erode;
using lc_measure::ImageError;
using lc_measure::RgbaImage;

std::string describe(const ImageError& e);

// The pixels of `mask` none of whose four neighbours differs from it in
// `truth` by more than `step` (0-255) in any channel: away from the truth's
// hard edges, where a pixel's worth of rasterization or texel placement
// decides between the two sides (the image border is left out).
std::vector<uint8_t> away_from_edges(const RgbaImage& truth, const std::vector<uint8_t>& mask, int step);

// The largest RGB difference between two images, in 0-255 units (255 if their sizes differ).
int largest_difference(const RgbaImage& a, const RgbaImage& b);

// How many pixels differ in any of R, G and B.
size_t differing_pixels(const RgbaImage& a, const RgbaImage& b);

// Writes <test-output>/<name>.actual.png, .expected.png and .diff.png (x4 gain),
// returns the folder, for a failing image test.
std::string write_failure_images(const std::string& name, const RgbaImage& actual, const RgbaImage& expected);

// The world-space direction of the centre of texel (x, y) of a GL cubemap
// face (x along s, y along t; row 0 is the first row glTexImage2D takes).
glm::vec3 cube_texel_direction(int face, int x, int y, int size);

// The colour a direction is encoded as: 0.5 + 0.5 * normalize(d).
glm::vec3 direction_color(glm::vec3 d);

// Six RGBA8 faces where every texel holds direction_color of its own direction.
std::vector<std::vector<uint8_t>> direction_cubemap_faces(int size);

// A unit UV sphere around the origin (normals = positions), counter-clockwise outside.
struct SphereMesh {
    std::vector<float> positions;
    std::vector<uint32_t> indices;
};
SphereMesh make_sphere(int rings, int segments);

}  // namespace lc_test
