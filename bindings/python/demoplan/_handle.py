"""Ownership of C objects: each Python wrapper frees its handle exactly once."""

import threading

from .errors import Status, argument_error

_close_lock = threading.Lock()


class Handle:
    """Base of the wrappers of demoplan's opaque objects.

    A handle is freed by :meth:`close`, by leaving a ``with`` block, or when the
    wrapper is garbage-collected, whichever comes first; never twice. Using a closed
    wrapper raises DemoplanError(DP_ERR_INVALID_STATE). The wrapped objects are
    immutable (except a scene being built), so copies share the same handle.
    Subclasses set ``_destroy`` to the C destroy function and ``_factories`` to the
    names of their constructors.
    """

    _destroy = None
    _factories = ""

    def __init__(self, *args, **kwargs):
        raise TypeError("%s objects are made by %s" % (type(self).__name__, self._factories))

    @classmethod
    def _adopt(cls, ptr):
        """Wraps a non-NULL pointer that the caller owns and hands over."""
        obj = object.__new__(cls)
        obj._ptr = ptr
        return obj

    @property
    def _handle(self):
        ptr = getattr(self, "_ptr", None)
        if ptr is None:
            raise argument_error("%s is closed" % type(self).__name__, Status.ERR_INVALID_STATE)
        return ptr

    @property
    def closed(self):
        """True once the C object has been freed."""
        return getattr(self, "_ptr", None) is None

    def close(self):
        """Frees the C object now; further calls do nothing."""
        with _close_lock:
            ptr = getattr(self, "_ptr", None)
            self._ptr = None
        if ptr is not None:
            type(self)._destroy(ptr)

    def __enter__(self):
        self._handle  # refuse a closed object
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the library may be gone already
            pass

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __reduce__(self):
        raise TypeError("%s objects cannot be pickled" % type(self).__name__)
