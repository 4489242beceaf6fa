// Shared by both stages: pasted where a template says //@LIGHTING.
#if LIGHTING
// GL 1.5, section 2.14.1, evaluated as Mesa's fixed-function vertex program does it: per vertex by
// default, per fragment (on interpolated eye position and normal) with glcompat's lighting hint.
uniform vec4 u_model_ambient;
uniform vec4 u_light_ambient[NUM_LIGHTS];
uniform vec4 u_light_diffuse[NUM_LIGHTS];
uniform vec4 u_light_specular[NUM_LIGHTS];
uniform vec4 u_light_position[NUM_LIGHTS];   // eye space; positional lights divided by w, directions unit
uniform vec4 u_light_half[NUM_LIGHTS];       // directional lights: the half vector for an infinite viewer
uniform vec4 u_light_spot[NUM_LIGHTS];       // normalized direction, cos(cutoff)
uniform vec4 u_light_params[NUM_LIGHTS];     // attenuation k0, k1, k2, spot exponent

struct Material { vec4 ambient; vec4 diffuse; vec4 specular; vec4 emission; float shininess; };
uniform Material u_front;
uniform Material u_back;

// GL_COLOR_MATERIAL: the vertex colour stands in for the tracked property of the tracked faces.
Material effective(Material m, bool tracked, vec4 color) {
#if COLOR_MATERIAL
    if (tracked) {
#if COLOR_MATERIAL == CM_AMBIENT || COLOR_MATERIAL == CM_AMBIENT_AND_DIFFUSE
        m.ambient = color;
#endif
#if COLOR_MATERIAL == CM_DIFFUSE || COLOR_MATERIAL == CM_AMBIENT_AND_DIFFUSE
        m.diffuse = color;
#endif
#if COLOR_MATERIAL == CM_SPECULAR
        m.specular = color;
#endif
#if COLOR_MATERIAL == CM_EMISSION
        m.emission = color;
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
        vp = u_light_position[i].xyz;   // normalized on the CPU, as Mesa does
    }
    if (spot) {
        float s = dot(-vp, u_light_spot[i].xyz);
        // Mesa's instructions (SLT, ABS, POW, MUL), so that a NaN exponent spreads as in Mesa
        att *= float(s > u_light_spot[i].w) * pow(abs(s), u_light_params[i].w);
    }
    color += att * m.ambient.rgb * u_light_ambient[i].rgb;
    float ndotl = dot(n, vp);
    // Lit from the front (n.l > 0): diffuse and specular terms; selects, not a branch, which
    // llvmpipe runs as masked code at about twice the cost.  (The unselected terms are dropped,
    // whatever they hold: a NaN of pow(n.l, n.l) at n.l < 0 never reaches the colour.)
    bool front_lit = ndotl > 0.0;
    color += front_lit ? att * ndotl * m.diffuse.rgb * u_light_diffuse[i].rgb : vec3(0.0);
#if SHININESS_ZERO
    // Shininess 0 (GL's default) is a key field, as in Mesa's program key: the front material's, and
    // the back's too with two-sided lighting.  GL's factor is then 1; Mesa's program gives that for a
    // light without a spot cone or distance attenuation, but with either it runs LIT on (n.l, n.l, -,
    // n.l): a factor of (n.l)^(n.l), measured against Mesa at several normals (n.l = 0.97 gives 0.97).
    // No half vector and no pow(n.h, s) per vertex (a tenth of a lit vertex's cost on llvmpipe).
    float f = (spot || attenuated) ? pow(ndotl, ndotl) : 1.0;
#else
    // Otherwise Mesa's LIT with each face's own shininess -- a face of shininess 0 included.
#if LOCAL_VIEWER
    vec3 h = normalize(vp + normalize(-eye));
#else
    vec3 h = positional ? normalize(vp + vec3(0.0, 0.0, 1.0)) : u_light_half[i].xyz;
#endif
    float ndoth = max(dot(n, h), 0.0);
    float f = pow(ndoth, m.shininess);
#endif
    specular += front_lit ? att * f * m.specular.rgb * u_light_specular[i].rgb : vec3(0.0);
}

// Clamped to [0, 1] as Mesa clamps lit colours, which takes NaN (from a NaN spot exponent) to 1.
vec3 saturated(vec3 v) {
    return mix(clamp(v, 0.0, 1.0), vec3(1.0), isnan(v));
}

void lit(vec3 eye, vec3 n, Material m, out vec4 primary, out vec4 secondary) {
    vec3 color = m.emission.rgb + m.ambient.rgb * u_model_ambient.rgb;
    vec3 specular = vec3(0.0);
    APPLY_LIGHTS
#if SEPARATE_SPECULAR
    primary = vec4(saturated(color), clamp(m.diffuse.a, 0.0, 1.0));
    secondary = vec4(saturated(specular), 0.0);
#else
    primary = vec4(saturated(color + specular), clamp(m.diffuse.a, 0.0, 1.0));
    secondary = vec4(0.0);
#endif
}
#endif

