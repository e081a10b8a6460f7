"""Finding the library: DEMOPLAN_LIBRARY, an installed layout, and clear failures."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import demoplan
from demoplan import _loader

PACKAGE_DIR = os.path.dirname(os.path.abspath(demoplan.__file__))
PRINT_PATH = "import demoplan; print(demoplan.library_path()); print(demoplan.version_string())"


def run_python(code, env_changes, cwd):
    env = {k: v for k, v in os.environ.items()
           if k not in ("DEMOPLAN_LIBRARY", "PYTHONPATH", "LD_LIBRARY_PATH")}
    env.update(env_changes)
    return subprocess.run([sys.executable, "-c", code], env=env, cwd=cwd,
                          capture_output=True, text=True, timeout=120)


class InstalledLayoutTest(unittest.TestCase):
    """Copies the package and the built library into a fake prefix, as an install does."""

    def setUp(self):
        self.prefix = tempfile.mkdtemp()
        self.site = os.path.join(self.prefix, "lib", "python3", "dist-packages")
        shutil.copytree(PACKAGE_DIR, os.path.join(self.site, "demoplan"),
                        ignore=shutil.ignore_patterns("__pycache__", "_install_location.py"))
        self.built = os.path.realpath(demoplan.library_path())

    def tearDown(self):
        shutil.rmtree(self.prefix)

    def place_library(self, libdir):
        os.makedirs(libdir, exist_ok=True)
        target = os.path.join(libdir, _loader.SONAME)
        os.symlink(self.built, target)
        return target

    def test_recorded_install_location(self):
        # As bindings/python/CMakeLists.txt writes it for an install into lib/x86_64-linux-gnu.
        libdir = os.path.join(self.prefix, "lib", "x86_64-linux-gnu")
        target = self.place_library(libdir)
        with open(os.path.join(self.site, "demoplan", "_install_location.py"), "w") as f:
            f.write('LIBDIR = "../../../x86_64-linux-gnu"\n')
        result = run_python(PRINT_PATH, {"PYTHONPATH": self.site}, self.prefix)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(os.path.normpath(result.stdout.splitlines()[0]), os.path.normpath(target))
        self.assertEqual(result.stdout.splitlines()[1], demoplan.version_string())

    def test_prefix_lib_guessed_from_the_package_path(self):
        target = self.place_library(os.path.join(self.prefix, "lib"))
        result = run_python(PRINT_PATH, {"PYTHONPATH": self.site}, self.prefix)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(os.path.normpath(result.stdout.splitlines()[0]), os.path.normpath(target))

    def test_environment_variable_wins(self):
        self.place_library(os.path.join(self.prefix, "lib"))
        result = run_python(PRINT_PATH, {"PYTHONPATH": self.site,
                                         "DEMOPLAN_LIBRARY": self.built}, self.prefix)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.splitlines()[0], self.built)

    def test_bad_environment_variable_is_an_import_error(self):
        missing = os.path.join(self.prefix, "nowhere", "libdemoplan.so.0")
        result = run_python("import demoplan", {"PYTHONPATH": self.site,
                                                "DEMOPLAN_LIBRARY": missing}, self.prefix)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("ImportError", result.stderr)
        self.assertIn("DEMOPLAN_LIBRARY", result.stderr)

    def test_nothing_found_names_the_places_tried(self):
        result = run_python("import demoplan", {"PYTHONPATH": self.site}, self.prefix)
        if result.returncode == 0:
            self.skipTest("a demoplan library is installed system-wide")
        self.assertIn("ImportError", result.stderr)
        self.assertIn("DEMOPLAN_LIBRARY", result.stderr)
        self.assertIn(self.prefix, result.stderr)


if __name__ == "__main__":
    unittest.main()
