#!/usr/bin/env python3
"""Times msk-ik, msk-id and msk-so against OpenSim 4.6 on OpenSim's own gait10dof18musc walk
(tests/reference/opensim-models/gait10dof18musc: the setups as distributed), in the same run,
paired per repetition, and prints per-frame costs and their ratios.

    python3 scripts/bench_gait.py [--build build] [--reference tests/reference] [--reps 3]

Each repetition runs OpenSim's tool, then ours right after it, so that the machine's drift
(up to 2x from minute to minute here) cancels in the ratio. OpenSim's figure is its tool's run
time over its frame count (IK 151, ID 157, SO 64 frames); ours is the per-frame time the tool
prints (its frame loop, without start-up and file I/O) and, beside it, the whole process's wall
time over the same frames. OpenSim comes from PyPI (`pip install opensim`), never a dependency
of the project; without it the script prints our figures only."""
import os
import shutil
import statistics
import sys
import tempfile
import time

from bench_common import ROOT, parse_arguments, run_tool


def run_ours(cmd, cwd):
    t0 = time.perf_counter()
    per_frame, frames = run_tool(cmd, cwd)
    wall = time.perf_counter() - t0
    return per_frame, wall * 1e3 / (frames or 1)


def main():
    a = parse_arguments(__doc__)
    src = os.path.join(a.reference, "opensim-models", "gait10dof18musc")
    if not os.path.isdir(src):
        sys.exit(f"bench_gait: error: no gait10dof18musc folder at {src}")
    tmp = tempfile.mkdtemp(prefix="msk_bench_gait_")
    work = os.path.join(tmp, "gait")
    shutil.copytree(src, work)  # OpenSim writes beside its setups
    apps = os.path.join(a.build, "apps")
    ik_dir, id_dir, so_dir = (os.path.join(work, d) for d in ("IK", "ID", "osim46"))
    ours = {
        "IK": lambda: run_ours([os.path.join(apps, "msk-ik"), "--setup", "walk_Setup_IK.xml", "-o", os.path.join(tmp, "ik.mot")], ik_dir),
        "ID": lambda: run_ours([os.path.join(apps, "msk-id"), "--setup", "walk_Setup_ID.xml", "--coordinates",
                                "../osim46/subject01_walk_IK.mot", "-o", os.path.join(tmp, "id.sto")], id_dir),
        "SO": lambda: run_ours([os.path.join(apps, "msk-so"), "--setup", "walk_Setup_SO.xml", "-o", os.path.join(tmp, "so")], so_dir),
    }
    try:
        import opensim as osim
        osim.Logger.setLevelString("error")
    except ImportError:
        osim = None
        print("OpenSim not importable (pip install opensim): our figures only")

    def theirs(stage):
        if stage == "IK":
            os.chdir(ik_dir)
            tool = osim.InverseKinematicsTool("walk_Setup_IK.xml")
            tool.set_output_motion_file(os.path.join(tmp, "osim_ik.mot"))
            tool.setResultsDir(tmp)
            frames = 151
        elif stage == "ID":
            os.chdir(id_dir)
            tool = osim.InverseDynamicsTool("walk_Setup_ID.xml")
            tool.setCoordinatesFileName(os.path.join(so_dir, "subject01_walk_IK.mot"))
            tool.setResultsDir(tmp)
            frames = 157
        else:
            os.chdir(so_dir)
            tool = osim.AnalyzeTool("walk_Setup_SO.xml")
            tool.setResultsDir(os.path.join(tmp, "osim_so"))
            frames = 64
        t0 = time.perf_counter()
        tool.run()
        return (time.perf_counter() - t0) * 1e3 / frames

    print(f"{'stage':6s} {'msk ms/frame':>13s} {'(whole run)':>12s} {'OpenSim ms/frame':>17s} {'ratio':>7s} {'range':>12s}   "
          f"(median of {a.reps} paired repetitions)")
    for stage in ("IK", "ID", "SO"):
        loop, whole, osm, ratios = [], [], [], []
        for _ in range(a.reps):
            if osim is not None:
                osm.append(theirs(stage))
            l, w = ours[stage]()
            loop.append(l)
            whole.append(w)
            if osim is not None:
                ratios.append(osm[-1] / l)
        if osim is not None:
            print(f"{stage:6s} {statistics.median(loop):13.4f} {statistics.median(whole):12.4f} {statistics.median(osm):17.4f} "
                  f"{statistics.median(ratios):7.1f} {min(ratios):5.1f}-{max(ratios):<5.1f}")
        else:
            print(f"{stage:6s} {statistics.median(loop):13.4f} {statistics.median(whole):12.4f}")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
