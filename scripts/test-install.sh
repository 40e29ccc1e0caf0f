#!/usr/bin/env bash
# Checks raystep as an installed library (docs/library.md):
#
#   1. installs an existing build into a scratch prefix (cmake --install BUILD --prefix OUT/prefix);
#   2. checks the layout: headers under include/raystep/, the library, the package files, the
#      programs and OpenImageIO's module (an installed raystep renders to EXR through it); and
#      that nothing installed points back into the source or build tree;
#   3. configures and builds examples/consumer against that prefix alone, with one more file that
#      includes every installed header;
#   4. runs the consumer (a 9x9 render of a red ball on blue) and checks what it prints.
#
# Usage: ./scripts/test-install.sh [--build-dir DIR] [--out DIR] [-- CMAKE-ARGS...]
# DIR defaults to build and a fresh temporary folder; CMAKE-ARGS go to the consumer's configure
# (the test suite passes the generator, the compiler and, under the sanitizers, their flags).
# Exit code 0 when every check passes, 1 otherwise. The suite runs it as the test install_consumer.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$(pwd)

build=build
out=
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "usage: ./scripts/test-install.sh [--build-dir DIR] [--out DIR] [-- CMAKE-ARGS...]" >&2; exit 2 ;;
  esac
done
build=$(cd "$build" && pwd)
[ -n "$out" ] || out=$(mktemp -d /tmp/raystep-install.XXXXXX)
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
prefix="$out/prefix"

fail() { echo "test-install: $*" >&2; exit 1; }

# The headers are installed from the source tree and the library from the build: a header edited
# since the last build would not match the library (and the consumer could crash).
library=$(find "$build" -name libraystep_engine.a -not -path '*/test-output/*' | head -1)
[ -n "$library" ] || fail "no libraystep_engine.a in $build: build it first"
stale=$(find engine -name '*.hpp' -newer "$library" | head -3)
[ -z "$stale" ] || fail "headers changed since $library was built (rebuild first): $stale"

# 1. Install. scripts/lesson.sh rebuilds programs in the same build folder under this lock.
if ! flock "$build/.lesson-build.lock" cmake --install "$build" --prefix "$prefix" >"$out/install.log" 2>&1; then
  tail -20 "$out/install.log" >&2
  fail "cmake --install $build failed (log: $out/install.log)"
fi

# 2. The layout.
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
[ -n "$version" ] || fail "no CMAKE_PROJECT_VERSION in $build/CMakeCache.txt"
config=$(find "$prefix" -name raystepConfig.cmake | head -1)
[ -n "$config" ] || fail "no raystepConfig.cmake under $prefix"
for f in raystepConfigVersion.cmake raystepTargets.cmake; do
  [ -f "$(dirname "$config")/$f" ] || fail "no $f beside $config"
done
find "$prefix" -name libraystep_engine.a | grep -q . || fail "no libraystep_engine.a under $prefix"
for f in core/color.hpp core/image.hpp scene/scene.hpp scene/build.hpp render/renderer.hpp; do
  [ -f "$prefix/include/raystep/$f" ] || fail "no include/raystep/$f"
done
for d in core scene render; do
  [ ! -e "$prefix/include/$d" ] || fail "include/$d/ is installed outside include/raystep/"
done
[ ! -e "$prefix/include/raystep/scene/json_reader.hpp" ] || fail "scene/json_reader.hpp (nlohmann) is installed"
[ -z "$(find "$prefix/include" ! -name '*.hpp' -type f)" ] || fail "files other than headers under include/"
# The installed headers include the standard library, glm and one another, nothing else: a header
# that needs a privately linked library belongs in cmake/install.cmake's internal_headers.
while IFS= read -r line; do
  header=${line%%:*}
  target=$(echo "${line#*:}" | sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*([<"][^>"]*[>"]).*/\1/')
  case "$target" in
    \<glm/*\>) ;;
    \<*/*\> | \<*.*\>) fail "installed $header includes $target (a private dependency?)" ;;
    \<*\>) ;;
    \"*\") [ -f "$prefix/include/raystep/${target//\"/}" ] ||
           fail "installed $header includes $target, which is not installed" ;;
    *) fail "installed $header: cannot read #include $target" ;;
  esac
done < <(cd "$prefix/include/raystep" && grep -HE '^[[:space:]]*#[[:space:]]*include' $(find . -name '*.hpp' | sort) | sed 's|^\./||')
for p in raystep raystep-student; do
  [ -x "$prefix/bin/$p" ] || fail "no bin/$p"
done
if [ -x "$build/bin/raystep-inspect" ]; then
  [ -x "$prefix/bin/raystep-inspect" ] || fail "raystep-inspect is built but not installed"
fi
"$prefix/bin/raystep" --help >/dev/null || fail "the installed raystep --help failed"
# OpenImageIO's module, which the installed programs load from their ../lib folder for every
# format but PNG, PPM and PFM (engine/core/image_module.hpp): an EXR render must find it there.
module=$(find "$prefix" -name libraystep_oiio.so | head -1)
[ -n "$module" ] || fail "no libraystep_oiio.so under $prefix"
scene="$source_dir/lessons/01-primary-rays/scene.json"
RAYSTEP_IMAGE_MODULE= "$prefix/bin/raystep" render "$scene" --width 8 --height 6 -q -o "$out/module.exr" >/dev/null ||
  fail "the installed raystep could not write an EXR (through $module)"
[ -s "$out/module.exr" ] || fail "the installed raystep wrote no $out/module.exr"
if grep -rlF -e "$source_dir/" -e "$build/" "$prefix/lib" "$prefix/include" --include='*.cmake' --include='*.hpp'; then
  fail "the installed package files above name the source or build tree"
fi

# 3. The consumer, against the prefix only (no package registry, no other raystep).
headers="$out/all_headers.cpp"
(cd "$prefix/include/raystep" && find . -name '*.hpp' | sort | sed 's|^\./\(.*\)|#include "\1"|') >"$headers"
echo "test-install: $(wc -l <"$headers") installed headers"
consumer="$out/consumer-build"
if ! cmake -S examples/consumer -B "$consumer" -DCMAKE_PREFIX_PATH="$prefix" \
     -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DRAYSTEP_HEADER_CHECK="$headers" "$@" \
     >"$out/configure.log" 2>&1; then
  cat "$out/configure.log" >&2
  fail "configuring examples/consumer against $prefix failed"
fi
found=$(sed -n 's/^raystep_DIR:PATH=//p' "$consumer/CMakeCache.txt")
[ "$found" = "$(dirname "$config")" ] || fail "the consumer found raystep in '$found', not in $prefix"
if ! cmake --build "$consumer" >"$out/build.log" 2>&1; then
  tail -40 "$out/build.log" >&2
  fail "building examples/consumer against $prefix failed"
fi

# 4. Run it: the version found, the size, the background in the corner, a lit red ball in the
# centre.
line=$("$consumer/consumer") || fail "the consumer failed"
echo "$line"
read -r _ v size _ cr cg cb _ kr kg kb <<<"$(echo "$line" | tr -d ',')"
[ "$v" = "$version:" ] || fail "the consumer found raystep '$v', not $version"
[ "$size" = "9x9" ] || fail "the consumer rendered $size, not 9x9"
[ "$kr $kg $kb" = "0.000 0.000 1.000" ] || fail "the corner is $kr $kg $kb, not the background 0 0 1"
awk -v r="$cr" -v g="$cg" -v b="$cb" 'BEGIN { exit !(r > 0.2 && r > g + 0.1 && r > b + 0.1) }' ||
  fail "the centre $cr $cg $cb is not the red ball"
echo "test-install: passed ($out)"
