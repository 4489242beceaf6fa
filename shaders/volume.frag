// draw_volume's fragment program (after noise/gas or a density, and volume.glsl): one ray per
// pixel of the current frame, from the near plane through the pixel, stopped at the depth the
// fixed-function geometry left, blended over it as colour = B * gas colour + T * scene
// (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA) with alpha = 1 - T).

uniform mat4 vol_inverse_mvp;     // window -> the box's (object) coordinates
uniform vec4 vol_viewport;
uniform vec2 vol_depth_range;
uniform sampler2D vol_scene_depth;
uniform vec3 vol_color;
uniform sampler2D vol_jitter;     // the sample offset j of each pixel of the viewport (1/2: none)
out vec4 frag_color;

vec3 vol_unproject(vec2 ndc, float z) {
    vec4 p = vol_inverse_mvp * vec4(ndc, z, 1.0);
    return p.xyz / p.w;
}

void main() {
    vec2 ndc = (gl_FragCoord.xy - vol_viewport.xy) / vol_viewport.zw * 2.0 - 1.0;
    vec3 a = vol_unproject(ndc, -1.0);
    vec3 d = normalize(vol_unproject(ndc, 1.0) - a);
    float far = 3.0e38;
    float z = texelFetch(vol_scene_depth, ivec2(gl_FragCoord.xy), 0).r;
    float range = vol_depth_range.y - vol_depth_range.x;
    if (z < 1.0 && range != 0.0)       // something was drawn here: the ray ends at its surface
        far = dot(vol_unproject(ndc, (2.0 * z - vol_depth_range.x - vol_depth_range.y) / range) - a, d);
    vec2 span = vol_clip(a, d, far);
    float j = texelFetch(vol_jitter, ivec2(gl_FragCoord.xy - vol_viewport.xy), 0).r;
    vec2 bt = vol_march(a, d, span.x, span.y, j);
    frag_color = vec4(vol_color * bt.x, 1.0 - bt.y);
}
