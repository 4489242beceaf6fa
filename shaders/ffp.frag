#version 330 core
// glcompat fixed-function fragment stage.  The generator puts one #define per key field here:
//@DEFINES

#if SHADE_FLAT || CONSTANT_COLOR
#define VARYING flat in
#else
#define VARYING in
#endif

VARYING vec4 v_color;
#if LIGHTING && PER_FRAGMENT_LIGHTING
in vec3 v_eye;
in vec3 v_normal;
in vec4 v_material_color;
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

//@LIGHTING

#if FOG_MODE
in float v_fogcoord;
uniform vec4 u_fog_color;
uniform vec3 u_fog_params;   // density, end, 1 / (end - start)
#endif

#if ALPHA_FUNC
uniform float u_alpha_ref;   // the reference in 8-bit steps, as Mesa compares
#endif

#if LINE_STIPPLE
flat in vec4 v_stipple;
flat in vec2 v_stipple_end;
uniform int u_stipple_factor;
uniform int u_stipple_pattern;
uniform float u_line_width;   // as rasterized (whole pixels)

// Which pixel of the segment this fragment is, counted along the major axis from the start.  Mesa
// stipples by cutting the line into one-pixel pieces and rasterizing each with the diamond-exit
// rule, so a fragment belongs to the piece in which the line leaves its pixel's diamond.  Wide
// pieces are widened across the minor axis only, so a fragment of a wide line counts as the
// one-pixel line's fragment in its column: dashes are as wide as the line, across it.
int stipple_index() {
    vec2 start = v_stipple.yz;
    vec2 d = v_stipple_end - start;
    vec2 p = gl_FragCoord.xy - start;
    if (abs(d.y) > abs(d.x)) { d = d.yx; p = p.yx; }
    float dir = d.x < 0.0 ? -1.0 : 1.0;
    float u = p.x * dir;                        // along the travel direction
    float m = d.y / max(abs(d.x), 1e-20);       // minor-axis slope per major-axis pixel
    float e = m * u - p.y;                      // the line's offset from the centre at u
    if (u_line_width > 1.0)
        e -= round(e);                          // as the one-pixel line's pixel in this column
    float exit_u = (0.5 - e) / (1.0 + m);       // leaves through the diamond's upper half
    if (e + m * exit_u < 0.0)
        exit_u = (0.5 + e) / (1.0 - m);         // ... or through its lower half
    return int(floor(u + exit_u));
}
#endif

//@TEXTURE_DECL

//@HOOK_DECL

out vec4 f_color;

void main() {
#if LINE_STIPPLE
    // GL 1.x: fragment s of a line is drawn when bit (s / factor) mod 16 of the pattern is set.
    int s = int(v_stipple.x) + stipple_index();
    if (((u_stipple_pattern >> ((s / u_stipple_factor) & 15)) & 1) == 0)
        discard;
#endif
#if LIGHTING && TWO_SIDE
#if FACING
    const bool front = FACING == 1;   // an unfilled polygon's outline: its face is known
#else
    bool front = gl_FrontFacing;
#endif
#endif
#if LIGHTING && PER_FRAGMENT_LIGHTING
    vec4 color, specular;
    vec3 n = normalize(v_normal);
//@HOOK fragment_normal
#if TWO_SIDE
    if (!front)
        lit(v_eye, -n, effective(u_back, CM_BACK != 0, v_material_color), color, specular);
    else
#endif
    lit(v_eye, n, effective(u_front, CM_FRONT != 0, v_material_color), color, specular);
#elif LIGHTING && TWO_SIDE
    vec4 color = front ? v_color : v_back_color;
#if SEPARATE_SPECULAR
    vec4 specular = front ? v_specular : v_back_specular;
#endif
#else
    vec4 color = v_color;
#if LIGHTING && SEPARATE_SPECULAR
    vec4 specular = v_specular;
#endif
#endif
    vec4 primary = color;
//@TEXTURE_MAIN
#if LIGHTING && SEPARATE_SPECULAR
    // Colour sum (GL 1.5, 3.9): the secondary colour is added after texturing.  Not clamped before
    // fog, as in Mesa (its fixed-function fragment program clamps only the final colour): a
    // highlight brighter than 1 stays brighter through the fog's mix.
    color.rgb = color.rgb + specular.rgb;
#endif
//@HOOK fragment_color
#if FOG_MODE
    // GL 1.5, 3.10: the factor per fragment, clamped to [0, 1]; alpha is left alone.
#if FOG_MODE == FOG_LINEAR
    float f = (u_fog_params.y - v_fogcoord) * u_fog_params.z;
#elif FOG_MODE == FOG_EXP
    float f = exp(-u_fog_params.x * v_fogcoord);
#else
    float t = u_fog_params.x * v_fogcoord;
    float f = exp(-t * t);
#endif
    color.rgb = mix(u_fog_color.rgb, color.rgb, clamp(f, 0.0, 1.0));
#endif
#if ALPHA_FUNC
    float a = floor(clamp(color.a, 0.0, 1.0) * 255.0 + 0.5);
#if ALPHA_FUNC == CMP_NEVER
    discard;
#elif ALPHA_FUNC == CMP_LESS
    if (!(a < u_alpha_ref)) discard;
#elif ALPHA_FUNC == CMP_EQUAL
    if (!(a == u_alpha_ref)) discard;
#elif ALPHA_FUNC == CMP_LEQUAL
    if (!(a <= u_alpha_ref)) discard;
#elif ALPHA_FUNC == CMP_GREATER
    if (!(a > u_alpha_ref)) discard;
#elif ALPHA_FUNC == CMP_NOTEQUAL
    if (!(a != u_alpha_ref)) discard;
#elif ALPHA_FUNC == CMP_GEQUAL
    if (!(a >= u_alpha_ref)) discard;
#endif
#endif
    f_color = color;
}
