#!/usr/bin/env python3
"""Generates demoplan's own benchmark scenes under examples/scenes/.

For each scene this writes, into examples/scenes/<name>/:
  *.stl          binary STL meshes (metres), each a union of closed box meshes
  scene.json     the scene in the JSON form of DESIGN.md ("units": "m")
  true_path.csv  a collision-free path from start to goal, 30 Hz, t,x,y,z,qw,qx,qy,qz
  demo.csv       the same path with hand tremor added: a captured-like demonstration
  README.md      every dimension, the drawing in words, the path and the tremor model

The three scenes (dimensions in mm in this file, written in metres):
  l_insertion      the paper's L insertion (Fig. 1-3): an L into a closed groove whose
                   top opening is shorter than L's foot
  tenon_insertion  the paper's tenon insertion: through one mortise at a tilt, rotate
                   level, slide back into the second mortise
  offset_peg       a square peg down through a hole, across a closed flat cavity and
                   down into a socket offset from the hole (a crank-shaped corridor)

Everything is deterministic: pure Python (no numpy), the tremor comes from a SplitMix64
generator with a fixed seed per scene, and numbers are written with fixed formats.
Running the script twice gives byte-identical files.

Usage: scripts/make_scenes.py [--out DIR]   (default: <repo>/examples/scenes)
"""

import argparse
import json
import math
import os
import struct
import textwrap

RATE_HZ = 30.0
MM = 0.001  # metres per millimetre

# ----------------------------------------------------------------------------------
# Small vector and quaternion helpers (quaternions are (w, x, y, z) tuples)
# ----------------------------------------------------------------------------------


def vadd(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def vsub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def vscale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def vlerp(a, b, s):
    return (a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s, a[2] + (b[2] - a[2]) * s)


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def qnormalize(q):
    n = math.sqrt(sum(c * c for c in q))
    q = tuple(c / n for c in q)
    return q if q[0] >= 0.0 else tuple(-c for c in q)


def qaxis(axis, angle):
    """Rotation of `angle` rad about the unit vector `axis`."""
    s = math.sin(0.5 * angle)
    return (math.cos(0.5 * angle), axis[0] * s, axis[1] * s, axis[2] * s)


def qexp(w):
    """Quaternion of the rotation vector w (rad)."""
    angle = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    if angle < 1e-15:
        return (1.0, 0.5 * w[0], 0.5 * w[1], 0.5 * w[2])
    return qaxis(vscale(w, 1.0 / angle), angle)


def qrotate(q, v):
    r = qmul(qmul(q, (0.0, v[0], v[1], v[2])), qconj(q))
    return (r[1], r[2], r[3])


def qslerp(a, b, s):
    d = sum(x * y for x, y in zip(a, b))
    if d < 0.0:
        b = tuple(-c for c in b)
        d = -d
    if d > 0.9999999999:
        return qnormalize(tuple(x + (y - x) * s for x, y in zip(a, b)))
    th = math.acos(d)
    sa = math.sin((1.0 - s) * th) / math.sin(th)
    sb = math.sin(s * th) / math.sin(th)
    return qnormalize(tuple(sa * x + sb * y for x, y in zip(a, b)))


def pitch(angle):
    """Rotation about +y. A positive angle tips the object's +x end downwards."""
    return qaxis((0.0, 1.0, 0.0), angle)


IDENTITY = (1.0, 0.0, 0.0, 0.0)

# ----------------------------------------------------------------------------------
# Meshes: unions of axis-aligned boxes, written as binary STL
# ----------------------------------------------------------------------------------


def box(x0, x1, y0, y1, z0, z1):
    assert x0 < x1 and y0 < y1 and z0 < z1, (x0, x1, y0, y1, z0, z1)
    return (x0, x1, y0, y1, z0, z1)


def box_triangles(b):
    """12 outward-facing triangles of a closed box."""
    x0, x1, y0, y1, z0, z1 = b
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    faces = [((0, 0, -1), (0, 2, 1)), ((0, 0, -1), (0, 3, 2)),
             ((0, 0, 1), (4, 5, 6)), ((0, 0, 1), (4, 6, 7)),
             ((0, -1, 0), (0, 1, 5)), ((0, -1, 0), (0, 5, 4)),
             ((0, 1, 0), (3, 7, 6)), ((0, 1, 0), (3, 6, 2)),
             ((-1, 0, 0), (0, 4, 7)), ((-1, 0, 0), (0, 7, 3)),
             ((1, 0, 0), (1, 2, 6)), ((1, 0, 0), (1, 6, 5))]
    return [(n, v[i], v[j], v[k]) for n, (i, j, k) in faces]


def write_stl(path, boxes_mm, title):
    tris = []
    for b in boxes_mm:
        tris.extend(box_triangles(b))
    header = ("demoplan scene mesh: " + title + " (metres, union of boxes)").encode("ascii")
    data = bytearray(header[:80].ljust(80, b" "))
    data += struct.pack("<I", len(tris))
    for n, a, b, c in tris:
        data += struct.pack("<3f", *n)
        for p in (a, b, c):
            data += struct.pack("<3f", *(coord * MM for coord in p))
        data += struct.pack("<H", 0)
    with open(path, "wb") as f:
        f.write(bytes(data))
    return len(tris)


# ----------------------------------------------------------------------------------
# Paths: segments with minimum-jerk timing, sampled at 30 Hz
# ----------------------------------------------------------------------------------


def min_jerk(u):
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


class Path:
    """A sequence of motion segments of the object's pose (position in mm, quaternion)."""

    def __init__(self, p, q):
        self.segments = []  # (duration s, function of s in [0, 1] -> (p, q))
        self.p, self.q = p, qnormalize(q)

    def pause(self, duration):
        p, q = self.p, self.q
        self.segments.append((duration, lambda s: (p, q)))

    def move(self, duration, p1, q1):
        """Straight line for the origin, slerp for the orientation."""
        p0, q0, q1 = self.p, self.q, qnormalize(q1)
        self.segments.append((duration, lambda s: (vlerp(p0, p1, s), qslerp(q0, q1, s))))
        self.p, self.q = p1, q1

    def pivot(self, duration, centre, axis, angle):
        """Rotation by `angle` about the world line through `centre` along `axis`."""
        p0, q0 = self.p, self.q

        def at(s):
            r = qaxis(axis, angle * s)
            return vadd(centre, qrotate(r, vsub(p0, centre))), qnormalize(qmul(r, q0))

        self.segments.append((duration, at))
        self.p, self.q = at(1.0)

    def sample(self):
        total = sum(d for d, _ in self.segments)
        n = int(round(total * RATE_HZ)) + 1
        out = []
        for k in range(n):
            t = k / RATE_HZ
            acc = 0.0
            for i, (d, f) in enumerate(self.segments):
                if t <= acc + d + 1e-12 or i == len(self.segments) - 1:
                    u = min(1.0, max(0.0, (t - acc) / d))
                    p, q = f(min_jerk(u))
                    break
                acc += d
            out.append((t, p, qnormalize(q)))
        return out


# ----------------------------------------------------------------------------------
# Hand tremor: seeded, first-order low-pass Gaussian noise of exact RMS per axis
# ----------------------------------------------------------------------------------


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFFFFFFFFFF

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
        return z ^ (z >> 31)

    def uniform(self):
        """Uniform in (0, 1), 53 random bits."""
        return ((self.next_u64() >> 11) + 0.5) / 9007199254740992.0

    def gauss(self):
        """Standard normal by Box-Muller (one value per call, the sine one dropped)."""
        u1, u2 = self.uniform(), self.uniform()
        return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


TREMOR_CORRELATION = 0.5  # correlation of consecutive samples of each noise channel


def tremor_channel(rng, n, rms):
    """e_k = rho e_(k-1) + sqrt(1 - rho^2) w_k, then scaled so that its RMS is exactly rms."""
    rho = TREMOR_CORRELATION
    e = [rng.gauss()]
    for _ in range(n - 1):
        e.append(rho * e[-1] + math.sqrt(1.0 - rho * rho) * rng.gauss())
    r = math.sqrt(sum(x * x for x in e) / n)
    return [x * rms / r for x in e]


def add_tremor(samples, seed, pos_rms_mm, rot_rms_deg):
    rng = SplitMix64(seed)
    n = len(samples)
    dp = [tremor_channel(rng, n, pos_rms_mm) for _ in range(3)]
    dw = [tremor_channel(rng, n, math.radians(rot_rms_deg)) for _ in range(3)]
    out = []
    for k, (t, p, q) in enumerate(samples):
        p2 = (p[0] + dp[0][k], p[1] + dp[1][k], p[2] + dp[2][k])
        q2 = qnormalize(qmul(qexp((dw[0][k], dw[1][k], dw[2][k])), q))
        out.append((t, p2, q2))
    return out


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


def r9(x):
    """Rounds to 1e-9 for the JSON so that the text stays short and exact."""
    v = round(x, 9)
    return 0.0 if v == 0.0 else v


def pose_json(p_mm, q):
    q = qnormalize(q)
    return {"xyz": [r9(c * MM) for c in p_mm], "quat_wxyz": [r9(c) for c in q]}


def write_scene_json(path, obstacles, obj, start, goal, bounds_mm):
    doc = {
        "units": "m",
        "obstacles": [{"name": name, "mesh": mesh, "pose": pose_json(p, q)}
                      for name, mesh, p, q in obstacles],
        "object": {"name": obj[0], "mesh": obj[1]},
        "start": pose_json(*start),
        "goal": pose_json(*goal),
        "bounds": {"min": [r9(c * MM) for c in bounds_mm[0]],
                   "max": [r9(c * MM) for c in bounds_mm[1]]},
    }
    with open(path, "w", newline="\n") as f:
        f.write(json_text(doc) + "\n")


def json_text(v, indent=0):
    """JSON with objects one key a line and lists of numbers on one line."""
    pad = "  " * (indent + 1)
    if isinstance(v, dict):
        items = [pad + json.dumps(k) + ": " + json_text(x, indent + 1) for k, x in v.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * indent + "}"
    if isinstance(v, list) and all(isinstance(x, (int, float)) for x in v):
        return "[" + ", ".join(json.dumps(x) for x in v) + "]"
    if isinstance(v, list):
        return "[\n" + ",\n".join(pad + json_text(x, indent + 1) for x in v) + "\n" + \
            "  " * indent + "]"
    return json.dumps(v)


def emit(out_dir, name, meshes, obstacles, obj, bounds_mm, path, seed, pos_rms, rot_rms,
         readme):
    d = os.path.join(out_dir, name)
    os.makedirs(d, exist_ok=True)
    counts = {}
    for fname, boxes_mm in meshes.items():
        counts[fname] = write_stl(os.path.join(d, fname), boxes_mm, name + "/" + fname)
    true = path.sample()
    start = (true[0][1], true[0][2])
    goal = (true[-1][1], true[-1][2])
    write_scene_json(os.path.join(d, "scene.json"), obstacles, obj, start, goal, bounds_mm)
    write_csv(os.path.join(d, "true_path.csv"), true,
              ["%s: collision-free path from start to goal, %d poses at %g Hz" %
               (name, len(true), RATE_HZ),
               "object pose in the scene frame; metres, unit quaternion wxyz",
               "generated by scripts/make_scenes.py"])
    demo = add_tremor(true, seed, pos_rms, rot_rms)
    write_csv(os.path.join(d, "demo.csv"), demo,
              ["%s: simulated captured demonstration, %d poses at %g Hz" %
               (name, len(demo), RATE_HZ),
               "true_path.csv plus hand tremor: per-axis RMS %g mm in x, y, z and %g deg"
               " per world-frame rotation-vector component; seed %d" %
               (pos_rms, rot_rms, seed),
               "generated by scripts/make_scenes.py"])
    with open(os.path.join(d, "README.md"), "w", newline="\n") as f:
        f.write(readme(counts, len(true)))
    return len(true)


def bisect(f, lo, hi, iterations=100):
    """Root of f on [lo, hi] (f(lo) and f(hi) of opposite signs)."""
    flo = f(lo)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0.0) == (flo > 0.0):
            lo, flo = mid, f(mid)
        else:
            hi = mid
    return 0.5 * (lo + hi)


def fmt(v):
    """Short text of a millimetre value: up to 3 decimals, no trailing zeros."""
    text = "%.3f" % v
    text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def fmt_p(p):
    return "(" + ", ".join(fmt(c) for c in p) + ")"


class Canvas:
    """A character grid for the section drawings in the READMEs (not to scale)."""

    def __init__(self, rows, cols):
        self.g = [[" "] * cols for _ in range(rows)]

    def put(self, r, c, ch):
        cur = self.g[r][c]
        if (cur == "-" and ch == "|") or (cur == "|" and ch == "-") or cur == "+":
            ch = "+"
        self.g[r][c] = ch

    def h(self, r, c0, c1):
        for c in range(c0, c1 + 1):
            self.put(r, c, "+" if c in (c0, c1) else "-")

    def v(self, c, r0, r1):
        for r in range(r0, r1 + 1):
            self.put(r, c, "+" if r in (r0, r1) else "|")

    def text(self, r, c, s):
        for i, ch in enumerate(s):
            self.g[r][c + i] = ch

    def render(self):
        return "\n".join("".join(row).rstrip() for row in self.g)


def l_drawing(W, Lo, Lc, hc, top, B):
    c = Canvas(12, 80)
    cl, cw, co, ch, cr = 10, 16, 52, 66, 72          # x = -W, 0, Lo, Lc, Lc + W
    rt, rl, rf, rb = 1, 3, 6, 8                      # z = top, hc, 0, -B
    for r, z in ((rt, top), (rl, hc), (rf, 0.0), (rb, -B)):
        c.text(r, 0, "z=" + fmt(z))
    c.h(rt, cl, cw); c.h(rt, co, cr)                  # top faces
    c.v(cl, rt, rb); c.v(cr, rt, rb)                  # outside faces
    c.v(cw, rt, rf)                                   # left end wall's inner face
    c.v(co, rt, rl)                                   # lip's edge
    c.h(rl, co, ch)                                   # lip's underside
    c.v(ch, rl, rf)                                   # right end wall's inner face
    c.h(rf, cw, ch)                                   # groove floor
    c.h(rb, cl, cr)                                   # bottom
    c.text(rt + 1, cl + 1, "left"); c.text(rt + 2, cl + 1, "end"); c.text(rt + 3, cl + 1, "wall")
    c.text(rt + 1, cw + 10, "opening, open to the top")
    c.text(rt + 1, co + 5, "lip")
    c.text(rt + 1, ch + 1, "right"); c.text(rt + 2, ch + 2, "end"); c.text(rt + 3, ch + 1, "wall")
    c.text(rl + 1, cw + 14, "groove")
    c.text(rl + 1, co + 2, "hidden")
    c.text(rf + 1, cw + 20, "base")
    c.text(rb + 1, cl - 2, "x=" + fmt(-W)); c.text(rb + 1, cw, "x=0")
    c.text(rb + 1, co - 2, "x=" + fmt(Lo)); c.text(rb + 2, ch - 3, "x=" + fmt(Lc))
    c.text(rb + 1, cr - 2, "x=" + fmt(Lc + W))
    return c.render()


def tenon_drawing(xs0, xs1, ta, D, lb, db, ha, hb, z0, z1, zh, bt):
    c = Canvas(15, 84)
    cb0, cb1, ca0, ca1, cm0, cmd, cm1 = 12, 16, 26, 28, 66, 73, 76  # x positions
    cs0, cs1 = 8, 80                                                   # base ends
    rA, rB, r1, ra, r0, rf, rbot = 1, 5, 6, 7, 8, 11, 12               # z = ha, hb, z1, zh, z0, 0, -bt
    for r, z in ((rA, ha), (rB, hb), (r1, z1), (ra, zh), (r0, z0), (rf, 0.0), (rbot, -bt)):
        c.text(r, 0, "z=" + fmt(z))
    c.h(rA, cb0, cb1); c.v(cb0, rA, rf); c.v(cb1, rA, rf)           # backstop
    c.h(rA, ca0, ca1); c.v(ca0, rA, r1); c.v(ca1, rA, r1)           # A above the mortise
    c.v(ca0, r0, rf); c.v(ca1, r0, rf); c.h(r1, ca0, ca1); c.h(r0, ca0, ca1)  # A below
    c.h(rB, cm0, cm1); c.v(cm0, rB, r1); c.v(cm0, r0, rf); c.v(cm1, rB, rf)   # B
    c.h(r1, cm0, cmd); c.h(r0, cm0, cmd); c.v(cmd, r1, r0)                    # B's mortise
    c.h(rf, cs0, cs1); c.h(rbot, cs0, cs1); c.v(cs0, rf, rbot); c.v(cs1, rf, rbot)  # base
    for col in range(ca1 + 2, cm0 - 1, 2):
        c.text(ra, col, ".")
    c.text(rA + 2, cb1 + 2, "pocket")
    c.text(rA + 1, ca1 + 2, "mortise A (board), through-mortise")
    c.text(rB - 1, cm0 - 4, "mortise B (block)")
    c.text(ra, cm0 + 1, "blind")
    c.text(rf - 2, ca1 + 12, "gap between A and B")
    c.text(rA + 1, cb0 - 6, "back-"); c.text(rA + 2, cb0 - 6, "stop")
    c.text(rf + 1, cs0 + 30, "base")
    c.text(rbot + 1, cb0 - 3, "x=" + fmt(xs0)); c.text(rbot + 2, cb1 - 1, fmt(xs1))
    c.text(rbot + 1, ca0 - 1, fmt(-ta)); c.text(rbot + 2, ca1, "0")
    c.text(rbot + 1, cm0 - 1, fmt(D)); c.text(rbot + 2, cmd - 1, fmt(D + db))
    c.text(rbot + 1, cm1 - 1, fmt(D + lb))
    return c.render()


def peg_drawing(x0, x1, r, off, hcv, top, ds, zb):
    c = Canvas(14, 80)
    cx0, ch0, ch1, cs0, cs1, cx1 = 10, 18, 25, 56, 63, 70   # x = x0, -r, r, off - r, off + r, x1
    rt, rp, rf, rs, rb = 1, 3, 7, 9, 11                      # z = top, hcv, 0, -ds, zb
    for rr, z in ((rt, top), (rp, hcv), (rf, 0.0), (rs, -ds), (rb, zb)):
        c.text(rr, 0, "z=" + fmt(z))
    c.h(rt, cx0, ch0); c.h(rt, ch1, cx1)                    # top face, broken by the hole
    c.v(cx0, rt, rb); c.v(cx1, rt, rb); c.h(rb, cx0, cx1)    # outside
    c.v(ch0, rt, rf); c.v(ch1, rt, rp)                       # hole faces, cavity's left end
    c.h(rp, ch1, cs1)                                        # plate's underside
    c.v(cs1, rp, rs)                                         # cavity's right end, socket face
    c.h(rf, ch0, cs0); c.v(cs0, rf, rs); c.h(rs, cs0, cs1)   # floor and socket
    c.text(rt, ch0 + 2, "hole")
    c.text(rt + 1, ch1 + 10, "top plate")
    c.text(rp + 2, ch1 + 6, "cavity")
    c.text(rf + 1, cs0 + 1, "socket")
    c.text(rf + 2, ch0 + 10, "floor")
    c.text(rb + 1, cx0 - 3, "x=" + fmt(x0)); c.text(rb + 2, ch0 - 2, fmt(-r))
    c.text(rb + 1, ch1 - 1, fmt(r)); c.text(rb + 2, cs0 - 2, fmt(off - r))
    c.text(rb + 1, cs1 - 2, fmt(off + r)); c.text(rb + 2, cx1 - 2, fmt(x1))
    return c.render()


DEMO_POS_RMS = 0.5  # mm, per axis
DEMO_ROT_RMS = 0.5  # degrees, per rotation-vector component
SEEDS = {"l_insertion": 20190101, "tenon_insertion": 20190202, "offset_peg": 20190303}


# Colliding demonstration poses as dp_scene_check_pose (FCL 0.7) counts them for the files
# this script writes; tests/unit/scenes prints the count. Update when a scene changes.
DEMO_COLLIDING = {"l_insertion": 130, "tenon_insertion": 117, "offset_peg": 115}


def reflow(text, width=90):
    """Refills each paragraph (blank-line separated) to `width` columns."""
    paragraphs = text.strip("\n").split("\n\n")
    return "\n\n".join(textwrap.fill(" ".join(p.split()), width) for p in paragraphs) + "\n"


def tremor_text(name, what, n, engaged):
    return "## The demonstration (`demo.csv`, %d poses, 30 Hz)\n\n" % n + reflow(f"""
`true_path.csv` plus hand tremor, as a marker tracker would record a person doing it, with
the same times: position noise in x, y and z of exactly {fmt(DEMO_POS_RMS)} mm RMS per axis (scene
frame), and a rotation noise of exactly {fmt(DEMO_ROT_RMS)} degree RMS per component of a scene-frame
rotation vector w, applied about {what}: q_demo = exp(w) * q_true. Each of the six
channels is first-order low-pass Gaussian noise, e_k = c e_(k-1) + sqrt(1 - c^2) n_k with
c = {fmt(TREMOR_CORRELATION)} (the correlation of consecutive samples; n_k standard normal from a
SplitMix64 generator with seed {SEEDS[name]}, Box-Muller), scaled so that its RMS over the whole
demonstration is exactly the value above.

The clearances where the part is engaged are about the size of the tremor, so many of the
engaged poses collide, as in captured human demonstrations, while those in free space do
not: {DEMO_COLLIDING[name]} of the {n} poses collide, all of them {engaged}.
""")


COMMON_HEAD = """Generated by `scripts/make_scenes.py` (do not edit by hand: change the script and rerun
it; the output is deterministic). The files are in metres (`"units": "m"` in
`scene.json`, metres and unit quaternions w, x, y, z in the CSV files); this text gives
millimetres and degrees. Poses and meshes are in the scene frame described below; every
obstacle has the identity pose.
"""

# ----------------------------------------------------------------------------------
# Scene 1: L insertion
# ----------------------------------------------------------------------------------
#
# Frame of G (= scene frame): x along the groove, y across it, z up. The origin is on the
# groove floor (z = 0), on the groove's centre line (y = 0), at the groove's closed left
# end (x = 0), which is also the left end of the top opening.
#
# L's frame: origin at the centre of the foot's bottom face; the foot runs along x, the
# toe at +x, the heel (with the upright leg) at -x.

L = dict(
    foot_length=100.0, foot_width=20.0, foot_height=5.0,
    leg_thickness=8.0, leg_height=45.0,  # leg: above the foot's top face, at the heel
    opening_length=88.0,                 # 12 % shorter than the foot
    hidden_length=25.0,                  # undercut part of the groove under the lip
    groove_width=21.0,                   # 1.0 mm lateral clearance in total
    groove_height=6.8,                   # 1.8 mm vertical clearance
    lip_thickness=2.0,                   # top plate over the hidden part
    wall=10.0,                           # end and side walls of G
    base=10.0,                           # material under the groove floor
    tilt_deg=5.15,                       # entry tilt (toe down): equal gaps at wall and lip
    gap=0.2,                             # toe above the floor while it pivots
    toe_depth=12.5,                      # toe x beyond the opening when it pivots
    end_gap=0.5,                         # toe to the groove's closed right end at goal
)


def l_insertion(out_dir):
    P = L
    Lf, w, h = P["foot_length"], P["foot_width"], P["foot_height"]
    t, H = P["leg_thickness"], P["leg_height"]
    Lo, a = P["opening_length"], P["hidden_length"]
    wc, hc, tp = P["groove_width"], P["groove_height"], P["lip_thickness"]
    W, B = P["wall"], P["base"]
    Lc = Lo + a
    top = hc + tp
    yw = wc / 2.0 + W
    G = [
        box(-W, Lc + W, -yw, yw, -B, 0.0),             # base under the floor
        box(-W, 0.0, -yw, yw, 0.0, top),                 # closed left end
        box(Lc, Lc + W, -yw, yw, 0.0, top),              # closed right end
        box(0.0, Lc, -yw, -wc / 2.0, 0.0, top),          # side wall, -y
        box(0.0, Lc, wc / 2.0, yw, 0.0, top),            # side wall, +y
        box(Lo, Lc, -wc / 2.0, wc / 2.0, hc, top),       # lip over the hidden part
    ]
    Lm = [
        box(-Lf / 2.0, Lf / 2.0, -w / 2.0, w / 2.0, 0.0, h),             # foot
        box(-Lf / 2.0, -Lf / 2.0 + t, -w / 2.0, w / 2.0, h, h + H),      # leg
    ]

    th = math.radians(P["tilt_deg"])
    c, s = math.cos(th), math.sin(th)

    def origin_from_toe(xt, zt, angle):
        # the toe's bottom edge is at (+Lf/2, 0, 0) in L's frame
        return vsub((xt, 0.0, zt), qrotate(pitch(angle), (Lf / 2.0, 0.0, 0.0)))

    gap = P["gap"]
    xt_pivot = Lo + P["toe_depth"]           # toe position while pivoting
    zt_pivot = gap
    # entry line: the toe's bottom edge moves down along the foot's axis (tilted th) and
    # ends at the pivot; it starts 12 mm above the floor (3.2 mm above G's top face)
    zt_pre = 12.0
    run = (zt_pre - zt_pivot) / s
    xt_pre = xt_pivot - run * c
    goal_toe_x = Lc - P["end_gap"]
    goal_z = (hc - h) / 2.0                  # centred in the vertical clearance

    start_p = (44.0, 0.0, 40.0)
    path = Path(start_p, IDENTITY)
    path.pause(0.3)
    path.move(2.0, origin_from_toe(xt_pre, zt_pre, th), pitch(th))          # tilt, approach
    path.pause(0.3)
    path.move(2.6, origin_from_toe(xt_pivot, zt_pivot, th), pitch(th))      # toe under lip
    path.pause(0.2)
    path.pivot(1.6, (xt_pivot, 0.0, zt_pivot), (0.0, 1.0, 0.0), -th)        # rotate about A
    path.pause(0.2)
    path.move(1.2, origin_from_toe(goal_toe_x, goal_z, 0.0), IDENTITY)       # slide home
    path.pause(0.3)

    bounds = ((-90.0, -30.0, -5.0), (140.0, 30.0, 70.0))
    pre = origin_from_toe(xt_pre, zt_pre, th)
    piv = origin_from_toe(xt_pivot, zt_pivot, th)
    goal = origin_from_toe(goal_toe_x, goal_z, 0.0)

    # The critical configuration, in the section y = 0: toe's bottom edge at
    # (xt_pivot, gap), foot tilted by angle x. Its bottom face passes over the left end
    # wall's top corner (0, top) and its top face under the lip's edge (Lo, hc).
    def over_wall(x):
        return gap + xt_pivot * math.tan(x) - top

    def under_lip(x):
        return hc - (gap + h / math.cos(x) + (xt_pivot - Lo) * math.tan(x))

    lo_deg = math.degrees(bisect(over_wall, 0.0, 0.5))
    hi_deg = math.degrees(bisect(under_lip, 0.0, 0.5))
    # the foot can only pass the left wall's corner and the lip's edge together if
    # Lo sin(x) - tp cos(x) >= h (it must fit between the two corners)
    min_any_deg = math.degrees(bisect(lambda x: Lo * math.sin(x) - tp * math.cos(x) - h,
                                      0.0, 0.5))

    def readme(counts, n):
        return f"""# l_insertion: the paper's L insertion

{COMMON_HEAD}
The task of the paper's Fig. 1-3: an L-shaped part **L** must be put into the groove of a
block **G**. The groove is closed at both ends, and its top opening is shorter than L's
foot, so L cannot be dropped in with its foot horizontal. The human strategy (Fig. 3):
1) tilt L and move it towards the groove until one end of its foot (the toe) enters the
hole under the lip and touches the groove, 2) rotate L about that contact point A until
the foot lies in the groove, 3) slide L along the groove into its final place.

## Frames

Scene frame = G's frame: **x** along the groove, **y** across it, **z** up. Origin on the
groove floor (z = 0), on the groove's centre line (y = 0), at the groove's closed left end
(x = 0, which is also the left end of the top opening).

L's frame: origin at the centre of the bottom face of the foot; the foot runs along x (toe
at x = +{fmt(Lf/2)}, heel at x = {fmt(-Lf/2)}); the leg stands on the heel and points +z. A positive
rotation about +y (pitch) tips the toe down.

## G (obstacle "G", `G.stl`, {counts['G.stl']} triangles = 6 boxes)

A block {fmt(Lc + 2*W)} (x) x {fmt(2*yw)} (y) x {fmt(B + top)} (z): x from {fmt(-W)} to {fmt(Lc + W)}, y from {fmt(-yw)} to
{fmt(yw)}, z from {fmt(-B)} to {fmt(top)}. Inside it a **groove** {fmt(Lc)} long (x 0 .. {fmt(Lc)}), {fmt(wc)} wide
(y {fmt(-wc/2)} .. {fmt(wc/2)}) and {fmt(hc)} high (floor z = 0, ceiling of the hidden part z = {fmt(hc)}).
The groove is closed at both ends by {fmt(W)} mm end walls (x {fmt(-W)} .. 0 and {fmt(Lc)} .. {fmt(Lc + W)}, full
height z 0 .. {fmt(top)}), bounded by {fmt(W)} mm side walls (y {fmt(-yw)} .. {fmt(-wc/2)} and {fmt(wc/2)} .. {fmt(yw)}, z 0 ..
{fmt(top)}) and stands on a {fmt(B)} mm base (z {fmt(-B)} .. 0). G's top face is at z = {fmt(top)}.

From above, the groove is open over x = 0 .. {fmt(Lo)}: the **opening**, {fmt(Lo)} x {fmt(wc)}, which is
{fmt(Lf - Lo)} mm ({fmt(100*(1 - Lo/Lf))} %) shorter than L's {fmt(Lf)} mm foot. Over x = {fmt(Lo)} .. {fmt(Lc)} the groove is
covered by the **lip**, a {fmt(tp)} mm top plate (z {fmt(hc)} .. {fmt(top)}, y {fmt(-wc/2)} .. {fmt(wc/2)}): that {fmt(a)} mm of
groove is hidden, an undercut into which L's toe must be hooked. The opening's left end is
flush with the left end wall, so nothing is hidden at the left.

The six boxes: base; left end wall; right end wall; side wall -y; side wall +y; lip.

Drawing in words, section y = 0 seen from -y (x to the right, z up; not to scale):

```
{l_drawing(W, Lo, Lc, hc, top, B)}
```

## L (object "L", `L.stl`, {counts['L.stl']} triangles = 2 boxes)

- Foot: {fmt(Lf)} (x) x {fmt(w)} (y) x {fmt(h)} (z): x {fmt(-Lf/2)} .. {fmt(Lf/2)}, y {fmt(-w/2)} .. {fmt(w/2)}, z 0 .. {fmt(h)}.
- Leg: {fmt(t)} (x) x {fmt(w)} (y) x {fmt(H)} (z) on the heel end of the foot: x {fmt(-Lf/2)} .. {fmt(-Lf/2 + t)},
  y {fmt(-w/2)} .. {fmt(w/2)}, z {fmt(h)} .. {fmt(h + H)}.

Seen from -y it is the letter L: the leg on the left, the toe on the right.

## Clearances

- Lateral: groove and opening {fmt(wc)} wide, foot and leg {fmt(w)}: **{fmt(wc - w)} mm in total**
  ({fmt((wc - w)/2)} mm a side when centred).
- Vertical: hidden part {fmt(hc)} high, foot {fmt(h)}: **{fmt(hc - h)} mm**.
- Length: the opening is {fmt(Lf - Lo)} mm shorter than the foot, so the foot can go in only toe
  first and tilted, the toe under the lip while the heel passes above the left end wall.
  To pass between the wall's top corner (x = 0, z = {fmt(top)}) and the lip's edge (x = {fmt(Lo)},
  z = {fmt(hc)}) at all, the {fmt(h)} mm foot must be tilted by at least {min_any_deg:.2f} degrees, and the
  heel can only come down into the opening once the toe is more than {fmt(Lf - Lo)} mm under the
  lip, where the {fmt(hc - h)} mm vertical clearance allows only a few degrees of tilt: a narrow
  passage in (x, z, pitch).

## Start, goal, bounds

- Start: L upright (identity orientation), origin at {fmt_p(start_p)}: the foot's bottom
  {fmt(start_p[2] - top)} mm above G's top face, over the opening.
- Goal: L upright and fully seated, origin at {fmt_p(goal)}: the foot lies in the groove
  from x = {fmt(goal[0] - Lf/2)} to {fmt(goal[0] + Lf/2)} (toe {fmt(P['end_gap'])} mm from the right end wall, {fmt(goal_toe_x - Lo)} mm of it
  under the lip), {fmt(goal_z)} mm above the floor and {fmt(hc - h - goal_z)} mm below the lip, centred across
  the groove; the leg stands in the opening at x = {fmt(goal[0] - Lf/2)} .. {fmt(goal[0] - Lf/2 + t)}.
- Bounds of L's origin: x {fmt(bounds[0][0])} .. {fmt(bounds[1][0])}, y {fmt(bounds[0][1])} .. {fmt(bounds[1][1])}, z {fmt(bounds[0][2])} .. {fmt(bounds[1][2])}.

## The true path (`true_path.csv`, {n} poses, 30 Hz)

Designed by geometry and checked with FCL at most 0.1 mm and 0.1 degree apart
(tests/unit/scenes). Each segment is timed with a minimum-jerk profile; short pauses lie
between them. The object stays centred across the groove (y = 0, no roll or yaw).

1. From the start, tilt the toe down by {fmt(P['tilt_deg'])} degrees and move until the toe's bottom
   edge is at x = {fmt(xt_pre)}, z = {fmt(zt_pre)} (outside G, {fmt(zt_pre - top)} mm above its top face); origin at
   {fmt_p(pre)}. 2.0 s.
2. Slide L along its own tilted axis, toe first, {fmt(run)} mm, until the toe's bottom edge is
   at x = {fmt(xt_pivot)}, z = {fmt(zt_pivot)} ({fmt(xt_pivot - Lo)} mm under the lip); origin at {fmt_p(piv)}. All the
   way the foot's bottom face passes {fmt(over_wall(th))} mm above the left end wall's top corner and
   its top face {fmt(under_lip(th))} mm under the lip's edge (vertical gaps in the section). On a line
   of slide that ends at this pivot point, a tilt below {lo_deg:.2f} degrees would make the foot's bottom
   face hit the wall's corner, and a tilt above {hi_deg:.2f} degrees its top face hit the lip's edge. 2.6 s.
3. Rotate about the toe's bottom edge (contact point A, kept {fmt(gap)} mm above the floor) until
   the foot is horizontal; the heel comes down {fmt(xt_pivot - Lf)} mm right of the left end wall. 1.6 s.
4. Slide {fmt(goal_toe_x - xt_pivot)} mm along +x, toe deeper into the hidden part, while rising to
   {fmt(goal_z)} mm above the floor: the goal. 1.2 s.

The smallest clearance along the path is {fmt(gap)} mm (the toe above the floor in step 3).

{tremor_text('l_insertion', "L's origin", n, 'from the slide under the lip on')}"""

    return emit(out_dir, "l_insertion", {"G.stl": G, "L.stl": Lm},
                [("G", "G.stl", (0.0, 0.0, 0.0), IDENTITY)], ("L", "L.stl"), bounds, path,
                SEEDS["l_insertion"], DEMO_POS_RMS, DEMO_ROT_RMS, readme)


# ----------------------------------------------------------------------------------
# Scene 2: tenon insertion
# ----------------------------------------------------------------------------------
#
# Scene frame: x along the tenon's final axis, z up, y across. The base plate's top face
# is z = 0; x = 0 is the inner face of mortise A (the face towards mortise B); the
# mortises' axis is the line y = 0, z = axis_height.
#
# Tenon frame: origin at the tenon's centre, long axis along x.

T = dict(
    tenon_length=165.0, tenon_side=10.0,
    hole_side=11.0,                  # both mortises: 1.0 mm clearance in total
    axis_height=30.0,
    a_thickness=4.0, a_width=40.0, a_height=60.0,    # mortise A: a board, through-mortise
    stop_distance=30.0, stop_thickness=10.0,         # backstop behind A
    gap_ab=140.0,                                    # A's inner face to B's face
    b_length=25.0, b_width=30.0, b_above=3.0,        # mortise B: a block, blind mortise
    b_depth=20.0,
    base_thickness=10.0, base_margin=10.0, base_width=60.0,
    tilt_deg=6.0,                    # threading tilt (the B end up)
    level_gap=1.0,                   # tenon end to B's face before the slide
    goal_depth=15.0,                 # tenon end inside B at the goal
)


def tenon_insertion(out_dir):
    P = T
    Lt, s = P["tenon_length"], P["tenon_side"]
    hs, zh = P["hole_side"], P["axis_height"]
    ta, wa, ha = P["a_thickness"], P["a_width"], P["a_height"]
    sd, st = P["stop_distance"], P["stop_thickness"]
    D = P["gap_ab"]
    lb, wb, kb, db = P["b_length"], P["b_width"], P["b_above"], P["b_depth"]
    bt, bm, bw = P["base_thickness"], P["base_margin"], P["base_width"]
    r = hs / 2.0
    z0, z1 = zh - r, zh + r          # hole bottom and top
    hb = z1 + kb                     # B's height
    xs1 = -ta - sd                   # backstop's front face
    xs0 = xs1 - st
    base = [box(xs0 - bm, D + lb + bm, -bw / 2.0, bw / 2.0, -bt, 0.0)]
    A = [
        box(-ta, 0.0, -wa / 2.0, wa / 2.0, 0.0, z0),          # below the mortise
        box(-ta, 0.0, -wa / 2.0, wa / 2.0, z1, ha),           # above
        box(-ta, 0.0, -wa / 2.0, -r, z0, z1),                 # beside, -y
        box(-ta, 0.0, r, wa / 2.0, z0, z1),                   # beside, +y
    ]
    stop = [box(xs0, xs1, -wa / 2.0, wa / 2.0, 0.0, ha)]
    Bm = [
        box(D, D + lb, -wb / 2.0, wb / 2.0, 0.0, z0),         # below the mortise
        box(D, D + lb, -wb / 2.0, wb / 2.0, z1, hb),          # above
        box(D, D + lb, -wb / 2.0, -r, z0, z1),                # beside, -y
        box(D, D + lb, r, wb / 2.0, z0, z1),                  # beside, +y
        box(D + db, D + lb, -r, r, z0, z1),                   # mortise bottom
    ]
    tenon = [box(-Lt / 2.0, Lt / 2.0, -s / 2.0, s / 2.0, -s / 2.0, s / 2.0)]

    th = math.radians(P["tilt_deg"])
    q_tilt = pitch(-th)              # the +x end (towards B) up
    u = (math.cos(th), 0.0, math.sin(th))
    pivot = (-ta / 2.0, 0.0, zh)     # middle of A's mortise
    # along the tilted axis: distance from the pivot to the tenon's centre
    d_level = D - P["level_gap"] - Lt / 2.0 - pivot[0]       # so that, once level, the
    #                                                          tenon's end is level_gap from B
    left_clear = 6.0                 # tenon end's axis point this far from A before threading
    d_pre = Lt / 2.0 + (left_clear - pivot[0]) / math.cos(th)
    pre = vadd(pivot, vscale(u, d_pre))
    at_pivot = vadd(pivot, vscale(u, d_level))
    hover = vadd(pre, (0.0, 0.0, 30.0))
    level = (pivot[0] + d_level, 0.0, zh)
    goal = (level[0] + P["level_gap"] + P["goal_depth"], 0.0, zh)

    start_p = (70.0, 0.0, 100.0)
    path = Path(start_p, IDENTITY)
    path.pause(0.3)
    path.move(2.0, hover, q_tilt)                 # tilt and move over the gap
    path.pause(0.2)
    path.move(1.2, pre, q_tilt)                   # down between A and B
    path.pause(0.3)
    path.move(1.6, at_pivot, q_tilt)              # through A's mortise, deep
    path.pause(0.2)
    path.pivot(1.4, pivot, (0.0, 1.0, 0.0), th)   # rotate level about A's mortise
    path.pause(0.2)
    path.move(1.2, goal, IDENTITY)                # slide back into B
    path.pause(0.3)

    bounds = ((-40.0, -40.0, 10.0), (140.0, 40.0, 120.0))

    # clearances of the tilted passage (section y = 0)
    def in_hole(x):   # vertical slack a side in A's mortise at tilt x
        return (hs - s / math.cos(x) - ta * math.tan(x)) / 2.0

    def over_b(x):    # tenon's bottom face above B's top corner (D, hb), axis through pivot
        return zh + (D - pivot[0]) * math.tan(x) - s / 2.0 / math.cos(x) - hb

    lo_deg = math.degrees(bisect(over_b, 0.0, 0.5))
    hi_deg = math.degrees(bisect(in_hole, 0.0, 0.5))
    right_end_x = pivot[0] + (d_level + Lt / 2.0) * math.cos(th) + s / 2.0 * math.sin(th)
    left_end = vsub(at_pivot, vscale(u, Lt / 2.0))

    def readme(counts, n):
        return f"""# tenon_insertion: the paper's tenon insertion

{COMMON_HEAD}
The second task of the paper (section V): a **tenon** (a square bar) must end up in the
mortises of two fixed parts, **mortise A** and **mortise B**, which face each other. The
gap between them is shorter than the tenon, and B's mortise is too shallow to take the
surplus, so the tenon must first go deep through A's mortise at a tilt (its B end passing
above B), then be rotated level about A's mortise, then slide back into B's mortise.

## Frames

Scene frame: **x** along the mortises' common axis (from A towards B), **y** across, **z**
up. Origin: z = 0 on the base plate's top face, x = 0 on A's inner face (the face towards
B), y = 0 on the axis. The axis is the line y = 0, z = {fmt(zh)}.

Tenon frame: origin at the tenon's centre, long axis along x. A negative rotation about +y
(pitch) lifts the tenon's +x end (towards B).

## Obstacles

- **base** (`base.stl`, {counts['base.stl']} triangles = 1 box): plate x {fmt(xs0 - bm)} .. {fmt(D + lb + bm)}, y {fmt(-bw/2)} .. {fmt(bw/2)},
  z {fmt(-bt)} .. 0.
- **mortise_a** (`mortise_a.stl`, {counts['mortise_a.stl']} triangles = 4 boxes): a board {fmt(ta)} thick (x {fmt(-ta)} .. 0),
  {fmt(wa)} wide (y {fmt(-wa/2)} .. {fmt(wa/2)}), {fmt(ha)} high (z 0 .. {fmt(ha)}), with a square **through-mortise** {fmt(hs)} x {fmt(hs)}
  (y {fmt(-r)} .. {fmt(r)}, z {fmt(z0)} .. {fmt(z1)}). Boxes: below, above, and either side of the mortise.
- **backstop** (`backstop.stl`, {counts['backstop.stl']} triangles = 1 box): a wall x {fmt(xs0)} .. {fmt(xs1)}, y {fmt(-wa/2)} .. {fmt(wa/2)}, z 0 .. {fmt(ha)}:
  {fmt(sd)} mm behind A's back face. It leaves room behind A for the tenon's end but not for the
  whole tenon, so the tenon cannot be threaded into A from behind.
- **mortise_b** (`mortise_b.stl`, {counts['mortise_b.stl']} triangles = 5 boxes): a block x {fmt(D)} .. {fmt(D + lb)}, y {fmt(-wb/2)} .. {fmt(wb/2)},
  z 0 .. {fmt(hb)}, with a square **blind mortise** {fmt(hs)} x {fmt(hs)} (y {fmt(-r)} .. {fmt(r)}, z {fmt(z0)} .. {fmt(z1)}),
  {fmt(db)} deep (x {fmt(D)} .. {fmt(D + db)}). Only {fmt(kb)} mm of material lies above the mortise. Boxes: below,
  above, either side, and the mortise's bottom.

Drawing in words, section y = 0 seen from -y (x to the right, z up; not to scale):

```
{tenon_drawing(xs0, xs1, ta, D, lb, db, ha, hb, z0, z1, zh, bt)}
```

## Tenon (object "tenon", `tenon.stl`, {counts['tenon.stl']} triangles = 1 box)

A bar {fmt(Lt)} (x) x {fmt(s)} (y) x {fmt(s)} (z): x {fmt(-Lt/2)} .. {fmt(Lt/2)}, y and z {fmt(-s/2)} .. {fmt(s/2)}.

## Clearances

- Both mortises {fmt(hs)} x {fmt(hs)} against the tenon's {fmt(s)} x {fmt(s)}: **{fmt(hs - s)} mm in total** in y and in z
  ({fmt((hs - s)/2)} mm a side when centred).
- The gap between A and B ({fmt(D)}) is {fmt(Lt - D)} mm shorter than the tenon; B's mortise ({fmt(db)} deep) cannot
  take that surplus, the pocket behind A ({fmt(sd)} deep) can.
- Threading A's {fmt(ta)} mm mortise allows a tilt of at most {hi_deg:.2f} degrees (tenon touching the
  mortise's top and bottom edges); passing above B with the tenon's axis through the middle
  of A's mortise needs at least {lo_deg:.2f} degrees. Only that window of tilt gets the tenon in.

## Start, goal, bounds

- Start: tenon level (identity orientation), centre at {fmt_p(start_p)}, above everything.
- Goal: tenon level on the axis, centre at {fmt_p(goal)}: it spans x {fmt(goal[0] - Lt/2)} .. {fmt(goal[0] + Lt/2)}, so it
  passes through A's mortise (sticking out {fmt(-ta - (goal[0] - Lt/2))} mm behind A) and ends {fmt(P['goal_depth'])} mm deep in B's mortise
  ({fmt(db - P['goal_depth'])} mm short of its bottom), centred in both ({fmt((hs - s)/2)} mm a side).
- Bounds of the tenon's centre: x {fmt(bounds[0][0])} .. {fmt(bounds[1][0])}, y {fmt(bounds[0][1])} .. {fmt(bounds[1][1])}, z {fmt(bounds[0][2])} .. {fmt(bounds[1][2])}.

## The true path (`true_path.csv`, {n} poses, 30 Hz)

Designed by geometry and checked with FCL at most 0.1 mm and 0.1 degree apart
(tests/unit/scenes). Minimum-jerk segments with short pauses; y = 0, no roll or yaw.

1. Tilt the B end up by {fmt(P['tilt_deg'])} degrees and move to {fmt_p(hover)}, above the gap. 2.0 s.
2. Go straight down {fmt(hover[2] - pre[2])} mm to {fmt_p(pre)}: the tenon's axis now passes through the middle
   of A's mortise ({fmt_p(pivot)}), its A end {fmt(left_clear)} mm in front of A, its bottom face
   {fmt(over_b(th))} mm above B's top corner. 1.2 s.
3. Slide along the tenon's own axis, A end first, {fmt(d_pre - d_level)} mm, deep through A's mortise (vertical
   slack {fmt(in_hole(th))} mm a side at this tilt), to {fmt_p(at_pivot)}: the A end is now at x = {fmt(left_end[0])},
   {fmt(left_end[0] - xs1)} mm in front of the backstop, and the B end's lowest corner at x = {fmt(right_end_x)},
   left of B. 1.6 s.
4. Rotate level about the middle of A's mortise: the B end comes down {fmt(P['level_gap'])} mm in front of
   B's face; centre {fmt_p(level)}. 1.4 s.
5. Slide {fmt(P['level_gap'] + P['goal_depth'])} mm along +x into B's mortise: the goal. 1.2 s.

The smallest clearance along the path is {in_hole(th) * math.cos(th):.2f} mm (perpendicular to the tilted tenon,
in A's mortise during step 3).

{tremor_text('tenon_insertion', "the tenon's centre", n, "from the threading of A's mortise on")}"""

    return emit(out_dir, "tenon_insertion",
                {"base.stl": base, "mortise_a.stl": A, "backstop.stl": stop,
                 "mortise_b.stl": Bm, "tenon.stl": tenon},
                [("base", "base.stl", (0.0, 0.0, 0.0), IDENTITY),
                 ("mortise_a", "mortise_a.stl", (0.0, 0.0, 0.0), IDENTITY),
                 ("backstop", "backstop.stl", (0.0, 0.0, 0.0), IDENTITY),
                 ("mortise_b", "mortise_b.stl", (0.0, 0.0, 0.0), IDENTITY)],
                ("tenon", "tenon.stl"), bounds, path,
                SEEDS["tenon_insertion"], DEMO_POS_RMS, DEMO_ROT_RMS, readme)


# ----------------------------------------------------------------------------------
# Scene 3: offset peg (a crank-shaped corridor)
# ----------------------------------------------------------------------------------
#
# Scene frame: z up; z = 0 is the floor of the housing's internal cavity; the entry hole's
# axis is x = 0, y = 0; the socket's axis is x = offset, y = 0.
#
# Peg frame: origin at the centre of the peg's bottom face, long axis along +z.

O = dict(
    peg_side=12.0, peg_length=30.0,
    hole_side=13.0,            # entry hole, cavity width and socket: 1.0 mm clearance
    offset=40.0,               # socket axis from the entry hole's axis, along x
    cavity_height=31.8,        # 1.8 mm vertical clearance over the peg's length
    plate=8.0,                 # top plate (with the entry hole)
    socket_depth=20.0,
    floor_below=10.0,          # material under the socket
    wall=10.0,
    seat_gap=0.5,              # peg bottom above the socket bottom at the goal
)


def offset_peg(out_dir):
    P = O
    s, lp = P["peg_side"], P["peg_length"]
    hs, off = P["hole_side"], P["offset"]
    hcv, tp, ds = P["cavity_height"], P["plate"], P["socket_depth"]
    fb, W = P["floor_below"], P["wall"]
    r = hs / 2.0
    x0, x1 = -r - W, off + r + W       # housing extent in x
    y0, y1 = -r - W, r + W
    zb = -ds - fb                      # housing bottom
    top = hcv + tp
    housing = [
        box(x0, x1, y0, y1, zb, -ds),                 # under the socket
        box(x0, off - r, y0, y1, -ds, 0.0),           # floor left of the socket
        box(off + r, x1, y0, y1, -ds, 0.0),           # floor right of the socket
        box(off - r, off + r, y0, -r, -ds, 0.0),      # beside the socket, -y
        box(off - r, off + r, r, y1, -ds, 0.0),       # beside the socket, +y
        box(x0, -r, y0, y1, 0.0, hcv),                # cavity's left end wall
        box(off + r, x1, y0, y1, 0.0, hcv),           # cavity's right end wall
        box(-r, off + r, y0, -r, 0.0, hcv),           # cavity's side wall, -y
        box(-r, off + r, r, y1, 0.0, hcv),            # cavity's side wall, +y
        box(x0, -r, y0, y1, hcv, top),                # top plate left of the hole
        box(r, x1, y0, y1, hcv, top),                 # top plate right of the hole
        box(-r, r, y0, -r, hcv, top),                 # top plate beside the hole, -y
        box(-r, r, r, y1, hcv, top),                  # top plate beside the hole, +y
    ]
    peg = [box(-s / 2.0, s / 2.0, -s / 2.0, s / 2.0, 0.0, lp)]

    zc = (hcv - lp) / 2.0              # peg bottom while it crosses the cavity (centred)
    zg = -ds + P["seat_gap"]
    start_p = (0.0, 0.0, top + 15.0)
    path = Path(start_p, IDENTITY)
    path.pause(0.3)
    path.move(2.4, (0.0, 0.0, zc), IDENTITY)      # down through the entry hole
    path.pause(0.3)
    path.move(2.2, (off, 0.0, zc), IDENTITY)      # across the cavity
    path.pause(0.3)
    path.move(1.6, (off, 0.0, zg), IDENTITY)      # down into the socket
    path.pause(0.3)
    bounds = ((-20.0, -20.0, -25.0), (60.0, 20.0, 80.0))
    goal = (off, 0.0, zg)
    # largest roll and yaw of the centred peg that still fit the cavity's width
    roll_deg = math.degrees(bisect(lambda x: s * math.cos(x) + lp * math.sin(x) - hs, 0.0, 0.5))
    yaw_deg = math.degrees(bisect(lambda x: s * (math.cos(x) + math.sin(x)) - hs, 0.0, 0.5))

    def readme(counts, n):
        return f"""# offset_peg: a peg through a hole, across a flat cavity, into an offset socket

{COMMON_HEAD}
A third assembly with a different kind of narrow passage: no tilt or rotation is needed,
but the free space is a **crank-shaped corridor** in translation: a square **peg** goes
down through an entry hole in a housing's top plate, must then be entirely inside a flat
internal cavity barely taller than the peg, slide sideways {fmt(off)} mm along it, and go down
into a socket that is offset from the entry hole. All three legs of the corridor have
{fmt(hs - s)} mm of lateral clearance, and in the cavity the peg can roll by at most {roll_deg:.1f} degrees, so
a sampling planner must thread three thin tubes joined at right angles.

## Frames

Scene frame: **z** up; z = 0 is the floor of the cavity; the entry hole's axis is x = 0,
y = 0; the socket's axis is x = {fmt(off)}, y = 0.

Peg frame: origin at the centre of the peg's bottom face; the peg's long axis is +z.

## Housing (obstacle "housing", `housing.stl`, {counts['housing.stl']} triangles = 13 boxes)

A block x {fmt(x0)} .. {fmt(x1)}, y {fmt(y0)} .. {fmt(y1)}, z {fmt(zb)} .. {fmt(top)} ({fmt(x1 - x0)} x {fmt(y1 - y0)} x {fmt(top - zb)}), hollowed as follows:

- **Entry hole** through the top plate: {fmt(hs)} x {fmt(hs)} (x and y {fmt(-r)} .. {fmt(r)}), z {fmt(hcv)} .. {fmt(top)} (the
  plate is {fmt(tp)} thick).
- **Cavity** under the plate: x {fmt(-r)} .. {fmt(off + r)} ({fmt(off + hs)} long), y {fmt(-r)} .. {fmt(r)} ({fmt(hs)} wide), z 0 .. {fmt(hcv)}
  ({fmt(hcv)} high). It is closed on every side except the entry hole above its left end and the
  socket below its right end.
- **Socket** in the cavity's floor: {fmt(hs)} x {fmt(hs)} (x {fmt(off - r)} .. {fmt(off + r)}, y {fmt(-r)} .. {fmt(r)}), z {fmt(-ds)} .. 0
  ({fmt(ds)} deep, blind; {fmt(fb)} mm of material below it).

Boxes: under the socket; the floor left of, right of, and either side of the socket; the
cavity's two end walls and two side walls; the top plate left of, right of, and either
side of the entry hole.

Drawing in words, section y = 0 seen from -y (x to the right, z up; not to scale):

```
{peg_drawing(x0, x1, r, off, hcv, top, ds, zb)}
```

## Peg (object "peg", `peg.stl`, {counts['peg.stl']} triangles = 1 box)

{fmt(s)} (x) x {fmt(s)} (y) x {fmt(lp)} (z): x and y {fmt(-s/2)} .. {fmt(s/2)}, z 0 .. {fmt(lp)}.

## Clearances

- Entry hole, cavity width and socket: {fmt(hs)} against the peg's {fmt(s)}: **{fmt(hs - s)} mm in total**
  ({fmt((hs - s)/2)} mm a side when centred).
- Cavity height {fmt(hcv)} against the peg's length {fmt(lp)}: **{fmt(hcv - lp)} mm** vertical clearance while
  it crosses.
- The cavity is only {fmt(hcv - lp)} mm taller than the peg, so the peg must be entirely below the plate
  before it can move sideways, and it can hardly tilt there: in the {fmt(hs)} mm wide cavity the
  {fmt(lp)} mm peg can roll (about x) by at most {roll_deg:.2f} degrees and yaw by at most {yaw_deg:.2f} degrees.

## Start, goal, bounds

- Start: peg upright (identity orientation), bottom-face centre at {fmt_p(start_p)}: {fmt(start_p[2] - top)} mm
  above the top plate, over the entry hole.
- Goal: peg upright in the socket, bottom-face centre at {fmt_p(goal)}: {fmt(P['seat_gap'])} mm above the socket's
  bottom, centred ({fmt((hs - s)/2)} mm a side), its top {fmt(zg + lp)} mm above the cavity floor.
- Bounds of the peg's origin: x {fmt(bounds[0][0])} .. {fmt(bounds[1][0])}, y {fmt(bounds[0][1])} .. {fmt(bounds[1][1])}, z {fmt(bounds[0][2])} .. {fmt(bounds[1][2])}.

## The true path (`true_path.csv`, {n} poses, 30 Hz)

Designed by geometry and checked with FCL at most 0.1 mm and 0.1 degree apart
(tests/unit/scenes). Minimum-jerk segments with short pauses; identity orientation all along.

1. Straight down through the entry hole until the peg's bottom is {fmt(zc)} mm above the cavity
   floor (its top {fmt(hcv - lp - zc)} mm below the plate), centred in the cavity. 2.4 s.
2. Along +x, {fmt(off)} mm, across the cavity to above the socket. 2.2 s.
3. Straight down {fmt(zc - zg)} mm into the socket: the goal. 1.6 s.

The smallest clearance along the path is {fmt((hs - s) / 2)} mm (the peg centred in the hole, the cavity and
the socket).

{tremor_text('offset_peg', "the peg's origin (the centre of its bottom face)", n, 'from the entry into the hole on')}"""

    return emit(out_dir, "offset_peg", {"housing.stl": housing, "peg.stl": peg},
                [("housing", "housing.stl", (0.0, 0.0, 0.0), IDENTITY)], ("peg", "peg.stl"),
                bounds, path, SEEDS["offset_peg"], DEMO_POS_RMS, DEMO_ROT_RMS, readme)


SCENES = (l_insertion, tenon_insertion, offset_peg)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "examples", "scenes"))
    args = ap.parse_args()
    out = os.path.normpath(args.out)
    for f in SCENES:
        n = f(out)
        print("%s: %d poses -> %s" % (f.__name__, n, os.path.join(out, f.__name__)))
    with open(os.path.join(out, "README.md"), "w", newline="\n") as f:
        f.write(INDEX)


INDEX = f"""# demoplan's own scenes

Three narrow-passage assembly tasks, generated by `scripts/make_scenes.py` (pure Python 3,
deterministic: rerunning it rewrites every file byte for byte). Each folder holds:

| file | content |
|---|---|
| `scene.json` | the scene in the JSON form of DESIGN.md: `"units": "m"`, obstacles (name, mesh, pose), the moving object, start, goal, position bounds |
| `*.stl` | binary STL meshes in metres, each a union of closed box meshes (12 triangles a box) |
| `true_path.csv` | a collision-free path from start to goal at {RATE_HZ:g} Hz: `t,x,y,z,qw,qx,qy,qz` (s, m, unit quaternion) |
| `demo.csv` | the same path with hand tremor ({fmt(DEMO_POS_RMS)} mm and {fmt(DEMO_ROT_RMS)} degree RMS per axis, seeded): a captured-like demonstration, same columns and times |
| `README.md` | every dimension, a drawing in words, start, goal, bounds, the path and the tremor model |

- [`l_insertion/`](l_insertion/README.md): the paper's L insertion (Fig. 1-3). An L-shaped
  part into a groove closed at both ends whose top opening is 12 % shorter than L's foot:
  the toe must be hooked under the lip at a tilt of a few degrees, L rotated about it and
  slid home. Lateral clearance 1 mm in total, vertical 1.8 mm.
- [`tenon_insertion/`](tenon_insertion/README.md): the paper's tenon insertion. A tenon
  longer than the gap between two mortises: deep through mortise A at a tilt of 5.4 to
  11.3 degrees, rotated level, slid back into mortise B. Clearance 1 mm in total.
- [`offset_peg/`](offset_peg/README.md): a square peg through an entry hole, across a
  closed cavity only 1.8 mm taller than the peg, and down into a socket 40 mm away from
  the hole: a crank-shaped corridor in translation. Clearance 1 mm in total.

The tests in `tests/unit/scenes/` load these files through the C API and prove, for
each scene, that start and goal are valid, that the straight start-to-goal motion and the
obvious direct insertions collide, that the true path is collision-free when checked every
0.1 mm and 0.1 degree, and that the demonstration has 100 to 300 poses at 30 Hz, tremor of
the documented size and some colliding poses.

## Harder scenes

Three more, generated by `scripts/make_hard_scenes.py` (same conventions, also
deterministic) and verified with the library by `scripts/check_hard_scenes.py`. Every part
is **one closed triangle shell** as a CAD export would give (extruded profiles with
chamfers, blocks with pockets), never a union of boxes, so the box-box fast path does not
apply; clearances are below a millimetre; `scene.json` carries a `"constraints"` block
(allowed rotation ranges relative to the start, locked axes); and `demo.csv` is a
human-like recording: a lead-in or lead-out, tremor, a slow lateral drift of up to 3 mm
and a slow roll/yaw wobble of up to 2 degrees, so that most engaged poses collide and a
few lie outside the bounds (counts in each README).

- [`l_insertion_mesh/`](l_insertion_mesh/README.md): the L insertion with 0.35 mm lateral
  clearance a side, 0.9 mm vertical, an opening 5 % shorter than the foot and a tilt
  window of a few tenths of a degree around 4.3 degrees; start pitched 15 degrees; y
  locked, roll and yaw within 2 degrees.
- [`tenon_rolled/`](tenon_rolled/README.md): the tenon insertion with 0.35 mm clearance
  a side and a chamfered tenon; start rolled 20 degrees about the tenon's axis.
- [`twisted_puzzle/`](twisted_puzzle/README.md): a key (round bar with a blade) threaded
  through two keyhole plates whose slots are turned 90 degrees: pull back, turn 90 degrees
  in an 11 mm gap (0.5 mm longer than the blade on each side), pull out; 0.5 mm clearance,
  a rougher 10 Hz demonstration.

`tests/unit/scenes/hard_scene_test.cpp` proves the same for them, with the true path
checked so that no point of the part moves more than 0.01 mm between checked poses, and
that unguided RRTConnect with a budget of 40000 collision checks does not solve them.
"""


if __name__ == "__main__":
    main()
