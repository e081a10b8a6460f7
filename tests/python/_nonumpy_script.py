"""Run by test_without_numpy.py in a fresh interpreter where numpy cannot be imported."""

import math
import sys

sys.modules["numpy"] = None  # makes `import numpy` raise ImportError

import demoplan  # noqa: E402


def close(a, b, tol=1e-9):
    assert len(a) == len(b) and all(abs(x - y) <= tol for x, y in zip(a, b)), (a, b)


assert demoplan.HAVE_NUMPY is False

q = demoplan.rpy_to_quat([0.0, 0.0, math.pi / 2])
assert type(q) is list, type(q)
close(q, [math.sqrt(0.5), 0, 0, math.sqrt(0.5)])
close(demoplan.quat_to_rpy(q), [0, 0, math.pi / 2])
m = demoplan.pose_to_matrix([1, 2, 3] + q)
assert type(m) is list and len(m) == 4 and all(type(r) is list and len(r) == 4 for r in m)
close(m[0], [0, -1, 0, 1])
close(demoplan.matrix_to_pose(m), [1, 2, 3] + q)
close(demoplan.matrix_to_pose([x for row in m for x in row]), [1, 2, 3] + q)
close(demoplan.compose([1, 0, 0] + q, [1, 0, 0, 1, 0, 0, 0])[:3], [1, 1, 0])
close(demoplan.relative([1, 0, 0] + q, [1, 0, 0] + q), [0, 0, 0, 1, 0, 0, 0])
close(demoplan.inverse((1, 0, 0, 1, 0, 0, 0)), [-1, 0, 0, 1, 0, 0, 0])

poses = [(0.01 * i * i, 0, 0, 1, 0, 0, 0) for i in range(12)]
demo = demoplan.Demo.from_poses(poses, [0.1 * i for i in range(12)])
out = demo.poses
assert type(out) is list and len(out) == 12 and type(out[0]) is list, out
close(out[5], list(poses[5]))
assert type(demo.times) is list and demo.has_times
ranking = demoplan.rank(demo, "x", "poly:2")
best = ranking.keyposes[0]
assert best.index == 11 and type(best.pose) is list, best
t, v, d = ranking.curve(5)
assert all(type(a) is list and len(a) == 5 for a in (t, v, d))
close(t, [0, 0.275, 0.55, 0.825, 1.1])

for fn, args, name in [
        (demoplan.rpy_to_quat, (None,), "DP_ERR_NULL_POINTER"),
        (demoplan.Demo.from_poses, ([[0, 0, 0, float("nan"), 0, 0, 0]] * 3,), "DP_ERR_NOT_FINITE"),
        (demoplan.Demo.from_poses, ([[0, 0, 0, 1, 0, 0]] * 3,), "DP_ERR_INVALID_ARGUMENT"),
        (demoplan.Demo.from_poses, ([(0, 0, 0, "1", 0, 0, 0)] * 3,), "DP_ERR_INVALID_ARGUMENT")]:
    try:
        fn(*args)
    except demoplan.DemoplanError as e:
        assert e.name == name, (e.name, name, e.message)
    else:
        raise AssertionError("%s%r did not raise" % (fn.__name__, args))

if "dp_mesh_from_arrays" not in demoplan._lib.missing_symbols:
    verts = [[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    mesh = demoplan.Mesh.from_arrays(verts, [[0, 1, 3], [4, 6, 7]])
    lo, hi = mesh.bounds
    assert type(lo) is list and lo == [0, 0, 0] and hi == [1, 1, 1], (lo, hi)
    assert mesh.vertices == [[float(c) for c in v] for v in verts], mesh.vertices
    assert mesh.triangles == [[0, 1, 3], [4, 6, 7]], mesh.triangles
    for bad in ([[0, 1, -1]], [[0, 1, 1.5]]):
        try:
            demoplan.Mesh.from_arrays(verts, bad)
        except demoplan.DemoplanError as e:
            assert e.name == "DP_ERR_BAD_MESH", e
        else:
            raise AssertionError("bad indices %r accepted" % bad)

# Robot, trajectory and vision outputs are lists too.
import os  # noqa: E402
source = os.environ.get("DEMOPLAN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
robot = demoplan.Robot.load(os.path.join(source, "examples", "robots", "nextage_like.urdf"),
                            "WAIST", "RARM_JOINT5_Link")
q = [0.1, 0.1, 0.1, -0.5, 0.1, 0.1, 0.1]
pose = robot.fk(q)
assert type(pose) is list and len(pose) == 7, pose
result = robot.ik(pose, seed=q)
assert result.solved and type(result.q) is list, result
close(robot.fk(result.q), pose, 1e-6)
trajectory = robot.time_parameterize([[0.0] * 7, q], max_acceleration=[1.0] * 7)
positions = trajectory.positions
assert type(positions) is list and type(positions[0]) is list and len(positions[0]) == 7
close(positions[-1], q)
assert type(trajectory.times) is list and trajectory.times[0] == 0.0
white = bytes([255]) * (64 * 48)
assert demoplan.detect_markers(white, width=64, height=48) == []

print("no-numpy checks passed")
