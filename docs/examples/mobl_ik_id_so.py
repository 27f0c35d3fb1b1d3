"""MoBL-ARMS from Python: IK -> ID -> static optimisation on the synthetic reach, activations plotted.

    PYTHONPATH=build/python python3 docs/examples/mobl_ik_id_so.py [OUTPUT_DIR]

(or with the package pip installed). The inputs are the OpenSim 4.6 reference run copied into
tests/reference/opensim-4.6/mobl: the thorax-welded MoBL-ARMS 4.1, markers of a synthetic reach
and a hand load. Prints how far the activations are from OpenSim's own StaticOptimization on the
same motion, and writes mobl_activations.png. Exits non-zero if a step fails.
"""

import pathlib
import sys

import numpy as np

import msk

root = pathlib.Path(__file__).resolve().parents[2]
ref = root / "tests/reference/opensim-4.6/mobl"
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/python_example")
model_file = str(ref / "inputs/mobl41_thoraxwelded.osim")

model = msk.Model.load(model_file)
print(model)

# Inverse kinematics from the synthetic markers, with progress every 50 frames.
ik = msk.run_ik(model=model_file, markers=str(ref / "synthetic_markers.trc"), output=str(out / "ik.mot"),
                progress=lambda done, total: done % 50 == 0 and print(f"  IK {done}/{total}"))
print(ik.summary)
ik.write()
q = model.coordinates_from(ik.outputs[str(out / "ik.mot")])

# Inverse dynamics with the hand load, then static optimisation on the same motion.
loads = str(ref / "inputs/hand_load_ExternalLoads.xml")
id_run = msk.run_id(model=model_file, coordinates=str(out / "ik.mot"), external_loads=loads, output=str(out / "id.sto"))
print(id_run.summary)
so = msk.run_so(setup=str(ref / "SO_phys/mobl_Setup_SO_used.xml"), model=model_file, coordinates=str(out / "ik.mot"),
                external_loads=loads, output=str(out / "so"))
print(so.summary)
so.write()
activation = next(t for path, t in so.outputs.items() if path.endswith("_activation.sto"))

# Against OpenSim's activations on the reference motion (ours come from our own IK of its markers).
opensim = msk.read_sto(str(ref / "SO_phys/mobl_StaticOptimization_activation.sto"))
muscles = [m for m in model.muscle_names if m in opensim.labels]
ours = np.column_stack([activation.column(m) for m in muscles])
theirs = np.column_stack([np.interp(activation.time, opensim.time, opensim.column(m)) for m in muscles])
print(f"activations vs OpenSim 4.6: median |difference| {np.median(np.abs(ours - theirs)):.4f}, "
      f"{np.mean(np.abs(ours - theirs) < 0.05) * 100:.1f} % within 0.05")

L, R = msk.lengths_and_moment_arms(model, q[::20])
print(f"moment arms over {L.shape[0]} poses: {R.shape[1]} muscles x {R.shape[2]} coordinates")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed: no plot")
else:
    strongest = np.argsort(-ours.max(axis=0))[:8]
    fig, ax = plt.subplots(figsize=(8, 4))
    for j in strongest:
        ax.plot(activation.time, ours[:, j], label=muscles[j])
        ax.plot(activation.time, theirs[:, j], "k:", lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("activation")
    ax.set_title("MoBL-ARMS static optimisation (dotted: OpenSim 4.6)")
    ax.legend(ncol=4, fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "mobl_activations.png", dpi=100)
    print(f"wrote {out / 'mobl_activations.png'}")
if ik.failed or so.failed:
    sys.exit(f"{ik.failed} IK and {so.failed} SO frames failed")
