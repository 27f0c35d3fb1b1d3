#!/usr/bin/env python3
"""Times msk-ik and msk-id against OpenSim 4.6 on the same MoBL-ARMS inputs, in the same run,
and prints per-frame costs and their ratios.

    python3 scripts/bench_opensim.py [--build build] [--shared ../shared] [--reps 3]

OpenSim comes from PyPI (`pip install opensim`); it is never a dependency of the project. Without
it the script prints our figures only. The google-benchmark programs (build/benchmarks/bench_*)
give the library-level per-call costs without file I/O."""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run_ours(cmd):
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    m = re.search(r"([0-9.]+) ms per frame", out.stderr)
    return float(m.group(1)) if m else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"))
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    ref = os.path.join(a.shared, "reference", "opensim-4.6", "mobl")
    model = os.path.join(ROOT, "models", "mobl_arms", "MOBL_ARMS_41.osim")
    trc = os.path.join(ref, "synthetic_markers.trc")
    mot = os.path.join(ref, "synthetic_motion.mot")
    loads = os.path.join(ref, "inputs", "hand_load_ExternalLoads.xml")
    for f in (trc, mot, loads):
        if not os.path.exists(f):
            sys.exit(f"missing reference input {f} (is ../shared beside the project?)")
    tmp = tempfile.mkdtemp(prefix="msk_bench_")
    ik = [run_ours([os.path.join(a.build, "apps", "msk-ik"), "--model", model, "--markers", trc, "-o", os.path.join(tmp, "ik.mot")])
          for _ in range(a.reps)]
    idt = [run_ours([os.path.join(a.build, "apps", "msk-id"), "--model", model, "--coordinates", mot, "--external-loads", loads,
                     "-o", os.path.join(tmp, "id.sto")]) for _ in range(a.reps)]
    ours = {"IK": statistics.median(ik), "ID": statistics.median(idt)}
    theirs = {}
    try:
        import opensim as osim  # noqa: F401
    except ImportError:
        osim = None
        print("OpenSim not importable (pip install opensim): our figures only")
    if osim is not None:
        osim.Logger.setLevelString("error")
        m = osim.Model(model)
        m.initSystem()
        times = []
        for _ in range(a.reps):
            tool = osim.InverseKinematicsTool()
            tool.setModel(m)
            tool.setMarkerDataFileName(trc)
            tool.setStartTime(0)
            tool.setEndTime(2)
            tool.set_accuracy(1e-5)
            tool.setOutputMotionFileName(os.path.join(tmp, "osim_ik.mot"))
            tool.setResultsDir(tmp)
            t0 = time.perf_counter()
            tool.run()
            times.append((time.perf_counter() - t0) * 1e3 / 201)
        theirs["IK"] = statistics.median(times)
        times = []
        for _ in range(a.reps):
            tool = osim.InverseDynamicsTool()
            tool.setModel(m)
            tool.setCoordinatesFileName(mot)
            tool.setExternalLoadsFileName(loads)
            tool.setStartTime(0)
            tool.setEndTime(2)
            excl = osim.ArrayStr()
            excl.append("Muscles")
            tool.setExcludedForces(excl)
            tool.setResultsDir(tmp)
            tool.setOutputGenForceFileName("osim_id.sto")
            t0 = time.perf_counter()
            tool.run()
            times.append((time.perf_counter() - t0) * 1e3 / 201)
        theirs["ID"] = statistics.median(times)
    print(f"{'stage':6s} {'msk ms/frame':>14s} {'OpenSim ms/frame':>18s} {'ratio':>8s}   (median of {a.reps}, whole tool runs incl. file I/O)")
    for k in ("IK", "ID"):
        t = theirs.get(k)
        print(f"{k:6s} {ours[k]:14.4f} {t if t else float('nan'):18.4f} {t / ours[k] if t else float('nan'):8.1f}")


if __name__ == "__main__":
    main()
