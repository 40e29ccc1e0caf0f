#!/usr/bin/env bash
# Big ray trees: the costliest 64x64 region of the showcase -- the glass ball, with
# --aa, at stage hierarchies (every ray also records the spheres it tested) -- traced to JSON
# and to CBOR, then opened whole by the inspector (a headless --screenshot, as a student opens
# it). Measures each file's size, the trace's time, and the inspector's wall time and peak
# resident memory (GNU time, run inside xvfb-run so that neither Xvfb's start nor its memory is
# counted), against the targets (open in <= 2 s, <= 300 MB), each also as a ratio to the JSON
# run of this same script. A one-pixel tree of the same scene is opened too: what the inspector
# costs whatever the tree (the scene, its accelerator, the preview render, VTK).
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
trace=("$bin/raystep" trace scenes/showcase.json --stage hierarchies --aa)

# Runs a command under GNU time; prints "seconds peak_kb".
timed() {
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >"$work/out.txt" 2>&1 || {
    cat "$work/out.txt" >&2
    return 1
  }
  cat "$work/time.txt"
}
# The inspector opening a tree whole, headless.
open_tree() {
  xvfb-run -a /usr/bin/time -f "%e %M" -o "$work/time.txt" "$bin/raystep-inspect" "$1" \
    --screenshot "$work/shot.png" --size 960x600 >"$work/out.txt" 2>&1 || {
    cat "$work/out.txt" >&2
    return 1
  }
  cat "$work/time.txt"
}

echo "bench/tree_open.sh: region $region of scenes/showcase.json, --aa, stage hierarchies"
read -r one_trace_s _ < <(timed "${trace[@]}" --pixel 672,360 -o "$work/one-pixel.cbor")
read -r one_open_s one_open_kb < <(open_tree "$work/one-pixel.cbor")
echo "  one pixel: inspector $one_open_s s, $((one_open_kb / 1024)) MB (its fixed cost)"

csv="$results/tree_open.csv"
echo "encoding,bytes,trace_s,rays,open_s,open_peak_mb" >"$csv"
for enc in json cbor; do
  file="$work/region.$enc"
  read -r trace_s _ < <(timed "${trace[@]}" --region "$region" -o "$file")
  rays=$(sed -n 's/.* pixel(s), \([0-9]*\) rays.*/\1/p' "$work/out.txt")
  bytes=$(stat -c %s "$file")
  read -r open_s open_kb < <(open_tree "$file")
  echo "$enc,$bytes,$trace_s,$rays,$open_s,$((open_kb / 1024))" >>"$csv"
  echo "  $enc: $((bytes / 1000000)) MB, $rays rays, traced in $trace_s s; inspector $open_s s, $((open_kb / 1024)) MB"
done

python3 - "$csv" "$results/summary.json" "$region" "$one_open_s" "$one_open_kb" "$quick" <<'EOF'
import csv, json, os, sys
rows = {r["encoding"]: r for r in csv.DictReader(open(sys.argv[1]))}
j, c = rows["json"], rows["cbor"]
def ratio(key):
    return round(float(c[key]) / float(j[key]), 3) if float(j[key]) else None
cbor_s, cbor_mb = float(c["open_s"]), float(c["open_peak_mb"])
summary = {
    "scene": "scenes/showcase.json", "region": sys.argv[3], "options": "--aa --stage hierarchies",
    "quick": sys.argv[6] == "1",
    "load_average": float(open("/proc/loadavg").read().split()[0]),
    "rays": int(c["rays"]),
    "json": {k: float(v) for k, v in j.items() if k not in ("encoding",)},
    "cbor": {k: float(v) for k, v in c.items() if k not in ("encoding",)},
    "cbor_over_json": {"bytes": ratio("bytes"), "trace_s": ratio("trace_s"),
                       "open_s": ratio("open_s"), "open_peak_mb": ratio("open_peak_mb")},
    "one_pixel_open_s": float(sys.argv[4]), "one_pixel_open_peak_mb": int(sys.argv[5]) // 1024,
    "targets": {
        "open_s": {"measured": cbor_s, "target": 2.0, "met": cbor_s <= 2.0},
        "open_peak_mb": {"measured": cbor_mb, "target": 300, "met": cbor_mb <= 300},
    },
}
path = sys.argv[2]
whole = json.load(open(path)) if os.path.exists(path) else {}
whole["tree_open"] = summary
json.dump(whole, open(path, "w"), indent=2)
r = summary["cbor_over_json"]
print(f"  CBOR against JSON: size x{r['bytes']}, trace x{r['trace_s']}, open x{r['open_s']}, "
      f"memory x{r['open_peak_mb']}")
for name, t in summary["targets"].items():
    print(f"  target {name} <= {t['target']}: {t['measured']} ({'met' if t['met'] else 'not met'})")
EOF
rm -f "$work/time.txt" "$work/out.txt"
echo "bench/tree_open.sh: figures in $csv and $results/summary.json (tree_open)"
