#!/usr/bin/env bash
# The whole test suite: installs what is missing (Debian packages, OpenFOAM headers),
# builds, and runs the unit and coupled integration tests under CTest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/build.sh"
source "$root/tools/foam-env.sh"
cd "$root/build"
ctest --output-on-failure "$@"
