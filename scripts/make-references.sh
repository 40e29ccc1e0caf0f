#!/usr/bin/env bash
# Regenerates every lesson's reference image with the engine as it is now, using the lesson's
# own stage. References are never drawn by hand; run this after a change that is meant to
# change what a lesson shows, and commit the images with the change.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/bin/raystep
render() {  # folder stage [extra options]
  local folder=$1 stage=$2; shift 2
  "$bin" render "lessons/$folder/scene.json" -o "lessons/$folder/reference.png" --stage "$stage" -q "$@" >/dev/null
  echo "lessons/$folder/reference.png"
}
render 01-primary-rays primary
render 02-local-frames frames
render 03-reflection reflection
render 04-refraction refraction
render 05-shading shading
render 06-shadows shadows
render 07-hierarchies hierarchies

# The inspector screenshot of each lesson's traced pixel (section 5): the README's own trace
# and raystep-inspect commands, with the picture written into the lesson's folder.
mkdir -p out
for readme in lessons/*/README.md; do
  folder=$(dirname "$readme")
  trace=$(grep -m1 '^\./build/bin/raystep trace ' "$readme" || true)
  inspect=$(grep -m1 '^xvfb-run -a \./build/bin/raystep-inspect ' "$readme" || true)
  [ -n "$trace" ] && [ -n "$inspect" ] || continue
  eval "$trace" >/dev/null 2>&1
  eval "${inspect% --screenshot *} --screenshot $folder/inspector.png" >/dev/null
  echo "$folder/inspector.png"
done

# The inspector's close-ups (docs/inspector.md; lesson 4 shows the first): --focus frames one ray
# and its subtree in the part of the window the overlays leave free.
./build/bin/raystep trace lessons/04-refraction/scene.json --pixel 196,110 --stage refraction -o out/lesson-04-pixel.json >/dev/null 2>&1
xvfb-run -a ./build/bin/raystep-inspect out/lesson-04-pixel.json --focus 2 --view side --size 960x600 --screenshot docs/images/inspector-closeup-tir.png >/dev/null
echo "docs/images/inspector-closeup-tir.png"
./build/bin/raystep trace scenes/showcase.json --pixel 672,360 --stage hierarchies -o out/glass.json >/dev/null 2>&1
xvfb-run -a ./build/bin/raystep-inspect out/glass.json --focus 2 --spheres none --opacity 0.15 --hide legend --size 960x600 --screenshot docs/images/inspector-closeup-glass.png >/dev/null
echo "docs/images/inspector-closeup-glass.png"

# The live window (docs/live.md): the command the page gives, lesson 5's spot cone over the image.
xvfb-run -a ./build/bin/raystep-inspect --live lessons/05-shading/scene.json --size 960x720 --press l --press N --press minus --press minus --screenshot docs/images/live-lesson5.png >/dev/null
echo "docs/images/live-lesson5.png"

# The picture of each lesson's classic mistake (section 4): the README's own raystep-student
# render command, with the picture written into the lesson's folder.
for readme in lessons/*/README.md; do
  folder=$(dirname "$readme")
  mistake=$(grep -m1 '^\./build/bin/raystep-student .* render .*-o out/lesson-[0-9]*-mistake\.png' "$readme" || true)
  [ -n "$mistake" ] || continue
  eval "$(echo "$mistake" | sed "s| -o out/lesson-[0-9]*-mistake\.png| -o $folder/mistake.png|") -q" >/dev/null 2>&1 || true
  echo "$folder/mistake.png"
done

# The lessons' figures, each drawn by its script.
scripts/figures/aa_crop.sh >/dev/null && echo "lessons/01-primary-rays/aa-crop.png"
gnuplot scripts/figures/triangle_frame.gp && echo "lessons/02-local-frames/triangle-frame.png"
gnuplot scripts/figures/fresnel.gp && echo "lessons/04-refraction/fresnel.png"
