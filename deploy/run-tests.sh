#!/usr/bin/env bash
# The test job on a fresh Debian machine: install the Debian packages, build with warnings as
# errors, check the one clang-format style, run the whole ctest suite, then every fuzz target for
# a bounded time and the unit suite under ASan + UBSan (docs/FUZZING.md, "CI"; STT_CI_FUZZ=0 and
# STT_CI_SANITIZE=0 skip them on a developer's machine). Where the loopback
# guard ../shared/tools/no-offhost-traffic exists (developer machines, CI) the suite runs inside
# it, after the apt-get set-up (which needs the network): it fails if any packet leaves loopback.
#
#   deploy/run-tests.sh [extra ctest arguments, e.g. -L long or -LE long]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${STT_BUILD_DIR:-$root/build-tests}

"$root/deploy/install-deps.sh"

# Test-only npm packages (Foxglove's bag reader, pinned by package-lock.json), installed here
# because the suite runs without network inside the guard; without node the test skips.
if command -v npm > /dev/null; then
  echo "== npm ci (tests/services/bag_reader)"
  (cd "$root/tests/services/bag_reader" && npm ci --no-audit --no-fund --loglevel=error)
fi

echo "== clang-format check"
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

echo "== build (warnings are errors)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSTT_WERROR=ON \
  -DSTT_NO_OFFHOST="${guard[0]:-}"
cmake --build "$build" -j"$(nproc)"

echo "== ctest ${guard:+inside ${guard[0]}}"
cd "$build"
"${guard[@]}" ctest --output-on-failure -j2 --timeout 1800 "$@"

# The two sanitized steps (docs/FUZZING.md, "CI"), on by default:
#   STT_CI_FUZZ        the clang build (ASan + UBSan + libFuzzer) of the fuzz targets only (and
#                      what they link), then every target for STT_FUZZ_SECONDS (default 20) from
#                      its committed seeds and regressions (libFuzzer seed STT_FUZZ_SEED, default
#                      1); new inputs go to a scratch corpus, a
#                      crash leaves its input in $fuzz_build/artifacts (commit it under
#                      tests/fuzz/regressions/<target>/ with the fix).
#   STT_CI_SANITIZE    the non-DDS suite once more under ASan + UBSan (gcc, a second build), all
#                      but the label `long` (the 300-run campaigns, minutes each under ASan; the
#                      main suite runs them).
if [[ ${STT_CI_FUZZ:-1} == 1 ]]; then
  fuzz_seconds=${STT_FUZZ_SECONDS:-20}
  # A fixed seed: CI explores the same inputs each run (a faster machine: more of them), so a
  # finding there is reproducible here; STT_FUZZ_SEED=0 lets libFuzzer pick one (deeper runs).
  fuzz_seed=${STT_FUZZ_SEED:-1}
  fuzz_names=(scenario plant_state tube command obstacle_measurements obstacle_estimates sim_events
    health run_control odometry bag)
  fuzz_build=${STT_FUZZ_BUILD_DIR:-$root/build-fuzz}
  echo "== fuzz targets (clang, ASan + UBSan + libFuzzer), ${fuzz_seconds} s each"
  cmake -S "$root" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DSTT_FUZZ=ON -DSTT_BUILD_BENCHMARKS=OFF
  cmake --build "$fuzz_build" -j"$(nproc)" --target "${fuzz_names[@]/#/fuzz_}"
  mkdir -p "$fuzz_build/artifacts"
  for name in "${fuzz_names[@]}"; do
    target=$fuzz_build/tests/fuzz/fuzz_$name
    seeds=("$root/tests/fuzz/corpus/$name")
    [[ -d $root/tests/fuzz/regressions/$name ]] && seeds+=("$root/tests/fuzz/regressions/$name")
    [[ $name == scenario ]] && seeds+=("$root/deploy/scenarios" "$root/tests/data/scenarios")
    max_len=4096  # the stack's samples and scenarios are smaller; the bag seed is 5.5 KB
    [[ $name == bag ]] && max_len=16384
    scratch=$(mktemp -d)
    echo "-- fuzz_$name"
    # -max_total_time bounds the run; -timeout (s per input) and -rss_limit_mb bound one input.
    ASAN_OPTIONS=halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      timeout $((fuzz_seconds + 120)) "$target" -max_total_time="$fuzz_seconds" -max_len=$max_len \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -seed="$fuzz_seed" \
      -artifact_prefix="$fuzz_build/artifacts/$name-" "$scratch" "${seeds[@]}"
    rm -rf "$scratch"
  done
else
  echo "== fuzzing: skipped (STT_CI_FUZZ=$STT_CI_FUZZ)"
fi

if [[ ${STT_CI_SANITIZE:-1} == 1 ]]; then
  # Every test that starts no DDS process, but the long campaigns; a finding aborts the test.
  echo "== the non-DDS suite under ASan + UBSan (without the label long)"
  sanitize_build=${STT_SANITIZE_BUILD_DIR:-$root/build-sanitize}
  cmake -S "$root" -B "$sanitize_build" -DCMAKE_BUILD_TYPE=Release -DSTT_SANITIZE=ON \
    -DSTT_BUILD_DDS=OFF -DSTT_BUILD_BENCHMARKS=OFF
  cmake --build "$sanitize_build" -j"$(nproc)"
  (cd "$sanitize_build" &&
    ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "${guard[@]}" ctest --output-on-failure -j2 --timeout 1800 -LE long -E '^stt_processes_lib$')
else
  echo "== whole non-DDS suite under ASan + UBSan: skipped (STT_CI_SANITIZE=$STT_CI_SANITIZE)"
fi
