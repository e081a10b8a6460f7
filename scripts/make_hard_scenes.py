#!/usr/bin/env python3
"""Generates demoplan's harder example scenes under examples/scenes/.

Unlike scripts/make_scenes.py (parts built as unions of boxes), every part here is ONE
closed triangle shell, as a CAD export would give: extruded polygon profiles with
triangulated caps and small chamfers, or the boundary surface of a block with pockets.
No shell is a box, so the library's box-box fast path does not apply.

For each scene this writes, into examples/scenes/<name>/:
  *.stl          binary STL meshes (metres), one closed shell each
  scene.json     the scene ("units": "m") with a "constraints" block
  true_path.csv  a collision-free path from start to goal, 30 Hz, t,x,y,z,qw,qx,qy,qz
  demo.csv       a simulated marker-tracker recording of a person doing the task
  README.md      dimensions, drawing in words, start, goal, bounds, noise model, counts

The scenes (dimensions in mm in this file, written in metres):
  l_insertion_mesh  the paper's L insertion with 0.35 mm lateral and 0.9 mm vertical
                    clearance, start pitched 15 degrees
  tenon_rolled      tenon through mortise A at a tilt, level, back into mortise B; 0.35 mm
                    clearance a side, start rolled 20 degrees about the tenon's axis
  twisted_puzzle    a bar with a blade threaded through two keyhole plates whose slots
                    are turned 90 degrees: pull back, turn in the gap, pull out

Deterministic: pure Python, SplitMix64 with fixed seeds, fixed number formats; rerunning
gives byte-identical files. scripts/check_hard_scenes.py verifies the output with the
library (collision checks at 0.01 mm, constraints, demonstration statistics).

Usage: scripts/make_hard_scenes.py [--out DIR]   (default: <repo>/examples/scenes)
"""

import argparse
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_scenes import (IDENTITY, SplitMix64, bisect, fmt, fmt_p, min_jerk,  # noqa: E402
                         qaxis, qexp, qmul, qnormalize, qrotate, qslerp, r9, reflow,
                         tremor_channel, vadd, vlerp, vsub)

MM = 0.001
RATE_HZ = 30.0
GENERATOR = "scripts/make_hard_scenes.py"

# ----------------------------------------------------------------------------------
# Rotations
# ----------------------------------------------------------------------------------


def rx(deg):
    return qaxis((1.0, 0.0, 0.0), math.radians(deg))


def ry(deg):
    """A positive angle tips the object's +x end down."""
    return qaxis((0.0, 1.0, 0.0), math.radians(deg))


def rz(deg):
    return qaxis((0.0, 0.0, 1.0), math.radians(deg))


def quat_to_matrix(q):
    w, x, y, z = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
            (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
            (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def rpy_deg(q):
    """(roll, pitch, yaw) in degrees with R = Rz(yaw) Ry(pitch) Rx(roll)."""
    m = quat_to_matrix(q)
    pitch = math.asin(max(-1.0, min(1.0, -m[2][0])))
    roll = math.atan2(m[2][1], m[2][2])
    yaw = math.atan2(m[1][0], m[0][0])
    return tuple(math.degrees(a) for a in (roll, pitch, yaw))


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


# ----------------------------------------------------------------------------------
# Meshes: planar faces, ear-clipped, welded into one closed shell
# ----------------------------------------------------------------------------------


def cross2(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def area2(poly):
    return sum(poly[i - 1][0] * poly[i][1] - poly[i][0] * poly[i - 1][1]
               for i in range(len(poly)))


def earclip(poly):
    """Triangles (index triples) of a simple counter-clockwise polygon."""
    idx = list(range(len(poly)))
    tris = []
    eps = 1e-9
    while len(idx) > 3:
        for i in range(len(idx)):
            a, b, c = idx[i - 1], idx[i], idx[(i + 1) % len(idx)]
            pa, pb, pc = poly[a], poly[b], poly[c]
            if cross2(pa, pb, pc) <= eps:
                continue
            ok = True
            for j in idx:
                if j in (a, b, c):
                    continue
                p = poly[j]
                if p in (pa, pb, pc):
                    continue
                if (cross2(pa, pb, p) >= -eps and cross2(pb, pc, p) >= -eps
                        and cross2(pc, pa, p) >= -eps):
                    ok = False
                    break
            if ok:
                tris.append((a, b, c))
                idx.pop(i)
                break
        else:
            raise RuntimeError("ear clipping failed (polygon not simple?)")
    tris.append(tuple(idx))
    return tris


class Mesh:
    def __init__(self):
        self.verts = []
        self.index = {}
        self.tris = []

    def vertex(self, p):
        key = tuple(round(c, 9) for c in p)
        if key not in self.index:
            self.index[key] = len(self.verts)
            self.verts.append(key)
        return self.index[key]

    def face(self, pts, normal):
        """A planar polygon (3-D points in order around it) with outward normal `normal`."""
        ax = max(range(3), key=lambda k: abs(normal[k]))
        u, v = [k for k in range(3) if k != ax]
        poly = [(p[u], p[v]) for p in pts]
        order = list(range(len(pts)))
        if area2(poly) < 0:
            order.reverse()
            poly = [poly[i] for i in order]
        for a, b, c in earclip(poly):
            ia, ib, ic = (self.vertex(pts[order[k]]) for k in (a, b, c))
            pa, pb, pc = self.verts[ia], self.verts[ib], self.verts[ic]
            n = cross3(vsub(pb, pa), vsub(pc, pa))
            if dot3(n, normal) < 0:
                ib, ic = ic, ib
            self.tris.append((ia, ib, ic))

    def check_closed_single_shell(self, name):
        """Every directed edge once and its reverse once; all triangles one shell; not a box."""
        edges = {}
        for t, (a, b, c) in enumerate(self.tris):
            for e in ((a, b), (b, c), (c, a)):
                assert e not in edges, (name, "edge used twice in one direction", e)
                edges[e] = t
        parent = list(range(len(self.tris)))

        def find(i):
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i
        for (a, b), t in edges.items():
            assert (b, a) in edges, (name, "open edge", self.verts[a], self.verts[b])
            parent[find(t)] = find(edges[(b, a)])
        roots = {find(t) for t in range(len(self.tris))}
        assert len(roots) == 1, (name, "shells", len(roots))
        used = {i for t in self.tris for i in t}
        assert len(used) > 8, (name, "a box")
        vol = sum(dot3(self.verts[a], cross3(self.verts[b], self.verts[c]))
                  for a, b, c in self.tris) / 6.0
        assert vol > 0, (name, "inside out", vol)
        return vol

    def radius(self):
        return max(math.sqrt(dot3(v, v)) for v in self.verts)

    def write_stl(self, path, title):
        header = ("demoplan scene mesh: " + title + " (metres, one closed shell)").encode("ascii")
        data = bytearray(header[:80].ljust(80, b" "))
        data += struct.pack("<I", len(self.tris))
        for a, b, c in self.tris:
            pa, pb, pc = self.verts[a], self.verts[b], self.verts[c]
            n = cross3(vsub(pb, pa), vsub(pc, pa))
            ln = math.sqrt(dot3(n, n))
            data += struct.pack("<3f", *(x / ln for x in n))
            for p in (pa, pb, pc):
                data += struct.pack("<3f", *(x * MM for x in p))
            data += struct.pack("<H", 0)
        with open(path, "wb") as f:
            f.write(bytes(data))


def cross3(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def chamfer(poly, sizes):
    """Cuts the convex corners poly[i] with sizes[i] > 0 by a 45-degree-ish chamfer of
    that leg length (both new points `size` along the two edges)."""
    out = []
    n = len(poly)
    for i, p in enumerate(poly):
        c = sizes.get(i, 0.0)
        if c <= 0:
            out.append(p)
            continue
        a, b = poly[i - 1], poly[(i + 1) % n]
        assert cross2(a, p, b) > 0, "chamfer on a concave corner adds material"
        for q in (a, b):
            d = math.hypot(q[0] - p[0], q[1] - p[1])
            out.append((p[0] + (q[0] - p[0]) * c / d, p[1] + (q[1] - p[1]) * c / d))
    return out


def prism(mesh, axis, w0, w1, caps, loops):
    """Extrusion along scene axis `axis` (0, 1, 2) from w0 to w1 of a planar region given
    as simple polygons `caps` (tiling the region) and its boundary `loops` (the region on
    the left of each loop, in the (u, v) coordinates of to3 below)."""
    def to3(p, w):
        out = [0.0, 0.0, 0.0]
        u, v = [(1, 2), (2, 0), (0, 1)][axis]
        out[u], out[v], out[axis] = p[0], p[1], w
        return tuple(out)
    nrm = [0.0, 0.0, 0.0]
    nrm[axis] = 1.0
    for poly in caps:
        mesh.face([to3(p, w1) for p in poly], tuple(nrm))
        mesh.face([to3(p, w0) for p in poly], tuple(-c for c in nrm))
    for loop in loops:
        for i in range(len(loop)):
            a, b = loop[i - 1], loop[i]
            d = (b[0] - a[0], b[1] - a[1])
            n2 = (d[1], -d[0])          # outward for a region on the left
            n3 = to3(n2, 0.0)
            mesh.face([to3(a, w0), to3(b, w0), to3(b, w1), to3(a, w1)], n3)


def grid_solid(mesh, boxes):
    """Boundary of the union of axis-aligned boxes (x0, x1, y0, y1, z0, z1): the cells of
    the grid of all box coordinates, and a quad for every face between a solid cell and
    an empty one. One closed shell if the union is connected and no two solid cells touch
    along an edge only (checked by Mesh.check_closed_single_shell)."""
    xs = sorted({b[0] for b in boxes} | {b[1] for b in boxes})
    ys = sorted({b[2] for b in boxes} | {b[3] for b in boxes})
    zs = sorted({b[4] for b in boxes} | {b[5] for b in boxes})

    def solid(i, j, k):
        if not (0 <= i < len(xs) - 1 and 0 <= j < len(ys) - 1 and 0 <= k < len(zs) - 1):
            return False
        cx, cy, cz = (xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2, (zs[k] + zs[k + 1]) / 2
        return any(b[0] < cx < b[1] and b[2] < cy < b[3] and b[4] < cz < b[5] for b in boxes)
    g = [xs, ys, zs]
    for i in range(len(xs) - 1):
        for j in range(len(ys) - 1):
            for k in range(len(zs) - 1):
                if not solid(i, j, k):
                    continue
                c = (i, j, k)
                for ax in range(3):
                    for side in (0, 1):
                        nb = list(c)
                        nb[ax] += 1 if side else -1
                        if solid(*nb):
                            continue
                        u, v = [(1, 2), (2, 0), (0, 1)][ax]
                        w = g[ax][c[ax] + side]
                        pts = []
                        for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                            p = [0.0, 0.0, 0.0]
                            p[ax] = w
                            p[u] = g[u][c[u] + du]
                            p[v] = g[v][c[v] + dv]
                            pts.append(tuple(p))
                        n = [0.0, 0.0, 0.0]
                        n[ax] = 1.0 if side else -1.0
                        mesh.face(pts, tuple(n))


def circle_with_slot(rc, n, sy, sz):
    """Counter-clockwise boundary of the union of a regular n-gon of circumradius rc
    (vertices at odd multiples of 180/n degrees) and the slot rectangle |y| <= sy, |z| <= sz (sz < rc < sy),
    plus the crossing points, in the (y, z) plane; and the n-gon itself with the same
    crossing points (for the part's bar)."""
    ring = [(rc * math.cos(math.pi * (2 * k + 1) / n), rc * math.sin(math.pi * (2 * k + 1) / n))
            for k in range(n)]
    # crossing points of the n-gon's edges with z = +-sz
    poly = []
    for k in range(n):
        a, b = ring[k], ring[(k + 1) % n]
        poly.append(a)
        for zc in (sz, -sz):
            if (a[1] - zc) * (b[1] - zc) < 0:
                s = (zc - a[1]) / (b[1] - a[1])
                poly.append((a[0] + (b[0] - a[0]) * s, zc))
    bar = poly[:]
    union = []
    for p in poly:
        if abs(p[1]) > sz + 1e-12:
            union.append(p)
        elif abs(abs(p[1]) - sz) <= 1e-12:
            union.append(p)
    # insert slot corners between the crossing points: +y side (z from -sz to +sz) and -y
    out = []
    for i, p in enumerate(union):
        out.append(p)
        q = union[(i + 1) % len(union)]
        if abs(p[1] + sz) < 1e-12 and abs(q[1] - sz) < 1e-12 and p[0] > 0:
            out += [(sy, -sz), (sy, sz)]
        if abs(p[1] - sz) < 1e-12 and abs(q[1] + sz) < 1e-12 and p[0] < 0:
            out += [(-sy, sz), (-sy, -sz)]
    return out, bar


# ----------------------------------------------------------------------------------
# Paths, sampling, demonstrations
# ----------------------------------------------------------------------------------


class Path:
    def __init__(self, p, q):
        self.segments = []
        self.p, self.q = p, qnormalize(q)

    def pause(self, d):
        p, q = self.p, self.q
        self.segments.append((d, lambda s: (p, q)))

    def move(self, d, p1, q1):
        p0, q0, q1 = self.p, self.q, qnormalize(q1)
        self.segments.append((d, lambda s: (vlerp(p0, p1, s), qslerp(q0, q1, s))))
        self.p, self.q = p1, q1

    def pivot(self, d, centre, axis, angle):
        p0, q0 = self.p, self.q

        def at(s):
            r = qaxis(axis, angle * s)
            return vadd(centre, qrotate(r, vsub(p0, centre))), qnormalize(qmul(r, q0))
        self.segments.append((d, at))
        self.p, self.q = at(1.0)

    def duration(self):
        return sum(d for d, _ in self.segments)

    def at(self, t):
        acc = 0.0
        for i, (d, f) in enumerate(self.segments):
            if t <= acc + d + 1e-12 or i == len(self.segments) - 1:
                u = min(1.0, max(0.0, (t - acc) / d))
                p, q = f(min_jerk(u))
                return p, qnormalize(q)
            acc += d

    def sample(self, rate):
        n = int(round(self.duration() * rate)) + 1
        return [(k / rate, *self.at(k / rate)) for k in range(n)]


def slow_signal(rng, n, rate, peak):
    """Sum of three sinusoids (periods 2.5 to 8 s, random phases and weights), scaled so
    that its largest magnitude over the n samples is exactly `peak`."""
    comps = []
    for _ in range(3):
        period = 2.5 + 5.5 * rng.uniform()
        phase = 2 * math.pi * rng.uniform()
        weight = 0.5 + rng.uniform()
        comps.append((period, phase, weight))
    s = [sum(wt * math.sin(2 * math.pi * (k / rate) / per + ph) for per, ph, wt in comps)
         for k in range(n)]
    m = max(abs(x) for x in s)
    return [x * peak / m for x in s]


def make_demo(path, P):
    """The human demonstration: the path sampled at P['rate'], with a lead-in (the part
    brought down from lead_in_mm above the start) or a lead-out (carried on past the goal
    by lead_out_mm), scene-frame tremor, slow lateral drift, slow roll/yaw wobble."""
    rate = P["rate"]
    core = path.sample(rate)
    dt = 1.0 / rate
    pre, post = [], []
    if P.get("lead_in_s"):
        n_in = int(round(P["lead_in_s"] * rate))
        p0, q0 = core[0][1], core[0][2]
        top = vadd(p0, P["lead_in_mm"])
        for k in range(n_in):
            s = min_jerk(k / n_in)
            pre.append((vlerp(top, p0, s), q0))
    if P.get("lead_out_s"):
        n_out = int(round(P["lead_out_s"] * rate))
        p1, q1 = core[-1][1], core[-1][2]
        far = vadd(p1, P["lead_out_mm"])
        for k in range(1, n_out + 1):
            s = min_jerk(k / n_out)
            post.append((vlerp(p1, far, s), q1))
    clean = pre + [(p, q) for _, p, q in core] + post
    n = len(clean)
    rng = SplitMix64(P["seed"])
    dp = [tremor_channel(rng, n, P["tremor_mm"]) for _ in range(3)]
    dw = [tremor_channel(rng, n, math.radians(P["tremor_deg"])) for _ in range(3)]
    drift = {ax: slow_signal(rng, n, rate, P["drift_mm"]) for ax in P["drift_axes"]}
    if len(P["drift_axes"]) == 2:           # peak of the 2-D drift vector exactly drift_mm
        a, b = P["drift_axes"]
        m = max(math.hypot(drift[a][k], drift[b][k]) for k in range(n))
        for ax in (a, b):
            drift[ax] = [x * P["drift_mm"] / m for x in drift[ax]]
    roll = slow_signal(rng, n, rate, math.radians(P["wobble_deg"]))
    yaw = slow_signal(rng, n, rate, math.radians(P["wobble_deg"]))
    out = []
    for k, (p, q) in enumerate(clean):
        d = [dp[0][k], dp[1][k], dp[2][k]]
        for ax, sig in drift.items():
            d[ax] += sig[k]
        q2 = qmul(q, qmul(qaxis((0, 0, 1), yaw[k]), qaxis((1, 0, 0), roll[k])))
        q2 = qnormalize(qmul(qexp((dw[0][k], dw[1][k], dw[2][k])), q2))
        out.append((k * dt, vadd(p, tuple(d)), q2))
    return out, len(pre), len(post)


# ----------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------


def write_csv(path, samples, comment):
    lines = ["# " + c for c in comment]
    lines.append("t,x,y,z,qw,qx,qy,qz")
    for t, p, q in samples:
        lines.append("%.6f,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f"
                     % (t, p[0] * MM, p[1] * MM, p[2] * MM, q[0], q[1], q[2], q[3]))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def json_text_inline(v, indent=0):
    """make_scenes.json_text, with lists of numbers or strings on one line."""
    pad = "  " * (indent + 1)
    if isinstance(v, dict):
        items = [pad + json.dumps(k) + ": " + json_text_inline(x, indent + 1)
                 for k, x in v.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(v, list) and all(isinstance(x, (int, float, str)) for x in v):
        return "[" + ", ".join(json.dumps(x) for x in v) + "]"
    if isinstance(v, list):
        return "[\n" + ",\n".join(pad + json_text_inline(x, indent + 1) for x in v) + "\n" + \
            "  " * indent + "]"
    return json.dumps(v)


def pose_json(p_mm, q):
    q = qnormalize(q)
    return {"xyz": [r9(c * MM) for c in p_mm], "quat_wxyz": [r9(c) for c in q]}


def emit(out_dir, S):
    """S: dict with name, meshes {file: Mesh}, obstacles [(name, file, p, q)], object
    (name, file), bounds_mm, path, demo parameters, constraints, readme(info) -> text."""
    d = os.path.join(out_dir, S["name"])
    os.makedirs(d, exist_ok=True)
    info = {"triangles": {}, "radius": {}}
    for fname, mesh in S["meshes"].items():
        mesh.check_closed_single_shell(S["name"] + "/" + fname)
        mesh.write_stl(os.path.join(d, fname), S["name"] + "/" + fname)
        info["triangles"][fname] = len(mesh.tris)
        info["radius"][fname] = mesh.radius()
    true = S["path"].sample(RATE_HZ)
    start, goal = (true[0][1], true[0][2]), (true[-1][1], true[-1][2])
    lo, hi = S["bounds_mm"]
    doc = {
        "units": "m",
        "obstacles": [{"name": n, "mesh": m, "pose": pose_json(p, q)}
                      for n, m, p, q in S["obstacles"]],
        "object": {"name": S["object"][0], "mesh": S["object"][1]},
        "start": pose_json(*start),
        "goal": pose_json(*goal),
        "bounds": {"min": [r9(c * MM) for c in lo], "max": [r9(c * MM) for c in hi]},
        "constraints": S["constraints"],
    }
    with open(os.path.join(d, "scene.json"), "w", newline="\n") as f:
        f.write(json_text_inline(doc) + "\n")
    write_csv(os.path.join(d, "true_path.csv"), true,
              ["%s: collision-free path from start to goal, %d poses at %g Hz" %
               (S["name"], len(true), RATE_HZ),
               "object pose in the scene frame; metres, unit quaternion wxyz",
               "generated by " + GENERATOR])
    P = S["demo"]
    demo, n_pre, n_post = make_demo(S["path"], P)
    write_csv(os.path.join(d, "demo.csv"), demo,
              ["%s: simulated marker-tracker recording of a human, %d poses at %g Hz" %
               (S["name"], len(demo), P["rate"]),
               "%d lead-in and %d lead-out poses around the task; tremor %g mm and %g deg RMS"
               " per axis, lateral drift up to %g mm, roll/yaw wobble up to %g deg; seed %d"
               % (n_pre, n_post, P["tremor_mm"], P["tremor_deg"], P["drift_mm"],
                  P["wobble_deg"], P["seed"]),
               "generated by " + GENERATOR + " (see README.md)"])
    info.update(n_true=len(true), n_demo=len(demo), n_pre=n_pre, n_post=n_post,
                start=start, goal=goal)
    with open(os.path.join(d, "README.md"), "w", newline="\n") as f:
        f.write(S["readme"](info))
    return len(true), len(demo)


COMMON_HEAD = """Generated by `scripts/make_hard_scenes.py` (do not edit by hand: change the script and
rerun it; the output is deterministic) and verified by `scripts/check_hard_scenes.py`. The
files are in metres (`"units": "m"`, unit quaternions w, x, y, z); this text gives
millimetres and degrees. Every mesh is **one closed triangle shell** (no shell is a box,
so the library's box-box fast path does not apply), as a CAD export would be.
"""

# Demonstration statistics as scripts/check_hard_scenes.py counts them with the library
# (dp_scene_check_pose) for the files this script writes. Update when a scene changes.
# colliding: demo poses in collision; engaged: demo poses whose noise-free pose is
# within 2 mm of an obstacle, engaged_colliding: those of them that collide; outside:
# demo poses whose position is outside the bounds; violating: demo poses outside the
# scene's "constraints".
DEMO_STATS = {
    "l_insertion_mesh": dict(colliding=163, engaged=174, engaged_colliding=163, outside=9,
                             violating=298),
    "tenon_rolled": dict(colliding=136, engaged=168, engaged_colliding=136, outside=10,
                         violating=0),
    "twisted_puzzle": dict(colliding=59, engaged=63, engaged_colliding=59, outside=5,
                           violating=0),
}


def demo_text(name, P, info, what, extra=""):
    st = DEMO_STATS[name]
    n = info["n_demo"]
    lead = ("a lead-in of %d poses (%g s): the recording starts while the person brings "
            "the part down to the start from %s mm above it" %
            (info["n_pre"], P["lead_in_s"], fmt(P["lead_in_mm"][2]))) if info["n_pre"] else \
        ("a lead-out of %d poses (%g s): the recording goes on while the person carries the "
         "part on past the goal by %s mm" % (info["n_post"], P["lead_out_s"],
                                             fmt_p(P["lead_out_mm"])))
    axes = " and ".join("xyz"[a] for a in P["drift_axes"])
    stride = int(round(RATE_HZ / P["rate"]))
    stride_text = "j" if stride == 1 else "%d j" % stride
    return f"## The demonstration (`demo.csv`, {n} poses, {P['rate']:g} Hz)\n\n" + reflow(f"""
A simulated marker-tracker recording of a person doing the task: the true path's motion
sampled at {P['rate']:g} Hz, with {lead}. Pose k is at t = k / {P['rate']:g} s; demonstration
pose {info['n_pre']} + j is true-path pose {stride_text} before noise.
On top of that, with q_demo = exp(w) * q * Rz(yaw) * Rx(roll) and p_demo = p + e + d:

- tremor: e (x, y, z, scene frame) and w (scene-frame rotation vector) are first-order
low-pass Gaussian noise, e_k = 0.5 e_(k-1) + sqrt(0.75) n_k per channel, scaled to exactly
{fmt(P['tremor_mm'])} mm and {fmt(P['tremor_deg'])} degree RMS per axis over the recording;

- drift: d is a slow lateral drift along {axes} (sum of three sinusoids of periods 2.5 to
8 s) whose largest magnitude is exactly {fmt(P['drift_mm'])} mm;

- wobble: roll and yaw about {what} (the part's own x and z axes), each a slow signal of
the same kind whose largest magnitude is exactly {fmt(P['wobble_deg'])} degrees.

SplitMix64 seed {P['seed']}, Box-Muller; channels drawn in the order tremor x, y, z, w_x,
w_y, w_z, drift, roll, yaw.

Counted with the library (`dp_scene_check_pose`, scripts/check_hard_scenes.py):
**{st['colliding']} of the {n} poses collide**; {st['engaged']} poses are in the engaged phase
(their noise-free pose within 2 mm of an obstacle) and {st['engaged_colliding']} of those collide
({100.0 * st['engaged_colliding'] / max(1, st['engaged']):.0f} %); **{st['outside']} poses lie outside
the bounds** (all in the {'lead-in' if info['n_pre'] else 'lead-out'}); {st['violating']} poses violate the
scene's constraints{' (the lateral drift moves the locked y)' if st['violating'] else ''}. {extra}
""")


def constraints_text(C):
    parts = []
    for k in ("roll_deg", "pitch_deg", "yaw_deg"):
        if k in C:
            parts.append("%s in [%s, %s] degrees" % (k[:-4], fmt(C[k][0]), fmt(C[k][1])))
    locked = ", ".join(C["locked"]) if C["locked"] else "nothing"
    return reflow(f"""
`scene.json` carries `"constraints": {json.dumps(C)}`: relative to the frame
`{C['frame']}` (R_rel = R_start^T R for "start", R_rel = R for "scene"), written as
R_rel = Rz(yaw) Ry(pitch) Rx(roll): {'; '.join(parts) if parts else 'no rotation range'};
locked: {locked}. The start, the goal and every true-path pose satisfy them (checked by
scripts/check_hard_scenes.py); the demonstration, with its drift and wobble, may leave
them slightly.
""")


# ----------------------------------------------------------------------------------
# Scene 1: L insertion, meshes
# ----------------------------------------------------------------------------------
#
# Scene frame = G's frame: x along the groove, y across, z up; origin on the groove floor,
# its centre line, at its closed left end (= the opening's left end).
# L's frame: origin at the centre of the foot's bottom face, toe at +x, leg at -x, up +z.

LM = dict(
    foot_length=100.0, foot_width=20.0, foot_height=5.0,
    leg_thickness=8.0, leg_height=45.0,
    chamfer_small=0.5, chamfer_leg=1.0,
    opening_length=95.0,             # 5 % shorter than the foot
    hidden_length=25.0,
    groove_width=20.7,               # 0.35 mm a side
    groove_height=5.9,               # 0.9 mm vertical clearance over the 5 mm foot
    lip_thickness=1.5,
    wall=10.0, base=10.0,
    gap=0.2,                         # toe's (sharp) bottom edge above the floor while pivoting
    heel_gap=0.4,                    # heel to the left end wall once level
    toe_entry_z=9.4,                 # toe's bottom edge 2 mm above G's top face, entry line
    end_gap=0.5,
    start_pitch_deg=15.0,
)
L_DEMO = dict(rate=30.0, seed=20240611, tremor_mm=0.5, tremor_deg=0.5, drift_mm=3.0,
              drift_axes=(1,), wobble_deg=2.0, lead_in_s=0.6, lead_in_mm=(0.0, 0.0, 50.0))
L_BOUNDS = ((-90.0, -30.0, -5.0), (150.0, 30.0, 70.0))


def l_insertion_mesh(out_dir):
    P = LM
    Lf, w, h = P["foot_length"], P["foot_width"], P["foot_height"]
    t, H = P["leg_thickness"], P["leg_height"]
    Lo, a = P["opening_length"], P["hidden_length"]
    wc, hc, tp = P["groove_width"], P["groove_height"], P["lip_thickness"]
    W, B = P["wall"], P["base"]
    Lc, top, yw = Lo + a, hc + tp, wc / 2.0 + W
    G = Mesh()
    grid_solid(G, [
        (-W, Lc + W, -yw, yw, -B, 0.0),
        (-W, 0.0, -yw, yw, 0.0, top),
        (Lc, Lc + W, -yw, yw, 0.0, top),
        (0.0, Lc, -yw, -wc / 2.0, 0.0, top),
        (0.0, Lc, wc / 2.0, yw, 0.0, top),
        (Lo, Lc, -wc / 2.0, wc / 2.0, hc, top),
    ])
    # L's profile in the (z, x) plane (prism axis y, u = z, v = x), counter-clockwise
    sharp_xz = [(-Lf / 2, 0.0), (Lf / 2, 0.0), (Lf / 2, h), (-Lf / 2 + t, h),
                (-Lf / 2 + t, h + H), (-Lf / 2, h + H)]
    cs, cl = P["chamfer_small"], P["chamfer_leg"]
    prof_xz = chamfer(sharp_xz, {0: cs, 1: cs, 2: cs, 4: cl, 5: cl})
    prof = [(z, x) for x, z in prof_xz]
    if area2(prof) < 0:
        prof.reverse()
    Lm = Mesh()
    prism(Lm, 1, -w / 2.0, w / 2.0, [prof], [prof])

    g, xt = P["gap"], Lf + P["heel_gap"]

    def m_wall(x):   # foot's bottom line above the left wall's top corner (0, top)
        return g + xt * math.tan(x) - top

    def m_lip(x):    # foot's top line below the lip's edge (Lo, hc)
        return hc - (g + (xt - Lo) * math.tan(x) + h / math.cos(x))
    th = bisect(lambda x: m_wall(x) - m_lip(x), 0.01, 0.3)
    th_deg = math.degrees(th)
    margin = m_wall(th)
    lo_deg = math.degrees(bisect(m_wall, 0.0, 0.3))
    hi_deg = math.degrees(bisect(m_lip, 0.0, 0.3))

    def origin_from_toe(xtoe, ztoe, deg):
        return vsub((xtoe, 0.0, ztoe), qrotate(ry(deg), (Lf / 2.0, 0.0, 0.0)))
    zt_pre = P["toe_entry_z"]
    run = (zt_pre - g) / math.sin(th)
    xt_pre = xt - run * math.cos(th)
    goal_toe_x = Lc - P["end_gap"]
    goal_z = (hc - h) / 2.0
    start_p = (44.0, 0.0, 40.0)
    q0 = ry(P["start_pitch_deg"])
    pre = origin_from_toe(xt_pre, zt_pre, th_deg)
    piv = origin_from_toe(xt, g, th_deg)
    goal = origin_from_toe(goal_toe_x, goal_z, 0.0)
    path = Path(start_p, q0)
    path.pause(0.3)
    path.move(2.2, pre, ry(th_deg))
    path.pause(0.3)
    path.move(3.0, piv, ry(th_deg))
    path.pause(0.2)
    path.pivot(1.6, (xt, 0.0, g), (0.0, 1.0, 0.0), -th)
    path.pause(0.2)
    path.move(1.2, goal, IDENTITY)
    path.pause(0.3)
    C = {"frame": "start", "roll_deg": [-2.0, 2.0], "pitch_deg": [-20.0, 5.0],
         "yaw_deg": [-2.0, 2.0], "locked": ["y"]}

    def readme(info):
        tri = info["triangles"]
        return f"""# l_insertion_mesh: the L insertion as CAD meshes, sub-millimetre clearance

{COMMON_HEAD}
The paper's L insertion (as `l_insertion/`), made harder: an L-shaped part **L** into the
groove of a block **G**, closed at both ends, whose top opening ({fmt(Lo)} mm) is shorter than
L's {fmt(Lf)} mm foot. L must be tilted toe down, slid along its own axis until the toe is
hooked under the lip, rotated about the toe until the foot lies in the groove, and slid
home. Lateral clearance {fmt((wc - w) / 2)} mm a side, vertical {fmt(hc - h)} mm; the tilt window of
the slide is {lo_deg:.2f} to {hi_deg:.2f} degrees.

## Frames

Scene frame = G's frame: **x** along the groove, **y** across, **z** up; origin on the
groove floor (z = 0), its centre line (y = 0), at its closed left end (x = 0, also the
opening's left end). L's frame: origin at the centre of the foot's bottom face (of the
sharp-cornered profile), toe at x = +{fmt(Lf/2)}, heel and leg at x = {fmt(-Lf/2)}; a positive pitch
(rotation about +y) tips the toe down.

## G (obstacle "G", `G.stl`, {tri['G.stl']} triangles, one shell)

A block x {fmt(-W)} .. {fmt(Lc + W)}, y {fmt(-yw)} .. {fmt(yw)}, z {fmt(-B)} .. {fmt(top)} with a **groove** x 0 .. {fmt(Lc)},
y {fmt(-wc/2)} .. {fmt(wc/2)} ({fmt(wc)} wide), z 0 .. {fmt(hc)} ({fmt(hc)} high), closed at both ends by {fmt(W)} mm walls
and on both sides by {fmt(W)} mm walls, on a {fmt(B)} mm base. The groove is **open to the top**
over x 0 .. {fmt(Lo)} (the opening, {fmt(Lo)} x {fmt(wc)}) and covered over x {fmt(Lo)} .. {fmt(Lc)} by the
**lip**, {fmt(tp)} mm thick (z {fmt(hc)} .. {fmt(top)}): a hidden {fmt(a)} mm undercut. The mesh is the
boundary surface of that solid (a block with a pocket), triangulated face by face.

Drawing in words, section y = 0 seen from -y:

```
z={fmt(top)}  +------+                                   +------------+------+
         | left |   opening (open to the top)        |    lip     |right |
z={fmt(hc)}  | end  |                                   +------------+ end  |
         | wall |           groove                    hidden      | wall |
z=0    |      +-------------------------------------------------+      |
         |                      base                                    |
z={fmt(-B)}  +-----------------------------------------------------------------+
       x={fmt(-W)}   x=0                                 x={fmt(Lo)}       x={fmt(Lc)}  x={fmt(Lc + W)}
```

## L (object "L", `L.stl`, {tri['L.stl']} triangles, one shell)

An extruded profile, {fmt(w)} mm along y (y {fmt(-w/2)} .. {fmt(w/2)}). Profile in the x-z plane (sharp
corners): foot x {fmt(-Lf/2)} .. {fmt(Lf/2)}, z 0 .. {fmt(h)}; leg x {fmt(-Lf/2)} .. {fmt(-Lf/2 + t)}, z {fmt(h)} .. {fmt(h + H)}. The
convex corners are chamfered: {fmt(cs)} mm at the heel's and toe's bottom edges and the toe's top
edge, {fmt(cl)} mm at the two top edges of the leg (the inner corner is sharp). Chamfers only
remove material. Largest vertex distance from L's origin: {info['radius']['L.stl']:.2f} mm.

## Clearances

- Lateral: groove {fmt(wc)} wide, L {fmt(w)}: **{fmt((wc - w)/2)} mm a side** ({fmt(wc - w)} mm in total).
- Vertical in the hidden part and the slide home: {fmt(hc)} against the foot's {fmt(h)}: **{fmt(hc - h)} mm**
  in total ({fmt((hc - h) / 2)} mm above and below at the goal).
- The slide under the lip: the foot (its toe's sharp bottom edge ending at x {fmt(xt)}, z {fmt(g)})
  must pass above the left wall's top corner (0, {fmt(top)}) and under the lip's edge ({fmt(Lo)},
  {fmt(hc)}); free for tilts {lo_deg:.2f} .. {hi_deg:.2f} degrees. The path uses {th_deg:.3f} degrees, with
  {margin:.3f} mm vertical gap at both corners.

## Start, goal, bounds

- Start: origin {fmt_p(start_p)}, **pitched {fmt(P['start_pitch_deg'])} degrees** (toe down), above the groove
  (the toe's bottom edge {fmt(start_p[2] - 50 * math.sin(math.radians(15)) - top)} mm above G's top face).
- Goal: level, origin {fmt_p(goal)}: toe {fmt(P['end_gap'])} mm from the right end wall, foot
  {fmt(goal_z)} mm above the floor, centred across the groove.
- Bounds of L's origin: x {fmt(L_BOUNDS[0][0])} .. {fmt(L_BOUNDS[1][0])}, y {fmt(L_BOUNDS[0][1])} .. {fmt(L_BOUNDS[1][1])}, z {fmt(L_BOUNDS[0][2])} .. {fmt(L_BOUNDS[1][2])}.

## Constraints

{constraints_text(C)}
## The true path (`true_path.csv`, {info['n_true']} poses, 30 Hz)

Minimum-jerk segments with short pauses; y = 0, no roll or yaw. Verified collision-free
with the library at poses no point of L moves more than 0.01 mm between.

1. From the start, pitch to {th_deg:.3f} degrees and move until the toe's bottom edge is at x
   {fmt(xt_pre)}, z {fmt(zt_pre)} (2 mm above G's top face); origin {fmt_p(pre)}. 2.2 s.
2. Slide {fmt(run)} mm along L's own tilted axis, toe first, until the toe's bottom edge is at x
   {fmt(xt)}, z {fmt(g)} ({fmt(xt - Lo)} mm under the lip); origin {fmt_p(piv)}. 3.0 s.
3. Rotate about that edge until level; the heel comes down {fmt(P['heel_gap'])} mm right of the left
   end wall. 1.6 s.
4. Slide {fmt(goal_toe_x - xt)} mm along +x while rising to {fmt(goal_z)} mm: the goal. 1.2 s.

{demo_text('l_insertion_mesh', L_DEMO, info, "L's origin")}"""

    return emit(out_dir, dict(
        name="l_insertion_mesh", meshes={"G.stl": G, "L.stl": Lm},
        obstacles=[("G", "G.stl", (0.0, 0.0, 0.0), IDENTITY)], object=("L", "L.stl"),
        bounds_mm=L_BOUNDS, path=path, demo=L_DEMO, constraints=C, readme=readme))


# ----------------------------------------------------------------------------------
# Scene 2: tenon, rolled start
# ----------------------------------------------------------------------------------
#
# Scene frame: x along the mortises' axis (A towards B), z up; z = 0 on the base's top
# face, x = 0 on A's inner face; the axis is y = 0, z = axis_height.
# Tenon frame: origin at its centre, long axis x.

TM = dict(
    tenon_length=185.0, tenon_side=10.0, tenon_chamfer=0.5,
    hole_side=10.7,                  # 0.35 mm a side
    axis_height=30.0,
    a_thickness=3.0, a_width=40.0, a_height=60.0,
    stop_distance=30.0, stop_thickness=10.0,
    gap_ab=160.0,
    b_length=25.0, b_width=30.0, b_above=2.5, b_depth=20.0,
    base_thickness=10.0, base_margin=10.0, base_width=60.0,
    tilt_deg=5.0, level_gap=1.0, goal_depth=15.0, left_clear=6.0,
    start_roll_deg=20.0,
)
T_DEMO = dict(rate=30.0, seed=20240612, tremor_mm=0.5, tremor_deg=0.5, drift_mm=3.0,
              drift_axes=(1,), wobble_deg=2.0, lead_in_s=0.6, lead_in_mm=(0.0, 0.0, 45.0))
T_BOUNDS = ((-40.0, -40.0, 10.0), (160.0, 40.0, 120.0))


def tenon_rolled(out_dir):
    P = TM
    Lt, s, cf = P["tenon_length"], P["tenon_side"], P["tenon_chamfer"]
    hs, zh = P["hole_side"], P["axis_height"]
    ta, wa, ha = P["a_thickness"], P["a_width"], P["a_height"]
    sd, st = P["stop_distance"], P["stop_thickness"]
    D = P["gap_ab"]
    lb, wb, kb, db = P["b_length"], P["b_width"], P["b_above"], P["b_depth"]
    bt, bm, bw = P["base_thickness"], P["base_margin"], P["base_width"]
    r = hs / 2.0
    z0, z1 = zh - r, zh + r
    hb = z1 + kb
    xs1 = -ta - sd
    xs0 = xs1 - st
    base = Mesh()           # base plate with the backstop wall standing on it: one part
    grid_solid(base, [(xs0 - bm, D + lb + bm, -bw / 2, bw / 2, -bt, 0.0),
                      (xs0, xs1, -wa / 2, wa / 2, 0.0, ha)])
    A = Mesh()
    grid_solid(A, [(-ta, 0.0, -wa / 2, wa / 2, 0.0, z0), (-ta, 0.0, -wa / 2, wa / 2, z1, ha),
                   (-ta, 0.0, -wa / 2, -r, z0, z1), (-ta, 0.0, r, wa / 2, z0, z1)])
    Bm = Mesh()
    grid_solid(Bm, [(D, D + lb, -wb / 2, wb / 2, 0.0, z0), (D, D + lb, -wb / 2, wb / 2, z1, hb),
                    (D, D + lb, -wb / 2, -r, z0, z1), (D, D + lb, r, wb / 2, z0, z1),
                    (D + db, D + lb, -r, r, z0, z1)])
    sq = [(-s / 2, -s / 2), (s / 2, -s / 2), (s / 2, s / 2), (-s / 2, s / 2)]
    octo = chamfer(sq, {0: cf, 1: cf, 2: cf, 3: cf})
    tenon = Mesh()
    prism(tenon, 0, -Lt / 2, Lt / 2, [octo], [octo])

    th_deg = P["tilt_deg"]
    th = math.radians(th_deg)
    q_tilt = ry(-th_deg)
    u = (math.cos(th), 0.0, math.sin(th))
    pivot = (-ta / 2.0, 0.0, zh)
    d_level = D - P["level_gap"] - Lt / 2.0 - pivot[0]
    d_pre = Lt / 2.0 + (P["left_clear"] - pivot[0]) / math.cos(th)
    pre = vadd(pivot, tuple(c * d_pre for c in u))
    at_pivot = vadd(pivot, tuple(c * d_level for c in u))
    hover = vadd(pre, (0.0, 0.0, 30.0))
    level = (pivot[0] + d_level, 0.0, zh)
    goal = (level[0] + P["level_gap"] + P["goal_depth"], 0.0, zh)
    start_p = (70.0, 0.0, 100.0)
    q0 = rx(P["start_roll_deg"])
    path = Path(start_p, q0)
    path.pause(0.3)
    path.move(2.2, hover, q_tilt)
    path.pause(0.2)
    path.move(1.2, pre, q_tilt)
    path.pause(0.3)
    path.move(1.8, at_pivot, q_tilt)
    path.pause(0.2)
    path.pivot(1.4, pivot, (0.0, 1.0, 0.0), th)
    path.pause(0.2)
    path.move(1.2, goal, IDENTITY)
    path.pause(0.3)

    def in_hole(x):
        return (hs - s / math.cos(x) - ta * math.tan(x)) / 2.0

    def over_b(x):
        return zh + (D - pivot[0]) * math.tan(x) - s / 2.0 / math.cos(x) - hb
    lo_deg = math.degrees(bisect(over_b, 0.0, 0.5))
    hi_deg = math.degrees(bisect(in_hole, 0.0, 0.5))
    C = {"frame": "start", "roll_deg": [-30.0, 10.0], "pitch_deg": [-15.0, 15.0],
         "yaw_deg": [-15.0, 15.0], "locked": []}

    def readme(info):
        tri = info["triangles"]
        return f"""# tenon_rolled: the tenon insertion as CAD meshes, rolled start

{COMMON_HEAD}
The paper's tenon insertion (as `tenon_insertion/`), made harder: a **tenon** longer than
the gap between two mortises must go deep through **mortise A** at a tilt (its B end
passing above **mortise B**), be rotated level about A's mortise and slid back into B's
blind mortise. Clearance {fmt((hs - s) / 2)} mm a side; the start is **rolled {fmt(P['start_roll_deg'])} degrees**
about the tenon's long axis, so the roll must be undone before threading.

## Frames

Scene frame: **x** along the mortises' common axis (A towards B), **y** across, **z** up;
z = 0 on the base's top face, x = 0 on A's inner face; the axis is y = 0, z = {fmt(zh)}.
Tenon frame: origin at its centre, long axis x; a negative pitch lifts the +x (B) end.

## Obstacles

- **base** (`base.stl`, {tri['base.stl']} triangles, one shell): a plate x {fmt(xs0 - bm)} .. {fmt(D + lb + bm)}, y {fmt(-bw/2)} .. {fmt(bw/2)},
  z {fmt(-bt)} .. 0, with the **backstop** wall standing on it, x {fmt(xs0)} .. {fmt(xs1)}, y {fmt(-wa/2)} .. {fmt(wa/2)},
  z 0 .. {fmt(ha)} ({fmt(sd)} mm behind A's back face: room for the tenon's end, not for the tenon).
- **mortise_a** (`mortise_a.stl`, {tri['mortise_a.stl']} triangles, one shell of genus 1): a board x {fmt(-ta)} .. 0,
  y {fmt(-wa/2)} .. {fmt(wa/2)}, z 0 .. {fmt(ha)} with a square through-mortise {fmt(hs)} x {fmt(hs)} (y {fmt(-r)} .. {fmt(r)},
  z {fmt(z0)} .. {fmt(z1)}).
- **mortise_b** (`mortise_b.stl`, {tri['mortise_b.stl']} triangles, one shell): a block x {fmt(D)} .. {fmt(D + lb)}, y {fmt(-wb/2)} .. {fmt(wb/2)},
  z 0 .. {fmt(hb)} with a blind mortise {fmt(hs)} x {fmt(hs)}, {fmt(db)} deep (x {fmt(D)} .. {fmt(D + db)}); {fmt(kb)} mm of
  material above it.

Drawing in words, section y = 0 seen from -y:

```
z={fmt(ha)}  +--+          +-+
         |  | pocket   | | mortise A (board, through)               mortise B (block)
z={fmt(hb)}   |  |          | |                                         +--------+
z={fmt(z1)}   |  |          +-+  . . . . . . axis z={fmt(zh)} . . . . . . . . .  +---+    |
z={fmt(z0)}   |  |          +-+                                         +---+    |
z=0     +--+----------+-+-----------------------------------------+--------+--
         base                                                              --+
       x={fmt(xs0)} {fmt(xs1)}     {fmt(-ta)} 0                                      {fmt(D)} {fmt(D + db)} {fmt(D + lb)}
```

## Tenon (object "tenon", `tenon.stl`, {tri['tenon.stl']} triangles, one shell)

A bar {fmt(Lt)} long (x {fmt(-Lt/2)} .. {fmt(Lt/2)}) of {fmt(s)} x {fmt(s)} section whose four long edges are
chamfered {fmt(cf)} mm (an extruded octagon). Largest vertex distance from its centre:
{info['radius']['tenon.stl']:.2f} mm.

## Clearances

- Both mortises {fmt(hs)} x {fmt(hs)} against {fmt(s)} x {fmt(s)}: **{fmt((hs - s)/2)} mm a side** when centred.
- Threading A's {fmt(ta)} mm board: free for tilts up to {hi_deg:.2f} degrees (tenon touching the
  mortise's top and bottom edges); passing above B with the axis through the middle of A's
  mortise needs at least {lo_deg:.2f} degrees. The path uses {fmt(th_deg)} degrees: {in_hole(th):.3f} mm vertical
  slack a side in A, {over_b(th):.2f} mm above B's corner.
- Level on the axis, the tenon is trapped: its centre can only be in {fmt(xs1 + Lt/2)} .. {fmt(D + db - Lt/2)} (backstop,
  B's mortise bottom).

## Start, goal, bounds

- Start: centre {fmt_p(start_p)}, **rolled {fmt(P['start_roll_deg'])} degrees** about x, above everything.
- Goal: level on the axis, centre {fmt_p(goal)}: through A (A end at x {fmt(goal[0] - Lt/2)}), {fmt(P['goal_depth'])} mm
  deep in B.
- Bounds of the centre: x {fmt(T_BOUNDS[0][0])} .. {fmt(T_BOUNDS[1][0])}, y {fmt(T_BOUNDS[0][1])} .. {fmt(T_BOUNDS[1][1])}, z {fmt(T_BOUNDS[0][2])} .. {fmt(T_BOUNDS[1][2])}.

## Constraints

{constraints_text(C)}
## The true path (`true_path.csv`, {info['n_true']} poses, 30 Hz)

Minimum-jerk segments with pauses; verified collision-free with the library at poses no
point of the tenon moves more than 0.01 mm between.

1. Unroll, tilt the B end up {fmt(th_deg)} degrees and move over the gap to {fmt_p(hover)}. 2.2 s.
2. Down {fmt(hover[2] - pre[2])} mm to {fmt_p(pre)}: the axis through the middle of A's mortise. 1.2 s.
3. Slide along the tilted axis, A end first, {fmt(d_pre - d_level)} mm through A's mortise, to {fmt_p(at_pivot)}. 1.8 s.
4. Rotate level about the middle of A's mortise {fmt_p(pivot)}. 1.4 s.
5. Slide {fmt(P['level_gap'] + P['goal_depth'])} mm along +x into B: the goal. 1.2 s.

{demo_text('tenon_rolled', T_DEMO, info, "the tenon's centre")}"""

    return emit(out_dir, dict(
        name="tenon_rolled",
        meshes={"base.stl": base, "mortise_a.stl": A, "mortise_b.stl": Bm, "tenon.stl": tenon},
        obstacles=[("base", "base.stl", (0.0, 0.0, 0.0), IDENTITY),
                   ("mortise_a", "mortise_a.stl", (0.0, 0.0, 0.0), IDENTITY),
                   ("mortise_b", "mortise_b.stl", (0.0, 0.0, 0.0), IDENTITY)],
        object=("tenon", "tenon.stl"), bounds_mm=T_BOUNDS, path=path, demo=T_DEMO,
        constraints=C, readme=readme))


# ----------------------------------------------------------------------------------
# Scene 3: twisted puzzle
# ----------------------------------------------------------------------------------
#
# Scene frame: x along the common axis of the two plates' holes, z up; x = 0 on plate A's
# front face; the axis is y = 0, z = 0.
# Key frame: origin on the bar's axis at the blade's back face; the bar runs to -x, the
# blade spans y.

PZ = dict(
    bar_radius=4.0, sides=24, bar_length=75.0,
    blade_half_span=14.0, blade_half_thickness=2.0, blade_length=10.0,
    clearance=0.5,
    plate_thickness=6.0, plate_half=30.0, gap=11.0,       # gap = blade length + 2 * 0.5
    stop_gap=16.0, stop_thickness=6.0, chamfer=1.0,
    base_thickness=10.0,
)
P_DEMO = dict(rate=10.0, seed=20240613, tremor_mm=1.0, tremor_deg=1.0, drift_mm=3.0,
              drift_axes=(1, 2), wobble_deg=2.0, lead_out_s=1.0, lead_out_mm=(-45.0, 0.0, 10.0))
P_BOUNDS = ((-60.0, -25.0, -25.0), (50.0, 25.0, 25.0))


def twisted_puzzle(out_dir):
    P = PZ
    rb, n, lbar = P["bar_radius"], P["sides"], P["bar_length"]
    sy, sz, lbl = P["blade_half_span"], P["blade_half_thickness"], P["blade_length"]
    c = P["clearance"]
    tpl, ph, gap = P["plate_thickness"], P["plate_half"], P["gap"]
    cf = P["chamfer"]
    # the key: bar (24-gon of circumradius rb) x -lbar .. 0, bar + blade x 0 .. lbl
    union, bar = circle_with_slot(rb, n, sy, sz)
    key = Mesh()
    X = lambda p, x: (x, p[0], p[1])     # (y, z) profile point at x  # noqa: E731
    key.face([X(p, -lbar) for p in bar], (-1.0, 0.0, 0.0))
    key.face([X(p, lbl) for p in union], (1.0, 0.0, 0.0))
    # step face at x = 0: the two lobes of the blade outside the bar
    for side in (1, -1):
        lobe = [p for p in bar if abs(p[1]) < sz - 1e-12 and p[0] * side > 0]
        lobe.sort(key=lambda p: p[1] * side)        # +y side: z rising; -y side: z falling
        ends = [p for p in bar if abs(abs(p[1]) - sz) <= 1e-12 and p[0] * side > 0]
        ends.sort(key=lambda p: p[1] * side)
        poly = [ends[0]] + lobe + [ends[1], (side * sy, side * sz), (side * sy, -side * sz)]
        key.face([X(p, 0.0) for p in poly], (-1.0, 0.0, 0.0))
    for loop, x0, x1 in ((bar, -lbar, 0.0), (union, 0.0, lbl)):
        for i in range(len(loop)):
            a, b = loop[i - 1], loop[i]
            nrm = (0.0, b[1] - a[1], -(b[0] - a[0]))
            key.face([X(a, x0), X(b, x0), X(b, x1), X(a, x1)], nrm)
    # the plate: a square with a keyhole (the union outline grown by the clearance)
    hole, _ = circle_with_slot((rb + c) / math.cos(math.pi / n), n, sy + c, sz + c)
    # the plate's face split along z = 0 into two simple polygons
    outer = [(-ph, -ph), (ph, -ph), (ph, ph), (-ph, ph)]
    outer = chamfer(outer, {0: cf, 1: cf, 2: cf, 3: cf})
    ys = sy + c
    halves = []
    for side in (1, -1):
        arc = [p for p in hole if p[1] * side > 1e-12]
        arc.sort(key=lambda p: side * p[0])         # upper half: from -y to +y
        rim = [p for p in outer if p[1] * side > 0]
        rim.sort(key=lambda p: -side * p[0])        # upper half: from +y to -y
        poly = [(side * ys, 0.0), (side * ph, 0.0)] + rim + [(-side * ph, 0.0),
                                                               (-side * ys, 0.0)] + arc
        halves.append(poly)
    plate = Mesh()
    Xp = lambda p, x: (x, p[0], p[1])    # noqa: E731
    # insert the cut points (+-ys, 0) into the hole loop and (+-ph, 0) into the outer loop
    def with_cuts(loop, pts):
        out = []
        for i in range(len(loop)):
            a, b = loop[i], loop[(i + 1) % len(loop)]
            out.append(a)
            for q in pts:
                if abs(a[0] - q[0]) < 1e-12 and abs(b[0] - q[0]) < 1e-12 and \
                        min(a[1], b[1]) < q[1] < max(a[1], b[1]):
                    out.append(q)
        return out
    hole_loop = with_cuts(hole, [(ys, 0.0), (-ys, 0.0)])
    outer_loop = with_cuts(outer, [(ph, 0.0), (-ph, 0.0)])
    for poly in halves:
        plate.face([Xp(p, tpl) for p in poly], (1.0, 0.0, 0.0))
        plate.face([Xp(p, 0.0) for p in poly], (-1.0, 0.0, 0.0))
    for loop, sgn in ((outer_loop, 1.0), (hole_loop, -1.0)):
        for i in range(len(loop)):
            a, b = loop[i - 1], loop[i]
            nrm = (0.0, sgn * (b[1] - a[1]), -sgn * (b[0] - a[0]))
            plate.face([Xp(a, 0.0), Xp(b, 0.0), Xp(b, tpl), Xp(a, tpl)], nrm)
    xb = tpl + gap                      # plate B's front face
    xs = xb + tpl + P["stop_gap"]       # the stop's front face
    xe = xs + P["stop_thickness"]
    bt = P["base_thickness"]
    # base: a slab under both plates and the stop, top edges chamfered (extruded along y)
    base = Mesh()
    bx0, bx1 = -15.0, xe + 5.0
    # profile in (u, v) = (z, x), counter-clockwise; the top corners chamfered
    prof = chamfer([(-ph - bt, bx0), (-ph, bx0), (-ph, bx1), (-ph - bt, bx1)], {1: cf, 2: cf})
    prism(base, 1, -ph - 10.0, ph + 10.0, [prof], [prof])
    stop = Mesh()
    sprof = chamfer([(-ph, xs), (ph, xs), (ph, xe), (-ph, xe)], {1: cf, 2: cf})
    prism(stop, 1, -ph, ph, [sprof], [sprof])

    x_start = xb + tpl + 3.0            # blade 3 mm beyond plate B
    x_gap = tpl + c                     # blade centred in the gap
    x_goal = -30.0
    q_start = rx(90.0)
    path = Path((x_start, 0.0, 0.0), q_start)
    path.pause(0.4)
    path.move(2.0, (x_gap, 0.0, 0.0), q_start)       # pull back through plate B
    path.pause(0.3)
    path.move(2.0, (x_gap, 0.0, 0.0), IDENTITY)      # turn 90 degrees in the gap
    path.pause(0.3)
    path.move(2.4, (x_goal, 0.0, 0.0), IDENTITY)     # pull out through plate A
    path.pause(0.4)
    C = {"frame": "start", "roll_deg": [-120.0, 30.0], "pitch_deg": [-30.0, 30.0],
         "yaw_deg": [-30.0, 30.0], "locked": []}

    def readme(info):
        tri = info["triangles"]
        return f"""# twisted_puzzle: a key through two turned keyhole plates

{COMMON_HEAD}
A disentangling puzzle in the spirit of the alpha puzzle. A **key** (a round bar with a
flat blade across its front end) is threaded through two parallel plates, **plate_a** and
**plate_b**, each with a keyhole: a round hole for the bar plus a slot for the blade. The
slot of plate B is turned 90 degrees about the common axis relative to plate A's, and a
**stop** behind plate B keeps the key from leaving forwards. To get the key out, pull it
back until the blade is in the {fmt(gap)} mm gap between the plates (only {fmt(2 * c)} mm longer
than the blade), turn it 90 degrees about its own axis there (the bar turning in plate
A's round hole), and pull it out through plate A's slot. Clearance {fmt(c)} mm everywhere;
the bar, always in one or two holes, fixes y, z, pitch and yaw to within a fraction of a
millimetre and degree while x and roll must be coordinated.

## Frames

Scene frame: **x** along the holes' common axis (y = 0, z = 0), from plate A towards
plate B; z up; x = 0 on plate A's front face. Key frame: origin on the bar's axis at the
blade's back face, bar towards -x, blade spanning y.

## Obstacles (one shell each)

- **plate_a** (`plate.stl`, {tri['plate.stl']} triangles, genus 1): a plate x 0 .. {fmt(tpl)}, y and z {fmt(-ph)} .. {fmt(ph)}
  (its four edges along x chamfered {fmt(cf)} mm) with a keyhole: a 24-gon hole of inradius
  {fmt(rb + c)} (the bar's circumradius {fmt(rb)} + {fmt(c)}) united with a slot y {fmt(-(sy + c))} .. {fmt(sy + c)}, z {fmt(-(sz + c))} .. {fmt(sz + c)}.
  Identity pose.
- **plate_b**: the same mesh, pose x = {fmt(xb)} and rotated 90 degrees about x: its slot spans z.
- **stop** (`stop.stl`, {tri['stop.stl']} triangles): a wall x {fmt(xs)} .. {fmt(xe)}, y and z {fmt(-ph)} .. {fmt(ph)}, top
  edges chamfered {fmt(cf)} mm, {fmt(P['stop_gap'])} mm behind plate B.
- **base** (`base.stl`, {tri['base.stl']} triangles): a slab x {fmt(bx0)} .. {fmt(bx1)}, y {fmt(-ph - 10)} .. {fmt(ph + 10)}, z {fmt(-ph - bt)} .. {fmt(-ph)}
  under the plates and the stop, top edges chamfered {fmt(cf)} mm.

Drawing in words, section y = 0 seen from -y (the key at the start; plate A's slot is
horizontal, so this section cuts plate A at its round hole only):

```
            plate A        plate B            stop
z={fmt(ph)}       +--+           +--+               +--+
            |  |           |  |               |  |
z={fmt(sy + c)}     |  |           |  +    blade      |  |
            |  |           |  |  +----+       |  |
z=0  =======|==|===========|==|==|key |       |  |      (bar along the axis)
            |  |           |  |  +----+       |  |
            |  |           |  +               |  |
z={fmt(-ph)}      +--+-----------+--+---------------+--+
                            base
          x=0 {fmt(tpl)}         {fmt(xb)} {fmt(xb + tpl)}           {fmt(xs)} {fmt(xe)}
```

## Key (object "key", `key.stl`, {tri['key.stl']} triangles, one shell)

A bar, a regular 24-gon of circumradius {fmt(rb)} (x {fmt(-lbar)} .. {fmt(lbl)}), and a blade x 0 .. {fmt(lbl)},
y {fmt(-sy)} .. {fmt(sy)}, z {fmt(-sz)} .. {fmt(sz)}, merged into one shell (the front face is the outline of
their union; at x = 0 the blade's two lobes outside the bar face backwards). Largest vertex
distance from the key's origin: {info['radius']['key.stl']:.2f} mm.

## Clearances

- Bar in the round holes: {fmt(c)} mm radially (hole inradius {fmt(rb + c)}, bar circumradius {fmt(rb)}).
- Blade in the slots: {fmt(c)} mm a side in width ({fmt(2 * (sy + c))} against {fmt(2 * sy)}) and thickness ({fmt(2 * (sz + c))} against {fmt(2 * sz)}).
- Blade in the gap: {fmt(c)} mm in front and behind ({fmt(gap)} against {fmt(lbl)}): the turn is free only
  with the blade wholly in the gap.

## Start, goal, bounds

- Start (entangled): origin {fmt_p((x_start, 0, 0))}, rolled 90 degrees (blade along z): the blade
  3 mm behind plate B, the bar through both plates.
- Goal (free): origin {fmt_p((x_goal, 0, 0))}, identity: the blade {fmt(-x_goal - lbl)} mm in front of plate A.
- Bounds of the key's origin: x {fmt(P_BOUNDS[0][0])} .. {fmt(P_BOUNDS[1][0])}, y {fmt(P_BOUNDS[0][1])} .. {fmt(P_BOUNDS[1][1])}, z {fmt(P_BOUNDS[0][2])} .. {fmt(P_BOUNDS[1][2])}.

## Constraints

{constraints_text(C)}
## The true path (`true_path.csv`, {info['n_true']} poses, 30 Hz)

Verified collision-free with the library at poses no point of the key moves more than
0.01 mm between.

1. Pull back {fmt(x_start - x_gap)} mm along -x: the blade through plate B's slot into the gap. 2.0 s.
2. Turn -90 degrees about the key's own axis (roll), the blade centred in the gap. 2.0 s.
3. Pull back {fmt(x_gap - x_goal)} mm along -x through plate A's slot: the goal. 2.4 s.

{demo_text('twisted_puzzle', P_DEMO, info, "the key's origin", "A rougher demonstration than the others: twice the tremor and a third of the rate.")}"""

    return emit(out_dir, dict(
        name="twisted_puzzle",
        meshes={"plate.stl": plate, "stop.stl": stop, "base.stl": base, "key.stl": key},
        obstacles=[("plate_a", "plate.stl", (0.0, 0.0, 0.0), IDENTITY),
                   ("plate_b", "plate.stl", (xb, 0.0, 0.0), rx(90.0)),
                   ("stop", "stop.stl", (0.0, 0.0, 0.0), IDENTITY),
                   ("base", "base.stl", (0.0, 0.0, 0.0), IDENTITY)],
        object=("key", "key.stl"), bounds_mm=P_BOUNDS, path=path, demo=P_DEMO,
        constraints=C, readme=readme))


SCENES = (l_insertion_mesh, tenon_rolled, twisted_puzzle)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "examples", "scenes"))
    args = ap.parse_args()
    out = os.path.normpath(args.out)
    for f in SCENES:
        n, m = f(out)
        print("%s: %d true-path poses, %d demo poses -> %s" %
              (f.__name__, n, m, os.path.join(out, f.__name__)))


if __name__ == "__main__":
    main()
