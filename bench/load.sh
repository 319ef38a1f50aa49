#!/usr/bin/env bash
# HTTP load figures of heave serve, side by side with nginx serving a static file, on this machine
# and on 127.0.0.1 only. Each target gets a short warm-up and then a run bounded in time.
#   bench/load.sh                      defaults: 64 connections, 2 wrk threads, 10 s per target
#   HEAVE_BENCH_DURATION=20 HEAVE_BENCH_CONNECTIONS=128 bench/load.sh
#   HEAVE_BENCH_LOG_LEVEL=warn bench/load.sh     without the access log
# Prints a markdown table (requests/s, p50, p99) for docs/performance.md.
source "$(dirname "$0")/../scripts/lib.sh"
apt_ensure wrk nginx "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build

DURATION="${HEAVE_BENCH_DURATION:-10}"
CONNECTIONS="${HEAVE_BENCH_CONNECTIONS:-64}"
THREADS="${HEAVE_BENCH_WRK_THREADS:-2}"
LOAD="$HEAVE_ROOT/bench/load"
WORK="$(mktemp -d)"
NGINX="$(command -v nginx || echo /usr/sbin/nginx)"

cleanup() {
  heave_serve_stop "${HEAVE_SERVE_PID:-}"
  [ -n "${NGINX_PID:-}" ] && kill -QUIT "$NGINX_PID" 2>/dev/null && wait "$NGINX_PID" 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT

# heave: one worker per connection (httplib holds a thread per keep-alive connection); the access
# log on, to a file, as in production.
# (the startup line that reports port 0's choice is an info line: at warn, a free port is picked here)
[ "${HEAVE_BENCH_LOG_LEVEL:-info}" = info ] || HEAVE_SERVE_FIXED_PORT=$(heave_free_port)
heave_serve "$WORK/heave.log" --threads "$((CONNECTIONS + 8))" \
  --log-format json --log-level "${HEAVE_BENCH_LOG_LEVEL:-info}"
HEAVE_PORT=$HEAVE_SERVE_PORT
NGINX_PORT=$(heave_free_port)

mkdir -p "$WORK/nginx/www" "$WORK/nginx/logs" "$WORK/nginx/tmp"
printf '{"status":"ok"}' > "$WORK/nginx/www/healthz.json"  # the same 15 bytes as /healthz
sed "s/NGINX_PORT/$NGINX_PORT/" "$LOAD/nginx.conf" > "$WORK/nginx/nginx.conf"
chmod -R a+rX "$WORK"  # nginx workers started as root run as nobody
"$NGINX" -p "$WORK/nginx" -c "$WORK/nginx/nginx.conf" &
NGINX_PID=$!

for url in "http://127.0.0.1:$HEAVE_PORT/healthz" "http://127.0.0.1:$NGINX_PORT/healthz.json"; do
  for _ in $(seq 100); do curl -fs -o /dev/null "$url" && break; sleep 0.05; done
  curl -fs -o /dev/null "$url" || { echo "bench: $url does not answer" >&2; exit 1; }
done

# run NAME URL [BODY]: one wrk run, its figures as a table row.
run() {
  local name=$1 url=$2 body=${3:-} out
  local script=()
  [ -n "$body" ] && script=(-s "$LOAD/post_json.lua")
  HEAVE_BENCH_BODY="$body" wrk -t "$THREADS" -c "$CONNECTIONS" -d 2s "${script[@]}" "$url" >/dev/null  # warm-up
  out=$(HEAVE_BENCH_BODY="$body" wrk -t "$THREADS" -c "$CONNECTIONS" -d "${DURATION}s" --latency "${script[@]}" "$url")
  local rps p50 p99 errors bytes
  rps=$(awk '/^Requests\/sec:/ {printf "%.0f", $2}' <<<"$out")
  p50=$(awk '$1 == "50%" {print $2}' <<<"$out")
  p99=$(awk '$1 == "99%" {print $2}' <<<"$out")
  errors=$(awk '/Non-2xx|Socket errors/ {sub(/^ +/, ""); printf "%s; ", $0}' <<<"$out")
  bytes=$(curl -s -o /dev/null -w '%{size_download}' ${body:+-H 'Content-Type: application/json' --data-binary @"$body"} "$url")
  printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$bytes" "$rps" "$p50" "$p99" "${errors:-none}"
}

echo "wrk -t $THREADS -c $CONNECTIONS -d ${DURATION}s --latency, heave --log-level ${HEAVE_BENCH_LOG_LEVEL:-info}, $(nproc) cores, $(date -u +%Y-%m-%d)"
echo
echo "| target | response bytes | requests/s | p50 | p99 | errors |"
echo "|---|---|---|---|---|---|"
run "heave GET /healthz" "http://127.0.0.1:$HEAVE_PORT/healthz"
run "heave POST /api/v1/plan (200 samples)" "http://127.0.0.1:$HEAVE_PORT/api/v1/plan" "$LOAD/plan_200.json"
run "heave POST /api/v1/schedule (10 legs, 200 samples)" "http://127.0.0.1:$HEAVE_PORT/api/v1/schedule" "$LOAD/schedule_10.json"
run "heave POST /api/v1/simulate (10 m dive, 38.2 s simulated, 200 points)" "http://127.0.0.1:$HEAVE_PORT/api/v1/simulate" "$LOAD/simulate.json"
run "nginx GET /healthz.json (static, same 15 bytes)" "http://127.0.0.1:$NGINX_PORT/healthz.json"
echo
echo "heave access log lines written: $(grep -c '"event":"access"' "$WORK/heave.log")"
