#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and renders the showcase.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
mkdir -p out
./build/bin/raystep render scenes/showcase.json -o out/showcase.png >/dev/null
echo "showcase image: $(pwd)/out/showcase.png"
# The prism: dispersion, white light fanned into colours (lesson 4, going further).
./build/bin/raystep render scenes/prism.json -o out/prism.png >/dev/null
echo "prism image:    $(pwd)/out/prism.png"
