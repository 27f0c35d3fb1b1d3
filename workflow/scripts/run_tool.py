"""Runs one tool and records its outcome in a status file, whatever the outcome.

    run_tool.py --status STATUS.json -- TOOL ARGS...

The status holds the command, the exit code and, on failure, the tool's last error line
("tool: error: file:line: message"). It exits 0 so that the workflow goes on with every other
trial; check_trials.py fails the run at the end.
"""
import argparse
import json
import os
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--status", required=True)
    parser.add_argument("command", nargs=argparse.REMAINDER)
    a = parser.parse_args()
    command = a.command[1:] if a.command and a.command[0] == "--" else a.command
    start = time.monotonic()
    run = subprocess.run(command, capture_output=True, text=True)
    errors = [line for line in run.stderr.splitlines() if ": error: " in line]
    status = {
        "ok": run.returncode == 0,
        "exit_code": run.returncode,
        "error": errors[-1] if errors else (run.stderr.strip().splitlines()[-1] if run.returncode and run.stderr.strip() else ""),
        "seconds": round(time.monotonic() - start, 3),
        "command": command,
    }
    tmp = a.status + ".tmp"
    os.makedirs(os.path.dirname(os.path.abspath(a.status)), exist_ok=True)
    with open(tmp, "w") as f:
        json.dump(status, f, indent=1)
    os.replace(tmp, a.status)
    if run.returncode:
        print(f"run_tool: {command[0]} failed ({run.returncode}): {status['error']}", file=sys.stderr)


if __name__ == "__main__":
    main()
