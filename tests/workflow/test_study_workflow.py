"""The study workflow end to end on a generated two-participant study (issue 26): complete,
resumable after an interruption without recomputing what was done, the same grip tables as the
single tool, and a corrupt trial isolated (the run fails, everything else is made, the report
names the trial and its error). Run by CTest (label workflow) with MSK_BUILD_DIR set."""
import csv
import os
import shutil
import signal
import subprocess
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(os.environ.get("MSK_BUILD_DIR", os.path.join(ROOT, "build")), "apps")
STUDY_SH = os.path.join(ROOT, "scripts", "study.sh")


def study_env():
    env = dict(os.environ)
    env["MSK_BIN"] = BIN
    return env


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    if not os.path.exists(os.path.join(ROOT, ".venv-workflow", "bin", "snakemake")):
        pytest.fail("Snakemake is not in .venv-workflow: run scripts/setup.sh (MSK_WORKFLOW=1, the default) first")
    d = str(tmp_path_factory.mktemp("study") / "study")
    subprocess.run([os.path.join(BIN, "phri-sim"), "-q", "study", "--participants", "2", "--repetitions", "1", "--intent-reaches", "2", "--seed", "5",
                    "--mobl", os.path.join(ROOT, "models/mobl_arms/MOBL_ARMS_41.osim"), "--robot", os.path.join(ROOT, "models/sawyer/sawyer.urdf"),
                    "--handle", os.path.join(ROOT, "models/sawyer/handle.json"), "-o", d], check=True)
    return d


def statuses(results):
    out = {}
    for base, _, files in os.walk(results):
        if "status.json" in files:
            p = os.path.join(base, "status.json")
            out[p] = os.stat(p).st_mtime_ns
    return out


def test_interrupted_then_resumed_makes_only_what_was_missing(study):
    results = os.path.join(study, "results")
    run = subprocess.Popen([STUDY_SH, study, "--cores", "1"], env=study_env(), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                           start_new_session=True)
    # Interrupt once half of the 26 trials are written and 8 of them well before now. Counting
    # only the written ones failed on an idle machine: 6 of the first 13 trials were written in the
    # 2 s before the interrupt, which left 7 that counted as complete.
    deadline = time.time() + 300
    while time.time() < deadline and run.poll() is None:
        made = statuses(results)
        now = time.time_ns()
        settled = [m for m in made.values() if m < now - 2_500_000_000]
        if len(made) >= 13 and len(settled) >= 8:
            break
        time.sleep(0.2)
    assert run.poll() is None, "the workflow ended before it could be interrupted: " + run.stderr.read()[-2000:]
    interrupted = time.time_ns()
    os.killpg(run.pid, signal.SIGINT)  # as Ctrl-C does
    run.wait(timeout=120)
    # What was complete: outputs made well before the interrupt (one written in the instant of the
    # interrupt may not be registered as complete, and is rightly made again).
    made = statuses(results)
    done = {p: m for p, m in made.items() if m < interrupted - 2_000_000_000}
    assert 13 <= len(made) < 26 and len(done) >= 8
    again = subprocess.run([STUDY_SH, study, "--cores", "2"], env=study_env(), capture_output=True, text=True)
    assert again.returncode == 0, again.stderr[-3000:]
    after = statuses(results)
    assert len(after) == 26
    for p, mtime in done.items():  # nothing that was complete was made again
        assert after[p] == mtime, p
    with open(os.path.join(results, "cohort", "trials.csv")) as f:
        assert all(r["ok"] == "yes" for r in csv.DictReader(f))
    for f in ("report/index.md", "report/P01.md", "report/P02.md", "cohort/fitts_fit.csv", "cohort/fitts_ttest.csv", "cohort/grip/cohort.json",
              "cohort/so_summary.csv", "P01/intent/eval/intent_eval_trials.csv", "status/all_trials_ok"):
        assert os.path.exists(os.path.join(results, f)), f
    # The same outputs as a run that was never interrupted.
    whole = os.path.join(study, "results_whole")
    subprocess.run([STUDY_SH, study, "--results", whole, "--cores", "2"], env=study_env(), check=True, capture_output=True)
    for f in ("cohort/fitts_fit.csv", "cohort/fitts_ttest.csv", "cohort/fitts_movements.csv", "cohort/so_summary.csv", "cohort/trials.csv",
              "cohort/grip/cohort_statistics.csv", "P02/trials/fitts/D240_W01875_r1/StaticOptimization_activation.sto"):
        assert open(os.path.join(results, f), "rb").read() == open(os.path.join(whole, f), "rb").read(), f
    # Each participant's Fitts a, b against the line through the generator's true movement times.
    report = open(os.path.join(results, "report", "index.md")).read()
    for line in report.splitlines():
        if line.startswith("| [P0"):
            delta = line.split("(Δ ")[1].rstrip(") |").split(", ")
            assert abs(float(delta[0])) < 0.03 and abs(float(delta[1])) < 0.01, line


def test_grip_and_so_tables_are_the_single_tools_byte_for_byte(study, tmp_path):
    results = os.path.join(study, "results")
    assert os.path.exists(os.path.join(results, "P01", "grip", "grip_model.json")), "run after the workflow test"
    mine = str(tmp_path / "grip")
    subprocess.run([os.path.join(BIN, "msk-emg"), "-q", "session", "--manifest", os.path.join(study, "P01", "grip_session", "session.json"), "-o", mine],
                   check=True)
    for name in sorted(os.listdir(mine)):
        if name.endswith(".csv") or name == "grip_model.json":
            assert open(os.path.join(mine, name), "rb").read() == open(os.path.join(results, "P01", "grip", name), "rb").read(), name
    # One trial by hand, as the workflow runs it: its SO activations and ID are the workflow's.
    trial = str(tmp_path / "trial")
    subprocess.run([os.path.join(BIN, "msk-trial"), "-q", "--manifest", os.path.join(study, "P01", "fitts", "D180_W03750_r1", "trial.json"), "--model",
                    os.path.join(results, "P01", "arm.osim"), "--grip-calibration", os.path.join(results, "P01", "grip", "grip_model.json"), "-o", trial],
                   check=True)
    for name in ("StaticOptimization_activation.sto", "id.sto", "ik.mot"):
        assert open(os.path.join(trial, name), "rb").read() == open(os.path.join(results, "P01", "trials", "fitts", "D180_W03750_r1", name), "rb").read(), name


def test_a_corrupt_trial_fails_the_run_and_nothing_else(study, tmp_path):
    bad = str(tmp_path / "bad")
    shutil.copytree(study, bad, ignore=shutil.ignore_patterns("results"))
    # The manifests name their own folder's files by relative path and the models absolutely:
    # the copy's trials are its own. Truncate one trial's markers mid-row.
    markers = os.path.join(bad, "P02", "fitts", "D180_W03750_r1", "markers.trc")
    text = open(markers).read()
    open(markers, "w").write(text[: len(text) // 2])
    run = subprocess.run([STUDY_SH, bad, "--cores", "2"], env=study_env(), capture_output=True, text=True)
    assert run.returncode != 0
    results = os.path.join(bad, "results")
    with open(os.path.join(results, "cohort", "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    failed = [r for r in rows if r["ok"] != "yes"]
    assert [(r["participant"], r["trial"]) for r in failed] == [("P02", "D180_W03750_r1")]
    assert "markers.trc" in failed[0]["error"]
    report = open(os.path.join(results, "report", "index.md")).read()
    assert "fitts/D180_W03750_r1" in report and "markers.trc" in report
    for f in ("report/P01.md", "report/P02.md", "cohort/fitts_fit.csv", "cohort/grip/cohort.json", "P02/intent/model.json"):
        assert os.path.exists(os.path.join(results, f)), f
    assert not os.path.exists(os.path.join(results, "status", "all_trials_ok"))
    assert "D180_W03750_r1" in run.stderr
