"""Task files through the binding: run_task() to a trajectory, the result's objects
(borrowed from the result, usable while it lives), the stage report, a run that stops
early, and a bad task file raising DemoplanError naming the key."""

import gc
import json
import os
import tempfile

import demoplan

from _support import SOURCE_DIR, TestCase

CSV_TASK = os.path.join(SOURCE_DIR, "examples", "tasks", "l_insertion_csv.json")
L_DIR = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")


class TaskTest(TestCase):
    def test_run_task_to_a_trajectory(self):
        started = []
        result = demoplan.run_task(CSV_TASK, progress=lambda stage, done, total, t:
                                   started.append(stage) if done == 0 and total == -1 else None)
        self.assertTrue(result.ok, result.message)
        self.assertEqual(result.status, 0)
        self.assertIsNone(result.failed_stage)
        names = ["scene", "robot", "demonstration", "ranking", "plan", "trajectory"]
        self.assertEqual(started, names)
        self.assertEqual([s["name"] for s in result.stages], names)
        self.assertEqual(len(result.demo), 262)
        self.assertEqual(len(result.ranking), 262)
        self.assertTrue(result.path.solved)
        traj = result.trajectory
        self.assertTrue(traj.solved)
        self.assertEqual(traj.dof, 7)
        stages = {s["name"]: s for s in result.stages}
        self.assertEqual(stages["trajectory"]["counters"]["points"], len(traj))
        self.assertEqual(result.report["stages"][-1]["counters"]["points"], len(traj))
        with tempfile.TemporaryDirectory() as tmp:
            page = os.path.join(tmp, "report.html")
            result.write_report(page)
            with open(page, encoding="utf-8") as f:
                html = f.read()
            self.assertTrue(html.startswith("<!DOCTYPE html>"))
            self.assertIn('id="joints"', html)
        with self.assertRaises(demoplan.DemoplanError) as e:
            result.write_report(os.path.join(os.sep, "nonexistent_dir", "report.html"))
        self.assertIn("nonexistent_dir", str(e.exception))
        # A borrowed object keeps the result alive; closing it does not free the result's.
        del result
        gc.collect()
        self.assertEqual(traj.dof, 7)
        traj.close()

    def test_seed_and_a_cancelled_run(self):
        with demoplan.Task.load(CSV_TASK) as task:
            self.assertEqual(task.file, CSV_TASK)
            self.assertEqual(task.run(seed=9).path.seed, 9)
            seen = []
            r = task.run(progress=lambda stage, done, total, t: seen.append(stage),
                         should_stop=lambda: "ranking" in seen)
            self.assertFalse(r.ok)
            self.assertEqual(r.status, demoplan.Status.ERR_CANCELLED)
            self.assertEqual(r.failed_stage, "ranking")
            self.assertIn("ranking: cancelled", r.message)
            self.assertEqual(len(r.demo), 262)
            self.assertIsNone(r.path)

    def test_bad_task_file_raises_naming_the_key(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "task.json")
            with open(path, "w") as f:
                json.dump({"scene": os.path.join(L_DIR, "scene.json"),
                           "demonstration": os.path.join(L_DIR, "demo.csv"),
                           "planing": {}}, f)
            with self.assertRaises(demoplan.DemoplanError) as e:
                demoplan.run_task(path)
            self.assertEqual(e.exception.name, "DP_ERR_PARSE")
            self.assertIn("planing: unknown key", e.exception.message)
            self.assertIn(path, e.exception.message)
        with self.assertRaises(demoplan.DemoplanError) as e:
            demoplan.run_task(CSV_TASK, time_limit_s=-1)
        self.assertEqual(e.exception.name, "DP_ERR_OUT_OF_RANGE")

    def test_task_built_from_pose_arrays(self):
        """The whole job from Python objects: poses as arrays, the scene and robot loaded
        here, options as keywords (dp_task_create and the setters)."""
        poses = demoplan.Demo.load_csv(os.path.join(L_DIR, "demo.csv"))
        robot = demoplan.Robot.load(os.path.join(SOURCE_DIR, "examples", "robots", "nextage_like.urdf"),
                                    "WAIST", "RARM_JOINT5_Link",
                                    rest_joints={"LARM_JOINT1": -0.01, "LARM_JOINT2": -1.57})
        task = demoplan.Task.create()
        with self.assertRaises(demoplan.DemoplanError) as e:
            task.run()
        self.assertEqual(e.exception.name, "DP_ERR_INVALID_STATE")
        self.assertIn("no scene", e.exception.message)
        task.set_scene(demoplan.Scene.load(os.path.join(L_DIR, "scene.json")))
        task.set_demo(poses.poses, poses.times)
        task.set_robot(robot, world_T_base=[-0.45, 0.2, 0, 1, 0, 0, 0],
                       object_T_tool=[-0.046, 0, 0.15, 1, 0, 0, 0], velocity_scaling=0.5)
        task.set_rank(coordinate="auto", fit="spline")
        task.set_plan(seed=4)
        result = task.run()
        self.assertTrue(result.ok, result.message)
        self.assertEqual([s["name"] for s in result.stages],
                         ["scene", "robot", "demonstration", "ranking", "plan", "trajectory"])
        self.assertIn("given by the caller", result.stages[2]["message"])
        self.assertEqual(len(result.demo), 262)
        self.assertEqual(result.path.seed, 4)
        self.assertTrue(result.trajectory.solved)
        self.assertEqual(result.stages[5]["counters"]["velocity_scaling"], 0.5)
        # The scene was only borrowed: the result keeps it alive after the task is gone.
        del task
        gc.collect()
        self.assertEqual(result.scene.obstacle_count, 1)
        with self.assertRaises(demoplan.DemoplanError) as e:
            demoplan.Task.create().set_plan(no_such_option=1)
        self.assertIn("no_such_option", e.exception.message)
        with self.assertRaises(demoplan.DemoplanError):
            demoplan.Task.create().set_scene("scene.json")
