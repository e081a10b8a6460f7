"""Scripts can rely on the CLI: every command's exit code (0 done, 1 bad input or a
failed library call, 2 bad command line, 3 no solution within the limits) and, with
--json, its error as JSON on stdout; --version, --help's exit-code table, progress lines
on stderr only when asked for (stderr is a pipe here), the library's warnings always."""

import json
import os
import unittest

from _cli import (L_DEMO, L_SCENE, NEXTAGE, NEXTAGE_BASE, NEXTAGE_BASE_POSE, NEXTAGE_GRASP,
                  NEXTAGE_REST, NEXTAGE_TIP, SOURCE_DIR, CliTestCase, csv, read_json, run)

MISSING = "/nonexistent/demoplan_input"


class ExitCodeTest(CliTestCase):
    def assertJsonError(self, r, code, status=None, *words):
        """Exit `code`, stdout one JSON error object naming status and every word."""
        self.assertEqual(r.returncode, code, "expected exit %d, got %d\nstdout:\n%s\nstderr:\n%s"
                         % (code, r.returncode, r.stdout, r.stderr))
        try:
            j = json.loads(r.stdout)
        except ValueError as e:
            self.fail("stdout is not JSON (%s):\n%s" % (e, r.stdout))
        self.assertIs(j["ok"], False)
        self.assertEqual(j["exit_code"], code)
        err = j["error"]
        self.assertEqual(set(err), {"kind", "status", "code", "message"})
        self.assertIsInstance(err["code"], int)
        self.assertLess(err["code"], 0)
        self.assertTrue(err["status"].startswith("DP_ERR_"), err["status"])
        if status:
            self.assertEqual(err["status"], status, err["message"])
        for w in words:
            self.assertIn(w, err["message"])
        self.assertTrue(r.stderr.strip(), "the error goes to stderr too")
        return err

    # --- 1: bad input, per command ----------------------------------------------------

    def test_missing_input_files_exit_1_with_a_json_error_naming_the_file(self):
        cases = [
            ("rank", "--demo", MISSING),
            ("plan", "--scene", MISSING),
            ("scene", "info", MISSING),
            ("scene", "check", MISSING, "--pose", "0,0,0,0,0,0"),
            ("robot", "info", MISSING),
            ("robot", "fk", MISSING, "--base", "a", "--tip", "b", "--joints", "0"),
            ("robot", "ik", MISSING, "--base", "a", "--tip", "b", "--pose", "0,0,0,1,0,0,0"),
            ("trajectory", "--scene", MISSING, "--path", MISSING, "--robot", MISSING, "--base", "a",
             "--tip", "b", "--grasp", "0,0,0,1,0,0,0", "--out", self.tmp_path("t.json")),
            ("markers", "detect", MISSING + ".png"),
            ("capture", "--rig", MISSING, "--objects", MISSING, "--moving", "L", "--fixed", "G",
             "--out", self.tmp_path("d.csv")),
            ("calibrate", "--images", MISSING),
            ("bench", "plan", "--scene", MISSING, "--demo", MISSING, "--runs", "1"),
            ("bench", "recheck", "--scene", MISSING, "--path", MISSING),
            ("run", MISSING, "--out", self.tmp_path("run")),
        ]
        for args in cases:
            with self.subTest(command=" ".join(args[:2])):
                r = run(*args, "--json")
                err = self.assertJsonError(r, 1)
                self.assertIn(MISSING, err["message"])
                self.assertEqual(err["kind"], "library")
                # Without --json: the same exit code, nothing on stdout.
                r = run(*args)
                self.assertEqual(r.returncode, 1, r.stderr)
                self.assertEqual(r.stdout, "")
                self.assertIn(MISSING, r.stderr)

    def test_unknown_names_are_named(self):
        r = run("robot", "fk", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", "NO_SUCH_Link",
                "--joints", "0", "--json")
        self.assertJsonError(r, 1, "DP_ERR_UNKNOWN_NAME", "NO_SUCH_Link")
        r = run("rank", "--demo", L_DEMO, "--coordinate", "nonsense", "--json")
        self.assertIn(r.returncode, (1, 2))
        self.assertJsonError(r, r.returncode, None, "nonsense")

    def test_messages_name_the_flags_not_the_def_fields(self):
        r = run("plan", "--scene", L_SCENE, "--te", "-1", "--json")
        err = self.assertJsonError(r, 1, "DP_ERR_OUT_OF_RANGE", "--te")
        self.assertNotIn("segment_time", err["message"])
        r = run("rank", "--demo", L_DEMO, "--fit", "poly:-3", "--json")
        err = self.assertJsonError(r, 1, "DP_ERR_OUT_OF_RANGE", "--fit poly:N")
        self.assertNotIn("def->", err["message"])

    # --- 2: bad command line ----------------------------------------------------------

    def test_bad_command_lines_exit_2_with_a_json_usage_error(self):
        cases = [
            ("version", "--bogus"),
            ("planners", "--bogus"),
            ("rank",),                                    # --demo missing
            ("plan", "--scene", L_SCENE, "--seed", "x"),  # not a number
            ("scene", "check", L_SCENE, "--pose", "1,2"),
            ("robot", "fk", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--joints", "a,b"),
            ("trajectory", "--scene", L_SCENE),
            ("run", MISSING),                             # --out missing
            ("run", MISSING, "--out", MISSING, "--time-limit", "-1"),
            ("markers",),
            ("bench",),
            ("nonsense-command",),
        ]
        for args in cases:
            with self.subTest(args=args):
                err = self.assertJsonError(run(*args, "--json"), 2)
                self.assertEqual(err["kind"], "usage")
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(r.stdout, "")

    # --- 3: no solution within the limits ---------------------------------------------

    def test_plan_without_a_path_exits_3(self):
        out = self.tmp_path("path.json")
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--max-checks", 1, "--out", out, "--json")
        self.assertEqual(r.returncode, 3, r.stderr)
        report = json.loads(r.stdout)
        self.assertNotEqual(report["status"], "solved")
        self.assertEqual(report["poses"], 0)
        # trajectory then says what is wrong with that file, in the user's terms.
        r = run("trajectory", "--scene", L_SCENE, "--path", out, "--robot", NEXTAGE,
                "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--grasp", csv(NEXTAGE_GRASP),
                "--out", self.tmp_path("t.json"), "--json")
        err = self.assertJsonError(r, 1, "DP_ERR_TOO_FEW_POSES", out, "\"poses\" is empty",
                                   "status \"%s\"" % report["status"], "demoplan plan")
        self.assertNotIn("object_poses7", err["message"])
        self.assertFalse(os.path.exists(self.tmp_path("t.json")))

    def test_trajectory_out_of_reach_exits_3_and_writes_nothing(self):
        # A path file of the documented format (docs/file-formats.md) made by hand: its
        # required keys only.
        pose = [0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0]
        path = self.tmp_path("path.json")
        with open(path, "w") as f:
            json.dump({"format": "demoplan.path", "version": 1, "status": "solved",
                       "message": "", "planner": "by hand", "seed": 0, "poses": [pose, pose],
                       "raw_poses": [pose, pose], "used_key_poses": [], "candidates": [],
                       "segments": [], "replaced": [], "validity_checks": 0,
                       "total_time_s": 0.0}, f)
        out = self.tmp_path("t.json")
        far = list(NEXTAGE_BASE_POSE)
        far[0] = -3.0
        r = run("trajectory", "--scene", L_SCENE, "--path", path, "--robot", NEXTAGE,
                "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--base-pose", csv(far),
                "--grasp", csv(NEXTAGE_GRASP), "--rest-joints", NEXTAGE_REST, "--out", out, "--json")
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        report = json.loads(r.stdout)
        self.assertEqual(report["outcome"], "no_ik")
        self.assertIsNone(report["out"])
        self.assertFalse(os.path.exists(out))

    def test_trajectory_of_a_file_that_is_not_a_path_file_is_a_parse_error(self):
        path = self.tmp_path("poses.json")
        with open(path, "w") as f:
            json.dump({"poses": [[0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0]]}, f)
        r = run("trajectory", "--scene", L_SCENE, "--path", path, "--robot", NEXTAGE,
                "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--grasp", csv(NEXTAGE_GRASP),
                "--out", self.tmp_path("t.json"), "--json")
        self.assertJsonError(r, 1, "DP_ERR_PARSE", path, "format")
        self.assertFalse(os.path.exists(self.tmp_path("t.json")))

    def test_ik_without_a_solution_exits_3(self):
        r = run("robot", "ik", NEXTAGE, "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP,
                "--pose", "5,5,5,1,0,0,0", "--attempts", 3, "--json")
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertFalse(json.loads(r.stdout)["solved"])

    # --- 0, --version, --help, progress -------------------------------------------------

    def test_version_flag_and_help(self):
        r = run("--version")
        self.assertSucceeded(r)
        v = run("version", "--json")
        self.assertSucceeded(v)
        self.assertEqual(r.stdout.strip(), "demoplan " + json.loads(v.stdout)["version"])
        h = run("--help")
        self.assertSucceeded(h)
        for words in ("Exit codes", "0  success", "1  bad input", "2  bad command line",
                      "3  no solution within the limits", "--progress", "--version"):
            self.assertIn(words, h.stdout)

    def test_progress_lines_only_when_asked_for(self):
        out = self.tmp_path("path.json")
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--seed", 1,
                "--checks-per-second", 1e6, "--out", out)
        self.assertSucceeded(r)
        self.assertEqual(r.stderr, "", "stderr is not a terminal: no progress")
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--seed", 1,
                "--checks-per-second", 1e6, "--out", out, "--progress")
        self.assertSucceeded(r)
        self.assertIn("demoplan plan: reading the scene", r.stderr)
        self.assertIn("demoplan plan: planning", r.stderr)
        self.assertIn("demoplan plan: solved", r.stderr)
        self.assertNotIn("demoplan plan", r.stdout)
        t = run("trajectory", "--scene", L_SCENE, "--path", out, "--robot", NEXTAGE,
                "--base", NEXTAGE_BASE, "--tip", NEXTAGE_TIP, "--base-pose", csv(NEXTAGE_BASE_POSE),
                "--grasp", csv(NEXTAGE_GRASP), "--rest-joints", NEXTAGE_REST,
                "--out", self.tmp_path("t.json"), "--json", "--progress")
        self.assertSucceeded(t)
        self.assertIn("demoplan trajectory: loading the robot", t.stderr)
        self.assertIn("demoplan trajectory: solved", t.stderr)
        self.assertEqual(json.loads(t.stdout)["outcome"], "solved")  # stdout stays JSON

    def test_library_warnings_reach_stderr_without_progress(self):
        # A demonstration that never moves (a frozen tracker) still ranks, exit 0, but the
        # warning that its key poses are noise reaches a scripted caller's stderr, and
        # --json's stdout stays JSON.
        still = self.tmp_path("still.csv")
        with open(still, "w") as f:
            f.write("t,x,y,z,qw,qx,qy,qz\n")
            for i in range(20):
                f.write("%.1f,0.044,0,0.04,1,0,0,0\n" % (0.1 * i))
        for extra in ((), ("--json",)):
            r = run("rank", "--demo", still, "--top", 1, *extra)
            self.assertSucceeded(r)
            self.assertIn("demoplan: warning: ranking: no coordinate of the demonstration spans",
                          r.stderr)
            self.assertNotIn("warning", r.stdout)
        json.loads(r.stdout)


if __name__ == "__main__":
    unittest.main()
