// Bump mapping (9.7) at glcompat's fragment_normal hook: Blinn's perturbed normal from a height
// texture, so the fixed-function lighting (glLight / glMaterial / glLightModel / glFog / glTexEnv)
// lights the bumped surface.  The surface's (u, v) come in on texture unit 0's coordinates, its
// partials P_u and P_v (object space) on units 1 and 2; the height map's derivatives are those of
// its bilinear interpolant, as glcompat.techniques.bump.HeightMap computes them in float64.
uniform sampler2D u_bump_height;   // GL_LUMINANCE16: stored heights in [0, 1]
uniform float u_bump_scale;        // height per stored unit
uniform int u_bump_repeat;         // 1: GL_REPEAT, 0: GL_CLAMP_TO_EDGE
uniform mat3 u_bump_modelview;     // object -> eye for the partials (tangent vectors)

ivec2 bump_texel(ivec2 i, ivec2 size) {
    return u_bump_repeat == 1 ? (i % size + size) % size : clamp(i, ivec2(0), size - 1);
}

// (d_u, d_v) of the bilinear interpolant at uv: the texel centres sit at (i + 0.5) / size
vec2 bump_slope(vec2 uv) {
    ivec2 size = textureSize(u_bump_height, 0);
    vec2 f = uv * vec2(size) - 0.5;
    vec2 cell = floor(f);
    vec2 w = f - cell;
    ivec2 a = ivec2(cell);
    float h00 = texelFetch(u_bump_height, bump_texel(a, size), 0).r;
    float h10 = texelFetch(u_bump_height, bump_texel(a + ivec2(1, 0), size), 0).r;
    float h01 = texelFetch(u_bump_height, bump_texel(a + ivec2(0, 1), size), 0).r;
    float h11 = texelFetch(u_bump_height, bump_texel(a + ivec2(1, 1), size), 0).r;
    vec2 per_unit = vec2(size) * u_bump_scale;
    if (u_bump_repeat == 0)   // constant beyond the edge texels' centres
        per_unit *= vec2(greaterThanEqual(f, vec2(0.0))) * vec2(lessThanEqual(f, vec2(size - 1)));
    return per_unit * vec2(mix(h10 - h00, h11 - h01, w.y), mix(h01 - h00, h11 - h10, w.x));
}

// N' = |P_u x P_v| n + s (d_u (n x P_v) - d_v (n x P_u)), in eye space, unit length; s = -1 where
// the UV layout is mirrored (P_u x P_v points against the surface's normal n)
vec3 bump_normal(vec3 n, vec2 uv, vec3 object_pu, vec3 object_pv) {
    vec3 pu = u_bump_modelview * object_pu;
    vec3 pv = u_bump_modelview * object_pv;
    vec2 slope = bump_slope(uv);
    vec3 base = cross(pu, pv);
    float s = dot(base, n) < 0.0 ? -1.0 : 1.0;
    vec3 bumped = length(base) * n + s * (slope.x * cross(n, pv) - slope.y * cross(n, pu));
    float along = dot(bumped, n);
    float size = length(bumped);
    if (along <= 1e-3 * size) {   // turned past the horizon: clamped just above it, as in float64
        vec3 tangent = bumped - along * n;
        bumped = 1e-3 * n + (dot(tangent, tangent) > 0.0 ? sqrt(1.0 - 1e-6) * normalize(tangent) : vec3(0.0));
    }
    return normalize(bumped);
}
