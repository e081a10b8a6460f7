"""Status codes and the DemoplanError exception.

Every failure of the C library becomes a :class:`DemoplanError` that carries the
status code (an ``int``; a :class:`Status` member when the code is known), its
symbolic name (``"DP_ERR_PARSE"``) and the message of ``dp_last_error()``, which
names the argument, index, row or field at fault.
"""

import enum

from ._cdecl import MACROS


class _StatusEnum(enum.IntEnum):
    """Base of :class:`Status`, whose members are the header's DP_OK and DP_ERR_* macros."""

    @property
    def c_name(self):
        """The C macro's name, e.g. ``"DP_ERR_PARSE"``."""
        return "DP_" + self.name


#: The ``dp_status`` codes of demoplan.h (values fixed forever), e.g. ``Status.ERR_IO``.
Status = _StatusEnum("Status", sorted(
    ((name[len("DP_"):], value) for name, value in MACROS.items()
     if name == "DP_OK" or name.startswith("DP_ERR_")), key=lambda item: -item[1]),
    module=__name__)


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
