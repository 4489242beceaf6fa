"""Running a GL call sequence and collecting the GL error after each call made outside
glBegin/glEnd (glGetError is itself illegal between them); shared by Mesa's side and glcompat's.

With error checking on, PyOpenGL and glcompat raise the error (and consume the flag); with it off,
glGetError returns it.  Either way the code recorded is the error that call left.
"""
BEGIN, END = "glBegin", "glEnd"
PRIMITIVE_MODES = range(10)


def run_sequence(gl, glu, seq):
    inside = False
    codes = []
    for name, args in seq:
        module = glu if name.startswith("glu") else gl
        raised = None
        try:
            getattr(module, name)(*args)
        except Exception as exc:  # GLError of either library
            if not hasattr(exc, "err"):
                raise
            raised = int(exc.err)
        if name == BEGIN and not inside and args[0] in PRIMITIVE_MODES and raised is None:
            inside = True
        elif name == END and inside:
            inside = False
        if inside:
            codes.append(None)
        else:
            pending = int(gl.glGetError())
            codes.append(raised if raised is not None else pending)
    return codes
