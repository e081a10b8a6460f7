"""Locating and loading the demoplan shared library.

Search order:

1. the ``DEMOPLAN_LIBRARY`` environment variable (a path to the library file; if it is
   set and cannot be loaded, that is an error: nothing else is tried);
2. the install location, as recorded by the CMake install rule in
   ``_install_location.py`` next to this file;
3. ``<prefix>/lib*`` guessed from this package's own path, for installs made by hand;
4. the dynamic linker's own search (``LD_LIBRARY_PATH``, ``ldconfig`` cache) for the
   versioned soname.

The library is opened with cffi (``ffi.dlopen``) and the declarations generated from
demoplan.h (``_cdecl.py``); no ctypes.
"""

import os
import sys
import sysconfig
from pathlib import Path

LIBRARY_ENV = "DEMOPLAN_LIBRARY"

#: The major version this package is written for (the soname's number).
ABI_MAJOR = 0

if sys.platform == "darwin":
    SONAME = "libdemoplan.%d.dylib" % ABI_MAJOR
elif sys.platform == "win32":
    SONAME = "demoplan.dll"
else:
    SONAME = "libdemoplan.so.%d" % ABI_MAJOR


def _recorded_candidates(package_dir):
    """The library directory written by the install rule, if this is an installed copy."""
    try:
        from . import _install_location  # generated at install time; absent in a source tree
    except ImportError:
        return []
    libdir = Path(_install_location.LIBDIR)
    if not libdir.is_absolute():
        libdir = Path(os.path.normpath(package_dir / libdir))
    return [libdir / SONAME]


def _guessed_candidates(package_dir):
    """<prefix>/lib, lib64 and lib/<multiarch> above <prefix>/lib*/python3*/*-packages/demoplan."""
    parents = package_dir.parents
    if len(parents) < 4:
        return []
    libdirs = [parents[2]]  # <prefix>/lib (or lib/<multiarch>) itself
    prefix = parents[3]
    libdirs += [prefix / "lib", prefix / "lib64"]
    multiarch = sysconfig.get_config_var("MULTIARCH")
    if multiarch:
        libdirs.append(prefix / "lib" / multiarch)
    return [d / SONAME for d in libdirs]


def candidate_paths():
    """Library files the package would try, in order (not counting the environment variable)."""
    package_dir = Path(__file__).resolve().parent
    seen = []
    for path in _recorded_candidates(package_dir) + _guessed_candidates(package_dir):
        if path not in seen:
            seen.append(path)
    return seen


def load(ffi):
    """Opens the library with ``ffi.dlopen``; returns ``(lib, path or name it was loaded from)``.

    Raises ImportError, naming every place tried, when no library can be loaded.
    """
    explicit = os.environ.get(LIBRARY_ENV)
    if explicit:
        try:
            return ffi.dlopen(explicit), explicit
        except OSError as e:
            raise ImportError("demoplan: %s=%r cannot be loaded: %s" % (LIBRARY_ENV, explicit, e))

    tried = []
    for path in candidate_paths():
        tried.append(str(path))
        if path.is_file():
            try:
                return ffi.dlopen(str(path)), str(path)
            except OSError as e:
                tried[-1] += " (%s)" % e
    tried.append(SONAME)
    try:
        return ffi.dlopen(SONAME), SONAME
    except OSError:
        pass
    raise ImportError(
        "demoplan: cannot find the shared library %s; set %s to its path. Tried: %s"
        % (SONAME, LIBRARY_ENV, ", ".join(tried)))
