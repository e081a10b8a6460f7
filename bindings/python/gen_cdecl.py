#!/usr/bin/env python3
"""Generates demoplan/_cdecl.py, the binding's declarations, from include/demoplan.h.

    python3 bindings/python/gen_cdecl.py [--header H] [--cc CC] [--output F] [--check]

The header is run through the C preprocessor (with empty <stddef.h>/<stdint.h>: cffi
knows those types) and parsed by cffi into an out-of-line ABI-mode module, which needs
only _cffi_backend at run time. Macros (statuses, DP_*_...) are evaluated by compiling
a small probe with the same compiler, so a computed value like DP_VERSION_NUMBER is
right. `--check` compares instead of writing and fails if the file is stale.

Needs cffi with pycparser (Debian: python3-cffi) and a C compiler; the package itself
needs neither.
"""

import argparse
import contextlib
import io
import os
import re
import shlex
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_HEADER = os.path.join(HERE, "..", "..", "include", "demoplan.h")
DEFAULT_OUTPUT = os.path.join(HERE, "demoplan", "_cdecl.py")
MODULE = "demoplan._cdecl"

_OBJECT_MACRO = re.compile(r"^#define (DP_[A-Z0-9_]+) (.+)$")


def _run(cmd, **kwargs):
    result = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        sys.exit("gen_cdecl: %s failed:\n%s" % (" ".join(cmd), result.stderr))
    return result.stdout


def _preprocess(cc, header, extra):
    """(declarations, macro names) of the header as a C compiler sees it."""
    with tempfile.TemporaryDirectory() as fake:
        for name in ("stddef.h", "stdint.h"):
            open(os.path.join(fake, name), "w").close()
        base = cc + ["-E", "-nostdinc", "-I", fake, "-DDEMOPLAN_STATIC"] + extra + [header]
        decls = _run(base[:1] + ["-P"] + base[1:])
        macros = _run(base[:1] + ["-dM"] + base[1:])
    names = sorted(m.group(1) for m in map(_OBJECT_MACRO.match, macros.splitlines())
                   if m and m.group(1) != "DP_API")
    return decls, names


_PROBE = r"""
#include <stdio.h>
#include "demoplan.h"
static void i(const char *n, long long v) { printf("%s int %lld\n", n, v); }
static void u(const char *n, unsigned long long v) { printf("%s int %llu\n", n, v); }
static void d(const char *n, double v) { printf("%s float %a\n", n, v); }
static void s(const char *n, const char *v) { printf("%s str %s\n", n, v); }
#define P(m) _Generic((m), unsigned int: u, unsigned long: u, unsigned long long: u, \
  float: d, double: d, char *: s, const char *: s, default: i)(#m, m);
int main(void) {
"""


def _macro_values(cc, header, names, workdir):
    """{name: int, float or str}, evaluated by the compiler."""
    src = os.path.join(workdir, "macro_probe.c")
    exe = os.path.join(workdir, "macro_probe")
    with open(src, "w") as f:
        f.write(_PROBE + "".join("  P(%s)\n" % n for n in names) + "  return 0;\n}\n")
    _run(cc + ["-std=c11", "-I", os.path.dirname(os.path.abspath(header)), src, "-o", exe])
    values = {}
    for line in _run([exe]).splitlines():
        name, kind, text = line.split(" ", 2)
        values[name] = {"int": int, "float": float.fromhex, "str": str}[kind](text)
    return values


def _status_functions(decls):
    """Names of the functions declared as returning dp_status (not plain int32_t)."""
    import pycparser
    from pycparser import c_ast
    ast = pycparser.CParser().parse(
        "typedef int int32_t; typedef int uint32_t; typedef int int64_t; typedef int uint64_t;"
        "typedef int size_t; typedef int uint8_t;\n" + decls)
    found = []
    for node in ast.ext:
        if isinstance(node, c_ast.Decl) and isinstance(node.type, c_ast.FuncDecl):
            ret = node.type.type
            if isinstance(ret, c_ast.TypeDecl) and getattr(ret.type, "names", None) == ["dp_status"]:
                found.append(node.name)
    return sorted(found)


def generate(header=DEFAULT_HEADER, cc=None, extra=()):
    """The text of _cdecl.py for this header."""
    import cffi
    cc = shlex.split(cc or os.environ.get("CC") or "cc")
    header = os.path.abspath(header)
    decls, names = _preprocess(cc, header, list(extra))
    with tempfile.TemporaryDirectory() as work:
        values = _macro_values(cc, header, names, work)
        ffi = cffi.FFI()
        ffi.cdef(decls)
        ffi.set_source(MODULE, None)
        target = os.path.join(work, "_cdecl.py")
        with contextlib.redirect_stdout(io.StringIO()):  # cffi prints "generating ..."
            ffi.emit_python_code(target)
        with open(target) as f:
            emitted = f.read()
    lines = [
        '"""GENERATED from include/demoplan.h by bindings/python/gen_cdecl.py: do not edit.',
        "",
        "ffi: the header's types and functions (cffi, out-of-line ABI mode; ffi.dlopen the",
        "library). MACROS: every DP_* object-like macro's value. STATUS_FUNCTIONS: the",
        'functions that return dp_status.',
        '"""',
        "",
        emitted.replace("# auto-generated file\n", "").strip(),
        "",
        "MACROS = {",
    ]
    lines += ["    %r: %r," % (n, values[n]) for n in names]
    lines += ["}", "", "STATUS_FUNCTIONS = frozenset({"]
    lines += ["    %r," % n for n in _status_functions(decls)]
    lines += ["})", ""]
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--header", default=DEFAULT_HEADER)
    parser.add_argument("--cc", help="C compiler command (default $CC or cc)")
    parser.add_argument("--output", default=DEFAULT_OUTPUT)
    parser.add_argument("--check", action="store_true",
                        help="fail if --output differs from what the header gives")
    args = parser.parse_args()
    text = generate(args.header, args.cc)
    if args.check:
        with open(args.output) as f:
            if f.read() != text:
                sys.exit("gen_cdecl: %s is stale: run `make python-cdecl` (or %s) and commit it"
                         % (args.output, " ".join(sys.argv[:1])))
        return
    with open(args.output, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
