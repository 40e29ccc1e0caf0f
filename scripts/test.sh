#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
# Inspector tests need an X display; Debian's VTK has no off-screen backend, so the whole
# suite runs under a virtual one.
xvfb-run -a ctest --preset default -j2
