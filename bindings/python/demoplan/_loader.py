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
    libdir = os.path.normpath(os.path.join(package_dir, _install_location.LIBDIR))
    return [os.path.join(libdir, SONAME)]


def _guessed_candidates(package_dir):
    """<prefix>/lib, lib64 and lib/<multiarch> above <prefix>/lib*/python3*/*-packages/demoplan."""
    parents = []  # package_dir's parent, grandparent, ... (os.path: pathlib costs 5-40 ms)
    d = package_dir
    while os.path.dirname(d) != d:
        d = os.path.dirname(d)
        parents.append(d)
    if len(parents) < 4:
        return []
    libdirs = [parents[2]]  # <prefix>/lib (or lib/<multiarch>) itself
    prefix = parents[3]
    libdirs += [os.path.join(prefix, "lib"), os.path.join(prefix, "lib64")]
    multiarch = sysconfig.get_config_var("MULTIARCH")
    if multiarch:
        libdirs.append(os.path.join(prefix, "lib", multiarch))
    return [os.path.join(d, SONAME) for d in libdirs]


def candidate_paths():
    """Library files the package would try, in order (not counting the environment variable)."""
    package_dir = os.path.dirname(os.path.realpath(__file__))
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
        tried.append(path)
        if os.path.isfile(path):
            try:
                return ffi.dlopen(path), path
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
