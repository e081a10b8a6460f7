"""`demoplan run TASK.json --out DIR`: a task file run to the robot's trajectory, the
files it writes, its exit codes (0 solved, 1 bad input or a failed stage, 3 no solution
within the limits) and its --json output; and the shipped recording's task (images in,
trajectory out), as `make demo` runs it."""

import json
import os

from _cli import L_DEMO, L_SCENE, NEXTAGE, SOURCE_DIR, CliTestCase, read_json, run

CSV_TASK = os.path.join(SOURCE_DIR, "examples", "tasks", "l_insertion_csv.json")
RECORDING_TASK = os.path.join(SOURCE_DIR, "examples", "recordings", "l_insertion", "task.json")
FILES = ["demonstration.csv", "ranking.json", "path.json", "trajectory.json", "report.json", "report.html"]


class RunTest(CliTestCase):
    def write_task(self, **fields):
        task = {"format": "demoplan.task", "version": 1, "demonstration": L_DEMO, "scene": L_SCENE}
        task.update(fields)
        path = self.tmp_path("task.json")
        with open(path, "w") as f:
            json.dump(task, f)
        return path

    def check_outputs(self, out, demo_poses):
        for name in FILES:
            self.assertTrue(os.path.isfile(os.path.join(out, name)), name)
        with open(os.path.join(out, "demonstration.csv")) as f:
            rows = f.read().splitlines()
        self.assertEqual(rows[0], "t,x,y,z,qw,qx,qy,qz")
        self.assertEqual(len(rows) - 1, demo_poses)
        ranking = read_json(os.path.join(out, "ranking.json"))
        self.assertEqual(len(ranking["keyposes"]), demo_poses)
        self.assertEqual([k["rank"] for k in ranking["keyposes"][:3]], [1, 2, 3])
        d = [abs(k["derivative"]) for k in ranking["keyposes"]]
        self.assertEqual(d, sorted(d, reverse=True))  # best first
        path = read_json(os.path.join(out, "path.json"))
        self.assertEqual(path["status"], "solved")
        traj = read_json(os.path.join(out, "trajectory.json"))
        self.assertEqual(len(traj["joint_names"]), 7)
        self.assertGreater(len(traj["points"]), 10)
        self.assertEqual(traj["points"][0]["time_from_start"]["sec"], 0)
        report = read_json(os.path.join(out, "report.json"))
        self.assertEqual(report["format"], "demoplan.report")
        self.assertIs(report["ok"], True)
        self.assertIsNone(report["failed_stage"])
        self.assertTrue(all(s["state"] == "done" for s in report["stages"]))
        stages = {s["name"]: s for s in report["stages"]}
        self.assertEqual(stages["trajectory"]["counters"]["points"], len(traj["points"]))
        self.assertEqual(stages["plan"]["counters"]["poses"], len(path["poses"]))
        return report

    def test_pose_csv_task_exits_0_and_writes_every_file(self):
        out = self.tmp_path("out")
        r = run("run", CSV_TASK, "--out", out)
        self.assertSucceeded(r)
        self.assertIn("trajectory: " + os.path.join(out, "trajectory.json"), r.stdout)
        report = self.check_outputs(out, 262)
        self.assertEqual([s["name"] for s in report["stages"]],
                         ["scene", "robot", "demonstration", "ranking", "plan", "trajectory"])

    def test_json_output_and_seed(self):
        out = self.tmp_path("out")
        r = run("run", CSV_TASK, "--out", out, "--seed", "5", "--json")
        self.assertSucceeded(r)
        j = json.loads(r.stdout)
        self.assertIs(j["ok"], True)
        self.assertEqual(j["exit_code"], 0)
        self.assertEqual(sorted(os.path.basename(f) for f in j["files"].values()), sorted(FILES))
        self.assertEqual(read_json(os.path.join(out, "path.json"))["seed"], 5)
        self.assertEqual(j["report"]["stages"][-1]["outcome"], "solved")

    def test_task_without_robot_stops_at_the_path(self):
        out = self.tmp_path("out")
        self.assertSucceeded(run("run", self.write_task(), "--out", out))
        self.assertTrue(os.path.isfile(os.path.join(out, "path.json")))
        self.assertFalse(os.path.exists(os.path.join(out, "trajectory.json")))
        self.assertEqual(read_json(os.path.join(out, "report.json"))["stages"][-1]["name"], "plan")

    def json_error(self, r, code):
        self.assertEqual(r.returncode, code, r.stderr)
        j = json.loads(r.stdout)
        self.assertIs(j["ok"], False)
        self.assertEqual(j["exit_code"], code)
        return j["error"]

    def test_bad_task_exits_1_with_a_json_error_naming_file_and_key(self):
        task = self.write_task(planning={"segmnt_time": 1})
        err = self.json_error(run("run", task, "--out", self.tmp_path("out"), "--json"), 1)
        self.assertEqual(err["status"], "DP_ERR_PARSE")
        self.assertIn(task, err["message"])
        self.assertIn("planning.segmnt_time: unknown key", err["message"])
        task = self.write_task(robot={"urdf": NEXTAGE, "tip_link": "NO_SUCH_LINK"})
        out = self.tmp_path("out2")
        err = self.json_error(run("run", task, "--out", out, "--json"), 1)
        self.assertEqual(err["status"], "DP_ERR_UNKNOWN_NAME")
        self.assertIn("robot: error", err["message"])
        self.assertIn("NO_SUCH_LINK", err["message"])
        # The stage report is written all the same, naming the failed stage.
        report = read_json(os.path.join(out, "report.json"))
        self.assertEqual(report["failed_stage"], "robot")
        self.assertEqual(report["stages"][1]["state"], "failed")
        self.assertEqual(report["stages"][2]["state"], "not_run")

    def test_no_time_left_exits_3_and_reports_the_stage(self):
        out = self.tmp_path("out")
        r = run("run", CSV_TASK, "--out", out, "--time-limit", "1e-9", "--json")
        self.assertEqual(r.returncode, 3, r.stderr)
        j = json.loads(r.stdout)
        self.assertIs(j["ok"], False)
        self.assertEqual(j["exit_code"], 3)
        self.assertEqual(j["report"]["status"], "DP_ERR_TIMEOUT")
        self.assertEqual(j["report"]["failed_stage"], "scene")
        self.assertEqual(read_json(os.path.join(out, "report.json"))["stages"][0]["outcome"], "timeout")
        r = run("run", CSV_TASK, "--out", out, "--time-limit", "1e-9")
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("not solved: dp_task_run: scene: timeout", r.stdout)

    def test_shipped_recording_runs_from_images_to_a_trajectory(self):
        out = self.tmp_path("out")
        self.assertSucceeded(run("run", RECORDING_TASK, "--out", out))
        truth = os.path.join(os.path.dirname(RECORDING_TASK), "truth.csv")
        with open(truth) as f:
            frames = sum(1 for line in f if line[:1].isdigit())
        report = self.check_outputs(out, frames)  # every frame captured
        capture = report["stages"][2]
        self.assertEqual(capture["name"], "capture")
        self.assertEqual(capture["counters"]["frames"], frames)
        self.assertEqual(capture["counters"]["cameras"], 2)
        self.assertEqual(capture["counters"]["frames_missing"], 0)
