"""``import demoplan`` loads neither OpenCV (the vision module is loaded by the first
vision call) nor numpy (imported by the first array conversion); without the module a
vision call raises DP_ERR_UNSUPPORTED naming the file; nor the slow standard modules
(dataclasses, pathlib, json...). Each case in a fresh interpreter."""

import json
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))


def run(**env):
    result = subprocess.run([sys.executable, os.path.join(HERE, "_lean_import_script.py")],
                            capture_output=True, text=True, timeout=120,
                            env=dict(os.environ, **env))
    if result.returncode != 0:
        raise AssertionError(result.stdout + result.stderr)
    return json.loads(result.stdout.strip().splitlines()[-1])


class LeanImportTest(unittest.TestCase):
    def test_import_loads_no_opencv_and_no_numpy(self):
        r = run()
        self.assertEqual(r["after_import"], {"opencv": False, "vision_module": False, "numpy": False})
        self.assertEqual(r["slow_stdlib_loaded"], [])
        # Lists in and out of the library, no vision: still no OpenCV (numpy is then
        # imported, the binding's arrays being numpy arrays when it can).
        self.assertFalse(r["after_lists"]["opencv"])
        self.assertFalse(r["after_lists"]["vision_module"])
        self.assertEqual(r.get("markers"), 0, r)
        self.assertTrue(r["after_vision"]["opencv"])
        self.assertTrue(r["after_vision"]["vision_module"])

    def test_missing_module_is_unsupported_naming_the_file(self):
        missing = os.path.join(HERE, "no-such-dir", "libdemoplan-vision.so.0")
        r = run(DEMOPLAN_VISION_MODULE=missing)
        self.assertEqual(r["error"]["name"], "DP_ERR_UNSUPPORTED")
        self.assertIn("dp_detect_markers: the vision module is not available", r["error"]["message"])
        self.assertIn(missing, r["error"]["message"])
        self.assertIn("cannot open shared object file", r["error"]["message"])
        self.assertFalse(r["after_vision"]["opencv"])


if __name__ == "__main__":
    unittest.main()
