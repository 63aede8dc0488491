# Shared helpers of the multi-process DDS tests (sourced). The process and shared-memory
# housekeeping and the exit-code table are deploy/lib/processes.sh, the same as deploy/launch.sh
# uses: every process a test starts goes through `spawn` and is reaped by PID on exit (success,
# failure, timeout or signal); Fast DDS SHM files created during the test and no longer locked by
# a live process are removed.
set -uo pipefail
: "${STT_BIN_DIR:?STT_BIN_DIR must point at the folder with the stt-* binaries}"
STT_SOURCE_DIR=${STT_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
PROCESSES_LOG_PREFIX=${PROCESSES_LOG_PREFIX:-$(basename "$0")}
source "$STT_SOURCE_DIR/deploy/lib/processes.sh"  # EXIT_*, spawn, reap_all, shm_*
PROFILE=${PROFILE:-$STT_SOURCE_DIR/deploy/profiles/loopback.xml}
export FASTRTPS_DEFAULT_PROFILES_FILE=$PROFILE
WORK=$(mktemp -d /tmp/stt-dds-test.XXXXXX)
shm_snapshot "$WORK/.shm_before"

_finish() {
  local rc=$?
  reap_all
  shm_cleanup
  if (( rc == 0 )) && [[ -z ${KEEP_WORK:-} ]]; then rm -rf "$WORK"; else echo "test outputs kept in $WORK" >&2; fi
  exit $rc
}
trap _finish EXIT
trap 'echo "interrupted" >&2; exit 130' INT TERM

fail() { echo "FAIL: $*" >&2; exit 1; }

# wait_pid PID SECONDS: waits for PID to exit, returns its exit code, or 124 after the timeout.
wait_pid() {
  local pid=$1 limit=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null; do
    (( SECONDS >= limit )) && return 124
    sleep 0.1
  done
  wait "$pid"
}

# wait_ready DIR SECONDS NAME...: waits until every NAME has written DIR/NAME.ready (the
# services' readiness file); fails when one exits first (printing DIR/NAME.console.log) or when
# SECONDS pass. The PIDs come from the caller's associative array `pid` (pid[NAME]).
wait_ready() {
  local dir=$1 deadline=$((SECONDS + $2)) n
  shift 2
  for n in "$@"; do
    until [[ -f $dir/$n.ready ]]; do
      (( SECONDS > deadline )) && fail "$n not ready"
      kill -0 "${pid[$n]}" 2>/dev/null || { cat "$dir/$n.console.log" >&2; fail "$n died before ready"; }
      sleep 0.1
    done
  done
}

# exit_name CODE: the name of an exit code of the table, for messages.
exit_name() {
  case $1 in
    "$EXIT_TASK_MET") echo "task met" ;;
    "$EXIT_INFEASIBLE") echo "infeasible design refused" ;;
    "$EXIT_CONFIG") echo "malformed scenario/options/profile" ;;
    "$EXIT_TASK_NOT_MET") echo "task not met" ;;
    "$EXIT_FAULT") echo "fault" ;;
    "$EXIT_BAD_BAG") echo "bad bag" ;;
    "$EXIT_INTERRUPTED") echo "interrupted" ;;
    124) echo "timed out" ;;
    *) echo "unexpected" ;;
  esac
}

# degraded_realtime_outcome_ok RC SUMMARY_JSON: the verdict of a realtime run under a DEGRADED
# condition the certificate does not cover (DATA submessages dropped by the lossy test transport,
# every core saturated by a CPU hog): acceptable when the task was met, or when the one criterion
# it missed is the certificate monitor's funnel bound while reached, tube, collision and input
# bound all hold. Under loss or starvation the plant holds a command longer than the sample period
# dt the sampled-data funnel condition assumes (docs/CERTIFICATE.md), so Stage 2's funnel is not
# guaranteed there (docs/FAULTS.md); the undegraded realtime run must meet the task in full
# (realtime_run.sh).
degraded_realtime_outcome_ok() {
  local rc=$1 summary=$2
  (( rc == EXIT_TASK_MET )) && return 0
  (( rc == EXIT_TASK_NOT_MET )) || return 1
  python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ok = (s["unmet"] == ["certificate exceeded: funnel"] and s["reached"] and s["tube_exits"] == 0
      and s["collisions"] == 0 and s["max_tau_ratio"] <= 1.0)
if ok:
    print(f"DEGRADED run: funnel not held, max |eps_v| = {s['max_funnel_ratio']:.3g} "
          "(reached, no tube exit, no collision, |tau| within tau_max)")
sys.exit(0 if ok else 1)
PY
}

# no_command_beyond_bound DIR: fails unless DIR/stack_report.json says the plant dropped no
# command beyond the input bound. The realtime plant never applies such a command (it brakes
# instead), so the summary's max_tau_ratio stays <= 1 even for a controller that broke its bound;
# this counter is what shows it.
no_command_beyond_bound() {
  local report=$1/stack_report.json n
  [[ -f $report ]] || fail "no $report"
  n=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["commands_beyond_bound"])' \
    "$report") || fail "$report has no commands_beyond_bound"
  (( n == 0 )) || fail "the plant dropped $n commands with |tau| beyond tau_max ($report)"
  echo "plant: no command beyond tau_max"
}

# wait_until SECONDS CMD...: runs CMD every 0.05 s until it succeeds (returns 0) or SECONDS pass
# (returns 124).
wait_until() {
  local deadline
  deadline=$(($(date +%s%N) + $(awk -v s="$1" 'BEGIN { printf "%.0f", s * 1e9 }')))
  shift
  until "$@"; do
    (( $(date +%s%N) >= deadline )) && return 124
    sleep 0.05
  done
}

# sample_t DOMAIN TOPIC: the `t` (s) of the next sample on TOPIC (stt-topic echo --once), or
# nothing when none arrives within 5 s.
sample_t() {
  timeout 15 "$STT_BIN_DIR/stt-topic" --profile "$PROFILE" --domain "$1" --timeout 5 echo --once \
    "$2" 2>/dev/null | awk '$1 == "t:" { print $2; exit }'
}

# sample_t_at_least DOMAIN TOPIC T: true when the next sample on TOPIC has t >= T s (a run's
# progress in its own time, for wait_until: "mid-run" is then a sim time, not a guess at how
# long the start takes on a loaded machine).
sample_t_at_least() {
  local t
  t=$(sample_t "$1" "$2")
  [[ -n $t ]] && awk -v t="$t" -v want="$3" 'BEGIN { exit !(t >= want) }'
}

# log_count FILE TEXT: lines of FILE holding TEXT (0 without the file). log_grew FILE TEXT N: true
# once more than N do (with wait_until: a log line that comes after a given moment).
log_count() { grep -c -- "$2" "$1" 2>/dev/null || true; }
log_grew() { (( $(log_count "$1" "$2") > $3 )); }

# The hand-started stacks' faults (the caller's $domain, $out and pid[NAME]):
# at_mid_run T: waits (60 s at most) until the plant state's t >= T s, and the plant still runs.
at_mid_run() {
  wait_until 60 sample_t_at_least "$domain" /stt/plant_state "$1" || fail "the run did not reach t = $1 s"
  kill -0 "${pid[stt-plant-sim]}" 2>/dev/null || fail "the run ended before the kill"
}
# kill_stage NAME: SIGKILL of pid[NAME], reaped; killed_at: the wall time (s) just before it.
kill_stage() {
  killed_at=$(date +%s.%N)
  kill -KILL "${pid[$1]}"
  wait "${pid[$1]}" 2>/dev/null
}
# stale_tube_reports: the controller's "stale input (tube" lines so far. wait_stale_tube SINCE:
# waits (20 s at most) for one more than SINCE.
stale_tube_reports() { log_count "$out/stt-controller.log" "stale input (tube"; }
wait_stale_tube() {
  wait_until 20 log_grew "$out/stt-controller.log" "stale input (tube" "$1" ||
    fail "the controller did not report the tube stale within 20 s"
}
# wait_stage_exit NAME SECONDS CODE: waits for pid[NAME]; exited_at: the wall time (s) it was seen
# gone; fails when it runs on after SECONDS or exits other than CODE (the tail of its log).
wait_stage_exit() {
  local rc=0
  wait_pid "${pid[$1]}" "$2" || rc=$?
  exited_at=$(date +%s.%N)
  (( rc == 124 )) && fail "$1 did not exit within $2 s"
  (( rc == $3 )) || { tail -n 5 "$out/$1.log" >&2; fail "$1 exited $rc ($(exit_name "$rc")), expected $3 ($(exit_name "$3"))"; }
}
