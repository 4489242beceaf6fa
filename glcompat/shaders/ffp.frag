#version 330 core
// glcompat fixed-function fragment stage.  The generator puts one #define per key field here:
//@DEFINES

#if SHADE_FLAT
flat in vec4 v_color;
#else
in vec4 v_color;
#endif

#if LINE_STIPPLE
noperspective in float v_stipple;
uniform int u_stipple_factor;
uniform int u_stipple_pattern;
#endif

out vec4 f_color;

void main() {
#if LINE_STIPPLE
    // GL 1.x: fragment s of a line is drawn when bit (s / factor) mod 16 of the pattern is set.
    int s = int(floor(v_stipple));
    if (((u_stipple_pattern >> ((s / u_stipple_factor) & 15)) & 1) == 0)
        discard;
#endif
    f_color = v_color;
}
