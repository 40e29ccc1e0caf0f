#!/usr/bin/env bash
# Lesson 1's anti-aliasing figure (lessons/01-primary-rays/aa-crop.png): the same corner of the
# lesson's scene rendered without and with --aa, side by side, each enlarged with a box filter
# (at a whole-number scale that is nearest-neighbour: every pixel becomes a square block), so
# the stairs along the edges show. Run from anywhere, after the engine is built:
#
#     scripts/figures/aa_crop.sh
#
# RAYSTEP_BUILD names the build folder (default: build). Needs oiiotool (OpenImageIO).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${RAYSTEP_BUILD:-build}
scene=lessons/01-primary-rays/scene.json
out=lessons/01-primary-rays/aa-crop.png

# The crop: the left edge of the red ball, where it meets the sky and the floor's horizon and
# the checker's first lines: curves and slants that a regular pixel grid turns into stairs.
crop=48x36+30+96   # width x height + x + y, in the 320x240 image
scale=7            # each pixel becomes a 7x7 block
gap=8              # white pixels between the two halves

command -v oiiotool >/dev/null || { echo "aa_crop.sh: oiiotool is not installed" >&2; exit 1; }
[ -x "$build/bin/raystep" ] || { echo "aa_crop.sh: build $build/bin/raystep first" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/bin/raystep" render "$scene" -o "$tmp/off.png" --stage primary >/dev/null
"$build/bin/raystep" render "$scene" -o "$tmp/on.png" --stage primary --aa >/dev/null

w=${crop%%x*}
rest=${crop#*x}
h=${rest%%+*}
size="$((w * scale))x$((h * scale))"
# A white canvas with the two enlarged crops pasted side by side, a white gap between them.
# (--paste puts the image below the top of the stack onto the top one; --swap orders them.)
oiiotool "$tmp/off.png" --cut "$crop" --resize:filter=box "$size" \
         --pattern constant:color=1,1,1 "$(( 2 * w * scale + gap ))x$(( h * scale ))" 3 --paste +0+0 \
         "$tmp/on.png" --cut "$crop" --resize:filter=box "$size" --swap --paste "+$(( w * scale + gap ))+0" \
         -d uint8 -o "$tmp/final.png"
mv "$tmp/final.png" "$out"
echo "aa_crop.sh: wrote $out (left: one ray per pixel; right: --aa, four rays per pixel)"
