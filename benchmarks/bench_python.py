"""Calling overhead of the Python package against the C++ it calls (issue 25's benchmark).

    PYTHONPATH=build/python python3 benchmarks/bench_python.py [--build build] [--repetitions 5]

1. Moment arms of one pose per call over the poses of bench_motion's synthetic reach, against
   `bench_motion`'s BM_LengthsAndMomentArmsPerPose/0 (the same poses, the same 7 coordinates, a warm
   C++ workspace): through `msk.MuscleGeometry` (a warm workspace too) and through the function
   `msk.lengths_and_moment_arms`, which makes its workspace per call.
2. 1000 poses in one call against `msk-ma` on the same 1000 poses (its own "ms per frame").
This machine's speed drifts from minute to minute, so each repetition times the C++ side and then
the Python side right after it, and the ratio is taken within the repetition; the median is reported.
"""

import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import msk

ROOT = pathlib.Path(__file__).resolve().parents[1]
MOBL = str(ROOT / "models/mobl_arms/MOBL_ARMS_41.osim")
COORDS = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"]
# bench_motion.cpp's Pose(): centre + amplitude sin(2π f t + φ), degrees.
WAVES = [(40, 30, 0.5, 0), (60, 25, 0.7, 0.3), (10, 30, 0.9, 0.6), (60, 35, 1.1, 0.9), (0, 40, 0.6, 1.2), (5, 8, 1.3, 1.5), (0, 30, 0.8, 1.8)]


def poses(model, count):
    q = np.tile(model.default_coordinates(), (count, 1))
    t = 0.01 * (np.arange(count) % 200)
    for name, (c, a, f, p) in zip(COORDS, WAVES):
        q[:, model.coordinate_names.index(name)] = np.radians(c + a * np.sin(2 * np.pi * f * t + p))
    return t, q


def cpp_per_pose(build):
    out = subprocess.run([str(build / "benchmarks/bench_motion"), "--benchmark_filter=^BM_LengthsAndMomentArmsPerPose/0$", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], capture_output=True, text=True, check=True).stdout
    b = json.loads(out)["benchmarks"][0]
    assert b["time_unit"] == "ms"
    return b["real_time"]


def python_per_pose(call, q, seconds=0.5):
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        call(q[n % len(q)])
        n += 1
    return (time.perf_counter() - start) / n * 1e3


def cli_per_pose(build, motion, out):
    r = subprocess.run([str(build / "apps/msk-ma"), "--model", MOBL, "--coordinates", motion, "-o", out], capture_output=True, text=True, check=True)
    return float(re.search(r"([0-9.]+) ms per frame", r.stdout + r.stderr).group(1))


def main():
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--build", default=str(ROOT / "build"))
    args.add_argument("--repetitions", type=int, default=5)
    a = args.parse_args()
    build = pathlib.Path(a.build)
    model = msk.Model.load(MOBL)
    _, q200 = poses(model, 200)
    _, q1000 = poses(model, 1000)  # the reach's 200 poses five times over
    tmp = pathlib.Path(tempfile.mkdtemp())
    motion = str(tmp / "poses.mot")
    msk.write_sto(motion, model.table_from(np.arange(1000) * 0.01, q1000))
    geometry = msk.MuscleGeometry(model, coordinates=COORDS)
    single, per_call, batch = [], [], []
    for r in range(a.repetitions):
        c = cpp_per_pose(build)
        p = python_per_pose(geometry.lengths_and_moment_arms, q200)
        f = python_per_pose(lambda x: msk.lengths_and_moment_arms(model, x, coordinates=COORDS), q200)
        single.append(p / c)
        per_call.append(f / c)
        cli = cli_per_pose(build, motion, str(tmp / f"ma{r}"))
        start = time.perf_counter()
        msk.lengths_and_moment_arms(model, q1000)  # the CLI's coordinates: every independent one
        b = (time.perf_counter() - start) / 1000 * 1e3
        batch.append(b / cli)
        print(f"repetition {r + 1}: one pose per call {p:.3f} ms (MuscleGeometry), {f:.3f} ms (function) vs C++ {c:.3f} ms "
              f"({p / c:.3f}x, {f / c:.3f}x); "
              f"1000 poses in one call {b:.3f} ms/pose vs msk-ma {cli:.3f} ms/pose ({b / cli:.3f}x)")
    print(f"median: one pose per call {statistics.median(single):.3f}x the C++ benchmark through MuscleGeometry, "
          f"{statistics.median(per_call):.3f}x through the function; "
          f"1000 poses in one call {statistics.median(batch):.3f}x msk-ma per pose")


if __name__ == "__main__":
    sys.exit(main())
