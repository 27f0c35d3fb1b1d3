"""The study report: one Markdown page for the cohort (index.md) and one per participant, with
PNG figures, from the tables the tools wrote. Nothing here recomputes what a tool computes: the
check against a generated study's truth sets phri-assess's fit of the true movement times
(rule fitts_truth) beside its fit of the recorded ones; a lab's study has no truth and the
column is left empty.

    study_report.py --study STUDY --results RESULTS -o RESULTS/report
"""
import argparse
import csv
import math
import os

import yaml

try:  # figures when matplotlib is there (Debian's python3-matplotlib; scripts/setup.sh installs it)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:  # pragma: no cover
    plt = None


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def table(header, body):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in body]
    return "\n".join(out) + "\n"


def write(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--study", required=True)
    p.add_argument("--results", required=True)
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    study = yaml.safe_load(open(os.path.join(a.study, "study.yaml")))
    people = [q["id"] for q in study["participants"]]
    cohort = os.path.join(a.results, "cohort")
    # phri-assess numbers the participants; fitts_participants.md gives the names.
    number_to_name = {}
    for line in open(os.path.join(cohort, "fitts_participants.md")):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 2 and cells[0].isdigit():
            number_to_name[cells[0]] = cells[1]
    fit = {number_to_name.get(r["participant"], r["participant"]): r for r in rows(os.path.join(cohort, "fitts_fit.csv"))}
    ttest = rows(os.path.join(cohort, "fitts_ttest.csv"))
    movements = rows(os.path.join(cohort, "fitts_movements.csv"))
    status = rows(os.path.join(cohort, "trials.csv"))
    so = rows(os.path.join(cohort, "so_summary.csv"))
    failed = [r for r in status if r["ok"] != "yes"]

    # A generated study's truth: phri-assess's fit of the trials' true movement times (the
    # generator's minimum-jerk reach timed by the same 2.5 cm/s rule), participants numbered in
    # study.yaml's order.
    truth_fit = {people[int(r["participant"]) - 1]: (float(r["a"]), float(r["b"]))
                 for r in rows(os.path.join(cohort, "truth", "fitts_truth_fit.csv"))}

    figures = {}
    if plt is not None and movements:
        fig, ax = plt.subplots(figsize=(6, 4))
        for number, person in sorted(number_to_name.items(), key=lambda kv: kv[1]):
            mv = [r for r in movements if r["participant"] == number]
            x = [math.log2(2 * float(r["D"]) / float(r["W"])) for r in mv]
            y = [float(r["movement_time"]) for r in mv]
            line = ax.plot(x, y, "o", ms=3, alpha=0.6)[0]
            if person in fit:
                fa, fb = float(fit[person]["a"]), float(fit[person]["b"])
                xx = [min(x), max(x)]
                ax.plot(xx, [fa + fb * v for v in xx], "-", color=line.get_color(), label=person)
        ax.set_xlabel("index of difficulty log2(2D/W) (bits)")
        ax.set_ylabel("movement time (s)")
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(a.output, "fitts_cohort.png"), dpi=110)
        plt.close(fig)
        figures["cohort"] = "fitts_cohort.png"

    intent_rows = {}
    for person in people:
        for r in rows(os.path.join(a.results, person, "intent", "eval", "intent_eval_trials.csv")):
            intent_rows.setdefault(person, []).append(r)

    def intent_summary(person):
        by = {}
        for r in intent_rows.get(person, []):
            if r["rmse_m"]:
                by.setdefault((r["method"], r["fraction"]), []).append(float(r["rmse_m"]))
        return [[m, f, f"{sum(v) / len(v):.4f}", len(v)] for (m, f), v in sorted(by.items())]

    # The cohort page.
    out = [f"# Study report: {len(people)} participants\n",
           f"Study `{os.path.join(a.study, 'study.yaml')}`; results in `{a.results}`. "
           f"{len(status)} trials, {len(status) - len(failed)} analysed, {len(failed)} failed.\n"]
    if failed:
        out.append("## Trials that failed (missing from every table below)\n")
        out.append(table(["participant", "trial", "error"], [[r["participant"], r["kind"] + "/" + r["trial"], r["error"]] for r in failed]))
    out.append("## Fitts' law per participant (thesis Table 4.1)\n")
    out.append("MT = a + b·log2(2D/W), movement start and end from the robot log (grip point faster than 2.5 cm/s), fitted by `phri-assess fitts`.\n")
    body = []
    for person in people:
        r = fit.get(person)
        if r is None:
            body.append([person, "—", "—", "—", "—", "no Fitts trials analysed"])
            continue
        check = ""
        if person in truth_fit:
            ta, tb = truth_fit[person]
            check = f"truth a {ta:.3f}, b {tb:.3f} (Δ {float(r['a']) - ta:+.3f}, {float(r['b']) - tb:+.3f})"
        body.append([f"[{person}]({person}.md)", f"{float(r['a']):.3f}", f"{float(r['b']):.3f}", f"{float(r['r2']):.3f}", r["n"], check])
    out.append(table(["participant", "a (s)", "b (s/bit)", "r²", "trials", "against the generator's truth"], body))
    if "cohort" in figures:
        out.append(f"![Movement time against index of difficulty]({figures['cohort']})\n")
    out.append("## Predicted against observed movement time per index of difficulty (thesis Table 4.2)\n")
    out.append(table(["participant", "I_d (bits)", "predicted (s)", "observed mean (s)", "t", "p", "n"],
                     [[number_to_name.get(r["participant"], r["participant"]), f"{float(r['index_of_difficulty']):.3f}", f"{float(r['predicted']):.3f}",
                       f"{float(r['observed_mean']):.3f}", f"{float(r['t']):.3f}", f"{float(r['p']):.4f}", r["n"]] for r in ttest]))
    grip_report = os.path.join(cohort, "grip", "cohort_report.md")
    out.append("## Grip models (thesis §5.4–5.5)\n")
    out.append(open(grip_report).read().split("\n", 1)[1] if os.path.exists(grip_report) else "No grip cohort.\n")
    out.append("\n## Static optimization: the most active muscles per participant\n")
    body = []
    for person in people:
        mine = sorted((r for r in so if r["participant"] == person), key=lambda r: -float(r["mean_peak_activation"]))[:5]
        body.append([person, ", ".join(f"{r['muscle']} {float(r['mean_peak_activation']):.2f}" for r in mine)])
    out.append("Mean over the participant's trials of each trial's peak SO activation (`so_summary.csv`).\n")
    out.append(table(["participant", "top five muscles (mean peak activation)"], body))
    out.append("## Intent (pHRIP), RMSE on the held-out reaches\n")
    body = []
    for person in people:
        for m, f, rmse, n in intent_summary(person):
            body.append([person, m, f, rmse, n])
    out.append(table(["participant", "method", "observed fraction", "RMSE (m)", "trials"], body))
    write(os.path.join(a.output, "index.md"), "\n".join(out))

    # One page per participant.
    for person in people:
        page = [f"# {person}\n", "[Cohort](index.md)\n"]
        r = fit.get(person)
        page.append("## Fitts' law\n")
        page.append(f"a = {float(r['a']):.3f} s, b = {float(r['b']):.3f} s/bit, r² = {float(r['r2']):.3f} over {r['n']} trials.\n" if r else "No Fitts fit.\n")
        number = next((n for n, name in number_to_name.items() if name == person), None)
        mv = [m for m in movements if m["participant"] == number]
        if plt is not None and mv and r:
            fig, ax = plt.subplots(figsize=(4.5, 3.2))
            x = [math.log2(2 * float(m["D"]) / float(m["W"])) for m in mv]
            ax.plot(x, [float(m["movement_time"]) for m in mv], "o")
            xx = [min(x), max(x)]
            ax.plot(xx, [float(r["a"]) + float(r["b"]) * v for v in xx], "-")
            ax.set_xlabel("I_d (bits)")
            ax.set_ylabel("MT (s)")
            ax.set_title(person)
            fig.tight_layout()
            fig.savefig(os.path.join(a.output, f"{person}_fitts.png"), dpi=110)
            plt.close(fig)
            page.append(f"![Fitts fit]({person}_fitts.png)\n")
        page.append(table(["D (m)", "W (m)", "start (s)", "end (s)", "MT (s)"],
                          [[m["D"], m["W"], m["start_time"], m["end_time"], m["movement_time"]] for m in mv]))
        page.append(f"## Grip calibration\n\n`{os.path.join(a.results, person, 'grip', 'report.md')}`\n")
        page.append("## Trials\n")
        page.append(table(["trial", "ok", "error"], [[s["kind"] + "/" + s["trial"], s["ok"], s["error"]] for s in status if s["participant"] == person]))
        page.append("## Intent\n")
        page.append(table(["method", "observed fraction", "RMSE (m)", "trials"], intent_summary(person)))
        write(os.path.join(a.output, f"{person}.md"), "\n".join(page))


if __name__ == "__main__":
    main()
