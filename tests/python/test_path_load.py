"""Path.load (dp_path_load_json): a planned L insertion path written with write_json and
read back returns the same values from every property; bad files raise with their
status."""

import json
import os
import shutil
import tempfile

import demoplan
from demoplan.plan import Path, plan_object

from _support import SOURCE_DIR, TestCase, requires_symbols

L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")


@requires_symbols("dp_plan_object", "dp_path_write_json", "dp_path_load_json")
class PathLoadTest(TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="demoplan_path_load_")
        self.addCleanup(shutil.rmtree, self.tmp, True)

    def test_written_path_loads_with_the_same_values(self):
        with demoplan.Scene.load(os.path.join(L_DIR, "scene.json")) as scene, \
                demoplan.Demo.load_csv(os.path.join(L_DIR, "demo.csv")) as demo:
            planned = plan_object(scene, demo, seed=1, checks_per_second=1e5, time_limit=20)
        file = os.path.join(self.tmp, "path.json")
        planned.write_json(file)
        with Path.load(file) as loaded:
            self.assertIsInstance(loaded, Path)
            self.assertEqual(loaded.status, "solved")
            for name in ("status", "message", "planner", "seed", "validity_checks", "total_time",
                         "used_key_poses", "candidates", "segments", "replaced"):
                self.assertEqual(getattr(loaded, name), getattr(planned, name), name)
            for name in ("poses", "raw_poses"):
                self.assertEqual([list(p) for p in getattr(loaded, name)],
                                 [list(p) for p in getattr(planned, name)], name)
            self.assertGreaterEqual(len(loaded.poses), 2)
        planned.close()

    def test_bad_files_raise_with_their_status(self):
        missing = os.path.join(self.tmp, "missing.json")
        e = self.assertStatus("DP_ERR_IO", Path.load, missing)
        self.assertIn(missing, e.message)
        doc = {"format": "demoplan.path", "version": 2}
        file = os.path.join(self.tmp, "v2.json")
        with open(file, "w") as f:
            json.dump(doc, f)
        e = self.assertStatus("DP_ERR_UNSUPPORTED", Path.load, file)
        self.assertIn("version", e.message)
        with open(file, "w") as f:
            f.write('{"format": "demoplan.path",\n "version": 1,,}')
        e = self.assertStatus("DP_ERR_PARSE", Path.load, file)
        self.assertIn("line 2", e.message)
        with self.assertRaises(demoplan.DemoplanError):
            Path.load(42)


if __name__ == "__main__":
    import unittest
    unittest.main()
