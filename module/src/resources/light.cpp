// Lights: the shadow map's GL objects.
#include "resources/light.h"

#include "gl/gl_state.h"
#include "gl/gl_texture.h"

namespace lc::detail {

lc_light_desc light_desc_defaults(const lc_light_desc& d) {
    lc_light_desc r = d;
    if (!r.label) r.label = "light";
    const bool black = r.color[0] == 0.0f && r.color[1] == 0.0f && r.color[2] == 0.0f;
    if (black && !(r.flags & LC_LIGHT_EXPLICIT_COLOR)) r.color[0] = r.color[1] = r.color[2] = 1.0f;
    if (r.intensity == 0.0f && !(r.flags & LC_LIGHT_EXPLICIT_INTENSITY)) r.intensity = 1.0f;
    if (r.shadow_map_taps == 0) r.shadow_map_taps = 4;
    if (r.shadow_map_bias == 0.0f && !(r.flags & LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS)) r.shadow_map_bias = 4.0f;
    if (r.shadow_map_slope_bias == 0.0f && !(r.flags & LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS))
        r.shadow_map_slope_bias = 2.0f;
    return r;
}

bool Light::upload(const GlApi& gl) {
    if (shadow_map_size == 0) return true;
    gl.GenTextures(1, &depth_texture);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, depth_texture);
    set_module_pixel_store(gl);  // no host unpack buffer to read the (absent) texels from
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, GLsizei(shadow_map_size), GLsizei(shadow_map_size), 0,
                  GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    // Hardware comparison; LINEAR makes each tap weigh 2x2 comparisons.
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.GenFramebuffers(1, &framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture, 0);
    const GLenum none = GL_NONE;
    gl.DrawBuffers(1, &none);  // depth only
    gl.ReadBuffer(GL_NONE);
    const bool complete = gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (drain_out_of_memory(gl) || !complete) {
        destroy_gl(gl);
        return false;
    }
    label_gl_object(gl, GL_TEXTURE, depth_texture, "shadow map of light", label.c_str());
    label_gl_object(gl, GL_FRAMEBUFFER, framebuffer, "shadow map pass of light", label.c_str());
    shadow_map_filled = false;
    return true;
}

void Light::destroy_gl(const GlApi& gl) {
    if (framebuffer) gl.DeleteFramebuffers(1, &framebuffer);
    if (depth_texture) gl.DeleteTextures(1, &depth_texture);
    forget_gl();
}

}  // namespace lc::detail
