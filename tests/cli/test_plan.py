"""`demoplan plan`: the L insertion planned from its demonstration, the path file it
writes, and bad input reported with what is wrong."""

import json
import os
import unittest

from _cli import L_DEMO, L_SCENE, CliTestCase, read_json, run


class PlanTest(CliTestCase):
    def test_l_insertion_is_solved_and_the_path_file_goes_from_start_to_goal(self):
        out = self.tmp_path("path.json")
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--seed", 1, "--json", "--out", out)
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        self.assertEqual(report["status"], "solved", report["message"])
        self.assertEqual(report["seed"], 1)
        self.assertEqual(report["planner"], "DDRRTConnect")
        self.assertEqual(report["out"], out)
        self.assertGreaterEqual(len(report["used_key_poses"]), 1)
        self.assertGreater(report["validity_checks"], 0)

        path = read_json(out)
        self.assertEqual(path["format"], "demoplan.path")
        self.assertEqual(path["version"], 1)
        self.assertEqual(path["status"], "solved")
        scene = read_json(L_SCENE)
        start = scene["start"]["xyz"] + scene["start"]["quat_wxyz"]
        goal = scene["goal"]["xyz"] + scene["goal"]["quat_wxyz"]
        poses = path["poses"]
        self.assertGreaterEqual(len(poses), 2)
        for i, p in enumerate(poses):
            self.assertEqual(len(p), 7, "poses[%d]" % i)
            self.assertAlmostEqual(sum(q * q for q in p[3:]), 1.0, delta=1e-9, msg="poses[%d]" % i)
        for k in range(7):
            self.assertAlmostEqual(poses[0][k], start[k], delta=1e-9, msg="first pose [%d]" % k)
            self.assertAlmostEqual(poses[-1][k], goal[k], delta=1e-9, msg="last pose [%d]" % k)
        # The report on stdout and the file agree.
        self.assertEqual(len(poses), report["poses"])
        self.assertEqual(len(path["raw_poses"]), report["raw_poses"])
        self.assertEqual(path["used_key_poses"], report["used_key_poses"])
        self.assertEqual(path["candidates"], report["candidates"])
        self.assertEqual(path["validity_checks"], report["validity_checks"])
        # Key poses are visited in demonstration order, and the segments chain start ->
        # key poses -> goal.
        used = path["used_key_poses"]
        self.assertEqual(used, sorted(used))
        waypoints = ["start"] + ["key %d" % k for k in used] + ["goal"]
        self.assertEqual([s["from"] for s in path["segments"]], waypoints[:-1])
        self.assertEqual([s["to"] for s in path["segments"]], waypoints[1:])
        self.assertTrue(all(s["solved"] for s in path["segments"]))

    def test_unknown_planner_names_the_known_ones(self):
        r = run("plan", "--scene", L_SCENE, "--planner", "NoSuchPlanner")
        self.assertFailedWith(r, "NoSuchPlanner", "DDRRTConnect", "RRTConnect", "PRM",
                              "DP_ERR_UNKNOWN_NAME")

    def test_missing_scene_file_is_named(self):
        missing = self.tmp_path("no_such_scene.json")
        r = run("plan", "--scene", missing, "--demo", L_DEMO)
        self.assertFailedWith(r, missing, "DP_ERR_IO")

    def test_zero_time_limit_names_the_flag(self):
        out = self.tmp_path("path.json")
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--time-limit", 0, "--out", out)
        self.assertFailedWith(r, "--time-limit", "DP_ERR_OUT_OF_RANGE")
        self.assertNotIn(" time_limit", r.stderr)  # the flag, not dp_plan_def's field
        self.assertFalse(os.path.exists(out))

    def test_negative_repair_radius_names_the_flag(self):
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--repair-radius", -0.001)
        self.assertFailedWith(r, "--repair-radius", "DP_ERR_OUT_OF_RANGE")
        self.assertNotIn("free_pose_radius", r.stderr)

    def test_repair_radius_default_is_the_librarys(self):
        r = run("plan", "--help")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"--repair-radius FLOAT=0\.005\b")

    def test_plan_params_lists_the_tuning_parameters_with_ranges(self):
        r = run("plan-params", "--json")
        self.assertSucceeded(r)
        params = {p["name"]: p for p in json.loads(r.stdout)}
        self.assertEqual((params["budget_growth"]["min"], params["budget_growth"]["max"]), (1, 1000))
        self.assertIsNone(params["split_try_time"]["max"])  # any finite value
        self.assertTrue(params["max_candidates"]["integer"])
        text = run("plan-params")
        self.assertSucceeded(text)
        self.assertRegex(text.stdout, r"budget_growth\s+\[1, 1000\]\s+default 2\b")

    def test_param_sets_a_tuning_parameter_and_refuses_a_bad_one(self):
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--json", "--param", "max_candidates=3")
        self.assertSucceeded(r)
        self.assertEqual(len(json.loads(r.stdout)["candidates"]), 3)
        r = run("plan", "--scene", L_SCENE, "--param", "budget_growth=0.5")
        self.assertFailedWith(r, "0.5 must be in [1, 1000]", "DP_ERR_OUT_OF_RANGE")
        r = run("plan", "--scene", L_SCENE, "--param", "no_such_knob=1")
        self.assertFailedWith(r, "unknown tuning parameter 'no_such_knob'", "DP_ERR_UNKNOWN_NAME")
        r = run("plan", "--scene", L_SCENE, "--param", "budget_growth")
        self.assertFailedWith(r, "NAME=NUMBER", code=2)

    def test_missing_required_option_is_a_usage_error(self):
        r = run("plan", "--demo", L_DEMO)
        self.assertFailedWith(r, "--scene", code=2)


if __name__ == "__main__":
    unittest.main()
