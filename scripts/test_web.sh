#!/usr/bin/env bash
# Browser tests of the web page: installs Chromium and Node.js if missing, builds web/dist, starts
# `heave serve` on a free 127.0.0.1 port, runs web/test/*.test.mjs (the planner's, the simulation
# panels') in headless Chromium, one file after the other, and stops
# the server, also when a test fails. Screenshots and the load timing go to artifacts/.
#   scripts/test_web.sh            (scripts/test.sh runs it after the C++ suites)
#   HEAVE_WEB_TEST_PORT=18210 scripts/test_web.sh    a fixed port instead of any free one
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_BROWSER_PACKAGES[@]}"
heave_web_build
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build

log="$(mktemp)"
"$HEAVE_BUILD/server/heave" serve --host 127.0.0.1 --port "${HEAVE_WEB_TEST_PORT:-0}" \
  --web-root "$HEAVE_ROOT/web/dist" 2>"$log" &
server=$!
stop_server() {
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
  rm -f "$log"
}
trap stop_server EXIT

# heave logs "listening ... address=http://127.0.0.1:PORT" once bound; then /healthz must answer.
url=""
for _ in $(seq 100); do
  url="$(grep -o 'http://127\.0\.0\.1:[0-9]*' "$log" | head -n 1 || true)"
  [ -n "$url" ] && break
  kill -0 "$server" 2>/dev/null || { cat "$log" >&2; echo "heave: the server did not start" >&2; exit 1; }
  sleep 0.1
done
[ -n "$url" ] || { cat "$log" >&2; echo "heave: the server did not report its port" >&2; exit 1; }
node -e '
  const url = process.argv[1] + "/healthz";
  const until = Date.now() + 10000;
  (async function poll() {
    try { if ((await fetch(url)).ok) return; } catch {}
    if (Date.now() > until) { console.error("heave: no answer from " + url); process.exit(1); }
    setTimeout(poll, 100);
  })();' "$url"

echo "heave: browser tests against $url/" >&2
cd "$HEAVE_ROOT/web"
HEAVE_URL="$url/" HEAVE_ARTIFACTS="$HEAVE_ROOT/artifacts" node --test --test-concurrency=1 test/page.test.mjs test/simulation.test.mjs
