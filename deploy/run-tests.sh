#!/usr/bin/env bash
# The test job on a fresh Debian machine: install the Debian packages, build with warnings as
# errors, check the one clang-format style, and run the whole ctest suite. Where the loopback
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
