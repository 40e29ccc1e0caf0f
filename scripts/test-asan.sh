#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, in
# build-asan/). CI runs it after scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
[ -f build-asan/build.ninja ] || cmake --preset asan >/dev/null
cmake --build --preset asan
# Leak checking is off: TBB's and OpenImageIO's process-lifetime caches are reported as leaks.
# new_delete_type_mismatch is off: OpenImageIO 2.4's own TextureSystem::destroy deletes its
# object through the abstract base (inside libOpenImageIO, not in our code).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --preset asan -j2
