"""Meshes and scenes: a cube from arrays, a hand-built scene, collision and distance."""

import json
import math
import os
import tempfile
import unittest

import demoplan

from _support import MESH_SYMBOLS, SCENE_SYMBOLS, SOURCE_DIR, TestCase, requires_symbols

CUBE_VERTICES = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
CUBE_TRIANGLES = [  # vertex i has x = bit 2, y = bit 1, z = bit 0
    [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5],  # x = -1, x = +1
    [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],  # y = -1, y = +1
    [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],  # z = -1, z = +1
]


def cube(half):
    """A cube of half side `half` (m) centred at its origin."""
    return demoplan.Mesh.from_arrays([[half * c for c in v] for v in CUBE_VERTICES],
                                     CUBE_TRIANGLES)


def at(x, y, z, yaw=0.0):
    return [x, y, z, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def cube_obj_text(half, extra=""):
    lines = ["v %r %r %r" % tuple(half * c for c in v) for v in CUBE_VERTICES]
    lines += ["f %d %d %d" % tuple(i + 1 for i in t) for t in CUBE_TRIANGLES]
    return "\n".join(lines) + "\n" + extra


@requires_symbols(*MESH_SYMBOLS)
class MeshTest(TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_cube_from_lists(self):
        with cube(0.05) as mesh:
            self.assertEqual(mesh.triangle_count, 12)
            self.assertEqual(mesh.vertex_count, 8)
            self.assertEqual(mesh.dropped_primitives, 0)
            lo, hi = mesh.bounds
            for a, b in zip(lo, [-0.05] * 3):
                self.assertAlmostEqual(a, b)
            for a, b in zip(hi, [0.05] * 3):
                self.assertAlmostEqual(a, b)

    def test_vertices_and_triangles_read_back(self):
        mesh = cube(0.05)
        self.assertEqual([list(v) for v in mesh.vertices],
                         [[0.05 * c for c in v] for v in CUBE_VERTICES])
        self.assertEqual([[int(i) for i in t] for t in mesh.triangles], CUBE_TRIANGLES)

    def test_cube_from_numpy(self):
        from _support import np
        if np is None:
            self.skipTest("numpy is not importable")
        vertices = 0.1 * np.array(CUBE_VERTICES, dtype=float)
        mesh = demoplan.Mesh.from_arrays(vertices, np.array(CUBE_TRIANGLES, dtype=np.int64))
        self.assertEqual(mesh.triangle_count, 12)
        lo, hi = mesh.bounds
        np.testing.assert_allclose(hi - lo, [0.2, 0.2, 0.2])
        self.assertEqual(mesh.vertices.shape, (8, 3))
        np.testing.assert_array_equal(mesh.vertices, vertices)
        self.assertEqual(mesh.triangles.dtype, np.uint32)
        np.testing.assert_array_equal(mesh.triangles, CUBE_TRIANGLES)

    def test_load_obj_with_scale_and_a_dropped_line(self):
        messages = []
        demoplan.set_log_callback(lambda level, text: messages.append((level, text)),
                                  demoplan.LOG_WARNING)
        try:
            path = self.write("cube.obj", cube_obj_text(50.0, "l 1 2\n"))
            mesh = demoplan.Mesh.load(path, scale=0.001)
        finally:
            demoplan.set_log_callback(None)
        self.assertEqual(mesh.triangle_count, 12)
        self.assertEqual(mesh.dropped_primitives, 1)
        corners = sorted(tuple(round(c, 9) for c in v) for v in mesh.vertices)
        self.assertEqual(corners, sorted(tuple(0.05 * c for c in v) for v in CUBE_VERTICES))
        lo, hi = mesh.bounds
        self.assertAlmostEqual(lo[0], -0.05)
        self.assertAlmostEqual(hi[2], 0.05)
        self.assertTrue(any(level == demoplan.LOG_WARNING and "dropped" in text
                            for level, text in messages), messages)

    def test_load_errors(self):
        self.assertStatus("DP_ERR_IO", demoplan.Mesh.load, os.path.join(self.dir.name, "no.stl"))
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Mesh.load, None)
        self.assertStatus("DP_ERR_UNSUPPORTED", demoplan.Mesh.load, self.write("a.foo", "x\n"))
        self.assertStatus("DP_ERR_PARSE", demoplan.Mesh.load, self.write("bad.stl", "garbage\n"))
        path = self.write("ok.obj", cube_obj_text(1.0))
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.Mesh.load, path, scale=0.0)
        self.assertIn("scale", e.message)
        # The header documents scale as "> 0 and finite" under DP_ERR_OUT_OF_RANGE.
        self.assertStatus("DP_ERR_OUT_OF_RANGE", demoplan.Mesh.load, path, scale=float("nan"))
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.Mesh.load, path, up_axis="sideways")
        self.assertStatus("DP_ERR_UNKNOWN_NAME", demoplan.Mesh.load, path, up_axis=7)
        self.assertEqual(demoplan.Mesh.load(path, up_axis="convert").triangle_count, 12)

    def test_from_arrays_errors(self):
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Mesh.from_arrays, None, CUBE_TRIANGLES)
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Mesh.from_arrays, CUBE_VERTICES, None)
        self.assertStatus("DP_ERR_BAD_MESH", demoplan.Mesh.from_arrays, CUBE_VERTICES, [])
        e = self.assertStatus("DP_ERR_BAD_MESH", demoplan.Mesh.from_arrays, CUBE_VERTICES,
                              [[0, 1, 8]])
        self.assertIn("8", e.message)
        nan_vertices = [list(v) for v in CUBE_VERTICES]
        nan_vertices[5][1] = float("nan")
        self.assertStatus("DP_ERR_BAD_MESH", demoplan.Mesh.from_arrays, nan_vertices,
                          CUBE_TRIANGLES)
        self.assertStatus("DP_ERR_BAD_MESH", demoplan.Mesh.from_arrays, CUBE_VERTICES, [[0, 1, -1]])
        self.assertStatus("DP_ERR_BAD_MESH", demoplan.Mesh.from_arrays, CUBE_VERTICES,
                          [[0, 1, 2.5]])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", demoplan.Mesh.from_arrays, [[0, 0]],
                          [[0, 0, 0]])


def two_block_scene():
    """Obstacles: "block" (half 0.1) at the origin, "wall" (half 0.1) at y = 0.6;
    object: "part" (half 0.05); start and goal free; bounds +-1 m."""
    scene = demoplan.Scene.create()
    block, wall, part = cube(0.1), cube(0.1), cube(0.05)
    scene.add_obstacle("block", block, at(0, 0, 0))
    scene.add_obstacle("wall", wall, at(0, 0.6, 0))
    scene.set_object("part", part)
    for mesh in (block, wall, part):
        mesh.close()  # the scene keeps its own reference
    scene.set_start(at(0.5, 0, 0))
    scene.set_goal(at(0, 0, 0.5))
    scene.set_bounds([-1, -1, -1], [1, 1, 1])
    return scene


@requires_symbols(*SCENE_SYMBOLS)
class HandBuiltSceneTest(TestCase):
    def setUp(self):
        self.scene = two_block_scene()
        self.assertFalse(self.scene.committed)
        self.scene.commit()

    def tearDown(self):
        self.scene.close()

    def test_accessors(self):
        s = self.scene
        self.assertTrue(s.committed)
        self.assertEqual(s.obstacle_count, 2)
        self.assertEqual(s.obstacle_names, ["block", "wall"])
        self.assertEqual(s.object_name, "part")
        self.assertEqual(s.object_triangles, 12)
        wall = s.obstacles[1]
        self.assertEqual((wall.name, wall.triangles), ("wall", 12))
        self.assertAlmostEqual(wall.pose[1], 0.6)
        self.assertEqual(s.obstacle(-1).name, "wall")
        self.assertStatus("DP_ERR_OUT_OF_RANGE", s.obstacle, 2)
        self.assertStatus("DP_ERR_OUT_OF_RANGE", s.obstacle_name, -3)
        self.assertAlmostEqual(s.start[0], 0.5)
        self.assertAlmostEqual(s.goal[2], 0.5)
        lo, hi = s.bounds
        self.assertEqual((list(lo), list(hi)), ([-1.0] * 3, [1.0] * 3))
        self.assertIn("2 obstacles", repr(s))
        s.validate()  # start and goal are free and inside

    def test_check_pose(self):
        hit = self.scene.check_pose(at(0.1, 0, 0))
        self.assertIsInstance(hit, demoplan.Contact)
        self.assertTrue(hit.colliding)
        self.assertEqual((hit.obstacle_index, hit.obstacle), (0, "block"))
        free = self.scene.check_pose(at(0.5, 0, 0))
        self.assertFalse(free.colliding)
        self.assertEqual((free.obstacle_index, free.obstacle), (-1, None))
        self.assertTrue(math.isnan(free.distance))
        self.assertTrue(self.scene.check_pose(at(0, 0.52, 0)).colliding)

    def test_distance(self):
        d = self.scene.distance(at(0.5, 0, 0))
        self.assertFalse(d.colliding)
        self.assertAlmostEqual(d.distance, 0.5 - 0.1 - 0.05, places=6)
        self.assertEqual(d.obstacle, "block")
        self.assertAlmostEqual(d.point_object[0], 0.45, places=6)
        self.assertAlmostEqual(d.point_obstacle[0], 0.1, places=6)
        # Turned 45 degrees about z, the part reaches out by its half diagonal.
        d = self.scene.distance(at(0.5, 0, 0, yaw=math.pi / 4))
        self.assertAlmostEqual(d.distance, 0.5 - 0.1 - 0.05 * math.sqrt(2), places=6)
        # Nearer to the wall than to the block.
        d = self.scene.distance(at(0, 0.35, 0))
        self.assertEqual((d.obstacle_index, d.obstacle), (1, "wall"))
        self.assertAlmostEqual(d.distance, 0.1, places=6)
        # Surfaces crossing.
        touching = self.scene.distance(at(0.1, 0, 0))
        self.assertTrue(touching.colliding)
        self.assertEqual((touching.obstacle, touching.distance), ("block", 0.0))

    def test_pose_errors(self):
        self.assertStatus("DP_ERR_NULL_POINTER", self.scene.check_pose, None)
        self.assertStatus("DP_ERR_NOT_FINITE", self.scene.check_pose, at(float("nan"), 0, 0))
        self.assertStatus("DP_ERR_BAD_QUATERNION", self.scene.distance, [0, 0, 0, 0.5, 0, 0, 0])
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", self.scene.check_pose, [0, 0, 0])

    def test_scene_without_obstacles(self):
        scene = demoplan.Scene.create()
        with cube(0.05) as part:
            scene.set_object("part", part)
        scene.set_start(at(0, 0, 0))
        scene.set_goal(at(0.5, 0, 0))
        scene.set_bounds([-1, -1, -1], [1, 1, 1])
        scene.commit()
        scene.validate()
        d = scene.distance(at(0, 0, 0))
        self.assertFalse(d.colliding)
        self.assertEqual((d.obstacle_index, d.obstacle), (-1, None))
        self.assertEqual(d.distance, math.inf)

    def test_committed_scene_refuses_edits(self):
        with cube(0.1) as mesh:
            self.assertStatus("DP_ERR_INVALID_STATE", self.scene.add_obstacle, "more", mesh,
                              at(0, 0, 0))
        self.assertStatus("DP_ERR_INVALID_STATE", self.scene.set_start, at(0, 0, 0))
        self.assertStatus("DP_ERR_INVALID_STATE", self.scene.commit)
        self.assertEqual(self.scene.obstacle_count, 2)


@requires_symbols(*SCENE_SYMBOLS)
class SceneBuildErrorTest(TestCase):
    def test_queries_need_a_commit(self):
        scene = two_block_scene()
        self.assertStatus("DP_ERR_INVALID_STATE", scene.check_pose, at(0.5, 0, 0))
        self.assertStatus("DP_ERR_INVALID_STATE", scene.validate)

    def test_missing_parts_are_named_and_change_nothing(self):
        scene = demoplan.Scene.create()
        self.assertIsNone(scene.object_name)
        self.assertStatus("DP_ERR_INVALID_STATE", lambda: scene.start)
        e = self.assertStatus("DP_ERR_INVALID_STATE", scene.commit)
        self.assertIn("object", e.message)
        self.assertFalse(scene.committed)
        with cube(0.05) as part:
            scene.set_object("part", part)
        scene.set_start(at(0, 0, 0))
        scene.set_goal(at(0.1, 0, 0))
        e = self.assertStatus("DP_ERR_INVALID_STATE", scene.commit)
        self.assertIn("bounds", e.message)
        scene.set_bounds([-1, -1, -1], [1, 1, 1])
        scene.commit()

    def test_bad_arguments(self):
        scene = demoplan.Scene.create()
        mesh = cube(0.1)
        self.assertStatus("DP_ERR_NULL_POINTER", scene.add_obstacle, "a", None, at(0, 0, 0))
        self.assertStatus("DP_ERR_NULL_POINTER", scene.add_obstacle, None, mesh, at(0, 0, 0))
        self.assertStatus("DP_ERR_NULL_POINTER", scene.add_obstacle, "a", mesh, None)
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", scene.add_obstacle, "", mesh, at(0, 0, 0))
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", scene.add_obstacle, "x" * 64, mesh,
                          at(0, 0, 0))
        self.assertStatus("DP_ERR_INVALID_ARGUMENT", scene.add_obstacle, "a", "mesh", at(0, 0, 0))
        scene.add_obstacle("a", mesh, at(0, 0, 0))
        e = self.assertStatus("DP_ERR_INVALID_ARGUMENT", scene.add_obstacle, "a", mesh,
                              at(1, 0, 0))
        self.assertIn("a", e.message)
        self.assertEqual(scene.obstacle_count, 1)
        self.assertStatus("DP_ERR_NOT_FINITE", scene.set_goal, at(0, float("inf"), 0))
        self.assertStatus("DP_ERR_BAD_QUATERNION", scene.set_start, [0, 0, 0, 1, 1, 0, 0])
        e = self.assertStatus("DP_ERR_OUT_OF_RANGE", scene.set_bounds, [0, 0, 0], [1, 0, 1])
        self.assertIn("y", e.message)
        mesh.close()
        self.assertStatus("DP_ERR_INVALID_STATE", scene.set_object, "part", mesh)

    def test_validate_reports_collision_and_bounds(self):
        scene = two_block_scene()
        scene.set_start(at(0.1, 0, 0))  # through the block's +x face
        scene.commit()
        e = self.assertStatus("DP_ERR_IN_COLLISION", scene.validate)
        self.assertIn("start", e.message)
        self.assertIn("block", e.message)
        scene = two_block_scene()
        scene.set_goal(at(0, 0, 1.5))
        scene.commit()
        e = self.assertStatus("DP_ERR_OUT_OF_BOUNDS", scene.validate)
        self.assertIn("goal", e.message)


@requires_symbols(*SCENE_SYMBOLS)
class SceneFileTest(TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def test_scene_json_written_here(self):
        with open(os.path.join(self.dir.name, "cube.obj"), "w") as f:
            f.write(cube_obj_text(50.0))
        scene_json = {
            "units": "mm",
            "obstacles": [{"name": "box", "mesh": "cube.obj",
                           "pose": {"xyz": [0, 0, 0], "rpy_deg": [0, 0, 45]}}],
            "object": {"name": "part", "mesh": "cube.obj"},
            "start": {"xyz": [300, 0, 0], "quat_wxyz": [1, 0, 0, 0]},
            "goal": {"xyz": [0, 0, 300], "rpy": [0, 0, 0]},
            "bounds": {"min": [-500, -500, -500], "max": [500, 500, 500]},
        }
        path = os.path.join(self.dir.name, "scene.json")
        with open(path, "w") as f:
            json.dump(scene_json, f)
        scene = demoplan.Scene.load(path)
        self.assertTrue(scene.committed)
        self.assertEqual(scene.obstacle_names, ["box"])
        self.assertAlmostEqual(scene.start[0], 0.3)  # millimetres converted once, at load
        scene.validate()
        d = scene.distance(at(0.3, 0, 0))
        self.assertAlmostEqual(d.distance, 0.3 - 0.05 - 0.05 * math.sqrt(2), places=5)

    def test_scene_file_errors(self):
        self.assertStatus("DP_ERR_IO", demoplan.Scene.load, os.path.join(self.dir.name, "no.json"))
        self.assertStatus("DP_ERR_NULL_POINTER", demoplan.Scene.load, None)
        path = os.path.join(self.dir.name, "bad.json")
        with open(path, "w") as f:
            f.write("{ not json")
        self.assertStatus("DP_ERR_PARSE", demoplan.Scene.load, path)

    def test_project_scene(self):
        directory = os.path.join(SOURCE_DIR, "examples", "scenes", "l_insertion")
        scene = demoplan.Scene.load(os.path.join(directory, "scene.json"))
        self.assertEqual(scene.obstacle_names, ["G"])
        self.assertEqual(scene.obstacles[0].triangles, 72)
        self.assertEqual((scene.object_name, scene.object_triangles), ("L", 24))
        scene.validate()
        start = scene.start
        self.assertAlmostEqual(start[2], 0.040)
        # The foot's bottom is 31.2 mm above G's top face at the start.
        self.assertAlmostEqual(scene.distance(start).distance, 0.0312, places=5)
        self.assertFalse(scene.check_pose(scene.goal).colliding)
        self.assertTrue(scene.check_pose(at(0.0625, 0, -0.002)).colliding)  # into the floor
        demo = demoplan.Demo.load_csv(os.path.join(directory, "demo.csv"))
        self.assertEqual(len(demo), 262)
        colliding = sum(scene.check_pose(p).colliding for p in demo.poses)
        self.assertGreater(colliding, 0)  # the tremor makes some captured poses collide


if __name__ == "__main__":
    unittest.main()
