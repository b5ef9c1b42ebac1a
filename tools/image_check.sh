#!/usr/bin/env bash
# Builds the Dockerfile's image for real with buildah (vfs storage, chroot isolation, as root),
# runs it, and asks /readyz and /healthz; prints the image's size and PASS or FAIL.
#
#   sudo bash tools/image_check.sh [TAG]     # TAG defaults to localhost/orthogait:check
#   sudo SKIP_BUILD=1 bash tools/image_check.sh [TAG]   # only run and ask an image built before
#
# Where no container registry can be reached (as on our build machines, which reach only Debian's
# mirror and npm), the base images debian:12 and debian:12-slim are made locally first: a
# debootstrap minbase bookworm committed under those names, with the host's local CA certificates
# (a TLS-intercepting proxy's) as tools/fresh_debian_check.sh does. The build itself then runs
# with --pull=never. Takes 15-30 minutes on 2 cores (the build stage compiles everything); not
# part of the test command.
set -euo pipefail
[ "$(id -u)" -eq 0 ] || { echo "image_check: run as root (buildah with chroot isolation)" >&2; exit 1; }
repo="$(cd "$(dirname "$0")/.." && pwd)"
tag="${1:-localhost/orthogait:check}"
mirror="${MIRROR:-http://deb.debian.org/debian}"
b() { buildah --storage-driver vfs "$@"; }
for tool in buildah debootstrap curl; do
  command -v "$tool" > /dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends buildah debootstrap curl
  }
done

if [ "${SKIP_BUILD:-0}" != 1 ]; then
  if ! b inspect --type image docker.io/library/debian:12 > /dev/null 2>&1 &&
     ! b pull docker.io/library/debian:12 > /dev/null 2>&1; then
    echo "== no registry: making debian:12 and debian:12-slim from debootstrap minbase bookworm"
    root=$(mktemp -d /var/tmp/orthogait-base.XXXXXX)
    debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.log" 2>&1 || { tail "$root.log"; exit 1; }
    rm -f "$root"/var/cache/apt/archives/*.deb
    rm -rf "$root"/var/lib/apt/lists/*
    if compgen -G "/usr/local/share/ca-certificates/*.crt" > /dev/null; then
      mkdir -p "$root/usr/local/share/ca-certificates"
      cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
    fi
    ctr=$(b from scratch)
    mnt=$(b mount "$ctr")
    tar -C "$root" -cf - . | tar -C "$mnt" -xf -
    b umount "$ctr" > /dev/null
    b commit -q "$ctr" docker.io/library/debian:12 > /dev/null
    b rm "$ctr" > /dev/null
    rm -rf --one-file-system "$root" "$root.log"
  fi
  b inspect --type image docker.io/library/debian:12-slim > /dev/null 2>&1 ||
    b pull docker.io/library/debian:12-slim > /dev/null 2>&1 ||
    b tag docker.io/library/debian:12 docker.io/library/debian:12-slim

  echo "== buildah bud -t $tag (vfs, chroot isolation)"
  # Docker format: OCI images have no HEALTHCHECK.
  b bud --pull=never --isolation chroot --layers=false --format docker -t "$tag" "$repo"
fi
size=$(b images --format '{{.Size}}' "$tag" | head -1)
user=$(b inspect --type image --format '{{.OCIv1.Config.User}}' "$tag")
health=$(b inspect --type image --format '{{.Docker.Config.Healthcheck.Test}}' "$tag" 2> /dev/null || true)
echo "image $tag: $size, user $user, healthcheck $health"

# Run it: chroot isolation shares the host's network, so the service listens on loopback here.
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])' 2> /dev/null || echo 18080)
ctr=$(b from --pull=never "$tag")
b run --isolation chroot --user "$user" "$ctr" -- /usr/local/bin/orthogait serve --host 127.0.0.1 \
  --port "$port" --web-root /opt/orthogait/web > /tmp/orthogait-image-check.out 2>&1 &
run_pid=$!
# Stopping `buildah run` leaves the service running: stop the service itself, the process under
# buildah's chroot helpers, by its PID, then remove the container. The script's status is kept.
descendants() { local c; for c in $(ps -o pid= --ppid "$1"); do echo "$c"; descendants "$c"; done; }
stop_container() {
  local rc=$?
  kill $(descendants "$run_pid") 2> /dev/null || true
  wait "$run_pid" 2> /dev/null || true
  b rm "$ctr" > /dev/null 2>&1 || true
  exit "$rc"
}
trap stop_container EXIT
ready=""
for _ in $(seq 100); do
  ready=$(curl -s --noproxy '*' "http://127.0.0.1:$port/readyz" || true)
  [ -n "$ready" ] && break
  sleep 0.1
done
healthz=$(curl -s --noproxy '*' "http://127.0.0.1:$port/healthz" || true)
page=$(curl -s --noproxy '*' -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/" || true)
uid=$(b run --isolation chroot --user "$user" "$ctr" -- id -u 2> /dev/null || echo "?")
echo "/readyz: $ready; /healthz: $healthz; page: $page; uid in the container: $uid"
head -2 /tmp/orthogait-image-check.out
if [ "$ready" = '{"status":"ready"}' ] && [ "$healthz" = '{"status":"ok"}' ] && [ "$page" = 200 ] && [ "$uid" != 0 ]; then
  echo "PASS"
else
  echo "FAIL"
  exit 1
fi
