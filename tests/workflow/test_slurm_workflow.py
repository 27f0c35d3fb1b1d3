"""The study workflow through a real SLURM (issue 26): scripts/slurm_local.sh starts slurmctld,
slurmd and slurmdbd on this machine; scripts/study.sh --slurm submits every job through
sbatch; sacct shows them; the cohort tables are the local run's byte for byte. CTest label
slurm: scripts/test.sh runs it when it can start SLURM and says why when it cannot."""
import os
import subprocess
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.path.join(os.environ.get("MSK_BUILD_DIR", os.path.join(ROOT, "build")), "apps")
STUDY_SH = os.path.join(ROOT, "scripts", "study.sh")
TABLES = ["fitts_fit.csv", "fitts_ttest.csv", "fitts_movements.csv", "fitts_participants.md", "so_summary.csv", "trials.csv",
          "grip/cohort.json", "grip/cohort_statistics.csv"]


def test_slurm_run_submits_every_job_and_gives_the_local_tables(tmp_path):
    up = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True)
    assert up.returncode == 0 and "idle" in up.stdout, "SLURM is not up: run scripts/slurm_local.sh start (scripts/test.sh does)"
    env = dict(os.environ, MSK_BIN=BIN)
    study = str(tmp_path / "study")
    subprocess.run([os.path.join(BIN, "phri-sim"), "-q", "study", "--participants", "2", "--repetitions", "1", "--distances", "0.12,0.24",
                    "--widths", "0.01875,0.05625", "--intent-reaches", "2", "--seed", "9", "--mobl", os.path.join(ROOT, "models/mobl_arms/MOBL_ARMS_41.osim"),
                    "--robot", os.path.join(ROOT, "models/sawyer/sawyer.urdf"), "--handle", os.path.join(ROOT, "models/sawyer/handle.json"), "-o", study],
                   check=True)
    start = time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(time.time() - 5))
    slurm = subprocess.run([STUDY_SH, study, "--results", str(tmp_path / "slurm"), "--slurm", "--slurm-init-seconds-before-status-checks", "2",
                            "--seconds-between-status-checks", "2", "--slurm-no-account"], env=env, capture_output=True, text=True)
    assert slurm.returncode == 0, slurm.stderr[-4000:]
    local = subprocess.run([STUDY_SH, study, "--results", str(tmp_path / "local"), "--cores", "2"], env=env, capture_output=True, text=True)
    assert local.returncode == 0, local.stderr[-4000:]
    # Every job but the local rule `all` went through slurmctld: 2 models, 2 grip sessions,
    # 16 trials, 2 × 2 intent, fitts, grip cohort, trial tables, report, check = 29.
    acct = subprocess.run(["sacct", "-X", "--parsable2", "--noheader", "--format=JobIdRaw,JobName,State", "--starttime", start],
                          capture_output=True, text=True, check=True)
    completed = [line for line in acct.stdout.splitlines() if line.endswith("|COMPLETED")]
    assert len(completed) >= 29, acct.stdout
    for name in TABLES:
        a = open(os.path.join(tmp_path, "slurm", "cohort", name), "rb").read()
        b = open(os.path.join(tmp_path, "local", "cohort", name), "rb").read()
        assert a == b, name
