"""`demoplan trajectory`: the Nextage-like robot carries the L along the path that
`demoplan plan` wrote (the settings of `make demo`, scripts/demo). The trajectory must
be timed, inside the joint and velocity limits that `demoplan robot info` reports and
the default acceleration limit, and put the tool where the grasp says at the path's
start and goal (checked with `demoplan robot fk`)."""

import json
import unittest

from _cli import (L_DEMO, L_SCENE, NEXTAGE, NEXTAGE_BASE, NEXTAGE_BASE_POSE, NEXTAGE_GRASP,
                  NEXTAGE_REST, NEXTAGE_TIP, CliTestCase, compose, csv, inverse, pose_distance,
                  read_json, run)

DEFAULT_MAX_ACCELERATION = 1.0  # dp_robot_plan_def.default_max_acceleration (rad/s^2)
LIMIT_SLACK = 1e-6              # relative: sampling must not overshoot a limit
# The object path: budgets in collision checks give the same path on every run and
# machine; post-processed (the default), as in `make demo`.
PATH_SEED = 1
PATH_CHECKS_PER_SECOND = 1e6


class TrajectoryTest(CliTestCase):
    def setUp(self):
        super().setUp()
        self.path = self.tmp_path("path.json")
        self.assertSucceeded(run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--seed", PATH_SEED,
                                 "--checks-per-second", PATH_CHECKS_PER_SECOND,
                                 "--out", self.path))

    def trajectory(self, *extra, tip=NEXTAGE_TIP, out=None):
        return run("trajectory", "--scene", L_SCENE, "--path", self.path, "--robot", NEXTAGE,
                   "--base", NEXTAGE_BASE, "--tip", tip, "--base-pose", csv(NEXTAGE_BASE_POSE),
                   "--grasp", csv(NEXTAGE_GRASP), "--rest-joints", NEXTAGE_REST,
                   "--out", out or self.tmp_path("trajectory.json"), *extra)

    def fk(self, q):
        r = run("robot", "fk", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP,
                "--joints", csv(q), "--json")
        self.assertSucceeded(r)
        return json.loads(r.stdout)["pose"]

    def test_l_insertion_trajectory_is_timed_within_limits_and_follows_the_grasp(self):
        out = self.tmp_path("trajectory.json")
        r = self.trajectory("--json", out=out)
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        self.assertEqual(report["outcome"], "solved", report["message"])
        self.assertEqual(report["out"], out)
        self.assertEqual(report["ik_failures"], 0)
        self.assertGreaterEqual(report["time_scaling"], 1.0)

        traj = read_json(out)
        self.assertEqual(traj["format"], "demoplan.trajectory")
        self.assertEqual(traj["version"], 1)
        info = run("robot", "info", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--json")
        self.assertSucceeded(info)
        info = json.loads(info.stdout)
        self.assertEqual(traj["joint_names"], info["chain"]["joints"])
        joints = {j["name"]: j for j in info["joints"]}
        limits = [joints[n] for n in traj["joint_names"]]
        dof = len(limits)

        points = traj["points"]
        self.assertEqual(len(points), report["points"])
        self.assertGreaterEqual(len(points), 2)
        self.assertEqual(points[0]["time_from_start"], 0.0)
        self.assertAlmostEqual(points[-1]["time_from_start"], report["duration"], delta=1e-9)
        for k, p in enumerate(points):
            for key in ("positions", "velocities", "accelerations"):
                self.assertEqual(len(p[key]), dof, "points[%d].%s" % (k, key))
            if k:
                self.assertGreater(p["time_from_start"], points[k - 1]["time_from_start"],
                                   "points[%d]: time does not increase" % k)
            for i, j in enumerate(limits):
                lo, hi = j["limits"]
                where = "points[%d] %s" % (k, j["name"])
                self.assertGreaterEqual(p["positions"][i], lo - 1e-9, where)
                self.assertLessEqual(p["positions"][i], hi + 1e-9, where)
                self.assertLessEqual(abs(p["velocities"][i]), j["max_velocity"] * (1 + LIMIT_SLACK), where)
                self.assertLessEqual(abs(p["accelerations"][i]),
                                     DEFAULT_MAX_ACCELERATION * (1 + LIMIT_SLACK), where)
        # From rest to rest.
        for v in points[0]["velocities"] + points[-1]["velocities"]:
            self.assertAlmostEqual(v, 0.0, delta=1e-9)
        # Velocities are the derivative of the positions (central differences at 100 Hz).
        for k in range(1, len(points) - 1):
            dt = points[k + 1]["time_from_start"] - points[k - 1]["time_from_start"]
            for i in range(dof):
                fd = (points[k + 1]["positions"][i] - points[k - 1]["positions"][i]) / dt
                self.assertAlmostEqual(fd, points[k]["velocities"][i], delta=0.02,
                                       msg="points[%d] %s" % (k, limits[i]["name"]))
        # The tool is at world_T_object * object_T_tool at the path's start and goal;
        # fk gives base_T_tool.
        path = read_json(self.path)["poses"]
        base_T_world = inverse(NEXTAGE_BASE_POSE)
        for point, pose, name in ((points[0], path[0], "start"), (points[-1], path[-1], "goal")):
            want = compose(base_T_world, compose(pose, NEXTAGE_GRASP))
            dt, dr = pose_distance(self.fk(point["positions"]), want)
            self.assertLess(dt, 1e-4, "tool position at the %s" % name)
            self.assertLess(dr, 1e-3, "tool orientation at the %s" % name)

    def test_unknown_tip_link_is_named(self):
        out = self.tmp_path("trajectory.json")
        r = self.trajectory(tip="NO_SUCH_Link", out=out)
        self.assertFailedWith(r, "NO_SUCH_Link", "RARM_JOINT5_Link", "DP_ERR_UNKNOWN_NAME")
        with self.assertRaises(FileNotFoundError):
            open(out)


if __name__ == "__main__":
    unittest.main()
