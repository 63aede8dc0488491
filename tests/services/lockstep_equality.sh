#!/usr/bin/env bash
# Lockstep full stack (deploy/launch.sh) vs the in-process runner (stt-sim) on the same
# scenario: trace.csv must agree to 1e-9 at every step, summary.json in every number but the
# wall time.   lockstep_equality.sh DOMAIN [SCENARIO [DURATION_S]]
# DURATION_S shortens the scenario's sim.duration (a copy in the work folder), so the full
# case studies can be compared over their first seconds within the CI budget.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml}
if [[ -n ${3:-} ]]; then
  sed -E "s/^(  duration:).*/\1 $3/" "$scenario" > "$WORK/shortened.yaml"
  scenario=$WORK/shortened.yaml
fi

spawn "$WORK/sim.log" "$STT_BIN_DIR/stt-sim" "$scenario" --out "$WORK/sim" --quiet
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
(( rc == 124 )) && fail "stt-sim timed out"
(( rc == 0 || rc == 3 )) || { cat "$WORK/sim.log" >&2; fail "stt-sim exited with $rc"; }

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --out "$WORK/dds" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
(( rc == 0 || rc == 1 )) || { tail -n 20 "$WORK"/dds/*.log >&2; fail "launch.sh exited with $rc"; }

python3 - "$WORK/sim" "$WORK/dds" <<'PY' || fail "traces differ"
import csv, json, math, sys
a, b = sys.argv[1], sys.argv[2]
ra = list(csv.reader(open(a + "/trace.csv")))
rb = list(csv.reader(open(b + "/trace.csv")))
if ra[0] != rb[0]:
    sys.exit(f"headers differ: {ra[0]} vs {rb[0]}")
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
PY
[[ -f $WORK/dds/obstacles.csv ]] || fail "no obstacles.csv from the stack"
cmp -s "$WORK/sim/obstacles.csv" "$WORK/dds/obstacles.csv" || fail "obstacles.csv differ"
echo "PASS lockstep equality"
