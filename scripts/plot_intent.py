#!/usr/bin/env python3
"""Plots of the IP vs pHRIP comparison from `phri-mp evaluate` (needs matplotlib), like seed
Fig 4.17/4.18: continuation RMSE (mean ± std over trials and seeds) against the observed
fraction, one panel per task and generator setting, and the cross-validation curves of σ².

    python3 scripts/plot_intent.py DIR            # reads DIR/intent_trials.csv, DIR/intent_cv.csv
                                                  # writes DIR/intent_rmse.png, DIR/intent_cv.png"""
import csv
import os
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METHODS = ["prior_mean", "IP", "pHRIP_F", "pHRIP_FT", "pHRIP_q", "IP_thesis_protocol", "pHRIP_F_thesis_protocol"]


def main(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "intent_trials.csv"))))
    panels = sorted({(r["task"], r["setting"]) for r in rows})
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 3.4), squeeze=False)
    for ax, (task, setting) in zip(axes[0], panels):
        for m in METHODS:
            by = defaultdict(list)
            for r in rows:
                if r["task"] == task and r["setting"] == setting and r["method"] == m:
                    by[float(r["fraction"])].append(1e3 * float(r["rmse_m"]))
            fr = sorted(by)
            mean = [statistics.mean(by[f]) for f in fr]
            sd = [statistics.stdev(by[f]) if len(by[f]) > 1 else 0 for f in fr]
            ax.errorbar([100 * f for f in fr], mean, yerr=sd, capsize=3, marker="o", label=m)
        ax.set_title(f"{task}, {setting}")
        ax.set_xlabel("observed (%)")
        ax.set_ylabel("continuation RMSE (mm)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "intent_rmse.png"), dpi=120)
    cv = list(csv.DictReader(open(os.path.join(folder, "intent_cv.csv"))))
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, m, unit in ((axes[0], "IP", "m²"), (axes[1], "pHRIP_F", "N²")):
        for key in sorted({(r["task"], r["setting"], r["fraction"]) for r in cv if r["method"] == m and r["seed"] == "1"}):
            pts = [(float(r["variance"]), 1e3 * float(r["cv_rmse_m"])) for r in cv
                   if (r["task"], r["setting"], r["fraction"]) == key and r["method"] == m and r["seed"] == "1"]
            ax.semilogx(*zip(*pts), marker=".", label=f"{key[0]} {key[1]} {float(key[2]):.0%}")
        ax.set_title(f"{m}: cross-validation error vs σ²")
        ax.set_xlabel(f"σ² ({unit})")
        ax.set_ylabel("CV RMSE (mm)")
    axes[1].legend(fontsize=5, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "intent_cv.png"), dpi=120)
    print("wrote", os.path.join(folder, "intent_rmse.png"), "and intent_cv.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
