#!/usr/bin/env python3
"""Times msk-ik, msk-id, msk-ma and msk-so against OpenSim 4.6 on the same MoBL-ARMS inputs, in the same run,
and prints per-frame costs and their ratios.

    python3 scripts/bench_opensim.py [--build build] [--reference tests/reference] [--reps 3]

OpenSim comes from PyPI (`pip install opensim`); it is never a dependency of the project. Without
it the script prints our figures only. The google-benchmark programs (build/benchmarks/bench_*)
give the library-level per-call costs without file I/O."""
import os
import re
import statistics
import sys
import tempfile
import time

from bench_common import ROOT, parse_arguments, run_tool


def run_ours(cmd):
    return run_tool(cmd)[0]


def main():
    a = parse_arguments(__doc__)
    ref = os.path.join(a.reference, "opensim-4.6", "mobl")
    model = os.path.join(ROOT, "models", "mobl_arms", "MOBL_ARMS_41.osim")
    trc = os.path.join(ref, "synthetic_markers.trc")
    mot = os.path.join(ref, "synthetic_motion.mot")
    loads = os.path.join(ref, "inputs", "hand_load_ExternalLoads.xml")
    for f in (trc, mot, loads):
        if not os.path.exists(f):
            sys.exit(f"missing reference input {f} (the repository copies them under tests/reference/)")
    tmp = tempfile.mkdtemp(prefix="msk_bench_")
    ik = [run_ours([os.path.join(a.build, "apps", "msk-ik"), "--model", model, "--markers", trc, "-o", os.path.join(tmp, "ik.mot")])
          for _ in range(a.reps)]
    idt = [run_ours([os.path.join(a.build, "apps", "msk-id"), "--model", model, "--coordinates", mot, "--external-loads", loads,
                     "-o", os.path.join(tmp, "id.sto")]) for _ in range(a.reps)]
    welded = os.path.join(ref, "inputs", "mobl41_thoraxwelded.osim")
    so = [run_ours([os.path.join(a.build, "apps", "msk-so"), "--model", welded, "--coordinates", mot, "--external-loads", loads,
                    "--objective", "opensim", "-o", os.path.join(tmp, "so")]) for _ in range(a.reps)]
    def run_ma():
        return run_ours([os.path.join(a.build, "apps", "msk-ma"), "--model", model, "--coordinates", mot, "-o", os.path.join(tmp, "ma")])
    ours = {"IK": statistics.median(ik), "ID": statistics.median(idt), "SO": statistics.median(so)}
    ma, ma_ratios = [], []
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
        # Static optimisation: OpenSim's own run on the welded model (its setup from the reference).
        text = open(os.path.join(ref, "SO_phys", "mobl_Setup_SO_used.xml")).read()
        for tag, value in (("model_file", welded), ("coordinates_file", mot), ("external_loads_file", loads),
                           ("results_directory", os.path.join(tmp, "osim_so"))):
            text = re.sub(f"<{tag}>[^<]*</{tag}>", f"<{tag}>{value}</{tag}>", text)
        setup = os.path.join(tmp, "so_setup.xml")
        with open(setup, "w") as f:
            f.write(text)
        times = []
        for _ in range(max(1, min(a.reps, 2))):
            tool = osim.AnalyzeTool(setup)
            t0 = time.perf_counter()
            tool.run()
            times.append((time.perf_counter() - t0) * 1e3 / 201)
        theirs["SO"] = statistics.median(times)
        # Lengths and the moment-arm matrix (7 independent coordinates) per pose.
        state = m.initSystem()
        mus = m.getMuscles()
        coords = [m.getCoordinateSet().get(n) for n in ("elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion")]
        motion = osim.TimeSeriesTable(mot)
        labels = list(motion.getColumnLabels())
        # On a shared machine the speed of both drifts from minute to minute, so each repetition
        # times OpenSim on every 10th pose and msk-ma right after it, and the ratio is taken per
        # repetition (its median is reported, with the range).
        rep_medians = []
        for _ in range(a.reps):
            times = []
            for r in range(0, motion.getNumRows(), 10):
                row = motion.getRowAtIndex(r)
                for j, lab in enumerate(labels):
                    c = m.getCoordinateSet().get(lab)
                    v = row[j]
                    if c.getMotionType() == 1:  # rotational: the file is in degrees
                        v = v * 3.141592653589793 / 180
                    c.setValue(state, v, False)
                m.assemble(state)
                t0 = time.perf_counter()
                for i in range(mus.getSize()):
                    mu = mus.get(i)
                    mu.getLength(state)
                    for c in coords:
                        mu.computeMomentArm(state, c)
                times.append((time.perf_counter() - t0) * 1e3)
            rep_medians.append(statistics.median(times))
            ma.append(run_ma())
            ma_ratios.append(rep_medians[-1] / ma[-1])
        theirs["MA"] = statistics.median(rep_medians)
    if not ma:  # no OpenSim: our own runs only
        ma = [run_ma() for _ in range(a.reps)]
    ours["MA"] = statistics.median(ma)
    print(f"{'stage':6s} {'msk ms/frame':>14s} {'OpenSim ms/frame':>18s} {'ratio':>8s}   (median of {a.reps}, whole tool runs incl. file I/O)")
    for k in ("IK", "ID", "MA", "SO"):
        t = theirs.get(k)
        print(f"{k:6s} {ours[k]:14.4f} {t if t else float('nan'):18.4f} {t / ours[k] if t else float('nan'):8.1f}")
    if ma_ratios:
        print(f"MA ratio per repetition (OpenSim, then msk-ma right after): median {statistics.median(ma_ratios):.1f}, "
              f"range {min(ma_ratios):.1f}-{max(ma_ratios):.1f} over {len(ma_ratios)}")


if __name__ == "__main__":
    main()
