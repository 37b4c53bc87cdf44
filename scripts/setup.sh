#!/usr/bin/env bash
# One-time set-up for riemannsph on Debian 12: system packages, LAMMPS 4Feb2025
# (Debian source package, built as a shared library with PLUGIN and SPH), and a
# Python virtual environment. Everything slow is cached outside the clone and
# redone only when missing.
#
#   RSPH_CACHE         cache directory            (default ~/.cache/riemannsph)
#   LAMMPS_SOURCE_DIR  use this LAMMPS tree (the directory holding src/, cmake/, python/)
#   LAMMPS_BUILD_DIR   use this existing LAMMPS build (must hold liblammps.so and lmp)
#   RSPH_VENV          virtual environment         (default $RSPH_CACHE/venv)
set -euo pipefail

LAMMPS_DEBVER="20250204+dfsg.1"
LAMMPS_DEBREV="${LAMMPS_DEBVER}-2"
RSPH_CACHE="${RSPH_CACHE:-$HOME/.cache/riemannsph}"
RSPH_VENV="${RSPH_VENV:-$RSPH_CACHE/venv}"
mkdir -p "$RSPH_CACHE"
log() { printf '[setup] %s\n' "$*"; }

# --- 1. Debian packages ----------------------------------------------------------
PKGS="build-essential cmake ninja-build libopenmpi-dev openmpi-bin libeigen3-dev
      googletest libgtest-dev libyaml-dev python3-venv python3-dev xz-utils dpkg-dev"
missing=""
for p in $PKGS; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  log "installing Debian packages:$missing"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing >/dev/null
fi

# --- 2. LAMMPS source --------------------------------------------------------------
if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
  LAMMPS_SOURCE_DIR="$RSPH_CACHE/lammps-4Feb2025"
  if [ ! -f "$LAMMPS_SOURCE_DIR/src/version.h" ]; then
    log "fetching LAMMPS source package lammps=$LAMMPS_DEBREV"
    SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
    # A deb-src entry for trixie built from this machine's own Debian entry
    # (same URIs and signing key): no host is named here.
    srcfile=/etc/apt/sources.list.d/riemannsph-lammps-src.sources
    if [ ! -f "$srcfile" ]; then
      base=/etc/apt/sources.list.d/debian.sources
      uris=$(awk '/^URIs:/{print $2; exit}' "$base")
      key=$(awk '/^Signed-By:/{print $2; exit}' "$base")
      [ -n "$uris" ] || { echo "cannot read the Debian URIs from $base" >&2; exit 1; }
      printf 'Types: deb-src\nURIs: %s\nSuites: trixie\nComponents: main\nSigned-By: %s\n' \
        "$uris" "$key" | $SUDO tee "$srcfile" >/dev/null
    fi
    $SUDO apt-get update -qq
    dl="$RSPH_CACHE/dl"; mkdir -p "$dl"
    tarball="lammps_${LAMMPS_DEBVER}.orig.tar.xz"
    # apt-get source exits 100 when the mirror lacks the .dsc: judge by the checksum.
    (cd "$dl" && apt-get source --download-only "lammps=$LAMMPS_DEBREV" >/dev/null 2>&1) || true
    want=$(apt-cache showsrc lammps | awk -v f="$tarball" -v v="$LAMMPS_DEBREV" '
      /^Package:/{ok=0} $1=="Version:"{ok=($2==v)}
      /^Checksums-Sha256:/{s=1; next} /^[A-Z]/{s=0} ok && s && $3==f {print $1; exit}')
    have=$(sha256sum "$dl/$tarball" 2>/dev/null | awk '{print $1}')
    if [ -z "$want" ] || [ "$want" != "$have" ]; then
      echo "LAMMPS source tarball missing or checksum mismatch (want '$want', have '$have')" >&2
      exit 1
    fi
    log "unpacking $tarball"
    tmp="$RSPH_CACHE/unpack.$$"; mkdir -p "$tmp"
    tar -xJf "$dl/$tarball" -C "$tmp"
    rm -rf "$LAMMPS_SOURCE_DIR"; mv "$tmp"/lammps-* "$LAMMPS_SOURCE_DIR"; rm -rf "$tmp"
  fi
fi

# --- 3. LAMMPS build (shared library, PLUGIN + SPH) ------------------------------
if [ -z "${LAMMPS_BUILD_DIR:-}" ]; then
  LAMMPS_BUILD_DIR="$RSPH_CACHE/lammps-build-4Feb2025-plugin-sph"
  if [ ! -f "$LAMMPS_BUILD_DIR/liblammps.so" ] || [ ! -x "$LAMMPS_BUILD_DIR/lmp" ]; then
    log "building LAMMPS (about 9 minutes on 2 cores)"
    cmake -S "$LAMMPS_SOURCE_DIR/cmake" -B "$LAMMPS_BUILD_DIR" -G Ninja \
      -D CMAKE_BUILD_TYPE=Release -D BUILD_SHARED_LIBS=on -D BUILD_MPI=on -D BUILD_OMP=on \
      -D PKG_PLUGIN=on -D PKG_SPH=on -D LAMMPS_SIZES=smallbig -D WITH_JPEG=off -D WITH_PNG=off \
      -D WITH_FFMPEG=off -D WITH_GZIP=on -D BUILD_TOOLS=off >"$RSPH_CACHE/lammps-cmake.log" 2>&1 \
      || { tail -30 "$RSPH_CACHE/lammps-cmake.log"; exit 1; }
    cmake --build "$LAMMPS_BUILD_DIR" -j "$(nproc)" >"$RSPH_CACHE/lammps-build.log" 2>&1 \
      || { tail -30 "$RSPH_CACHE/lammps-build.log"; exit 1; }
  fi
fi
[ -f "$LAMMPS_BUILD_DIR/liblammps.so" ] || { echo "no liblammps.so in $LAMMPS_BUILD_DIR" >&2; exit 1; }

# --- 4. Python environment ---------------------------------------------------------
if [ ! -x "$RSPH_VENV/bin/python" ] || ! "$RSPH_VENV/bin/python" -c 'import numpy, scipy, mpi4py, MDAnalysis, matplotlib, pytest, tqdm, trimesh, rtree, lammps' 2>/dev/null; then
  log "making the Python environment in $RSPH_VENV"
  python3 -m venv "$RSPH_VENV"
  "$RSPH_VENV/bin/pip" install -q --upgrade pip
  "$RSPH_VENV/bin/pip" install -q numpy scipy mpi4py MDAnalysis matplotlib pytest tqdm trimesh rtree
  pysrc="$RSPH_CACHE/pylammps-src"; rm -rf "$pysrc"; cp -r "$LAMMPS_SOURCE_DIR/python" "$pysrc"
  LAMMPS_VERSION_FILE="$LAMMPS_SOURCE_DIR/src/version.h" "$RSPH_VENV/bin/pip" install -q "$pysrc"
fi

# --- 5. Record where things are for the Makefile ----------------------------------
cat > "$RSPH_CACHE/env.mk" <<EOM
LAMMPS_SOURCE_DIR := $LAMMPS_SOURCE_DIR
LAMMPS_BUILD_DIR := $LAMMPS_BUILD_DIR
RSPH_VENV := $RSPH_VENV
EOM
log "LAMMPS source: $LAMMPS_SOURCE_DIR"
log "LAMMPS build:  $LAMMPS_BUILD_DIR"
log "Python venv:   $RSPH_VENV"
