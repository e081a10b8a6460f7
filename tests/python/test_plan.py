"""Object planning through the binding: the L insertion guided by its demonstration."""

import os

import demoplan
from demoplan.plan import Path, plan_object, planner_names

from _support import SOURCE_DIR, TestCase, requires_symbols

L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")


@requires_symbols("dp_plan_object", "dp_path_poses", "dp_planner_count")
class PlanTest(TestCase):
    def test_exported_at_the_package_top(self):
        self.assertIs(demoplan.plan_object, plan_object)
        self.assertIs(demoplan.Path, Path)

    def test_planner_names(self):
        names = planner_names()
        self.assertEqual(names[0], "DDRRTConnect")
        for n in ("RRTConnect", "BiTRRT", "KPIECE1", "PRM"):
            self.assertIn(n, names)

    def test_guided_l_insertion_is_solved_and_reproducible(self):
        with demoplan.Scene.load(os.path.join(L_DIR, "scene.json")) as scene, \
                demoplan.Demo.load_csv(os.path.join(L_DIR, "demo.csv")) as demo:
            a = plan_object(scene, demo, seed=5, checks_per_second=1e5, time_limit=60)
            b = plan_object(scene, demo, seed=5, checks_per_second=1e5, time_limit=60)
            self.assertIsInstance(a, Path)
            self.assertEqual(a.status, "solved", a.message)
            poses = [list(p) for p in a.poses]
            self.assertGreaterEqual(len(poses), 2)
            self.assertEqual(poses, [list(p) for p in b.poses])
            for p in poses:
                self.assertFalse(scene.check_pose(p).colliding)
            self.assertEqual(a.segments[0]["from"], -1)
            self.assertEqual(a.segments[-1]["to"], -2)
            self.assertEqual(a.used_key_poses, sorted(a.used_key_poses))
            self.assertEqual(a.seed, 5)
            self.assertGreater(a.validity_checks, 0)

    def test_bad_input_and_cancel(self):
        with demoplan.Scene.load(os.path.join(L_DIR, "scene.json")) as scene:
            self.assertStatus("DP_ERR_UNKNOWN_NAME", plan_object, scene, planner="nope")
            self.assertStatus("DP_ERR_OUT_OF_RANGE", plan_object, scene, time_limit=0)
            self.assertStatus("DP_ERR_OUT_OF_RANGE", plan_object, scene, split_try_time=-1)
            p = plan_object(scene, None, time_limit=20, should_stop=lambda: True)
            self.assertEqual(p.status, "cancelled")
            self.assertEqual(len(p.poses), 0)
