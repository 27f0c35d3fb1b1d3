#!/usr/bin/env python3
"""Writes tests/fixtures/scipy/torus_search.csv: where MINPACK's lmdif (SciPy's leastsq, the
same Fortran-derived code OpenSim's lmdif_C is) stops on OpenSim 4.6's WrapTorus residual, with
OpenSim's settings (ftol = xtol = 1e-4, gtol = 0, 500 calls, epsfcn = 0, step factor 0.2, mode
1), started at u = 0 from p1 towards p2. Random end points in a 0.2 m box and circle radii of
1–3 cm, plus ECRL's segment at flexion step 194 of the sweep fixture. The residual is evaluated
term by term in OpenSim's order. Needs SciPy; the tests only read the CSV.

    python3 scripts/make_minpack_fixture.py"""
import math
import pathlib

import numpy as np
import scipy
from scipy.optimize import leastsq


def residual(q, p1, p2, r):
    u = float(q[0])
    mag = math.sqrt((p2[0] - p1[0]) ** 2 + (p2[1] - p1[1]) ** 2 + (p2[2] - p1[2]) ** 2)
    nx, ny, nz = (p2[0] - p1[0]) / mag, (p2[1] - p1[1]) / mag, (p2[2] - p1[2]) / mag
    c2 = 2.0 * (p1[0] * nx + p1[1] * ny + p1[2] * nz)
    c3 = p1[0] * nx + p1[1] * ny
    c4 = nx * nx + ny * ny
    c5 = p1[0] * p1[0] + p1[1] * p1[1]
    return [c2 + 2.0 * u - 2.0 * r * (2.0 * c4 * u + 2.0 * c3) / math.sqrt(u * u * c4 + 2.0 * c3 * u + c5)]


def stop_point(p1, p2, r):
    q = leastsq(residual, [0.0], args=(p1, p2, r), ftol=1e-4, xtol=1e-4, gtol=0.0, maxfev=500, epsfcn=0.0, factor=0.2)[0]
    mag = math.sqrt(sum((b - a) ** 2 for a, b in zip(p1, p2)))
    return [p1[i] + q[0] * ((p2[i] - p1[i]) / mag) for i in range(3)]


rng = np.random.default_rng(4)
cases = [([0.0674597186959898, 0.06328761860528542, -0.27353784497498956],
          [0.025256331484936695, 0.02291987734627192, -0.10600485478289523], 0.016)]
for _ in range(1000):
    cases.append(([float(x) for x in rng.uniform(-0.1, 0.1, 3)], [float(x) for x in rng.uniform(-0.1, 0.1, 3)], float(rng.uniform(0.01, 0.03))))
out = pathlib.Path(__file__).resolve().parent.parent / "tests/fixtures/scipy/torus_search.csv"
with open(out, "w") as f:
    f.write("p1x,p1y,p1z,p2x,p2y,p2z,r,x,y,z\n")
    for p1, p2, r in cases:
        x = stop_point(p1, p2, r)
        f.write(",".join("%.17g" % v for v in p1 + p2 + [r] + x) + "\n")
readme = out.parent / "README.md"
text = readme.read_text()
if "torus_search.csv" not in text:
    readme.write_text(text.rstrip("\n") + "\n\n`torus_search.csv`: where MINPACK's lmdif (SciPy "
                      + scipy.__version__ + " `optimize.leastsq`) stops on OpenSim 4.6's WrapTorus residual with OpenSim's settings, written by `scripts/make_minpack_fixture.py`. Columns: p1, p2 (m), circle radius r (m), the stopping point x, y, z (m).\n")
print(len(cases), "cases written to", out)
