#!/usr/bin/env python3
"""Writes tests/fixtures/opensim_so_tight/: OpenSim 4.6's StaticOptimization on the arm26 tutorial
(the setups in tests/reference/opensim-4.6/arm26/SO_*), run again with the optimizer's
convergence criterion tightened from 1e-4 to 1e-10. The shared reference stops its interior-point
solver at 1e-4, which leaves its forces up to 2.45 N from the optimum; this fixture is the
converged answer of the same problem. Needs OpenSim 4.6 (pip install opensim); the tests only
read the .sto files.

    python3 scripts/make_so_tight_fixture.py [--reference tests/reference]"""
import argparse
import pathlib
import re
import shutil
import tempfile

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--reference", default=str(ROOT / "tests" / "reference"))
a = ap.parse_args()
ref = pathlib.Path(a.reference)
out = ROOT / "tests/fixtures/opensim_so_tight"
out.mkdir(parents=True, exist_ok=True)
osim.Logger.setLevelString("error")
with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    # The setups name ../inputs/arm26.osim and ../IK/arm26_InverseKinematics.mot.
    (tmp / "inputs").mkdir()
    (tmp / "IK").mkdir()
    (tmp / "run").mkdir()
    shutil.copy(ROOT / "models/arm26/arm26.osim", tmp / "inputs/arm26.osim")
    shutil.copy(ROOT / "data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot", tmp / "IK")
    for case in ("physiological", "nonphysiological"):
        setup = (ref / f"opensim-4.6/arm26/SO_{case}/arm26_Setup_StaticOptimization_used.xml").read_text()
        setup = re.sub(r"<optimizer_convergence_criterion>[^<]*<", "<optimizer_convergence_criterion>1e-10<", setup)
        setup = re.sub(r"<results_directory>[^<]*<", f"<results_directory>{case}<", setup)
        path = tmp / "run" / f"setup_{case}.xml"
        path.write_text(setup)
        osim.AnalyzeTool(str(path)).run()
        for kind in ("activation", "force"):
            shutil.copy(tmp / "run" / case / f"arm26_StaticOptimization_{kind}.sto", out / f"{case}_{kind}.sto")
(out / "README.md").write_text(
    "OpenSim 4.6 (PyPI) StaticOptimization on the arm26 tutorial, the setups of\n"
    "`tests/reference/opensim-4.6/arm26/SO_*` with `optimizer_convergence_criterion` 1e-10\n"
    "instead of 1e-4. Written by `scripts/make_so_tight_fixture.py`.\n")
print("wrote", out)
