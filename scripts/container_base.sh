#!/usr/bin/env bash
# Makes docker.io/library/debian:bookworm-slim available to podman/buildah on a machine that reaches no
# container registry, so that docker/Dockerfile builds unmodified: debootstrap a minimal Debian 12 from
# the mirror this machine's apt already uses, slim it the way Debian's official -slim images are
# slimmed (no docs, man pages or locales; apt cleans after itself), import it and tag it.
#   scripts/container_base.sh           builds it unless the image is already there (cached)
#   scripts/container_base.sh --force   rebuilds it
# HEAVE_DEBIAN_MIRROR overrides the mirror; by default it is read from /etc/apt/sources.list{,.d}.
source "$(dirname "$0")/lib.sh"
source "$HEAVE_ROOT/scripts/lib_containers.sh"

BASE_IMAGE=localhost/bookworm-base
SLIM_TAG=docker.io/library/debian:bookworm-slim

# The first URI of a Debian source for suite bookworm in this machine's apt configuration.
debian_mirror() {
  if [ -n "${HEAVE_DEBIAN_MIRROR:-}" ]; then echo "$HEAVE_DEBIAN_MIRROR"; return; fi
  local f uri
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # deb822 stanzas: the URIs of a stanza of Types deb whose Suites list bookworm itself.
    uri=$(awk '
      function flush() { if (is_deb && has_suite && uris != "" && !found) { split(uris, u, " "); print u[1]; found = 1 }
                         is_deb = 0; has_suite = 0; uris = "" }
      /^[[:space:]]*$/ { flush(); next }
      /^[[:space:]]*#/ { next }
      tolower($1) == "types:"  { for (i = 2; i <= NF; i++) if ($i == "deb") is_deb = 1 }
      tolower($1) == "suites:" { for (i = 2; i <= NF; i++) if ($i == "bookworm") has_suite = 1 }
      tolower($1) == "uris:"   { uris = $2 }
      END { flush() }' "$f")
    if [ -n "$uri" ]; then echo "$uri"; return; fi
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    uri=$(awk '$1 == "deb" { sub(/^\[[^]]*\][[:space:]]*/, "", $0); $0 = $0;
                             if ($3 == "bookworm") { print $2; exit } }' "$f")
    if [ -n "$uri" ]; then echo "$uri"; return; fi
  done
  echo "heave: no Debian bookworm mirror in /etc/apt/sources.list{,.d}; set HEAVE_DEBIAN_MIRROR" >&2
  return 1
}

if [ "${1:-}" != "--force" ] && podman image exists "$SLIM_TAG"; then
  echo "heave: $SLIM_TAG present, not rebuilt (--force rebuilds it)" >&2
  exit 0
fi

apt_ensure "${HEAVE_CONTAINER_PACKAGES[@]}" debootstrap debian-archive-keyring
mirror=$(debian_mirror)
rootfs=$(mktemp -d /var/tmp/heave-rootfs.XXXXXX)
log="$rootfs.log"
trap 'as_root rm -rf "$rootfs"; rm -f "$log"' EXIT
chmod 0755 "$rootfs"  # it becomes the image's /
# quiet CMD...: runs CMD with its output in the log, shown when it fails.
quiet() { "$@" >>"$log" 2>&1 || { echo "heave: failed: $*" >&2; tail -n 30 "$log" >&2; exit 1; }; }
echo "heave: debootstrap bookworm (minbase) from $mirror" >&2
start=$SECONDS
quiet as_root debootstrap --variant=minbase bookworm "$rootfs" "$mirror"

# The image uses the same Debian sources as this machine (bookworm, -updates, -security) when
# they are in the deb822 file Debian itself installs; otherwise debootstrap's sources.list.
if [ -f /etc/apt/sources.list.d/debian.sources ] && [ -z "${HEAVE_DEBIAN_MIRROR:-}" ]; then
  as_root cp /etc/apt/sources.list.d/debian.sources "$rootfs/etc/apt/sources.list.d/debian.sources"
  as_root rm -f "$rootfs/etc/apt/sources.list"
fi
# Up to date like Debian's published images (point release and security updates), or the first
# apt-get install of a Dockerfile upgrades libc6 & co. into its own layer.
quiet as_root chroot "$rootfs" apt-get update
quiet as_root chroot "$rootfs" env DEBIAN_FRONTEND=noninteractive apt-get upgrade -y

# Slim as Debian's official -slim images are (debuerreotype): keep documentation, man pages and
# translations out of every later apt-get install, and let apt delete the .deb files it used.
as_root tee "$rootfs/etc/dpkg/dpkg.cfg.d/docker" >/dev/null <<'EOF'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/groff/*
path-exclude /usr/share/info/*
path-exclude /usr/share/lintian/*
path-exclude /usr/share/linda/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
EOF
as_root tee "$rootfs/etc/apt/apt.conf.d/docker-clean" >/dev/null <<'EOF'
DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
APT::Update::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb /var/cache/apt/*.bin || true"; };
Dir::Cache::pkgcache "";
Dir::Cache::srcpkgcache "";
EOF
printf 'Acquire::Languages "none";\n' | as_root tee "$rootfs/etc/apt/apt.conf.d/docker-no-languages" >/dev/null
printf 'APT::AutoRemove::SuggestsImportant "false";\n' | as_root tee "$rootfs/etc/apt/apt.conf.d/docker-autoremove-suggests" >/dev/null
as_root find "$rootfs/usr/share/doc" -mindepth 1 -not -name copyright -not -type d -delete
as_root find "$rootfs/usr/share/doc" -mindepth 1 -type d -empty -delete
as_root rm -rf "$rootfs/usr/share/man/"* "$rootfs/usr/share/info/"* "$rootfs/usr/share/lintian" \
  "$rootfs/var/cache/apt/"*.bin "$rootfs/var/cache/apt/archives/"*.deb "$rootfs/var/lib/apt/lists/"* \
  "$rootfs/var/log/"*.log "$rootfs/var/log/apt/"* "$rootfs/tmp/"* "$rootfs/root/".bash_history
as_root find "$rootfs/usr/share/locale" -mindepth 1 -maxdepth 1 -not -name locale.alias -exec rm -rf {} +

as_root tar -C "$rootfs" --numeric-owner -c . \
  | podman import --quiet --change 'CMD ["bash"]' - "$BASE_IMAGE" >/dev/null
podman tag "$BASE_IMAGE" "$SLIM_TAG"
echo "heave: $SLIM_TAG built from $mirror in $((SECONDS - start)) s," \
  "$(podman image inspect --format '{{.Size}}' "$SLIM_TAG" | awk '{printf "%.1f MB", $1 / 1e6}')" >&2
