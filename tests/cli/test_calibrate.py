"""`demoplan calibrate`: a three-camera rig from the rendered ChArUco views of the
calibration tests (written by cli_board_images, the cli_board_images fixture, into
DEMOPLAN_BOARD_IMAGES), checked against the renderer's cameras; and bad input."""

import json
import os
import struct
import unittest
import zlib

from _cli import CliTestCase, pose_distance, read_json, run

BOARD_DIR = os.environ.get("DEMOPLAN_BOARD_IMAGES", "")


def write_grey_png(path, width, height, value):
    """A uniform 8-bit grey PNG (stdlib only): an image without any board."""
    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff))
    rows = b"".join(b"\x00" + bytes([value]) * width for _ in range(height))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n"
                + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


class CalibrateTest(CliTestCase):
    def test_rendered_rig_is_recovered_and_the_rig_file_parses(self):
        if not BOARD_DIR or not os.path.isfile(os.path.join(BOARD_DIR, "truth.json")):
            self.skipTest("DEMOPLAN_BOARD_IMAGES=%r holds no rendered views (ctest runs the "
                          "cli.board_images fixture first)" % BOARD_DIR)
        truth = read_json(os.path.join(BOARD_DIR, "truth.json"))["cameras"]
        folders = [os.path.join(BOARD_DIR, "camera%d" % c) for c in range(len(truth))]
        out = self.tmp_path("calibration")
        args = ["calibrate", "--board", "5x7", "--square", 0.04, "--marker", 0.02,
                "--dictionary", "DICT_6X6_250", "--out", out, "--json"]
        for f in folders:
            args += ["--images", f]
        r = run(*args)
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        cams = report["cameras"]
        self.assertEqual(len(cams), 3)
        for c, (cam, t) in enumerate(zip(cams, truth)):
            where = "camera %d" % c
            self.assertEqual(cam["images"], folders[c])
            self.assertEqual((cam["width"], cam["height"]), (t["width"], t["height"]), where)
            self.assertEqual(cam["views"], 12, where)
            self.assertLess(cam["intrinsic_rms_px"], 0.15, where)
            self.assertLess(cam["rig_rms_px"], 0.15, where)
            K = cam["camera_matrix"]
            self.assertAlmostEqual(K[0], t["fx"], delta=0.005 * t["fx"], msg=where)
            self.assertAlmostEqual(K[4], t["fy"], delta=0.005 * t["fy"], msg=where)
            self.assertAlmostEqual(K[2], t["cx"], delta=2.0, msg=where)
            self.assertAlmostEqual(K[5], t["cy"], delta=2.0, msg=where)
            dt, dr = pose_distance(cam["world_T_camera"], t["camera0_T_camera"])
            self.assertLess(dt, 0.002, where + ": position (world = camera 0)")
            self.assertLess(dr, 0.1 * 3.141592653589793 / 180, where + ": orientation")

        # The files it wrote: one OpenCV calibration per camera and the rig file that
        # `demoplan capture --rig` reads, agreeing with the report.
        rig = read_json(os.path.join(out, "rig.json"))
        self.assertEqual(rig["units"], "m")
        self.assertEqual(len(rig["cameras"]), 3)
        for c, (entry, cam) in enumerate(zip(rig["cameras"], cams)):
            self.assertEqual(entry["calibration"], "camera%d.yml" % c)
            self.assertEqual(entry["images"], os.path.abspath(folders[c]))
            self.assertAlmostEqual(entry["reprojection_rms_px"], cam["rig_rms_px"], delta=1e-12)
            pose = entry["world_T_camera"]["xyz"] + entry["world_T_camera"]["quat_wxyz"]
            for k in range(7):
                self.assertAlmostEqual(pose[k], cam["world_T_camera"][k], delta=1e-12)
            with open(os.path.join(out, entry["calibration"])) as f:
                yml = f.read()
            self.assertTrue(yml.startswith("%YAML"), "%s is not OpenCV YAML" % entry["calibration"])
            for key in ("camera_matrix", "distortion_coefficients", "image_width", "image_height"):
                self.assertIn(key, yml, entry["calibration"])

    def test_missing_folder_is_named(self):
        missing = self.tmp_path("no_such_folder")
        r = run("calibrate", "--images", missing)
        self.assertFailedWith(r, missing, "does not exist", "DP_ERR_IO")

    def test_folder_without_images_is_named(self):
        empty = self.tmp_path("empty")
        os.mkdir(empty)
        r = run("calibrate", "--images", empty)
        self.assertFailedWith(r, empty, "no image files")

    def test_images_without_a_board_say_so(self):
        blank = self.tmp_path("blank")
        os.mkdir(blank)
        for i in range(4):
            write_grey_png(os.path.join(blank, "view_%d.png" % i), 320, 240, 128)
        out = self.tmp_path("calibration")
        r = run("calibrate", "--images", blank, "--out", out, "--json")
        self.assertFailedWith(r, "camera 0", "board was found in 0 of 4 images",
                              "DP_ERR_TOO_FEW_POSES")
        self.assertFalse(os.path.exists(os.path.join(out, "rig.json")))


if __name__ == "__main__":
    unittest.main()
