# The set-up every deploy/bench_*.sh shares (sourced): the folders, the Python, the checks of the
# arguments and binaries, the output folder and the truncated copy of the 2-D case study.
#   source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"; bench_init "${1:-}"
# bench_init sets bench (the script's name, for messages), here (deploy/), repo, build (absolute;
# exit 2 when BUILD_DIR is not a folder), py and profile (the loopback profile). Sourcing it sets
# -u and pipefail (bench_rtf.sh adds -e).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
repo="$(cd "${here}/.." && pwd)"
bench="$(basename "$0")"

# bench_init [BUILD_DIR]: BUILD_DIR defaults to <repo>/build.
bench_init() {
  build="$(cd "${1:-${repo}/build}" && pwd)" || { echo "${bench}: no build folder ${1:-${repo}/build}" >&2; exit 2; }
  py=/usr/bin/python3
  [[ -x "${py}" ]] || py=python3
  profile="${repo}/deploy/profiles/loopback.xml"
}

# bench_require BIN...: exits 2 naming the first of build/bin/BIN that is missing.
bench_require() {
  local b
  for b in "$@"; do
    [[ -x "${build}/bin/${b}" ]] || { echo "${bench}: ${build}/bin/${b} missing (build it)" >&2; exit 2; }
  done
}

# bench_number NAME VALUE: exits 2 unless VALUE is a non-negative decimal number.
bench_number() {
  [[ "$2" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "${bench}: $1 must be a number, not '$2'" >&2; exit 2; }
}

# bench_out_root PREFIX: sets out_root to STT_BENCH_KEEP (created) or to a temporary folder
# stt-bench-PREFIX.XXXXXX removed when the script exits.
bench_out_root() {
  if [[ -n "${STT_BENCH_KEEP:-}" ]]; then
    out_root="${STT_BENCH_KEEP}"
    mkdir -p "${out_root}"
  else
    out_root="$(mktemp -d -t "stt-bench-$1.XXXXXX")"
    trap 'rm -rf "${out_root}"' EXIT
  fi
}

# bench_scenario OUT DURATION_S [SETTLE_S]: deploy/scenarios/mobile_robot_2d.yaml copied to OUT
# with sim.duration = DURATION_S (and sim.settle_time = SETTLE_S); exits 2 when it cannot.
bench_scenario() {
  local out=$1 duration=$2 line="  duration: $2"
  [[ -n ${3:-} ]] && line+="\n  settle_time: $3"
  sed -e "s/^  duration: .*/${line}/" "${repo}/deploy/scenarios/mobile_robot_2d.yaml" >"${out}"
  grep -q "^  duration: ${duration}$" "${out}" || { echo "${bench}: could not set the duration" >&2; exit 2; }
}
