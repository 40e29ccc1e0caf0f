#!/usr/bin/env bash
# Installs, with apt-get, only the Debian packages raystep needs that are missing.
# Idempotent: when everything is there it prints one line and exits 0.
# Uses sudo when not run as root.
set -euo pipefail

packages=(
  # build
  cmake g++ ninja-build pkg-config
  # fuzzing: clang with its libFuzzer and sanitizer runtimes; the format check
  clang libclang-rt-14-dev clang-format
  # engine libraries
  libglm-dev libpng-dev libopenimageio-dev libopencv-core-dev openimageio-tools
  nlohmann-json3-dev libcli11-dev libassimp-dev libtbb-dev libembree-dev
  # tests
  libgtest-dev
  # inspector (VTK 9 needs an X display: Debian's build has no EGL/OSMesa)
  libvtk9-dev xvfb xauth libgl1-mesa-dri
  # meshes, the reference renderers of the benchmarks (bench/README.md), plots
  glmark2-data povray tachyon gnuplot-nox
  # tests: JSON Schema validation of scene files and ray trees
  python3-jsonschema
  # raystep-mpi (docs/distributed.md): Open MPI, its mpirun and headers
  openmpi-bin libopenmpi-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists yet; refresh them once per run that installs.
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
