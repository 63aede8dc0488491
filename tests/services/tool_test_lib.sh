# The shared start of the offline tool tests (sourced with the script's arguments STT_CHECK STT_SIM
# SOURCE_DIR): check, sim and src set from them, a scratch folder $work removed on exit, and
# `fail`, which reports and counts ($failures) instead of exiting.
set -uo pipefail
check=$1 sim=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
