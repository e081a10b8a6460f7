"""The binding without numpy: plain lists in and out (run in a subprocess that blocks numpy)."""

import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))


class WithoutNumpyTest(unittest.TestCase):
    def test_lists_everywhere(self):
        result = subprocess.run([sys.executable, os.path.join(HERE, "_nonumpy_script.py")],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("no-numpy checks passed", result.stdout)


if __name__ == "__main__":
    unittest.main()
