#!/usr/bin/env bash
# The whole process, from the command to the file, of what people run most (the target,
# docs/experiments.md section 2: a lesson's scene at 320x240 in <= 0.15 s, and --help and a bad
# input never waiting for the image library):
#   lesson NN   `raystep render lessons/NN-*/scene.json --width 320 --height 240 -o X.png`
#   help        `raystep --help`
#   bad-scene   a scene that does not parse, rendered to X.exr (fails before OpenImageIO loads)
#   exr         lesson 1 at 320x240 to X.exr: the one case that loads OpenImageIO's module
# Each is run as a whole process, wall time, CPU time (user + system: what a busy machine's
# waiting for a core does not inflate) and peak resident memory (GNU time), best of N
# rounds, the commands interleaved within each round; the load average is printed beside.
#   bench/startup.sh [--rounds N]   (default 7)
# Writes bench/results/startup.csv and the "startup" object of bench/results/summary.json.
# RAYSTEP_BUILD names the build folder (default: build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${RAYSTEP_BUILD:-build}
raystep="$build/bin/raystep"
results=bench/results
rounds=7
[ "${1:-}" = --rounds ] && rounds=$2
command -v /usr/bin/time >/dev/null || { echo "bench/startup.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }
[ -x "$raystep" ] || { echo "bench/startup.sh: no $raystep: build it first" >&2; exit 1; }
mkdir -p "$results/startup"
work="$results/startup"
printf '{"format": "raystep-scene", "version": 1, "camera": [}\n' >"$work/bad.json"

names=() commands=()
for scene in lessons/0*/scene.json; do
  n=$(basename "$(dirname "$scene")" | cut -c1-2)
  names+=("lesson-$n")
  commands+=("$raystep render $scene --width 320 --height 240 -q -o $work/lesson-$n.png")
done
names+=(help bad-scene exr)
commands+=("$raystep --help"
           "$raystep render $work/bad.json -q -o $work/bad.exr"
           "$raystep render lessons/01-primary-rays/scene.json --width 320 --height 240 -q -o $work/lesson-01.exr")

load=$(cut -d' ' -f1 /proc/loadavg)
raw="$work/raw.csv"
echo "name,round,seconds,cpu_seconds,kilobytes" >"$raw"
for ((r = 1; r <= rounds; ++r)); do
  for i in "${!names[@]}"; do
    # Exit codes are not checked here but below: the bad scene is meant to fail.
    /usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" ${commands[$i]} >/dev/null 2>&1 || true
    read -r seconds user system kb < <(tail -1 "$work/time.txt")
    echo "${names[$i]},$r,$seconds,$(awk -v u="$user" -v s="$system" 'BEGIN { print u + s }'),$kb" >>"$raw"
  done
done
# The commands must have done what they say: the PNGs and the EXR written, the bad scene refused.
for f in "$work"/lesson-0{1..7}.png "$work/lesson-01.exr"; do
  [ -s "$f" ] || { echo "bench/startup.sh: $f was not written" >&2; exit 1; }
done
[ ! -e "$work/bad.exr" ] || { echo "bench/startup.sh: the bad scene wrote an image" >&2; exit 1; }

csv="$results/startup.csv"
python3 - "$raw" "$csv" "$results/summary.json" "$load" "$rounds" <<'PY'
import csv, json, os, sys
raw, out, summary_path, load, rounds = sys.argv[1:]
best = {}
for row in csv.DictReader(open(raw)):
    s, cpu, kb = float(row["seconds"]), float(row["cpu_seconds"]), int(row["kilobytes"])
    b = best.setdefault(row["name"], [s, cpu, kb])
    b[0], b[1], b[2] = min(b[0], s), min(b[1], cpu), min(b[2], kb)
with open(out, "w") as f:
    f.write("name,best_seconds,best_cpu_seconds,peak_megabytes\n")
    for name, (s, cpu, kb) in best.items():
        f.write(f"{name},{s:.2f},{cpu:.2f},{kb / 1024:.1f}\n")
        print(f"  {name:10s} {s:5.2f} s wall  {cpu:5.2f} s CPU  {kb / 1024:6.1f} MB")
summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
summary["startup"] = {"load_average": float(load), "rounds": int(rounds),
                      "target_lesson_seconds": 0.15,
                      "best": {n: {"seconds": s, "cpu_seconds": round(cpu, 2),
                                   "megabytes": round(kb / 1024, 1)}
                               for n, (s, cpu, kb) in best.items()}}
json.dump(summary, open(summary_path, "w"), indent=2)
PY
echo "bench/startup.sh: load average $load at the start; figures in $csv and $results/summary.json (startup)"
