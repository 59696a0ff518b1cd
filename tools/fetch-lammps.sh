#!/usr/bin/env bash
# Fetch the pinned LAMMPS source (Debian source package lammps 20250204+dfsg.1-2,
# LAMMPS 4Feb2025) with apt only, verify its SHA256, unpack it into the cache
# and apply tools/patches/*.patch (fixes of LAMMPS bugs that MEMBRANE's users
# meet; each patch says why).  The marker file holds the tarball's and the
# patches' hashes: a changed patch set unpacks the source again, and
# tools/lammps-build.sh puts the marker into its build key.
# Prints the unpacked source directory on stdout.  Never touches the system's
# apt sources: a private sources file and lists directory live in the cache.
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
CACHE=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}
VERSION=20250204+dfsg.1-2
TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
SRCDIR=$CACHE/lammps-4Feb2025
mkdir -p "$CACHE/apt/lists/partial" "$CACHE/dl" "$CACHE/locks"
PATCHES=$(ls "$HERE"/tools/patches/*.patch 2>/dev/null | LC_ALL=C sort || true)
PHASH=$( (echo none; for p in $PATCHES; do cat "$p"; done) | sha256sum | cut -c1-12)
MARK="$SHA256 patches-$PHASH"

# one fetch at a time (CMake configures of several build dirs)
exec 8> "$CACHE/locks/fetch-lammps.lock"
flock 8
if [ "$(cat "$SRCDIR/.membrane-verified" 2>/dev/null)" = "$MARK" ]; then echo "$SRCDIR"; exit 0; fi

verify() { echo "$SHA256  $CACHE/dl/$TARBALL" | sha256sum --check --status; }

if [ ! -f "$CACHE/dl/$TARBALL" ] || ! verify; then
  rm -f "$CACHE/dl/$TARBALL"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main" \
    > "$CACHE/apt/sources.list"
  APTOPT=(-o "Dir::Etc::sourcelist=$CACHE/apt/sources.list" -o "Dir::Etc::sourceparts=-"
          -o "Dir::State::Lists=$CACHE/apt/lists" -o "APT::Sandbox::User=root")
  echo "fetch-lammps: downloading Debian source package lammps=$VERSION with apt" >&2
  apt-get "${APTOPT[@]}" -q update >&2 \
    || { echo "fetch-lammps: ERROR: apt-get update for the private deb-src list failed" >&2; exit 1; }
  (cd "$CACHE/dl" && apt-get "${APTOPT[@]}" -q source --download-only --tar-only "lammps=$VERSION" >&2) \
    || { echo "fetch-lammps: ERROR: apt-get source lammps=$VERSION failed" >&2; exit 1; }
  [ -f "$CACHE/dl/$TARBALL" ] || { echo "fetch-lammps: ERROR: $TARBALL missing after download" >&2; exit 1; }
  if ! verify; then
    echo "fetch-lammps: ERROR: SHA256 of $TARBALL is $(sha256sum "$CACHE/dl/$TARBALL" | cut -d' ' -f1), expected $SHA256" >&2
    exit 1
  fi
fi
echo "fetch-lammps: $TARBALL verified (sha256 $SHA256)" >&2
rm -rf "$SRCDIR.tmp" && mkdir -p "$SRCDIR.tmp"
tar -xJf "$CACHE/dl/$TARBALL" -C "$SRCDIR.tmp" --strip-components=1
for p in $PATCHES; do
  patch -p1 --forward --batch --quiet -d "$SRCDIR.tmp" < "$p" >&2 \
    || { echo "fetch-lammps: ERROR: patch $p does not apply to $TARBALL" >&2; exit 1; }
  echo "fetch-lammps: applied $(basename "$p")" >&2
done
rm -rf "$SRCDIR" && mv "$SRCDIR.tmp" "$SRCDIR"
echo "$MARK" > "$SRCDIR/.membrane-verified"
echo "$SRCDIR"
