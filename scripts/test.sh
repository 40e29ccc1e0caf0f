#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
# Inspector tests need an X display; Debian's VTK has no off-screen backend, so the whole
# suite runs under a virtual one. -noreset: an X server resets itself whenever its last client
# leaves, and a test that connects just then is refused ("DISPLAY is unusable"); with hundreds
# of windowed tests coming and going, that happened once in a CI run.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --preset default -j2
