#!/usr/bin/env python3
"""compare_runs.py REFERENCE_DIR CANDIDATE_DIR: trace.csv must agree to 1e-9 at every step and
summary.json in every key but wall_time (the lockstep stack against stt-sim)."""
import csv
import json
import math
import sys

a, b = sys.argv[1], sys.argv[2]
ra = list(csv.reader(open(a + "/trace.csv")))
rb = list(csv.reader(open(b + "/trace.csv")))
if ra[0] != rb[0]:
    sys.exit(f"headers differ: {ra[0]} vs {rb[0]}")
if len(ra) < 2:
    sys.exit("stt-sim's trace.csv has no step: nothing to compare")
if len(ra) != len(rb):
    sys.exit(f"row counts differ: stt-sim {len(ra) - 1}, stack {len(rb) - 1}")
worst = 0.0
for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=1):
    for name, u, v in zip(ra[0], x, y):
        fu, fv = float(u), float(v)
        if math.isnan(fu) and math.isnan(fv): continue
        if fu == fv: continue
        d = abs(fu - fv)
        worst = max(worst, d)
        if not d <= 1e-9:
            sys.exit(f"step row {i}, column {name}: stt-sim {u}, stack {v} (|diff| {d:g})")
sa = json.load(open(a + "/summary.json")); sb = json.load(open(b + "/summary.json"))
for k, v in sa.items():
    if k == "wall_time": continue
    if k not in sb: sys.exit(f"summary key {k} missing in the stack's summary.json")
    w = sb[k]
    if isinstance(v, float) or isinstance(w, float):
        if not (v == w or abs(float(v) - float(w)) <= 1e-9):
            sys.exit(f"summary {k}: stt-sim {v}, stack {w}")
    elif v != w:
        sys.exit(f"summary {k}: stt-sim {v}, stack {w}")
print(f"OK: {len(ra) - 1} steps, max |diff| {worst:g}; summaries agree")
