"""The generator's true movement times of a synthetic study's Fitts trials, as phri-assess fitts
--trials reads them (participant number in study.yaml's order, D, W in m, movement_time in s),
so that the report can set the fit of the recorded times beside the fit of the true ones, both
made by the same tool. A lab's study has no truth: the table is then empty (header only).

    truth_movements.py STUDY_DIR OUT.csv
"""
import json
import os
import sys

import yaml

study_dir, out = sys.argv[1], sys.argv[2]
study = yaml.safe_load(open(os.path.join(study_dir, "study.yaml")))
rows = []
for number, person in enumerate(study["participants"], start=1):
    for t in person["trials"].get("fitts", []):
        m = json.load(open(os.path.join(study_dir, t)))
        c, truth = m.get("conditions", {}), m.get("truth", {})
        if "movement_time_s" in truth:
            rows.append(f"{number},{c['distance_m']!r},{c['width_m']!r},{truth['movement_time_s']!r}")
with open(out + ".tmp", "w") as f:
    f.write("participant,D,W,movement_time\n" + "".join(r + "\n" for r in rows))
os.replace(out + ".tmp", out)
