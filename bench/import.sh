#!/usr/bin/env bash
# Big meshes from the command to the image: the glmark2 bunny subdivided (bench/make_meshes.py)
# to 70k, 832k, 1M and 3M triangles, written as binary PLY and as OBJ under
# bench/results/import/ (generated once, never committed), each measured as whole processes:
#   import   `raystep render` of a 1x1 image with --accel brute (no BVH, one pixel), less the
#            same of a one-triangle PLY: the import and the scene build, end to end, as
#            triangles per second
#   whole    an 800x600 render, --threads 1, wall time and peak resident memory (GNU time)
#   memory   the peak, less the peak of the one-triangle PLY rendered at 800x600 (the libraries'
#            baseline, the image and every fixed cost), per triangle
# Best of several rounds, interleaved, with the load average printed beside the figures.
# Targets (docs/experiments.md, section 2): import >= 5 M triangles/s (PLY and OBJ),
# 1 M triangles whole <= 1.5 s, <= 200 bytes per triangle, peak at 832k below Tachyon's 192 MB.
#   bench/import.sh [--quick]   (--quick: 70k and 832k only, one round)
# Writes bench/results/import.csv and the "import" object of bench/results/summary.json.
# RAYSTEP_BUILD names the build folder (default: build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RAYSTEP_BUILD:-build}
raystep="$build/bin/raystep"
results=bench/results
work="$results/import"
bunny=/usr/share/glmark2/models/bunny.obj
quick=0
[ "${1:-}" = --quick ] && quick=1
for tool in /usr/bin/time python3; do
  command -v "$tool" >/dev/null || { echo "bench/import.sh: needs $tool" >&2; exit 1; }
done
[ -f "$bunny" ] || { echo "bench/import.sh: needs $bunny (apt-get install glmark2-data)" >&2; exit 1; }
counts=(69666 832000 1000000 3000000)
rounds=3
if [ "$quick" = 1 ]; then counts=(69666 832000); rounds=1; fi
mkdir -p "$work"
python3 bench/make_meshes.py "$bunny" "$work" "${counts[@]}"

# The one-triangle reference, and 1x1 variants of every scene.
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n' >"$work/one.ply"
sed 's/bunny-69666\.ply/one.ply/' "$work/bunny-69666-ply.json" >"$work/one-ply.json"
for scene in "$work"/*-ply.json "$work"/*-obj.json; do
  case "$scene" in *-1x1-*) continue ;; esac
  sed -e 's/"width": 800/"width": 1/' -e 's/"height": 600/"height": 1/' "$scene" \
    >"${scene%-*}-1x1-${scene##*-}"
done

# Runs a command under GNU time; prints "seconds peak_kb".
timed() {
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" >"$work/out.txt" 2>&1 || {
    cat "$work/out.txt" >&2
    return 1
  }
  cat "$work/time.txt"
}
import_run() { timed "$raystep" render "$1" -q --accel brute --threads 1 -o "$work/one-pixel.pfm"; }
whole_run() { timed "$raystep" render "$1" -q --threads 1 -o "$work/image.png"; }
best() { python3 -c "import sys; print(min(float(x) for x in sys.argv[1:]))" "$@"; }

declare -A import_s whole_s peak_kb
for round in $(seq "$rounds"); do
  for key in one $(for n in "${counts[@]}"; do echo "$n-ply $n-obj"; done); do
    if [ "$key" = one ]; then stem="$work/one"; fmt=ply; else stem="$work/bunny-${key%-*}"; fmt=${key#*-}; fi
    read -r s _ < <(import_run "$stem-1x1-$fmt.json")
    read -r w kb < <(whole_run "$stem-$fmt.json")
    import_s[$key]="${import_s[$key]:-} $s"
    whole_s[$key]="${whole_s[$key]:-} $w"
    peak_kb[$key]="${peak_kb[$key]:-} $kb"
  done
  echo "  round $round of $rounds done (load average $(cut -d' ' -f1 /proc/loadavg))"
done

load=$(cut -d' ' -f1 /proc/loadavg)
csv="$results/import.csv"
echo "format,triangles,file_mb,import_s,import_mtris_per_s,whole_s,peak_mb,bytes_per_triangle,load_average" >"$csv"
one_import=$(best ${import_s[one]})
one_peak=$(best ${peak_kb[one]})
echo "  one triangle: import run $one_import s, 800x600 render peak $((${one_peak%.*} / 1024)) MB (the baseline)"
for n in "${counts[@]}"; do
  for fmt in ply obj; do
    key="$n-$fmt"
    bytes=$(stat -c %s "$work/bunny-$n.$fmt")
    python3 - "$csv" "$fmt" "$n" "$bytes" "$(best ${import_s[$key]})" "$one_import" \
      "$(best ${whole_s[$key]})" "$(best ${peak_kb[$key]})" "$one_peak" "$load" <<'EOF'
import sys
csv, fmt, n, size, imp, one, whole, peak, one_peak, load = sys.argv[1:]
n, imp, one, whole, peak, one_peak = int(n), float(imp), float(one), float(whole), float(peak), float(one_peak)
rate = n / max(imp - one, 1e-3) / 1e6
per = (peak - one_peak) * 1024 / n
row = f"{fmt},{n},{int(size) / 1e6:.1f},{imp - one:.3f},{rate:.2f},{whole:.2f},{peak / 1024:.0f},{per:.0f},{load}"
open(csv, "a").write(row + "\n")
print(f"  {fmt} {n:>8} triangles: import {imp - one:.3f} s ({rate:.2f} M/s), whole 800x600 "
      f"{whole:.2f} s, peak {peak / 1024:.0f} MB ({per:.0f} B/triangle beyond the baseline)")
EOF
  done
done

python3 - "$csv" "$results/summary.json" "$quick" "$load" <<'EOF'
import csv, json, os, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def row(fmt, n):
    return next((r for r in rows if r["format"] == fmt and int(r["triangles"]) == n), None)
targets = {}
for fmt in ("ply", "obj"):
    r = row(fmt, 1000000) or row(fmt, 832000)
    if r:
        rate = float(r["import_mtris_per_s"])
        targets[f"{fmt}_import_mtris_per_s"] = {"triangles": int(r["triangles"]), "measured": rate,
                                                "target": 5.0, "met": rate >= 5.0}
r = row("ply", 1000000)
if r:
    w = float(r["whole_s"])
    targets["whole_s_1m"] = {"measured": w, "target": 1.5, "met": w <= 1.5}
per = max(float(r["bytes_per_triangle"]) for r in rows if int(r["triangles"]) >= 832000)
targets["bytes_per_triangle"] = {"measured": per, "target": 200, "met": per <= 200}
r = row("ply", 832000)
if r:
    p = float(r["peak_mb"])
    targets["peak_mb_832k"] = {"measured": p, "target": 192, "met": p < 192}
summary = {"mesh": "glmark2 bunny, subdivided (bench/make_meshes.py)", "quick": sys.argv[3] == "1",
           "load_average": float(sys.argv[4]), "rows": rows, "targets": targets}
path = sys.argv[2]
whole = json.load(open(path)) if os.path.exists(path) else {}
whole["import"] = summary
json.dump(whole, open(path, "w"), indent=2)
for name, t in targets.items():
    print(f"  target {name} {t['target']}: {t['measured']} ({'met' if t['met'] else 'not met'})")
EOF
rm -f "$work/time.txt" "$work/out.txt" "$work/one-pixel.pfm" "$work/image.png"
echo "bench/import.sh: figures in $csv and $results/summary.json (import)"
