#!/bin/sh
# The runtime, the command line and their tests built from the checked-in
# generated/ alone, as on a machine without GiNaC (in build-nogen/): the
# generator is switched off, and nothing in the build may need it. Without
# the Python module, to keep CI short: it is the same module as in the normal
# build, where its tests run (without hybridyn-gen, Model.from_file raises
# RuntimeError saying to install the generator; python/tests cover that).
set -eu
cd "$(dirname "$0")/.."
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S . -B build-nogen -DCMAKE_BUILD_TYPE=Release -DHYBRIDYN_GENERATOR=OFF -DHYBRIDYN_BUILD_BENCH=OFF -DHYBRIDYN_PYTHON=OFF > /dev/null
cmake --build build-nogen -j"$jobs"
if [ -e build-nogen/bin/hybridyn-gen ]; then
  echo "no_generator: hybridyn-gen was built although the generator is off" >&2
  exit 1
fi
ctest --test-dir build-nogen --output-on-failure -j"$jobs"
