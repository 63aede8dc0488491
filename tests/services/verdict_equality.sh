#!/usr/bin/env bash
# One verdict: every shipped scenario (and a short one that meets its task) gives the same exit
# code and the same summary.json verdict in-process (stt-sim) and through the stack
# (deploy/launch.sh, lockstep).   verdict_equality.sh DOMAIN [DURATION_S]
# DURATION_S (default 2) shortens the shipped case studies (a copy in the work folder) so the
# test fits the CI budget; the task-met case runs whole.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
duration=${2:-2.0}
fields=(feasible reached tube_exits collisions max_tau_ratio task_met outcome exit_code unmet)
cases=("$STT_SOURCE_DIR/tests/services/data/verdict_met_2d.yaml")
for s in "$STT_SOURCE_DIR"/deploy/scenarios/*.yaml; do
  # Lockstep (a realtime run is not bit-equal to stt-sim; mobile_robot_2d_diffdrive is realtime).
  sed -E "s/^(  duration:).*/\1 $duration/; s/^(  clock:).*/\1 lockstep/" "$s" >"$WORK/$(basename "$s")"
  cases+=("$WORK/$(basename "$s")")
done
(( ${#cases[@]} >= 7 )) || fail "only ${#cases[@]} scenarios found"

declare -A seen=()
for s in "${cases[@]}"; do
  name=$(basename "$s" .yaml)
  spawn "$WORK/$name.sim.log" "$STT_BIN_DIR/stt-sim" "$s" --out "$WORK/$name.sim" --quiet
  sim_rc=0; wait_pid "$SPAWNED_PID" 300 || sim_rc=$?
  (( sim_rc == 124 )) && fail "$name: stt-sim timed out"
  spawn "$WORK/$name.stack.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
    "$s" --out "$WORK/$name.stack" --domain "$domain"
  stack_rc=0; wait_pid "$SPAWNED_PID" 600 || stack_rc=$?
  (( stack_rc == 124 )) && fail "$name: launch.sh timed out"
  (( sim_rc == stack_rc )) ||
    { tail -n 5 "$WORK/$name.stack.log" >&2; fail "$name: stt-sim exited $sim_rc, the stack $stack_rc"; }
  seen[$sim_rc]=1
  if [[ -f $WORK/$name.sim/summary.json || -f $WORK/$name.stack/summary.json ]]; then
    python3 - "$WORK/$name.sim/summary.json" "$WORK/$name.stack/summary.json" "$sim_rc" \
      "${fields[@]}" <<'PY' || fail "$name: verdicts differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
code = int(sys.argv[3])
for key in sys.argv[4:]:
    if a.get(key) != b.get(key):
        sys.exit(f"summary {key}: stt-sim {a.get(key)!r}, stack {b.get(key)!r}")
if a["exit_code"] != code:
    sys.exit(f"summary exit_code {a['exit_code']} but the process exited {code}")
PY
  fi
  echo "OK $name: exit $sim_rc both ways$(
    [[ -f $WORK/$name.sim/summary.json ]] && python3 -c 'import json,sys; print(", " + json.load(open(sys.argv[1]))["outcome"])' "$WORK/$name.sim/summary.json")"
done
# The cases must cover a met task, an unmet one and a refused design.
for code in 0 1 3; do [[ -n ${seen[$code]:-} ]] || fail "no case ended with exit code $code"; done
echo "PASS verdict equality"
