#!/usr/bin/env python3
"""Writes tests/fixtures/opensim_single_wrap/lengths.csv: OpenSim 4.6's MTU length of every MoBL-ARMS
4.1 muscle with only one of its wrap objects active, for each of its wrap objects, at the first 50
poses of tests/reference/opensim-4.6/mobl/moment_arms_seed1.csv. With one surface at a time the
multi-wrap iteration still runs (OpenSim counts the path's wraps, active or not), but no surface
moves another's end points: the comparison isolates each of OpenSim's wrap rules. Needs OpenSim 4.6
(pip install opensim).

    python3 scripts/make_single_wrap_fixture.py [--reference tests/reference]"""
import argparse
import csv
import pathlib

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--reference", default=str(ROOT / "tests" / "reference"))
a = ap.parse_args()
osim.Logger.setLevelString("error")
NAMES = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"]
rows = list(csv.DictReader(open(pathlib.Path(a.reference) / "opensim-4.6/mobl/moment_arms_seed1.csv")))
poses = {}
for r in rows:
    if int(r["pose_id"]) < 50:
        poses[int(r["pose_id"])] = [float(r[n]) for n in NAMES]
model_path = str(ROOT / "models/mobl_arms/MOBL_ARMS_41.osim")
base = osim.Model(model_path)
base.initSystem()
plan = []
for i in range(base.getMuscles().getSize()):
    mu = base.getMuscles().get(i)
    ws = mu.getGeometryPath().getWrapSet()
    wraps = [ws.get(k).getWrapObject().getName() for k in range(ws.getSize())]
    for w in wraps:
        plan.append((mu.getName(), w, wraps))
out = ROOT / "tests/fixtures/opensim_single_wrap"
out.mkdir(parents=True, exist_ok=True)
with open(out / "lengths.csv", "w") as f:
    f.write("muscle,wrap,pose,length\n")
    for name, keep, wraps in plan:
        m = osim.Model(model_path)
        s = m.initSystem()
        for w in wraps:
            if w != keep:
                wo = None
                for b in range(m.getBodySet().getSize()):
                    body = m.getBodySet().get(b)
                    ws_ = body.getWrapObjectSet()
                    for k in range(ws_.getSize()):
                        if ws_.get(k).getName() == w:
                            wo = ws_.get(k)
                if wo is not None:
                    wo.set_active(False)
        s = m.initSystem()
        cs = m.getCoordinateSet()
        couplers = []
        cset = m.getConstraintSet()
        for i in range(cset.getSize()):
            c = osim.CoordinateCouplerConstraint.safeDownCast(cset.get(i))
            if c is not None:
                couplers.append((c.getFunction(), c.getIndependentCoordinateNames().get(0), c.getDependentCoordinateName()))
        gp = m.getMuscles().get(name).getGeometryPath()
        for pid in sorted(poses):
            for n, v in zip(NAMES, poses[pid]):
                cs.get(n).setValue(s, v, False)
            for fn, ind, dep in couplers:
                cs.get(dep).setValue(s, fn.calcValue(osim.Vector(1, cs.get(ind).getValue(s))), False)
            m.realizePosition(s)
            f.write(f"{name},{keep},{pid},{gp.getLength(s):.10g}\n")
        print(name, keep)
(out / "README.md").write_text(
    "OpenSim 4.6 (PyPI) MTU lengths of every MoBL-ARMS 4.1 muscle with one of its wrap objects active\n"
    "at a time, at the first 50 poses of `tests/reference/opensim-4.6/mobl/moment_arms_seed1.csv`.\n"
    "Written by `scripts/make_single_wrap_fixture.py`; see its docstring.\n")
