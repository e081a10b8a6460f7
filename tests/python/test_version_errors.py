"""Version, status strings, DemoplanError and the struct layouts."""

import ctypes
import pickle
import re
import unittest
from ctypes import byref

import demoplan
from demoplan import _structs
from demoplan._lib import lib

from _support import TestCase, requires_symbols


class VersionTest(TestCase):
    def test_version_matches_header(self):
        self.assertEqual(demoplan.version_tuple(), demoplan.HEADER_VERSION)
        self.assertEqual(demoplan.version_string(), "%d.%d.%d" % demoplan.HEADER_VERSION)
        major, minor, patch = demoplan.HEADER_VERSION
        self.assertEqual(demoplan.version_number(), major * 10000 + minor * 100 + patch)
        self.assertEqual(demoplan.__version__, demoplan.version_string())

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
        self.assertEqual(len(demoplan.Status), 23)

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


class StructLayoutTest(TestCase):
    """The ctypes mirrors must match demoplan.h byte for byte."""

    def test_rank_def_size_is_what_the_library_writes(self):
        d = _structs.RankDef()
        lib.dp_rank_def_init(byref(d))
        self.assertEqual(d.struct_size, ctypes.sizeof(_structs.RankDef))
        # 48 bytes in the first release; time_limit_s, should_stop, user appended.
        self.assertEqual(ctypes.sizeof(_structs.RankDef), 72)
        self.assertEqual(_structs.RankDef.smoothing.offset, 16)
        self.assertEqual(_structs.RankDef.min_range_rad.offset, 40)
        self.assertEqual(_structs.RankDef.time_limit_s.offset, 48)
        self.assertEqual(_structs.RankDef.user.offset, 64)
        self.assertEqual(d.time_limit_s, 1e9)  # DP_NO_TIME_LIMIT
        # The documented defaults.
        self.assertEqual((d.coordinate, d.fit, d.degree, d.derivative), (0, 1, 7, 1))
        self.assertAlmostEqual(d.smoothing, 1e-2)
        self.assertAlmostEqual(d.min_range_m, 0.005)
        self.assertAlmostEqual(d.min_range_rad, 0.05)

    def test_fixed_layouts(self):
        self.assertEqual(ctypes.sizeof(_structs.KeyPoseC), 96)
        self.assertEqual(_structs.KeyPoseC.t.offset, 8)
        self.assertEqual(_structs.KeyPoseC.pose.offset, 40)
        self.assertEqual(ctypes.sizeof(_structs.ContactC), 64)
        self.assertEqual(_structs.ContactC.distance.offset, 8)
        self.assertEqual(_structs.ContactC.point_obstacle.offset, 40)
        self.assertEqual(ctypes.sizeof(_structs.MeshLoadDef), 24)
        self.assertEqual(ctypes.sizeof(_structs.SceneDef), 8)

    @requires_symbols("dp_mesh_load_def_init")
    def test_mesh_load_def_size_is_what_the_library_writes(self):
        d = _structs.MeshLoadDef()
        lib.dp_mesh_load_def_init(byref(d))
        self.assertEqual(d.struct_size, ctypes.sizeof(d))
        self.assertEqual((d.scale, d.up_axis), (1.0, demoplan.UP_AXIS_KEEP))

    @requires_symbols("dp_scene_def_init")
    def test_scene_def_size_is_what_the_library_writes(self):
        d = _structs.SceneDef()
        lib.dp_scene_def_init(byref(d))
        self.assertEqual(d.struct_size, ctypes.sizeof(d))


class ApiCoverageTest(TestCase):
    def test_every_function_of_the_header_has_a_prototype(self):
        import os
        from _support import SOURCE_DIR
        with open(os.path.join(SOURCE_DIR, "include", "demoplan.h")) as f:
            header = f.read()
        declared = set(re.findall(r"\bDP_API\s+[^;(]*?\b(dp_\w+)\s*\(", header))
        self.assertGreater(len(declared), 50)
        from demoplan._lib import _PROTOTYPES
        self.assertEqual(declared - set(_PROTOTYPES), set(), "header functions without a prototype")
        self.assertEqual(set(_PROTOTYPES) - declared, set(), "prototypes of unknown functions")


if __name__ == "__main__":
    unittest.main()
