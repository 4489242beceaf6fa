#version 330 core
// glcompat fixed-function vertex stage.  The generator puts one #define per key field here:
//@DEFINES
// Every feature below is an #if on those constants, so a disabled feature costs nothing.

in vec4 a_position;
in vec4 a_color;
in vec3 a_normal;
in float a_fogcoord;
in vec4 a_texcoord0;

uniform mat4 u_mvp;

#if NEEDS_EYE
uniform mat4 u_modelview;
#endif

#if SHADE_FLAT
#define VARYING flat out
#else
#define VARYING out
#endif

VARYING vec4 v_color;
#if LIGHTING && TWO_SIDE
VARYING vec4 v_back_color;
#endif
#if LIGHTING && SEPARATE_SPECULAR
VARYING vec4 v_specular;
#if TWO_SIDE
VARYING vec4 v_back_specular;
#endif
#endif

#if FOG_MODE
out float v_fogcoord;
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

#if CLIP_PLANES
uniform vec4 u_clip_plane[6];   // eye space
#endif

#if LIGHTING
// GL 1.5, section 2.14.1, evaluated as Mesa's fixed-function vertex program does it.
uniform mat3 u_normal_matrix;    // inverse transpose of the modelview's upper 3x3
uniform float u_rescale;
uniform vec4 u_model_ambient;
uniform vec4 u_light_ambient[NUM_LIGHTS];
uniform vec4 u_light_diffuse[NUM_LIGHTS];
uniform vec4 u_light_specular[NUM_LIGHTS];
uniform vec4 u_light_position[NUM_LIGHTS];   // eye space; positional lights divided by w
uniform vec4 u_light_spot[NUM_LIGHTS];       // normalized direction, cos(cutoff)
uniform vec4 u_light_params[NUM_LIGHTS];     // attenuation k0, k1, k2, spot exponent

struct Material { vec4 ambient; vec4 diffuse; vec4 specular; vec4 emission; float shininess; };
uniform Material u_front;
uniform Material u_back;

// GL_COLOR_MATERIAL: the vertex colour stands in for the tracked property of the tracked faces.
Material effective(Material m, bool tracked) {
#if COLOR_MATERIAL
    if (tracked) {
#if COLOR_MATERIAL == CM_AMBIENT || COLOR_MATERIAL == CM_AMBIENT_AND_DIFFUSE
        m.ambient = a_color;
#endif
#if COLOR_MATERIAL == CM_DIFFUSE || COLOR_MATERIAL == CM_AMBIENT_AND_DIFFUSE
        m.diffuse = a_color;
#endif
#if COLOR_MATERIAL == CM_SPECULAR
        m.specular = a_color;
#endif
#if COLOR_MATERIAL == CM_EMISSION
        m.emission = a_color;
#endif
    }
#endif
    return m;
}

void light(int i, bool positional, bool spot, bool attenuated, vec3 eye, vec3 n, Material m,
           inout vec3 color, inout vec3 specular) {
    vec3 vp;
    float att = 1.0;
    if (positional) {
        vec3 d = u_light_position[i].xyz - eye;
        float dist = length(d);
        vp = d / dist;
        if (attenuated) {
            vec4 k = u_light_params[i];
            att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
        }
    } else {
        vp = normalize(u_light_position[i].xyz);
    }
    if (spot) {
        float s = dot(-vp, u_light_spot[i].xyz);
        att *= s >= u_light_spot[i].w ? pow(max(s, 0.0), u_light_params[i].w) : 0.0;
    }
    color += att * m.ambient.rgb * u_light_ambient[i].rgb;
    float ndotl = dot(n, vp);
    if (ndotl > 0.0) {
        color += att * ndotl * m.diffuse.rgb * u_light_diffuse[i].rgb;
#if LOCAL_VIEWER
        vec3 h = normalize(vp + normalize(-eye));
#else
        vec3 h = normalize(vp + vec3(0.0, 0.0, 1.0));
#endif
        float ndoth = max(dot(n, h), 0.0);
        float f = m.shininess == 0.0 ? 1.0 : pow(ndoth, m.shininess);
        specular += att * f * m.specular.rgb * u_light_specular[i].rgb;
    }
}

void lit(vec3 eye, vec3 n, Material m, out vec4 primary, out vec4 secondary) {
    vec3 color = m.emission.rgb + m.ambient.rgb * u_model_ambient.rgb;
    vec3 specular = vec3(0.0);
    APPLY_LIGHTS
#if SEPARATE_SPECULAR
    primary = vec4(clamp(color, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));
    secondary = vec4(clamp(specular, 0.0, 1.0), 0.0);
#else
    primary = vec4(clamp(color + specular, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));
    secondary = vec4(0.0);
#endif
}
#endif

void main() {
    gl_Position = u_mvp * a_position;
#if NEEDS_EYE
    vec4 eye = u_modelview * a_position;
#endif
#if LIGHTING
    vec3 n = u_normal_matrix * a_normal;
#if NORMALIZE
    n = normalize(n);
#elif RESCALE_NORMAL
    n *= u_rescale;
#endif
    vec4 secondary;
    lit(eye.xyz, n, effective(u_front, CM_FRONT != 0), v_color, secondary);
#if SEPARATE_SPECULAR
    v_specular = secondary;
#endif
#if TWO_SIDE
    vec4 back_secondary;
    lit(eye.xyz, -n, effective(u_back, CM_BACK != 0), v_back_color, back_secondary);
#if SEPARATE_SPECULAR
    v_back_specular = back_secondary;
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
#if PRIM == PRIM_POINTS
    gl_PointSize = u_point_size;
#endif
#if LINE_STIPPLE
    v_stipple = a_stipple;
    v_stipple_end = a_stipple_end.xy;
#endif
}
