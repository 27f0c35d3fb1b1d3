"""What the two OpenSim comparison benchmarks (bench_opensim.py, bench_gait.py) share: the
repository root, their common flags, and reading the per-frame time a tool prints."""
import argparse
import os
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse_arguments(doc):
    """--build, --reference and --reps, with the script's docstring as its help."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--reference", default=os.path.join(ROOT, "tests", "reference"))
    ap.add_argument("--reps", type=int, default=3)
    return ap.parse_args()


def run_tool(cmd, cwd=None):
    """Runs one of our tools; returns its printed per-frame time (ms, NaN if it printed none)
    and its frame count (None if it printed none)."""
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=cwd)
    m = re.search(r"([0-9.]+) ms per frame", out.stderr)
    n = re.search(r"(\d+) frames", out.stderr)
    return (float(m.group(1)) if m else float("nan")), (int(n.group(1)) if n else None)
