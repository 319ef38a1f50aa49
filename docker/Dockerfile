# heave: the service in a small image. Build from the repository root:
#   podman build --format docker -f docker/Dockerfile -t heave .     (--format docker keeps HEALTHCHECK)
#   docker build -f docker/Dockerfile -t heave .
# Stages: build (the README's own scripts install, build and run ctest: a failing test fails the
# image), web-none / web-npm (the page; the line "FROM web-... AS web" picks one), runtime (only the
# shared libraries the binary links, the page, a non-root user).

# --- build: same Debian packages, same commands as scripts/test.sh ---------------------------------
FROM debian:bookworm-slim AS build
WORKDIR /src
# lib.sh alone first: the package layer stays cached until the package list changes.
COPY scripts/lib.sh scripts/lib.sh
RUN bash -c 'source scripts/lib.sh && apt_ensure "${HEAVE_BUILD_PACKAGES[@]}"' \
 && rm -rf /var/lib/apt/lists/*
COPY . .
RUN bash -c 'source scripts/lib.sh && heave_configure_and_build -DHEAVE_BUILD_BENCH=OFF' \
 && cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600
# The Debian packages of the shared libraries the binary loads (ldd), for the runtime stage: it
# follows the link line by itself (spdlog, fmt, ... when the server links them).
RUN install -D -m 0755 build/server/heave /out/heave \
 && ldd build/server/heave | awk '$2 == "=>" && $3 ~ /^\// { print $3 }' \
    | while read -r lib; do dpkg -S "$lib" 2>/dev/null || dpkg -S "$(readlink -f "$lib")"; done \
    | cut -d: -f1 | sort -u > /out/runtime-packages \
 && echo "runtime packages: $(tr '\n' ' ' < /out/runtime-packages)"

# --- web page ---------------------------------------------------------------------------------------
# web-none: no page yet, heave serves the API only (GET / is 404). web-npm: web/ built with npm.
# The switch is the line "FROM web-... AS web" below (buildah cannot pick a stage by build-arg);
# scripts/test_deploy.sh fails while web/package.json exists and the switch still says web-none.
FROM debian:bookworm-slim AS web-none
RUN mkdir /web

FROM debian:bookworm-slim AS web-npm
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src/web
COPY web/package.json web/package-lock.json web/.npmrc* ./
# Behind a TLS-intercepting proxy, give npm the proxy's CA as a build secret (it stays out of the
# layers): --secret id=ca-certificates,src=/etc/ssl/certs/ca-certificates.crt
RUN --mount=type=secret,id=ca-certificates \
    if [ -s /run/secrets/ca-certificates ]; then export NPM_CONFIG_CAFILE=/run/secrets/ca-certificates; fi \
 && npm ci --no-audit --no-fund
COPY web/ ./
# HEAVE_WEB_DIST: the directory `npm run build` writes, relative to web/.
ARG HEAVE_WEB_DIST=dist
RUN npm run build \
 && test -f "$HEAVE_WEB_DIST/index.html" \
 && cp -a "$HEAVE_WEB_DIST" /web

FROM web-npm AS web

# --- runtime -----------------------------------------------------------------------------------------
FROM debian:bookworm-slim AS runtime
COPY --from=build /out/runtime-packages /tmp/runtime-packages
RUN apt-get update -qq \
 && xargs -a /tmp/runtime-packages env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y -qq --no-install-recommends >/dev/null \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/log/apt /var/log/dpkg.log /tmp/runtime-packages \
 && groupadd --gid 10001 heave \
 && useradd --uid 10001 --gid heave --no-create-home --home-dir /nonexistent \
      --shell /usr/sbin/nologin heave
COPY --from=build /out/heave /usr/local/bin/heave
COPY --from=web /web /usr/share/heave/web
# Fails the build when a shared library is missing.
RUN ! ldd /usr/local/bin/heave | grep 'not found' && heave version

USER 10001:10001
ENV HEAVE_PORT=8080 \
    HEAVE_WEB_ROOT=/usr/share/heave/web
EXPOSE 8080
# No HTTP client in the image: bash (in every Debian image) speaks enough HTTP over /dev/tcp.
HEALTHCHECK --interval=15s --timeout=3s --start-period=5s --retries=3 \
  CMD ["/bin/bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/${HEAVE_PORT:-8080} && printf 'GET /healthz HTTP/1.1\\r\\nHost: localhost\\r\\nConnection: close\\r\\n\\r\\n' >&3 && read -r status <&3 && [[ $status == 'HTTP/1.1 200 '* ]]"]
# heave stops on SIGTERM by itself (sigwait, in-flight requests finish), also as PID 1.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/heave"]
CMD ["serve", "--host", "0.0.0.0"]
