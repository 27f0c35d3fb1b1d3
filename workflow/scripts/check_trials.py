"""Fails (exit 1, naming them) when any trial failed; else writes the marker file."""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
failed = [r for r in rows if r["ok"] != "yes"]
if failed:
    for r in failed:
        print(f"check_trials: {r['participant']} {r['kind']}/{r['trial']} failed: {r['error']}", file=sys.stderr)
    print(f"check_trials: {len(failed)} of {len(rows)} trials failed (the report lists them)", file=sys.stderr)
    sys.exit(1)
with open(sys.argv[2], "w") as f:
    f.write(f"{len(rows)} trials ok\n")
