// The scene's eye-space distance per pixel, over soft_range, into an R16 texture: the depth
// pass of soft particles.  glcompat.techniques.softparticles puts "#version 330" and
// soft_particles.glsl in front of this.

uniform sampler2D soft_depth;    // a copy of the depth buffer: window depth in [0, 1]
out vec4 distance;

void main() {
    float z = texelFetch(soft_depth, ivec2(gl_FragCoord.xy), 0).r;
    distance = vec4(soft_eye_distance(vec3(gl_FragCoord.xy, z)) / soft_range, 0.0, 0.0, 1.0);
}
