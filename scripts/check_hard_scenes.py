#!/usr/bin/env python3
"""Verifies the scenes of scripts/make_hard_scenes.py with the demoplan library.

For each scene (examples/scenes/<name>/):
  - every mesh is one closed shell that is not a box (the generator checks it too);
  - start and goal are collision-free and inside the bounds;
  - the true path runs from start to goal inside the bounds and is collision-free when
    every edge between consecutive poses is checked at n = ceil((|dp| + R theta) / 0.01 mm)
    + 1 evenly spaced poses (linear position, slerp), R = the part's largest vertex
    distance from its frame origin: no point of the part moves more than 0.01 mm between
    checks;
  - the straight start-to-goal motion collides, and so do the scene's obvious direct ways
    in (or out);
  - start, goal and every true-path pose satisfy scene.json's "constraints";
  - the demonstration's statistics (colliding, engaged, outside the bounds) are those
    written in the generator's DEMO_STATS (and so in the README).

Needs the built library: PYTHONPATH=bindings/python DEMOPLAN_LIBRARY=build/src/libdemoplan.so.0
(set from the repository layout when unset). Exit status 1 on any failure.

Usage: scripts/check_hard_scenes.py [--scenes DIR] [names...]
"""

import argparse
import csv
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "bindings", "python"))
os.environ.setdefault("DEMOPLAN_LIBRARY", os.path.join(ROOT, "build", "src", "libdemoplan.so.0"))

import demoplan  # noqa: E402
import make_hard_scenes as gen  # noqa: E402

STEP = 0.01e-3          # m: largest motion of any point of the part between checks
FAILURES = []


def fail(msg):
    FAILURES.append(msg)
    print("FAIL:", msg)


def read_csv(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("t,"):
                continue
            v = [float(x) for x in line.strip().split(",")]
            rows.append((v[0], tuple(v[1:8])))
    return rows


def stl_vertices(path):
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    out = []
    for i in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * i)
        out += [vals[3:6], vals[6:9], vals[9:12]]
    return out


def qdot(a, b):
    return sum(x * y for x, y in zip(a, b))


def interp(a, b, s):
    p = tuple(a[k] + (b[k] - a[k]) * s for k in range(3))
    qa, qb = a[3:], b[3:]
    d = qdot(qa, qb)
    if d < 0:
        qb, d = tuple(-c for c in qb), -d
    if d > 1 - 1e-12:
        wa, wb = 1 - s, s
    else:
        th = math.acos(d)
        wa, wb = math.sin((1 - s) * th) / math.sin(th), math.sin(s * th) / math.sin(th)
    q = tuple(wa * x + wb * y for x, y in zip(qa, qb))
    n = math.sqrt(qdot(q, q))
    return p + tuple(c / n for c in q)


def edge_steps(a, b, R):
    dp = math.dist(a[:3], b[:3])
    th = 2 * math.acos(min(1.0, abs(qdot(a[3:], b[3:]))))
    return max(1, math.ceil((dp + R * th) / STEP))


def collides(scene, pose):
    return scene.check_pose(list(pose)).colliding


def dense(scene, poses, R, stop_at_first=False):
    checks, hits, first = 0, 0, None
    for i in range(len(poses) - 1):
        n = edge_steps(poses[i], poses[i + 1], R)
        for k in range(0 if i == 0 else 1, n + 1):
            checks += 1
            if collides(scene, interp(poses[i], poses[i + 1], k / n)):
                hits += 1
                if first is None:
                    first = i
                if stop_at_first:
                    return checks, hits, first
    return checks, hits, first


def inside(bounds, p):
    lo, hi = bounds
    return all(lo[k] <= p[k] <= hi[k] for k in range(3))


def qmul(a, b):
    return gen.qmul(a, b)


def constraint_ok(C, start, pose, tol=1e-6):
    ref = start[3:] if C["frame"] == "start" else (1.0, 0.0, 0.0, 0.0)
    rel = qmul(gen.qconj(ref), pose[3:])
    rpy = gen.rpy_deg(rel)
    for k, name in enumerate(("roll_deg", "pitch_deg", "yaw_deg")):
        if name in C and not (C[name][0] - tol <= rpy[k] <= C[name][1] + tol):
            return False, "%s %.4f outside %s" % (name, rpy[k], C[name])
        if name[:-4] in C["locked"] and abs(rpy[k]) > tol:
            return False, "%s locked but %.6f" % (name[:-4], rpy[k])
    for k, ax in enumerate("xyz"):
        if ax in C["locked"] and abs(pose[k] - start[k]) > 1e-9:
            return False, "%s locked but moves by %.3g m" % (ax, pose[k] - start[k])
    return True, ""


def pose_at(x, y, z, q):
    return (x, y, z) + tuple(q)


def obvious_ways(name, scene, start, goal, R):
    """Scene-specific direct insertions that must collide. Returns a list of (what, ok)."""
    out = []
    mm = 1e-3
    if name == "l_insertion_mesh":
        # L level (goal orientation) lowered from 20 mm to the goal's height at every
        # origin x whose foot overlaps the opening, every 0.5 mm, z steps of 0.25 mm
        free = []
        x = -50.0
        while x <= 145.0 + 1e-9:
            z, hit = 20.0, False
            while z >= goal[2] / mm - 1e-9 and not hit:
                hit = collides(scene, pose_at(x * mm, 0, z * mm, goal[3:]))
                z -= 0.25
            hit = hit or collides(scene, pose_at(x * mm, 0, goal[2], goal[3:]))
            if not hit:
                free.append(x)
            x += 0.5
        out.append(("level L dropped into the groove at every x", not free))
        # the start's 15-degree pitch kept, toe slid in along the groove: L tilted 15
        # degrees cannot reach the goal's height anywhere
    elif name == "tenon_rolled":
        free = []
        x = -100.0
        while x <= 200.0 + 1e-9:
            z, hit = 110.0, False
            while z >= 30.0 - 1e-9 and not hit:
                hit = collides(scene, pose_at(x * mm, 0, z * mm, (1, 0, 0, 0)))
                z -= 0.25
            if not hit:
                free.append(x)
            x += 0.5
        out.append(("level tenon lowered from above at every x", not free))
        # level on the axis, slid in from beyond B's side or from behind the backstop
        a = pose_at(200 * mm, 0, 30 * mm, (1, 0, 0, 0))
        _, hits, _ = dense(scene, [a, goal], R, stop_at_first=True)
        out.append(("level tenon slid along the axis from beyond B", hits > 0))
        # the rolled tenon threaded at the right tilt without unrolling
        q = gen.qnormalize(gen.qmul(gen.ry(-5.0), gen.rx(20.0)))
        hits = sum(collides(scene, pose_at((66.5 + t) * mm, 0, (30 + 0.0875 * t) * mm, q))
                   for t in range(0, 20, 2))
        out.append(("tenon rolled 20 degrees inside mortise A", hits == 10))
    elif name == "twisted_puzzle":
        # straight back without the turn
        _, hits, _ = dense(scene, [start, pose_at(goal[0], 0, 0, start[3:])], R, True)
        out.append(("pulled straight back without the turn", hits > 0))
        # the turn made with the blade anywhere but in the gap (every 0.25 mm)
        # from the blade's front reaching plate A (x > -10) to its back leaving plate B
        # (x < 23), outside the gap's window x 6 .. 7
        bad = []
        x = -9.75
        while x <= 23.0 + 1e-9:
            if not (6.0 <= x <= 7.0):
                a = pose_at(x * mm, 0, 0, start[3:])
                b = pose_at(x * mm, 0, 0, goal[3:])
                # sample the turn every 1 degree
                if not any(collides(scene, interp(a, b, k / 90.0)) for k in range(91)):
                    bad.append(x)
            x += 0.25
        out.append(("the 90-degree turn is free only with the blade in the gap (%s)" % bad,
                    not bad))
    return out


def check(scene_dir, name):
    d = os.path.join(scene_dir, name)
    doc = json.load(open(os.path.join(d, "scene.json")))
    scene = demoplan.Scene.load(os.path.join(d, "scene.json"))
    bounds = (doc["bounds"]["min"], doc["bounds"]["max"])
    start, goal = tuple(scene.start), tuple(scene.goal)
    R = max(math.sqrt(sum(c * c for c in v))
            for v in stl_vertices(os.path.join(d, doc["object"]["mesh"])))
    print("== %s: R = %.3f mm" % (name, R * 1e3))
    for what, pose in (("start", start), ("goal", goal)):
        if collides(scene, pose):
            fail("%s: %s collides" % (name, what))
        if not inside(bounds, pose):
            fail("%s: %s outside the bounds" % (name, what))
    true = [p for _, p in read_csv(os.path.join(d, "true_path.csv"))]
    if math.dist(true[0][:3], start[:3]) > 1e-8 or math.dist(true[-1][:3], goal[:3]) > 1e-8:
        fail("%s: true path does not run from start to goal" % name)
    out = [i for i, p in enumerate(true) if not inside(bounds, p)]
    if out:
        fail("%s: true-path poses outside the bounds: %s" % (name, out[:5]))
    checks, hits, first = dense(scene, true, R)
    print("  true path: %d poses, %d checks at <= 0.01 mm, %d colliding%s" %
          (len(true), checks, hits, "" if first is None else " (first edge %d)" % first))
    if hits:
        fail("%s: true path collides (first edge %d)" % (name, first))
    least = min(scene.distance(list(p)).distance for p in true)
    print("  true path: least clearance at its poses %.3f mm" % (least * 1e3))
    checks, hits, _ = dense(scene, [start, goal], R)
    print("  straight start-to-goal: %d of %d checks collide" % (hits, checks))
    if not hits:
        fail("%s: the straight start-to-goal motion is free" % name)
    for what, ok in obvious_ways(name, scene, start, goal, R):
        print("  %s: %s" % (what, "collides" if ok else "FREE"))
        if not ok:
            fail("%s: %s" % (name, what))
    C = doc["constraints"]
    for i, p in enumerate([start, goal] + true):
        ok, why = constraint_ok(C, start, p)
        if not ok:
            fail("%s: pose %d violates the constraints: %s" % (name, i, why))
            break
    demo_rows = read_csv(os.path.join(d, "demo.csv"))
    demo = [p for _, p in demo_rows]
    P = {"l_insertion_mesh": gen.L_DEMO, "tenon_rolled": gen.T_DEMO,
         "twisted_puzzle": gen.P_DEMO}[name]
    stride = int(round(gen.RATE_HZ / P["rate"]))
    n_pre = int(round(P.get("lead_in_s", 0) * P["rate"]))
    colliding = [i for i, p in enumerate(demo) if collides(scene, p)]
    outside = [i for i, p in enumerate(demo) if not inside(bounds, p)]
    engaged = []
    for i in range(len(demo)):
        j = (i - n_pre) * stride
        if 0 <= j < len(true) and scene.distance(list(true[j])).distance < 2e-3:
            engaged.append(i)
    eng_col = [i for i in engaged if i in set(colliding)]
    viol = sum(1 for p in demo if not constraint_ok(C, start, p)[0])
    stats = dict(colliding=len(colliding), engaged=len(engaged),
                 engaged_colliding=len(eng_col), outside=len(outside), violating=viol)
    print("  demo: %d poses, %d colliding, %d engaged (%d of them colliding), %d outside the"
          " bounds %s, %d violate the constraints" %
          (len(demo), len(colliding), len(engaged), len(eng_col), len(outside), outside,
           viol))
    if stats != gen.DEMO_STATS[name]:
        fail("%s: demo statistics %s differ from DEMO_STATS %s" %
             (name, stats, gen.DEMO_STATS[name]))
    if not (len(eng_col) > len(engaged) / 2 and 0 < len(outside) <= 15):
        fail("%s: most engaged poses must collide and a few lie outside the bounds" % name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default=os.path.join(ROOT, "examples", "scenes"))
    ap.add_argument("names", nargs="*",
                    default=["l_insertion_mesh", "tenon_rolled", "twisted_puzzle"])
    args = ap.parse_args()
    for name in args.names:
        check(args.scenes, name)
    print("%d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
