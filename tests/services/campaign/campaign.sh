#!/usr/bin/env bash
# End-to-end tests of stt-campaign (docs/CAMPAIGN.md).
#   campaign.sh small PLANT RUNS  CAMPAIGN SIM SOURCE_DIR   certified campaign (the certificate with
#                                                           its sampled_funnel rows): exit 0, every
#                                                           output, stt-sim reproduces kept runs
#   campaign.sh failures          CAMPAIGN SIM SOURCE_DIR   --mass-factor breaks the plant bounds:
#                                                           exit 3, failures/<i>.yaml reproduced
#   campaign.sh gap               CAMPAIGN SIM SOURCE_DIR   --continuous-time: every violation has a
#                                                           sampled_funnel index >= 1, and stt-check
#                                                           refuses its failure file
#   campaign.sh options           CAMPAIGN SIM SOURCE_DIR   bad options: exit 2
#   campaign.sh plot              CAMPAIGN SIM SOURCE_DIR   deploy/plot_campaign.py writes its PNGs
set -uo pipefail
mode=$1; shift
case $mode in
  small) plant=$1 runs=$2; shift 2 ;;
esac
campaign=$1 sim=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
finish() {
  (( failures == 0 )) || { echo "$failures failure(s)" >&2; exit 1; }
  echo "PASS campaign $mode"
  exit 0
}

# same_as_row RUNS_CSV INDEX SUMMARY_JSON: the stt-sim summary equals the campaign's row exactly.
same_as_row() {
  python3 - "$@" <<'PY'
import csv, json, math, sys
rows = {r["index"]: r for r in csv.DictReader(open(sys.argv[1]))}
row, s = rows[sys.argv[2]], json.load(open(sys.argv[3]))
def num(text):
    return float(text)
checks = [
    ("reached", row["reached"] == "1", s["reached"]),
    ("reach_time", num(row["reach_time"]) if row["reached"] == "1" else None,
     s["reach_time"] if s["reached"] else None),
    ("max_tau_ratio", num(row["max_tau_ratio"]), s["max_tau_ratio"]),
    ("max_funnel_ratio", num(row["max_funnel_ratio"]), s["max_funnel_ratio"]),
    ("tube_exits", int(row["tube_exits"]), s["tube_exits"]),
    ("collisions", int(row["collisions"]), s["collisions"]),
    ("steps", int(row["steps"]), s["steps"]),
    ("min_clearance", num(row["min_clearance"]),
     math.inf if s["min_clearance"] is None else s["min_clearance"]),
]
bad = [f"{k}: campaign {a!r}, stt-sim {b!r}" for k, a, b in checks if a != b]
if bad:
    sys.exit("run " + sys.argv[2] + ": " + "; ".join(bad))
PY
}

# expect_rc CODE CMD...: runs CMD (output in $work/out, $work/err), checks its exit code.
expect_rc() {
  local code=$1; shift
  local rc=0
  "$@" >"$work/out" 2>"$work/err" || rc=$?
  (( rc == code )) || fail "$* exited $rc, expected $code: $(tail -c 600 "$work/err")"
}

case $mode in
small)
  out=$work/campaign
  expect_rc 0 "$campaign" --plant "$plant" --runs "$runs" --seed 1 --out "$out" --jobs 2 \
    --duration-cap 40 --keep-scenarios --quiet
  cat "$work/out"
  for f in runs.csv report.json report.md; do [[ -s $out/$f ]] || fail "no $f"; done
  rows=$(($(wc -l <"$out/runs.csv") - 1))
  (( rows == runs )) || fail "runs.csv has $rows rows, expected $runs"
  [[ -z $(ls -A "$out/failures") ]] || fail "failures written: $(ls "$out/failures")"
  python3 - "$out/report.json" "$runs" <<'PY' || fail "report.json"
import json, sys
j = json.load(open(sys.argv[1]))
runs = int(sys.argv[2])
assert j["runs"] == runs and j["sampled_data_condition"] is True, j
assert j["outcomes"]["violation_runs"] == 0, j["outcomes"]
assert j["outcomes"]["task_met"] + j["outcomes"]["not_reached_by_duration_cap"] == runs, j
assert j["draws"]["attempts"] == runs + j["draws"]["refused"], j["draws"]
assert j["reach_time"]["reached_runs"] == j["outcomes"]["task_met"], j
PY
  # The written scenarios are the runs: stt-sim gives each the same summary (two of them here).
  for index in 0 $((runs - 1)); do
    yaml=$out/scenarios/$index.yaml
    [[ -s $yaml ]] || { fail "no $yaml"; continue; }
    # 3 (task not met) is a run the duration cap stopped: the campaign's row says so too, and
    # same_as_row compares the outcome.
    sim_rc=0
    "$sim" "$yaml" --out "$work/sim$index" --quiet >/dev/null 2>"$work/sim.err" || sim_rc=$?
    (( sim_rc == 0 || sim_rc == 3 )) ||
      fail "stt-sim $yaml exited $sim_rc: $(tail -c 300 "$work/sim.err")"
    same_as_row "$out/runs.csv" "$index" "$work/sim$index/summary.json" || fail "stt-sim differs"
  done
  finish
  ;;
failures)
  out=$work/broken
  expect_rc 3 "$campaign" --plant planar --runs 3 --seed 4 --out "$out" --jobs 2 \
    --duration-cap 20 --mass-factor 0.02 --quiet
  ls "$out"/failures/*.yaml >/dev/null 2>&1 || fail "no failures/<index>.yaml"
  grep -q "Failure-path test" "$out/report.md" || fail "report.md does not say it is a test"
  python3 - "$out/report.json" <<'PY' || fail "report.json"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["outcomes"]["violation_runs"] > 0, j["outcomes"]
assert len(j["failures"]) == j["outcomes"]["violation_runs"], j["failures"]
assert all(f["reproduced"] for f in j["failures"]), j["failures"]
PY
  first=$(ls "$out"/failures/*.yaml | head -1)
  index=$(basename "$first" .yaml)
  head -3 "$first" | grep -q "NOT a certificate hole" || fail "$first: no comment on the test"
  rc=0; "$sim" "$first" --out "$work/sim" --quiet >/dev/null 2>"$work/sim.err" || rc=$?
  [[ -f $work/sim/summary.json ]] || fail "stt-sim $first exited $rc without a summary"
  same_as_row "$out/runs.csv" "$index" "$work/sim/summary.json" || fail "stt-sim differs"
  finish
  ;;
gap)
  out=$work/plain
  rc=0
  "$campaign" --plant quadrotor --runs 6 --seed 1 --out "$out" --jobs 2 --duration-cap 30 \
    --continuous-time --quiet >"$work/out" 2>"$work/err" || rc=$?
  (( rc == 0 || rc == 3 )) || fail "exit $rc: $(tail -c 600 "$work/err")"
  python3 - "$out/runs.csv" <<'PY' || fail "a violation the sampled_funnel index does not explain"
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    # The campaign's verdict is the rows' figures: a violation is any of these.
    violated = (int(r["tube_exits"]) > 0 or int(r["collisions"]) > 0 or
                float(r["max_tau_ratio"]) > 1.0 or float(r["max_funnel_ratio"]) >= 1.0)
    assert (r["violation"] == "1") == violated, r
    if r["violation"] == "1":
        assert float(r["sampled_data_index"]) >= 1.0, r
        assert r["tube_exits"] == "0" and r["collisions"] == "0", r
        assert float(r["max_funnel_ratio"]) >= 1.0, r
PY
  if (( rc == 3 )); then
    first=$(ls "$out"/failures/*.yaml | head -1)
    index=$(basename "$first" .yaml)
    # The certificate (sampled at dt, the default) refuses the file, naming the sampled-data
    # funnel; the continuous-time certificate accepts it.
    check=$(dirname "$sim")/stt-check
    expect_rc 1 "$check" "$first"
    grep -q "sampled_funnel\[" "$work/err" || fail "stt-check's refusal does not name sampled_funnel"
    expect_rc 0 "$check" "$first" --continuous-time
    expect_rc 1 "$sim" "$first" --out "$work/refused" --quiet
    # Run anyway, it leaves the funnel as the campaign saw.
    sim_rc=0
    "$sim" "$first" --out "$work/sim" --quiet --allow-infeasible >/dev/null 2>"$work/sim.err" ||
      sim_rc=$?
    [[ -f $work/sim/summary.json ]] || fail "stt-sim --allow-infeasible exited $sim_rc, no summary"
    python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); assert s["max_funnel_ratio"] >= 1.0, s["max_funnel_ratio"]' \
      "$work/sim/summary.json" || fail "stt-sim's run stays in the funnel"
    same_as_row "$out/runs.csv" "$index" "$work/sim/summary.json" || fail "stt-sim differs"
  fi
  echo "plain certificate campaign exit $rc"
  finish
  ;;
options)
  expect_rc 2 "$campaign" --plant boat --runs 2 --seed 1 --out "$work/o"
  expect_rc 2 "$campaign" --plant planar --seed 1 --out "$work/o"
  expect_rc 2 "$campaign" --plant planar --runs 0 --seed 1 --out "$work/o"
  expect_rc 2 "$campaign" --plant planar --runs 2 --seed 1 --out "$work/o" --jobs 0
  expect_rc 2 "$campaign" --plant planar --runs 2 --seed 1 --out "$work/o" --duration-cap -1
  touch "$work/file"
  expect_rc 2 "$campaign" --plant planar --runs 2 --seed 1 --out "$work/file/sub"
  grep -q -- "--out" "$work/err" || fail "the unusable --out is not named"
  expect_rc 0 "$campaign" --help
  grep -q "Exit codes" "$work/out" || fail "--help has no exit codes"
  finish
  ;;
plot)
  py=/usr/bin/python3
  [[ -x $py ]] || py=python3
  "$py" -c "import matplotlib" 2>/dev/null || { echo "SKIP: no matplotlib"; exit 77; }
  out=$work/planar
  expect_rc 0 "$campaign" --plant planar --runs 3 --seed 2 --out "$out" --jobs 2 \
    --duration-cap 40 --quiet
  expect_rc 0 "$py" "$src/deploy/plot_campaign.py" "$out" --gap "$work/gap.png"
  for png in "$out/reach_times.png" "$work/gap.png"; do
    [[ $(head -c 8 "$png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] || fail "$png is no PNG"
  done
  finish
  ;;
*)
  echo "unknown mode $mode" >&2
  exit 2
  ;;
esac
