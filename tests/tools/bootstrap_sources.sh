#!/usr/bin/env bash
# The bootstrap's deb-src entries come from the machine's own deb lines (deb822 and
# one-line files, a local mirror), name no host of their own, go to one file that says how
# to undo it, and a second call changes nothing. Runs the bootstrap on copies of an apt
# folder (SOILCFD_APT_DIR), never on this machine's.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
passed=0; failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }

# apt_folder NAME: an empty apt folder (with an os-release of Debian 12 next to it)
apt_folder() { mkdir -p "$work/$1/apt/sources.list.d"; echo 'VERSION_CODENAME=bookworm' > "$work/$1/os-release"; echo "$work/$1/apt"; }
# bootstrap APT_DIR: the bootstrap up to its deb-src step (headers "missing")
bootstrap() { SOILCFD_APT_DIR=$1 SOILCFD_FOAM_SRC="$work/no-headers" bash "$root/tools/bootstrap.sh" 2>&1; }
src() { cat "$1/sources.list.d/soilcfd-src.sources" 2>/dev/null; }

# 1. deb822 behind a local mirror, a third-party repository and a disabled entry
a=$(apt_folder deb822)
cat > "$a/sources.list.d/debian.sources" <<'S'
Types: deb
# a comment inside the stanza
URIs: http://mirror.example.lan/debian
Suites: bookworm bookworm-updates
Components: main contrib
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://mirror.example.lan/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://mirror.example.lan/old
Suites: bookworm
Components: main
Enabled: no
S
printf 'Types: deb\nURIs: https://deb.nodesource.com/node_20.x\nSuites: nodistro\nComponents: main\n' > "$a/sources.list.d/nodesource.sources"
echo "deb http://ignored.example.lan/debian bookworm main" > "$a/sources.list.d/other.list.disabled"
out=$(bootstrap "$a"); s=$(src "$a")
if echo "$out" | grep -qF "added deb-src entries to $a/sources.list.d/soilcfd-src.sources (remove that file to undo)" \
   && echo "$s" | grep -qx 'URIs: http://mirror.example.lan/debian' && echo "$s" | grep -qx 'Suites: bookworm bookworm-updates' \
   && echo "$s" | grep -qx 'Components: main contrib' && echo "$s" | grep -qx 'URIs: http://mirror.example.lan/debian-security' \
   && [ "$(grep -c '^Types: deb-src$' <<< "$s")" = 2 ] && ! grep -qE 'deb\.debian\.org|nodesource|old|ignored' <<< "$s"; then
  ok "deb822 behind a mirror: the mirror's release suites, signed-by kept, third-party and disabled entries left out"
else fail "deb822 behind a mirror:"$'\n'"$out"$'\n'"$s"; fi

# 2. the same call again: nothing changes
before=$(src "$a"); out=$(bootstrap "$a")
if [ "$(src "$a")" = "$before" ] && echo "$out" | grep -qF "deb-src entries: already in $a/sources.list.d/soilcfd-src.sources"; then
  ok "second call: file unchanged, says it is already there"
else fail "second call:"$'\n'"$out"; fi

# 3. one-line sources.list with options and a commented deb-src line (Debian's default)
b=$(apt_folder oneline)
cat > "$b/sources.list" <<'S'
deb [arch=amd64 signed-by=/etc/apt/keyrings/mirror.gpg] http://10.0.0.5/debian/ bookworm main non-free-firmware
# deb-src http://10.0.0.5/debian/ bookworm main
deb http://10.0.0.5/debian-security bookworm-security main # trailing comment
deb https://packages.example.com/apt cloud-sdk-bookworm main
S
out=$(bootstrap "$b"); s=$(src "$b")
if echo "$s" | grep -qx 'URIs: http://10.0.0.5/debian/' && echo "$s" | grep -qx 'Signed-By: /etc/apt/keyrings/mirror.gpg' \
   && echo "$s" | grep -qx 'Components: main non-free-firmware' && echo "$s" | grep -qx 'Suites: bookworm-security' \
   && ! grep -q 'packages.example.com' <<< "$s"; then
  ok "one-line format: options and URI kept, commented deb-src not counted, third-party suite left out"
else fail "one-line format:"$'\n'"$out"$'\n'"$s"; fi

# 4. deb-src already enabled by the machine's own files: nothing written
c=$(apt_folder present)
printf 'deb http://m.lan/debian bookworm main\ndeb-src http://m.lan/debian bookworm main\n' > "$c/sources.list"
out=$(bootstrap "$c")
if [ ! -e "$c/sources.list.d/soilcfd-src.sources" ] && echo "$out" | grep -qF "deb-src entries: already in the apt sources"; then
  ok "deb-src already there: nothing written"
else fail "deb-src already there:"$'\n'"$out"; fi

# 5. no deb entry for the release: a clear error, nothing written
d=$(apt_folder none)
echo "deb http://m.lan/debian bullseye main" > "$d/sources.list"
if out=$(bootstrap "$d"); then fail "no release entry: exit 0"
elif [ ! -e "$d/sources.list.d/soilcfd-src.sources" ] && echo "$out" | grep -qF "no 'deb' entry for Debian bookworm"; then
  ok "no deb entry for bookworm: $(echo "$out" | tail -1 | cut -c1-110)..."
else fail "no release entry:"$'\n'"$out"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
