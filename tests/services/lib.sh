# Shared helpers of the multi-process DDS tests (sourced). Every process a test starts is
# recorded and reaped on exit (success, failure, timeout or signal); Fast DDS SHM files created
# during the test and no longer locked by a live process are removed.
set -uo pipefail
: "${STT_BIN_DIR:?STT_BIN_DIR must point at the folder with the stt-* binaries}"
STT_SOURCE_DIR=${STT_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
PROFILE=${PROFILE:-$STT_SOURCE_DIR/deploy/profiles/loopback.xml}
export FASTRTPS_DEFAULT_PROFILES_FILE=$PROFILE
WORK=$(mktemp -d /tmp/stt-dds-test.XXXXXX)
_shm_before=$WORK/.shm_before
ls /dev/shm 2>/dev/null | sort >"$_shm_before"
_pids=()

spawn() {  # spawn LOGFILE CMD... ; sets SPAWNED_PID
  local log=$1; shift
  "$@" >"$log" 2>&1 &
  SPAWNED_PID=$!
  _pids+=("$SPAWNED_PID")
}

reap_all() {
  local pid deadline
  for pid in "${_pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  deadline=$((SECONDS + 5))
  for pid in "${_pids[@]}"; do
    while kill -0 "$pid" 2>/dev/null && (( SECONDS < deadline )); do sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  _pids=()
}

shm_cleanup() {
  local f
  while read -r f; do
    case $f in
      fastrtps_*_el|fastrtps_*_sl)
        [[ -e /dev/shm/$f ]] || continue
        if flock -n -x "/dev/shm/$f" true 2>/dev/null; then
          rm -f "/dev/shm/$f" "/dev/shm/${f%_??}" "/dev/shm/sem.${f%_??}_mutex"
        fi ;;
      fastrtps_port[0-9]*)  # a port segment left without its lock file (its owner was killed)
        [[ $f == *_el || $f == *_sl ]] && continue
        [[ -e /dev/shm/${f}_el || -e /dev/shm/${f}_sl ]] && continue
        rm -f "/dev/shm/$f" "/dev/shm/sem.${f}_mutex" ;;
    esac
  done < <(ls /dev/shm 2>/dev/null | sort | comm -13 "$_shm_before" -)
}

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
