"""Def structs from keyword arguments: every field reachable by its C name, the library's
defaults kept for the rest, wrong names, types and overflows refused with the status."""

import os
import unittest

import demoplan
from demoplan._defs import KINDS, settable_fields

from _support import SOURCE_DIR, TestCase

L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")


class DefaultOptionsTest(TestCase):
    def test_every_kind_lists_its_settable_fields(self):
        for kind, ctype in KINDS.items():
            options = demoplan.default_options(kind)
            self.assertEqual(set(options), set(settable_fields(ctype)), kind)
            self.assertNotIn("struct_size", options)
        robot_plan = demoplan.default_options("robot_plan")
        self.assertEqual(robot_plan["world_T_base"], [0, 0, 0, 1, 0, 0, 0])
        self.assertEqual((robot_plan["rate_hz"], robot_plan["self_collision"]), (100.0, 1))
        self.assertIsNone(robot_plan["seed"])
        self.assertEqual(demoplan.default_options("detect")["dictionary"], "DICT_6X6_250")


class PlanParamsTest(TestCase):
    def test_every_tuning_parameter_is_a_plan_keyword_with_its_default(self):
        params = demoplan.plan_params()
        defaults = demoplan.default_options("plan")
        self.assertIn("budget_growth", [p["name"] for p in params])
        for p in params:
            self.assertIn(p["name"], defaults)
            self.assertEqual(defaults[p["name"]], p["default_value"], p["name"])
            self.assertLessEqual(p["min_value"], p["default_value"])
            self.assertLessEqual(p["default_value"], p["max_value"])
            self.assertIsInstance(p["integer"], bool)

    def test_out_of_range_refused_by_the_planner_with_the_table_message(self):
        scene = demoplan.Scene.load(os.path.join(L_DIR, "scene.json"))
        try:
            e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.plan_object, scene,
                                  free_pose_radius=0)
            self.assertIn("free_pose_radius = 0 must be > 0", e.message)
        finally:
            scene.close()


class PlanOptionsTest(TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scene = demoplan.Scene.load(os.path.join(L_DIR, "scene.json"))
        cls.demo = demoplan.Demo.load_csv(os.path.join(L_DIR, "demo.csv"))

    @classmethod
    def tearDownClass(cls):
        cls.scene.close()
        cls.demo.close()

    def test_research_knobs_and_callbacks_reach_the_planner(self):
        calls = []
        path = demoplan.plan_object(self.scene, self.demo, seed=3, checks_per_second=1e5,
                                    budget_growth=1.5, max_candidates=4, max_checks=10 ** 7,
                                    rank={"fit": "spline", "coordinate": "pitch"},
                                    progress=lambda attempts, inserted, elapsed:
                                    calls.append((attempts, inserted, elapsed)))
        self.assertEqual(path.status, "solved", path.message)
        self.assertEqual(len(path.candidates), 4)  # max_candidates was applied
        self.assertTrue(calls)
        self.assertTrue(all(a >= 1 and e >= 0 for a, _, e in calls), calls)

    def test_refused_options(self):
        plan = demoplan.plan_object
        e = self.assertStatus("DP_ERR_UNKNOWN_NAME", plan, self.scene, budget_grwoth=2)
        self.assertIn("budget_growth", e.message)  # the list of fields
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", plan, self.scene, seed=1.5)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", plan, self.scene, time_limit="30")
        self.assertStatus("DP_ERR_OUT_OF_RANGE", plan, self.scene, max_candidates=2 ** 32)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", plan, self.scene, budget_growth=0.5)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", plan, self.scene, rank={"order": 1})
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", plan, self.scene, should_stop=42)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", plan, self.scene, user=None)  # closures instead

    def test_rank_time_limit_and_cancel(self):
        self.assertStatus("DP_ERR_CANCELLED", demoplan.rank, self.demo, should_stop=lambda: True)
        ranking = demoplan.rank(self.demo, time_limit_s=60)
        self.assertEqual(len(ranking), len(self.demo))


class ConstraintsTest(TestCase):
    def test_set_and_read_back(self):
        verts = [[x, y, z] for x in (0, 0.1) for y in (0, 0.1) for z in (0, 0.1)]
        with demoplan.Mesh.from_arrays(verts, [[0, 1, 3], [4, 6, 7]]) as cube, \
                demoplan.Scene.create() as scene:
            scene.set_object("part", cube)
            scene.set_constraints(frame="scene", bounded=["yaw"], rpy_min=[0, 0, -0.5],
                                  rpy_max=[0, 0, 0.5], locked=["roll", "pitch"])
            c = scene.constraints
            self.assertEqual(c["frame"], demoplan.FRAMES["scene"])
            self.assertEqual(c["bounded"], demoplan.AXES["yaw"])
            self.assertEqual(c["locked"], demoplan.AXES["roll"] | demoplan.AXES["pitch"])
            self.assertEqual(c["rpy_max"], [0, 0, 0.5])
            self.assertStatus("DP_ERR_UNKNOWN_NAME", scene.set_constraints, locked=["twist"])
            self.assertStatus("DP_ERR_OUT_OF_RANGE", scene.set_constraints, bounded=["yaw"],
                              rpy_min=[0, 0, 1.0], rpy_max=[0, 0, 0.5])


if __name__ == "__main__":
    unittest.main()
