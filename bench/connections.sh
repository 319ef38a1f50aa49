#!/usr/bin/env bash
# GET /healthz at several connection counts, for one or more heave binaries side by side (each run
# interleaved with the others), on 127.0.0.1 free ports, each bounded in time. A markdown table.
#   bench/connections.sh [BINARY...]          default: $HEAVE_BUILD/server/heave
#   HEAVE_BENCH_CONNECTIONS="64 256 1024" HEAVE_BENCH_THREADS=64 HEAVE_BENCH_DURATION=5 bench/connections.sh OLD NEW
# HEAVE_BENCH_NICE=-15 runs the servers and wrk at that niceness (root), so that other work on a
# shared machine decides less. With perf on PATH, a column gives the server's CPU time per request
# (perf stat task-clock over the wrk run divided by its requests).
source "$(dirname "$0")/../scripts/lib.sh"
apt_ensure wrk "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
[ $# -gt 0 ] || { [ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build; set -- "$HEAVE_BUILD/server/heave"; }
ulimit -n "$(ulimit -Hn)"  # 1024 connections need more descriptors than the usual soft limit
DURATION="${HEAVE_BENCH_DURATION:-5}"
WORK="$(mktemp -d)"
trap 'heave_serve_stop "${pid:-}"; rm -rf "$WORK"' EXIT

echo "wrk -t 2 -d ${DURATION}s --latency GET /healthz, heave --threads ${HEAVE_BENCH_THREADS:-64} --log-level warn, $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg), $(date -u +%Y-%m-%d)"
echo
NICE=(); [ -z "${HEAVE_BENCH_NICE:-}" ] || NICE=(nice -n "$HEAVE_BENCH_NICE")
echo "| binary | connections | requests/s | p50 | p99 | errors | CPU us/request |"
echo "|---|---|---|---|---|---|---|"
for c in ${HEAVE_BENCH_CONNECTIONS:-64 256 1024}; do
  for bin in "$@"; do
    port=$(heave_free_port)
    "${NICE[@]}" "$bin" serve --host 127.0.0.1 --port "$port" --threads "${HEAVE_BENCH_THREADS:-64}" --log-level warn 2>"$WORK/log" &
    pid=$!
    for _ in $(seq 100); do curl -fs -o /dev/null "http://127.0.0.1:$port/healthz" && break; sleep 0.05; done
    perf_pid=
    if command -v perf >/dev/null; then
      perf stat -x, -e task-clock -p "$pid" -o "$WORK/perf" -- sleep $((DURATION + 1)) 2>/dev/null & perf_pid=$!
      sleep 0.2
    fi
    out=$("${NICE[@]}" wrk -t 2 -c "$c" -d "${DURATION}s" --timeout 10s --latency "http://127.0.0.1:$port/healthz")
    cpu=-
    if [ -n "$perf_pid" ]; then
      wait "$perf_pid" || true
      cpu=$(awk -F, -v r="$(awk '/requests in/ {print $1}' <<<"$out")" '$3 == "task-clock" && r > 0 { printf "%.1f", $1 * 1000 / r }' "$WORK/perf")
    fi
    printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$bin" "$c" "$(awk '/^Requests\/sec:/ {printf "%.0f", $2}' <<<"$out")" \
      "$(awk '$1 == "50%" {print $2}' <<<"$out")" "$(awk '$1 == "99%" {print $2}' <<<"$out")" \
      "$(grep -E 'Socket errors|Non-2xx' <<<"$out" | tr -s ' ' | tr '\n' ';' || true)" "${cpu:--}"
    heave_serve_stop "$pid"
    pid=
  done
done
