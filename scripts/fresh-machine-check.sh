#!/usr/bin/env bash
# Proves the README on a fresh Debian 12: builds a minimal system with debootstrap (cached
# between runs), clones the committed HEAD of this repository into it, and runs the
# README's two set-up commands there as root, printing the last lines of each, then imports
# the installed Python module as the README's Python section says. What the
# fresh system lacks is what a new user's machine lacks, so a missing package fails here.
#
# usage (as root, from anywhere in the repository):  scripts/fresh-machine-check.sh
# env:
#   MOG_FRESH_CACHE  where the base system is cached (default /var/tmp/mog-fresh)
#   MOG_FRESH_KEEP=1 reuse the packages installed by the last run (faster, less strict)
#   MOG_FRESH_LINES  lines of each command's output to print (default 12)
set -euo pipefail

log() { echo "fresh-machine-check: $*"; }

[ "$(id -u)" = 0 ] || { log "must run as root (debootstrap and chroot)"; exit 2; }
project=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
cache=${MOG_FRESH_CACHE:-/var/tmp/mog-fresh}
case "$cache" in /|/tmp|/var/tmp|"") log "MOG_FRESH_CACHE must be a folder of its own, not '$cache'"; exit 2;; esac
base=$cache/base
root=$cache/root
lines=${MOG_FRESH_LINES:-12}
logs=$cache/logs

# the README's two set-up commands: the first two sh blocks of its "## Set up" section.
mapfile -t commands < <(awk '
  /^## / { in_setup = ($0 ~ /^## Set up/) }
  in_setup && /^```sh/ { in_block = 1; next }
  in_block && /^```/ { in_block = 0; next }
  in_block && NF { print }
' "$project/README.md" | head -n 2)
if [ ${#commands[@]} -ne 2 ]; then
  log "README.md: its \"## Set up\" section must hold two sh blocks of one command each, found ${#commands[@]}"
  exit 2
fi

if ! command -v debootstrap >/dev/null; then
  log "installing debootstrap"
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends debootstrap >/dev/null
fi
mirror=$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n 1)
[ -n "$mirror" ] || mirror=$(awk '/^deb /{print $2; exit}' /etc/apt/sources.list 2>/dev/null)
[ -n "$mirror" ] || mirror=http://deb.debian.org/debian

# mounts of a running system, undone on every way out.
mounted=()
unmount_all() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  mounted=()
}
trap unmount_all EXIT
mount_in() {  # mount_in TARGET ARGS...
  mkdir -p "$1"
  mount "${@:2}" "$1"
  mounted+=("$1")
}
if grep -q " $root/" /proc/mounts; then
  log "something is still mounted under $root; unmounting it"
  grep " $root/" /proc/mounts | awk '{print $2}' | sort -r | xargs -r -n1 umount -l
fi

mkdir -p "$cache" "$logs"
if [ ! -f "$base/.ready" ]; then
  rm -rf "$base"
  log "building a minimal Debian 12 in $base (once; a few minutes)"
  debootstrap --variant=minbase --include=git,ca-certificates bookworm "$base" "$mirror" >"$logs/debootstrap.log" 2>&1 ||
    { tail -n 20 "$logs/debootstrap.log"; log "debootstrap failed"; exit 1; }
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    cp /etc/apt/sources.list.d/debian.sources "$base/etc/apt/sources.list.d/"
    rm -f "$base/etc/apt/sources.list"
  fi
  touch "$base/.ready"
fi
if [ "${MOG_FRESH_KEEP:-0}" != 1 ] || [ ! -d "$root" ]; then
  rm -rf "$root"
  cp -a "$base" "$root"
fi
cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true

rm -rf "$root/srv/project"
git clone -q "$project" "$root/srv/project"
log "testing commit $(git -C "$root/srv/project" rev-parse --short HEAD) on a fresh Debian 12 ($root)"

mount_in "$root/proc" -t proc proc
mount_in "$root/sys" -t sysfs sysfs
mount_in "$root/dev" --bind /dev
mount_in "$root/dev/pts" -t devpts devpts
mount_in "$root/dev/shm" -t tmpfs tmpfs

rc=0
n=0
for cmd in "${commands[@]}"; do
  n=$((n + 1))
  echo "== $cmd"
  start=$(date +%s)
  set +e
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 TERM=dumb /bin/bash -c "cd /srv/project && $cmd" >"$logs/command$n.log" 2>&1
  rc=$?
  set -e
  tail -n "$lines" "$logs/command$n.log"
  echo "== exit code $rc after $(( $(date +%s) - start )) s (whole output: $logs/command$n.log)"
  [ $rc -eq 0 ] || break
done
if [ $rc -eq 0 ]; then
  # what the README's Python section promises after the first command: Debian's python3
  # imports the installed module from anywhere.
  check='import mog; s = mog.Scene.default(); print("python: mog from", mog.__file__, "plans", len(s), "objects:", mog.plan(s).found)'
  echo "== python3 -c 'import mog ...' (outside the clone)"
  set +e
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 TERM=dumb /bin/bash -c "cd / && python3 -c '$check'" 2>&1 | tail -n "$lines"
  rc=${PIPESTATUS[0]}
  set -e
  echo "== exit code $rc"
fi
unmount_all
if [ $rc -eq 0 ]; then
  log "both README commands passed on a fresh Debian 12"
else
  log "FAILED: a README command exited with $rc on a fresh Debian 12"
fi
exit $rc
