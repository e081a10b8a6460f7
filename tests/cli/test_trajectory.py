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
        self.assertEqual(traj["version"], 2)
        # What made it: robot, chain, placement, grasp, limits, scaling.
        self.assertEqual(traj["robot"], "nextage_like")
        self.assertEqual(traj["chain"]["base_link"], NEXTAGE_BASE)
        self.assertEqual(traj["chain"]["tip_link"], NEXTAGE_TIP)
        self.assertEqual(traj["world_T_base"], NEXTAGE_BASE_POSE)
        self.assertEqual(traj["grasp"]["object_T_tool"], NEXTAGE_GRASP)
        self.assertEqual(traj["scaling"], {"velocity": 1.0, "acceleration": 1.0})
        self.assertEqual(traj["header"]["frame_id"], NEXTAGE_BASE)
        info = run("robot", "info", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--json")
        self.assertSucceeded(info)
        info = json.loads(info.stdout)
        self.assertEqual(traj["joint_names"], info["chain"]["joints"])
        joints = {j["name"]: j for j in info["joints"]}
        limits = [joints[n] for n in traj["joint_names"]]
        dof = len(limits)

        self.assertEqual([l["joint"] for l in traj["limits"]], traj["joint_names"])
        for l, j in zip(traj["limits"], limits):
            self.assertEqual(l["max_velocity"], j["max_velocity"])
            self.assertEqual(l["velocity_from"], "urdf")
            self.assertEqual(l["max_acceleration"], DEFAULT_MAX_ACCELERATION)
            self.assertEqual(l["acceleration_from"], "default")

        points = traj["points"]
        self.assertEqual(len(points), report["points"])
        self.assertGreaterEqual(len(points), 2)
        self.assertEqual(points[0]["seconds"], 0.0)
        self.assertEqual(points[0]["time_from_start"], {"sec": 0, "nanosec": 0})
        self.assertAlmostEqual(points[-1]["seconds"], report["duration"], delta=1e-9)
        for k, p in enumerate(points):
            for key in ("positions", "velocities", "accelerations"):
                self.assertEqual(len(p[key]), dof, "points[%d].%s" % (k, key))
            self.assertEqual(p["effort"], [])
            d = p["time_from_start"]
            self.assertTrue(0 <= d["nanosec"] < 10 ** 9)
            self.assertAlmostEqual(d["sec"] + 1e-9 * d["nanosec"], p["seconds"], delta=1e-9)
            if k:
                self.assertGreater(p["seconds"], points[k - 1]["seconds"],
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
            dt = points[k + 1]["seconds"] - points[k - 1]["seconds"]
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

    def test_scaling_joint_limits_and_csv(self):
        """--joint-limits gives two joints acceleration limits (one also a velocity limit);
        --velocity-scaling halves every velocity limit; --csv writes the same points."""
        names = run("robot", "info", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--json")
        self.assertSucceeded(names)
        info = json.loads(names.stdout)
        chain = info["chain"]["joints"]
        urdf_velocity = {j["name"]: j["max_velocity"] for j in info["joints"]}
        limits_file = self.tmp_path("joint_limits.yaml")
        with open(limits_file, "w") as f:
            f.write("# MoveIt style\njoint_limits:\n"
                    "  %s:\n    has_velocity_limits: true\n    max_velocity: 0.8\n"
                    "    has_acceleration_limits: true\n    max_acceleration: 0.5\n"
                    "  %s:\n    has_acceleration_limits: true\n    max_acceleration: 2\n"
                    % (chain[1], chain[2]))
        out, out_csv = self.tmp_path("t.json"), self.tmp_path("t.csv")
        r = self.trajectory("--joint-limits", limits_file, "--velocity-scaling", 0.5,
                            "--csv", out_csv, "--json", out=out)
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        self.assertEqual((report["velocity_scaling"], report["acceleration_scaling"]), (0.5, 1.0))
        self.assertEqual(report["csv"], out_csv)
        traj = read_json(out)
        self.assertEqual(traj["scaling"], {"velocity": 0.5, "acceleration": 1.0})
        lim = {l["joint"]: l for l in traj["limits"]}
        self.assertEqual((lim[chain[1]]["max_velocity"], lim[chain[1]]["velocity_from"]), (0.8, "joint_limits"))
        self.assertEqual((lim[chain[1]]["max_acceleration"], lim[chain[1]]["acceleration_from"]),
                         (0.5, "joint_limits"))
        self.assertEqual((lim[chain[2]]["max_acceleration"], lim[chain[2]]["acceleration_from"]),
                         (2.0, "joint_limits"))
        self.assertEqual(lim[chain[2]]["max_velocity"], urdf_velocity[chain[2]])
        self.assertEqual(lim[chain[0]]["acceleration_from"], "default")
        for k, p in enumerate(traj["points"]):
            for i, name in enumerate(traj["joint_names"]):
                where = "points[%d] %s" % (k, name)
                self.assertLessEqual(abs(p["velocities"][i]),
                                     0.5 * lim[name]["max_velocity"] * (1 + LIMIT_SLACK), where)
                self.assertLessEqual(abs(p["accelerations"][i]),
                                     lim[name]["max_acceleration"] * (1 + LIMIT_SLACK), where)
        # The CSV: the same points, positions, velocities, accelerations per joint.
        with open(out_csv) as f:
            rows = [line.rstrip("\n").split(",") for line in f]
        header = rows[0]
        self.assertEqual(header[0], "time_from_start")
        self.assertEqual(header[1:], ["%s.%s" % (g, n) for g in ("position", "velocity", "acceleration")
                                      for n in traj["joint_names"]])
        self.assertEqual(len(rows) - 1, len(traj["points"]))
        dof = len(traj["joint_names"])
        for row, p in zip(rows[1:], traj["points"]):
            values = [float(x) for x in row]
            self.assertEqual(values[0], p["seconds"])
            self.assertEqual(values[1:1 + dof], p["positions"])
            self.assertEqual(values[1 + 2 * dof:], p["accelerations"])

    def test_bad_scaling_and_joint_limits_name_the_flag_file_and_line(self):
        r = self.trajectory("--velocity-scaling", 1.5)
        self.assertFailedWith(r, "--velocity-scaling", "(0, 1]", code=2)
        r = self.trajectory("--acceleration-scaling", 0)
        self.assertFailedWith(r, "--acceleration-scaling", code=2)
        bad = self.tmp_path("joint_limits.yaml")
        with open(bad, "w") as f:
            f.write("joint_limits:\n  RARM_JOINT0:\n    max_acceleraton: 2\n")
        r = self.trajectory("--joint-limits", bad)
        self.assertFailedWith(r, bad + ":3", "max_acceleraton", "DP_ERR_PARSE")
        with open(bad, "w") as f:
            f.write("joint_limits:\n  NO_SUCH_JOINT:\n    has_acceleration_limits: true\n"
                    "    max_acceleration: 2\n")
        r = self.trajectory("--joint-limits", bad)
        self.assertFailedWith(r, bad + ":2", "NO_SUCH_JOINT", "DP_ERR_UNKNOWN_NAME")
        r = self.trajectory("--max-velocity", "0")
        self.assertFailedWith(r, "--max-velocity", code=2)
        r = self.trajectory("--seed-joints", "9,9,9,9,9,9,9")
        self.assertFailedWith(r, "--seed-joints", "DP_ERR_OUT_OF_RANGE")
        self.assertNotIn("def->", r.stderr)

    def test_unknown_tip_link_is_named(self):
        out = self.tmp_path("trajectory.json")
        r = self.trajectory(tip="NO_SUCH_Link", out=out)
        self.assertFailedWith(r, "NO_SUCH_Link", "RARM_JOINT5_Link", "DP_ERR_UNKNOWN_NAME")
        with self.assertRaises(FileNotFoundError):
            open(out)


if __name__ == "__main__":
    unittest.main()
