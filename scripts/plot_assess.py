#!/usr/bin/env python3
"""Plots of the task-centric assessment from phri-assess outputs (needs numpy and matplotlib).

    python3 scripts/plot_assess.py fitts TRIALS.csv FIT.csv out.png     # Fitts' law fits with 95 % intervals (seed Fig 4.3)
    python3 scripts/plot_assess.py gp TRAIN.csv PRED.csv [PRED2.csv ...] out.png   # GP/BCM predictions with 95 % bands (seed Fig B.4)

FIT.csv is `phri-assess fitts -o PREFIX`'s PREFIX_fit.csv; PRED.csv is `phri-assess gp` output."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data


def fitts(trials_path, fit_path, out):
    trials, fits = read(trials_path), read(fit_path)
    n = len(np.atleast_1d(fits["participant"]))
    cols = min(5, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), squeeze=False)
    for k, f in enumerate(np.atleast_1d(fits)):
        ax = axes[k // cols][k % cols]
        sel = trials["participant"] == f["participant"]
        idx = np.log2(2 * trials["D"][sel] / trials["W"][sel])
        mt = trials["movement_time"][sel]
        x = np.linspace(idx.min(), idx.max(), 50)
        yhat = f["a"] + f["b"] * x
        # 95 % confidence band of the fitted line (t quantile ~ 2.03 for n ≈ 36).
        resid = mt - (f["a"] + f["b"] * idx)
        s = np.sqrt((resid ** 2).sum() / (len(mt) - 2))
        band = 2.03 * s * np.sqrt(1 / len(mt) + (x - idx.mean()) ** 2 / ((idx - idx.mean()) ** 2).sum())
        ax.plot(idx, mt, ".", color="0.4")
        ax.plot(x, yhat, "r")
        ax.fill_between(x, yhat - band, yhat + band, color="r", alpha=0.2)
        ax.set_title(f"P{int(f['participant'])}: a={f['a']:.2f}, b={f['b']:.2f}, R²={f['r2']:.2f}", fontsize=8)
        ax.set_xlabel("I_d (bits)")
        ax.set_ylabel("MT (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def gp(train_path, preds, out):
    train = np.loadtxt(train_path, delimiter=",", skiprows=1)
    fig, axes = plt.subplots(1, len(preds), figsize=(5 * len(preds), 3.5), squeeze=False)
    for ax, p in zip(axes[0], preds):
        d = read(p)
        x = d[d.dtype.names[0]]
        ax.plot(train[:, 0], train[:, -1], "k.", ms=3)
        ax.plot(x, d["mean"], "b")
        ax.fill_between(x, d["mean"] - 1.96 * d["std"], d["mean"] + 1.96 * d["std"], color="b", alpha=0.2)
        ax.set_title(p, fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) >= 5 and sys.argv[1] == "fitts":
        fitts(sys.argv[2], sys.argv[3], sys.argv[4])
    elif len(sys.argv) >= 5 and sys.argv[1] == "gp":
        gp(sys.argv[2], sys.argv[3:-1], sys.argv[-1])
    else:
        sys.exit(__doc__)
