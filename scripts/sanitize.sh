#!/bin/sh
# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (in build-sanitize/), then run. Any report fails the run. Without the
# Python module: ASan inside an extension module loaded by an uninstrumented
# python3 needs the ASan runtime preloaded (LD_PRELOAD), which this script
# does not do; the module's own tests run in the normal build.
set -eu
cd "$(dirname "$0")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
# Also for the build: test discovery runs the test program.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DHYBRIDYN_SANITIZE=ON -DHYBRIDYN_BUILD_BENCH=OFF -DHYBRIDYN_PYTHON=OFF \
  -DHYBRIDYN_REGENERATE=OFF -DCMAKE_CXX_FLAGS="-O1"
cmake --build build-sanitize -j"$jobs"
ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
