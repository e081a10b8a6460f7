"""Version, status strings, DemoplanError and the struct layouts."""

import pickle
import re
import unittest

import demoplan
from demoplan._lib import MACROS, lib

from _support import TestCase


class VersionTest(TestCase):
    def test_version_matches_header(self):
        self.assertEqual(demoplan.version_tuple(), demoplan.HEADER_VERSION)
        self.assertEqual(demoplan.version_string(), "%d.%d.%d" % demoplan.HEADER_VERSION)
        major, minor, patch = demoplan.HEADER_VERSION
        self.assertEqual(demoplan.version_number(), major * 10000 + minor * 100 + patch)
        self.assertEqual(demoplan.__version__, demoplan.version_string())

    def test_package_files_carry_the_headers_version(self):
        # pyproject.toml and the Rust crates' Cargo.toml cannot read the header: they
        # must say what it says.
        import os
        from _support import SOURCE_DIR
        want = "%d.%d.%d" % demoplan.HEADER_VERSION
        for rel in ("bindings/python/pyproject.toml", "bindings/rust/demoplan/Cargo.toml",
                    "bindings/rust/demoplan-sys/Cargo.toml"):
            with open(os.path.join(SOURCE_DIR, rel), encoding="utf-8") as f:
                found = re.search(r'^version = "([^"]+)"', f.read(), re.M)
            self.assertIsNotNone(found, rel)
            self.assertEqual(found.group(1), want, rel)

    def test_library_path_is_the_one_loaded(self):
        self.assertTrue(demoplan.library_path())
        self.assertRegex(str(demoplan.library_path()), r"demoplan")


class StatusTest(TestCase):
    def test_every_status_has_its_text(self):
        for status in demoplan.Status:
            text = demoplan.status_string(status)
            self.assertTrue(text.startswith(status.c_name + ":"), text)
            self.assertEqual(demoplan.status_name(status), status.c_name)

    def test_values_are_those_of_the_header(self):
        self.assertEqual(demoplan.Status.OK, 0)
        self.assertEqual(demoplan.Status.ERR_PARSE, -7)
        self.assertEqual(demoplan.Status.ERR_BAD_MESH, -15)
        self.assertEqual(demoplan.Status.ERR_TIMEOUT, -21)
        self.assertEqual(demoplan.Status.ERR_INCONSISTENT, -22)
        self.assertEqual(demoplan.Status.ERR_NO_SOLUTION, -23)
        self.assertEqual(len(demoplan.Status), 24)

    def test_unknown_status(self):
        self.assertEqual(demoplan.status_string(-999), "unknown status")
        self.assertEqual(demoplan.status_name(-999), "status -999")
        e = demoplan.DemoplanError(-999, "from the future")
        self.assertEqual(e.status, -999)
        self.assertEqual(e.name, "status -999")


class ErrorTest(TestCase):
    def test_error_carries_status_name_and_message(self):
        e = self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.quat_to_rpy, [2.0, 0, 0, 0])
        self.assertIsInstance(e.status, int)
        self.assertEqual(e.status, -5)
        self.assertIs(e.status, demoplan.Status.ERR_BAD_QUATERNION)
        self.assertIn("dp_quat_to_rpy", e.message)  # the library's own message
        self.assertIn("quat_wxyz", e.message)
        self.assertEqual(str(e), "DP_ERR_BAD_QUATERNION: " + e.message)

    def test_last_error_is_the_message(self):
        demoplan.clear_error()
        self.assertEqual(demoplan.last_error(), "")
        e = self.assertStatus("DP_ERR_NOT_FINITE", demoplan.rpy_to_quat, [float("nan"), 0, 0])
        self.assertEqual(demoplan.last_error(), e.message)
        demoplan.clear_error()
        self.assertEqual(demoplan.last_error(), "")

    def test_error_pickles(self):
        e = demoplan.DemoplanError(demoplan.Status.ERR_IO, "x.csv: no such file")
        back = pickle.loads(pickle.dumps(e))
        self.assertEqual((back.status, back.name, back.message), (e.status, e.name, e.message))

    def test_binding_rejects_wrong_shapes_with_invalid_argument(self):
        e = self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rpy_to_quat, [1.0, 2.0])
        self.assertIn("rpy", e.message)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rpy_to_quat, "abc")
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.compose, [0] * 7,
                          [0, 0, 0, "1", 0, 0, 0])


class DefaultsTest(TestCase):
    """The library's documented defaults reach Python through the generated structs
    (layouts themselves: test_cdecl)."""

    def test_rank_def_defaults(self):
        d = demoplan.default_options("rank")
        self.assertEqual(d["time_limit_s"], MACROS["DP_NO_TIME_LIMIT"])
        self.assertEqual((d["coordinate"], d["fit"], d["degree"], d["derivative"]),
                         (demoplan.COORD_AUTO, demoplan.FIT_POLYNOMIAL, 7, 1))
        self.assertAlmostEqual(d["smoothing"], 1e-2)
        self.assertAlmostEqual(d["min_range_m"], 0.005)
        self.assertAlmostEqual(d["min_range_rad"], 0.05)
        self.assertEqual((d["min_confidence"], d["weight_by_confidence"]), (0.0, 1))
        self.assertIsNone(d["should_stop"])

    def test_mesh_load_and_plan_defaults(self):
        self.assertEqual(demoplan.default_options("mesh_load"),
                         {"scale": 1.0, "up_axis": demoplan.UP_AXIS_KEEP,
                          "time_limit_s": MACROS["DP_NO_TIME_LIMIT"], "should_stop": None})
        plan = demoplan.default_options("plan")
        self.assertEqual((plan["planner"], plan["seed"], plan["budget_growth"]),
                         ("DDRRTConnect", 1, 2.0))
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.default_options, "nope")


class ApiCoverageTest(TestCase):
    def test_every_function_of_the_header_is_bound(self):
        import os
        from _support import SOURCE_DIR
        with open(os.path.join(SOURCE_DIR, "include", "demoplan.h")) as f:
            header = f.read()
        declared = set(re.findall(r"\bDP_API\s+[^;(]*?\b(dp_\w+)\s*\(", header))
        self.assertGreater(len(declared), 50)
        bound = set(n for n in vars(lib) if n.startswith("dp_"))
        self.assertEqual(declared - bound, set(), "header functions not bound")
        self.assertEqual(bound - declared, set(), "bound functions the header does not declare")


if __name__ == "__main__":
    unittest.main()
