#!/usr/bin/env bash
# Service robustness against a real `heave serve` on 127.0.0.1 (run by scripts/test.sh): hostile
# clients (tools/hostile), the catalogue
# of bad requests (tools/robustness/catalogue.json) with the status each must get, then a bounded soak
# of mixed valid and invalid requests at concurrency with resident memory watched.
#   HEAVE_SOAK_SECONDS (default 60), HEAVE_SOAK_CONCURRENCY (default 32)
source "$(dirname "$0")/lib.sh"
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build
heave_ensure_node
apt_ensure "${HEAVE_SERVICE_TEST_PACKAGES[@]}"

# Hostile and careless clients (slow heads, header floods, smuggling framing, pipelining, 1024
# connections, SIGTERM under load): tools/hostile/hostile.py starts its own servers; about 20 s.
echo "heave: hostile clients against heave serve" >&2
python3 "$HEAVE_ROOT/tools/hostile/hostile.py" --heave "$HEAVE_BUILD/server/heave"

log="$(mktemp)"
trap 'heave_serve_stop "${HEAVE_SERVE_PID:-}"; rm -f "$log"' EXIT
heave_serve "$log"
url="$HEAVE_SERVE_URL" server="$HEAVE_SERVE_PID"

echo "heave: bad-request catalogue against $url" >&2
node "$HEAVE_ROOT/tools/robustness/catalogue.mjs" "$url"
echo "heave: soak against $url for ${HEAVE_SOAK_SECONDS:-60} s" >&2
HEAVE_ARTIFACTS="$HEAVE_ROOT/artifacts" node "$HEAVE_ROOT/tools/robustness/soak.mjs" "$url" "$server" \
  "${HEAVE_SOAK_SECONDS:-60}" "${HEAVE_SOAK_CONCURRENCY:-32}"
kill -TERM "$server"
wait "$server"
echo "heave: the server exited cleanly after the soak" >&2
