#!/usr/bin/env bash
# Builds every benchmark program of bench/ (-O3) in build-bench/ and runs them: Google
# Benchmark times, then callgrind instruction counts per kernel call (docs/performance.md).
# The comparison with Pinocchio and MuJoCo has its own script: bench/engines/run.sh.
# Not part of scripts/test.sh (nothing there runs a benchmark, and building them is a third
# of the C++ build); run it after changing a kernel or a benchmark.
#   MIN_TIME  seconds per Google Benchmark case (default 0.2)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh core
BUILD=${PARDYN_BENCH_BUILD:-build-bench}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPARDYN_BUILD_TESTS=OFF \
  -DPARDYN_BUILD_BENCHMARKS=ON -DPARDYN_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$BUILD" -j "${JOBS:-$(nproc)}"
for b in "$BUILD"/bench/*_bench; do
  echo "== $b"
  "$b" --benchmark_min_time="${MIN_TIME:-0.2}"
done
for p in "$BUILD"/bench/*_instructions; do
  echo "== $p: instructions per call (callgrind)"
  bash scripts/instructions.sh "$p"
done
