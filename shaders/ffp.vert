#version 330 core
// glcompat fixed-function vertex stage.  The generator puts one #define per key field here:
//@DEFINES
// Every feature below is an #if on those constants, so a disabled feature costs nothing.

in vec4 a_position;
in vec4 a_color;
in vec3 a_normal;
in float a_fogcoord;

#if MATRIX_RUNS
// A draw of runs of vertices given under several modelviews (carried changes): each vertex's run,
// and each run's u_mvp as four texels (its columns) of a row -- the uniform a draw of its own has.
in float a_run;
uniform sampler2D u_run_mvps;
#else
uniform mat4 u_mvp;
#endif

#if NEEDS_EYE
uniform mat4 u_modelview;
#endif

#if SHADE_FLAT || CONSTANT_COLOR
#define VARYING flat out
#else
#define VARYING out
#endif

VARYING vec4 v_color;
#if LIGHTING && PER_FRAGMENT_LIGHTING
out vec3 v_eye;
out vec3 v_normal;
out vec4 v_material_color;
#elif LIGHTING
#if TWO_SIDE
VARYING vec4 v_back_color;
#endif
#if SEPARATE_SPECULAR
VARYING vec4 v_specular;
#if TWO_SIDE
VARYING vec4 v_back_specular;
#endif
#endif
#endif

#if FOG_MODE
out float v_fogcoord;
#endif

#if PRIM == PRIM_POINTS
uniform float u_point_size;   // as rasterized (whole pixels)
uniform vec2 u_viewport_size;
uniform float u_viewport_margin;   // GL's viewport is this much wider on every side
#endif

#if PRIM != PRIM_TRIANGLES
in float a_depth_offset;   // GL_POLYGON_OFFSET_LINE / _POINT of unfilled polygons, in NDC; else 0
#endif

#if LINE_STIPPLE
in vec4 a_stipple;       // per segment: counter at its start, window x0, y0
in vec4 a_stipple_end;   // per segment: window x1, y1
flat out vec4 v_stipple;
flat out vec2 v_stipple_end;
#endif

#if CLIP_PLANES
uniform vec4 u_clip_plane[6];   // eye space
#endif

//@TEXTURE_DECL

#if NEEDS_NORMAL
uniform mat3 u_normal_matrix;    // inverse transpose of the modelview's upper 3x3
uniform float u_rescale;
#endif

//@LIGHTING

//@HOOK_DECL

void main() {
#if MATRIX_RUNS
    int run = int(a_run);
    mat4 mvp = mat4(texelFetch(u_run_mvps, ivec2(0, run), 0), texelFetch(u_run_mvps, ivec2(1, run), 0),
                    texelFetch(u_run_mvps, ivec2(2, run), 0), texelFetch(u_run_mvps, ivec2(3, run), 0));
    gl_Position = mvp * a_position;
#else
    gl_Position = u_mvp * a_position;
#endif
#if PRIM != PRIM_TRIANGLES
    gl_Position.z += a_depth_offset * gl_Position.w;
#endif
#if NEEDS_EYE
    vec4 eye = u_modelview * a_position;
#endif
#if NEEDS_NORMAL
    vec3 n = u_normal_matrix * a_normal;
#if NORMALIZE
    n = normalize(n);
#elif RESCALE_NORMAL
    n *= u_rescale;
#endif
//@HOOK vertex_normal
    vec3 tn = n;
#endif
#if LIGHTING
#if PER_FRAGMENT_LIGHTING
    v_eye = eye.xyz;
    v_normal = n;
    v_material_color = a_color;
    v_color = vec4(0.0);
#else
    vec4 secondary;
    lit(eye.xyz, n, effective(u_front, CM_FRONT != 0, a_color), v_color, secondary);
#if SEPARATE_SPECULAR
    v_specular = secondary;
#endif
#if TWO_SIDE
    vec4 back_secondary;
    lit(eye.xyz, -n, effective(u_back, CM_BACK != 0, a_color), v_back_color, back_secondary);
#if SEPARATE_SPECULAR
    v_back_specular = back_secondary;
#endif
#endif
#endif
#else
    // GL 1.x clamps the primary colour to [0, 1] before rasterization.
    v_color = clamp(a_color, 0.0, 1.0);
#endif
#if FOG_MODE
#if FOG_FROM_COORD
    v_fogcoord = abs(a_fogcoord);   // Mesa takes the magnitude of an explicit coordinate too
#else
    v_fogcoord = abs(eye.z);   // Mesa's (and most drivers') eye-plane distance
#endif
#endif
#if CLIP_PLANES
    CLIP_DISTANCES
#endif
//@TEXTURE_MAIN
#if PRIM == PRIM_POINTS
    gl_PointSize = u_point_size;
    // GL 1.x's aliased points, as Mesa draws them: clipped by the point itself, then the square
    // about the pixel centre (odd sizes) or pixel corner (even sizes) nearest it.  The core profile
    // centres the square on the point, where its pixels tie when the point lies on a pixel's corner
    // (odd) or centre (even).  GL's viewport is wider by a margin, so that a square moved past the
    // view's edge (or drawn for a zero-sized viewport) is not clipped away: the view test is here.
    if (any(greaterThan(abs(gl_Position.xyz), vec3(gl_Position.w)))) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);   // outside the view volume: clipped
    } else {
        vec2 win = (gl_Position.xy / gl_Position.w * 0.5 + 0.5) * u_viewport_size;
        win = floor(win * 256.0 + 0.5) / 256.0;   // llvmpipe's 1/256-pixel snap comes first
        win = mod(u_point_size, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
        vec2 wide = u_viewport_size + 2.0 * u_viewport_margin;
        gl_Position.xy = ((win + u_viewport_margin) / wide * 2.0 - 1.0) * gl_Position.w;
    }
#endif
#if LINE_STIPPLE
    v_stipple = a_stipple;
    v_stipple_end = a_stipple_end.xy;
#endif
}
