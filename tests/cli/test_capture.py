"""`demoplan capture` on a user's slips (issue 13): each ends with exit 1 and a message
naming the camera, file or object, writes nothing, and fails before any frame is read
where the command line alone tells; a good rig writes the demonstration with per-frame
quality columns. The recording is the small one of the ctest fixture
vision.small_recording.make (DEMOPLAN_SMALL_RECORDING)."""

import copy
import csv as csvmod
import json
import os
import shutil
import unittest

from _cli import CliTestCase, inverse, run

RECORDING = os.environ.get("DEMOPLAN_SMALL_RECORDING", "")


class CaptureTest(CliTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        if not os.path.isfile(os.path.join(RECORDING, "rig.json")):
            reason = "DEMOPLAN_SMALL_RECORDING=%r holds no recording" % RECORDING
            if os.environ.get("CI", "").lower() == "true":
                raise AssertionError(reason)
            raise unittest.SkipTest(reason)
        with open(os.path.join(RECORDING, "rig.json")) as f:
            cls.rig = json.load(f)
        for c in cls.rig["cameras"]:
            c["calibration"] = os.path.join(RECORDING, c["calibration"])
            c["images"] = os.path.join(RECORDING, c["images"])
        with open(os.path.join(RECORDING, "objects.json")) as f:
            cls.objects = json.load(f)

    def write(self, name, obj):
        path = self.tmp_path(name)
        with open(path, "w") as f:
            json.dump(obj, f)
        return path

    def capture(self, rig=None, objects=None, moving="L", fixed="G", *extra):
        self.out = self.tmp_path("demo.csv")
        return run("capture", "--rig", self.write("rig.json", rig or self.rig), "--objects",
                   self.write("objects.json", objects or self.objects), "--moving", moving,
                   "--fixed", fixed, "--out", self.out, *extra)

    def assertNothingWritten(self):
        self.assertFalse(os.path.exists(self.out), "a failed capture wrote %s" % self.out)

    def test_a_good_rig_writes_poses_with_their_quality(self):
        r = self.capture()
        self.assertSucceeded(r)
        with open(self.out) as f:
            rows = list(csvmod.DictReader(f))
        frames = len(os.listdir(self.rig["cameras"][0]["images"]))
        self.assertEqual(len(rows), frames)
        for row in rows:
            self.assertIn(row["moving_cameras"], ("1", "2", "3"))
            self.assertEqual(row["fixed_cameras"], "3")
            self.assertLess(float(row["moving_rms_px"]), 1.0)
            self.assertGreater(float(row["confidence"]), 0.5)
        # L is seen by all three cameras in most frames (it leaves some views).
        self.assertGreater(sum(row["moving_cameras"] == "3" for row in rows), len(rows) // 2)
        # The quality columns do not disturb readers of pose CSV.
        self.assertSucceeded(run("rank", "--demo", self.out, "--top", "2"))

    def test_an_inverted_camera_exits_1_naming_it(self):
        rig = copy.deepcopy(self.rig)
        p = rig["cameras"][1]["world_T_camera"]
        q = inverse(p["xyz"] + p["quat_wxyz"])
        rig["cameras"][1]["world_T_camera"] = {"xyz": q[:3], "quat_wxyz": q[3:]}
        r = self.capture(rig, None, "L", "G", "--json")
        self.assertEqual(r.returncode, 1, r.stderr)
        err = json.loads(r.stdout)["error"]
        self.assertEqual(err["status"], "DP_ERR_INCONSISTENT")
        self.assertIn("camera 1 (", err["message"])
        self.assertIn("inverted", err["message"])
        self.assertNothingWritten()

    def test_marker_sides_in_mm_in_a_metre_file_exit_1_naming_the_units(self):
        objects = copy.deepcopy(self.objects)
        for ob in objects["objects"]:
            for m in ob["markers"]:
                m["side"] *= 1000
        r = self.capture(None, objects)
        self.assertFailedWith(r, "object 'L'", '"units": "mm"', "DP_ERR_INCONSISTENT")
        self.assertNothingWritten()

    def test_a_dropped_frame_exits_1_naming_the_camera(self):
        rig = copy.deepcopy(self.rig)
        src = rig["cameras"][2]["images"]
        dst = self.tmp_path("cam2_dropped")
        os.mkdir(dst)
        for name in sorted(os.listdir(src))[1:]:
            shutil.copy(os.path.join(src, name), dst)
        rig["cameras"][2]["images"] = dst
        r = self.capture(rig)
        self.assertFailedWith(r, "DP_ERR_BAD_TIMESTAMPS", "timestamps")
        odd = r.stderr.split("(the others")[0]
        self.assertIn("camera 2 (", odd)
        self.assertNotIn("camera 0 (", odd)
        self.assertNothingWritten()

    def test_a_wrong_frame_rate_exits_1_naming_the_camera(self):
        rig = copy.deepcopy(self.rig)
        rig["cameras"][1]["fps"] = rig["cameras"][1]["fps"] * 3
        r = self.capture(rig)
        self.assertFailedWith(r, "DP_ERR_BAD_TIMESTAMPS", "fps")
        odd = r.stderr.split("(the others")[0]
        self.assertIn("camera 1 (", odd)
        self.assertNotIn("camera 0 (", odd)
        self.assertNothingWritten()

    def test_names_and_output_are_checked_before_any_frame(self):
        # A rig whose frames are missing: any failure but the one asked for would be
        # about them, so these prove the check comes first.
        rig = copy.deepcopy(self.rig)
        rig["cameras"][0]["images"] = self.tmp_path("no_such_folder")
        r = self.capture(rig, None, "G", "G")
        self.assertFailedWith(r, "--moving and --fixed are both 'G'", "DP_ERR_INVALID_ARGUMENT")
        r = self.capture(rig, None, "X", "G")
        self.assertFailedWith(r, "--moving", "'X'", "L, G", "DP_ERR_UNKNOWN_NAME")
        r = self.capture(rig, None, "L", "Y")
        self.assertFailedWith(r, "--fixed", "'Y'", "DP_ERR_UNKNOWN_NAME")
        r = run("capture", "--rig", self.write("rig.json", rig), "--objects",
                self.write("objects.json", self.objects), "--moving", "L", "--fixed", "G",
                "--out", self.tmp_path("missing_dir/demo.csv"))
        self.assertFailedWith(r, "--out", "missing_dir", "does not exist")
        r = self.capture(rig, None, "L", "G", "--smooth", "-1")
        self.assertFailedWith(r, "--smooth", code=2)
        r = self.capture(rig, None, "L", "G", "--gate", "0")
        self.assertFailedWith(r, "--gate", "DP_ERR_OUT_OF_RANGE")
        r = self.capture(rig)
        self.assertFailedWith(r, "no_such_folder", "DP_ERR_IO")


if __name__ == "__main__":
    unittest.main()
