#!/usr/bin/env python3
"""Writes tests/fixtures/opensim_sweeps/moment_arm_jumps.csv: where OpenSim 4.6's own moment arms
jump. Each independent coordinate of MoBL-ARMS 4.1 is swept over its range in 0.1° steps from a
base pose (the others held, dependent coordinates following their couplers); at every step
OpenSim's −dL/dq (central difference, h = 1e-6 rad) about the swept coordinate is taken for all
50 muscles, and every (coordinate, step, muscle) where it changes by more than 2 mm to the next
step, or is not finite, is listed: the places where OpenSim's lengths are not continuous to
first order. The test sweeps the same grid and requires our moment arms to change by at most
2 mm between neighbouring steps everywhere else. Needs OpenSim 4.6 (pip install opensim).

    python3 scripts/make_sweep_fixture.py"""
import math
import pathlib

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
BASE = {"elv_angle": 0.6, "shoulder_elv": 0.9, "shoulder_rot": 0.3, "elbow_flexion": 1.0, "pro_sup": 0.2, "deviation": 0.05, "flexion": 0.1}
STEP = math.radians(0.1)
H = 1e-6
osim.Logger.setLevelString("error")
m = osim.Model(str(ROOT / "models/mobl_arms/MOBL_ARMS_41.osim"))
s = m.initSystem()
cs = m.getCoordinateSet()
cset = m.getConstraintSet()
couplers = []
for i in range(cset.getSize()):
    c = osim.CoordinateCouplerConstraint.safeDownCast(cset.get(i))
    if c is not None:
        couplers.append((c.getFunction(), c.getIndependentCoordinateNames().get(0), c.getDependentCoordinateName()))
muscles = [m.getMuscles().get(i) for i in range(m.getMuscles().getSize())]


def lengths(q):
    for n, v in q.items():
        cs.get(n).setValue(s, v, False)
    for f, ind, dep in couplers:
        cs.get(dep).setValue(s, f.calcValue(osim.Vector(1, cs.get(ind).getValue(s))), False)
    m.realizePosition(s)
    return [mu.getLength(s) for mu in muscles]


out = ROOT / "tests/fixtures/opensim_sweeps"
out.mkdir(parents=True, exist_ok=True)
rows = []
for coord in BASE:
    c = cs.get(coord)
    lo, hi = c.getRangeMin(), c.getRangeMax()
    n = int(math.floor((hi - lo) / STEP + 1e-9)) + 1
    prev = None
    for k in range(n):
        q = dict(BASE)
        q[coord] = lo + k * STEP
        qp, qm = dict(q), dict(q)
        qp[coord] += H
        qm[coord] -= H
        lp, lm = lengths(qp), lengths(qm)
        r = [-(a - b) / (2 * H) for a, b in zip(lp, lm)]
        if prev is not None:
            for j, mu in enumerate(muscles):
                d = r[j] - prev[j]
                if not (abs(d) <= 2e-3):
                    rows.append((coord, k - 1, mu.getName()))
        prev = r
    print(coord, n, "steps")
with open(out / "moment_arm_jumps.csv", "w") as f:
    f.write("# coordinate, step (from range_min in 0.1 deg steps; the jump is between this step and the next), muscle\n")
    f.write("# base pose (rad): " + " ".join(f"{k}={v}" for k, v in BASE.items()) + "\n")
    for coord, k, mu in rows:
        f.write(f"{coord},{k},{mu}\n")
(out / "README.md").write_text(
    "Where OpenSim 4.6's moment arms (its −dL/dq, h = 1e-6 rad) jump by more than 2 mm between\n"
    "neighbouring 0.1° steps of a sweep of each independent coordinate of MoBL-ARMS 4.1 from a\n"
    "base pose. Written by `scripts/make_sweep_fixture.py`; see its docstring.\n")
print(len(rows), "jumps written to", out)
