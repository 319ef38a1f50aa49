#!/usr/bin/env bash
# Browser tests of the web page: installs Chromium and Node.js if missing, builds web/dist, starts
# `heave serve` on a free 127.0.0.1 port, runs web/test/*.test.mjs (the request-field table against
# index.html and the OpenAPI document without a browser; the planner's, the simulation panels' and
# the page-truth tests in headless Chromium), one file after the other, and stops
# the server, also when a test fails. Screenshots and the load timing go to artifacts/.
#   scripts/test_web.sh            (scripts/test.sh runs it after the C++ suites)
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_BROWSER_PACKAGES[@]}"
heave_web_build
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build

log="$(mktemp)"
trap 'heave_serve_stop "${HEAVE_SERVE_PID:-}"; rm -f "$log"' EXIT
heave_serve "$log" --web-root "$HEAVE_ROOT/web/dist"
url="$HEAVE_SERVE_URL"

echo "heave: browser tests against $url/" >&2
cd "$HEAVE_ROOT/web"
HEAVE_URL="$url/" HEAVE_ARTIFACTS="$HEAVE_ROOT/artifacts" node --test --test-concurrency=1 test/fields.test.mjs test/page.test.mjs test/simulation.test.mjs test/truth.test.mjs test/editor.test.mjs test/missions.test.mjs test/a11y.test.mjs test/energy.test.mjs
