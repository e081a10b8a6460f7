"""The process-wide log callback.

One cffi callback is created once and kept for the life of the module, so no C
function pointer the library holds can ever be garbage-collected, even while a
message is being delivered on another thread as the sink is swapped.

Thread caveat: the library calls the sink on whichever thread calls into demoplan,
including threads other than the one that installed it. cffi takes the GIL for
the duration of the call, so the sink runs like any Python code, but it must be
thread-safe, quick, and should not call demoplan itself (that would replace the
calling thread's last-error message). An exception raised by the sink cannot reach
the C caller: Python reports it as unraisable (on stderr) and the library goes on.
"""

import atexit
import threading

from ._lib import MACROS, ffi, lib
from .errors import Status, argument_error

LOG_DEBUG = MACROS["DP_LOG_DEBUG"]
LOG_INFO = MACROS["DP_LOG_INFO"]
LOG_WARNING = MACROS["DP_LOG_WARNING"]
LOG_ERROR = MACROS["DP_LOG_ERROR"]

_LEVEL_NAMES = {"debug": LOG_DEBUG, "info": LOG_INFO, "warning": LOG_WARNING, "error": LOG_ERROR}

_lock = threading.Lock()
_sink = None  # the Python callable messages go to, or None


def _deliver(level, message, user):
    sink = _sink
    if sink is not None:
        sink(int(level), ffi.string(message).decode("utf-8", "replace") if message else "")


_TRAMPOLINE = ffi.callback("dp_log_fn", _deliver)  # module-lifetime reference: never collected


def level_value(level):
    """A log level given as LOG_* or its name ("debug", "info", "warning", "error")."""
    if isinstance(level, str):
        try:
            return _LEVEL_NAMES[level.lower()]
        except KeyError:
            raise argument_error("min_level: unknown log level %r; expected one of %s"
                                 % (level, ", ".join(_LEVEL_NAMES)), Status.ERR_UNKNOWN_NAME)
    return int(level)


def set_log_callback(fn, min_level=LOG_INFO):
    """Sends the library's log messages at ``min_level`` and above to ``fn(level, message)``.

    ``fn`` gets the level (LOG_DEBUG..LOG_ERROR) and the message as a str. ``None``
    restores the default, which discards everything. ``min_level`` is a LOG_* value
    or a level name. See the module documentation for the thread caveat.
    Raises DemoplanError(DP_ERR_OUT_OF_RANGE) for an unknown level number.
    """
    global _sink
    if fn is not None and not callable(fn):
        raise argument_error("fn: expected a callable or None, got %s" % type(fn).__name__)
    level = level_value(min_level)
    with _lock:
        previous = _sink
        _sink = fn
        try:
            lib.dp_set_log_callback(ffi.NULL if fn is None else _TRAMPOLINE, ffi.NULL, level)
        except Exception:
            _sink = previous  # the library kept its sink too
            raise

def log_to_logging(logger=None, min_level=LOG_INFO):
    """Routes the library's messages to a :mod:`logging` logger (default ``"demoplan"``)."""
    import logging
    logger = logger or logging.getLogger("demoplan")
    levels = {LOG_DEBUG: logging.DEBUG, LOG_INFO: logging.INFO,
              LOG_WARNING: logging.WARNING, LOG_ERROR: logging.ERROR}
    set_log_callback(lambda level, message: logger.log(levels.get(level, logging.ERROR), message),
                     min_level)


@atexit.register
def _uninstall():
    # No Python callback may run while the interpreter is being torn down.
    try:
        lib.dp_set_log_callback(ffi.NULL, ffi.NULL, LOG_ERROR)
    except Exception:
        pass
