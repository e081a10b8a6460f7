"""The whole job: the L insertion planned from its demonstration, then the Nextage-like
robot's trajectory carrying the part (plan_robot), its arrays and files; timing alone."""

import csv
import json
import os
import tempfile
import unittest

import demoplan

from _support import SOURCE_DIR, TestCase

L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")
NEXTAGE = os.path.join(SOURCE_DIR, "examples", "robots", "nextage_like.urdf")
REST = {"LARM_JOINT1": -0.01, "LARM_JOINT2": -1.57}
CELL = dict(world_T_base=[-0.45, 0.2, 0, 1, 0, 0, 0], object_T_tool=[-0.046, 0, 0.15, 1, 0, 0, 0])


class PlanRobotTest(TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scene = demoplan.Scene.load(os.path.join(L_DIR, "scene.json"))
        with demoplan.Demo.load_csv(os.path.join(L_DIR, "demo.csv")) as demo:
            cls.path = demoplan.plan_object(cls.scene, demo, seed=5, checks_per_second=1e5,
                                            rank={"fit": "spline"})
        cls.robot = demoplan.Robot.load(NEXTAGE, "WAIST", "RARM_JOINT5_Link", rest_joints=REST)
        cls.trajectory = demoplan.plan_robot(cls.robot, cls.scene, cls.path, random_seed=1,
                                             velocity_scaling=0.5, **CELL)

    @classmethod
    def tearDownClass(cls):
        for obj in (cls.trajectory, cls.robot, cls.path, cls.scene):
            obj.close()

    def test_solved_and_consistent(self):
        self.assertEqual(self.path.status, "solved", self.path.message)
        t = self.trajectory
        self.assertTrue(t.solved, t.message)
        report = t.report
        self.assertEqual(report["outcome"], "solved")
        self.assertEqual(report["ik_failures"], 0)
        self.assertGreater(report["samples"], len(self.path.poses))
        n = len(t)
        self.assertGreater(n, 10)
        self.assertEqual(t.dof, 7)
        self.assertEqual(t.joint_names, self.robot.chain_joint_names)
        times, q = list(t.times), t.positions
        self.assertEqual(len(times), n)
        self.assertEqual(len(q), n)
        self.assertEqual(times[0], 0.0)
        self.assertAlmostEqual(times[-1], t.duration)
        self.assertTrue(all(b > a for a, b in zip(times, times[1:])))
        for row in (t.velocities[0], t.velocities[-1]):  # rest to rest
            self.assertTrue(all(abs(v) < 1e-9 for v in row), row)
        velocity, _ = self.robot.chain_limits
        for row in t.velocities:  # velocity_scaling reached the library
            for v, limit in zip(row, velocity):
                self.assertLessEqual(abs(v), 0.5 * limit + 1e-9)

    def test_the_tool_follows_the_object_path(self):
        # At the end the tool is at goal * object_T_tool, in the robot's base frame.
        base_T_world = demoplan.inverse(CELL["world_T_base"])
        goal_tool = demoplan.compose(demoplan.compose(base_T_world, self.scene.goal),
                                     CELL["object_T_tool"])
        self.assertPoseClose(self.robot.fk(self.trajectory.positions[-1]), goal_tool, tol=1e-3)
        for q in self.trajectory.positions[::10]:
            self.assertFalse(self.robot.check(q, self.scene, CELL["world_T_base"]).colliding)

    def test_json_and_csv_files(self):
        t = self.trajectory
        with tempfile.TemporaryDirectory() as work:
            t.write_json(os.path.join(work, "t.json"))
            t.write_csv(os.path.join(work, "t.csv"))
            with open(os.path.join(work, "t.json")) as f:
                doc = json.load(f)
            with open(os.path.join(work, "t.csv")) as f:
                rows = list(csv.reader(f))
            self.assertStatus("DP_ERR_IO", t.write_json, os.path.join(work, "no", "t.json"))
        self.assertEqual(doc["joint_names"], t.joint_names)
        self.assertEqual(len(doc["points"]), len(t))
        self.assertEqual(rows[0][:2], ["time_from_start", "position.CHEST_JOINT0"])
        self.assertEqual(len(rows), len(t) + 1)
        self.assertAlmostEqual(float(rows[-1][0]), t.duration, places=6)

    def test_poses_instead_of_a_path_and_bad_options(self):
        poses = self.path.poses[:3]
        t = demoplan.plan_robot(self.robot, self.scene, poses, **CELL)
        self.assertTrue(t.solved, t.message)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.plan_robot, self.robot, self.scene,
                          poses, velocity_scaling=2.0, **CELL)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.plan_robot, self.robot, self.scene,
                          poses, seed=[0.0] * 6, **CELL)
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.plan_robot, self.robot, self.scene,
                          poses, grasp=[0] * 7)
        cancelled = demoplan.plan_robot(self.robot, self.scene, poses, should_stop=lambda: True,
                                        **CELL)
        self.assertEqual(cancelled.outcome, "cancelled")
        self.assertEqual(len(cancelled), 0)


class TimingTest(TestCase):
    def test_time_parameterize_keeps_the_limits(self):
        with demoplan.Robot.load(NEXTAGE, "WAIST", "RARM_JOINT5_Link") as robot:
            e = self.assertStatus("DP_ERR_NULL_POINTER", robot.time_parameterize,
                                  [[0.0] * 7, [0.1, 0.1, 0.1, -0.1, 0.1, 0.1, 0.1]])
            self.assertIn("max_acceleration", e.message)
            waypoints = [[0.0] * 7, [0.2, 0.1, 0.1, -0.3, 0.1, 0.1, 0.1]]
            t = robot.time_parameterize(waypoints, max_velocity=[0.4] * 7,
                                        max_acceleration=[1.0] * 7, rate_hz=50)
            self.assertEqual(t.outcome, "solved")
            times = list(t.times)
            self.assertAlmostEqual(times[1] - times[0], 0.02)
            for a, b in zip(t.positions[0], waypoints[0]):
                self.assertAlmostEqual(a, b)
            for a, b in zip(t.positions[-1], waypoints[1]):
                self.assertAlmostEqual(a, b)
            peak = max(abs(v) for row in t.velocities for v in row)
            self.assertLessEqual(peak, 0.4 + 1e-9)
            self.assertGreater(peak, 0.2)  # a real motion, not a stretched crawl


if __name__ == "__main__":
    unittest.main()
