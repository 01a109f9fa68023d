// LC_MIPS_FILTERED on the GPU: one texel of level L of one face is the mean
// of level L - 1 around its direction, weighted by a Gaussian lobe on the
// sphere times each source texel's solid angle. The same gather as the CPU
// filter (image/filtered_mips.cpp): over each face the lobe reaches, the
// texel rectangle that holds the lobe's cone, each texel's centre direction
// and solid angle, the weight exp(-angle^2 / (2 sigma^2)). What it saves
// per texel: the lobe is a cubic of the squared chord (no asin, one exp2),
// the solid angle the plane's density at the texel's centre (no atan), and
// the texels are read four at a time, by LINEAR taps.
//
// Everything runs highp: chords between neighbouring unit directions
// (|a - b|^2 ~ 1e-5 at 512^2) are far below mediump's 1e-3 relative precision.

// Level L - 1 alone (its base and max level), LINEAR: a tap between four
// texel centres of one face blends those four. highp, since a sampler
// defaults to lowp.
uniform highp samplerCube u_source;
uniform vec3 u_faces[18];   // each face's n, u, v (image/cube_faces.h)
uniform int u_target_face;  // the face being rendered
uniform float u_target_size;
uniform int u_source_size;
uniform float u_radius;      // where the lobe is cut: min(3 sigma, pi)
uniform float u_sin_radius;  // its sine,
uniform float u_max_chord2;  // and its squared chord 2 - 2 cos(radius)
uniform vec3 u_lobe;         // the lobe's exponent as a cubic of the squared chord (render/gpu_mips.cpp)

out vec4 o_color;

const float kPi = 3.14159265358979;

// The range of x/z within [-1, 1] over the directions within the lobe's
// radius (< pi/2) of a direction whose components along a face axis and
// the face normal are `a_axis` and `a_normal`; false when it misses the face.
// In the plane of the axis and the normal the cone spans the arc within
// asin(sin_radius / rho) of (a_axis, a_normal) (rho its length), which the
// face sees through the window within pi/4 of the normal; no trigonometry:
// the arc's ends are that vector turned both ways, scaled by rho.
bool cone_extent(float a_axis, float a_normal, float sin_radius, out vec2 range) {
    range = vec2(-1.0, 1.0);
    float rho2 = a_axis * a_axis + a_normal * a_normal;
    if (sin_radius * sin_radius >= rho2) return true;  // the cone holds the other axis: every x/z
    float k = sqrt(rho2 - sin_radius * sin_radius);        // rho cos(half the arc)
    // The arc meets the window when the vector is within half the arc plus
    // pi/4 of the normal: a_normal / rho >= cos(half arc + pi/4).
    if (sqrt(2.0) * a_normal < k - sin_radius) return false;
    vec2 lower = vec2(a_axis * k - a_normal * sin_radius, a_normal * k + a_axis * sin_radius);  // (axis, normal)
    vec2 upper = vec2(a_axis * k + a_normal * sin_radius, a_normal * k - a_axis * sin_radius);
    if (lower.x > -lower.y && lower.x <= lower.y) range.x = lower.x / lower.y;  // the end inside the window
    if (upper.x >= -upper.y && upper.x < upper.y) range.y = upper.x / upper.y;
    return true;
}

// False when the lobe around `dir` surely misses face f. Face f holds the
// directions nearer its normal than any other; some direction of the cone
// is nearer it than the target face's normal only if the cone reaches
// across the plane between the two. Cheap, and most targets keep their own
// face alone.
bool lobe_may_reach(vec3 dir, int f) {
    if (u_radius >= 0.5 * kPi) return true;
    vec3 towards = u_faces[3 * f] - u_faces[3 * u_target_face];  // 0 for the target's own face
    return dot(dir, towards) >= -length(towards) * u_sin_radius;
}

// The source texels (x0, x1, y0, y1) of face f whose centres can lie within
// the lobe around `dir`; false when the lobe misses the face.
bool lobe_rect(vec3 dir, int f, out ivec4 rect) {
    int n = u_source_size;
    rect = ivec4(0, n - 1, 0, n - 1);
    if (u_radius >= 0.5 * kPi) return true;  // cone_extent needs a cone within a hemisphere
    float a_normal = dot(dir, u_faces[3 * f]);
    vec2 s, t;
    if (!cone_extent(dot(dir, u_faces[3 * f + 1]), a_normal, u_sin_radius, s)) return false;
    if (!cone_extent(dot(dir, u_faces[3 * f + 2]), a_normal, u_sin_radius, t)) return false;
    // Texel i's centre is at 2 (i + 0.5) / n - 1; the slack keeps centres on
    // the boundary, which the weight then judges exactly.
    const float kSlack = 1e-4;
    float half_n = 0.5 * float(n);
    ivec2 first = max(ivec2(ceil((vec2(s.x, t.x) - kSlack + 1.0) * half_n - 0.5)), ivec2(0));
    ivec2 last = min(ivec2(floor((vec2(s.y, t.y) + kSlack + 1.0) * half_n - 0.5)), ivec2(n - 1));
    rect = ivec4(first.x, last.x, first.y, last.y);
    return first.x <= last.x && first.y <= last.y;
}

// The lobe's weight of the source texel centred at (s, t) on a face, `d`
// the target direction in that face's frame (along n, u, v):
// exp(-angle^2 / (2 sigma^2)) times the texel's solid angle, 0 beyond the
// cut. The solid angle is the plane's density at the centre,
// (1 + s^2 + t^2)^(-3/2), in units of the texel's area: against the exact
// one its error varies over a face by 0.03% at 64^2, 0.5% at 16^2, 5% at
// 4^2 (only the variation counts: the weights are normalised).
float texel_weight(vec3 d, float s, float t, float max_chord2, vec3 lobe) {
    float inverse_length = inversesqrt(1.0 + s * s + t * t);
    vec3 chord = d - vec3(1.0, s, t) * inverse_length;
    float chord2 = dot(chord, chord);
    float w = exp2(chord2 * (lobe.x + chord2 * (lobe.y + chord2 * lobe.z))) * inverse_length * inverse_length *
              inverse_length;
    return chord2 <= max_chord2 ? w : 0.0;
}

void main() {
    int target = 3 * u_target_face;
    vec2 st = gl_FragCoord.xy * (2.0 / u_target_size) - 1.0;
    vec3 dir = normalize(u_faces[target] + st.x * u_faces[target + 1] + st.y * u_faces[target + 2]);

    float texel = 2.0 / float(u_source_size);

    vec4 sum = vec4(0.0);
    float weight_sum = 0.0;
    // Bit g: the lobe may reach face target + g (mod 6). The loop below
    // stops after the last such face, so a target whose lobe stays on its
    // own face visits that face alone: a loop whose body no fragment runs
    // still costs a pass through it here.
    int faces_left = 0;
    for (int g = 0; g < 6; ++g) {
        int f = u_target_face + g;
        if (lobe_may_reach(dir, f < 6 ? f : f - 6)) faces_left |= 1 << g;
    }
    // Bounded: at most six faces, each rectangle within its face's texels.
    for (int g = 0; faces_left != 0; ++g, faces_left >>= 1) {
        int f = u_target_face + g;
        f = f < 6 ? f : f - 6;
        ivec4 r;
        if ((faces_left & 1) == 0 || !lobe_rect(dir, f, r)) continue;
        vec3 n = u_faces[3 * f], u = u_faces[3 * f + 1], v = u_faces[3 * f + 2];
        vec3 d = vec3(dot(dir, n), dot(dir, u), dot(dir, v));
        // The rectangle in blocks of 2 x 2 texels (the source size is even),
        // each read by one LINEAR tap: placed between the block's centres at
        // the fractions its weights give, the tap weighs each texel by a
        // product of those fractions, which for a lobe that is separable
        // across the block is each texel's own weight. Four texels a fetch.
        for (int y = r.z - (r.z & 1); y <= r.w; y += 2) {
            float t0 = (float(y) + 0.5) * texel - 1.0, t1 = t0 + texel;
            for (int x = r.x - (r.x & 1); x <= r.y; x += 2) {
                float s0 = (float(x) + 0.5) * texel - 1.0, s1 = s0 + texel;
                float w00 = texel_weight(d, s0, t0, u_max_chord2, u_lobe);
                float w10 = texel_weight(d, s1, t0, u_max_chord2, u_lobe);
                float w01 = texel_weight(d, s0, t1, u_max_chord2, u_lobe);
                float w11 = texel_weight(d, s1, t1, u_max_chord2, u_lobe);
                float w = w00 + w10 + w01 + w11;
                // A block wholly beyond the cut adds nothing, wherever it reads.
                vec2 fraction = vec2(w10 + w11, w01 + w11) / max(w, 1e-30);
                vec2 tap = vec2(s0, t0) + fraction * texel;
                sum += w * textureLod(u_source, n + tap.x * u + tap.y * v, 0.0);
                weight_sum += w;
            }
        }
    }
    // The nearest source texels are well inside the lobe, so weight_sum > 0.
    o_color = weight_sum > 0.0 ? sum / weight_sum : sum;
}
