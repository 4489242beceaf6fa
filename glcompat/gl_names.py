"""Reverse lookup of GL enum values, for error messages."""
from . import constants as _c

_NAMES = {}
for _name, _value in sorted(vars(_c).items(), reverse=True):
    if _name.startswith("GL_") and isinstance(_value, int) and not _name.endswith("_BIT"):
        if not any(_name.endswith(s) for s in ("_EXT", "_ARB", "_NV", "_SGIX", "_SGIS", "_APPLE", "_ATI",
                                                "_AMD", "_IBM", "_INTEL", "_MESA", "_OES", "_KHR", "_3DFX",
                                                "_SUN", "_HP", "_PGI", "_SGI", "_WIN", "_OML", "_REND", "_S3",
                                                "_GREMEDY", "_QCOM", "_MESAX", "_INGR", "_SUNX", "_OVR")):
            _NAMES[_value] = _name  # the core name wins over extension aliases


def name_of(value):
    try:
        v = int(value)
    except (TypeError, ValueError):
        return repr(value)
    name = _NAMES.get(v)
    return f"{name} (0x{v:04X})" if name else f"0x{v:04X}"
