#!/usr/bin/env python3
"""Plots of a grip calibration session analysed by msk-emg session (needs matplotlib), like
thesis Fig 5.11-5.13: the window pairs with the fitted grip model (isometric trials, outliers
marked; exercise trials), the smoothed Welch PSD of each third of the 100 % trials, and the
measured grip against the instructed level. Adds PNGs to the calibration folder and links them
from its report.md.

    python3 scripts/plot_grip_session.py SESSION_DIR CALIBRATION_DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def model_curve(m):
    """F(E) = F_k + s (E - E_k), s_low below the knee and s_high above it, over [0, 1]."""
    xs = [i / 100 for i in range(101)]
    ys = [m["knee_force"] + (m["slope_low"] if x <= m["knee_activation"] else m["slope_high"]) * (x - m["knee_activation"]) for x in xs]
    return xs, ys


def main(session_dir, calibration_dir):
    model = json.load(open(os.path.join(calibration_dir, "grip_model.json")))
    samples = read_csv(os.path.join(calibration_dir, "samples.csv"))
    spectra = read_csv(os.path.join(calibration_dir, "spectra.csv"))
    names = [t["name"] for t in model["trials"]]
    plots = []

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    xs, ys = model_curve(model)
    for ax, kind, title in ((axes[0], 0, "(A) isometric trials"), (axes[1], 1, "(B) exercise trials")):
        for outlier, style in ((0, dict(s=4, alpha=0.35, color="tab:blue", label="window pairs")),
                               (1, dict(s=6, alpha=0.6, color="tab:red", label="outlier trials"))):
            pts = [(a, f) for a, f, k, o in zip(samples["fdp"], samples["force"], samples["kind"], samples["outlier"]) if k == kind and o == outlier]
            if pts:
                ax.scatter([p[0] for p in pts], [p[1] for p in pts], **style)
        ax.plot(xs, ys, "k-", lw=2, label="grip model")
        ax.set_title(title)
        ax.set_xlabel("normalised FDP activation")
        ax.set_xlim(-0.05, 1.3)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("normalised grip force")
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(f"Grip model of {model.get('participant', '')} (Fig 5.11)")
    fig.tight_layout()
    fig.savefig(os.path.join(calibration_dir, "grip_model.png"), dpi=110)
    plots.append(("Window pairs and the fitted grip model", "grip_model.png"))

    if spectra:
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
        for part in range(3):
            ax = axes[part]
            for trial in sorted(set(spectra["trial"])):
                rows = [i for i, (t, p) in enumerate(zip(spectra["trial"], spectra["part"])) if t == trial and p == part]
                ax.plot([spectra["freq_hz"][i] for i in rows], [spectra["fdp_psd"][i] for i in rows], lw=1, label=names[int(trial)])
            ax.set_title(["(A) first", "(B) second", "(C) final"][part] + " third")
            ax.set_xlabel("frequency (Hz)")
            ax.set_xlim(0, 400)
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("FDP PSD, Gaussian-smoothed (V²/Hz)")
        axes[0].legend(fontsize=7)
        fig.suptitle("Welch PSD of the 100 % trials' thirds, from 0.5 s after the cue (Fig 5.13)")
        fig.tight_layout()
        fig.savefig(os.path.join(calibration_dir, "psd_thirds.png"), dpi=110)
        plots.append(("PSD per third of the 100 % trials", "psd_thirds.png"))

    levels = sorted({t["level"] for t in model["trials"]})
    top = model["normalisation"]["force_N"]["max"]
    measured = [[100 * t["peak_force_N"] / top for t in model["trials"] if t["level"] == lv and t["used"] and t["peak_force_N"] is not None] for lv in levels]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.boxplot(measured, labels=[f"{100 * lv:.0f} %" for lv in levels], showmeans=True, meanline=True)
    ax.plot(range(1, len(levels) + 1), [100 * lv for lv in levels], "k--", lw=1, label="instructed")
    ax.set_xlabel("instructed grip")
    ax.set_ylabel("peak grip (% of the session's strongest hold)")
    ax.legend(fontsize=8)
    ax.set_title("Instructed and measured grip (Fig 5.12)")
    fig.tight_layout()
    fig.savefig(os.path.join(calibration_dir, "grip_levels.png"), dpi=110)
    plots.append(("Instructed and measured grip", "grip_levels.png"))

    report = os.path.join(calibration_dir, "report.md")
    text = open(report).read()
    if "\n## Plots\n" not in text:
        with open(report, "a") as f:
            f.write("\n## Plots\n\n" + "".join(f"![{title}]({png})\n\n" for title, png in plots))
    print(f"plot_grip_session: {len(plots)} plots in {calibration_dir}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
