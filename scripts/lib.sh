# Shared by the scripts: install what is missing, configure and build. Sourced, not run.
set -euo pipefail
HEAVE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEAVE_BUILD="${HEAVE_BUILD:-$HEAVE_ROOT/build}"

# Debian 12 packages the build needs.
HEAVE_BUILD_PACKAGES=(build-essential cmake ninja-build pkg-config git
  libcpp-httplib-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libeigen3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev coinor-libipopt-dev liblapack-dev libblas-dev)

# The Python module and its tests (scripts/test_python.sh): pybind11, numpy and pytest from Debian.
HEAVE_PYTHON_PACKAGES=(python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest)

# The style checks (scripts/test_style.sh).
HEAVE_STYLE_PACKAGES=(clang-format clang-tidy)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# apt_ensure PKG...: installs the packages that are not installed yet.
apt_ensure() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "heave: installing ${missing[*]}" >&2
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

# Node.js and npm (web page, tools/openapi, tools/robustness): any node >= 18.17 (Debian 12 ships
# 18.19); installed from Debian only when missing, so a node already installed otherwise is kept.
HEAVE_WEB_PACKAGES=(nodejs npm)
heave_ensure_node() {
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then apt_ensure "${HEAVE_WEB_PACKAGES[@]}"; fi
}

# Chromium runs the browser tests (scripts/test_web.sh).
HEAVE_BROWSER_PACKAGES=(chromium fonts-dejavu-core)

# heave_web_build [npm ci options...]: installs web/'s locked npm packages and builds web/dist,
# which `heave serve --web-root "$HEAVE_ROOT/web/dist"` serves.
heave_web_build() {
  heave_ensure_node
  (cd "$HEAVE_ROOT/web" && npm ci --no-audit --no-fund --loglevel=error "$@" && npm run --silent build)
}

heave_configure_and_build() {
  cmake -S "$HEAVE_ROOT" -B "$HEAVE_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEAVE_WERROR=ON \
    -DHEAVE_WITH_IPOPT=ON "$@" >/dev/null
  cmake --build "$HEAVE_BUILD" -j "$(nproc)"
}

# Test tools the service scripts use: python3 picks free ports and runs the hostile-client suite
# (tools/hostile), curl talks HTTP in the deploy and load scripts.
HEAVE_SERVICE_TEST_PACKAGES=(python3 curl)

# heave_free_port: prints a TCP port of 127.0.0.1 that nothing listens on now (the kernel's choice
# for port 0). For programs that cannot listen on port 0 and report it (nginx, a published container
# port); `heave serve --port 0` needs none (see heave_serve).
heave_free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# heave_serve LOG [heave serve options...]: starts `heave serve --host 127.0.0.1 --port 0` (the
# port: HEAVE_SERVE_FIXED_PORT when set) in the background, its log to LOG, and waits (at most 20 s) until
# it reports its address and answers /healthz. Sets HEAVE_SERVE_PID, HEAVE_SERVE_PORT and
# HEAVE_SERVE_URL (http://127.0.0.1:PORT). On failure prints the log and returns 1, the server
# stopped. Stop it with heave_serve_stop.
heave_serve() {
  local log=$1; shift
  "$HEAVE_BUILD/server/heave" serve --host 127.0.0.1 --port "${HEAVE_SERVE_FIXED_PORT:-0}" "$@" 2>"$log" &
  HEAVE_SERVE_PID=$!
  HEAVE_SERVE_URL=""
  # (port 0: the port is the one the startup line reports, an info line; a fixed port is known)
  [ "${HEAVE_SERVE_FIXED_PORT:-0}" = 0 ] || HEAVE_SERVE_URL="http://127.0.0.1:$HEAVE_SERVE_FIXED_PORT"
  local i
  for i in $(seq 200); do
    [ -n "$HEAVE_SERVE_URL" ] && break
    HEAVE_SERVE_URL="$(grep -o 'http://127\.0\.0\.1:[0-9]*' "$log" | head -n 1 || true)"
    [ -n "$HEAVE_SERVE_URL" ] && break
    kill -0 "$HEAVE_SERVE_PID" 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "$HEAVE_SERVE_URL" ]; then
    cat "$log" >&2
    echo "heave: the server did not start" >&2
    heave_serve_stop "$HEAVE_SERVE_PID"
    return 1
  fi
  HEAVE_SERVE_PORT="${HEAVE_SERVE_URL##*:}"
  local line=""
  for i in $(seq 200); do
    # (bash's /dev/tcp: no client program needed)
    line="$( (exec 3<>"/dev/tcp/127.0.0.1/$HEAVE_SERVE_PORT" &&
      printf 'GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n' >&3 &&
      read -r -t 2 l <&3 && echo "$l") 2>/dev/null || true)"
    [[ $line == 'HTTP/1.1 200 '* ]] && return 0
    sleep 0.1
  done
  cat "$log" >&2
  echo "heave: $HEAVE_SERVE_URL/healthz did not answer 200" >&2
  heave_serve_stop "$HEAVE_SERVE_PID"
  return 1
}

# heave_serve_stop PID: SIGTERM, then waits for it to exit (ignores a process already gone).
heave_serve_stop() {
  kill -TERM "$1" 2>/dev/null || true
  wait "$1" 2>/dev/null || true
}
