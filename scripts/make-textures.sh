#!/usr/bin/env bash
# Regenerates the project's own textures (scenes/textures/) with OpenImageIO's oiiotool.
# They are committed, so this only needs running when one is changed.
set -euo pipefail
cd "$(dirname "$0")/.."
out=scenes/textures
mkdir -p "$out"
# 16 x 16 checks over 512 x 512 texels: fine enough to alias at a distance (lesson 5).
oiiotool --pattern checker:width=32:height=32:color1=0.9,0.9,0.85:color2=0.15,0.2,0.3 512x512 3 \
  -d uint8 -o "$out/checker.png"
echo "wrote $out/checker.png"
