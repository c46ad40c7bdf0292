#!/usr/bin/env bash
# ctest: `moto campaign run` as separate processes (docs/campaigns.md, "Cluster and one machine").
#  1. three concurrent shard processes writing into one directory give draw files and a merged
#     report.md byte-identical to an unsharded single-process run;
#  2. a run killed (SIGKILL) after a few draws and restarted completes the campaign with the same
#     draw files and report.
# Usage: campaign_cli_test.sh <moto> <campaign file> <work dir>
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/../support/cli_test_setup.sh"
# 24 draws of the tiny campaign: enough that the kill below lands before the end.
sed 's/^draws = 6$/draws = 24/' "$src" > "$work/c.toml"
c="$work/c.toml"
cd "$(dirname "$src")/../../.."  # the source root: inputs (scenarios/, data/) are found from here

"$moto" campaign run "$c" --out "$work/ref" --quiet > /dev/null
"$moto" campaign report "$work/ref" --no-figures > /dev/null

# 1. concurrent shards into one directory
pids=()
for i in 0 1 2; do
  "$moto" campaign run "$c" --out "$work/sharded" --shard "$i/3" --quiet > /dev/null &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
"$moto" campaign report "$work/sharded" --no-figures > /dev/null
diff -r "$work/ref/draws" "$work/sharded/draws"
cmp "$work/ref/report.md" "$work/sharded/report.md"
echo "concurrent shards: identical draws and report"

# 2. kill -9 after at least 3 draws, restart
"$moto" campaign run "$c" --out "$work/killed" --quiet > /dev/null &
pid=$!
for _ in $(seq 1 600); do
  n=$(ls "$work/killed/draws" 2>/dev/null | grep -c '^draw_.*\.json$' || true)
  [ "$n" -ge 3 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
n=$(ls "$work/killed/draws" | grep -c '^draw_.*\.json$' || true)
echo "killed after $n complete draws"
if [ "$n" -ge 24 ]; then echo "the run finished before the kill: test inconclusive" >&2; exit 1; fi
out=$("$moto" campaign run "$c" --out "$work/killed" --quiet)
echo "$out"
echo "$out" | grep -q "$n already complete"
"$moto" campaign report "$work/killed" --no-figures > /dev/null
diff -r "$work/ref/draws" "$work/killed/draws" -x '*.tmp.*'
cmp "$work/ref/report.md" "$work/killed/report.md"
echo "kill and resume: identical draws and report"
