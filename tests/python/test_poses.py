"""Pose helpers against independent numpy math, and their error paths."""

import math
import unittest

import demoplan

from _support import (TestCase, needs_numpy, np, pose_matrix, quat_matrix, random_poses,
                      random_unit_quats, rpy_matrix)

CASES = 300


@needs_numpy
class PoseMathTest(TestCase):
    def setUp(self):
        self.rng = np.random.default_rng(20240611)

    def test_rpy_to_quat_matches_rz_ry_rx(self):
        lo, hi = [-math.pi, -1.5, -math.pi], [math.pi, 1.5, math.pi]
        for rpy in self.rng.uniform(lo, hi, (CASES, 3)):
            q = demoplan.rpy_to_quat(rpy)
            self.assertIsInstance(q, np.ndarray)
            self.assertEqual(q.shape, (4,))
            self.assertAlmostEqual(float(np.linalg.norm(q)), 1.0, places=12)
            np.testing.assert_allclose(quat_matrix(q), rpy_matrix(*rpy), atol=1e-12)

    def test_quat_to_rpy_round_trip(self):
        for q in random_unit_quats(self.rng, CASES):
            rpy = demoplan.quat_to_rpy(q)
            self.assertEqual(rpy.shape, (3,))
            self.assertLessEqual(abs(rpy[1]), math.pi / 2 + 1e-12)
            np.testing.assert_allclose(rpy_matrix(*rpy), quat_matrix(q), atol=1e-9)
            back = demoplan.rpy_to_quat(rpy)
            self.assertAlmostEqual(abs(float(np.dot(back, q))), 1.0, places=9)

    def test_gimbal_lock_sets_roll_to_zero(self):
        q = demoplan.rpy_to_quat([0.3, math.pi / 2, 0.2])
        rpy = demoplan.quat_to_rpy(q)
        self.assertAlmostEqual(rpy[0], 0.0, places=6)
        self.assertAlmostEqual(rpy[1], math.pi / 2, places=6)
        np.testing.assert_allclose(rpy_matrix(*rpy), quat_matrix(q), atol=1e-6)

    def test_pose_matrix_round_trip(self):
        for pose in random_poses(self.rng, CASES):
            m = demoplan.pose_to_matrix(pose)
            self.assertEqual(m.shape, (4, 4))
            np.testing.assert_allclose(m, pose_matrix(pose), atol=1e-12)
            back = demoplan.matrix_to_pose(m)
            self.assertGreaterEqual(back[3], 0.0)  # qw >= 0
            self.assertPoseClose(back, pose, 1e-12)
            self.assertPoseClose(demoplan.matrix_to_pose(m.reshape(16)), pose, 1e-12)

    def test_compose_inverse_relative(self):
        a_all, b_all = random_poses(self.rng, CASES), random_poses(self.rng, CASES)
        for a, b in zip(a_all, b_all):
            ma, mb = pose_matrix(a), pose_matrix(b)
            np.testing.assert_allclose(pose_matrix(demoplan.compose(a, b)), ma @ mb, atol=1e-12)
            np.testing.assert_allclose(pose_matrix(demoplan.inverse(a)), np.linalg.inv(ma),
                                       atol=1e-12)
            np.testing.assert_allclose(pose_matrix(demoplan.relative(a, b)),
                                       np.linalg.inv(ma) @ mb, atol=1e-12)
            self.assertPoseClose(demoplan.compose(a, demoplan.relative(a, b)), b, 1e-12)

    def test_pose_from_xyz_rpy(self):
        pose = demoplan.pose_from_xyz_rpy([0.1, 0.2, 0.3], [0.4, -0.5, 0.6])
        m = pose_matrix(pose)
        np.testing.assert_allclose(m[:3, 3], [0.1, 0.2, 0.3])
        np.testing.assert_allclose(m[:3, :3], rpy_matrix(0.4, -0.5, 0.6), atol=1e-12)

    def test_accepts_lists_tuples_and_float32(self):
        self.assertPoseClose(demoplan.compose(list(demoplan.IDENTITY), demoplan.IDENTITY),
                             demoplan.IDENTITY)
        q32 = np.array([1, 0, 0, 0], dtype=np.float32)
        np.testing.assert_allclose(demoplan.quat_to_rpy(q32), [0, 0, 0])
        ints = demoplan.rpy_to_quat((0, 0, 0))
        np.testing.assert_allclose(ints, [1, 0, 0, 0])
        strided = np.zeros((7, 2))[:, 0]
        strided[3] = 1.0
        self.assertPoseClose(demoplan.inverse(strided), demoplan.IDENTITY)

    def test_identity(self):
        np.testing.assert_allclose(demoplan.pose_to_matrix(demoplan.IDENTITY), np.eye(4))


class PoseErrorTest(TestCase):
    def test_none_is_null_pointer(self):
        e = self.assertStatus("DP_ERR_NULL_POINTER", demoplan.rpy_to_quat, None)
        self.assertIn("rpy", e.message)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.quat_to_rpy, None)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.pose_to_matrix, None)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.matrix_to_pose, None)
        e = self.assertStatus("DP_ERR_NULL_POINTER", demoplan.compose, demoplan.IDENTITY, None)
        self.assertIn("b", e.message)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.inverse, None)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.relative, None, demoplan.IDENTITY)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.pose_from_xyz_rpy, None)

    def test_nan_and_inf(self):
        nan, inf = float("nan"), float("inf")
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.rpy_to_quat, [0, nan, 0])
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.quat_to_rpy, [nan, 0, 0, 0])
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.pose_to_matrix, [inf, 0, 0, 1, 0, 0, 0])
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.compose, [0, 0, nan, 1, 0, 0, 0],
                          demoplan.IDENTITY)

    def test_non_unit_and_zero_quaternions(self):
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.quat_to_rpy, [0, 0, 0, 0])
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.quat_to_rpy, [1.001, 0, 0, 0])
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.pose_to_matrix, [0, 0, 0, 2, 0, 0, 0])
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.inverse, [0, 0, 0, 0.5, 0.5, 0.5, 0])
        # Within 1e-6 of unit norm is accepted and renormalised.
        rpy = demoplan.quat_to_rpy([1 + 5e-7, 0, 0, 0])
        self.assertAlmostEqual(float(rpy[0]), 0.0)

    def test_bad_matrices(self):
        scaled = [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.matrix_to_pose, scaled)
        mirror = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
        self.assertStatus("DP_ERR_BAD_QUATERNION", demoplan.matrix_to_pose, mirror)
        last_row = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.matrix_to_pose, last_row)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.matrix_to_pose, [[1, 0], [0, 1]])
        nan_m = [[1, 0, 0, float("nan")], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.matrix_to_pose, nan_m)

    def test_wrong_lengths_are_refused_before_the_call(self):
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.inverse, [0, 0, 0, 1, 0, 0])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.quat_to_rpy, [[1, 0, 0, 0]])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rpy_to_quat, 0.5)


if __name__ == "__main__":
    unittest.main()
