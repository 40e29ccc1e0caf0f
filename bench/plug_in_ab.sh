#!/usr/bin/env bash
# Is raystep slower for having plug-in points? An A/B of whole renders: raystep built from a
# revision before the plug-in points existed (BASE) against this checkout's, the same scenes, one
# thread, alternating runs, the best of N of each. Writes bench/results/plug_in_ab.csv.
#   bench/plug_in_ab.sh [BASE] [N]     (BASE defaults to 1588087, the last commit before them)
# Builds BASE's raystep once into /tmp/raystep-ab-BASE (a few minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:-1588087}
repeats=${2:-7}
build=${RAYSTEP_BUILD:-build}
results=bench/results
mkdir -p "$results"
tree=/tmp/raystep-ab-$base
if [ ! -x "$tree/build/bin/raystep" ]; then
  rm -rf "$tree"
  git worktree add --detach "$tree" "$base" >/dev/null
  (cd "$tree" && cmake --preset default -DRAYSTEP_BUILD_TESTS=OFF -DRAYSTEP_BUILD_INSPECTOR=OFF \
     -DRAYSTEP_BUILD_BENCH=OFF >/dev/null && cmake --build build --target raystep >/dev/null)
fi
cmake --build "$build" --target raystep >/dev/null
before="$tree/build/bin/raystep"
after="$build/bin/raystep"
# The lessons' scenes at 960x720 (9 times their pixels), so that a render lasts long enough for
# the summary's hundredths of a second; one scene per accelerator and triangle test.
scenes=("scenes/showcase.json shadows" "lessons/01-primary-rays/scene.json primary --width 960 --height 720"
        "lessons/02-local-frames/scene.json frames --width 960 --height 720"
        "lessons/04-refraction/scene.json refraction --width 960 --height 720"
        "lessons/07-hierarchies/scene.json hierarchies --width 960 --height 720")
seconds() {  # the render's own time, from the summary line ("... in 0.123 s ...")
  local program=$1 scene=$2 stage=$3; shift 3
  "$program" render "$scene" --stage "$stage" --threads 1 "$@" -o /tmp/raystep-ab.exr 2>&1 >/dev/null |
    sed -n 's/.* in \([0-9.]*\) s.*/\1/p' | head -1
}
echo "scene,stage,before_s,after_s,after_over_before" > "$results/plug_in_ab.csv"
echo "raystep before ($base) and after the plug-in points: best of $repeats renders, 1 thread, load $(cut -d' ' -f1 /proc/loadavg)"
for entry in "${scenes[@]}"; do
  read -r scene stage size <<<"$entry"
  read -ra size <<<"${size:-}"
  best_before=999; best_after=999
  for _ in $(seq "$repeats"); do
    b=$(seconds "$before" "$scene" "$stage" "${size[@]}"); a=$(seconds "$after" "$scene" "$stage" "${size[@]}")
    best_before=$(python3 -c "print(min($best_before, $b))"); best_after=$(python3 -c "print(min($best_after, $a))")
  done
  ratio=$(python3 -c "print(round($best_after / $best_before, 3))")
  printf "  %-36s before %6.3f s  after %6.3f s  after/before %s\n" "$scene" "$best_before" "$best_after" "$ratio"
  echo "$scene,$stage,$best_before,$best_after,$ratio" >> "$results/plug_in_ab.csv"
done
