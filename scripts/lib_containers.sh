# Shared by the container scripts: podman and buildah from Debian, configured for this kind of VM.
# Sourced after lib.sh, not run.
HEAVE_CONTAINER_PACKAGES=(podman buildah runc)
export CONTAINERS_CONF="${CONTAINERS_CONF:-$HEAVE_ROOT/scripts/deploy/containers.conf}"
