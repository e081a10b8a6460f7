"""Demonstrations from numpy arrays, lists and CSV files, and their error paths."""

import math
import os
import tempfile
import unittest

import demoplan

from _support import TestCase, needs_numpy, np, random_poses, rpy_matrix, quat_matrix


def linear_poses(n):
    """n poses moving along x with a slow yaw, as plain lists."""
    out = []
    for i in range(n):
        yaw = 0.01 * i
        out.append([0.01 * i, 0.5, -0.25, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    return out


class DemoFromListsTest(TestCase):
    def test_lists_without_times_use_30_hz(self):
        poses = linear_poses(10)
        with demoplan.Demo.from_poses(poses) as demo:
            self.assertEqual(len(demo), 10)
            self.assertFalse(demo.has_times)
            times = list(demo.times)
            self.assertEqual(len(times), 10)
            for i, t in enumerate(times):
                self.assertAlmostEqual(t, i / demoplan.DEFAULT_RATE_HZ, places=12)
            for i in (0, 4, 9):
                got = list(demo.pose(i))
                for a, b in zip(got, poses[i]):
                    self.assertAlmostEqual(a, b, places=12)
                self.assertAlmostEqual(demo.time(i), i / 30.0, places=12)
            self.assertEqual(list(demo.pose(-1)), list(demo.pose(9)))

    def test_lists_with_times(self):
        times = [0.0, 0.5, 0.75, 2.0]
        demo = demoplan.Demo.from_poses(linear_poses(4), times)
        self.assertTrue(demo.has_times)
        self.assertEqual(list(demo.times), times)
        self.assertEqual(demo.time(2), 0.75)
        self.assertIn("4 poses", repr(demo))
        demo.close()

    def test_iteration_yields_poses(self):
        demo = demoplan.Demo.from_poses(linear_poses(3))
        rows = [list(p) for p in demo]
        self.assertEqual(len(rows), 3)
        self.assertAlmostEqual(rows[2][0], 0.02)


@needs_numpy
class DemoFromNumpyTest(TestCase):
    def test_numpy_round_trip(self):
        rng = np.random.default_rng(7)
        poses = random_poses(rng, 50)
        times = np.cumsum(rng.uniform(0.01, 0.1, 50))
        demo = demoplan.Demo.from_poses(poses, times)
        out = demo.poses
        self.assertIsInstance(out, np.ndarray)
        self.assertEqual(out.shape, (50, 7))
        np.testing.assert_allclose(out, poses, atol=1e-14)
        np.testing.assert_array_equal(demo.times, times)
        np.testing.assert_allclose(demo.pose(17), poses[17], atol=1e-14)

    def test_fortran_order_and_float32_are_converted(self):
        poses = np.asfortranarray(np.array(linear_poses(5)))
        demo = demoplan.Demo.from_poses(poses)
        np.testing.assert_allclose(demo.poses, poses, atol=1e-14)
        demo32 = demoplan.Demo.from_poses(poses.astype(np.float32))
        np.testing.assert_allclose(demo32.poses, poses, atol=1e-6)

    def test_input_array_is_copied(self):
        poses = np.array(linear_poses(4))
        demo = demoplan.Demo.from_poses(poses)
        poses[:, 0] = 99.0
        self.assertAlmostEqual(float(demo.poses[3, 0]), 0.03)


class CsvTest(TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    @needs_numpy
    def test_rpy_columns_with_times(self):
        rows = ["# written by the Python binding test", "t,x,y,z,roll,pitch,yaw,comment"]
        expected = []
        for i in range(20):
            t, x, roll, pitch, yaw = 0.1 * i, 0.02 * i, 0.01 * i, 0.3 * math.sin(0.2 * i), -0.05 * i
            rows.append("%r,%r,0.5,0.25,%r,%r,%r,row%d" % (t, x, roll, pitch, yaw, i))
            expected.append((t, x, rpy_matrix(roll, pitch, yaw)))
        path = self.write("rpy.csv", "\n".join(rows) + "\n\n")
        demo = demoplan.Demo.load_csv(path)
        self.assertEqual(len(demo), 20)
        self.assertTrue(demo.has_times)
        for i, (t, x, rot) in enumerate(expected):
            self.assertAlmostEqual(demo.time(i), t, places=12)
            pose = demo.pose(i)
            np.testing.assert_allclose(pose[:3], [x, 0.5, 0.25], atol=1e-12)
            np.testing.assert_allclose(quat_matrix(pose[3:]), rot, atol=1e-12)

    def test_mm_and_degree_columns_without_times(self):
        text = "x_mm, y_mm, z_mm, roll_deg, pitch_deg, yaw_deg\n" \
               "1000, 0, 0, 0, 0, 90\n" \
               "2000, 0, 0, 0, 0, 180\n" \
               "3000, 0, 0, 0, 90, 0\n"
        from pathlib import Path
        demo = demoplan.Demo.load_csv(Path(self.write("mm.csv", text)))  # a PathLike works
        self.assertFalse(demo.has_times)
        p = list(demo.pose(0))
        self.assertAlmostEqual(p[0], 1.0)
        self.assertAlmostEqual(abs(p[3]), math.sqrt(0.5))
        self.assertAlmostEqual(abs(p[6]), math.sqrt(0.5))
        self.assertAlmostEqual(list(demo.pose(2))[0], 3.0)

    def test_quaternion_columns_match_from_poses(self):
        poses = linear_poses(6)
        lines = ["x,y,z,qw,qx,qy,qz"] + [",".join(repr(v) for v in p) for p in poses]
        demo = demoplan.Demo.load_csv(self.write("q.csv", "\n".join(lines)))
        ref = demoplan.Demo.from_poses(poses)
        for i in range(6):
            for a, b in zip(demo.pose(i), ref.pose(i)):
                self.assertAlmostEqual(a, b, places=12)

    def test_missing_file(self):
        e = self.assertStatus("DP_ERR_IO", demoplan.Demo.load_csv,
                              os.path.join(self.dir.name, "nope.csv"))
        self.assertIn("nope.csv", e.message)

    def test_none_path(self):
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Demo.load_csv, None)

    def test_empty_ragged_and_non_numeric_files(self):
        self.assertStatus("DP_ERR_PARSE", demoplan.Demo.load_csv, self.write("empty.csv", ""))
        ragged = "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,0,1,0,0\n"
        e = self.assertStatus("DP_ERR_PARSE", demoplan.Demo.load_csv, self.write("r.csv", ragged))
        self.assertIn("3", e.message)  # the row
        bad = "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,abc,0,1,0,0,0\n"
        self.assertStatus("DP_ERR_PARSE", demoplan.Demo.load_csv, self.write("b.csv", bad))

    def test_unknown_columns_only(self):
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.Demo.load_csv,
                          self.write("u.csv", "a,b,c\n1,2,3\n4,5,6\n"))

    def test_pose_errors_carry_the_row(self):
        text = "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,0,2,0,0,0\n"
        load = demoplan.Demo.load_csv
        self.assertStatus("DP_ERR_BAD_QUATERNION", load, self.write("q.csv", text))
        text = "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n"
        self.assertStatus("DP_ERR_BAD_TIMESTAMPS", load, self.write("t.csv", text))
        self.assertStatus("DP_ERR_TOO_FEW_POSES", demoplan.Demo.load_csv,
                          self.write("one.csv", "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n"))


class DemoErrorTest(TestCase):
    def test_none_poses(self):
        e = self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Demo.from_poses, None)
        self.assertIn("poses7", e.message)

    def test_too_few_poses(self):
        self.assertStatus("DP_ERR_TOO_FEW_POSES", demoplan.Demo.from_poses, linear_poses(1))
        self.assertStatus("DP_ERR_TOO_FEW_POSES", demoplan.Demo.from_poses, [])

    def test_nan_names_the_index(self):
        poses = linear_poses(5)
        poses[3][1] = float("nan")
        e = self.assertStatus("DP_ERR_NOT_FINITE", demoplan.Demo.from_poses, poses)
        self.assertIn("3", e.message)
        times = [0.0, 0.1, float("inf"), 0.3, 0.4]
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.Demo.from_poses, linear_poses(5), times)

    def test_non_unit_quaternion_names_the_index(self):
        poses = linear_poses(5)
        poses[2][3:7] = [0.9, 0.0, 0.0, 0.0]
        e = self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.Demo.from_poses, poses)
        self.assertIn("2", e.message)

    def test_timestamps_going_backwards_or_repeating(self):
        self.assertStatus("DP_ERR_BAD_TIMESTAMPS", demoplan.Demo.from_poses, linear_poses(3),
                          [0.0, 0.2, 0.1])
        self.assertStatus("DP_ERR_BAD_TIMESTAMPS", demoplan.Demo.from_poses, linear_poses(3),
                          [0.0, 0.2, 0.2])

    def test_shape_problems_are_refused_by_the_binding(self):
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Demo.from_poses, linear_poses(3),
                          [0.0, 0.1])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Demo.from_poses,
                          [[0, 0, 0, 1, 0, 0], [0, 0, 0, 1, 0, 0]])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Demo.from_poses,
                          [0, 0, 0, 1, 0, 0, 0])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Demo.from_poses,
                          [[0, 0, 0, 1, 0, 0, None]] * 2)

    def test_index_out_of_range(self):
        demo = demoplan.Demo.from_poses(linear_poses(4))
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demo.pose, 4)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demo.pose, -5)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demo.time, 100)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demo.pose, 1.5)

    def test_direct_construction_is_refused(self):
        with self.assertRaises(TypeError):
            demoplan.Demo()


if __name__ == "__main__":
    unittest.main()
