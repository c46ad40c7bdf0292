# Set-up shared by the CLI shell tests (tests/bridge, tests/cheader), sourced right after their
# `set -euo pipefail`: the first three arguments as moto (the executable), src (the script's second argument: the source root, or the
# input file it names) and work (a scratch directory, emptied here); fail MESSAGE ends the test.
moto=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
