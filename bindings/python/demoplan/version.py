"""Version of the loaded library, status strings and the thread's last error."""

from ._lib import MACROS, lib, library_path as _library_path, text

#: Version of the C header this package was generated from.
HEADER_VERSION = (MACROS["DP_VERSION_MAJOR"], MACROS["DP_VERSION_MINOR"], MACROS["DP_VERSION_PATCH"])


def version_number():
    """The loaded library's version as MAJOR*10000 + MINOR*100 + PATCH."""
    return int(lib.dp_version_number())


def version_string():
    """The loaded library's version, ``"MAJOR.MINOR.PATCH"``."""
    return text(lib.dp_version_string(), "ascii")


def version_tuple():
    """The loaded library's version as ``(major, minor, patch)``."""
    n = version_number()
    return (n // 10000, n // 100 % 100, n % 100)


def status_string(status):
    """The library's English text for a status code, e.g. ``"DP_ERR_PARSE: malformed input"``."""
    return text(lib.dp_status_string(int(status)))


def last_error():
    """The message of the last failure on this thread (``""`` if none).

    Rarely needed: every DemoplanError already carries the message of its failure.
    """
    return text(lib.dp_last_error())


def clear_error():
    """Clears this thread's last error message."""
    lib.dp_clear_error()


def library_path():
    """Path (or name) of the shared library that was loaded."""
    return _library_path
