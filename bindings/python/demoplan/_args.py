"""Scalar arguments for the C library: paths, names, ints and doubles.

These checks are light (types, and int32 overflow that C would truncate
silently); the library validates the values themselves and names the field.
"""

import numbers
import os

from ._cdecl import ffi
from .errors import Status, argument_error

_INT32 = (-2 ** 31, 2 ** 31 - 1)


def path_in(path, name="path"):
    """A str or os.PathLike as bytes for a ``const char *``; None is NULL."""
    if path is None:
        return ffi.NULL
    try:
        return os.fsencode(path)
    except TypeError:
        raise argument_error("%s: expected a file path, got %s" % (name, type(path).__name__))


def name_in(text, name="name"):
    """A str name as UTF-8 bytes; None is NULL."""
    if text is None:
        return ffi.NULL
    if not isinstance(text, str):
        raise argument_error("%s: expected a str, got %s" % (name, type(text).__name__))
    return text.encode("utf-8")


def int_field(value, field):
    """An int that fits an int32_t field; the library checks the real range."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise argument_error("%s: expected an int, got %r" % (field, value))
    if not _INT32[0] <= value <= _INT32[1]:
        raise argument_error("%s: %d is out of range" % (field, value), Status.ERR_OUT_OF_RANGE)
    return int(value)


def float_field(value, field):
    """A real number for a double field (NaN passes: the library reports it)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise argument_error("%s: expected a number, got %r" % (field, value))
    return float(value)


def index_in(i, n, what):
    """A Python index (negative counts from the end) as a size_t for a container of n.

    Indices past the end are passed on for the library to report.
    """
    if isinstance(i, bool) or not isinstance(i, numbers.Integral):
        raise argument_error("index: expected an int, got %s" % type(i).__name__)
    i = int(i)
    if i < 0:
        if i + n < 0:
            raise argument_error("index %d is out of range for %d %s" % (i, n, what),
                                 Status.ERR_OUT_OF_RANGE)
        i += n
    return i


def strings_in(values, name, keep):
    """A ``const char *const *`` array of str/paths (kept alive in ``keep``)."""
    if isinstance(values, (str, bytes)):
        raise argument_error("%s: expected a list of strings, got one string" % name)
    items = [ffi.new("char[]", path_in(v, "%s[%d]" % (name, i))) for i, v in enumerate(values)]
    arr = ffi.new("char *[]", items)
    keep.extend(items)
    keep.append(arr)
    return arr, len(items)
