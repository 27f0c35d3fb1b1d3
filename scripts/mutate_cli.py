#!/usr/bin/env python3
"""Mutation fuzzer over the command-line tools: the check a careless user makes.

Takes valid inputs from the repository (and a trial that phri-sim writes), mutates one file at a
time (numbers swapped for nan/inf/1e308/0/-1/huge integers/garbage, lines dropped, duplicated or
swapped, truncation, random bytes) and runs the tool that reads it, under a 3 GiB address-space
limit and a 20 s timeout. Each run must end in one of:
  exit 0 (the mutant was still valid), or
  exit 1 or 2 with exactly one "<tool>: error: ..." line, last on stderr,
and never a signal, a hang, another exit code or a multi-line error. Prints a table per file
type and the failures (their mutants are kept under --keep); exits 1 if there was any.

  scripts/mutate_cli.py [--mutants N] [--types trc,mot,...] [--bin build/apps] [--jobs J]
"""
import argparse
import concurrent.futures as cf
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARM26 = os.path.join(ROOT, "models/arm26/arm26.osim")
MOBL = os.path.join(ROOT, "models/mobl_arms/MOBL_ARMS_41.osim")
URDF = os.path.join(ROOT, "models/sawyer/sawyer.urdf")
HANDLE = os.path.join(ROOT, "models/sawyer/handle.json")
TUT = os.path.join(ROOT, "data/arm26_tutorial")
REF = os.path.join(ROOT, "tests/reference/opensim-4.6")

NUMBER = re.compile(rb"(?<![A-Za-z_])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
REPLACEMENTS = [b"nan", b"NaN", b"inf", b"-inf", b"1e308", b"-1e308", b"1e-308", b"0", b"-1", b"-0", b"1e6", b"-1e6",
                b"99999999999999999999999", b"1e999", b"", b"abc", b"0x10", b"1e", b"--1", b"3.4.5", b"2147483648"]


def mutate(data: bytes, rng: random.Random) -> bytes:
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        op = rng.random()
        numbers = list(NUMBER.finditer(data))
        lines = data.split(b"\n")
        if op < 0.45 and numbers:
            m = rng.choice(numbers)
            data = data[:m.start()] + rng.choice(REPLACEMENTS) + data[m.end():]
        elif op < 0.55 and len(lines) > 1:
            del lines[rng.randrange(len(lines))]
            data = b"\n".join(lines)
        elif op < 0.63 and lines:
            i = rng.randrange(len(lines))
            lines.insert(i, lines[i] * rng.choice([1, 1, 50]))
            data = b"\n".join(lines)
        elif op < 0.70 and len(lines) > 2:
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
            data = b"\n".join(lines)
        elif op < 0.76 and data:
            data = data[:rng.randrange(len(data))]
        elif op < 0.86 and data:
            i = rng.randrange(len(data))
            data = data[:i] + bytes(rng.randrange(256) for _ in range(rng.randint(1, 4))) + data[i + rng.randint(0, 3):]
        elif op < 0.93 and data:
            # Drop a token: an XML element's text, a JSON value, a tab-separated cell.
            i = rng.randrange(len(data))
            j = min(len(data), i + rng.randint(1, 40))
            data = data[:i] + data[j:]
        elif numbers:
            # A number repeated (a huge count or size) or scaled.
            m = rng.choice(numbers)
            data = data[:m.start()] + rng.choice([b"1000000000", b"100000", b"-5", b"1e20"]) + data[m.end():]
    return data


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))


def run(cmd, cwd, timeout):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout, preexec_fn=limit)
        return p.returncode, p.stderr.decode("utf-8", "replace"), time.monotonic() - t0
    except subprocess.TimeoutExpired:
        return "hang", "", time.monotonic() - t0


def verdict(tool, rc, err):
    if rc == "hang":
        return "hang"
    if rc < 0:
        return "signal %d" % -rc
    if rc not in (0, 1, 2):
        return "exit %d" % rc
    if rc == 0:
        return None
    # Only "\n" breaks a line here: the tools escape every other control character.
    lines = [l for l in err.split("\n") if l.strip()]
    errors = [l for l in lines if ": error: " in l or ": internal error: " in l]
    if len(errors) != 1 or not lines or lines[-1] != errors[0]:
        return "not one error line"
    if errors[0].startswith(tool + ": internal error: "):
        return "internal error (a bad input must exit 2)"
    if not errors[0].startswith(tool + ": error: "):
        return "not one error line"
    if re.search(r"[\x00-\x08\x0b-\x1f\x7f]", err):
        return "control characters on stderr"
    return None


class Case:
    """One file type: the file to mutate (its name in the work folder) and the command reading it."""

    def __init__(self, name, file, cmd, slow=False):
        self.name, self.file, self.cmd, self.slow = name, file, cmd, slow


def prepare(work, bin_dir):
    """Copies the valid inputs into `work` with paths made local; returns the cases."""
    def cp(src, dst=None):
        dst = os.path.join(work, dst or os.path.basename(src))
        shutil.copy(src, dst)
        return dst

    for f in ["arm26_elbow_flex.trc", "InverseKinematics/arm26_InverseKinematics.mot"]:
        cp(os.path.join(TUT, f))
    cp(ARM26)
    cp(URDF)
    cp(HANDLE)
    cp(os.path.join(REF, "mobl/inputs/hand_load_ExternalLoads.xml"))
    cp(os.path.join(REF, "mobl/inputs/hand_load.mot"))
    cp(os.path.join(REF, "mobl/synthetic_motion.mot"))
    # Setup files with their paths pointing at the copies beside them.
    ik = open(os.path.join(TUT, "InverseKinematics/arm26_Setup_InverseKinematics.xml"), encoding="utf-8").read()
    ik = re.sub(r"<model_file>[^<]*</model_file>", "<model_file>arm26.osim</model_file>", ik)
    ik = re.sub(r"<marker_file>[^<]*</marker_file>", "<marker_file>arm26_elbow_flex.trc</marker_file>", ik)
    ik = re.sub(r"<output_motion_file>[^<]*</output_motion_file>", "<output_motion_file>out/ik.mot</output_motion_file>", ik)
    open(os.path.join(work, "ik_setup.xml"), "w", encoding="utf-8").write(ik)
    cp(os.path.join(REF, "arm26/SO_physiological/arm26_Setup_StaticOptimization_used.xml"), "so_setup.xml")
    # A simulated coupled trial and an intent model trained on two more.
    sim = [os.path.join(bin_dir, "phri-sim"), "-q", "--model", MOBL, "--robot", URDF, "--handle", HANDLE, "--distance", "0.12"]
    for k, d in enumerate(["trial", "demo1", "demo2"]):
        subprocess.run(sim + ["--direction", str(60 + 30 * k), "--seed", str(k + 1), "-o", os.path.join(work, d)], check=True)
    subprocess.run([os.path.join(bin_dir, "phri-mp"), "train", "--trials", "demo1/trial.json,demo2/trial.json", "--cv-folds", "0", "-o", "phrip.json"],
                   cwd=work, check=True, capture_output=True)
    open(os.path.join(work, "grip_model.json"), "w").write(
        '{"knee_force": 0.3, "knee_activation": 0.45, "slope_low": 0.8, "slope_high": 1.15}\n')
    open(os.path.join(work, "fitts.csv"), "w").write(
        "participant,D,W,movement_time\n" + "".join(
            "%d,%g,%g,%g\n" % (p, d, w, 0.3 + 0.1 * p + 0.15 * (d / w) + 0.01 * r) for p in (1, 2) for d in (100, 200, 300) for w in (10, 20, 40) for r in (0, 1)))
    open(os.path.join(work, "path_model.csv"), "w").write("".join("%g,%g\n" % (0.01 * i, 0.02 * i * i) for i in range(30)))
    open(os.path.join(work, "path.csv"), "w").write("".join("%g,%g\n" % (0.011 * i, 0.019 * i * i) for i in range(25)))

    b = lambda t: os.path.join(bin_dir, t)
    return [
        Case("trc", "arm26_elbow_flex.trc", [b("msk-ik"), "--model", "arm26.osim", "--markers", "{}", "-o", "out/ik.mot"]),
        Case("mot", "arm26_InverseKinematics.mot", [b("msk-id"), "--model", "arm26.osim", "--coordinates", "{}", "-o", "out/id.sto"]),
        Case("mot-ma", "arm26_InverseKinematics.mot", [b("msk-ma"), "--model", "arm26.osim", "--coordinates", "{}", "-o", "out/ma.sto"]),
        Case("osim", "arm26.osim", [b("msk-id"), "--model", "{}", "--coordinates", "arm26_InverseKinematics.mot", "-o", "out/id.sto"]),
        Case("osim-so", "arm26.osim", [b("msk-so"), "--model", "{}", "--coordinates", "arm26_InverseKinematics.mot", "-o", "out/so"]),
        Case("external-loads", "hand_load_ExternalLoads.xml",
             [b("msk-id"), "--model", MOBL, "--coordinates", "synthetic_motion.mot", "--external-loads", "{}", "-o", "out/id.sto"]),
        Case("load-mot", "hand_load.mot",
             [b("msk-id"), "--model", MOBL, "--coordinates", "synthetic_motion.mot", "--external-loads", "hand_load_ExternalLoads.xml",
              "-o", "out/id.sto"]),
        Case("ik-setup", "ik_setup.xml", [b("msk-ik"), "--setup", "{}"]),
        Case("so-setup", "so_setup.xml",
             [b("msk-so"), "--setup", "{}", "--model", "arm26.osim", "--coordinates", "arm26_InverseKinematics.mot", "-o", "out/so"]),
        Case("urdf", "sawyer.urdf", [b("phri-robot"), "fk", "--robot", "{}", "--joints", "trial/robot_joints.sto", "-o", "out/fk.sto"]),
        Case("handle", "handle.json",
             [b("phri-robot"), "hand-load", "--robot", "sawyer.urdf", "--joints", "trial/robot_joints.sto", "--wrench", "trial/wrench.sto",
              "--handle", "{}", "-o", "out/load.xml"]),
        Case("robot-joints", "trial/robot_joints.sto",
             [b("phri-robot"), "fk", "--robot", "sawyer.urdf", "--joints", "{}", "-o", "out/fk.sto"]),
        Case("phrip-model", "phrip.json", [b("phri-mp"), "infer", "--model", "{}", "--trial", "trial/trial.json", "-o", "out/intent.sto"]),
        Case("grip-model", "grip_model.json",
             [b("msk-emg"), "apply-grip", "--model", "{}", "--force", "trial/grip.sto", "--force-range", "0", "400", "-o", "out/grip.sto"]),
        Case("emg", "trial/emg.sto", [b("msk-emg"), "process", "--emg", "{}", "-o", "out/emg"]),
        Case("fitts-csv", "fitts.csv", [b("phri-assess"), "fitts", "--trials", "{}", "-o", "out/fitts"]),
        Case("path-csv", "path.csv", [b("phri-assess"), "lwss", "--model", "path_model.csv", "--paths", "{}", "-o", "out/lwss.csv"]),
        Case("manifest", "trial/trial.json", [b("msk-trial"), "--manifest", "{}", "-o", "out/analysis"], slow=True),
    ]


def one(case, work, k, seed, keep, timeout):
    rng = random.Random(seed * 100003 + k)
    src = os.path.join(work, case.file)
    run_dir = tempfile.mkdtemp(prefix="m%s_%d_" % (case.name, k), dir=work)
    # The mutant sits where the original was (a manifest names files beside it).
    sub = os.path.dirname(case.file)
    target_dir = os.path.join(run_dir, sub) if sub else run_dir
    if sub:
        shutil.copytree(os.path.join(work, sub), target_dir)
    for f in os.listdir(work):
        p = os.path.join(work, f)
        if os.path.isfile(p) and not os.path.exists(os.path.join(run_dir, f)):
            os.symlink(p, os.path.join(run_dir, f))
    for d in ("trial", "demo1", "demo2"):
        if not os.path.exists(os.path.join(run_dir, d)):
            os.symlink(os.path.join(work, d), os.path.join(run_dir, d))
    os.makedirs(os.path.join(run_dir, "out"))
    mutant = os.path.join(target_dir, os.path.basename(case.file))
    data = mutate(open(src, "rb").read(), rng)
    if os.path.lexists(mutant):
        os.remove(mutant)
    open(mutant, "wb").write(data)
    cmd = [c.replace("{}", os.path.relpath(mutant, run_dir)) for c in case.cmd]
    rc, err, secs = run(cmd, run_dir, timeout)
    bad = verdict(os.path.basename(case.cmd[0]), rc, err)
    if bad:
        os.makedirs(keep, exist_ok=True)
        kept = os.path.join(keep, "%s_%d%s" % (case.name, k, os.path.splitext(case.file)[1]))
        shutil.copy(mutant, kept)
        with open(kept + ".txt", "w") as f:
            f.write("%s\n%s\n%s\n" % (bad, " ".join(cmd), err[-4000:]))
    shutil.rmtree(run_dir, ignore_errors=True)
    return case.name, rc, bad, secs, err


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mutants", type=int, default=300, help="mutants per file type (a tenth of it for msk-trial)")
    ap.add_argument("--types", default="", help="comma-separated file types (default: all)")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/apps"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--keep", default=os.path.join(ROOT, "build/mutants"), help="where failing mutants are kept")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="mutate_cli_")
    try:
        cases = prepare(work, os.path.abspath(a.bin))
        if a.types:
            wanted = set(a.types.split(","))
            cases = [c for c in cases if c.name in wanted]
        jobs = []
        with cf.ThreadPoolExecutor(a.jobs) as pool:
            for c in cases:
                n = max(1, a.mutants // 10) if c.slow else a.mutants
                jobs += [pool.submit(one, c, work, k, a.seed, a.keep, a.timeout) for k in range(n)]
            results = [j.result() for j in jobs]
    finally:
        shutil.rmtree(work, ignore_errors=True)
    stats = {}
    failures = []
    for name, rc, bad, secs, err in results:
        s = stats.setdefault(name, {"runs": 0, "ok": 0, "refused": 0, "bad": 0, "slowest_refusal": 0.0, "frames_failed": 0})
        s["runs"] += 1
        if bad:
            s["bad"] += 1
            failures.append((name, bad, err.strip().splitlines()[-3:] if err else []))
        elif rc == 0:
            s["ok"] += 1
        elif rc == 1:
            s["frames_failed"] += 1  # the run went through; some frame failed (reported)
        else:
            s["refused"] += 1
            s["slowest_refusal"] = max(s["slowest_refusal"], secs)
    print("%-16s %6s %6s %7s %8s %6s %10s" % ("file type", "runs", "exit0", "exit1", "refused", "bad", "slowest_s"))
    for name, s in stats.items():
        print("%-16s %6d %6d %7d %8d %6d %10.2f" % (name, s["runs"], s["ok"], s["frames_failed"], s["refused"], s["bad"], s["slowest_refusal"]))
    print("exit1: some frame failed and was reported; refused: exit 2 (bad input), slowest_s is the slowest of those")
    for name, bad, tail in failures:
        print("FAIL %s: %s: %s" % (name, bad, " | ".join(tail)))
    print("%d runs, %d failures (mutants in %s)" % (len(results), len(failures), a.keep))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
