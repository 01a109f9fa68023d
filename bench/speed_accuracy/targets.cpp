#include "targets.h"

namespace lc_bench {

// Rows a goal names but no group measures yet are reported as "not measured
// yet": the OBB and blending rows (issue 14) belong in the output-resolution
// group (scaling.cpp), timed in the same rounds as the infinite cubemap,
// with the technique names below and settings starting "output=1024 ".
const std::vector<Goal>& goals() {
    static const std::vector<Goal> table = {
        {GoalKind::kRatio,
         "scaling_resolution",
         {"local_box", "output=1024 "},
         {"infinite", "output=1024 "},
         1.10,
         0.0,
         "Box correction at most 1.10x the infinite cubemap at 1024^2 output"},
        {GoalKind::kRatio,
         "scaling_resolution",
         {"local_obb", "output=1024 "},
         {"infinite", "output=1024 "},
         1.15,
         0.0,
         "Oriented-box correction at most 1.15x the infinite cubemap at 1024^2 output"},
        {GoalKind::kRatio,
         "scaling_resolution",
         {"blend_4probes", "output=1024 "},
         {"infinite", "output=1024 "},
         2.0,
         0.0,
         "Four box probes blended per pixel at most 2.0x the infinite cubemap at 1024^2 output"},
        // The candidate is the first cubemap_soft row of the shadow group;
        // both maps are re-rendered every frame (a moving light).
        {GoalKind::kRatio,
         "shadows",
         {"cubemap_soft", ""},
         {"shadow_map", "map=1024 pcf=16"},
         0.5,
         kNoWorseThanBaseline,
         "Cubemap soft shadows at most 0.5x a 1024^2 shadow map with PCF 16, at an error no worse"},
        {GoalKind::kRatio,
         "shadows",
         {"cubemap_soft", ""},
         {"shadow_map", "map=1024 pcf=4"},
         0.75,
         kNoWorseThanBaseline,
         "Cubemap soft shadows at most 0.75x a 1024^2 shadow map with PCF 4, at an error no worse"},
        // Every per-vertex row is listed; the verdict is on the demo's meshes
        // (its floor's cell size, the sphere for its lathe pieces), each
        // against per fragment on the same mesh.
        {GoalKind::kPerVertex,
         "reflection",
         {"local_box per_vertex", ""},
         {"local_box", ""},
         0.0,
         2.0,
         "Per-vertex correction: mean error under 2/255 on the demo's meshes, or say where it breaks"},
    };
    return table;
}

}  // namespace lc_bench
