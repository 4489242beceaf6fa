#version 330 core
// glcompat fixed-function fragment stage.  The generator puts one #define per key field here:
//@DEFINES

#if SHADE_FLAT
flat in vec4 v_color;
#else
in vec4 v_color;
#endif

#if LINE_STIPPLE
flat in vec4 v_stipple;
flat in vec2 v_stipple_end;

// Which pixel of the segment this fragment is, counted along the major axis from the start.  Mesa
// stipples by cutting the line into one-pixel pieces and rasterizing each with the diamond-exit
// rule, so a fragment belongs to the piece in which the line leaves its pixel's diamond.
int stipple_index() {
    vec2 start = v_stipple.yz;
    vec2 d = v_stipple_end - start;
    vec2 p = gl_FragCoord.xy - start;
    if (abs(d.y) > abs(d.x)) { d = d.yx; p = p.yx; }
    float dir = d.x < 0.0 ? -1.0 : 1.0;
    float u = p.x * dir;                        // along the travel direction
    float m = d.y / max(abs(d.x), 1e-20);       // minor-axis slope per major-axis pixel
    float e = m * u - p.y;                      // the line's offset from the centre at u
    float exit_u = (0.5 - e) / (1.0 + m);       // leaves through the diamond's upper half
    if (e + m * exit_u < 0.0)
        exit_u = (0.5 + e) / (1.0 - m);         // ... or through its lower half
    return int(floor(u + exit_u));
}
uniform int u_stipple_factor;
uniform int u_stipple_pattern;
#endif

out vec4 f_color;

void main() {
#if LINE_STIPPLE
    // GL 1.x: fragment s of a line is drawn when bit (s / factor) mod 16 of the pattern is set.
    int s = int(v_stipple.x) + stipple_index();
    if (((u_stipple_pattern >> ((s / u_stipple_factor) & 15)) & 1) == 0)
        discard;
#endif
    f_color = v_color;
}
