"""Gathers every trial's outcome (status.json) and summarises SO's activations per participant.

trials.csv: participant, kind, trial, ok, error (the seconds each took stay in status.json, so
that the table is the same wherever the jobs ran).
so_summary.csv: per participant and muscle, over the participant's trials that ran, the mean
and the largest of each trial's peak activation (msk-trial's StaticOptimization_activation.sto).
"""
import argparse
import csv
import json
import os


def read_sto(path):
    with open(path) as f:
        lines = f.read().splitlines()
    start = lines.index("endheader") + 1
    labels = lines[start].split("\t")
    rows = [[float(x) for x in line.split("\t")] for line in lines[start + 1:] if line.strip()]
    return labels, rows


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--results", required=True)
    p.add_argument("--statuses", nargs="+", required=True)
    p.add_argument("--out-status", required=True)
    p.add_argument("--out-so", required=True)
    a = p.parse_args()
    status_rows, peaks = [], {}
    for s in sorted(a.statuses):
        rel = os.path.relpath(s, a.results).split(os.sep)  # P01/trials/fitts/NAME/status.json
        person, kind, name = rel[0], rel[2], rel[3]
        st = json.load(open(s))
        status_rows.append({"participant": person, "kind": kind, "trial": name, "ok": "yes" if st["ok"] else "no", "error": st["error"]})
        sto = os.path.join(os.path.dirname(s), "StaticOptimization_activation.sto")
        if st["ok"] and os.path.exists(sto):
            labels, rows = read_sto(sto)
            for k, label in enumerate(labels[1:], start=1):
                if label.endswith("_reserve"):
                    continue
                peaks.setdefault((person, label), []).append(max(r[k] for r in rows))
    os.makedirs(os.path.dirname(os.path.abspath(a.out_status)), exist_ok=True)
    for path, rows, fields in ((a.out_status, status_rows, ["participant", "kind", "trial", "ok", "error"]),):
        with open(path + ".tmp", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
        os.replace(path + ".tmp", path)
    with open(a.out_so + ".tmp", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["participant", "muscle", "trials", "mean_peak_activation", "max_peak_activation"])
        for (person, muscle), v in sorted(peaks.items()):
            w.writerow([person, muscle, len(v), f"{sum(v) / len(v):.6g}", f"{max(v):.6g}"])
    os.replace(a.out_so + ".tmp", a.out_so)


if __name__ == "__main__":
    main()
