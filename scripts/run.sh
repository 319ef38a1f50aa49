#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds heave and runs the service with its web page.
#   scripts/run.sh [heave serve options...]     e.g. scripts/run.sh --port 9000
source "$(dirname "$0")/lib.sh"
apt_ensure "${HEAVE_BUILD_PACKAGES[@]}"
heave_configure_and_build
heave_web_build --omit=dev
echo "heave: starting; open the address it prints below (Ctrl-C stops)" >&2
exec "$HEAVE_BUILD/server/heave" serve --web-root "$HEAVE_ROOT/web/dist" "$@"
