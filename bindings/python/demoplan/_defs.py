"""Definition structs (``dp_*_def``) from keyword arguments, field by field.

Every field of a def is reachable by its C name: ``plan_object(scene, demo,
budget_growth=1.5)`` sets ``dp_plan_def.budget_growth``. Fields left out keep what the
library's ``*_init`` wrote, so the binding holds no copy of any default. The field
list and types come from the generated declarations; the checks here are only what C
cannot see (types, int overflow, array lengths); the library validates the values.
"""

import numbers

from ._args import path_in
from ._arrays import doubles_in
from ._lib import ffi, lib, struct_dict, struct_fields
from .errors import Status, argument_error

#: Short names of the def structs, for default_options().
KINDS = {
    "rank": "dp_rank_def", "mesh_load": "dp_mesh_load_def", "scene": "dp_scene_def",
    "constraints": "dp_scene_constraints", "plan": "dp_plan_def", "robot": "dp_robot_def",
    "ik": "dp_ik_def", "timing": "dp_timing_def", "robot_plan": "dp_robot_plan_def",
    "detect": "dp_detect_def", "tracker": "dp_tracker_def", "calibration": "dp_calibration_def",
    "task_run": "dp_task_run_def",
}

_NEVER_SET = ("struct_size", "user", "reserved")


def new_def(ctype):
    """A def struct filled by its ``<ctype>_init``."""
    d = ffi.new(ctype + " *")
    getattr(lib, ctype + "_init")(d)
    return d


def settable_fields(ctype, exclude=()):
    """{name: field type} of the fields a caller may set."""
    return {name: field.type for name, field in struct_fields(ctype)
            if name not in _NEVER_SET and name not in exclude}


def default_options(kind):
    """The library's defaults of a def (``"plan"``, ``"robot_plan"``, ``"ik"``...) as a dict.

    These are the keyword arguments the matching call accepts; pointers that are NULL
    by default show as None.
    """
    if kind not in KINDS:
        raise argument_error("kind: unknown %r; expected one of %s" % (kind, ", ".join(KINDS)),
                             Status.ERR_UNKNOWN_NAME)
    ctype = KINDS[kind]
    values = struct_dict(new_def(ctype)[0])
    fields = settable_fields(ctype)
    return {k: (None if values[k] == ffi.NULL else values[k])
            if fields[k].kind in ("pointer", "function") else values[k] for k in fields}


def callback(ftype, fn, name):
    """A C callback of type ``ftype`` (a cdef type name or ctype) calling ``fn`` without
    the trailing ``void *user`` argument; int results become 1 or 0."""
    if isinstance(ftype, str):
        ftype = ffi.typeof(ftype)
    if not callable(fn):
        raise argument_error("%s: expected a callable, got %s" % (name, type(fn).__name__))
    wants_int = ftype.result.kind == "primitive"

    def trampoline(*args):  # the last argument is the C `void *user`: closures replace it
        result = fn(*args[:-1])
        return (1 if result else 0) if wants_int else None
    return ffi.callback(ftype, trampoline)


def _set_integer(d, name, value):
    if isinstance(value, bool):
        value = int(value)
    if not isinstance(value, numbers.Integral):
        raise argument_error("%s: expected an int, got %r" % (name, value))
    try:
        setattr(d, name, int(value))
    except OverflowError:
        raise argument_error("%s: %d does not fit the field" % (name, value),
                             Status.ERR_OUT_OF_RANGE)


def set_field(d, name, ftype, value, keep, length=None):
    """Sets one field of the def struct ``d``; buffers and callbacks go to ``keep``."""
    kind = ftype.kind
    if kind == "primitive" and ftype.cname in ("double", "float"):
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise argument_error("%s: expected a number, got %r" % (name, value))
        setattr(d, name, float(value))
    elif kind == "primitive":
        _set_integer(d, name, value)
    elif kind == "array":
        arr = doubles_in(value, (ftype.length,), name)
        if value is None:
            raise argument_error("%s: expected %d numbers, got None" % (name, ftype.length))
        ffi.memmove(getattr(d, name), arr.ptr, ffi.sizeof(ftype))
    elif kind == "function":
        cb = ffi.NULL if value is None else callback(ftype, value, name)
        keep.append(cb)
        setattr(d, name, cb)
    elif kind == "pointer" and ftype.item.cname == "char":
        buf = ffi.NULL if value is None else ffi.new("char[]", path_in(value, name))
        keep.append(buf)
        setattr(d, name, buf)
    elif kind == "pointer" and ftype.item.cname == "double":
        if value is not None and length is None:
            raise argument_error("%s: its length is not known here" % name)
        arr = doubles_in(value, (length,), name)
        keep.append(arr)
        setattr(d, name, arr.ptr)
    else:
        raise argument_error("%s: a %s field is set through its own argument"
                             % (name, ftype.cname))


def make_def(ctype, options, keep, lengths=None, exclude=()):
    """A def with the library's defaults and the given ``options`` (a dict) set.

    ``lengths`` gives the element count of pointer-to-double fields (e.g. the robot's
    dof for ``seed``). Unknown names raise DP_ERR_UNKNOWN_NAME listing the fields.
    """
    d = new_def(ctype)
    fields = settable_fields(ctype, exclude)
    for name, value in options.items():
        if name not in fields:
            raise argument_error("%r is not an option of %s; options: %s"
                                 % (name, ctype, ", ".join(fields)), Status.ERR_UNKNOWN_NAME)
        set_field(d, name, fields[name], value, keep, (lengths or {}).get(name))
    return d
