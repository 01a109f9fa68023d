// The correction in the host's own shaders: the GLSL library's text, and the
// values its functions take for one probe, computed as the module's draws
// compute them (render/proxy_shapes.cpp's rows; double until the last step).
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "math/finite.h"
#include "render/proxy_shapes.h"
#include "shaders/shader_library.h"
#include "shaders/uniform_blocks.h"

using namespace lc::detail;

static_assert(sizeof(lc_probe_shader_params) == 208 && offsetof(lc_probe_shader_params, camera) == 64 &&
                  offsetof(lc_probe_shader_params, proxy) == 80,
              "lc_probe_shader_params is the std140 block { mat4; vec4; lc_proxy; }");

extern "C" LC_API const char* lc_shader_library_source(void) { return host_library_source().c_str(); }

extern "C" LC_API lc_result lc_probe_get_shader_params(lc_context* ctx, lc_probe probe, const float model[16],
                                                       const float camera_position[3], lc_probe_shader_params* out) {
    const char* call = "lc_probe_get_shader_params";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!out || !camera_position) {
        ctx->log.error("%s: %s is NULL", call, out ? "camera_position" : "out");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Probe* p = lookup(ctx, ctx->probes, probe.id, call, "probe");
    if (!p) return LC_ERROR_INVALID_HANDLE;
    if ((model && !finite(model, 16)) || !finite(camera_position, 3)) {
        ctx->log.error("%s: model or camera_position holds NaN or inf", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    glm::dmat4 object(1.0);
    static const float kZero[16] = {};
    if (model && std::memcmp(model, kZero, sizeof kZero) != 0) object = glm::dmat4(glm::make_mat4(model));
    const ProxyShape& shape = proxy_shape(p->proxy);
    const ProbeSpace space = shape.space(*p);
    const glm::mat4 model_to_probe(space.world_to_probe * object);
    std::memcpy(out->model_to_probe, glm::value_ptr(model_to_probe), sizeof out->model_to_probe);
    const glm::dvec3 camera = space.to_probe(glm::dvec3(camera_position[0], camera_position[1], camera_position[2]));
    for (int i = 0; i < 3; ++i) out->camera[i] = float(camera[i]);
    out->camera[3] = 1.0f;
    shape.set_block(space, &out->proxy);
    return LC_OK;
}
