#!/usr/bin/env python3
"""Plots of a coupled trial analysed by msk-trial (needs matplotlib), like seed Fig 5.3/5.14:
joint angles and torques against the truth, activations against the EMG envelopes, and the
hand path. Adds PNGs to the analysis folder and links them from its report.md.

    python3 scripts/plot_trial.py TRIAL_DIR ANALYSIS_DIR"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COORDS = ["elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"]
EMG = {"BIC": "BIClong", "TRI": "TRIlong", "DELT1": "DELT1", "DELT2": "DELT2", "DELT3": "DELT3"}


def read_sto(path):
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.strip() == "endheader") + 1
    labels = lines[start].split("\t")
    cols = {l: [] for l in labels}
    for l in lines[start + 1:]:
        if not l.strip():
            continue
        for lab, v in zip(labels, l.split("\t")):
            cols[lab].append(float(v))
    return cols


def rotation_zyx(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll), as cli/placement builds it; rows of the result index the
    arm ground, columns the robot world."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def main(trial, out):
    ik, tq = read_sto(os.path.join(out, "ik.mot")), read_sto(os.path.join(trial, "truth_coordinates.mot"))
    idd, tid = read_sto(os.path.join(out, "id.sto")), read_sto(os.path.join(trial, "truth_id.sto"))
    act, tact = read_sto(os.path.join(out, "StaticOptimization_activation.sto")), read_sto(os.path.join(trial, "truth_activation.sto"))
    figs = []
    fig, axes = plt.subplots(2, len(COORDS), figsize=(2.6 * len(COORDS), 5), squeeze=False)
    for k, c in enumerate(COORDS):
        axes[0][k].plot(tq["time"], tq[c], "k-", label="truth")
        axes[0][k].plot(ik["time"], ik[c], "r--", label="msk-trial")
        axes[0][k].set_title(c, fontsize=8)
        m = c + ("_force" if c in ("deviation", "flexion") else "_moment")
        axes[1][k].plot(tid["time"], tid[m], "k-")
        axes[1][k].plot(idd["time"], idd[m], "r--")
    axes[0][0].set_ylabel("angle")
    axes[1][0].set_ylabel("generalized force")
    axes[0][0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trial_kinematics_dynamics.png"), dpi=110)
    figs.append(("Joint angles and generalized forces against the truth", "trial_kinematics_dynamics.png"))
    env_path = os.path.join(out, "emg_envelopes.sto")
    if os.path.exists(env_path):
        env = read_sto(env_path)
        fig, axes = plt.subplots(1, len(EMG), figsize=(2.8 * len(EMG), 2.6), squeeze=False)
        for k, (ch, mus) in enumerate(EMG.items()):
            peak = max(max(act[mus]), 1e-9)
            axes[0][k].plot(env["time"], env[ch], color="0.6", label="EMG envelope (normalised)")
            axes[0][k].plot(act["time"], [a / peak for a in act[mus]], "r-", label="SO activation (normalised)")
            axes[0][k].plot(tact["time"], [a / max(max(tact[mus]), 1e-9) for a in tact[mus]], "k--", label="truth")
            axes[0][k].set_title(f"{ch} / {mus}", fontsize=8)
        axes[0][0].legend(fontsize=5)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "trial_activation_emg.png"), dpi=110)
        figs.append(("Activations against the EMG envelopes (seed Fig 5.3/5.14)", "trial_activation_emg.png"))
    # The hand path in the robot's world (the plane of the reach), and the inferred intent.
    load = read_sto(os.path.join(out, "hand_load.mot"))
    with open(os.path.join(trial, "trial.json")) as f:
        x, y, z, roll, pitch, yaw = json.load(f)["robot_in_ground"]
    R = rotation_zyx(roll, pitch, yaw)
    world = [[sum(R[r][c] * (p[r] - o) for r, o in zip(range(3), (x, y, z))) for c in range(3)]
             for p in zip(load["hand_force_px"], load["hand_force_py"], load["hand_force_pz"])]
    fig, ax = plt.subplots(figsize=(4, 3.4))
    ax.plot([w[0] for w in world], [w[1] for w in world], "k-", label="handle (grip point)")
    intent_path = os.path.join(out, "intent.sto")
    if os.path.exists(intent_path):
        intent = read_sto(intent_path)
        ax.plot(intent["x"], intent["y"], "r--", label="inferred intent")
        if "x_lower" in intent:  # msk-trial --intent-samples: the posterior's 95 % band, drawn as
            # the polygon through the lower band one way and the upper band back (per-axis bands:
            # a box at each sample, whose outline this traces)
            xs = list(intent["x_lower"]) + list(intent["x_upper"])[::-1]
            ys = list(intent["y_lower"]) + list(intent["y_upper"])[::-1]
            ax.fill(xs, ys, color="r", alpha=0.15, lw=0, label="95 % band (posterior samples)")
    ax.set_xlabel("x (m, robot world)")
    ax.set_ylabel("y (m)")
    ax.set_title("hand path", fontsize=9)
    ax.axis("equal")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trial_hand_path.png"), dpi=110)
    figs.append(("The hand's path and the inferred intent", "trial_hand_path.png"))
    with open(os.path.join(out, "report.md"), "a") as f:
        f.write("\n## Plots\n\n")
        for title, png in figs:
            f.write(f"![{title}]({png})\n\n")
    print("wrote", ", ".join(p for _, p in figs), "into", out)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
