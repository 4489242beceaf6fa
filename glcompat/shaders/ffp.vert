#version 330 core
// glcompat fixed-function vertex stage.  The generator puts one #define per key field here:
//@DEFINES
// Every feature below is an #if on those constants, so a disabled feature costs nothing.

in vec4 a_position;
in vec4 a_color;
in vec3 a_normal;
in vec4 a_texcoord0;

uniform mat4 u_mvp;

#if SHADE_FLAT
flat out vec4 v_color;
#else
out vec4 v_color;
#endif

#if PRIM == PRIM_POINTS
uniform float u_point_size;
#endif

#if LINE_STIPPLE
in vec4 a_stipple;       // per segment: counter at its start, window x0, y0
in vec4 a_stipple_end;   // per segment: window x1, y1
flat out vec4 v_stipple;
flat out vec2 v_stipple_end;
#endif

void main() {
    gl_Position = u_mvp * a_position;
    // GL 1.x clamps the primary colour to [0, 1] before rasterization.
    v_color = clamp(a_color, 0.0, 1.0);
#if PRIM == PRIM_POINTS
    gl_PointSize = u_point_size;
#endif
#if LINE_STIPPLE
    v_stipple = a_stipple;
    v_stipple_end = a_stipple_end.xy;
#endif
}
