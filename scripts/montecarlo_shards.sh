#!/usr/bin/env bash
# A sharded Monte-Carlo campaign on one host: K `heave montecarlo FILE --shard i/K` processes in
# parallel, then `heave montecarlo-merge` of their partials (the single-host version of
# docker/k8s/montecarlo; docs/simulation.md 8.3).
#   scripts/montecarlo_shards.sh CAMPAIGN.json K [DIR]      (DIR keeps part-i.json; default: a temp dir)
# Prints the campaign's answer on standard output, the answer `heave montecarlo CAMPAIGN.json` gives
# except "threads". HEAVE_BIN picks the binary (default: the build's).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
heave="${HEAVE_BIN:-${HEAVE_BUILD:-$root/build}/server/heave}"
[ $# -ge 2 ] || { echo "usage: $0 CAMPAIGN.json K [DIR]" >&2; exit 2; }
campaign="$1" shards="$2" dir="${3:-}"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: K must be a positive integer, not '$shards'" >&2; exit 2; }
if [ -z "$dir" ]; then
  dir="$(mktemp -d)"
  trap 'rm -rf "$dir"' EXIT
fi
mkdir -p "$dir"
pids=()
for ((i = 0; i < shards; i++)); do
  "$heave" montecarlo "$campaign" --shard "$i/$shards" > "$dir/part-$i.json" &
  pids+=($!)
done
failed=0
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || { echo "$0: shard $i/$shards failed (its problem is above)" >&2; failed=1; }
done
[ "$failed" = 0 ] || exit 2
parts=()
for ((i = 0; i < shards; i++)); do parts+=("$dir/part-$i.json"); done
"$heave" montecarlo-merge "${parts[@]}"
