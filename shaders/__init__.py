"""The GLSL templates the shader generator specializes (glcompat.shadergen).  The folder is a package
only so that pyproject's package-dir can ship it as ``glcompat.shaders``: the wheel copies it into the
installed package, and an editable install maps the name to this folder."""
