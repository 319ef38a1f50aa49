#!/usr/bin/env bash
# The online planner's update() before and after issue 17, side by side on one machine:
#   bench/online_before_after.sh [BASE]        (BASE: the commit before issue 17, 22a8129 by default)
# builds heave_bench_online_planner of BASE (core only, from `git archive`, in $HEAVE_BUILD/before-BASE)
# and of this checkout ($HEAVE_BUILD, default build/), then runs the two alternately ROUNDS times (3)
# and prints every run's medians, so that a change of load shows in both columns alike.
# (The planner's own benchmarks need none of this: bench/bench_planner.cpp times the planner of BASE,
# frozen in bench/reference/v1, in the same process.)
set -euo pipefail
base=${1:-22a8129}
rounds=${ROUNDS:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${HEAVE_BUILD:-$root/build}
work=$build/before-$base
if [[ ! -x $work/build/bench/heave_bench_online_planner ]]; then
  rm -rf "$work/src" && mkdir -p "$work/src"
  git -C "$root" archive "$base" | tar -x -C "$work/src"
  cmake -S "$work/src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEAVE_BUILD_SERVICE=OFF \
    -DHEAVE_BUILD_TESTS=OFF -DHEAVE_BUILD_EXAMPLES=OFF -DHEAVE_INSTALL=OFF >/dev/null
  cmake --build "$work/build" --target heave_bench_online_planner -j2
fi
cmake --build "$build" --target heave_bench_online_planner -j2 >/dev/null
args=(--benchmark_min_time=0.2 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true)
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((i = 1; i <= rounds; i++)); do
  for side in before after; do
    bin=$build/bench/heave_bench_online_planner
    [[ $side == before ]] && bin=$work/build/bench/heave_bench_online_planner
    "$bin" "${args[@]}" --benchmark_filter='Follow|Replan' 2>/dev/null | awk -v s="$side" '/_median/ {print s, $1, $4, $5}'
    "$bin" --benchmark_filter=Million 2>/dev/null | awk -v s="$side" '/Million/ {print s, $0}'
  done
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
