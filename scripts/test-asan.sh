#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, in
# build-asan/). CI runs it after scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
[ -f build-asan/build.ninja ] || cmake --preset asan >/dev/null
cmake --build --preset asan
# Leak checking is off: TBB's process-lifetime caches, and OpenImageIO's in the tests that load
# the image module (formats other than PNG, PPM and PFM), are reported as leaks.
# new_delete_type_mismatch is off: it was raised inside libOpenImageIO 2.4 (its TextureSystem
# deleted through the abstract base), not in our code; raystep no longer uses that class, and
# the setting stays until a run of the whole suite without it is seen to pass.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --preset asan -j2
