"""Shared helpers of the Python binding tests (not a test module itself)."""

import os
import unittest

import demoplan
import demoplan._lib

try:
    import numpy as np
except ImportError:  # the reference math needs numpy; tests that use it skip without
    np = None

SOURCE_DIR = os.environ.get("DEMOPLAN_SOURCE_DIR",
                            os.path.join(os.path.dirname(__file__), "..", ".."))
UNDER_CI = os.environ.get("CI", "").lower() == "true"


def requires_symbols(*names):
    """Skips a test (fails it under CI=true) when the loaded library lacks a C function."""
    missing = [n for n in names if n in demoplan._lib.missing_symbols]

    def decorate(obj):
        if not missing:
            return obj
        reason = "%s not exported by %s (not implemented yet)" % (
            ", ".join(missing), demoplan.library_path())
        if UNDER_CI:
            return _failing(obj, reason)
        return unittest.skip(reason)(obj)
    return decorate


def _failing(obj, reason):
    if isinstance(obj, type):
        def setUpClass(cls):
            raise AssertionError(reason)
        obj.setUpClass = classmethod(setUpClass)
        return obj

    def test(self):
        self.fail(reason)
    return test


MESH_SYMBOLS = ("dp_mesh_from_arrays", "dp_mesh_load", "dp_mesh_bounds")
SCENE_SYMBOLS = MESH_SYMBOLS + ("dp_scene_create", "dp_scene_commit", "dp_scene_check_pose",
                                "dp_scene_distance", "dp_scene_load")


def needs_numpy(obj):
    """Skips a test when numpy is not importable."""
    return unittest.skipIf(np is None, "numpy is not importable")(obj)


def random_unit_quats(rng, n):
    """n random unit quaternions (wxyz), uniformly distributed on SO(3)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def random_poses(rng, n, spread=1.0):
    """n random poses (n, 7)."""
    return np.hstack([rng.uniform(-spread, spread, size=(n, 3)), random_unit_quats(rng, n)])


def quat_matrix(q):
    """Rotation matrix of a unit quaternion wxyz (independent of the library)."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def rpy_matrix(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def pose_matrix(pose):
    """4x4 homogeneous matrix of a pose (independent of the library)."""
    m = np.eye(4)
    m[:3, :3] = quat_matrix(np.asarray(pose[3:7], dtype=float))
    m[:3, 3] = pose[:3]
    return m


class TestCase(unittest.TestCase):
    """unittest.TestCase with an assertion on DemoplanError's status."""

    def assertStatus(self, name, fn, *args, **kwargs):
        """Asserts that fn(*args, **kwargs) raises DemoplanError with status `name`."""
        with self.assertRaises(demoplan.DemoplanError) as cm:
            fn(*args, **kwargs)
        e = cm.exception
        self.assertEqual(e.name, name, "message: %s" % e.message)
        self.assertEqual(int(e.status), int(getattr(demoplan.Status, name[len("DP_"):])))
        self.assertTrue(e.message, "the error carries no message")
        self.assertIn(name, str(e))
        return e

    def assertPoseClose(self, a, b, tol=1e-9):
        """Poses equal up to the quaternion's sign (numpy arrays or lists)."""
        a, b = [float(x) for x in a], [float(x) for x in b]
        sign = 1.0 if sum(x * y for x, y in zip(a[3:], b[3:])) >= 0 else -1.0
        want = b[:3] + [sign * x for x in b[3:]]
        self.assertEqual(len(a), 7)
        worst = max(abs(x - y) for x, y in zip(a, want))
        self.assertLessEqual(worst, tol, "poses differ by %g: %s vs %s" % (worst, a, b))


SHARED_DIR = os.environ.get("DEMOPLAN_SHARED_DIR", "")


def shared_path(*parts):
    """A file of ../shared (DEMOPLAN_SHARED_DIR); skips the test without it, fails under CI."""
    path = os.path.join(SHARED_DIR, *parts)
    if not SHARED_DIR or not os.path.exists(path):
        reason = "%s is missing (set DEMOPLAN_SHARED_DIR)" % path
        if UNDER_CI:
            raise AssertionError(reason + "; CI=true: shared data is required")
        raise unittest.SkipTest(reason)
    return path
