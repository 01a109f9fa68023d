// Environment cubemap lookups, shared by every surface variant. A host with
// its own material system may paste this file into its shaders.

// An infinite cubemap: the environment is taken to be infinitely far, so the
// direction is looked up as it is. Right only at the capture point; the
// local correction (a later variant) fixes that.
vec3 lc_environment_infinite(samplerCube environment, vec3 direction) {
    return texture(environment, direction).rgb;
}
