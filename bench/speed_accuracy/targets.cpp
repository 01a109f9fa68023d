#include "targets.h"

namespace lc_bench {

const std::vector<Goal>& goals() {
    static const std::vector<Goal> table = {
        {"scaling_resolution",
         {"local_box", "output=1024 "},
         {"infinite", "output=1024 "},
         1.10,
         0.0,
         "Local correction at most 1.10x the infinite cubemap at 1024^2 output"},
        {"shadows",
         {"cubemap_soft", ""},
         {"shadow_map", "map=1024 pcf=4"},
         0.5,
         kNoWorseThanBaseline,
         "Cubemap soft shadows at most half the runtime shadow map of the same room, at an error no worse"},
        // Every per-vertex row is listed; the verdict is on the demo's meshes
        // (its floor's cell size, the sphere for its lathe pieces), each
        // against per fragment on the same mesh.
        {"reflection",
         {"local_box per_vertex", ""},
         {"local_box", ""},
         0.0,
         2.0,
         "Per-vertex correction: mean error under 2/255 on the demo's meshes, or say where it breaks"},
    };
    return table;
}

}  // namespace lc_bench
