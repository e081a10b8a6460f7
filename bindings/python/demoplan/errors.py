"""Status codes and the DemoplanError exception.

Every failure of the C library becomes a :class:`DemoplanError` that carries the
status code (an ``int``; a :class:`Status` member when the code is known), its
symbolic name (``"DP_ERR_PARSE"``) and the message of ``dp_last_error()``, which
names the argument, index, row or field at fault.
"""

import enum


class Status(enum.IntEnum):
    """The ``dp_status`` codes of demoplan.h (values fixed forever)."""

    OK = 0
    ERR_INVALID_ARGUMENT = -1
    ERR_NULL_POINTER = -2
    ERR_OUT_OF_RANGE = -3
    ERR_NOT_FINITE = -4
    ERR_BAD_QUATERNION = -5
    ERR_IO = -6
    ERR_PARSE = -7
    ERR_BUFFER_TOO_SMALL = -8
    ERR_OUT_OF_MEMORY = -9
    ERR_INTERNAL = -10
    ERR_UNKNOWN_NAME = -11
    ERR_BAD_TIMESTAMPS = -12
    ERR_TOO_FEW_POSES = -13
    ERR_BAD_STRUCT_SIZE = -14
    ERR_BAD_MESH = -15
    ERR_UNSUPPORTED = -16
    ERR_IN_COLLISION = -17
    ERR_OUT_OF_BOUNDS = -18
    ERR_INVALID_STATE = -19
    ERR_CANCELLED = -20
    ERR_TIMEOUT = -21
    ERR_INCONSISTENT = -22

    @property
    def c_name(self):
        """The C macro's name, e.g. ``"DP_ERR_PARSE"``."""
        return "DP_" + self.name


def status_name(status):
    """Symbolic C name of a status code (``"DP_ERR_IO"``), or ``"status <n>"`` if unknown."""
    try:
        return Status(status).c_name
    except ValueError:
        return "status %d" % status


class DemoplanError(Exception):
    """A demoplan call failed.

    Attributes:
        status: the ``dp_status`` code (negative ``int``; a :class:`Status` when known).
        name: its symbolic name, e.g. ``"DP_ERR_BAD_QUATERNION"``.
        message: the library's message (``dp_last_error()``), or the binding's own
            message for an argument it rejected before calling the library.
    """

    def __init__(self, status, message):
        try:
            status = Status(status)
        except ValueError:
            status = int(status)
        self.status = status
        self.name = status_name(status)
        self.message = message
        super().__init__("%s: %s" % (self.name, message))

    def __reduce__(self):
        return (type(self), (int(self.status), self.message))


def argument_error(message, status=Status.ERR_INVALID_ARGUMENT):
    """A DemoplanError for an argument the binding rejects itself (wrong shape or type)."""
    return DemoplanError(status, message)
