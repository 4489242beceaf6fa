#version 330
// One triangle over the whole viewport (positions (-1, -1), (3, -1), (-1, 3)).
in vec2 a_position;

void main() {
    gl_Position = vec4(a_position, 0.0, 1.0);
}
