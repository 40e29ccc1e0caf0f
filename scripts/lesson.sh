#!/usr/bin/env bash
# The student's one command: ./scripts/lesson.sh NN
#
#   1. builds your lessons (lessons/01-*/student.cpp ... lessons/NN-*/student.cpp), each on its own;
#      a compile error in lesson NN stops here and shows the compiler's message;
#   2. runs lesson NN's checks and prints every failure in full;
#   3. renders the lesson's scene with your code to out/lesson-NN-yours.png, compares it with the
#      engine's (out/lesson-NN-engine.png) and writes out/lesson-NN-diff.png where they differ;
#   4. traces the worst pixel with both and prints the first ray, and the first field of it, where
#      your ray tree leaves the engine's, with the raystep-inspect command that shows both.
#
# Exit code: 0 when the checks pass and the pictures are equal; 77 when something is not written
# yet and nothing is wrong; 1 otherwise. Options: --build-dir DIR (default build), --out DIR
# (default out), --quiet-build.
set -uo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: ./scripts/lesson.sh NN [--build-dir DIR] [--out DIR]   (NN: 01 to 07)" >&2; exit 2; }
[ $# -ge 1 ] || usage
lesson="$1"; shift
case "$lesson" in [1-7]) lesson="0$lesson" ;; 0[1-7]) ;; *) usage ;; esac
build=build
out=out
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) usage ;;
  esac
done

stages=(none primary frames reflection refraction shading shadows hierarchies)
stage="${stages[10#$lesson]}"
folder=$(ls -d lessons/"$lesson"-* | head -1)
scene="$folder/scene.json"
start=$(date +%s%N)
mkdir -p "$out"

# One build at a time in a build folder (the test suite may run several lessons at once).
lock="$build/.lesson-build.lock"
build_targets() { flock "$lock" cmake --build "$build" --target "$@"; }

if [ ! -f "$build/build.ninja" ]; then
  echo "lesson $lesson: configuring the build in $build/ (once)"
  cmake --preset default >/dev/null || exit 1
fi

# Step 1: the programs and every lesson's plug-in up to this one, in one build that goes on past
# failures (-k 0), so that one lesson's mistake stops only that lesson. The plug-ins are removed
# first: a plug-in of code that no longer compiles must never run.
targets=(raystep raystep-student)
for k in $(seq 1 "$((10#$lesson))"); do
  k=$(printf "%02d" "$k")
  rm -f "$build/lessons/libstudent-$k.so"
  targets+=("student-$k")
done
log=$(build_targets "${targets[@]}" -- -k 0 2>&1)
if [ ! -x "$build/bin/raystep-student" ] || [ ! -x "$build/bin/raystep" ] ||
   echo "$log" | grep -Eq '^FAILED: (cli/|engine/|student/CMakeFiles/raystep-student)'; then
  echo "$log" | tail -30
  echo "lesson $lesson: the engine itself did not build (this is not your code: see above)"
  exit 1
fi
plug_ins=()
for k in $(seq 1 "$((10#$lesson))"); do
  k=$(printf "%02d" "$k")
  module="$build/lessons/libstudent-$k.so"
  if [ -f "$module" ]; then
    plug_ins+=(--plug-in "$module")
  elif [ "$k" = "$lesson" ]; then
    echo "lesson $lesson: your code does not compile. The compiler says:"
    echo
    # The compiler's own lines about the lessons' files, without the build tool's.
    echo "$log" | grep -v '^\[[0-9]*/[0-9]*\]' | grep -v '^ninja: ' | grep -v '^FAILED: ' | grep -v '^/usr/bin/' |
      sed -n '1,60p'
    exit 1
  else
    echo "lesson $lesson: warning: lessons/$k-*/student.cpp does not compile; the engine's own functions stand in for lesson $k (./scripts/lesson.sh $k shows why)"
  fi
done
student=("$build/bin/raystep-student" "${plug_ins[@]}")
inspect="$build/bin/raystep-inspect"
case "$build" in /*) ;; *) inspect="./$inspect" ;; esac  # a command to copy as it stands

# Step 2: the checks.
echo
"${student[@]}" check "$lesson" 2>&1
check=$?

# Step 3: your picture and the engine's (the engine's is made again only when the engine or the
# scene changed).
echo
yours="$out/lesson-$lesson-yours"
engine="$out/lesson-$lesson-engine"
rm -f "$yours.exr"
if ! "${student[@]}" render "$scene" --stage "$stage" -o "$yours.exr" -q >/dev/null 2>"$yours.log"; then
  if [ -f "$yours.exr" ]; then
    # The picture is there, with impossible values in it: say so, and compare it all the same.
    grep -v '^raystep-student: ' "$yours.log" | sed 's/^error: /your picture: /'
  else
    cat "$yours.log"
    echo "lesson $lesson: your code could not render the scene (see above)"
    exit 1
  fi
fi
if [ ! -f "$engine.exr" ] || [ "$build/bin/raystep" -nt "$engine.exr" ] || [ "$scene" -nt "$engine.exr" ]; then
  "$build/bin/raystep" render "$scene" --stage "$stage" -o "$engine.exr" -q >/dev/null || exit 1
fi
comparison=$("$build/bin/raystep-student" compare-images "$yours.exr" "$engine.exr" --tolerance 1e-6 \
  --diff "$out/lesson-$lesson-diff.png" --yours-png "$yours.png" --engine-png "$engine.png")
same=$?
echo "$comparison" | grep -v '^worst pixel'
echo "your picture: $yours.png   the engine's: $engine.png"
[ $same -ne 0 ] && echo "where they differ (red): $out/lesson-$lesson-diff.png"

# Step 4: the first ray where the trees part: at the worst pixel, or, when the pictures agree, at
# the pixel the lesson's README traces (a wrong bounding sphere in lesson 7 changes the sphere
# tests, not the picture).
pixel=$(echo "$comparison" | sed -n 's/^worst pixel: //p')
if [ -z "$pixel" ]; then
  pixel=$(grep -o -- '--pixel [0-9]*,[0-9]*' "$folder/README.md" | head -1 | cut -d' ' -f2)
  [ -n "$pixel" ] || pixel=160,120
fi
echo
if "${student[@]}" trace "$scene" --stage "$stage" --pixel "$pixel" -o "$yours-pixel.json" >/dev/null 2>&1 &&
   "$build/bin/raystep" trace "$scene" --stage "$stage" --pixel "$pixel" -o "$engine-pixel.json" >/dev/null 2>&1; then
  if "$build/bin/raystep-student" compare-trees "$yours-pixel.json" "$engine-pixel.json" | sed "s/^ray trees/pixel $pixel: ray trees/"; then
    trees=0
  else
    trees=1
    echo "see both trees in 3-D:"
    echo "  xvfb-run -a $inspect $engine-pixel.json --compare $yours-pixel.json --screenshot $out/lesson-$lesson-trees.png"
    echo "  $inspect $engine-pixel.json --compare $yours-pixel.json     (with a display)"
  fi
else
  echo "pixel $pixel: tracing it failed"
  trees=1
fi

tenths=$((($(date +%s%N) - start) / 100000000))
echo
echo "lesson $lesson: done in $((tenths / 10)).$((tenths % 10)) s"
if [ $check -eq 1 ] || [ $same -ne 0 ] || [ $trees -ne 0 ]; then exit 1; fi
[ $check -eq 77 ] && exit 77
exit 0
