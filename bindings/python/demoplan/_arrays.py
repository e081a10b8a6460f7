"""Conversion between Python values and the C library's double/uint32 buffers.

Inputs may be numpy arrays (when numpy is importable) or nested sequences of numbers.
``None`` becomes a NULL pointer so that the C library reports DP_ERR_NULL_POINTER
itself. Outputs are numpy arrays when numpy is importable, nested lists otherwise.
numpy is imported by the first call that converts an array, not by ``import demoplan``
(importing it takes about 100 ms, most of a bare import's time).
"""

import math
import numbers

from ._cdecl import ffi
from .errors import Status, argument_error

_numpy = False  # not tried yet; then the module, or None when it cannot be imported


def numpy():
    """The numpy module, imported on first use, or None (numpy is optional)."""
    global _numpy
    if _numpy is False:
        try:
            import numpy as module
        except ImportError:
            module = None
        _numpy = module
    return _numpy


def __getattr__(name):
    # HAVE_NUMPY: True when numpy is importable (outputs are then numpy arrays). Computed
    # when first asked for, which imports numpy.
    if name == "HAVE_NUMPY":
        return numpy() is not None
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


def _shape_text(shape):
    return "(" + ", ".join("n" if d is None else str(d) for d in shape) + ")"


class InArray:
    """A C view of an input value: ``.ptr`` (a cdata; NULL for None) and ``.rows``."""

    __slots__ = ("ptr", "rows", "_keep")

    def __init__(self, ptr, rows, keep):
        self.ptr = ptr
        self.rows = rows
        self._keep = keep  # the buffer ptr points into


def _numpy_in(value, shape, name, ctype, kinds):
    """``ctype`` is "double" or "uint32_t"."""
    np = numpy()
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as e:
        raise argument_error("%s: not an array of numbers (%s)" % (name, e))
    if arr.dtype.kind not in kinds:
        raise argument_error("%s: expected numbers of shape %s, got dtype %s"
                             % (name, _shape_text(shape), arr.dtype))
    if arr.size == 0 and len(shape) == 2:
        arr = arr.reshape(0, shape[1])
    if arr.ndim != len(shape) or any(d is not None and d != s for d, s in zip(shape, arr.shape)):
        raise argument_error("%s: expected shape %s, got %s"
                             % (name, _shape_text(shape), arr.shape))
    arr = np.ascontiguousarray(arr, dtype=np.float64 if ctype == "double" else np.uint32)
    return InArray(ffi.from_buffer(ctype + "[]", arr), arr.shape[0] if arr.ndim else 1, arr)


def _sequence(value, name):
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise argument_error("%s: expected a sequence of numbers, got %s"
                             % (name, type(value).__name__))
    return value


def _number(x, name):
    if not isinstance(x, numbers.Real):
        raise argument_error("%s: expected a number, got %s" % (name, type(x).__name__))
    return float(x)


def _flatten(value, shape, name):
    """Nested sequence -> (flat list of floats, rows), checking the shape."""
    outer = _sequence(value, name)
    if shape[0] is not None and len(outer) != shape[0]:
        raise argument_error("%s: expected %d items, got %d" % (name, shape[0], len(outer)))
    if len(shape) == 1:
        return [_number(x, "%s[%d]" % (name, i)) for i, x in enumerate(outer)], len(outer)
    flat = []
    for i, row in enumerate(outer):
        row = _sequence(row, "%s[%d]" % (name, i))
        if len(row) != shape[1]:
            raise argument_error("%s[%d]: expected %d numbers, got %d"
                                 % (name, i, shape[1], len(row)))
        flat.extend(_number(x, "%s[%d][%d]" % (name, i, j)) for j, x in enumerate(row))
    return flat, len(outer)


def doubles_in(value, shape, name):
    """Input doubles of ``shape`` (a tuple; None for any length) as an InArray."""
    if value is None:
        return InArray(ffi.NULL, 0, None)
    if numpy() is not None:
        return _numpy_in(value, shape, name, "double", "biuf")
    flat, rows = _flatten(value, shape, name)
    buf = ffi.new("double[]", flat)
    return InArray(buf, rows, buf)


def indices_in(value, name):
    """Input triangle indices, shape (n, 3), as uint32; negative or fractional is an error."""
    if value is None:
        return InArray(ffi.NULL, 0, None)
    np = numpy()
    if np is not None:
        arr = np.asarray(value)
        if arr.dtype.kind == "f":
            if not np.all(np.isfinite(arr)) or np.any(arr != np.floor(arr)):
                raise argument_error("%s: indices must be whole numbers" % name,
                                     Status.ERR_BAD_MESH)
        if arr.dtype.kind in "iuf" and arr.size and (arr.min() < 0 or arr.max() > 0xFFFFFFFF):
            raise argument_error("%s: indices must be in 0..4294967295" % name,
                                 Status.ERR_BAD_MESH)
        return _numpy_in(arr, (None, 3), name, "uint32_t", "iuf")
    flat, rows = _flatten(value, (None, 3), name)
    for k, x in enumerate(flat):
        if not (x == math.floor(x) and 0 <= x <= 0xFFFFFFFF):
            raise argument_error("%s[%d][%d]: %r is not a vertex index" % (name, k // 3, k % 3, x),
                                 Status.ERR_BAD_MESH)
    buf = ffi.new("uint32_t[]", [int(x) for x in flat])
    return InArray(buf, rows, buf)


class OutArray:
    """An output buffer of a given shape; ``.ptr`` for C, ``.value()`` once filled."""

    __slots__ = ("ptr", "_shape", "_buf")
    _ctype = "double"
    _dtype = "float64"

    def __init__(self, *shape):
        self._shape = shape
        np = numpy()
        if np is not None:
            self._buf = np.empty(shape, dtype=self._dtype)
            self.ptr = ffi.from_buffer(self._ctype + "[]", self._buf, require_writable=True)
        else:
            self._buf = ffi.new(self._ctype + "[]", math.prod(shape))
            self.ptr = self._buf

    def value(self):
        """The filled buffer: a numpy array, or (nested) lists."""
        if numpy() is not None:
            return self._buf
        return nest(list(self._buf), self._shape)


class OutDoubles(OutArray):
    """An output buffer of doubles."""

    __slots__ = ()


class OutIndices(OutArray):
    """An output buffer of uint32 vertex indices."""

    __slots__ = ()
    _ctype = "uint32_t"
    _dtype = "uint32"


def nest(flat, shape):
    """Reshapes a flat list into nested lists of ``shape`` (1 or 2 dimensions)."""
    if len(shape) == 1:
        return flat
    cols = shape[1]
    return [flat[i * cols:(i + 1) * cols] for i in range(shape[0])]


def from_c_array(carray):
    """A small C double array (a struct field) as a numpy array or list."""
    values = list(carray)
    np = numpy()
    return np.array(values) if np is not None else values


def read_rows(fn, handle, cols=None):
    """Calls a (handle, out, capacity, count) getter twice: the row count, then the rows.

    Returns (rows,) values for ``cols`` None, else (rows, cols): capacity and count are
    in rows (poses, points), as every such getter of demoplan.h counts them.
    """
    count = ffi.new("size_t *")
    fn(handle, ffi.NULL, 0, count)
    out = OutDoubles(count[0]) if cols is None else OutDoubles(count[0], cols)
    fn(handle, out.ptr, count[0], count)
    return out.value()


def read_structs(fn, handle, ctype, convert, *args):
    """Calls a (handle, [args], out, capacity, count) getter of structs twice.

    Returns ``[convert(struct) ...]``, converted while the buffer is alive (a struct
    element does not keep its array's memory).
    """
    count = ffi.new("size_t *")
    fn(handle, *args, ffi.NULL, 0, count)
    buf = ffi.new(ctype + "[]", count[0])
    fn(handle, *args, buf, count[0], count)
    return [convert(buf[i]) for i in range(count[0])]
