#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60),
# one after the other; further arguments name the targets to run (default: all six). Seeds: the
# project's scenes, lessons and broken inputs, fuzz/seeds/, and inputs made here (images by
# oiiotool, triangles by fuzz/make_bvh_seeds.py, deep nesting).
#
# FUZZ_SEED=N fixes libFuzzer's random seed, so that two runs mutate the same inputs in the same
# order: CI (.ci/run) uses it, so that its verdict on a commit does not depend on luck, and a
# slower machine explores a prefix of what a faster one does. Without it every run explores anew.
#
# A finding is a file libFuzzer writes into fuzz/findings/ as TARGET-crash-*, -leak-*,
# -timeout-* or -oom-*. The script fails when any target wrote one during this run, or exited
# with an error. The exit code alone is not enough: the mesh importer runs in a forked child
# (engine/scene/sandbox.cpp), where libFuzzer's crash handler writes the file but the parent
# fuzzer carries on and exits 0. Turn a finding into a case in tests/bad-inputs/ with its
# expected error once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene-loader mesh-import mesh-readers ray-tree-reader texture-load bvh-build)
./scripts/install-deps.sh
[ -f build-fuzz/build.ninja ] || cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p fuzz/findings

# "[[[...]]]", nested $1 levels: deeper than any recursive reader or printer can go on its stack.
deep_array() {
  head -c "$1" /dev/zero | tr '\0' '['
  head -c "$1" /dev/zero | tr '\0' ']'
}

# Scene loader: every scene we have, and one whose camera is nested 60,000 levels deep.
mkdir -p "$work/scene-loader"
cp scenes/*.json tests/bad-inputs/*.json fuzz/seeds/*.json "$work/scene-loader/"
for f in lessons/*/scene.json; do cp "$f" "$work/scene-loader/$(basename "$(dirname "$f")").json"; done
{ printf '{"format": "raystep-scene", "version": 1, "camera": '; deep_array 60000; printf '}'; } \
  > "$work/scene-loader/deep-nesting.json"

# Mesh import: the first byte picks the format (0 obj, 1 ply, 2 off, 3 stl, 4 3ds).
mkdir -p "$work/mesh-import"
i=0
for f in tests/bad-inputs/meshes/*; do
  case "$f" in *.obj) b='\x00';; *.ply) b='\x01';; *.off) b='\x02';; *.stl) b='\x03';; *) b='\x04';; esac
  { printf "$b"; cat "$f"; } > "$work/mesh-import/seed$i"; i=$((i + 1))
done
printf '\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/mesh-import/tri.obj"
printf '\x02OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/mesh-import/tri.off"
# Texture coordinates that are not numbers: must be refused, not carried on.
printf '\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nvt nan inf\nvt 1e999 0\nvt 0 0\nf 1/1 2/2 3/3\n' > "$work/mesh-import/nan-uv.obj"

# raystep's own PLY and OBJ readers, in process: the first byte picks the reader (0 PLY, 2 PLY
# with colours, 1 OBJ; fuzz/mesh_readers_fuzzer.cpp).
mkdir -p "$work/mesh-readers"
i=0
for f in tests/bad-inputs/meshes/*.ply tests/bad-inputs/meshes/*.obj; do
  [ -e "$f" ] || continue
  case "$f" in *.obj) b='\x01';; *) b='\x02';; esac
  { printf "$b"; cat "$f"; } > "$work/mesh-readers/seed$i"; i=$((i + 1))
done
printf '\x01v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n' > "$work/mesh-readers/tri.obj"
printf '\x00ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/mesh-readers/tri.ply"
printf '\x00ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > "$work/mesh-readers/tri-binary.ply"
printf '\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80\x3f\0\0\0\0\x03\0\0\0\0\x01\0\0\0\x02\0\0\0' >> "$work/mesh-readers/tri-binary.ply"

# Ray-tree reader: small trees written by raystep trace, and one nested 60,000 levels deep.
mkdir -p "$work/ray-tree-reader"
cp fuzz/seeds/ray-tree/*.json fuzz/seeds/ray-tree/*.cbor "$work/ray-tree-reader/"
{ printf '{"format": "raystep-ray-tree", "version": 1, "scene": '; deep_array 60000; printf '}'; } \
  > "$work/ray-tree-reader/deep-nesting.json"

# Texture load: a 4 x 4 image in each format, the first byte its index in kExtensions
# (fuzz/texture_load_fuzzer.cpp). oiiotool cannot write every format; those start unseeded.
mkdir -p "$work/texture-load"
formats=(png jpg tif exr hdr bmp tga ppm pfm gif psd dds sgi webp ico pgm)
for i in "${!formats[@]}"; do
  image="$work/seed.${formats[$i]}"
  if oiiotool --pattern checker:width=2:height=2 4x4 3 -o "$image" 2>/dev/null; then
    { printf "\\x$(printf '%02x' "$i")"; cat "$image"; } > "$work/texture-load/${formats[$i]}"
  fi
  rm -f "$image"
done
# A header that claims 16384 x 16384 texels over three bytes of pixels.
printf '\x07P6\n16384 16384\n255\n\0\0\0' > "$work/texture-load/lying-header.ppm"

# BVH build: small scenes in each of the encodings the target reads.
python3 fuzz/make_bvh_seeds.py "$work/bvh-build"

# Options beyond each target's seeds and time: the two JSON readers must take inputs large
# enough for the deep-nesting seeds (libFuzzer's default cap is near 4 KB).
declare -A extra=([scene-loader]="-max_len=200000" [ray-tree-reader]="-max_len=200000")

# As in scripts/test-asan.sh (which says why): leak checking and new_delete_type_mismatch off.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for target in "${targets[@]}"; do
  echo "fuzz: $target for ${seconds}s"
  log=fuzz/findings/$target.log
  started="$work/$target.started"
  touch "$started"
  code=0
  # shellcheck disable=SC2086  # ${extra[...]} is a list of options
  ./build-fuzz/bin/fuzz-$target "$work/$target" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    ${extra[$target]:-} ${FUZZ_SEED:+-seed=$FUZZ_SEED} -artifact_prefix="fuzz/findings/$target-" -print_final_stats=1 2>"$log" || code=$?
  grep -E "stat::number_of_executed_units|DONE|ERROR|SUMMARY" "$log" || true
  mapfile -t found < <(find fuzz/findings -maxdepth 1 -type f -newer "$started" \
    \( -name "$target-crash-*" -o -name "$target-leak-*" -o -name "$target-timeout-*" -o -name "$target-oom-*" \) | sort)
  if [ ${#found[@]} -gt 0 ] || [ "$code" -ne 0 ]; then
    echo "fuzz: $target: ${#found[@]} finding(s), exit code $code, log $log" >&2
    printf '  %s\n' "${found[@]:0:5}" >&2
    [ ${#found[@]} -gt 5 ] && echo "  ... and $(( ${#found[@]} - 5 )) more" >&2
    failed+=("$target")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]}. Replay one with ./build-fuzz/bin/fuzz-TARGET FILE" \
    "(mesh-import: with RAYSTEP_FUZZ_IN_PROCESS=1 to see the importer's stack)." >&2
  exit 1
fi
echo "fuzz: no findings"
