#!/usr/bin/env bash
# Runs the benchmarks (bench/README.md):
#   bench/run.sh                 all four
#   bench/run.sh throughput      nearest-hit queries per second, BVH build speed and memory
#   bench/run.sh render          the showcase against POV-Ray, and 2 threads against 1
#   bench/run.sh experiments     the three experiments of coursework §9, with plots
#   bench/run.sh tree-open       a 64x64 ray tree as JSON and CBOR, opened by the inspector
#   bench/run.sh compare         raystep, POV-Ray and Tachyon side by side, 70 k to 3.3 M
#                                triangles (about 15 minutes; not part of "all")
#   bench/run.sh startup         whole-process times of every lesson at 320x240, --help, a bad
#                                scene and an EXR render (bench/startup.sh; not part of "all")
#   bench/run.sh import          binary PLY and OBJ meshes of 70 k to 3 M triangles: import
#                                rate, whole 800x600 render, peak memory (bench/import.sh;
#                                about 3 minutes; not part of "all")
#   bench/run.sh live            how soon the live mode shows a change: the showcase at 800x600,
#                                from a key to the first coarse image and to the final one
#                                (about 30 s; not part of "all")
#   bench/run.sh --refresh-docs compare
#                                also copies its plot and pictures into docs/images/
#   bench/run.sh --refresh-lessons [experiments|all]
#                                also copies the three plots into lessons/07-hierarchies/
# Each writes CSV files under bench/results/, prints a short summary and records its figures
# in bench/results/summary.json. It writes nothing outside bench/results/ (and the build
# folder) unless --refresh-lessons is given: a benchmark run on a busy machine must not
# silently replace the plots a lesson shows. About 5 minutes in all on a 2-core machine; not
# run by CI.
# RAYSTEP_BUILD names the build folder (default: build); RAYSTEP_BENCH_QUICK=1 makes a short
# smoke run whose figures mean nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RAYSTEP_BUILD:-build}
results=bench/results
refresh_lessons=0
refresh_docs=0
what=all
for arg in "$@"; do
  case "$arg" in
    --refresh-lessons) refresh_lessons=1 ;;
    --refresh-docs) refresh_docs=1 ;;
    all | throughput | render | experiments | tree-open | compare | import | startup | live) what=$arg ;;
    *) echo "usage: bench/run.sh [--refresh-lessons|--refresh-docs] [throughput|render|experiments|tree-open|compare|import|startup|live]" >&2; exit 2 ;;
  esac
done
if [ "$refresh_lessons" = 1 ] && [ "$what" != all ] && [ "$what" != experiments ]; then
  echo "bench/run.sh: --refresh-lessons needs the experiments (bench/run.sh --refresh-lessons experiments)" >&2
  exit 2
fi
if [ "$refresh_docs" = 1 ] && [ "$what" != compare ]; then
  echo "bench/run.sh: --refresh-docs goes with compare (bench/run.sh --refresh-docs compare)" >&2
  exit 2
fi
if { [ "$refresh_lessons" = 1 ] || [ "$refresh_docs" = 1 ]; } && [ "${RAYSTEP_BENCH_QUICK:-0}" = 1 ]; then
  echo "bench/run.sh: a quick run's figures mean nothing; it refreshes no lesson's plots and no docs' figures" >&2
  exit 2
fi

# Build what the benchmarks need (configuring build/ with the default preset if need be).
if [ ! -f "$build/build.ninja" ]; then
  if [ "$build" = build ]; then cmake --preset default >/dev/null; else
    echo "bench/run.sh: $build is not a configured build folder" >&2; exit 1
  fi
fi
targets=(raystep raystep-bench raystep-pov-export)
if [ "$what" = compare ]; then targets+=(raystep-tachyon-export); fi
if [ "$what" = all ] || [ "$what" = tree-open ]; then targets+=(raystep-inspect); fi
cmake --build "$build" --target "${targets[@]}" >/dev/null
bench="$build/bin/raystep-bench"
quick=()
if [ "${RAYSTEP_BENCH_QUICK:-0}" = 1 ]; then quick=(--quick); fi
mkdir -p "$results"

if [ -n "$(command -v nproc)" ] && [ -r /proc/loadavg ]; then
  load=$(cut -d' ' -f1 /proc/loadavg)
  echo "bench/run.sh: $(nproc) cores, load average $load (timings are only as quiet as the machine)"
fi
start=$(date +%s)
run() { "$bench" "$1" --out "$results" "${quick[@]}" "${@:2}"; }

if [ "$what" = all ] || [ "$what" = throughput ]; then run throughput; fi
if [ "$what" = all ] || [ "$what" = render ]; then run render; fi
if [ "$what" = all ] || [ "$what" = experiments ]; then
  run experiments
  if command -v gnuplot >/dev/null; then
    gnuplot -e "dir='$results'" bench/plots.gp
    echo "  plots: $results/experiment1.png, experiment2.png, experiment3.png"
    # Lesson 7 shows the plots: copied there by this script, never drawn by hand, and only
    # when asked (--refresh-lessons), so that an ordinary run leaves the repository as it was.
    if [ "$refresh_lessons" = 1 ]; then
      for k in 1 2 3; do cp "$results/experiment$k.png" "lessons/07-hierarchies/experiment$k.png"; done
      echo "  copied to lessons/07-hierarchies/ (--refresh-lessons)"
    else
      echo "  lessons/07-hierarchies/ left as it was (bench/run.sh --refresh-lessons experiments updates it)"
    fi
  else
    echo "  gnuplot is not installed: no plots (apt-get install gnuplot-nox)"
  fi
fi
if [ "$what" = all ] || [ "$what" = tree-open ]; then
  RAYSTEP_BUILD="$build" bench/tree_open.sh "${quick[@]}"
fi
if [ "$what" = compare ]; then
  run compare
  if command -v gnuplot >/dev/null; then
    gnuplot -e "dir='$results'" bench/compare.gp
    echo "  plot: $results/compare.png"
  else
    echo "  gnuplot is not installed: no plot (apt-get install gnuplot-nox)"
  fi
  # docs/experiments.md shows the plot and two of the pictures: copied by this script when
  # asked, never by hand, so that the figures in the docs are the ones a run produced.
  if [ "$refresh_docs" = 1 ]; then
    cp "$results/compare.png" docs/images/compare.png
    for s in showcase bunny-1.1M; do
      cp "$results/compare/$s-side-by-side.png" "docs/images/compare-$s.png"
    done
    echo "  copied to docs/images/ (--refresh-docs); paste $results/compare.md into docs/experiments.md"
  fi
fi
if [ "$what" = live ]; then run live; fi
if [ "$what" = startup ]; then
  RAYSTEP_BUILD="$build" bench/startup.sh
fi
if [ "$what" = import ]; then
  RAYSTEP_BUILD="$build" bench/import.sh "${quick[@]}"
fi
echo "bench/run.sh: done in $(( $(date +%s) - start )) s; figures in $results/summary.json"
