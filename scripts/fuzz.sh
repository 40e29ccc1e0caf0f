#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60).
# Seeds: the project's scenes, lessons and broken inputs. A crash is saved by libFuzzer as
# crash-* in fuzz/findings/; turn it into a case in tests/bad-inputs/ with its expected error.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/install-deps.sh
[ -f build-fuzz/build.ninja ] || cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scenes" "$work/meshes" fuzz/findings
cp scenes/*.json lessons/*/scene.json tests/bad-inputs/*.json "$work/scenes/" 2>/dev/null || true
# Mesh seeds: the first byte picks the format (0 obj, 1 ply, 2 off, 3 stl, 4 3ds).
i=0
for f in tests/bad-inputs/meshes/*; do
  case "$f" in *.obj) b='\x00';; *.ply) b='\x01';; *.off) b='\x02';; *.stl) b='\x03';; *) b='\x04';; esac
  { printf "$b"; cat "$f"; } > "$work/meshes/seed$i"; i=$((i + 1))
done
printf '\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/meshes/tri.obj"
printf '\x02OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/meshes/tri.off"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
status=0
for target in scene-loader mesh-import; do
  corpus="$work/scenes"; [ "$target" = mesh-import ] && corpus="$work/meshes"
  echo "fuzz: $target for ${seconds}s"
  ./build-fuzz/bin/fuzz-$target "$corpus" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    -artifact_prefix=fuzz/findings/$target- -print_final_stats=1 2>"$work/$target.log" || status=1
  grep -E "stat::number_of_executed_units|ERROR|SUMMARY" "$work/$target.log" || true
done
if [ $status -ne 0 ]; then
  echo "fuzz: a target failed; see fuzz/findings/" >&2
  exit 1
fi
echo "fuzz: no findings"
