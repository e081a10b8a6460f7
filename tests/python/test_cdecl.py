"""The generated declarations match the header and the compiler, field by field.

_cdecl.py is regenerated from include/demoplan.h and compared byte for byte; every
struct the header declares is laid out by the C compiler in a probe program and
compared with cffi's layout (size, every field's offset and size); every def's
*_init writes the struct_size cffi computes; every status macro is a Status member.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import demoplan
from demoplan._lib import MACROS, ffi, lib, struct_fields

from _support import SOURCE_DIR, UNDER_CI, TestCase

HEADER = os.path.join(SOURCE_DIR, "include", "demoplan.h")
CC = os.environ.get("DEMOPLAN_C_COMPILER") or shutil.which("cc")
sys.path.insert(0, os.path.join(SOURCE_DIR, "bindings", "python"))

try:
    import cffi  # noqa: F401  (the generator's parser; the package needs only the backend)
    import gen_cdecl
except ImportError as e:  # Debian: python3-cffi
    gen_cdecl, GEN_MISSING = None, "cannot import the generator's cffi/pycparser (%s)" % e
else:
    GEN_MISSING = None


def _require(condition, reason):
    if not condition:
        if UNDER_CI:
            raise AssertionError(reason)
        raise unittest.SkipTest(reason)


def structs():
    """Every struct type of the header but the opaque handles: {name: [(field, offset, size)]}."""
    out = {}
    for name in ffi.list_types()[0]:
        if ffi.typeof(name).kind != "struct":
            continue
        try:
            ffi.sizeof(name)
        except ffi.error:  # an opaque handle type
            continue
        out[name] = [(f, ffi.offsetof(name, f), ffi.sizeof(info.type))
                     for f, info in struct_fields(name)]
    return out


class GeneratedFileTest(TestCase):
    def test_regenerating_gives_the_checked_in_file(self):
        _require(gen_cdecl is not None, GEN_MISSING or "")
        _require(CC, "no C compiler")
        with open(os.path.join(SOURCE_DIR, "bindings", "python", "demoplan", "_cdecl.py")) as f:
            checked_in = f.read()
        regenerated = gen_cdecl.generate(HEADER, CC)
        self.assertEqual(checked_in, regenerated,
                         "bindings/python/demoplan/_cdecl.py is stale: run `make python-cdecl`")


class CompilerLayoutTest(TestCase):
    def test_every_struct_and_field_as_the_compiler_lays_them_out(self):
        _require(CC, "no C compiler")
        layouts = structs()
        self.assertGreaterEqual(len(layouts), 20, sorted(layouts))
        lines = ["#include <stdio.h>", "#include <stddef.h>", '#include "demoplan.h"',
                 "#define F(T, f) printf(\"%s %s %zu %zu\\n\", #T, #f, offsetof(T, f), "
                 "sizeof(((T *)0)->f));", "int main(void) {"]
        for name, fields in sorted(layouts.items()):
            lines.append('  printf("%s * %%zu 0\\n", sizeof(%s));' % (name, name))
            lines += ["  F(%s, %s)" % (name, f) for f, _, _ in fields]
        lines.append("  return 0;\n}")
        with tempfile.TemporaryDirectory() as work:
            src, exe = os.path.join(work, "layout.c"), os.path.join(work, "layout")
            with open(src, "w") as f:
                f.write("\n".join(lines))
            subprocess.run([CC, "-I", os.path.dirname(HEADER), src, "-o", exe], check=True)
            printed = subprocess.run([exe], check=True, capture_output=True, text=True).stdout
        compiler = {}
        for line in printed.splitlines():
            struct, field, offset, size = line.split()
            compiler[(struct, field)] = (int(offset), int(size))
        checked = 0
        for name, fields in layouts.items():
            self.assertEqual(compiler[(name, "*")][0], ffi.sizeof(name), name)
            for field, offset, size in fields:
                self.assertEqual(compiler[(name, field)], (offset, size), "%s.%s" % (name, field))
                checked += 1
        self.assertGreater(checked, 150)

    def test_macros_are_what_the_compiler_evaluates(self):
        _require(gen_cdecl is not None, GEN_MISSING or "")
        _require(CC, "no C compiler")
        with tempfile.TemporaryDirectory() as work:
            values = gen_cdecl._macro_values([CC], HEADER, sorted(MACROS), work)
        self.assertEqual(values, MACROS)
        self.assertEqual(MACROS["DP_VERSION_NUMBER"], lib.dp_version_number())
        self.assertEqual(MACROS["DP_NO_TIME_LIMIT"], 1e9)


class DefsAndStatusesTest(TestCase):
    def test_every_init_writes_the_size_cffi_computes(self):
        inits = [n for n in dir(lib) if n.endswith("_init")]
        self.assertGreaterEqual(len(inits), 12, inits)
        for init in inits:
            ctype = init[:-len("_init")]
            d = ffi.new(ctype + " *")
            getattr(lib, init)(d)
            self.assertEqual(d.struct_size, ffi.sizeof(ctype), ctype)

    def test_status_members_are_the_header_macros(self):
        macros = {n: v for n, v in MACROS.items() if n.startswith("DP_ERR_") or n == "DP_OK"}
        self.assertEqual({s.c_name: int(s) for s in demoplan.Status}, macros)
        for status in demoplan.Status:
            self.assertTrue(demoplan.status_string(status).startswith(status.c_name),
                            demoplan.status_string(status))
        self.assertEqual(demoplan.Status.ERR_TIMEOUT, -21)  # numbers never change

    def test_dp_status_functions_raise_and_others_return(self):
        e = self.assertStatus("DP_ERR_IO", demoplan.Demo.load_csv, "/nonexistent/demo.csv")
        self.assertIn("/nonexistent/demo.csv", e.message)
        self.assertEqual(lib.dp_demo_count(ffi.NULL), 0)  # size_t result: no check


if __name__ == "__main__":
    unittest.main()
