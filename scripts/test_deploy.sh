#!/usr/bin/env bash
# Deployment tests, run by scripts/test.sh after the C++ suites; each part can also run alone:
#   scripts/test_deploy.sh [nginx] [image] [shards] [compose] [manifests]     (no argument: all of them)
# nginx  Debian's nginx with docker/nginx.conf in front of two `heave serve` built from the tree, on
#        127.0.0.1: requests are spread over both, gzip, the page cache, and no client request fails
#        while one replica is stopped with SIGTERM in the middle of a client loop.
# image  docker/Dockerfile built with buildah (base image by debootstrap, cached in podman's storage),
#        run with podman: /healthz, POST /api/v1/plan through the published port, the health check,
#        a non-root user, and a clean (status 0) and prompt exit on SIGTERM.
# compose  docker/compose.yaml brought up with its one command (Debian's docker-compose against
#        `podman system service`): three replicas behind nginx, requests spread over all three,
#        the hostile-client suite (tools/hostile) through it, every replica exits with status 0 on `stop`.
# shards The sharded Monte-Carlo as containers of the image: the shell commands of
#        docker/k8s/montecarlo/job.yaml (one container per JOB_COMPLETION_INDEX, in parallel, a shared
#        results directory) and merge-job.yaml, on its campaign cut to 400 runs; the merge must be the
#        single container's answer, identical except "threads".
# manifests  docker/k8s/*.yaml against the Kubernetes API schemas and the deployment's own rules
#        (scripts/deploy/validate_k8s.mjs), docker/compose.yaml against the compose schema; offline.
# Everything listens on free ports of 127.0.0.1 (scripts/lib.sh); every loop is bounded in count and time.
source "$(dirname "$0")/lib.sh"
source "$HEAVE_ROOT/scripts/lib_containers.sh"

PARTS=("$@")
[ ${#PARTS[@]} -gt 0 ] || PARTS=(nginx image shards compose manifests)

CONTAINER_PORT=
IMAGE=localhost/heave:test
BUILD_CACHE_IMAGE=localhost/heave:build-cache
CONTAINER="heave-deploy-test-$$"
COMPOSE=(docker-compose -p "heave-deploy-test-$$" -f "$HEAVE_ROOT/docker/compose.yaml")
COMPOSE_UP=
PLAN_BODY='{"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -30, "max_n": 30}, "target_depth_m": 2, "samples": 50}'
PLAN_DURATION='"duration_s":5.948291187992135'

WORK=$(mktemp -d /tmp/heave-deploy.XXXXXX)
chmod 0755 "$WORK"  # nginx's workers (nobody) read and write under it
PIDS=()
passed=0 skipped=0

cleanup() {
  local pid
  if [ -n "$COMPOSE_UP" ]; then "${COMPOSE[@]}" down -t 5 >/dev/null 2>&1; fi
  for pid in "${PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null && wait "$pid" 2>/dev/null; done
  if command -v podman >/dev/null && podman container exists "$CONTAINER" 2>/dev/null; then
    podman rm -f -t 0 "$CONTAINER" >/dev/null 2>&1
  fi
  if [ -n "${HEAVE_DEPLOY_KEEP:-}" ]; then echo "deploy: kept $WORK" >&2; else rm -rf "$WORK"; fi
  return 0
}
trap cleanup EXIT

fail() { echo "deploy: FAIL: $*" >&2; echo "deploy: $passed passed, 1 failed, $skipped skipped"; exit 1; }
pass() { echo "deploy: ok (at ${SECONDS} s): $*"; }
skip() {
  echo "deploy: ******************************************************************" >&2
  echo "deploy: SKIPPED: $*" >&2
  echo "deploy: ******************************************************************" >&2
  skipped=$((skipped + 1))
}

# wait_http URL SECONDS: until URL answers 2xx.
wait_http() {
  local deadline=$((SECONDS + $2))
  until curl -fsS -o /dev/null --max-time 2 "$1" 2>/dev/null; do
    [ $SECONDS -lt $deadline ] || fail "$1 did not answer within $2 s"
    sleep 0.2
  done
}

# wait_exit PID SECONDS: waits for a child to end, its status in EXIT_STATUS; fails when it outlives
# SECONDS.
wait_exit() {
  local deadline=$((SECONDS + $2))
  while kill -0 "$1" 2>/dev/null; do
    [ $SECONDS -lt $deadline ] || fail "process $1 still runs $2 s after the signal"
    sleep 0.05
  done
  EXIT_STATUS=0
  wait "$1" || EXIT_STATUS=$?
}

# post_plan URL [curl options...]: POST the plan request.
post_plan() {
  local url=$1; shift
  curl -sS --max-time 10 -H 'Content-Type: application/json' --data "$PLAN_BODY" "$@" "$url"
}

# served_by LOG FROM_LINE PATH: the replica that answered each request for PATH logged after line
# FROM_LINE (the last address of $upstream_addr: the one that answered after any retries).
served_by() {
  tail -n "+$(($2 + 1))" "$1" | { grep -F "\"POST $3 " || :; } \
    | sed -E 's/.* upstream="([^"]*)".*/\1/; s/.*, //'
}

# ------------------------------------------------------------------------------------------------
test_nginx() {
  apt_ensure nginx "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
  heave_configure_and_build >/dev/null
  local d="$WORK/nginx"
  mkdir -p "$d/conf" "$d/prefix/tmp" "$d/prefix/cache" "$d/www"
  chmod -R a+rX "$d"
  # The repository's configuration, with this test's two deployment includes beside it.
  cp "$HEAVE_ROOT/docker/nginx.conf" "$d/conf/nginx.conf"
  # A static page of the test's own, to check gzip and the cache (the real page is web/'s).
  { echo '<!doctype html><html><head><title>heave deploy test</title></head><body>'
    for i in $(seq 1 40); do echo "<p>static line $i of the nginx cache test page</p>"; done
    echo '</body></html>'; } >"$d/www/index.html"

  # The replicas on free ports, then nginx on one, pointed at them.
  heave_serve "$d/a.log" --threads 32 --web-root "$d/www" || fail "replica A did not start"
  local replica_a=$HEAVE_SERVE_PID REPLICA_A_PORT=$HEAVE_SERVE_PORT; PIDS+=("$replica_a")
  heave_serve "$d/b.log" --threads 32 --web-root "$d/www" || fail "replica B did not start"
  local replica_b=$HEAVE_SERVE_PID REPLICA_B_PORT=$HEAVE_SERVE_PORT; PIDS+=("$replica_b")
  local NGINX_PORT; NGINX_PORT=$(heave_free_port)
  echo "listen 127.0.0.1:$NGINX_PORT;" >"$d/conf/heave-listen.conf"
  printf 'server 127.0.0.1:%s max_fails=1 fail_timeout=5s;\n' "$REPLICA_A_PORT" "$REPLICA_B_PORT" \
    >"$d/conf/heave-upstreams.conf"
  local nginx_cmd=(nginx -e stderr -p "$d/prefix/" -c "$d/conf/nginx.conf")
  "${nginx_cmd[@]}" -t 2>"$d/nginx-t.log" || { cat "$d/nginx-t.log" >&2; fail "nginx -t refused docker/nginx.conf"; }
  "${nginx_cmd[@]}" -g 'daemon off;' 2>"$d/nginx.log" &
  local nginx_pid=$!; PIDS+=("$nginx_pid")
  wait_http "http://127.0.0.1:$NGINX_PORT/nginx-healthz" 20
  local base="http://127.0.0.1:$NGINX_PORT" log="$d/prefix/access.log"

  # 1. Load balancing: 200 plans, 4 at a time on kept-alive connections, spread over both.
  post_plan "$base/api/v1/plan" | grep -qF "$PLAN_DURATION" || fail "POST /api/v1/plan through nginx: wrong answer"
  local from; from=$(wc -l <"$log")
  local args=() i
  for i in $(seq 1 200); do args+=(-o /dev/null "$base/api/v1/plan"); done
  curl -sS --no-progress-meter --parallel --parallel-max 4 --max-time 10 -w '%{http_code}\n' \
    -H 'Content-Type: application/json' --data "$PLAN_BODY" "${args[@]}" >"$d/codes1" \
    || fail "curl failed on the load-balancing loop"
  [ "$(grep -c '^200$' "$d/codes1")" -eq 200 ] || fail "load balancing: not all 200 requests got 200: $(sort "$d/codes1" | uniq -c | tr '\n' ' ')"
  sleep 0.2  # the log line of the last request
  local on_a on_b
  on_a=$(served_by "$log" "$from" /api/v1/plan | grep -cxF "127.0.0.1:$REPLICA_A_PORT" || :)
  on_b=$(served_by "$log" "$from" /api/v1/plan | grep -cxF "127.0.0.1:$REPLICA_B_PORT" || :)
  [ $((on_a + on_b)) -eq 200 ] || fail "load balancing: nginx logged $on_a + $on_b of 200 requests"
  [ "$on_a" -ge 60 ] && [ "$on_b" -ge 60 ] || fail "load balancing: uneven spread, $on_a on A and $on_b on B"
  pass "nginx spreads 200 plans over both replicas ($on_a on A, $on_b on B)"

  # 2. gzip: a JSON answer is compressed for a client that accepts gzip, and only then.
  post_plan "$base/api/v1/plan" -H 'Accept-Encoding: gzip' -D "$d/h-gz" -o "$d/plan.gz"
  grep -qi '^content-encoding: gzip' "$d/h-gz" || fail "gzip: no Content-Encoding: gzip on a plan"
  gunzip -c "$d/plan.gz" | grep -qF "$PLAN_DURATION" || fail "gzip: the body does not inflate to the plan"
  post_plan "$base/api/v1/plan" -D "$d/h-plain" -o "$d/plan.json"
  ! grep -qi '^content-encoding:' "$d/h-plain" || fail "gzip: compressed for a client that did not ask"
  pass "nginx gzips JSON for clients that accept it (a plan: $(wc -c <"$d/plan.json") bytes, $(wc -c <"$d/plan.gz") gzipped)"

  # 3. The static page is cached: MISS, then HIT without reaching a replica.
  local status
  status=$(curl -sS --max-time 10 -o "$d/page1" -D - "$base/" | tr -d '\r' | sed -n 's/^X-Cache-Status: //Ip')
  [ "$status" = MISS ] || fail "page cache: first GET / was '$status', not MISS"
  status=$(curl -sS --max-time 10 -H 'Accept-Encoding: gzip' -o "$d/page2.gz" -D "$d/h-page" "$base/" \
           && tr -d '\r' <"$d/h-page" | sed -n 's/^X-Cache-Status: //Ip')
  [ "$status" = HIT ] || fail "page cache: second GET / was '$status', not HIT"
  grep -qi '^content-encoding: gzip' "$d/h-page" || fail "page cache: the cached page is not gzipped"
  cmp -s "$d/page1" "$d/www/index.html" || fail "page cache: GET / is not the page"
  gunzip -c "$d/page2.gz" | cmp -s - "$d/www/index.html" || fail "page cache: the gzipped page differs"
  pass "nginx caches the static page (MISS, then HIT, gzipped)"

  # 3b. Request ids: a client's own is passed through; a cached answer carries this request's id,
  # not the one that filled the cache; /metrics is never cached.
  local id1 id2
  id1=$(curl -sS --max-time 10 -o /dev/null -D - "$base/" | tr -d '\r' | sed -n 's/^X-Request-Id: //Ip')
  id2=$(curl -sS --max-time 10 -o /dev/null -D - "$base/" | tr -d '\r' | sed -n 's/^X-Request-Id: //Ip')
  [ -n "$id1" ] && [ "$id1" != "$id2" ] || fail "request ids: two cached answers carry '$id1' and '$id2'"
  id1=$(post_plan "$base/api/v1/plan" -H 'X-Request-Id: deploy-test-42' -o /dev/null -D - | tr -d '\r' | sed -n 's/^X-Request-Id: //Ip')
  [ "$id1" = deploy-test-42 ] || fail "request ids: the client's X-Request-Id came back as '$id1'"
  curl -sS --max-time 10 -o /dev/null -D "$d/h-metrics" "$base/metrics" || fail "GET /metrics through nginx failed"
  ! grep -qi '^X-Cache-Status:' "$d/h-metrics" || fail "/metrics went through the page cache"
  pass "request ids through nginx (the client's kept, cached answers get their own); /metrics not cached"

  # 3c. A body over nginx's own limit: a problem document, like heave's.
  head -c 3000000 /dev/zero | tr '\0' ' ' >"$d/big.json"
  curl -sS --max-time 10 -o "$d/big-answer" -D "$d/h-big" -H 'Content-Type: application/json' \
    --data-binary @"$d/big.json" "$base/api/v1/plan" || fail "POST of 3 MB through nginx failed"
  head -n 1 "$d/h-big" | grep -q ' 413' || fail "a 3 MB body through nginx: $(head -n 1 "$d/h-big")"
  grep -qi '^content-type: application/problem+json' "$d/h-big" || fail "a 3 MB body through nginx: not a problem document"
  grep -q '"status":413,' "$d/big-answer" || fail "a 3 MB body through nginx: $(head -c 200 "$d/big-answer")"
  pass "a body over nginx's limit gets a 413 problem document"

  # 3d. The hostile-client suite through nginx (docker/nginx.conf: client_header_timeout 10 s).
  python3 "$HEAVE_ROOT/tools/hostile/hostile.py" --url "$base" --slow-deadline 10 >"$d/hostile.log" 2>&1 \
    || { cat "$d/hostile.log" >&2; fail "hostile clients through nginx"; }
  grep '^ok' "$d/hostile.log" | sed 's/^/deploy:   /'
  pass "hostile clients through nginx: $(tail -n 1 "$d/hostile.log")"

  # 4. Fail-over: a client loop (batches of 100 plans, 4 connections) runs while replica A gets
  # SIGTERM; it goes on for 300 more requests after A has exited. No request may fail.
  args=()
  for i in $(seq 1 100); do args+=(-o /dev/null "$base/api/v1/plan"); done
  from=$(wc -l <"$log")
  : >"$d/codes2"; : >"$d/rcs2"
  (
    deadline=$((SECONDS + 60))
    for batch in $(seq 1 100); do
      [ ! -e "$d/stop-client" ] && [ $SECONDS -lt $deadline ] || break
      rc=0
      curl -sS --no-progress-meter --parallel --parallel-max 4 --max-time 10 -w '%{http_code}\n' \
        -H 'Content-Type: application/json' --data "$PLAN_BODY" "${args[@]}" >>"$d/codes2" 2>>"$d/client.err" || rc=$?
      echo "$rc" >>"$d/rcs2"
    done
  ) &
  local client=$!; PIDS+=("$client")
  local deadline=$((SECONDS + 30))
  until [ "$(wc -l <"$d/codes2")" -ge 200 ]; do
    [ $SECONDS -lt $deadline ] || fail "fail-over: the client loop did not get going"
    sleep 0.05
  done
  local t0=$EPOCHREALTIME
  kill -TERM "$replica_a"
  wait_exit "$replica_a" 5; local a_status=$EXIT_STATUS
  local stop_ms=$(( (${EPOCHREALTIME/./} - ${t0/./}) / 1000 ))
  [ "$a_status" -eq 0 ] || fail "fail-over: replica A exited with status $a_status on SIGTERM"
  kill -0 "$client" 2>/dev/null || fail "fail-over: the client loop ended before replica A stopped"
  local at_stop; at_stop=$(wc -l <"$d/codes2")
  deadline=$((SECONDS + 30))
  until [ "$(wc -l <"$d/codes2")" -ge $((at_stop + 300)) ]; do
    kill -0 "$client" 2>/dev/null || fail "fail-over: the client loop ended early"
    [ $SECONDS -lt $deadline ] || fail "fail-over: no progress after replica A stopped"
    sleep 0.05
  done
  touch "$d/stop-client"
  wait "$client" || fail "fail-over: the client loop failed"
  local total; total=$(wc -l <"$d/codes2")
  [ -s "$d/client.err" ] && { head -n 5 "$d/client.err" >&2; fail "fail-over: curl reported errors"; }
  grep -qvx 0 "$d/rcs2" && fail "fail-over: curl exited non-zero: $(sort "$d/rcs2" | uniq -c | tr '\n' ' ')"
  [ "$(grep -c '^200$' "$d/codes2")" -eq "$total" ] \
    || fail "fail-over: failed requests: $(sort "$d/codes2" | uniq -c | tr '\n' ' ')"
  sleep 0.2
  served_by "$log" "$from" /api/v1/plan >"$d/served2"
  [ "$(wc -l <"$d/served2")" -eq "$total" ] || fail "fail-over: nginx logged $(wc -l <"$d/served2") of $total requests"
  local last_a after_a retried
  last_a=$(grep -nxF "127.0.0.1:$REPLICA_A_PORT" "$d/served2" | tail -n 1 | cut -d: -f1)
  [ -n "$last_a" ] || fail "fail-over: replica A served nothing of the loop before it was stopped"
  after_a=$((total - last_a))
  [ "$after_a" -ge 250 ] || fail "fail-over: only $after_a requests after A's last one"
  retried=$(tail -n "+$((from + 1))" "$log" | grep -cE 'upstream="[^"]*, ' || :)
  local slowest; slowest=$(tail -n "+$((from + 1))" "$log" | sed -nE 's/.* rt=([0-9.]+) .*/\1/p' | sort -g | tail -n 1)
  # (a request waiting for a free heave thread takes seconds: docker/nginx.conf, worker_processes)
  awk -v t="$slowest" 'BEGIN { exit !(t < 2.0) }' || fail "fail-over: a request took $slowest s"
  pass "no failed request in $total while replica A stopped (exit 0 in ${stop_ms} ms; $after_a answered by B after A's last; $retried retried by nginx; slowest $slowest s)"

  # 5. Both replicas down: the cached page is still served, the API says 502 at once.
  kill -TERM "$replica_b"
  wait_exit "$replica_b" 5; local b_status=$EXIT_STATUS
  [ "$b_status" -eq 0 ] || fail "replica B exited with status $b_status on SIGTERM"
  status=$(curl -sS --max-time 10 -o "$d/page3" -D - "$base/" | tr -d '\r' | sed -n 's/^X-Cache-Status: //Ip')
  [ "$status" = HIT ] || [ "$status" = STALE ] || fail "page cache: with no replica, GET / was '$status'"
  cmp -s "$d/page3" "$d/www/index.html" || fail "page cache: with no replica, GET / is not the page"
  local code; code=$(post_plan "$base/api/v1/plan" -o /dev/null -w '%{http_code}')
  [ "$code" = 502 ] || fail "with no replica, POST /api/v1/plan gave $code, not 502"
  pass "with no replica up: the page from the cache ($status), the API 502"

  kill -QUIT "$nginx_pid"
  wait_exit "$nginx_pid" 10; local n_status=$EXIT_STATUS
  [ "$n_status" -eq 0 ] || fail "nginx exited with status $n_status"
  grep -E '\[(emerg|alert|crit)\]' "$d/nginx.log" && fail "nginx logged errors"
  passed=$((passed + 1))
}

# ------------------------------------------------------------------------------------------------
test_image() {
  apt_ensure "${HEAVE_CONTAINER_PACKAGES[@]}" debootstrap "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
  local t_base=$SECONDS
  podman_usable "the image was not built nor run" || return 0
  t_base=$((SECONDS - t_base))
  build_image
  local size; size=$(podman image inspect --format '{{.Size}}' "$IMAGE")
  [ "$size" -lt 150000000 ] || fail "the image weighs $size bytes, more than 150 MB"
  [ "$(podman image inspect --format '{{.Config.User}}' "$IMAGE")" = 10001:10001 ] || fail "the image does not run as user 10001"
  [ "$(podman image inspect --format '{{json .Config.Entrypoint}} {{json .Config.Cmd}}' "$IMAGE")" = \
    '["/usr/local/bin/heave"] ["serve","--host","0.0.0.0"]' ] || fail "the image's default command is not heave serve --host 0.0.0.0"
  podman image inspect --format '{{json .Config.ExposedPorts}}' "$IMAGE" | grep -qF '"8080/tcp"' || fail "the image exposes no 8080"
  podman image inspect --format '{{json .Config.Healthcheck}}' "$IMAGE" | grep -qF '/healthz' || fail "the image has no HEALTHCHECK on /healthz"
  pass "image built in $T_BUILD s (base image $t_base s): $(awk -v s="$size" 'BEGIN { printf "%.1f MB", s / 1e6 }'), user 10001, EXPOSE 8080, HEALTHCHECK"

  # Run it as hardened as Kubernetes will (read-only root, no capabilities), no --init: heave is
  # PID 1 and must handle SIGTERM itself.
  run_container
  local base="http://127.0.0.1:$CONTAINER_PORT"
  curl -fsS --max-time 5 "$base/healthz" | grep -qF '"ok"' || fail "GET /healthz in the container"
  curl -fsS --max-time 5 "$base/readyz" | grep -qF '"ready"' || fail "GET /readyz in the container"
  post_plan "$base/api/v1/plan" -f | grep -qF "$PLAN_DURATION" || fail "POST /api/v1/plan in the container: wrong answer"
  podman healthcheck run "$CONTAINER" >"$WORK/hc.log" 2>&1 || { cat "$WORK/hc.log" >&2; fail "the image's HEALTHCHECK reports unhealthy"; }
  [ "$(podman exec "$CONTAINER" id -u)" = 10001 ] || fail "the container does not run as uid 10001"
  # The page: built by the web stage when it is switched on, else none (GET / is 404).
  local page; page=$(curl -sS --max-time 5 -o "$WORK/page" -w '%{http_code} %{content_type}' "$base/")
  if grep -qx 'FROM web-npm AS web' "$HEAVE_ROOT/docker/Dockerfile"; then
    [[ $page == '200 text/html'* ]] && grep -qi '<html' "$WORK/page" || fail "the image serves no web page at / ($page)"
  else
    [[ $page == '404 '* ]] || fail "the image has no web stage switched on but GET / gave $page"
  fi
  pass "container serves /healthz, /readyz, POST /api/v1/plan and / ($page) on 127.0.0.1:$CONTAINER_PORT, healthy, uid 10001"

  stop_container 3000
  # Read the whole log first: grep -q closing the pipe early makes podman fail with SIGPIPE under pipefail.
  podman logs "$CONTAINER" >"$WORK/container.log" 2>&1 || true
  grep -q 'listening .*address=http://0.0.0.0:8080' "$WORK/container.log" \
    || { tail -n 20 "$WORK/container.log" >&2; fail "the container's log lacks the listening line"; }
  podman rm "$CONTAINER" >/dev/null 2>>"$WORK/podman.log"
  pass "container exits with status 0 in $STOP_MS ms on SIGTERM"

  # Again with a client that keeps an idle keep-alive connection open: heave (cpp-httplib) waits
  # for it up to its keep-alive timeout (5 s) before it exits.
  run_container
  local idle
  exec {idle}<>"/dev/tcp/127.0.0.1/$CONTAINER_PORT"
  printf 'GET /healthz HTTP/1.1\r\nHost: localhost\r\n\r\n' >&"$idle"
  local line; read -r -t 5 line <&"$idle" || fail "no answer on the keep-alive connection"
  [[ $line == 'HTTP/1.1 200 '* ]] || fail "keep-alive connection: '$line'"
  stop_container 8000
  exec {idle}>&-
  podman rm "$CONTAINER" >/dev/null 2>>"$WORK/podman.log"
  pass "with an idle keep-alive client open, it exits with status 0 in $STOP_MS ms on SIGTERM"
  passed=$((passed + 1))
}

# build_image: builds docker/Dockerfile as $IMAGE and localhost/heave:latest (compose's and the
# Kubernetes manifests' name), once per run. The build stage is tagged too: it keeps its layers
# (packages, compiled tree) cached for the next run, while older builds' layers are pruned.
build_image() {
  [ -z "${T_BUILD:-}" ] || return 0
  # The web stage must be switched on once the page is in the tree (see docker/Dockerfile).
  if [ -f "$HEAVE_ROOT/web/package.json" ] && grep -qx 'FROM web-none AS web' "$HEAVE_ROOT/docker/Dockerfile"; then
    fail "web/package.json exists but docker/Dockerfile still builds no page: change 'FROM web-none AS web' to 'FROM web-npm AS web' (and HEAVE_WEB_DIST if the build does not write web/dist)"
  fi
  local bud=(buildah bud --isolation chroot --format docker --layers --pull=never -f docker/Dockerfile)
  # npm in the web stage trusts what this machine trusts (a TLS-intercepting proxy's CA, say).
  local ca=/etc/ssl/certs/ca-certificates.crt
  [ ! -s "$ca" ] || bud+=(--secret "id=ca-certificates,src=$ca")
  T_BUILD=$SECONDS
  (cd "$HEAVE_ROOT" && "${bud[@]}" --target build -t "$BUILD_CACHE_IMAGE" . && "${bud[@]}" -t "$IMAGE" .) \
    >"$WORK/build.log" 2>&1 || { grep -v '^ *[0-9]*/[0-9]* Test *#\|^ *Start ' "$WORK/build.log" | tail -n 40 >&2; fail "the image did not build"; }
  T_BUILD=$((SECONDS - T_BUILD))
  # ctest ran in the build stage, now or in the build whose layer is reused (same sources).
  grep -qE '^100% tests passed' "$WORK/build.log" \
    || grep -A 1 'STEP .*ctest --output-on-failure' "$WORK/build.log" | grep -q 'Using cache' \
    || fail "ctest did not run in the build stage"
  echo "deploy: runtime packages (ldd): $(podman run --rm --entrypoint cat "$BUILD_CACHE_IMAGE" /out/runtime-packages 2>/dev/null | tr '\n' ' ')"
  podman tag "$IMAGE" localhost/heave:latest
  podman image prune -f >/dev/null  # earlier builds' layers
}

# run_container: starts the image as $CONTAINER on a free port of 127.0.0.1 (in CONTAINER_PORT) and waits for /healthz.
run_container() {
  podman run -d --name "$CONTAINER" --read-only --cap-drop ALL --security-opt no-new-privileges \
    --health-interval disable -p "127.0.0.1::8080" "$IMAGE" >/dev/null 2>"$WORK/run.log" \
    || { cat "$WORK/run.log" >&2; fail "podman run failed"; }
  # (published on a port podman picks: "127.0.0.1:PORT")
  CONTAINER_PORT=$(podman port "$CONTAINER" 8080/tcp | head -n 1 | sed 's/.*://')
  [ -n "$CONTAINER_PORT" ] || fail "podman port: the container's 8080 is not published"
  wait_http "http://127.0.0.1:$CONTAINER_PORT/healthz" 30
}

# stop_container MAX_MS: SIGTERM to $CONTAINER; it must exit with status 0 within MAX_MS (in STOP_MS).
stop_container() {
  local t0=$EPOCHREALTIME status
  # (podman 4.3 logs that it cannot remove a health-check timer without systemd: into podman.log)
  podman kill --signal TERM "$CONTAINER" >/dev/null 2>>"$WORK/podman.log"
  status=$(timeout 15 podman wait "$CONTAINER" 2>>"$WORK/podman.log") || fail "the container did not stop within 15 s of SIGTERM"
  STOP_MS=$(( (${EPOCHREALTIME/./} - ${t0/./}) / 1000 ))
  [ "$status" = 0 ] || fail "the container exited with status $status on SIGTERM"
  [ "$STOP_MS" -lt "$1" ] || fail "the container took $STOP_MS ms to stop on SIGTERM (limit $1 ms)"
}

# ------------------------------------------------------------------------------------------------
# podman_usable WHAT: true when podman runs and starts a container from the base image (built if
# missing); otherwise says SKIPPED, loudly, with the reason and WHAT was not tested, and is false.
podman_usable() {
  if ! podman info >"$WORK/podman-info.log" 2>&1; then
    skip "podman cannot run on this machine ($(tail -n 1 "$WORK/podman-info.log")): $1"
    return 1
  fi
  "$HEAVE_ROOT/scripts/container_base.sh"
  if ! podman run --rm --network none docker.io/library/debian:bookworm-slim true >"$WORK/podman-run.log" 2>&1; then
    skip "podman cannot start a container here ($(grep -v '^time=' "$WORK/podman-run.log" | tail -n 1)): $1"
    return 1
  fi
}

test_compose() {
  apt_ensure "${HEAVE_CONTAINER_PACKAGES[@]}" debootstrap docker-compose golang-github-containernetworking-plugin-dnsname "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
  podman_usable "docker/compose.yaml was not brought up" || return 0
  local COMPOSE_PORT; COMPOSE_PORT=$(heave_free_port)
  # heave's image from buildah (docker-compose 1.29 cannot pass the build secret the web stage may
  # need); `up` builds the rest (nginx's image) and starts everything.
  build_image
  # Docker's API on a socket of this test's own, served by podman.
  BUILDAH_ISOLATION=chroot podman system service --time=0 "unix://$WORK/podman.sock" >"$WORK/podman-service.log" 2>&1 &
  PIDS+=("$!")
  export DOCKER_HOST="unix://$WORK/podman.sock"
  local deadline=$((SECONDS + 20))
  until curl -fsS --max-time 2 --unix-socket "$WORK/podman.sock" http://d/_ping >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || { cat "$WORK/podman-service.log" >&2; fail "podman system service did not answer"; }
    sleep 0.2
  done

  local t_up=$SECONDS
  COMPOSE_UP=1
  HEAVE_HTTP_PORT=$COMPOSE_PORT "${COMPOSE[@]}" up -d >"$WORK/compose-up.log" 2>&1 \
    || { grep -v '^ *[0-9]*/[0-9]* Test *#\|^ *Start ' "$WORK/compose-up.log" | tail -n 30 >&2; fail "docker-compose up failed"; }
  t_up=$((SECONDS - t_up))
  local base="http://127.0.0.1:$COMPOSE_PORT"
  wait_http "$base/nginx-healthz" 30
  wait_http "$base/healthz" 30
  local replicas; replicas=$("${COMPOSE[@]}" ps -q heave | wc -l)
  [ "$replicas" -eq 3 ] || fail "compose started $replicas heave replicas, not 3"

  local args=() i
  for i in $(seq 1 90); do args+=(-o /dev/null "$base/api/v1/plan"); done
  curl -sS --no-progress-meter --parallel --parallel-max 3 --max-time 10 -w '%{http_code}\n' \
    -H 'Content-Type: application/json' --data "$PLAN_BODY" "${args[@]}" >"$WORK/compose-codes" \
    || fail "curl failed on the compose deployment"
  [ "$(grep -c '^200$' "$WORK/compose-codes")" -eq 90 ] \
    || fail "compose: not all 90 plans got 200: $(sort "$WORK/compose-codes" | uniq -c | tr '\n' ' ')"
  sleep 0.5
  "${COMPOSE[@]}" logs --no-color nginx 2>/dev/null | grep -F '"POST /api/v1/plan ' \
    | sed -E 's/.* upstream="([^"]*)".*/\1/; s/.*, //' | sort | uniq -c >"$WORK/compose-spread"
  local used min
  used=$(wc -l <"$WORK/compose-spread")
  min=$(awk 'NR == 1 || $1 < m { m = $1 } END { print m + 0 }' "$WORK/compose-spread")
  [ "$used" -eq 3 ] && [ "$min" -ge 15 ] \
    || fail "compose: plans not spread over the 3 replicas: $(tr -s ' \n' ' ' <"$WORK/compose-spread")"
  pass "compose up in $t_up s: 90 plans through nginx spread over 3 replicas ($(awk '{ printf "%s ", $1 }' "$WORK/compose-spread"))"

  # The hostile-client suite through the deployment itself: nginx in its container (the image's
  # docker/nginx.conf) before the three replicas, reached through the published port.
  python3 "$HEAVE_ROOT/tools/hostile/hostile.py" --url "$base" --slow-deadline 10 >"$WORK/compose-hostile.log" 2>&1 \
    || { cat "$WORK/compose-hostile.log" >&2; fail "hostile clients through compose"; }
  grep '^ok' "$WORK/compose-hostile.log" | sed 's/^/deploy:   /'
  pass "hostile clients through compose: $(tail -n 1 "$WORK/compose-hostile.log")"

  local ids; ids=$("${COMPOSE[@]}" ps -q heave)
  "${COMPOSE[@]}" stop -t 10 >"$WORK/compose-stop.log" 2>&1 || fail "docker-compose stop failed"
  local id code
  for id in $ids; do
    code=$(podman inspect --format '{{.State.ExitCode}}' "$id")
    [ "$code" = 0 ] || fail "compose: replica $id exited with status $code on stop"
  done
  "${COMPOSE[@]}" down -t 5 >"$WORK/compose-down.log" 2>&1 || fail "docker-compose down failed"
  COMPOSE_UP=
  podman image prune -f >/dev/null
  pass "compose stop: the 3 replicas exited with status 0; down removed them"
  passed=$((passed + 1))
}

# ------------------------------------------------------------------------------------------------
# The Indexed Job's shards and the merge Job, as containers of the image with the manifests' own commands.
test_shards() {
  apt_ensure "${HEAVE_CONTAINER_PACKAGES[@]}" debootstrap python3-yaml
  podman_usable "the Monte-Carlo shards did not run as containers" || return 0
  build_image
  local d="$WORK/shards" k8s="$HEAVE_ROOT/docker/k8s/montecarlo"
  mkdir -p "$d/campaign" "$d/results"
  chmod 0777 "$d/results"  # the containers' user 10001 writes there
  python3 - "$k8s/campaign.json" > "$d/campaign/campaign.json" <<'END'
import json, sys
r = json.load(open(sys.argv[1]))
r["monte_carlo"]["runs"] = 400
print(json.dumps(r))
END
  # The command and the shard count of the Job, the command of the merge Job.
  local spec; spec=$(python3 - "$k8s/job.yaml" "$k8s/merge-job.yaml" <<'END'
import sys, yaml
job, merge = (yaml.safe_load(open(p))["spec"]["template"]["spec"]["containers"][0] for p in sys.argv[1:3])
shards = next(e["value"] for e in job["env"] if e["name"] == "HEAVE_SHARDS")
assert job["command"][:2] == ["/bin/sh", "-c"] and merge["command"][:2] == ["/bin/sh", "-c"]
print(shards); print(job["command"][2]); print(merge["command"][2])
END
  ) || fail "docker/k8s/montecarlo: cannot read the Job's and the merge Job's commands"
  local count shard_cmd merge_cmd
  { read -r count; read -r shard_cmd; read -r merge_cmd; } <<<"$spec"
  local run=(podman run --rm --read-only --cap-drop ALL --security-opt no-new-privileges --network none
    -v "$d/campaign:/campaign:ro" -v "$d/results:/results" --entrypoint /bin/sh "$IMAGE" -c)
  local i pids=() t0=$SECONDS
  for ((i = 0; i < count; i++)); do
    "${run[@]:0:2}" -e "JOB_COMPLETION_INDEX=$i" -e "HEAVE_SHARDS=$count" "${run[@]:2}" "$shard_cmd" 2>"$d/shard-$i.log" &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do wait "${pids[$i]}" || { cat "$d/shard-$i.log" >&2; fail "shard $i/$count in a container failed"; }; done
  "${run[@]}" "$merge_cmd" >"$d/merged.json" 2>"$d/merge.log" || { cat "$d/merge.log" >&2; fail "the merge Job's command failed"; }
  "${run[@]}" 'heave montecarlo /campaign/campaign.json' >"$d/whole.json" 2>"$d/whole.log" ||
    { cat "$d/whole.log" >&2; fail "the whole campaign in one container failed"; }
  python3 - "$d/whole.json" "$d/merged.json" "$d/results/result.json" <<'END' || fail "the $count container shards merged to another answer than one container's"
import json, sys
docs = [json.load(open(p)) for p in sys.argv[1:4]]
for d in docs:
    d.pop("threads", None)
sys.exit(0 if docs[0] == docs[1] == docs[2] and docs[0]["runs"] == 400 else 1)
END
  pass "the Indexed Job's $count shards and its merge Job, as containers ($((SECONDS - t0)) s): the single container's answer but threads"
  passed=$((passed + 1))
}

# ------------------------------------------------------------------------------------------------
test_manifests() {
  apt_ensure docker-compose
  command -v node >/dev/null && command -v npm >/dev/null || apt_ensure nodejs npm
  local checks="$HEAVE_ROOT/scripts/deploy"
  if [ ! -d "$checks/node_modules" ] || [ "$checks/package-lock.json" -nt "$checks/node_modules" ]; then
    (cd "$checks" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) || fail "npm ci in scripts/deploy failed"
  fi
  node "$checks/validate_k8s.mjs" "$HEAVE_ROOT/docker/k8s" || fail "docker/k8s: the manifests have problems (above)"
  node "$checks/validate_k8s_montecarlo.mjs" "$HEAVE_ROOT/docker/k8s/montecarlo" ||
    fail "docker/k8s/montecarlo: the sharded Monte-Carlo's manifests have problems (above)"
  docker-compose -f "$HEAVE_ROOT/docker/compose.yaml" config -q || fail "docker/compose.yaml is not a valid compose file"
  pass "docker/k8s manifests (the service and the sharded Monte-Carlo Job) and docker/compose.yaml valid"
  passed=$((passed + 1))
}

cd "$HEAVE_ROOT"
t_all=$SECONDS
for part in "${PARTS[@]}"; do
  case "$part" in
    nginx) test_nginx ;;
    image) test_image ;;
    shards) test_shards ;;
    compose) test_compose ;;
    manifests) test_manifests ;;
    *) fail "unknown part '$part' (nginx, image, shards, compose, manifests)" ;;
  esac
done
echo "deploy: parts took $((SECONDS - t_all)) s"
echo "deploy: $passed passed, 0 failed, $skipped skipped"
