// Gases (section 9.11): the GLSL twins of glcompat/techniques/gas.py; needs noise.glsl, its
// uniforms and the generated turbulence_octaves (noise.py's turbulence_glsl) before it.

uniform float gas_max_density;    // the chapter's parms[1]
uniform float gas_exponent;       // parms[2]
uniform float gas_frequency;      // noise cells across the unit cube
uniform ivec3 gas_offset_cell;    // origin - velocity * time, reduced modulo the noise's period in
uniform vec3 gas_offset_frac;     // float64 and split, so that a long animation keeps its fraction
uniform vec3 gas_center;
uniform float gas_radius;
uniform vec3 gas_base;
uniform float gas_height;
uniform float gas_spread;

float gas_basic(vec3 p) {         // (turbulence * parms[1]) ^ parms[2]; no gas where the base is <= 0
    vec3 q = p * gas_frequency + gas_offset_frac;
    vec3 c = floor(q);
    float turb = turbulence_octaves(ivec3(c) + gas_offset_cell, q - c);
    float base = turb * gas_max_density;
    return base > 0.0 ? pow(base, gas_exponent) : 0.0;
}

float gas_sphere(vec3 p, vec3 center, float radius) {
    vec3 d = p - center;
    return clamp(1.0 - dot(d, d) / (radius * radius), 0.0, 1.0);
}

float gas_plume(vec3 p, vec3 base, float radius, float height, float spread) {
    float h = (p.y - base.y) / height;
    float r = radius * (1.0 + spread * clamp(h, 0.0, 1.0));
    vec2 d = p.xz - base.xz;
    float across = clamp(1.0 - dot(d, d) / (r * r), 0.0, 1.0);
    return (h >= 0.0 && h <= 1.0) ? across * (1.0 - h) : 0.0;
}
