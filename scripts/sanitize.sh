#!/bin/sh
# The test suite built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (build-sanitize/, scripts/sanitized_build.sh),
# then run. Any report fails the run. The fuzz targets are built in the same
# folder, so scripts/fuzz.sh afterwards builds nothing more; there the seed
# corpus and the regression inputs are replayed as tests (fuzz_replay.*).
set -eu
cd "$(dirname "$0")/.."
targets=""
. scripts/sanitized_build.sh
ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
