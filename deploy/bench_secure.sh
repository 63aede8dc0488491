#!/usr/bin/env bash
# Cost of DDS-Security: the same runs plain and secured (--secure, keys made by make-keys.sh in a
# temporary folder), interleaved in one command, and the secured/plain ratios.
#
# Usage: deploy/bench_secure.sh [BUILD_DIR] [LOCKSTEP_S] [REALTIME_S] [REPEATS]
#          BUILD_DIR   default <repo>/build (bin/stt-*)
#          LOCKSTEP_S  sim seconds of the lockstep runs (default 6; dt = 1 ms: 1000 steps/s)
#          REALTIME_S  wall seconds of the realtime runs (default 10)
#          REPEATS     plain/secured pairs of each (default 2)
#   env STT_BENCH_KEEP=DIR  keep the run folders in DIR;  STT_BENCH_DOMAIN (default 153)
#
# Method: deploy/scenarios/mobile_robot_2d.yaml with sim.duration shortened (realtime: and
# settle_time beyond it, so the run lasts the whole duration), through deploy/launch.sh on the
# loopback profile (shared memory + UDP on 127.0.0.1). Lockstep: step time = summary.json
# wall_time / steps (the plant's loop: state out, tube and command back, one Bullet step). Realtime:
# stack_report.json latency_us (plant state publish -> first command with that seq, at the plant)
# when the plant reports it. Pairs run one after the other (plain, secured, plain, ...); the
# medians of each are compared. The machine may be shared: only the ratios mean something. Run it
# inside the loopback guard (no-offhost-traffic -- deploy/bench_secure.sh).
source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
lockstep_s=${2:-6}
realtime_s=${3:-10}
repeats=${4:-2}
domain=${STT_BENCH_DOMAIN:-153}
out=${STT_BENCH_KEEP:-$(mktemp -d /tmp/stt-bench-secure.XXXXXX)}
mkdir -p "$out"
keys=$out/keys
rm -rf "$keys"
"$here/security/make-keys.sh" "$keys" >"$out/make-keys.log" 2>&1 || { cat "$out/make-keys.log" >&2; exit 1; }

bench_scenario "$out/lockstep.yaml" "$lockstep_s"
bench_scenario "$out/realtime.yaml" "$realtime_s" "$("$py" -c "print(float('$realtime_s') + 10.0)")"

run() {  # run NAME SCENARIO [ARGS]: one launch.sh run into $out/NAME
  local name=$1 scenario=$2; shift 2
  rm -rf "${out:?}/$name"
  STT_BIN_DIR=$build/bin "$here/launch.sh" "$scenario" --domain "$domain" --out "$out/$name" "$@" \
    >"$out/$name.launch.log" 2>&1
  local rc=$?
  (( rc == 0 || rc == 3 )) || { echo "bench_secure.sh: $name exited $rc (see $out/$name.launch.log)" >&2; tail -3 "$out/$name.launch.log" >&2; }
}
for ((i = 1; i <= repeats; ++i)); do
  echo "== pair $i of $repeats"
  run "lockstep_plain_$i" "$out/lockstep.yaml"
  run "lockstep_secure_$i" "$out/lockstep.yaml" --secure "$keys"
  run "realtime_plain_$i" "$out/realtime.yaml" --realtime
  run "realtime_secure_$i" "$out/realtime.yaml" --realtime --secure "$keys"
done

python3 - "$out" "$repeats" <<'PY'
import json, os, statistics, sys
out, repeats = sys.argv[1], int(sys.argv[2])
def load(name, file):
    p = os.path.join(out, name, file)
    return json.load(open(p)) if os.path.exists(p) else None
def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None
rows = []
step = {}
for mode in ("plain", "secure"):
    vals = []
    for i in range(1, repeats + 1):
        s = load(f"lockstep_{mode}_{i}", "summary.json")
        vals.append(1e6 * s["wall_time"] / s["steps"] if s and s.get("steps") else None)
    step[mode] = med(vals)
    print(f"lockstep step time, {mode:6s}: " + ", ".join("-" if v is None else f"{v:.0f} us" for v in vals))
lat = {}
for mode in ("plain", "secure"):
    p50, p99, mean = [], [], []
    for i in range(1, repeats + 1):
        r = load(f"realtime_{mode}_{i}", "stack_report.json")
        l = (r or {}).get("latency_us") or {}
        p50.append(l.get("p50")); p99.append(l.get("p99")); mean.append(l.get("mean"))
    lat[mode] = (med(p50), med(p99), med(mean))
    print(f"realtime latency, {mode:6s}: p50 {p50}, p99 {p99} us")
def ratio(a, b):
    return "n/a" if a is None or b is None or b == 0 else f"{a / b:.2f}"
print()
print("| measure | plain | secured | secured / plain |")
print("|---|---|---|---|")
f = lambda v: "n/a" if v is None else f"{v:.0f} us"
print(f"| lockstep step time (median of {repeats}) | {f(step['plain'])} | {f(step['secure'])} | {ratio(step['secure'], step['plain'])} |")
for k, name in enumerate(("p50", "p99", "mean")):
    print(f"| realtime state->command latency {name} | {f(lat['plain'][k])} | {f(lat['secure'][k])} | {ratio(lat['secure'][k], lat['plain'][k])} |")
PY
echo "runs in $out"
