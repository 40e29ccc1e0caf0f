#!/usr/bin/env bash
# Big ray trees: the costliest 64x64 region of the showcase -- the glass ball, at stage
# hierarchies (every ray also records the spheres it tested) -- traced without and with --aa,
# each to JSON and to CBOR, then opened whole by the inspector (a headless --screenshot, as a
# student opens it). Measures each file's size, the trace's time, and the inspector's wall time
# and peak resident memory (GNU time, run inside xvfb-run so that neither Xvfb's start nor its
# memory is counted), with the time and peak memory of each of its stages
# (RAYSTEP_INSPECT_TIMING=1: read, load scene, preview, build view, first frame), against the
# targets (open in <= 2 s, <= 300 MB). A one-pixel tree of the same scene is opened first: what
# the inspector costs whatever the tree (the scene, its accelerator, the preview render, VTK).
#   bench/tree_open.sh [--quick]   (--quick: a 16x16 region, figures that mean little)
# Writes bench/results/tree_open.csv and the "tree_open" object of bench/results/summary.json.
# RAYSTEP_BUILD names the build folder (default: build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RAYSTEP_BUILD:-build}
bin="$build/bin"
results=bench/results
work="$results/tree_open"
quick=0
[ "${1:-}" = --quick ] && quick=1
for tool in xvfb-run /usr/bin/time python3; do
  command -v "$tool" >/dev/null || { echo "bench/tree_open.sh: needs $tool" >&2; exit 1; }
done
mkdir -p "$work"
# The glass ball of the 800x600 showcase is centred near pixel 672,360.
region=640,328,703,391
if [ "$quick" = 1 ]; then region=664,352,679,367; fi
trace=("$bin/raystep" trace scenes/showcase.json --stage hierarchies)
stages="read_s,scene_s,preview_s,view_s,frame_s"

# Runs a command under GNU time; prints "seconds peak_kb".
timed() {
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >"$work/out.txt" 2>&1 || {
    cat "$work/out.txt" >&2
    return 1
  }
  cat "$work/time.txt"
}
# The inspector opening a tree whole, headless; prints "seconds peak_kb read,scene,...".
open_tree() {
  RAYSTEP_INSPECT_TIMING=1 xvfb-run -a /usr/bin/time -f "%e %M" -o "$work/time.txt" \
    "$bin/raystep-inspect" "$1" --screenshot "$work/shot.png" --size 960x600 \
    >"$work/out.txt" 2>&1 || {
    cat "$work/out.txt" >&2
    return 1
  }
  # "timing: read tree     0.020 s (since start ...), peak RSS 33 MB": the stage's seconds.
  local each
  each=$(sed -n 's/^timing: .\{12\} *\([0-9.]*\) s .*/\1/p' "$work/out.txt" | paste -sd, -)
  echo "$(cat "$work/time.txt") $each"
}

echo "bench/tree_open.sh: region $region of scenes/showcase.json, stage hierarchies," \
  "load average $(cut -d' ' -f1 /proc/loadavg)"
csv="$results/tree_open.csv"
echo "case,encoding,bytes,trace_s,rays,open_s,open_peak_mb,$stages" >"$csv"
# One case: its name, the trace's options, the encoding.
measure() {
  local name=$1 options=$2 enc=$3
  local file="$work/$name.$enc"
  read -r trace_s _ < <(timed "${trace[@]}" $options -o "$file")
  rays=$(sed -n 's/.* pixel(s), \([0-9]*\) rays.*/\1/p' "$work/out.txt")
  bytes=$(stat -c %s "$file")
  read -r open_s open_kb each < <(open_tree "$file")
  echo "$name,$enc,$bytes,$trace_s,$rays,$open_s,$((open_kb / 1024)),$each" >>"$csv"
  echo "  $name $enc: $((bytes / 1000000)) MB, $rays rays, traced in $trace_s s;" \
    "inspector $open_s s, $((open_kb / 1024)) MB (stages $stages: $each)"
}
measure one_pixel "--pixel 672,360" cbor
for enc in json cbor; do measure region "--region $region" "$enc"; done
for enc in json cbor; do measure region_aa "--region $region --aa" "$enc"; done

python3 - "$csv" "$results/summary.json" "$region" "$quick" <<'EOF_PY'
import csv, json, os, sys
rows = {(r["case"], r["encoding"]): r for r in csv.DictReader(open(sys.argv[1]))}
def numbers(r):
    return {k: float(v) for k, v in r.items() if k not in ("case", "encoding") and v != ""}
def ratio(c, j, key):
    return round(float(c[key]) / float(j[key]), 3) if float(j[key]) else None
def target(r):
    s, mb = float(r["open_s"]), float(r["open_peak_mb"])
    return {"open_s": {"measured": s, "target": 2.0, "met": s <= 2.0},
            "open_peak_mb": {"measured": mb, "target": 300, "met": mb <= 300}}
summary = {
    "scene": "scenes/showcase.json", "region_corners": sys.argv[3], "options": "--stage hierarchies",
    "quick": sys.argv[4] == "1",
    "load_average": float(open("/proc/loadavg").read().split()[0]),
    "one_pixel": numbers(rows[("one_pixel", "cbor")]),
}
for case in ("region", "region_aa"):
    j, c = rows[(case, "json")], rows[(case, "cbor")]
    summary[case] = {
        "json": numbers(j), "cbor": numbers(c),
        "cbor_over_json": {k: ratio(c, j, k) for k in ("bytes", "trace_s", "open_s", "open_peak_mb")},
    }
# The target is a 64x64 region (one sample a pixel) read from CBOR; the --aa region, four
# times the rays, is reported beside it.
summary["targets"] = target(rows[("region", "cbor")])
summary["targets_aa"] = target(rows[("region_aa", "cbor")])
path = sys.argv[2]
whole = json.load(open(path)) if os.path.exists(path) else {}
whole["tree_open"] = summary
json.dump(whole, open(path, "w"), indent=2)
for name in ("targets", "targets_aa"):
    for key, t in summary[name].items():
        print(f"  {name} {key} <= {t['target']}: {t['measured']} ({'met' if t['met'] else 'not met'})")
EOF_PY
rm -f "$work/time.txt" "$work/out.txt"
echo "bench/tree_open.sh: figures in $csv and $results/summary.json (tree_open)"
