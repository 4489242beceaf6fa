"""GLSL 1.10/1.20 programs on the emulated state, against the same programs on Mesa's compatibility
profile: each scene runs unchanged on PyOpenGL + Mesa and on glcompat, and the images must agree
at the project's bar (99.9% of pixels within 1/255: both sides are llvmpipe running the same math)."""
import numpy as np
import pytest

from oracle import glcompat_error, mesa_error

import glcompat
import glcompat.gl as gl


def build(g, vertex_source, fragment_source, bindings=()):
    """Compile and link on ``g`` (PyOpenGL's GL or glcompat.gl); the program, in use."""
    shaders = []
    for kind, source in ((g.GL_VERTEX_SHADER, vertex_source), (g.GL_FRAGMENT_SHADER, fragment_source)):
        shader = g.glCreateShader(kind)
        g.glShaderSource(shader, source)
        g.glCompileShader(shader)
        assert g.glGetShaderiv(shader, g.GL_COMPILE_STATUS), g.glGetShaderInfoLog(shader)
        shaders.append(shader)
    program = g.glCreateProgram()
    for shader in shaders:
        g.glAttachShader(program, shader)
    for name, index in bindings:
        g.glBindAttribLocation(program, index, name)
    g.glLinkProgram(program)
    assert g.glGetProgramiv(program, g.GL_LINK_STATUS), g.glGetProgramInfoLog(program)
    g.glUseProgram(program)
    return program


def triangle(g):
    g.glBegin(g.GL_TRIANGLES)
    g.glColor3f(1, 0, 0); g.glTexCoord2f(0, 0); g.glVertex2f(-0.9, -0.9)
    g.glColor3f(0, 1, 0); g.glTexCoord2f(1, 0); g.glVertex2f(0.9, -0.8)
    g.glColor3f(0, 0, 1); g.glTexCoord2f(0, 1); g.glVertex2f(-0.7, 0.9)
    g.glEnd()


COLOR_VS = """
varying vec4 col;
void main() { gl_Position = ftransform(); col = gl_Color; gl_TexCoord[0] = gl_MultiTexCoord0; }
"""
COLOR_FS = """
varying vec4 col;
uniform float k;
uniform vec3 tint;
void main() { gl_FragColor = col * k + vec4(gl_TexCoord[0].xy * tint.xy, tint.z, 1.0); }
"""


def test_varyings_and_uniforms(differential):
    def scene(g, u):
        p = build(g, COLOR_VS, COLOR_FS)
        g.glUniform1f(g.glGetUniformLocation(p, "k"), 0.6)
        g.glUniform3f(g.glGetUniformLocation(p, "tint"), 0.3, 0.2, 0.1)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glRotatef(20, 0, 0, 1)
        triangle(g)
    differential(scene)


LIT_VS = """
#version 120
varying vec3 normal, eye;
void main() {
    normal = normalize(gl_NormalMatrix * gl_Normal);
    eye = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = gl_ProjectionMatrix * gl_ModelViewMatrix * gl_Vertex;
}
"""
LIT_FS = """
#version 120
varying vec3 normal, eye;
void main() {
    vec3 n = normalize(normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz - eye);
    vec3 h = normalize(l - normalize(eye));
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0;
    vec4 c = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
           + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
    float att = 1.0 / (gl_LightSource[0].constantAttenuation + gl_LightSource[0].linearAttenuation * length(eye));
    gl_FragColor = vec4(c.rgb * att, c.a);
}
"""


def lit_sphere(g, u):
    g.glMatrixMode(g.GL_PROJECTION)
    u.gluPerspective(40, 1, 1, 10)
    g.glMatrixMode(g.GL_MODELVIEW)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    g.glLightfv(g.GL_LIGHT0, g.GL_AMBIENT, (0.1, 0.1, 0.2, 1.0))
    g.glLightfv(g.GL_LIGHT0, g.GL_SPECULAR, (0.9, 0.9, 0.7, 1.0))
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.05)
    g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, (0.8, 0.3, 0.2, 0.7))
    g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, 30.0)
    g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, (0.05, 0.0, 0.1, 1.0))
    u.gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0)
    g.glEnable(g.GL_DEPTH_TEST)
    q = u.gluNewQuadric()
    u.gluSphere(q, 1.0, 24, 16)


def test_per_pixel_lighting_reads_lights_and_materials(differential):
    def scene(g, u):
        build(g, LIT_VS, LIT_FS)
        lit_sphere(g, u)
    differential(scene, 96, 96)


TEXTURE_VS = """
void main() {
    gl_Position = ftransform();
    gl_TexCoord[1] = gl_TextureMatrix[1] * gl_MultiTexCoord1;
    gl_FrontColor = gl_Color;
}
"""
TEXTURE_FS = """
uniform sampler2D texture;   // a legal name in GLSL 1.10, the core function's name later
void main() { gl_FragColor = texture2D(texture, gl_TexCoord[1].st) * gl_Color; }
"""


def checker(g, unit):
    texels = np.zeros((8, 8, 4), np.uint8)
    texels[..., 3] = 255
    texels[::2, ::2, 0] = 255
    texels[1::2, 1::2, 1] = 200
    texels[:, :, 2] = np.arange(8, dtype=np.uint8)[None, :] * 30
    g.glActiveTexture(g.GL_TEXTURE0 + unit)
    name = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, name)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MIN_FILTER, g.GL_NEAREST)
    g.glTexParameteri(g.GL_TEXTURE_2D, g.GL_TEXTURE_MAG_FILTER, g.GL_NEAREST)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, 8, 8, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, texels.tobytes())
    g.glActiveTexture(g.GL_TEXTURE0)
    return name


def test_sampler_on_a_unit_with_the_texture_matrix(differential):
    """The sampler reads unit 1's texture with GL_TEXTURE_2D never enabled (GL 2.0: a program's
    samplers ignore the enables); the texture matrix of unit 1 reaches gl_TextureMatrix[1]."""
    def scene(g, u):
        p = build(g, TEXTURE_VS, TEXTURE_FS)
        checker(g, 1)
        g.glUniform1i(g.glGetUniformLocation(p, "texture"), 1)
        g.glActiveTexture(g.GL_TEXTURE1)
        g.glMatrixMode(g.GL_TEXTURE)
        g.glScalef(2.0, 1.5, 1.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glBegin(g.GL_QUADS)
        for s, t, x, y in ((0, 0, -1, -1), (1, 0, 1, -1), (1, 1, 1, 1), (0, 1, -1, 1)):
            g.glColor3f(0.5 + 0.5 * s, 1.0, 0.5 + 0.5 * t)
            g.glMultiTexCoord2f(g.GL_TEXTURE1, s, t)
            g.glVertex2f(x * 0.9, y * 0.9)
        g.glEnd()
    differential(scene)


FOG_VS = """
void main() {
    gl_Position = ftransform();
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    gl_FogFragCoord = abs(eye.z);
    gl_FrontColor = gl_Color;
}
"""
FOG_FS = """
void main() {
    float f = clamp((gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale, 0.0, 1.0);
    gl_FragColor = mix(gl_Fog.color, gl_Color, f);
}
"""


def test_fog_parameters(differential):
    def scene(g, u):
        build(g, FOG_VS, FOG_FS)
        g.glFogfv(g.GL_FOG_COLOR, (0.2, 0.4, 0.6, 1.0))
        g.glFogf(g.GL_FOG_START, 1.0)
        g.glFogf(g.GL_FOG_END, 6.0)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-1, 1, -1, 1, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glBegin(g.GL_QUADS)
        g.glColor3f(1, 1, 0.2)
        for x, z in ((-3, -1.2), (3, -1.2), (3, -8), (-3, -8)):
            g.glVertex3f(x, -1, z)
        g.glEnd()
    differential(scene)


ATTRIB_VS = """
attribute vec2 position;
attribute vec3 weight;
attribute float scale;
varying vec3 w;
void main() { gl_Position = vec4(position * scale, 0.0, 1.0); w = weight; }
"""
ATTRIB_FS = """
varying vec3 w;
void main() { gl_FragColor = vec4(w, 1.0); }
"""


def test_generic_attributes_from_arrays(differential):
    """Attribute 0 is the position (bound with glBindAttribLocation), the others found with
    glGetAttribLocation; one from a normalized unsigned-byte array, one a current value."""
    def scene(g, u):
        p = build(g, ATTRIB_VS, ATTRIB_FS, bindings=(("position", 0),))
        positions = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32) * 0.8
        weights = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [128, 128, 0]], np.uint8)
        w = g.glGetAttribLocation(p, "weight")
        s = g.glGetAttribLocation(p, "scale")
        assert w > 0 and s > 0 and w != s
        g.glVertexAttribPointer(0, 2, g.GL_FLOAT, g.GL_FALSE, 0, positions)
        g.glVertexAttribPointer(w, 3, g.GL_UNSIGNED_BYTE, g.GL_TRUE, 0, weights)
        g.glEnableVertexAttribArray(0)
        g.glEnableVertexAttribArray(w)
        g.glVertexAttrib1f(s, 1.1)
        g.glDrawArrays(g.GL_TRIANGLE_FAN, 0, 4)
    differential(scene)


def test_generic_attributes_in_immediate_mode(differential):
    def scene(g, u):
        build(g, ATTRIB_VS, ATTRIB_FS, bindings=(("position", 0), ("weight", 3), ("scale", 5)))
        g.glVertexAttrib1f(5, 0.9)
        g.glBegin(g.GL_TRIANGLES)
        for (x, y), weight in (((-1, -1), (1, 0, 0)), ((1, -1), (0, 1, 0)), ((0, 1), (0, 0, 1))):
            g.glVertexAttrib3f(3, *weight)
            g.glVertexAttrib2f(0, x, y)   # attribute 0 is glVertex: it makes the vertex
        g.glEnd()
    differential(scene)


ALPHA_FS = """
void main() { gl_FragColor = vec4(gl_Color.rgb, gl_Color.r); }
"""
PASS_VS = """
void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; gl_BackColor = vec4(1.0) - gl_Color; }
"""


def test_alpha_test_and_flat_shading_apply_to_programs(differential):
    def scene(g, u):
        build(g, PASS_VS, ALPHA_FS)
        g.glEnable(g.GL_ALPHA_TEST)
        g.glAlphaFunc(g.GL_GREATER, 0.3)
        triangle(g)
        g.glShadeModel(g.GL_FLAT)
        g.glDisable(g.GL_ALPHA_TEST)
        g.glTranslatef(0.3, 0.0, 0.0)
        g.glScalef(0.5, 0.5, 1.0)
        triangle(g)
    differential(scene)


TWO_SIDE_FS = "void main() { gl_FragColor = gl_Color; }"


@pytest.mark.parametrize("two_side", [False, True])
def test_back_colour_with_vertex_program_two_side(differential, two_side):
    def scene(g, u):
        build(g, PASS_VS, TWO_SIDE_FS)
        if two_side:
            g.glEnable(g.GL_VERTEX_PROGRAM_TWO_SIDE)
        triangle(g)                       # counter-clockwise: front
        g.glScalef(-0.5, 0.5, 1.0)        # mirrored: back facing
        triangle(g)
    differential(scene)


POINT_VS = """
void main() { gl_Position = ftransform(); gl_FrontColor = gl_Color; gl_PointSize = 2.0 + 5.0 * gl_Color.g; }
"""


@pytest.mark.parametrize("program_size", [False, True])
def test_point_size_from_the_program(differential, program_size):
    def scene(g, u):
        build(g, POINT_VS, TWO_SIDE_FS)
        if program_size:
            g.glEnable(g.GL_VERTEX_PROGRAM_POINT_SIZE)
        g.glPointSize(3.0)
        g.glBegin(g.GL_POINTS)
        for i in range(12):
            g.glColor3f(1.0, i / 11.0, 0.5)
            g.glVertex2f(-0.85 + 0.15 * i, 0.6 * np.sin(i))
        g.glEnd()
    differential(scene)


CLIP_VS = """
void main() {
    gl_Position = ftransform();
    gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;
    gl_FrontColor = gl_Color;
}
"""


def test_clip_planes_clip_against_gl_clip_vertex(differential):
    def scene(g, u):
        build(g, CLIP_VS, TWO_SIDE_FS)
        g.glClipPlane(g.GL_CLIP_PLANE0, (1.0, 0.5, 0.0, 0.1))
        g.glEnable(g.GL_CLIP_PLANE0)
        g.glRotatef(15, 0, 0, 1)
        triangle(g)
    differential(scene)


MATRIX_VS = """
uniform mat4 warp;
uniform mat2 spin;
void main() {
    vec4 p = warp * gl_Vertex;
    p.xy = spin * p.xy;
    gl_Position = gl_ProjectionMatrix * (gl_ModelViewMatrixInverseTranspose * vec4(0.0, 0.0, 0.0, 1.0) + gl_ModelViewMatrix * p);
    gl_FrontColor = gl_Color;
}
"""


def test_matrix_uniforms_and_transposed_built_ins(differential):
    def scene(g, u):
        p = build(g, MATRIX_VS, TWO_SIDE_FS)
        warp = np.array([[1.0, 0.2, 0, 0.1], [0, 0.8, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], np.float32)
        g.glUniformMatrix4fv(g.glGetUniformLocation(p, "warp"), 1, g.GL_TRUE, warp)
        g.glUniformMatrix2fv(g.glGetUniformLocation(p, "spin"), 1, g.GL_FALSE, (0.9, 0.3, -0.3, 0.9))
        g.glTranslatef(0.05, 0.02, 0.0)
        g.glScalef(0.9, 1.1, 1.0)
        triangle(g)
    differential(scene)


def test_arrays_of_uniforms_by_element(differential):
    fs = """
    uniform vec4 palette[3];
    uniform float gain[2];
    void main() { gl_FragColor = (palette[0] * gl_Color.r + palette[1] * gl_Color.g + palette[2] * gl_Color.b) * gain[1]; }
    """
    def scene(g, u):
        p = build(g, PASS_VS, fs)
        g.glUniform4fv(g.glGetUniformLocation(p, "palette"), 2, (0.5, 0.0, 0.0, 1.0, 0.0, 0.25, 0.5, 1.0))
        g.glUniform4f(g.glGetUniformLocation(p, "palette[2]"), 0.1, 0.9, 0.1, 1.0)
        g.glUniform1fv(g.glGetUniformLocation(p, "gain"), 2, (0.0, 0.8))
        triangle(g)
    differential(scene)


def test_back_to_fixed_function_after_a_program(differential):
    def scene(g, u):
        build(g, COLOR_VS, COLOR_FS)
        g.glUniform1f(g.glGetUniformLocation(g.glGetIntegerv(g.GL_CURRENT_PROGRAM), "k"), 0.5)
        triangle(g)
        g.glUseProgram(0)
        g.glScalef(0.5, 0.5, 1.0)
        triangle(g)
    differential(scene)


# --- the info logs and the errors -----------------------------------------------------------------

BROKEN = "void main() {\n    vec4 c = gl_Color;\n    gl_FragColor = c * undefined_thing;\n}\n"


def _error_line(log):
    import re

    return [int(m) for m in re.findall(rb"0:(\d+)\(", log)]


def test_compile_errors_name_the_users_lines(ctx, mesa):
    def compile_broken(g, u=None):
        shader = g.glCreateShader(g.GL_FRAGMENT_SHADER)
        g.glShaderSource(shader, BROKEN)
        g.glCompileShader(shader)
        return g.glGetShaderiv(shader, g.GL_COMPILE_STATUS), g.glGetShaderInfoLog(shader)
    expected_status, expected_log = mesa.render(compile_broken, 8, 8)[1]
    status, log = compile_broken(gl)
    assert not status and not expected_status
    assert b"undefined_thing" in log
    assert _error_line(log) == _error_line(expected_log) and set(_error_line(log)) == {3}


def test_link_failure_is_reported_and_use_refused(ctx):
    shader = gl.glCreateShader(gl.GL_FRAGMENT_SHADER)
    gl.glShaderSource(shader, BROKEN)
    gl.glCompileShader(shader)
    program = gl.glCreateProgram()
    gl.glAttachShader(program, shader)
    gl.glLinkProgram(program)
    assert not gl.glGetProgramiv(program, gl.GL_LINK_STATUS)
    assert b"not compiled" in gl.glGetProgramInfoLog(program)
    with pytest.raises(glcompat.GLError) as e:
        gl.glUseProgram(program)
    assert e.value.err == gl.GL_INVALID_OPERATION


def _one_stage(g, kind, source):
    shader = g.glCreateShader(kind)
    g.glShaderSource(shader, source)
    g.glCompileShader(shader)
    program = g.glCreateProgram()
    g.glAttachShader(program, shader)
    g.glLinkProgram(program)
    assert g.glGetProgramiv(program, g.GL_LINK_STATUS), g.glGetProgramInfoLog(program)
    g.glUseProgram(program)
    return program


def test_a_fragment_shader_alone_gets_fixed_function_vertices(differential):
    """No vertex shader: GL transforms the vertices, passes the colour and the texture coordinates
    through their matrices (texturing enabled or not) and the fog distance."""
    fs = """
    void main() {
        gl_FragColor = vec4(fract(gl_TexCoord[0].st * 3.0), gl_Color.b, 1.0) * (1.0 - gl_FogFragCoord / 8.0);
    }
    """
    def scene(g, u):
        _one_stage(g, g.GL_FRAGMENT_SHADER, fs)
        g.glMatrixMode(g.GL_TEXTURE)
        g.glRotatef(30, 0, 0, 1)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glFrustum(-1, 1, -1, 1, 1, 10)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glTranslatef(0, 0, -2.5)
        g.glRotatef(50, 1, 0, 0)
        triangle(g)
    differential(scene)


def test_a_vertex_shader_alone_gets_the_fixed_function_colour(differential):
    def scene(g, u):
        _one_stage(g, g.GL_VERTEX_SHADER, PASS_VS)
        triangle(g)
        g.glEnable(g.GL_VERTEX_PROGRAM_TWO_SIDE)
        g.glScalef(-0.5, 0.5, 1.0)
        triangle(g)
    differential(scene)


def test_fixed_function_stages_glcompat_does_not_model_are_refused(ctx):
    _one_stage(gl, gl.GL_FRAGMENT_SHADER, "void main() { gl_FragColor = gl_Color; }")
    gl.glEnable(gl.GL_LIGHTING)
    with pytest.raises(NotImplementedError, match="no vertex shader.*lighting"):
        triangle(gl)
        ctx.read_pixels()


@pytest.mark.parametrize("call", [
    lambda g: g.glUniform1f(0, 1.0),                           # no program in use
    lambda g: g.glUseProgram(12345),                           # no such object
    lambda g: g.glCompileShader(g.glCreateProgram()),          # a program where a shader is due
    lambda g: g.glCreateShader(g.GL_TEXTURE_2D),               # not a shader type
    lambda g: g.glVertexAttribPointer(99, 3, g.GL_FLOAT, g.GL_FALSE, 0, None),
    lambda g: g.glGetShaderiv(g.glCreateShader(g.GL_VERTEX_SHADER), g.GL_LINK_STATUS),
])
def test_errors_equal_mesas(ctx, mesa, call):
    expected = mesa_error(mesa, call)
    assert glcompat_error(call) == expected != 0


def test_uniform_of_the_wrong_type_is_an_invalid_operation(ctx, mesa):
    def scene(g, u):
        p = build(g, TEXTURE_VS, TEXTURE_FS)
        location = g.glGetUniformLocation(p, "texture")
        try:
            g.glUniform1f(location, 1.0)      # a sampler takes glUniform1i
        except Exception as error:
            return error.err
        return g.glGetError()
    expected = mesa.render(scene, 8, 8)[1]
    assert scene(gl, None) == expected == gl.GL_INVALID_OPERATION


def test_pyopengl_shaders_module():
    from glcompat import shim

    shim.install()
    try:
        from OpenGL.GL import shaders
        from OpenGL.GL import GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, glGetIntegerv, GL_CURRENT_PROGRAM

        with glcompat.create_context(16, 16):
            program = shaders.compileProgram(shaders.compileShader(COLOR_VS, GL_VERTEX_SHADER),
                                             shaders.compileShader(COLOR_FS, GL_FRAGMENT_SHADER))
            with program:
                assert glGetIntegerv(GL_CURRENT_PROGRAM) == int(program)
            assert glGetIntegerv(GL_CURRENT_PROGRAM) == 0
            with pytest.raises(shaders.ShaderCompilationError) as e:
                shaders.compileShader(BROKEN, GL_FRAGMENT_SHADER)
            assert b"undefined_thing" in str(e.value).encode()
    finally:
        shim.uninstall()


# --- programs across the rest of GL ---------------------------------------------------------------

def test_a_failed_relink_keeps_the_executable_in_use(differential):
    """GL 2.0, 2.15.2: a failed link of the program in use leaves its last executable in use."""
    def scene(g, u):
        p = build(g, COLOR_VS, COLOR_FS)
        g.glUniform1f(g.glGetUniformLocation(p, "k"), 0.8)
        broken = g.glCreateShader(g.GL_FRAGMENT_SHADER)
        g.glShaderSource(broken, BROKEN)
        g.glCompileShader(broken)
        g.glAttachShader(p, broken)
        g.glLinkProgram(p)
        assert not g.glGetProgramiv(p, g.GL_LINK_STATUS)
        triangle(g)
    differential(scene)


def test_programs_and_uniforms_in_display_lists(differential):
    def scene(g, u):
        p = build(g, COLOR_VS, COLOR_FS)
        k = g.glGetUniformLocation(p, "k")
        g.glUseProgram(0)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glUseProgram(p)
        g.glUniform1f(k, 0.4)
        triangle(g)
        g.glUseProgram(0)
        g.glEndList()
        g.glTranslatef(0.1, 0.05, 0)
        g.glCallList(lst)
        g.glScalef(0.5, 0.5, 1)
        triangle(g)   # fixed function again after the list
    differential(scene)


def test_several_shaders_of_one_stage_link_together(differential):
    helper = "vec4 shade(vec4 c) { return vec4(c.bgr * 0.7, 1.0); }\n"
    main = "vec4 shade(vec4 c);\nvoid main() { gl_FragColor = shade(gl_Color); }\n"
    def scene(g, u):
        shaders = []
        for kind, source in ((g.GL_VERTEX_SHADER, PASS_VS), (g.GL_FRAGMENT_SHADER, helper),
                             (g.GL_FRAGMENT_SHADER, main)):
            s = g.glCreateShader(kind)
            g.glShaderSource(s, source)
            g.glCompileShader(s)
            shaders.append(s)
        p = g.glCreateProgram()
        for s in shaders:
            g.glAttachShader(p, s)
        g.glLinkProgram(p)
        assert g.glGetProgramiv(p, g.GL_LINK_STATUS)
        g.glUseProgram(p)
        triangle(g)
    differential(scene)


def test_texture_coordinates_indexed_in_a_loop(differential):
    vs = """
    varying vec4 gl_TexCoord[3];
    void main() {
        gl_Position = ftransform();
        for (int i = 0; i < 3; i++) gl_TexCoord[i] = gl_MultiTexCoord0 * float(i + 1);
    }
    """
    fs = """
    varying vec4 gl_TexCoord[3];
    void main() {
        vec4 sum = vec4(0.0);
        for (int i = 0; i < 3; i++) sum += fract(gl_TexCoord[i]) / 3.0;
        gl_FragColor = vec4(sum.xy, 0.5, 1.0);
    }
    """
    def scene(g, u):
        build(g, vs, fs)
        triangle(g)
    differential(scene)


def test_a_core_profile_shader_runs_as_written(differential):
    vs = """#version 330 core
    layout(location = 0) in vec2 position;
    layout(location = 1) in vec3 color;
    out vec3 v_color;
    uniform float zoom;
    void main() { v_color = color; gl_Position = vec4(position * zoom, 0.0, 1.0); }
    """
    fs = """#version 330 core
    in vec3 v_color;
    out vec4 frag;
    void main() { frag = vec4(v_color, 1.0); }
    """
    def scene(g, u):
        p = build(g, vs, fs)
        g.glUniform1f(g.glGetUniformLocation(p, "zoom"), 0.8)
        g.glVertexAttribPointer(0, 2, g.GL_FLOAT, g.GL_FALSE, 0, np.array([-1, -1, 1, -1, 0, 1], np.float32))
        g.glVertexAttribPointer(1, 3, g.GL_FLOAT, g.GL_FALSE, 0, np.eye(3, dtype=np.float32))
        g.glEnableVertexAttribArray(0)
        g.glEnableVertexAttribArray(1)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 3)
    differential(scene)


def test_active_uniforms_and_attributes_equal_mesas(mesa):
    """The program's active variables with their names, sizes and types as Mesa lists them
    (the built-in state it reads among them, under the gl_ names)."""
    fs = COLOR_FS.replace("uniform vec3 tint;", "uniform vec3 tint[2];").replace("tint.", "tint[1].") \
        .replace("* k", "* k * gl_LightSource[0].diffuse")
    vs = ATTRIB_VS.replace("varying vec3 w;", "varying vec3 w; varying vec4 col;").replace("w = weight;",
                                                                                          "w = weight; col = gl_Color;")
    def scene(g, u):
        p = build(g, vs, fs)
        uniforms = {g.glGetActiveUniform(p, i) for i in range(g.glGetProgramiv(p, g.GL_ACTIVE_UNIFORMS))}
        attributes = {tuple(g.glGetActiveAttrib(p, i)) for i in range(g.glGetProgramiv(p, g.GL_ACTIVE_ATTRIBUTES))}
        return uniforms, attributes, g.glGetUniformLocation(p, "gl_ModelViewMatrix"), g.glGetUniformLocation(p, "none")
    expected = mesa.render(scene, 8, 8)[1]
    with glcompat.create_context(8, 8):
        got = scene(gl, None)
    print(got, expected)
    assert got == expected


def test_uniform_values_read_back(ctx):
    p = build(gl, COLOR_VS, COLOR_FS)
    gl.glUniform3f(gl.glGetUniformLocation(p, "tint"), 0.25, 0.5, 0.75)
    np.testing.assert_array_equal(gl.glGetUniformfv(p, gl.glGetUniformLocation(p, "tint")), [0.25, 0.5, 0.75])


# --- the corners found in review --------------------------------------------------------------------

def test_names_later_glsl_reserved_work_everywhere(differential):
    """`sample`, `smooth`, `texture`, `filter` are plain names in GLSL 1.x: as attributes (bound and
    queried), uniforms, struct members and active-variable names."""
    vs = """
    attribute vec2 sample, smooth;   // two attributes in one declaration
    struct Look { vec4 filter; float layout; };
    uniform Look look;
    varying vec4 c;
    void main() { gl_Position = vec4(sample, 0.0, 1.0); c = look.filter * look.layout + vec4(smooth, 0.0, 0.0); }
    """
    fs = "varying vec4 c; void main() { gl_FragColor = c; }"
    def scene(g, u):
        p = build(g, vs, fs, bindings=(("smooth", 6),))
        assert g.glGetAttribLocation(p, "smooth") == 6
        names = sorted(g.glGetActiveAttrib(p, i)[0] for i in range(g.glGetProgramiv(p, g.GL_ACTIVE_ATTRIBUTES)))
        g.glUniform4f(g.glGetUniformLocation(p, "look.filter"), 0.2, 0.4, 0.6, 1.0)
        g.glUniform1f(g.glGetUniformLocation(p, "look.layout"), 0.9)
        s = g.glGetAttribLocation(p, "sample")
        g.glVertexAttribPointer(s, 2, g.GL_FLOAT, g.GL_FALSE, 0, np.array([-1, -1, 1, -1, 0, 1], np.float32))
        g.glVertexAttribPointer(6, 2, g.GL_FLOAT, g.GL_FALSE, 0, np.array([0, 0, 0.5, 0, 0, 0.5], np.float32))
        g.glEnableVertexAttribArray(s)
        g.glEnableVertexAttribArray(6)
        g.glDrawArrays(g.GL_TRIANGLES, 0, 3)
        assert names == [b"sample", b"smooth"]
    differential(scene)


def test_uniform_locations_glcompat_was_not_asked_for(differential):
    """An array element at its base location + i, and locations kept across a relink of the same
    sources, as GL programs use them."""
    fs = "uniform vec4 pal[3]; uniform float k; void main() { gl_FragColor = (pal[0] + pal[1] + pal[2]) * k; }"
    def scene(g, u):
        p = build(g, PASS_VS, fs)
        base, k = g.glGetUniformLocation(p, "pal"), g.glGetUniformLocation(p, "k")
        g.glLinkProgram(p)
        g.glUniform1f(k, 0.9)
        g.glUniform4f(base, 0.2, 0.0, 0.0, 1.0)
        g.glUniform4f(base + 1, 0.0, 0.4, 0.0, 0.0)
        g.glUniform4f(base + 2, 0.0, 0.0, 0.6, 0.0)
        g.glRectf(-0.8, -0.8, 0.8, 0.8)
    differential(scene)


def test_a_later_variant_gets_the_last_values(differential):
    """Values set whole, by element, then whole again reach a variant compiled afterwards (here for
    GL_FLAT) as they stand, not in the order the names were first set."""
    fs = "uniform vec4 pal[3]; void main() { gl_FragColor = pal[0] * gl_Color.r + pal[1] * gl_Color.g + pal[2] * gl_Color.b; }"
    def scene(g, u):
        p = build(g, PASS_VS, fs)
        base, one = g.glGetUniformLocation(p, "pal"), g.glGetUniformLocation(p, "pal[1]")
        g.glUniform4fv(base, 3, [0.1] * 12)
        g.glUniform4f(one, 1.0, 0.0, 0.0, 1.0)
        g.glUniform4fv(base, 3, [0.0, 0.0, 0.5, 1.0] * 3)
        g.glShadeModel(g.GL_FLAT)
        g.glColor3f(0.0, 1.0, 0.0)
        g.glRectf(-0.8, -0.8, 0.8, 0.8)
    differential(scene)


def test_sampler_arrays_bind_every_element(differential):
    vs = "void main() { gl_Position = ftransform(); gl_TexCoord[0] = gl_MultiTexCoord0; }"
    fs = """uniform sampler2D s[2];
    void main() { gl_FragColor = texture2D(s[0], gl_TexCoord[0].st) * 0.5 + texture2D(s[1], gl_TexCoord[0].st.ts) * 0.5; }"""
    def scene(g, u):
        p = build(g, vs, fs)
        checker(g, 0)
        checker(g, 2)
        g.glUniform1i(g.glGetUniformLocation(p, "s[1]"), 2)
        triangle(g)
    differential(scene)


def test_generic_attributes_inside_a_display_list(differential):
    def scene(g, u):
        build(g, ATTRIB_VS, ATTRIB_FS, bindings=(("position", 0), ("weight", 3), ("scale", 5)))
        g.glVertexAttrib1f(5, 1.0)
        lst = g.glGenLists(1)
        g.glNewList(lst, g.GL_COMPILE)
        g.glBegin(g.GL_TRIANGLES)
        for (x, y), weight in (((-1, -1), (1, 0, 0)), ((1, -1), (0, 1, 0)), ((0, 1), (0, 0, 1))):
            g.glVertexAttrib3f(3, *weight)
            g.glVertexAttrib2f(0, x, y)
        g.glEnd()
        g.glEndList()
        g.glCallList(lst)
    differential(scene)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_unfilled_back_faces_keep_their_face(differential, mode):
    fs = "void main() { gl_FragColor = gl_FrontFacing ? gl_Color : vec4(1.0, 0.0, 1.0, 1.0) - gl_Color * 0.5; }"
    def scene(g, u):
        build(g, PASS_VS, fs)
        g.glPolygonMode(g.GL_FRONT_AND_BACK, getattr(g, mode))
        g.glPointSize(3.0)
        triangle(g)
        g.glEnable(g.GL_VERTEX_PROGRAM_TWO_SIDE)
        g.glScalef(-0.6, 0.6, 1)   # mirrored: back facing
        triangle(g)
    differential(scene)


def test_the_version_macro_is_the_shaders(differential):
    fs = """#version 120
    #if __VERSION__ >= 130
    #define texture2D texture
    out vec4 colour;
    #define gl_FragColor colour
    #endif
    void main() { gl_FragColor = vec4(float(__VERSION__) / 255.0, gl_Color.gb, 1.0); }
    """
    def scene(g, u):
        build(g, PASS_VS, fs)
        triangle(g)
    differential(scene)


def test_line_stipple_with_a_program_is_refused(ctx):
    build(gl, PASS_VS, TWO_SIDE_FS)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    with pytest.raises(NotImplementedError, match="line stipple"):
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(-1, 0); gl.glVertex2f(1, 0)
        gl.glEnd()
        ctx.read_pixels()


STATE_FS = """
#version 120
void main() {
    vec4 v[12];
    v[0] = gl_LightSource[1].halfVector * 0.5 + 0.5;
    v[1] = vec4(gl_LightSource[1].spotDirection * 0.5 + 0.5, 1.0);
    v[2] = vec4(gl_LightSource[1].spotCosCutoff, gl_LightSource[1].spotCutoff / 180.0,
                gl_LightSource[1].spotExponent / 128.0, gl_LightSource[1].quadraticAttenuation);
    v[3] = gl_BackMaterial.diffuse;
    v[4] = gl_BackLightProduct[1].specular;
    v[5] = gl_BackLightModelProduct.sceneColor;
    v[6] = vec4(gl_NormalScale * 0.5, gl_Point.size / 10.0, gl_BackMaterial.shininess / 128.0, 1.0);
    v[7] = (gl_ModelViewMatrixInverseTranspose * vec4(0.3, -0.2, 0.5, 0.0)) * 0.5 + 0.5;
    v[8] = (gl_ProjectionMatrixInverse * vec4(0.1, 0.2, 0.3, 1.0)) * 0.25 + 0.5;
    v[9] = gl_TextureEnvColor[2];
    v[10] = gl_EyePlaneT[1] * 0.5 + 0.5;
    v[11] = vec4(gl_Fog.density, gl_Fog.start / 10.0, gl_Fog.end / 10.0, gl_Fog.scale);
    gl_FragColor = clamp(v[int(gl_FragCoord.x) / 8], 0.0, 1.0);
}
"""


def test_built_in_state_reads_as_mesas(differential):
    """Twelve bands, each a group of built-in uniforms as colours: the derived light state (half
    vector, spot values), the back material and its products, gl_NormalScale, gl_Point, inverse and
    transposed matrices, texture environment colours, texgen planes and the fog."""
    def scene(g, u):
        build(g, "void main() { gl_Position = ftransform(); }", STATE_FS)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glOrtho(-1, 1, -1, 1, -2, 2)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glRotatef(30, 1, 1, 0)
        g.glScalef(0.9, 0.9, 0.9)
        g.glLightfv(g.GL_LIGHT1, g.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
        g.glLightfv(g.GL_LIGHT1, g.GL_SPOT_DIRECTION, (0.2, -0.4, -1.0))
        g.glLightf(g.GL_LIGHT1, g.GL_SPOT_CUTOFF, 40.0)
        g.glLightf(g.GL_LIGHT1, g.GL_SPOT_EXPONENT, 12.0)
        g.glLightf(g.GL_LIGHT1, g.GL_QUADRATIC_ATTENUATION, 0.3)
        g.glLightfv(g.GL_LIGHT1, g.GL_SPECULAR, (0.9, 0.6, 0.3, 1.0))
        g.glMaterialfv(g.GL_BACK, g.GL_DIFFUSE, (0.3, 0.7, 0.2, 0.6))
        g.glMaterialfv(g.GL_BACK, g.GL_SPECULAR, (0.5, 0.5, 0.9, 0.8))
        g.glMaterialfv(g.GL_BACK, g.GL_EMISSION, (0.1, 0.0, 0.2, 1.0))
        g.glMaterialf(g.GL_BACK, g.GL_SHININESS, 64.0)
        g.glPointSize(4.0)
        g.glActiveTexture(g.GL_TEXTURE2)
        g.glTexEnvfv(g.GL_TEXTURE_ENV, g.GL_TEXTURE_ENV_COLOR, (0.1, 0.5, 0.9, 0.3))
        g.glActiveTexture(g.GL_TEXTURE1)
        g.glTexGenfv(g.GL_T, g.GL_EYE_PLANE, (0.2, -0.6, 0.4, 0.1))
        g.glActiveTexture(g.GL_TEXTURE0)
        g.glFogf(g.GL_FOG_DENSITY, 0.35)
        g.glFogf(g.GL_FOG_START, 2.0)
        g.glFogf(g.GL_FOG_END, 7.0)
        g.glLoadIdentity()
        g.glRotatef(20, 0, 0, 1)
        g.glScalef(2.0, 1.0, 0.5)   # a modelview whose inverse transpose is not its transpose
        g.glBegin(g.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            g.glVertex2f(x * 0.5, y)
        g.glEnd()
    differential(scene, 96, 8)
