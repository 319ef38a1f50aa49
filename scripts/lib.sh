# Shared by the scripts: install what is missing, configure and build. Sourced, not run.
set -euo pipefail
HEAVE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEAVE_BUILD="${HEAVE_BUILD:-$HEAVE_ROOT/build}"

# Debian 12 packages the build needs.
HEAVE_BUILD_PACKAGES=(build-essential cmake ninja-build pkg-config git
  libcpp-httplib-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libeigen3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev coinor-libipopt-dev liblapack-dev libblas-dev)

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
