"""Vision through the binding, on OpenCV's own marker photographs (../shared/markers):
detection from files, arrays and raw buffers; rig calibration from the ChArUco views;
a tracker fed by files and by capture() of the calibrated rig; the demonstration."""

import json
import math
import os
import shutil
import tempfile
import unittest

import demoplan

from _png import read_png
from _support import TestCase, needs_numpy, np, shared_path


def opencv(name):
    return shared_path("markers", "opencv_contrib_4.6.0", name)


class DetectTest(TestCase):
    def test_the_six_markers_of_opencvs_test_image(self):
        markers = demoplan.detect_markers(opencv("singlemarkersoriginal.jpg"))
        self.assertEqual(sorted(m.id for m in markers), [23, 40, 62, 98, 124, 203])
        for m in markers:
            self.assertEqual(len(m.corners), 4)
            self.assertFalse(m.has_pose)

    def test_a_raw_rgb_buffer_finds_what_the_file_gives(self):
        width, height, channels, pixels = read_png(opencv("gboriginal.png"))
        self.assertEqual((width, height, channels), (640, 480, 3))
        dictionary = opencv("tutorial_dict.yml")
        from_file = demoplan.detect_markers(opencv("gboriginal.png"), dictionary=dictionary)
        from_bytes = demoplan.detect_markers(bytes(pixels), width=width, height=height,
                                             format="rgb", dictionary=dictionary)
        self.assertEqual(sorted(m.id for m in from_file), list(range(35)))  # the 5x7 board
        self.assertEqual(sorted(m.id for m in from_bytes), list(range(35)))
        by_id = {m.id: m for m in from_file}
        for m in from_bytes:
            for a, b in zip(m.corners, by_id[m.id].corners):
                self.assertLess(max(abs(a[0] - b[0]), abs(a[1] - b[1])), 0.1)

    @needs_numpy
    def test_a_numpy_gray_image(self):
        width, height, _, pixels = read_png(opencv("marker23.png"))
        image = np.full((height + 100, width + 100), 255, np.uint8)  # a white quiet zone
        image[50:-50, 50:-50] = np.frombuffer(bytes(pixels), np.uint8).reshape(height, width)
        markers = demoplan.detect_markers(image, refinement="subpix")
        self.assertEqual([m.id for m in markers], [23])
        corners = markers[0].corners
        self.assertEqual(corners.shape, (4, 2))
        # The black square fills the 200 px image placed at (50, 50), clockwise from top-left.
        expected = [[50, 50], [250, 50], [250, 250], [50, 250]]
        self.assertLess(np.abs(corners - np.array(expected) + 0.5).max(), 1.0, corners)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.detect_markers,
                          image.astype(np.float32))
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.detect_markers, image,
                          refinement="sharpest")

    def test_apriltags_through_the_library_or_opencv(self):
        photo = shared_path("markers", "apriltag", "34085369442_304b6bafd9_c.jpg")
        library = demoplan.detect_markers(photo, dictionary="tag36h11")
        with_opencv = demoplan.detect_markers(photo, dictionary="tag36h11", detector="opencv")
        self.assertEqual(len(library), 25)  # the reference's 25 tags
        self.assertLess(len(with_opencv), len(library))
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.detect_markers, photo,
                          dictionary="DICT_6X6_250", detector="apriltag")
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.detect_markers, photo,
                          dictionary="tag36h11", detector="fast")

    def test_bad_input(self):
        self.assertStatus("DP_ERR_IO", demoplan.detect_markers, "/nonexistent.png")
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.detect_markers,
                          opencv("singlemarkersoriginal.jpg"), dictionary="DICT_9X9_1")
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.detect_markers, b"\0" * 10,
                          width=4, height=4)


class RigTest(TestCase):
    """calibrate_rig on OpenCV's four ChArUco views (5x7, 0.04/0.02 m: the defaults),
    then capture() of those views with the rig it wrote."""

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.TemporaryDirectory()
        views = os.path.join(cls.work.name, "views")
        os.mkdir(views)
        for i in range(4):
            shutil.copy(opencv("img_%02d.jpg" % i), views)
        cls.progress = []
        cls.out = os.path.join(cls.work.name, "rig")
        cls.cameras = demoplan.calibrate_rig(views, cls.out,
                                             progress=lambda done, total:
                                             cls.progress.append((done, total)))
        # Markers 0 and 1 of the board: the first row's two markers, 2 squares apart.
        cls.objects = os.path.join(cls.work.name, "objects.json")
        with open(cls.objects, "w") as f:
            json.dump({"dictionary": "DICT_6X6_250", "objects": [
                {"name": "m0", "markers": [{"id": 0, "side": 0.02}]},
                {"name": "m1", "markers": [{"id": 1, "side": 0.02}]}]}, f)

    @classmethod
    def tearDownClass(cls):
        cls.work.cleanup()

    def test_calibration(self):
        self.assertEqual(len(self.cameras), 1)
        c = self.cameras[0]
        self.assertEqual((c.width, c.height, c.views), (640, 480, 4))
        self.assertLess(c.intrinsic_rms_px, 0.5)
        # OpenCV's tutorial calibration of these views: fx 452.5, fy 456.8, cx 317.7.
        self.assertAlmostEqual(c.camera_matrix[0][0] / 452.5, 1.0, delta=0.1)
        self.assertAlmostEqual(c.camera_matrix[1][1] / 456.8, 1.0, delta=0.1)
        self.assertAlmostEqual(c.camera_matrix[0][2], 317.7, delta=15)
        self.assertEqual(list(c.world_T_camera), [0, 0, 0, 1, 0, 0, 0])  # world = camera 0
        self.assertEqual(self.progress[-1], (4, 4))
        self.assertEqual(sorted(os.listdir(self.out)), ["camera0.yml", "rig.json"])

    def test_capture_and_demo(self):
        frames = []
        with demoplan.capture(os.path.join(self.out, "rig.json"), self.objects,
                              progress=lambda done, total: frames.append(done)) as tracker:
            self.assertEqual((tracker.camera_count, tracker.frame_count), (1, 4))
            self.assertEqual(tracker.object_names, ["m0", "m1"])
            self.assertEqual(frames[-1], 4)
            poses = tracker.object_poses("m1")
            self.assertTrue(all(p.found for p in poses))
            self.assertEqual(tracker.sightings(0, "m1"), 4)
            first = poses[0]
            self.assertEqual((first.t, first.markers, first.corners), (0.0, 1, 4))
            self.assertLess(first.rms_px, 1.0)
            with tracker.demo("m1", "m0") as demo:
                self.assertGreaterEqual(len(demo), 2)
                for pose in demo.poses:  # 2 squares of 0.04 m apart on the board
                    self.assertAlmostEqual(math.dist(pose[:3], (0, 0, 0)), 0.08, delta=0.005)
        self.assertStatus("DP_ERR_CANCELLED", demoplan.capture, os.path.join(self.out, "rig.json"),
                          self.objects, should_stop=lambda: True)

    def test_tracker_fed_by_files(self):
        camera = os.path.join(self.out, "camera0.yml")
        with demoplan.Tracker.create([camera], self.objects, [[0, 0, 0, 1, 0, 0, 0]],
                                     tracking=False) as tracker:
            for i in range(4):
                tracker.push_file(0, 0.1 * i, opencv("img_%02d.jpg" % i))
            tracker.flush()
            self.assertEqual(tracker.frame_count, 4)
            self.assertAlmostEqual(tracker.object_pose(3, "m1").t, 0.3)
            self.assertStatus("DP_ERR_BAD_TIMESTAMPS", tracker.push_file, 0, 0.1,
                              opencv("img_00.jpg"))
            self.assertStatus("DP_ERR_UNKNOWN_NAME", tracker.object_pose, 0, "nope")
            self.assertStatus("DP_ERR_UNKNOWN_NAME", tracker.demo, "m1", "nope")
            image = opencv("img_00.jpg")
            self.assertStatus("DP_ERR_OUT_OF_RANGE", tracker.push_file, 1, 0.5, image)
            self.assertStatus("DP_ERR_OUT_OF_RANGE", tracker.push_file, -1, 0.5, image)
            self.assertStatus("DP_ERR_INVALID_ARGUMENT", tracker.push_file, 0, "0.5", image)
            self.assertEqual(tracker.frame_count, 4)  # failed pushes changed nothing


if __name__ == "__main__":
    unittest.main()
