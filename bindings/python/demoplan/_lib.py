"""The loaded library, bound through the declarations generated from demoplan.h.

``lib.dp_xxx`` calls the C function. Functions declared as returning ``dp_status``
raise :class:`DemoplanError` (with ``dp_last_error()``) instead of returning a
failure, so call sites never test status codes. A function the loaded library does
not export (an older build) raises ``DP_ERR_UNSUPPORTED`` when called, so the rest of
the package keeps working.
"""

import types

from . import _loader
from ._cdecl import MACROS, STATUS_FUNCTIONS, ffi
from .errors import DemoplanError, Status

_raw, library_path = _loader.load(ffi)


def _checked(fn, name):
    last_error = _raw.dp_last_error

    def call(*args):
        try:
            status = fn(*args)
        except OverflowError as e:  # an int argument that its C type cannot hold
            raise DemoplanError(Status.ERR_OUT_OF_RANGE, "%s: %s" % (name, e))
        except TypeError as e:  # e.g. a str where C takes a number
            raise DemoplanError(Status.ERR_INVALID_ARGUMENT, "%s: %s" % (name, e))
        if status != 0:
            raise DemoplanError(status, ffi.string(last_error()).decode("utf-8", "replace"))
        return status
    call.__name__ = name
    return call


def _missing(name):
    def stub(*args):
        raise DemoplanError(Status.ERR_UNSUPPORTED,
                            "%s is not exported by the loaded library %s" % (name, library_path))
    stub.__name__ = name
    return stub


def _bind_all():
    ns = types.SimpleNamespace()
    missing = []
    for name in dir(_raw):  # every function the header declares
        try:
            fn = getattr(_raw, name)
        except AttributeError:
            missing.append(name)
            setattr(ns, name, _missing(name))
            continue
        setattr(ns, name, _checked(fn, name) if name in STATUS_FUNCTIONS else fn)
    return ns, tuple(missing)


#: Namespace of bound C functions: ``lib.dp_demo_count(ptr)``.
lib, missing_symbols = _bind_all()

if "dp_version_number" in missing_symbols:
    raise ImportError("demoplan: %s does not export dp_version_number" % library_path)
if lib.dp_version_number() // 10000 != MACROS["DP_VERSION_MAJOR"]:
    raise ImportError("demoplan: %s is version %s; this package needs major version %d"
                      % (library_path, ffi.string(lib.dp_version_string()).decode(),
                         MACROS["DP_VERSION_MAJOR"]))


def text(ptr, encoding="utf-8"):
    """A ``const char *`` result as str, or None for NULL."""
    return None if ptr == ffi.NULL else ffi.string(ptr).decode(encoding, "replace")


def struct_fields(ctype):
    """[(name, CField)] of a struct type (a name or ctype)."""
    t = ctype if isinstance(ctype, ffi.CType) else ffi.typeof(ctype)
    ffi.sizeof(t)  # completes a struct cffi builds lazily (.fields asserts on it)
    return t.fields


def struct_dict(cdata):
    """A struct's fields as a dict (arrays as lists, strings decoded, NULL as None)."""
    out = {}
    for name, field in struct_fields(ffi.typeof(cdata)):
        value = getattr(cdata, name)
        if field.type.kind == "array":
            value = list(value)
        elif field.type.kind == "pointer" and field.type.item.cname == "char":
            value = text(value)
        out[name] = value
    return out


__all__ = ["ffi", "lib", "library_path", "missing_symbols", "text", "struct_fields", "struct_dict",
           "MACROS"]
