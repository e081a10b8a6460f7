#!/usr/bin/env python3
"""Reference key-pose ranking with plain numpy, as the paper did it with scipy.

Reads a pose CSV with the columns t,x,y,z,qw,qx,qy,qz, takes one coordinate (RPY from
the quaternion with R = Rz(yaw) Ry(pitch) Rx(roll), unwrapped), fits numpy.polyfit of
the given degree, differentiates with numpy.polyder, evaluates with numpy.polyval at
every pose and ranks by a stable argsort of -|D|. Prints JSON:
    {"order": [...], "derivative": [...]}            (D in pose order)
With --repeat N it also times the whole computation (coordinate, fit, derivative,
ranking; not the file read) N times and adds "ms_median".
Used by tests/unit/demo/numpy_reference_test.cpp and bench/bench_rank.cpp.
"""
import argparse
import json
import sys
import time

import numpy as np

COORDINATES = ("x", "y", "z", "roll", "pitch", "yaw")


def coordinate(data, name):
    if name in ("x", "y", "z"):
        return data[:, 1 + "xyz".index(name)]
    w, x, y, z = data[:, 4], data[:, 5], data[:, 6], data[:, 7]
    if name == "roll":
        v = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    elif name == "pitch":
        v = np.arcsin(np.clip(2 * (w * y - x * z), -1.0, 1.0))
    else:
        v = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.unwrap(v)


def rank(data, name, degree, order):
    t = data[:, 0]
    y = coordinate(data, name)
    p = np.polyfit(t, y, degree)
    d = np.polyval(np.polyder(p, m=order), t)
    return np.argsort(-np.abs(d), kind="stable"), d


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--coordinate", choices=COORDINATES, required=True)
    ap.add_argument("--degree", type=int, required=True)
    ap.add_argument("--derivative", type=int, choices=(1, 2), default=1)
    ap.add_argument("--repeat", type=int, default=0)
    args = ap.parse_args()

    data = np.loadtxt(args.csv, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != 8:
        sys.exit(f"{args.csv}: expected 8 columns t,x,y,z,qw,qx,qy,qz, got {data.shape[1]}")
    order, d = rank(data, args.coordinate, args.degree, args.derivative)
    out = {"order": order.tolist(), "derivative": d.tolist()}
    if args.repeat > 0:
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            rank(data, args.coordinate, args.degree, args.derivative)
            times.append((time.perf_counter() - start) * 1e3)
        out["ms_median"] = float(np.median(times))
    json.dump(out, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
