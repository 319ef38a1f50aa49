#!/usr/bin/env bash
# GET /healthz at several connection counts, for one or more heave binaries side by side (each run
# interleaved with the others), on 127.0.0.1 free ports, each bounded in time. A markdown table.
#   bench/connections.sh [BINARY...]          default: $HEAVE_BUILD/server/heave
#   HEAVE_BENCH_CONNECTIONS="64 256 1024" HEAVE_BENCH_THREADS=64 HEAVE_BENCH_DURATION=5 bench/connections.sh OLD NEW
source "$(dirname "$0")/../scripts/lib.sh"
apt_ensure wrk "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
[ $# -gt 0 ] || { [ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build; set -- "$HEAVE_BUILD/server/heave"; }
ulimit -n "$(ulimit -Hn)"  # 1024 connections need more descriptors than the usual soft limit
DURATION="${HEAVE_BENCH_DURATION:-5}"
WORK="$(mktemp -d)"
trap 'heave_serve_stop "${pid:-}"; rm -rf "$WORK"' EXIT

echo "wrk -t 2 -d ${DURATION}s --latency GET /healthz, heave --threads ${HEAVE_BENCH_THREADS:-64} --log-level warn, $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg), $(date -u +%Y-%m-%d)"
echo
echo "| binary | connections | requests/s | p50 | p99 | errors |"
echo "|---|---|---|---|---|---|"
for c in ${HEAVE_BENCH_CONNECTIONS:-64 256 1024}; do
  for bin in "$@"; do
    port=$(heave_free_port)
    "$bin" serve --host 127.0.0.1 --port "$port" --threads "${HEAVE_BENCH_THREADS:-64}" --log-level warn 2>"$WORK/log" &
    pid=$!
    for _ in $(seq 100); do curl -fs -o /dev/null "http://127.0.0.1:$port/healthz" && break; sleep 0.05; done
    out=$(wrk -t 2 -c "$c" -d "${DURATION}s" --timeout 10s --latency "http://127.0.0.1:$port/healthz")
    printf '| %s | %s | %s | %s | %s | %s |\n' "$bin" "$c" "$(awk '/^Requests\/sec:/ {printf "%.0f", $2}' <<<"$out")" \
      "$(awk '$1 == "50%" {print $2}' <<<"$out")" "$(awk '$1 == "99%" {print $2}' <<<"$out")" \
      "$(grep -E 'Socket errors|Non-2xx' <<<"$out" | tr -s ' ' | tr '\n' ';' || true)"
    heave_serve_stop "$pid"
    pid=
  done
done
