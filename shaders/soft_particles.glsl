// Soft particles (glcompat.techniques.softparticles): a billboard fades where it comes near the
// opaque geometry behind it, instead of cutting a hard line through it.  The scene's eye-space
// distance per pixel was written to soft_scene (over soft_range) by soft_depth.frag before the
// billboards are drawn; this file is pasted into that pass and, through the fragment_color hook,
// into glcompat's fixed-function fragment shader.

uniform vec4 soft_inverse_z;     // rows 3 and 4 of the inverse projection: eye z and w from NDC
uniform vec4 soft_inverse_w;
uniform vec4 soft_viewport;      // x, y, width, height as glViewport set them
uniform vec2 soft_depth_range;   // glDepthRange's near and far
uniform sampler2D soft_scene;    // the scene's distance / soft_range, one texel per pixel
uniform float soft_range;
uniform float soft_distance;     // the fade: 0 at the geometry, 1 this far in front of it

// -z_eye of a window-space point (gl_FragCoord, or a pixel's stored depth)
float soft_eye_distance(vec3 window) {
    vec4 ndc = vec4((window.xy - soft_viewport.xy) / soft_viewport.zw * 2.0 - 1.0,
                    (window.z - soft_depth_range.x) / (soft_depth_range.y - soft_depth_range.x) * 2.0 - 1.0,
                    1.0);
    return -dot(soft_inverse_z, ndc) / dot(soft_inverse_w, ndc);
}

float soft_fade() {
    float behind = texelFetch(soft_scene, ivec2(gl_FragCoord.xy), 0).r * soft_range;
    return clamp((behind - soft_eye_distance(gl_FragCoord.xyz)) / soft_distance, 0.0, 1.0);
}
