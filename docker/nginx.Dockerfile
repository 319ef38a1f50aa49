# nginx for docker/compose.yaml: Debian's nginx with docker/nginx.conf and the compose includes
# (docker/nginx-compose/), non-root, logs on stdout/stderr. Build context: docker/.
FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nginx >/dev/null \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/log/apt /var/log/dpkg.log \
 && groupadd --gid 10002 heave-nginx \
 && useradd --uid 10002 --gid heave-nginx --no-create-home --home-dir /nonexistent \
      --shell /usr/sbin/nologin heave-nginx \
 && mkdir -p /var/lib/heave-nginx/tmp /var/lib/heave-nginx/cache \
 && chown heave-nginx:heave-nginx /var/lib/heave-nginx/tmp /var/lib/heave-nginx/cache \
 && ln -s /dev/stdout /var/lib/heave-nginx/access.log
COPY nginx.conf nginx-compose/heave-listen.conf nginx-compose/heave-upstreams.conf /etc/heave-nginx/
USER 10002:10002
EXPOSE 8080
HEALTHCHECK --interval=15s --timeout=3s --start-period=5s --retries=3 \
  CMD ["/bin/bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /nginx-healthz HTTP/1.1\\r\\nHost: localhost\\r\\nConnection: close\\r\\n\\r\\n' >&3 && read -r status <&3 && [[ $status == 'HTTP/1.1 200 '* ]]"]
# SIGQUIT: graceful stop, requests in flight finish.
STOPSIGNAL SIGQUIT
CMD ["nginx", "-e", "stderr", "-p", "/var/lib/heave-nginx/", "-c", "/etc/heave-nginx/nginx.conf", "-g", "daemon off;"]
