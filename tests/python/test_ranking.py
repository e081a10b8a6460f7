"""Key-pose ranking through the binding, checked against numpy's own polynomial fit."""

import math
import unittest

import demoplan

from _support import TestCase, needs_numpy, np

STEP_T = 1.23  # off-centre, so no two poses tie by symmetry


def pitch_step_demo(n=120, rate=30.0, sharpness=4.0, noise=0.0, seed=0):
    """Position fixed, pitch rising 0 -> 0.5 rad in a smooth step at STEP_T: (poses, t, pitch)."""
    t = np.arange(n) / rate
    pitch = 0.25 * (1 + np.tanh(sharpness * (t - STEP_T)))
    if noise:
        pitch = pitch + np.random.default_rng(seed).normal(0, noise, n)
    q = np.stack([np.cos(pitch / 2), np.zeros(n), np.sin(pitch / 2), np.zeros(n)], axis=1)
    poses = np.hstack([np.tile([0.3, -0.1, 0.2], (n, 1)), q])
    return poses, t, pitch


def numpy_reference(t, y, degree, order):
    """numpy's least-squares polynomial (scaled domain) and its derivative at t."""
    poly = np.polynomial.Polynomial.fit(t, y, degree)
    return poly(t), poly.deriv(order)(t), poly


@needs_numpy
class RankingAgainstNumpyTest(TestCase):
    def check_against_numpy(self, poses, t, y, degree, order, coordinate="auto"):
        demo = demoplan.Demo.from_poses(poses, t)
        ranking = demoplan.rank(demo, coordinate=coordinate, fit="poly:%d" % degree,
                                derivative=order)
        fitted, deriv, _ = numpy_reference(t, y, degree, order)
        kps = ranking.keyposes
        self.assertEqual(len(kps), len(t))
        self.assertEqual(len(ranking), len(t))
        scale = np.max(np.abs(deriv))
        for k, kp in enumerate(kps):
            self.assertIsInstance(kp, demoplan.KeyPose)
            self.assertEqual(kp.rank, k + 1)
            self.assertAlmostEqual(kp.t, t[kp.index], places=12)
            self.assertAlmostEqual(kp.value, y[kp.index], places=9)
            self.assertAlmostEqual(kp.fitted, fitted[kp.index], delta=1e-8)
            self.assertAlmostEqual(kp.derivative, deriv[kp.index], delta=1e-7 * scale)
            np.testing.assert_allclose(kp.pose, poses[kp.index], atol=1e-12)
        # Order: descending |D_n| by numpy's values, up to rounding-level near-ties.
        ref = np.abs(deriv[[kp.index for kp in kps]])
        self.assertTrue(np.all(np.diff(ref) <= 1e-7 * scale), "not in numpy's |D| order")
        self.assertEqual(sorted(kp.index for kp in kps), list(range(len(t))))
        rms = math.sqrt(float(np.mean((y - fitted) ** 2)))
        self.assertAlmostEqual(ranking.fit_rms, rms, delta=1e-9)
        return ranking

    def test_pitch_step_ranks_poses_near_the_step_first(self):
        # A global polynomial needs enough degree for a step: degree 7 here would rank the
        # ends first (as numpy's own fit does), degree 11 follows the step.
        poses, t, pitch = pitch_step_demo()
        ranking = self.check_against_numpy(poses, t, pitch, 11, 1)
        self.assertEqual(ranking.coordinate, "pitch")  # auto picks the moving coordinate
        self.assertEqual(ranking.coordinate_id, demoplan.COORD_PITCH)
        step_index = STEP_T * 30
        for kp in ranking.top(5):
            self.assertLess(abs(kp.index - step_index), 8, kp)
            self.assertGreater(kp.derivative, 0)

    def test_second_derivative(self):
        poses, t, pitch = pitch_step_demo()
        ranking = self.check_against_numpy(poses, t, pitch, 9, 2, coordinate="pitch")
        self.assertEqual(ranking.derivative_order, 2)

    def test_noisy_demo_and_other_degrees(self):
        poses, t, pitch = pitch_step_demo(n=200, noise=0.01, seed=3)
        for degree in (3, 5, 11):
            self.check_against_numpy(poses, t, pitch, degree, 1, coordinate="pitch")

    def test_position_coordinate_by_number(self):
        rng = np.random.default_rng(11)
        n = 90
        t = np.sort(rng.uniform(0, 4, n))
        t = t + np.arange(n) * 1e-6  # strictly increasing
        x = 0.2 * np.sin(1.5 * t) + 0.05 * t
        poses = np.zeros((n, 7))
        poses[:, 0], poses[:, 3] = x, 1.0
        ranking = self.check_against_numpy(poses, t, x, 6, 1, coordinate=demoplan.COORD_X)
        self.assertEqual(ranking.coordinate, "x")

    def test_curve_samples_the_fit(self):
        poses, t, pitch = pitch_step_demo()
        ranking = demoplan.rank(demoplan.Demo.from_poses(poses, t), "pitch", "polynomial", degree=7)
        ct, cv, cd = ranking.curve(301)
        for a in (ct, cv, cd):
            self.assertIsInstance(a, np.ndarray)
            self.assertEqual(a.shape, (301,))
        np.testing.assert_allclose(ct, np.linspace(t[0], t[-1], 301), atol=1e-12)
        _, _, poly = numpy_reference(t, pitch, 7, 1)
        np.testing.assert_allclose(cv, poly(ct), atol=1e-8)
        np.testing.assert_allclose(cd, poly.deriv(1)(ct), atol=1e-7 * np.max(np.abs(cd)))

    def test_spline_fit(self):
        poses, t, pitch = pitch_step_demo(noise=0.002, seed=5)
        demo = demoplan.Demo.from_poses(poses, t)
        for fit in ("spline", "spline:0.0001", demoplan.FIT_SPLINE):
            ranking = demoplan.rank(demo, coordinate="pitch", fit=fit)
            self.assertEqual(ranking.fit, "spline")
            self.assertLess(abs(ranking.top(1)[0].index - STEP_T * 30), 6)
            self.assertLess(ranking.fit_rms, 0.01)
        tight = demoplan.rank(demo, "pitch", "spline", smoothing=0.0)
        self.assertLess(tight.fit_rms, 1e-9)  # lambda = 0 interpolates

    def test_spline_follows_a_sharp_step(self):
        poses, t, _ = pitch_step_demo(sharpness=12.0)
        ranking = demoplan.rank(demoplan.Demo.from_poses(poses, t), fit="spline:1e-4")
        self.assertEqual(ranking.coordinate, "pitch")
        for kp in ranking.top(5):
            self.assertLess(abs(kp.index - STEP_T * 30), 4, kp)

    def test_demo_rank_method_and_context_manager(self):
        poses, t, _ = pitch_step_demo()
        with demoplan.Demo.from_poses(poses, t) as demo, demo.rank(coordinate="pitch") as r:
            self.assertEqual(r.degree, 7)  # the library's default
            self.assertEqual(r.fit, "polynomial")
            self.assertIn("pitch", repr(r))
        self.assertTrue(r.closed)


class RankingTieTest(TestCase):
    def test_equal_derivatives_keep_index_order(self):
        poses = [[0.01 * i, 0, 0, 1, 0, 0, 0] for i in range(12)]
        ranking = demoplan.rank(demoplan.Demo.from_poses(poses), "x", "poly:1")
        self.assertEqual([kp.index for kp in ranking.keyposes], list(range(12)))
        for kp in ranking.keyposes:
            self.assertAlmostEqual(kp.derivative, 0.3, places=9)  # 0.01 m per 1/30 s

    def test_lists_are_returned_as_lists_or_arrays(self):
        poses = [[0.01 * i * i, 0, 0, 1, 0, 0, 0] for i in range(10)]
        kp = demoplan.rank(demoplan.Demo.from_poses(poses), "x", "poly:2").keyposes[0]
        self.assertEqual(kp.index, 9)
        self.assertEqual(len(kp.pose), 7)


class RankingErrorTest(TestCase):
    def setUp(self):
        self.demo = demoplan.Demo.from_poses(
            [[0.01 * i, 0, 0.001 * i * i, 1, 0, 0, 0] for i in range(10)])

    def test_unknown_coordinate_name(self):
        e = self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.rank, self.demo, coordinate="pitchh")
        self.assertIn("pitchh", e.message)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.rank, self.demo, coordinate=42)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.coordinate_from_name, "PITCH")

    def test_unknown_fit(self):
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.rank, self.demo, fit="cubic")
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.rank, self.demo, fit=9)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rank, self.demo, fit="poly:x")
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rank, self.demo, fit="poly:7",
                          degree=5)

    def test_out_of_range_fields_name_the_field(self):
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, self.demo, degree=0)
        self.assertIn("degree", e.message)
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, self.demo, derivative=3)
        self.assertIn("derivative", e.message)
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, self.demo, fit="spline",
                              smoothing=-1.0)
        self.assertIn("smoothing", e.message)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, self.demo, degree=2 ** 40)

    def test_nan_fields(self):
        e = self.assertStatus("DP_ERR_NOT_FINITE", demoplan.rank, self.demo,
                              smoothing=float("nan"))
        self.assertIn("smoothing", e.message)
        self.assertStatus("DP_ERR_NOT_FINITE", demoplan.rank, self.demo,
                          min_range_m=float("inf"))

    def test_degree_at_least_the_pose_count(self):
        e = self.assertStatus("DP_ERR_TOO_FEW_POSES", demoplan.rank, self.demo, fit="poly:10")
        self.assertIn("10", e.message)
        two = demoplan.Demo.from_poses([[0, 0, 0, 1, 0, 0, 0], [1, 0, 0, 1, 0, 0, 0]])
        self.assertStatus("DP_ERR_TOO_FEW_POSES", demoplan.rank, two, fit="spline")

    def test_none_and_wrong_demo(self):
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.rank, None)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rank, [[0, 0, 0, 1, 0, 0, 0]] * 3)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.rank, self.demo, degree=7.0)

    def test_curve_sample_counts(self):
        ranking = demoplan.rank(self.demo, "x", "poly:2")
        self.assertStatus("DP_ERR_OUT_OF_RANGE", ranking.curve, 1)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", ranking.curve, -5)
        # Refused by the library before the binding allocates anything.
        self.assertStatus("DP_ERR_OUT_OF_RANGE", ranking.curve, 10 ** 9)
        t, v, d = ranking.curve(2)
        self.assertEqual(len(t), 2)

    def test_coordinate_names(self):
        names = ["auto", "x", "y", "z", "roll", "pitch", "yaw", "angle"]
        for i, name in enumerate(names):
            self.assertEqual(demoplan.coordinate_name(i), name)
            self.assertEqual(demoplan.coordinate_from_name(name), i)
        self.assertIsNone(demoplan.coordinate_name(8))
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.coordinate_from_name, None)

    def test_rank_failure_leaves_the_demo_usable(self):
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, self.demo, degree=0)
        self.assertEqual(len(demoplan.rank(self.demo, "z", "poly:2")), 10)


if __name__ == "__main__":
    unittest.main()


@needs_numpy
class ConfidenceTest(TestCase):
    """Per-pose confidences: carried by the demo, skipped or down-weighted by rank()."""

    def glitched(self):
        # A slow step at STEP_T and four tracker glitch frames (pitch off by 1 rad, a
        # flipped marker solution) at low confidence, far from it.
        poses, t, pitch = pitch_step_demo(sharpness=2.0)
        confidence = np.full(len(t), 0.9)
        for i in (10, 11, 70, 71):
            bad = pitch[i] + 1.0
            poses[i, 3:] = [math.cos(bad / 2), 0, math.sin(bad / 2), 0]
            confidence[i] = 0.1
        return poses, t, confidence

    def test_demo_carries_and_validates_confidence(self):
        poses, t, confidence = self.glitched()
        demo = demoplan.Demo.from_poses(poses, t, confidence=confidence)
        self.assertTrue(demo.has_confidence)
        np.testing.assert_array_equal(demo.confidence, confidence)
        plain = demoplan.Demo.from_poses(poses, t)
        self.assertFalse(plain.has_confidence)
        np.testing.assert_array_equal(plain.confidence, np.ones(len(t)))
        confidence[3] = 1.5
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.Demo.from_poses, poses, t,
                          confidence=confidence)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Demo.from_poses, poses, t,
                          confidence=confidence[:-1])

    def test_glitches_are_skipped_or_outweighed(self):
        poses, t, confidence = self.glitched()
        demo = demoplan.Demo.from_poses(poses, t, confidence=confidence)
        step = STEP_T * 30
        plain = demoplan.rank(demo, coordinate="pitch", fit="spline", weight_by_confidence=False)
        self.assertGreater(abs(plain.keyposes[0].index - step), 20)  # fooled by a glitch
        skipped = demoplan.rank(demo, coordinate="pitch", fit="spline", min_confidence=0.5)
        self.assertEqual(len(skipped), len(t) - 4)
        self.assertNotIn(10, [k.index for k in skipped.keyposes])
        self.assertLess(abs(skipped.keyposes[0].index - step), 5)
        weighted = demoplan.rank(demo, coordinate="pitch", fit="spline")
        self.assertEqual(len(weighted), len(t))
        self.assertLess(abs(weighted.keyposes[0].index - step), 5)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.rank, demo, min_confidence=2)
