// The ray marcher of section 9.10 (Ebert and Parent's model): the GLSL twin of
// glcompat/techniques/volume.py's float64 reference; see that module for the model.  Needs
// float density(vec3 p) on the unit cube before it, and the #defines VOL_LIGHTS (0..4),
// VOL_SHADOWS (0 none, 1 rays, 2 table), VOL_QUADRATURE (0 riemann, 1 exact), VOL_PHASE (0 none,
// 1 isotropic, 2 rayleigh, 3 Henyey-Greenstein) and VOL_MAX_STEPS.

uniform vec3 vol_lo;              // the world box mapped to the unit cube
uniform vec3 vol_hi;
uniform vec3 vol_support_lo;      // the world box outside which the density is 0 (a padded bound: the
uniform vec3 vol_support_hi;      // samples outside it are skipped, which changes no sum)
uniform float vol_tau;
uniform float vol_step;
uniform float vol_early_stop;
uniform float vol_ambient;
uniform float vol_g;
#if VOL_LIGHTS > 0
uniform vec4 vol_light_position[VOL_LIGHTS];   // GL's (x, y, z, w): w = 0 toward the light
uniform float vol_light_intensity[VOL_LIGHTS];
#endif
#if VOL_SHADOWS == 2
uniform sampler3D vol_shadow_table;            // the attenuation toward light k in component k
#endif

const float VOL_PI = 3.14159265358979;

vec3 vol_unit(vec3 x) { return (x - vol_lo) / (vol_hi - vol_lo); }

float vol_density(vec3 x) { return max(density(vol_unit(x)), 0.0); }

// Steps run in chunks of VOL_CHUNK: each chunk's terms are summed apart and added to the total once,
// so that a small term is added to a large total once a chunk, not once a step (over 1e5 steps a
// float32 running sum would drift by about 1e5 half-ulps).  Inside a chunk two view steps make one
// loop iteration: llvmpipe ends a fragment program after 65535 loop iterations in all (volume_gpu.py
// checks the settings against that); more copies of the density would cost seconds of compiling.
const int VOL_CHUNK = 64;

// [near, far] of the ray inside the box lo..hi (faces included), near >= 0; far <= near: a miss.
vec2 vol_clip_to(vec3 o, vec3 d, float far, vec3 lo, vec3 hi) {
    float enter = 0.0, leave = far;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return vec2(0.0, -1.0);
        } else {
            float t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
            enter = max(enter, min(t0, t1));
            leave = min(leave, max(t0, t1));
        }
    }
    return vec2(enter, leave);
}

vec2 vol_clip(vec3 o, vec3 d, float far) { return vol_clip_to(o, d, far, vol_lo, vol_hi); }

int vol_segments(vec2 span) {
    return span.y > span.x ? min(int(ceil((span.y - span.x) / vol_step)), VOL_MAX_STEPS) : 0;
}

// The steps [first, last) of a ray's n steps from span.x that can reach the density's support (a
// step of margin each side): the others sample a density of exactly 0, and skipping them leaves
// every chunk's sum as it is (a zero term adds nothing).
ivec2 vol_support_steps(vec3 o, vec3 d, vec2 span, int n) {
    vec2 inner = vol_clip_to(o, d, span.y, vol_support_lo, vol_support_hi);
    if (!(inner.y > inner.x) || n == 0) return ivec2(0, 0);
    int first = clamp(int(floor((inner.x - span.x) / vol_step)) - 1, 0, n);
    int last = clamp(int(ceil((inner.y - span.x) / vol_step)) + 1, 0, n);
    return ivec2(first, last);
}

// sum rho l from x along dir up to reach inside the box, midpoint samples (the shadow rays)
float vol_optical_depth(vec3 x, vec3 dir, float reach) {
    vec2 span = vol_clip(x, dir, reach);
    ivec2 steps = vol_support_steps(x, dir, span, vol_segments(span));
    float depth = 0.0;
    for (int c = steps.x - steps.x % VOL_CHUNK; c < steps.y; c += VOL_CHUNK) {   // (chunks as from step 0)
        float chunk = 0.0;
        for (int i = max(c, steps.x); i < min(c + VOL_CHUNK, steps.y); ++i) {
            float start = span.x + float(i) * vol_step;
            float len = clamp(span.y - start, 0.0, vol_step);
            chunk += vol_density(x + (start + 0.5 * len) * dir) * len;
        }
        depth += chunk;
    }
    return depth;
}

// (1 - exp(-x)) / x without the cancellation of 1 - exp(-x) near 0 (float32 has no expm1)
float vol_one_minus_exp_over(float x) {
    return x < 1e-3 ? 1.0 - x * (0.5 - x / 6.0) : (1.0 - exp(-x)) / x;
}

float vol_phase_value(float c) {
#if VOL_PHASE == 1
    return 1.0 / (4.0 * VOL_PI);
#elif VOL_PHASE == 2
    return 3.0 / (16.0 * VOL_PI) * (1.0 + c * c);
#elif VOL_PHASE == 3
    return (1.0 - vol_g * vol_g) / (4.0 * VOL_PI * pow(1.0 + vol_g * vol_g - 2.0 * vol_g * c, 1.5));
#else
    return 1.0;
#endif
}

#if VOL_LIGHTS > 0
vec3 vol_toward(int k, vec3 x) {
    vec4 p = vol_light_position[k];
    vec3 v = p.w == 0.0 ? p.xyz : p.xyz / p.w - x;
    float n = length(v);
    return n > 0.0 ? v / n : vec3(0.0);
}

float vol_reach(int k, vec3 x) {
    vec4 p = vol_light_position[k];
    return p.w == 0.0 ? 3.0e38 : length(p.xyz / p.w - x);
}

// the attenuation toward each light by shadow rays (what the shadow table holds)
vec4 vol_shadow_rays(vec3 x) {
    vec4 attenuation = vec4(1.0);
    for (int k = 0; k < VOL_LIGHTS; ++k)
        attenuation[k] = exp(-vol_tau * vol_optical_depth(x, vol_toward(k, x), vol_reach(k, x)));
    return attenuation;
}
#endif

float vol_illumination(vec3 x, vec3 d) {
    float total = vol_ambient;
#if VOL_LIGHTS > 0
#if VOL_SHADOWS == 2
    vec4 shadow = texture(vol_shadow_table, vol_unit(x));
#endif
    for (int k = 0; k < VOL_LIGHTS; ++k) {
        vec3 l = vol_toward(k, x);
        float received = vol_light_intensity[k] * vol_phase_value(dot(l, d));
#if VOL_SHADOWS == 1
        received *= exp(-vol_tau * vol_optical_depth(x, l, vol_reach(k, x)));
#elif VOL_SHADOWS == 2
        received *= shadow[k];
#endif
        total += received;
    }
#endif
    return total;
}

// Step i of a view ray (nothing once it has ended or stopped): adds to the chunk's (depth,
// brightness) and updates the transmittance t = exp(-tau D).
void vol_view_step(vec3 o, vec3 d, vec2 span, float j, float depth, int i, inout vec2 chunk, inout float t) {
    float start = span.x + float(i) * vol_step;      // u0 + i du, never u += du
    float len = clamp(span.y - start, 0.0, vol_step); // the last step clamped to the box
    if (len <= 0.0 || t < vol_early_stop) return;
    vec3 x = o + (start + j * len) * d;
    float rho = vol_density(x);
    if (rho <= 0.0) return;
    float w = rho * len;
#if VOL_QUADRATURE == 1
    w *= vol_one_minus_exp_over(vol_tau * rho * len);
#endif
    chunk += vec2(rho * len, t * vol_illumination(x, d) * w);
    t = exp(-vol_tau * (depth + chunk.x));
}

// (brightness, transmittance) along o + u d, u in [near, far], sample offset j in [0, 1)
vec2 vol_march(vec3 o, vec3 d, float near, float far, float j) {
    vec2 span = vec2(near, far);
    ivec2 steps = vol_support_steps(o, d, span, vol_segments(span));
    vec2 total = vec2(0.0);                               // (optical depth, brightness)
    float t = 1.0;
    for (int c = steps.x - steps.x % VOL_CHUNK; c < steps.y && t >= vol_early_stop; c += VOL_CHUNK) {
        vec2 chunk = vec2(0.0);
        // (pairs from an even step, as from step 0: a pair never straddles two chunks)
        for (int i = max(c, steps.x - steps.x % 2); i < min(c + VOL_CHUNK, steps.y) && t >= vol_early_stop; i += 2) {
            vol_view_step(o, d, span, j, total.x, i, chunk, t);
            vol_view_step(o, d, span, j, total.x, i + 1, chunk, t);
        }
        total += chunk;
    }
    return vec2(total.y, t);
}
