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
