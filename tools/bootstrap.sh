#!/usr/bin/env bash
# Installs what the project needs on Debian 12 and says what was already there.
# Idempotent: a second call only checks. Needs root (or sudo) for what is missing.
#   - Debian packages: LIGGGHTS, OpenFOAM, Open MPI, CMake, GoogleTest, plotting for /usr/bin/python3
#   - OpenFOAM's headers, which Debian does not package: unpacked from Debian's *source*
#     package into $SOILCFD_FOAM_SRC (default /opt/soilcfd/openfoam-1912-src)
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
FOAM_SRC=${SOILCFD_FOAM_SRC:-/opt/soilcfd/openfoam-1912-src}
APT_DIR=${SOILCFD_APT_DIR:-/etc/apt}     # another folder only to try this on a copy
PACKAGES=(liggghts libliggghts-dev openfoam libopenfoam libopenmpi-dev openmpi-bin
          cmake g++ make libgtest-dev python3-matplotlib python3-numpy python3-scipy dpkg-dev)

say() { echo "[bootstrap] $*"; }
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"

# add_deb_src: the source-package entries apt-get source needs, taken from this machine's
# own deb lines for the Debian release (the same archive or local mirror: tools/apt_src.py),
# into one file of ours, so that removing it undoes it. A second call changes nothing.
add_deb_src() {
  local file="$APT_DIR/sources.list.d/soilcfd-src.sources" entries
  entries=$(/usr/bin/python3 "$here/apt_src.py" "$APT_DIR" soilcfd-src.sources) || exit 1
  if [ -z "$entries" ]; then
    say "deb-src entries: already in the apt sources"
  elif [ -f "$file" ] && [ "$(cat "$file")" = "$entries" ]; then
    say "deb-src entries: already in $file"
  else
    printf '%s\n' "$entries" | $SUDO tee "$file" >/dev/null
    say "added deb-src entries to $file (remove that file to undo):"
    sed '/./s/^/[bootstrap]   /' "$file"
    [ "$APT_DIR" != /etc/apt ] || $SUDO apt-get update -q
  fi
}

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  say "Debian packages: all ${#PACKAGES[@]} already installed"
else
  say "installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# OpenFOAM headers: the marker file is written last, so a half-done unpack is redone.
if [ -f "$FOAM_SRC/.complete" ]; then
  say "OpenFOAM headers: already in $FOAM_SRC"
else
  say "OpenFOAM headers: fetching Debian's source package openfoam into $FOAM_SRC"
  add_deb_src
  [ "$APT_DIR" = /etc/apt ] || { say "SOILCFD_APT_DIR=$APT_DIR: stopping before apt-get source"; exit 0; }
  work=$(mktemp -d)
  (cd "$work" && apt-get source --download-only -q openfoam >/dev/null)
  orig=$(ls "$work"/openfoam_*.orig.tar.* | head -n1)
  $SUDO mkdir -p "$FOAM_SRC"
  # Only src/ and wmake/ are needed (the headers and the lnInclude tool).
  $SUDO tar -xf "$orig" -C "$FOAM_SRC" --strip-components=1 --wildcards '*/src/*' '*/wmake/*' '*/etc/*'
  for lib in OpenFOAM OSspecific/POSIX finiteVolume meshTools; do
    $SUDO env WM_PROJECT_DIR="$FOAM_SRC" "$FOAM_SRC/wmake/wmakeLnInclude" -u "$FOAM_SRC/src/$lib" >/dev/null
  done
  $SUDO touch "$FOAM_SRC/.complete"
  rm -rf "$work"
  say "OpenFOAM headers: ready in $FOAM_SRC"
fi
