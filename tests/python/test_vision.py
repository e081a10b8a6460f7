"""The vision structs of the binding match demoplan.h, and the prototypes work."""

import ctypes
import os
import unittest
from ctypes import byref

from demoplan import _structs
from demoplan._lib import lib

from _support import TestCase, requires_symbols

SHARED_DIR = os.environ.get("DEMOPLAN_SHARED_DIR", "")


class VisionLayoutTest(TestCase):
    def test_fixed_layouts(self):
        self.assertEqual(ctypes.sizeof(_structs.ImageC), 32)
        self.assertEqual(_structs.ImageC.stride.offset, 16)
        self.assertEqual(_structs.ImageC.format.offset, 24)
        self.assertEqual(ctypes.sizeof(_structs.MarkerC), 152)
        self.assertEqual(_structs.MarkerC.corners.offset, 8)
        self.assertEqual(_structs.MarkerC.pose.offset, 80)
        self.assertEqual(_structs.MarkerC.alternative_rms_px.offset, 144)
        self.assertEqual(ctypes.sizeof(_structs.ObjectPoseC), 112)
        self.assertEqual(_structs.ObjectPoseC.pose.offset, 24)
        self.assertEqual(_structs.ObjectPoseC.sigma_rotation_rad.offset, 104)
        self.assertEqual(ctypes.sizeof(_structs.CameraCalibrationC), 200)
        self.assertEqual(_structs.CameraCalibrationC.camera_matrix.offset, 16)
        self.assertEqual(_structs.CameraCalibrationC.world_T_camera.offset, 144)

    @requires_symbols("dp_detect_def_init", "dp_tracker_def_init", "dp_calibration_def_init")
    def test_defs_are_the_size_the_library_writes(self):
        d = _structs.DetectDef()
        lib.dp_detect_def_init(byref(d))
        self.assertEqual(d.struct_size, ctypes.sizeof(d))
        self.assertEqual((d.dictionary, d.refinement, d.marker_side), (b"DICT_6X6_250", 0, 0.0))
        t = _structs.TrackerDef()
        lib.dp_tracker_def_init(byref(t))
        self.assertEqual(t.struct_size, ctypes.sizeof(t))
        self.assertEqual((t.tracking, t.sync_tolerance_s, t.huber_px), (1, 0.008, 1.5))
        self.assertEqual((t.reprojection_gate_px, t.max_marker_distance_m, t.moving), (4.0, 10.0, None))
        c = _structs.CalibrationDef()
        lib.dp_calibration_def_init(byref(c))
        self.assertEqual(c.struct_size, ctypes.sizeof(c))
        self.assertEqual((c.squares_x, c.squares_y, c.square_m, c.min_corners), (5, 7, 0.04, 8))


class VisionCallTest(TestCase):
    @requires_symbols("dp_detect_markers")
    def test_detect_in_a_buffer_and_a_bad_format(self):
        pixels = (ctypes.c_uint8 * (64 * 48))(*([200] * (64 * 48)))
        image = _structs.ImageC(ctypes.cast(pixels, ctypes.c_void_p), 64, 48, 64, 1)
        count = ctypes.c_size_t(99)
        lib.dp_detect_markers(byref(image), None, None, 0, byref(count))
        self.assertEqual(count.value, 0)
        image.format = 9
        self.assertStatus("DP_ERR_UNKNOWN_NAME", lib.dp_detect_markers, byref(image), None, None,
                          0, byref(count))

    @requires_symbols("dp_detect_markers_file")
    def test_the_six_markers_of_opencvs_test_image(self):
        path = os.path.join(SHARED_DIR, "markers", "opencv_contrib_4.6.0", "singlemarkersoriginal.jpg")
        if not os.path.exists(path):
            if os.environ.get("CI") == "true":
                self.fail("%s is missing (CI=true: shared data is required)" % path)
            self.skipTest("%s is missing" % path)
        markers = (_structs.MarkerC * 16)()
        count = ctypes.c_size_t()
        lib.dp_detect_markers_file(path.encode(), None, markers, 16, byref(count))
        self.assertEqual(sorted(m.id for m in markers[:count.value]), [23, 40, 62, 98, 124, 203])


if __name__ == "__main__":
    unittest.main()
