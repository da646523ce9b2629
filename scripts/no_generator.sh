#!/bin/sh
# The runtime, the command line and their tests built from the checked-in
# generated/ alone, as on a machine without GiNaC (in build-nogen/): the
# generator is switched off, and nothing in the build may need it. The
# Python module is built too (where pybind11 and NumPy are found): its tests
# of Model.from_file are skipped, since without hybridyn-gen it can load no
# model file (it raises RuntimeError saying to install the generator).
set -eu
cd "$(dirname "$0")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build-nogen -DCMAKE_BUILD_TYPE=Release -DHYBRIDYN_GENERATOR=OFF -DHYBRIDYN_BUILD_BENCH=OFF > /dev/null
cmake --build build-nogen -j"$jobs"
if [ -e build-nogen/bin/hybridyn-gen ]; then
  echo "no_generator: hybridyn-gen was built although the generator is off" >&2
  exit 1
fi
ctest --test-dir build-nogen --output-on-failure -j"$jobs"
