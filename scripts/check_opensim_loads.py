#!/usr/bin/env python3
"""Checks that OpenSim 4.6 loads the models libmsk writes and sees the same model in them.

    python3 scripts/check_opensim_loads.py [--build build] [--out DIR]

For every model the tests load, `msk-model convert` writes it back; OpenSim (the `opensim`
package from PyPI, never a dependency of the project) then loads the original and the written
file, and at the default pose and at 5 random poses compares body origins, marker positions
and muscle-tendon lengths, and the total mass. Also loaded: a `msk-model thesis-arm` model and
`msk-scale`'s scaled and placed Rajagopal models (these compared with the model they came from
only for loading). Prints one line per model and exits 1 if OpenSim refuses a file or a
difference exceeds 1e-9."""
import argparse
import os
import random
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MODELS = ["models/mobl_arms/MOBL_ARMS_41.osim", "models/arm26/arm26.osim",
          "tests/reference/opensim-4.6/mobl/inputs/mobl41_thoraxwelded.osim",
          "tests/reference/opensim-models/gait10dof18musc/subject01.osim",
          "tests/reference/opensim-models/gait10dof18musc/osim46/subject01_with_reserves.osim",
          "tests/reference/opensim-models/rajagopal2016/Rajagopal2016.osim"]


def sample(osim, path, poses):
    model = osim.Model(path)
    state = model.initSystem()
    out = {"mass": model.getTotalMass(state)}
    coords = model.getCoordinateSet()
    for k, pose in enumerate([None] + poses):
        if pose is not None:
            for i in range(coords.getSize()):
                c = coords.get(i)
                if c.getName() in pose and not c.getLocked(state):
                    c.setValue(state, pose[c.getName()], False)
            model.assemble(state)
        model.realizePosition(state)
        for b in model.getBodySet():
            p = b.getPositionInGround(state)
            out[(k, "body", b.getName())] = [p.get(j) for j in range(3)]
        for m in model.getMarkerSet():
            p = m.getLocationInGround(state)
            out[(k, "marker", m.getName())] = [p.get(j) for j in range(3)]
        for m in model.getMuscles():
            out[(k, "muscle", m.getName())] = [m.getLength(state)]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    import opensim as osim
    osim.Logger.setLevelString("error")
    out = a.out or tempfile.mkdtemp(prefix="msk_written_")
    tool = lambda name: os.path.join(a.build, "apps", name)
    bad = 0
    for rel in MODELS:
        src = os.path.join(ROOT, rel)
        dst = os.path.join(out, os.path.basename(rel))
        subprocess.run([tool("msk-model"), "-q", "convert", "-m", src, "-o", dst], check=True)
        model = osim.Model(src)
        state = model.initSystem()
        rng = random.Random(11)
        poses = []
        for _ in range(5):
            pose = {}
            for c in model.getCoordinateSet():
                lo, hi = c.getRangeMin(), c.getRangeMax()
                if hi > lo and hi - lo < 20 and not c.getLocked(state):
                    pose[c.getName()] = rng.uniform(lo, hi)
            poses.append(pose)
        x, y = sample(osim, src, poses), sample(osim, dst, poses)
        worst = max(abs(u - v) for key in x if key != "mass" for u, v in zip(x[key], y.get(key, [float("inf")])))
        worst = max(worst, abs(x["mass"] - y["mass"]))
        ok = worst <= 1e-9
        bad += not ok
        print(f"{'ok ' if ok else 'BAD'} {rel}: OpenSim loads the written file; {len(x) - 1} bodies/markers/muscle lengths over 6 poses, worst difference {worst:.3g}")
    extra = [("thesis-arm", [tool("msk-model"), "-q", "thesis-arm", "-m", os.path.join(ROOT, MODELS[0]), "--humerus", "0.31", "--forearm", "0.27",
                             "--body-mass", "75", "-o", os.path.join(out, "thesis_arm.osim")], os.path.join(out, "thesis_arm.osim"))]
    scale = os.path.join(ROOT, "tests/reference/opensim-models/rajagopal2016/pipeline_walk/Scale/scale_setup_walk_scaleOnly.xml")
    scaled = os.path.join(out, "rajagopal_scaled.osim")
    extra.append(("msk-scale", [tool("msk-scale"), "-q", "--setup", scale, "--results-dir", out, "--scaled-model", scaled, "-o",
                                os.path.join(out, "rajagopal_scaled_placed.osim")], os.path.join(out, "rajagopal_scaled_placed.osim")))
    for name, cmd, path in extra:
        subprocess.run(cmd, check=True)
        try:
            m = osim.Model(path)
            s = m.initSystem()
            print(f"ok  {name}: OpenSim loads {os.path.basename(path)} ({m.getNumBodies()} bodies, {m.getMuscles().getSize()} muscles, mass {m.getTotalMass(s):.6g} kg)")
        except Exception as e:  # noqa: BLE001 - report and count
            bad += 1
            print(f"BAD {name}: OpenSim refuses {path}: {e}")
    # Our ModelScaler's model against OpenSim's own scaling of the same setup, both in OpenSim.
    theirs = os.path.join(ROOT, "tests/reference/opensim-models/rajagopal2016/pipeline_walk/osim46/subject_scaleOnly_walk.osim")
    model = osim.Model(theirs)
    state = model.initSystem()
    rng = random.Random(5)
    poses = [{c.getName(): rng.uniform(c.getRangeMin(), c.getRangeMax()) for c in model.getCoordinateSet()
              if c.getRangeMax() - c.getRangeMin() < 20 and not c.getLocked(state)} for _ in range(5)]
    x, y = sample(osim, theirs, poses), sample(osim, scaled, poses)
    common = [k for k in x if k != "mass" and k in y]
    worst = max(abs(u - v) for k in common for u, v in zip(x[k], y[k]))
    ok = worst <= 1e-9 and abs(x["mass"] - y["mass"]) <= 1e-9
    bad += not ok
    print(f"{'ok ' if ok else 'BAD'} msk-scale vs OpenSim's ScaleTool (Rajagopal scaleOnly, in OpenSim): {len(common)} bodies/markers/muscle lengths over 6 poses, "
          f"worst difference {worst:.3g} m, masses {x['mass']:.10g} / {y['mass']:.10g} kg")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
