"""`demoplan bench recheck` and the re-check of `demoplan bench plan`: paths re-checked with
plain FCL (tools/path_recheck.cpp) at 0.01 mm; a planned L insertion path is clean, a path
whose edge goes straight through the groove block is reported colliding with exit code 3."""

import json
import math
import os
import random
import unittest

from _cli import L_DEMO, L_DIR, L_SCENE, CliTestCase, compose, inverse, read_json, run

# Exit code of a re-checked path that collides (tools/main.cpp).
COLLIDES = 3


class RecheckTest(CliTestCase):
    def plan(self, seed=1):
        out = self.tmp_path("path_%d.json" % seed)
        r = run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--seed", seed, "--out", out)
        self.assertSucceeded(r)
        self.assertEqual(read_json(out)["status"], "solved")
        return out

    def write_path(self, template, poses, name):
        """A path file like `template` (a planned one) with other poses."""
        path = read_json(template)
        path["poses"] = poses
        path["raw_poses"] = poses
        out = self.tmp_path(name)
        with open(out, "w") as f:
            json.dump(path, f)
        return out

    def scene_pose(self, key):
        s = read_json(L_SCENE)[key]
        return s["xyz"] + s["quat_wxyz"]

    def test_planned_l_insertion_path_rechecks_clean(self):
        path = self.plan(seed=1)
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path)
        self.assertSucceeded(r)
        self.assertIn("clean", r.stdout)
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path, "--json")
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        self.assertFalse(report["colliding"])
        self.assertEqual(report["colliding_poses"], 0)
        self.assertIsNone(report["first_colliding_edge"])
        self.assertEqual(report["resolution_m"], 1e-5)
        self.assertLessEqual(report["max_point_step_m"], 1e-5 * (1 + 1e-12))
        self.assertEqual(report["edges"], report["poses"] - 1)
        self.assertGreater(report["checked_poses"], report["poses"])

    def test_path_in_free_space_is_clean(self):
        # Straight up from the start, away from G (whose top is at z = 8.8 mm), with a
        # quarter turn about z: nothing to hit.
        start = self.scene_pose("start")
        up = [start[0], start[1], start[2] + 0.02, 0.7071067811865476, 0.0, 0.0, 0.7071067811865476]
        path = self.write_path(self.plan(), [start, up], "free.json")
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path, "--json")
        self.assertSucceeded(r)
        report = json.loads(r.stdout)
        self.assertFalse(report["colliding"])
        # 20 mm + R * pi/2 at 0.01 mm. R is the part's radius: the top of L's leg, which
        # stands on the heel, at (-50, +-10, 50) mm.
        self.assertAlmostEqual(report["part_radius_m"], (0.05 ** 2 + 0.01 ** 2 + 0.05 ** 2) ** 0.5,
                               delta=1e-6)
        expected = 1 + int((0.02 + report["part_radius_m"] * 3.141592653589793 / 2) / 1e-5) + 1
        self.assertAlmostEqual(report["checked_poses"], expected, delta=1)

    def test_edge_through_the_obstacle_collides_with_exit_code_3(self):
        # Start to goal in one straight edge: L's foot, longer than the opening, goes
        # through G's lip and top.
        path = self.write_path(self.plan(), [self.scene_pose("start"), self.scene_pose("goal")], "bad.json")
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path)
        self.assertEqual(r.returncode, COLLIDES, r.stdout + r.stderr)
        self.assertIn("COLLIDES", r.stdout)
        self.assertIn('obstacle "G"', r.stdout)
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path, "--json")
        self.assertEqual(r.returncode, COLLIDES, r.stdout + r.stderr)
        report = json.loads(r.stdout)
        self.assertTrue(report["colliding"])
        self.assertEqual(report["first_colliding_edge"], 0)
        self.assertGreater(report["first_colliding_t"], 0.0)
        self.assertLess(report["first_colliding_t"], 1.0)
        self.assertEqual(report["first_colliding_obstacle"], "G")
        self.assertGreater(report["colliding_poses"], 100)

    def test_a_colliding_vertex_is_found_at_the_coarsest_resolution(self):
        # The middle pose sits inside G's wall: even a 1 m resolution (one step per
        # edge) checks it.
        start = self.scene_pose("start")
        inside = [0.118, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
        path = self.write_path(self.plan(), [start, inside, start], "vertex.json")
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", path, "--json",
                "--recheck-resolution", 1.0)
        self.assertEqual(r.returncode, COLLIDES, r.stdout + r.stderr)
        report = json.loads(r.stdout)
        self.assertEqual(report["checked_poses"], 3)
        self.assertEqual(report["colliding_poses"], 1)
        self.assertEqual(report["first_colliding_edge"], 0)
        self.assertEqual(report["first_colliding_t"], 1.0)

    def test_bad_resolution_is_a_usage_error(self):
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", self.plan(),
                "--recheck-resolution", 0)
        self.assertFailedWith(r, "--recheck-resolution", code=2)

    def test_missing_path_file_is_named(self):
        missing = self.tmp_path("no_such_path.json")
        r = run("bench", "recheck", "--scene", L_SCENE, "--path", missing)
        self.assertFailedWith(r, missing, "DP_ERR_IO")


def rpy_of(q):
    w, x, y, z = q
    return [math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
            math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x)))),
            math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))]


class RecheckSceneReadingTest(CliTestCase):
    """The checker reads the scene JSON itself: in a scene in millimetres, with a mesh
    scale, an obstacle pose given as a matrix and a rotated, shifted object mesh_pose, its
    verdicts agree pose by pose with its own and the library's (`demoplan scene check`) on
    the same placements in the original scene (metres, identity poses).

    Not compared: the library's verdicts in the transformed scene. Its box-box test places
    a box-made part at world_T_object * mesh_pose * mesh_pose (object_boxes are placed with
    mesh_pose, then moved by mesh_in_world(), which applies it again; collision_world.cpp),
    so with this mesh_pose it reports collisions that are not there."""

    # World change W (90 degrees about z, then (100, 20, 5) mm) and object_T_mesh M.
    W = [0.1, 0.02, 0.005, math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)]
    M = [-0.03, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]  # xyz (-30, 0, 0) mm, yaw 180 degrees

    def write_scene(self):
        orig = read_json(L_SCENE)

        def moved(pose):  # an original object pose, as a pose of the new object frame, in mm
            x = compose(compose(self.W, pose["xyz"] + pose["quat_wxyz"]), inverse(self.M))
            return {"xyz": [1000 * v for v in x[:3]], "quat_wxyz": x[3:]}

        scene = {
            "units": "mm",
            "obstacles": [{"name": "G", "mesh": os.path.join(L_DIR, "G.stl"), "scale": 1000,
                           "pose": {"matrix": [0, -1, 0, 100, 1, 0, 0, 20, 0, 0, 1, 5, 0, 0, 0, 1]}}],
            "object": {"name": "L", "mesh": os.path.join(L_DIR, "L.stl"), "scale": 1000,
                       "mesh_pose": {"xyz": [-30, 0, 0], "rpy_deg": [0, 0, 180]}},
            "start": moved(orig["start"]),
            "goal": moved(orig["goal"]),
            "bounds": {"min": [-100, -100, -100], "max": [300, 300, 300]},
        }
        path = self.tmp_path("scene_mm.json")
        with open(path, "w") as f:
            json.dump(scene, f)
        return path

    def recheck(self, scene, pose, template):
        """The re-check's verdict on the object at `pose` in `scene`."""
        path = self.tmp_path("one_pose.json")
        p = read_json(template)
        p["poses"] = p["raw_poses"] = [pose, pose]
        with open(path, "w") as f:
            json.dump(p, f)
        r = run("bench", "recheck", "--scene", scene, "--path", path, "--json")
        self.assertIn(r.returncode, (0, COLLIDES), r.stderr)
        return json.loads(r.stdout)["colliding"]

    def library(self, scene, pose):
        """dp_scene_check_pose's verdict, through `demoplan scene check`."""
        arg = ",".join(repr(v) for v in pose[:3] + rpy_of(pose[3:]))
        r = run("scene", "check", scene, "--pose", arg, "--json")
        self.assertSucceeded(r)
        return json.loads(r.stdout)["colliding"]

    def test_verdicts_agree_with_the_library_in_a_transformed_mm_scene(self):
        scene = self.write_scene()
        template = self.tmp_path("template.json")
        self.assertSucceeded(run("plan", "--scene", L_SCENE, "--demo", L_DEMO, "--out", template))
        goal = read_json(L_SCENE)["goal"]
        goal = goal["xyz"] + goal["quat_wxyz"]
        rng = random.Random(1)
        seen = set()
        for i in range(8):
            # Near the goal, inside the groove (L's foot has 0.5 mm each side and sits
            # 0.9 mm above the floor): some placements touch G, some do not.
            axis = [rng.uniform(-1, 1) for _ in range(3)]
            n = math.sqrt(sum(a * a for a in axis))
            angle = math.radians(rng.uniform(0, 1))
            dq = [math.cos(angle / 2)] + [math.sin(angle / 2) * a / n for a in axis]
            offset = [rng.uniform(-0.003, 0.003), rng.uniform(-0.0008, 0.0008), rng.uniform(-0.0012, 0.002)]
            original = compose(goal, offset + dq)
            moved = compose(compose(self.W, original), inverse(self.M))
            mine = self.recheck(scene, moved, template)
            mine_orig = self.recheck(L_SCENE, original, template)
            lib_orig = self.library(L_SCENE, original)
            msg = "pose %d: recheck %s (mm scene), %s (original); library %s (original)" % (
                i, mine, mine_orig, lib_orig)
            self.assertEqual(mine_orig, lib_orig, msg)
            self.assertEqual(mine, mine_orig, msg)
            seen.add(mine)
        self.assertEqual(seen, {True, False}, "the poses should both collide and not")


class BenchPlanRecheckTest(CliTestCase):
    def test_every_solved_path_is_rechecked_and_counted(self):
        r = run("bench", "plan", "--scene", L_SCENE, "--demo", L_DEMO, "--runs", 2,
                "--methods", "guided:DDRRTConnect", "--json")
        self.assertSucceeded(r)
        out = json.loads(r.stdout)
        self.assertEqual(out["recheck_resolution_m"], 1e-5)
        m = out["methods"][0]
        self.assertEqual(m["recheck_resolution_m"], 1e-5)
        rechecked = [run_["recheck"] for run_ in m["runs"] if run_["status"] == "solved"]
        self.assertEqual(len(rechecked), m["solved"])
        self.assertTrue(all(x is not None for x in rechecked))
        self.assertEqual(m["recheck_failures"], sum(1 for x in rechecked if x["colliding"]))
        self.assertEqual(out["recheck"]["paths_checked"], m["solved"])
        self.assertEqual(out["recheck"]["failures"], m["recheck_failures"])
        self.assertEqual(out["recheck"]["all_clean"], m["recheck_failures"] == 0)

    def test_table_has_the_recheck_column_and_verdict(self):
        r = run("bench", "plan", "--scene", L_SCENE, "--demo", L_DEMO, "--runs", 1,
                "--methods", "guided:DDRRTConnect")
        self.assertSucceeded(r)
        self.assertIn("recheck failures", r.stdout)
        self.assertRegex(r.stdout, r"recheck: all 1 solved paths clean|RECHECK FAILED: 1 of 1")


if __name__ == "__main__":
    unittest.main()
