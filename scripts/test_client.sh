#!/usr/bin/env bash
# The generated-client test (run by scripts/test.sh): generates TypeScript types from api/openapi.json
# with openapi-typescript (pinned in tools/client/package-lock.json, run with --default-non-nullable
# false as README says), checks that no rule of the document became `unknown`, type-checks
# tools/client/client-test.ts with tsc --strict (its `// @ts-expect-error` lines must not compile), and
# runs it through openapi-fetch against `heave serve` on a free port of 127.0.0.1, with CORS enabled for
# one origin.
source "$(dirname "$0")/lib.sh"
heave_ensure_node
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build
cd "$HEAVE_ROOT/tools/client"
npm ci --no-audit --no-fund --loglevel=error
rm -rf generated build
npx --no-install openapi-typescript ../../api/openapi.json --default-non-nullable false -o generated/heave.ts
# A conditional keyword the generator cannot express shows as `unknown &` (or a bare `unknown` type).
if grep -nE 'unknown &|& unknown|^ *[A-Za-z_][A-Za-z0-9_]*\??: unknown;' generated/heave.ts; then
  echo "heave: the generated types lost a rule of api/openapi.json (above)" >&2
  exit 1
fi
npx --no-install tsc -p tsconfig.json

log="$(mktemp)"
trap 'heave_serve_stop "${HEAVE_SERVE_PID:-}"; rm -f "$log"' EXIT
heave_serve "$log" --cors-origins https://planner.example
node build/client-test.js "$HEAVE_SERVE_URL"
