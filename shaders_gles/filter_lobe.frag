// LC_MIPS_FILTERED on the GPU: one texel of level L of one face is the mean
// of level L - 1 around its direction, weighted by a Gaussian lobe on the
// sphere times each source texel's solid angle. The same gather as the CPU
// filter (image/filtered_mips.cpp): over each face the lobe reaches, the
// texel rectangle that holds the lobe's cone, each texel's centre direction
// and its exact solid angle, the weight exp(-angle^2 / (2 sigma^2)).
//
// Everything runs highp: chords between neighbouring unit directions
// (|a - b|^2 ~ 1e-5 at 512^2) and differences of corner solid angles are
// far below mediump's 1e-3 relative precision.

// Level L - 1 alone (its base and max level), NEAREST: a tap at a texel
// centre reads that texel. highp, since a sampler defaults to lowp.
uniform highp samplerCube u_source;
uniform vec3 u_faces[18];   // each face's n, u, v (image/cube_faces.h)
uniform int u_target_face;  // the face being rendered
uniform float u_target_size;
uniform int u_source_size;
uniform float u_sigma;   // the step's lobe width, radians
uniform float u_radius;  // where the lobe is cut: min(3 sigma, pi)

out vec4 o_color;

const float kPi = 3.14159265358979;
const float kQuarter = 0.25 * kPi;       // x/z = +-1: a face's edges
const float kFaceCornerAngle = 0.9553166;  // acos(1/sqrt(3)): a face corner from its normal

// The solid angle of the part of a face plane z = 1 between (0, 0) and p.
float corner_solid_angle(vec2 p) {
    return atan(p.x * p.y, sqrt(dot(p, p) + 1.0));
}

// The range of x/z within [-1, 1] over the directions within the lobe's
// radius (< pi/2) of a direction whose components along a face axis and
// the face normal are `a_axis` and `a_normal`; false when it misses the face.
bool cone_extent(float a_axis, float a_normal, float sin_radius, out vec2 range) {
    range = vec2(-1.0, 1.0);
    float rho = sqrt(a_axis * a_axis + a_normal * a_normal);
    if (sin_radius >= rho) return true;  // the cone holds the other axis: every x/z
    float centre = atan(a_axis, a_normal), half_width = asin(sin_radius / rho);
    float phi0 = centre - half_width, phi1 = centre + half_width;
    if (phi1 < -kQuarter || phi0 > kQuarter) return false;  // wrapped parts lie beyond +-pi/2
    if (phi0 > -kQuarter) range.x = tan(phi0);
    if (phi1 < kQuarter) range.y = tan(phi1);
    return true;
}

// The source texels (x0, x1, y0, y1) of face f whose centres can lie within
// the lobe around `dir`; false when the lobe misses the face.
bool lobe_rect(vec3 dir, int f, float sin_radius, float face_reach_cos, out ivec4 rect) {
    int n = u_source_size;
    rect = ivec4(0, n - 1, 0, n - 1);
    if (u_radius >= 0.5 * kPi) return true;  // cone_extent needs a cone within a hemisphere
    float a_normal = dot(dir, u_faces[3 * f]);
    if (a_normal < face_reach_cos) return false;
    vec2 s, t;
    if (!cone_extent(dot(dir, u_faces[3 * f + 1]), a_normal, sin_radius, s)) return false;
    if (!cone_extent(dot(dir, u_faces[3 * f + 2]), a_normal, sin_radius, t)) return false;
    // Texel i's centre is at 2 (i + 0.5) / n - 1; the slack keeps centres on
    // the boundary, which the weight then judges exactly.
    const float kSlack = 1e-4;
    float half_n = 0.5 * float(n);
    ivec2 first = max(ivec2(ceil((vec2(s.x, t.x) - kSlack + 1.0) * half_n - 0.5)), ivec2(0));
    ivec2 last = min(ivec2(floor((vec2(s.y, t.y) + kSlack + 1.0) * half_n - 0.5)), ivec2(n - 1));
    rect = ivec4(first.x, last.x, first.y, last.y);
    return first.x <= last.x && first.y <= last.y;
}

void main() {
    int target = 3 * u_target_face;
    vec2 st = gl_FragCoord.xy * (2.0 / u_target_size) - 1.0;
    vec3 dir = normalize(u_faces[target] + st.x * u_faces[target + 1] + st.y * u_faces[target + 2]);

    float sin_radius = sin(u_radius);
    float face_reach_cos = cos(min(u_radius + kFaceCornerAngle, kPi));
    float max_chord2 = 2.0 - 2.0 * cos(u_radius);
    float inverse_two_sigma2 = 1.0 / (2.0 * u_sigma * u_sigma);
    float texel = 2.0 / float(u_source_size);

    vec4 sum = vec4(0.0);
    float weight_sum = 0.0;
    // Bounded: at most six faces, each rectangle within its face's texels.
    for (int f = 0; f < 6; ++f) {
        ivec4 r;
        if (!lobe_rect(dir, f, sin_radius, face_reach_cos, r)) continue;
        vec3 n = u_faces[3 * f], u = u_faces[3 * f + 1], v = u_faces[3 * f + 2];
        for (int y = r.z; y <= r.w; ++y) {
            float t0 = float(y) * texel - 1.0, t1 = float(y + 1) * texel - 1.0;
            // A texel's solid angle from its four corners; each column of
            // corners is shared with the next texel of the row.
            float left0 = corner_solid_angle(vec2(float(r.x) * texel - 1.0, t0));
            float left1 = corner_solid_angle(vec2(float(r.x) * texel - 1.0, t1));
            for (int x = r.x; x <= r.y; ++x) {
                float s0 = float(x) * texel - 1.0, s1 = float(x + 1) * texel - 1.0;
                float right0 = corner_solid_angle(vec2(s1, t0)), right1 = corner_solid_angle(vec2(s1, t1));
                float solid_angle = right1 - left1 - right0 + left0;
                left0 = right0;
                left1 = right1;
                vec3 centre = normalize(n + 0.5 * (s0 + s1) * u + 0.5 * (t0 + t1) * v);
                vec3 chord = dir - centre;
                float chord2 = dot(chord, chord);
                if (chord2 > max_chord2) continue;
                // The angle from the chord: acos(dot) loses its precision near 1.
                float angle = 2.0 * asin(min(0.5 * sqrt(chord2), 1.0));
                float w = exp(-angle * angle * inverse_two_sigma2) * solid_angle;
                sum += w * textureLod(u_source, centre, 0.0);
                weight_sum += w;
            }
        }
    }
    // The nearest source texels are well inside the lobe, so weight_sum > 0.
    o_color = weight_sum > 0.0 ? sum / weight_sum : sum;
}
