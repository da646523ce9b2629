#!/bin/sh
# One clang build in build-sanitize/ for both uses: the test suite with
# AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh) and
# the libFuzzer targets, which need clang (scripts/fuzz.sh). Sourced by both
# with the targets to build in $targets (empty: everything). Installs clang
# and its sanitizer runtimes from Debian's packages when missing.
if ! command -v clang++ > /dev/null || ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "ok installed"; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
fi
jobs="$(nproc 2>/dev/null || echo 2)"
# Also for the build: test discovery runs the test programs.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# -O1: fast enough to run, far cheaper to compile than -O2. Without the
# Python module: ASan inside an extension module loaded by an uninstrumented
# python3 needs the ASan runtime preloaded; the module's tests run in the
# normal build. No benchmarks.
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="-O1" \
  -DHYBRIDYN_SANITIZE=ON -DHYBRIDYN_FUZZ=ON -DHYBRIDYN_BUILD_BENCH=OFF -DHYBRIDYN_PYTHON=OFF \
  -DHYBRIDYN_REGENERATE=OFF > /dev/null
if [ -n "${targets:-}" ]; then
  cmake --build build-sanitize -j"$jobs" --target $targets
else
  cmake --build build-sanitize -j"$jobs"
fi
