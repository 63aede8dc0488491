#!/usr/bin/env bash
# The test job on a fresh Debian machine: install the Debian packages, build with warnings as
# errors, check the one clang-format style, run the whole ctest suite, then every fuzz target for
# a bounded time and the unit suite under ASan + UBSan (docs/FUZZING.md, "CI"; STT_CI_FUZZ=0 and
# STT_CI_SANITIZE=0 skip them on a developer's machine). Where the loopback
# guard ../shared/tools/no-offhost-traffic exists (developer machines, CI) the suite runs inside
# it, after the apt-get set-up (which needs the network): it fails if any packet leaves loopback.
#
#   deploy/run-tests.sh [extra ctest arguments, e.g. -L long or -LE long]
#   (STT_CI_SOAK=1 also runs the soaks, label soak)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${STT_BUILD_DIR:-$root/build-tests}

# Every step prints its heading and, when it ends, its wall time; the times of all steps are
# printed again at the end, also when a step failed.
step_name="" step_start=$SECONDS step_times=()
end_step() {
  [[ -n $step_name ]] || return 0
  step_times+=("$(printf '%6d s  %s' $((SECONDS - step_start)) "$step_name")")
  echo "-- $step_name: $((SECONDS - step_start)) s"
  step_name=""
}
step() { end_step; step_name=$1; step_start=$SECONDS; echo "== $1"; }
trap 'end_step; printf "%s\n" "== step times (total $SECONDS s)" "${step_times[@]}"' EXIT

step "install the Debian packages"

"$root/deploy/install-deps.sh"

# Test-only npm packages (Foxglove's bag reader, pinned by package-lock.json), installed here
# because the suite runs without network inside the guard; without node the test skips.
if command -v npm > /dev/null; then
  step "npm ci (tests/services/bag_reader)"
  (cd "$root/tests/services/bag_reader" && npm ci --no-audit --no-fund --loglevel=error)
fi

step "clang-format check"
cd "$root"
mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null ||
  find common services tests -name '*.cpp' -o -name '*.hpp')
clang-format --dry-run --Werror "${sources[@]}"

# The loopback guard: $STT_NO_OFFHOST, else ../shared/tools/no-offhost-traffic next to the
# repository. CMake wraps each DDS test in it as well (tests/services/CMakeLists.txt).
guard=()
for candidate in "${STT_NO_OFFHOST:-}" "$root/../shared/tools/no-offhost-traffic"; do
  if [[ -n $candidate && -x $candidate ]]; then
    guard=("$(cd "$(dirname "$candidate")" && pwd)/$(basename "$candidate")" --)
    break
  fi
done

step "build (warnings are errors)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSTT_WERROR=ON \
  -DSTT_NO_OFFHOST="${guard[0]:-}"
cmake --build "$build" -j"$(nproc)"

step "ctest ${guard:+inside ${guard[0]}}"
cd "$build"
# 4 ctest slots on the 2 cores, shared out by tests/ctest_resources.json: a realtime stack test
# takes 3 of them, a lockstep stack test or any other test 1 (tests/services/CMakeLists.txt,
# "Scheduling"). The soaks (label soak: the 300-run campaigns) run only with STT_CI_SOAK=1.
soak=(-LE soak)
[[ ${STT_CI_SOAK:-0} == 1 ]] && soak=()
"${guard[@]}" ctest --output-on-failure -j4 --resource-spec-file "$root/tests/ctest_resources.json" \
  --timeout 1800 "${soak[@]}" "$@"

# The sanitized steps (docs/FUZZING.md, "CI"), on by default, share one clang build with ASan +
# UBSan (and libFuzzer's coverage instrumentation) in $STT_FUZZ_BUILD_DIR (build-fuzz):
#   STT_CI_FUZZ        every fuzz_<name> target for STT_FUZZ_SECONDS (default 20), two at a time
#                      (one per core), from its committed seeds and regressions (libFuzzer seed
#                      STT_FUZZ_SEED, default 1); new inputs go to a scratch corpus, a crash leaves
#                      its input in $fuzz_build/artifacts (commit it under
#                      tests/fuzz/regressions/<target>/ with the fix).
#   STT_CI_SANITIZE    the GoogleTests (label gtest: they start no DDS process) and the replays of
#                      every committed fuzz input (label fuzz_replay), sanitized, without the label
#                      long; a finding aborts the test.
fuzz_names=(scenario plant_state tube command obstacle_measurements obstacle_estimates sim_events
  health run_control odometry bag)
fuzz_build=${STT_FUZZ_BUILD_DIR:-$root/build-fuzz}
sanitized_targets=()
[[ ${STT_CI_FUZZ:-1} == 1 ]] && sanitized_targets+=("${fuzz_names[@]/#/fuzz_}")
[[ ${STT_CI_SANITIZE:-1} == 1 ]] && sanitized_targets+=(stt_gtests stt_fuzz_replays)
if (( ${#sanitized_targets[@]} )); then
  step "sanitized build (clang, ASan + UBSan + libFuzzer instrumentation)"
  cmake -S "$root" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DSTT_FUZZ=ON -DSTT_BUILD_BENCHMARKS=OFF
  cmake --build "$fuzz_build" -j"$(nproc)" --target "${sanitized_targets[@]}"
fi

if [[ ${STT_CI_FUZZ:-1} == 1 ]]; then
  fuzz_seconds=${STT_FUZZ_SECONDS:-20}
  # A fixed seed: CI explores the same inputs each run (a faster machine: more of them), so a
  # finding there is reproducible here; STT_FUZZ_SEED=0 lets libFuzzer pick one (deeper runs).
  fuzz_seed=${STT_FUZZ_SEED:-1}
  step "fuzz targets, ${fuzz_seconds} s each, $(nproc) at a time"
  mkdir -p "$fuzz_build/artifacts"
  fuzz_logs=$(mktemp -d)
  fuzz_one() {  # fuzz_one NAME: fuzzes one target; its output goes to $fuzz_logs/NAME.log
    local name=$1 target=$fuzz_build/tests/fuzz/fuzz_$1 scratch max_len=4096 rc=0
    local seeds=("$root/tests/fuzz/corpus/$name")
    [[ -d $root/tests/fuzz/regressions/$name ]] && seeds+=("$root/tests/fuzz/regressions/$name")
    [[ $name == scenario ]] && seeds+=("$root/deploy/scenarios" "$root/tests/data/scenarios")
    # The stack's samples and scenarios are smaller; the bag seed is 5.5 KB.
    [[ $name == bag ]] && max_len=16384
    scratch=$(mktemp -d)
    # -max_total_time bounds the run; -timeout (s per input) and -rss_limit_mb bound one input.
    ASAN_OPTIONS=halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      timeout $((fuzz_seconds + 120)) "$target" -max_total_time="$fuzz_seconds" \
      -max_len=$max_len -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -seed="$fuzz_seed" \
      -artifact_prefix="$fuzz_build/artifacts/$name-" "$scratch" "${seeds[@]}" \
      > "$fuzz_logs/$name.log" 2>&1 || rc=$?
    rm -rf "$scratch"
    return $rc
  }
  # Two targets at a time (libFuzzer runs one thread); each log is printed whole when it ends.
  declare -A fuzz_pid=()
  fuzz_failed=()
  fuzz_wait_one() {  # waits for one target to end (wait -n gives its status)
    local pid name rc=0
    wait -n -p pid || rc=$?
    for name in "${!fuzz_pid[@]}"; do
      [[ ${fuzz_pid[$name]} == "$pid" ]] || continue
      (( rc == 0 )) || fuzz_failed+=("$name")
      echo "-- fuzz_$name"; cat "$fuzz_logs/$name.log"
      unset "fuzz_pid[$name]"
    done
  }
  for name in "${fuzz_names[@]}"; do
    (( ${#fuzz_pid[@]} < $(nproc) )) || fuzz_wait_one
    fuzz_one "$name" & fuzz_pid[$name]=$!
  done
  while (( ${#fuzz_pid[@]} )); do fuzz_wait_one; done
  rm -rf "$fuzz_logs"
  if (( ${#fuzz_failed[@]} )); then
    echo "fuzzing found something in: ${fuzz_failed[*]} (inputs in $fuzz_build/artifacts)" >&2
    exit 1
  fi
else
  echo "== fuzzing: skipped (STT_CI_FUZZ=$STT_CI_FUZZ)"
fi

if [[ ${STT_CI_SANITIZE:-1} == 1 ]]; then
  step "GoogleTests and fuzz replays under ASan + UBSan (without the label long)"
  (cd "$fuzz_build" &&
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "${guard[@]}" ctest --output-on-failure -j"$(nproc)" --timeout 1800 -L 'gtest|fuzz_replay' \
      -LE long)
else
  echo "== sanitized GoogleTests: skipped (STT_CI_SANITIZE=$STT_CI_SANITIZE)"
fi
