// --measure: the speed/accuracy trade of the module's knobs on the user's own
// scene. The same scene is traced with the Embree ground truth
// (tools/reference) and drawn by the module with each setting, timed
// round-robin against the infinite cubemap as the bench times its rows
// (tools/measure), and each setting's error against the truth measured. The
// rows go to summary.csv in the bench's columns, the Pareto plots are drawn
// from it, and the cheapest setting within the user's error budget is named.
#pragma once

#include <string>

#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "module_scene.h"
#include "scene.h"

namespace lc_gltf {

struct MeasureOptions {
    std::string out = "measure";  // summary.csv, summary.md and the plots go here
    uint32_t size = 256;          // output resolution of every row (square)
    double budget = 2.0;          // the error budget: mean error, 0-255 units
    bool quick = false;           // fewer knobs, rounds and repeats (the test command's run)
    int glossy_samples = 128;     // reflected directions a pixel of the glossy truth averages
    int light_samples = 128;      // samples of a sphere light's disc in the shadow truth
    std::string command;          // the command line, for the report's title
};

// Measures `scene` seen by `camera` through `module` (created with the same
// scene and light), with `light` (or none: no shadow rows), into
// options.out. Prints the table and the recommendations on stdout and
// progress on stderr. Returns 0, or 1 after one line on stderr.
int measure(lc_platform* platform, ModuleScene& module, const Scene& scene, const Camera& camera, const Light* light,
            const MeasureOptions& options);

}  // namespace lc_gltf
