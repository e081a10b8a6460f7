"""Shared helpers of the command-line tests (not a test module itself).

The tests run the built `demoplan` executable as a user would and check what it prints
and writes. ctest passes the executable and the source tree through the environment
(tests/cli/CMakeLists.txt): DEMOPLAN_CLI, DEMOPLAN_SOURCE_DIR.
"""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

SOURCE_DIR = os.environ.get("DEMOPLAN_SOURCE_DIR",
                            os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("DEMOPLAN_CLI", "")
L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")
L_SCENE = os.path.join(L_DIR, "scene.json")
L_DEMO = os.path.join(L_DIR, "demo.csv")
NEXTAGE = os.path.join(SOURCE_DIR, "examples", "robots", "nextage_like.urdf")

# The robot settings of `make demo` (scripts/demo) for the L insertion.
NEXTAGE_BASE, NEXTAGE_TIP = "WAIST", "RARM_JOINT5_Link"
NEXTAGE_BASE_POSE = [-0.45, 0.2, 0.0, 1.0, 0.0, 0.0, 0.0]
NEXTAGE_GRASP = [-0.046, 0.0, 0.15, 1.0, 0.0, 0.0, 0.0]
NEXTAGE_REST = "LARM_JOINT1=-0.01,LARM_JOINT2=-1.57"

# Generous: the commands take well under a second in Release, seconds under ASan.
TIMEOUT_S = 120


def csv(values):
    return ",".join(repr(float(v)) for v in values)


def run(*args):
    """Runs demoplan with args; returns the CompletedProcess (text stdout/stderr)."""
    return subprocess.run([CLI] + [str(a) for a in args], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, timeout=TIMEOUT_S)


def read_json(path):
    with open(path) as f:
        return json.load(f)


# Pose algebra on x y z qw qx qy qz lists (stdlib only).
def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return [aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw]


def rotate(q, v):
    w, x, y, z = quat_mul(quat_mul(q, [0.0] + list(v)), [q[0], -q[1], -q[2], -q[3]])
    return [x, y, z]


def compose(a, b):
    """a * b for poses x y z qw qx qy qz."""
    t = rotate(a[3:], b[:3])
    return [a[0] + t[0], a[1] + t[1], a[2] + t[2]] + quat_mul(a[3:], b[3:])


def inverse(a):
    q = [a[3], -a[4], -a[5], -a[6]]
    return [-x for x in rotate(q, a[:3])] + q


def pose_distance(a, b):
    """(translation distance, rotation angle in rad) between two poses."""
    import math
    dt = math.sqrt(sum((a[i] - b[i]) ** 2 for i in range(3)))
    dot = abs(sum(a[3 + i] * b[3 + i] for i in range(4)))
    return dt, 2 * math.acos(min(1.0, dot))


class CliTestCase(unittest.TestCase):
    """Skips (fails under CI=true) without the executable; gives each test a temp dir."""

    @classmethod
    def setUpClass(cls):
        if not CLI or not os.path.isfile(CLI):
            reason = "DEMOPLAN_CLI=%r is not the built demoplan executable" % CLI
            if os.environ.get("CI", "").lower() == "true":
                raise AssertionError(reason)
            raise unittest.SkipTest(reason)

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="demoplan_cli_")
        self.addCleanup(shutil.rmtree, self.tmp, True)

    def tmp_path(self, name):
        return os.path.join(self.tmp, name)

    def assertSucceeded(self, r):
        self.assertEqual(r.returncode, 0, "exit %d\nstdout:\n%s\nstderr:\n%s"
                         % (r.returncode, r.stdout, r.stderr))

    def assertFailedWith(self, r, *words, code=1):
        """Exit status `code` (1: a library call failed, 2: bad command line), stderr
        naming every word."""
        self.assertEqual(r.returncode, code, "expected exit %d, got %d\nstdout:\n%s\nstderr:\n%s"
                         % (code, r.returncode, r.stdout, r.stderr))
        for w in words:
            self.assertIn(w, r.stderr)
