# heave behind nginx, one command (from the repository root):
#   docker compose -f docker/compose.yaml up -d --build          (Docker Compose v2)
#   docker-compose -f docker/compose.yaml up -d --build          (1.29, also against podman: README)
# then http://127.0.0.1:8080/ (HEAVE_HTTP_PORT changes the port; publish on 0.0.0.0 by setting
# HEAVE_HTTP_ADDR). Scale out: `... up -d --scale heave=5`, then `... restart nginx` (nginx resolves
# the replicas when it starts). heave is stateless: any replica answers any request.
services:
  heave:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: localhost/heave:latest
    deploy:
      replicas: 3
      resources:
        limits:
          cpus: "1"
          memory: 256M
    environment:
      # Requests computed at once per replica (connections hold no thread: README, Service).
      HEAVE_THREADS: "32"
    read_only: true
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    restart: unless-stopped
    # heave exits on SIGTERM after its requests in flight: at once, or within its 10 s
    # --request-timeout while a client is still sending one.
    stop_grace_period: 15s
    expose: ["8080"]

  nginx:
    build:
      context: .
      dockerfile: nginx.Dockerfile
    image: localhost/heave-nginx:latest
    depends_on: [heave]
    ports:
      - "${HEAVE_HTTP_ADDR:-127.0.0.1}:${HEAVE_HTTP_PORT:-8080}:8080"
    # Not read_only: its cache and temporary files go to /var/lib/heave-nginx/{cache,tmp} in the
    # container's own layer (a tmpfs there comes up root-owned under podman 4.3, whatever its mode).
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    restart: unless-stopped
