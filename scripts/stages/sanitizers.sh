#!/usr/bin/env bash
# Stage of scripts/test.sh: the whole C++ test suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-fno-sanitize-recover=all: the first finding fails the test),
# in its own build tree build-asan/. Eigen's own assertions stay on (no NDEBUG), so an
# out-of-range coefficient access fails too. -O0 -g1: the dual-number Carpal tests compile
# at least twice as fast as at -O1 under ASan (80 s vs > 150 s of CPU); the programs that
# simulate or sweep for long are built at -O1 (pardyn_long_running in tests/CMakeLists.txt),
# which they run some 20x faster at. docs/robustness.md, "Sanitizers".
set -uo pipefail
cd "$(dirname "$0")/../.."
JOBS=${JOBS:-$(nproc)}
BUILD=${PARDYN_ASAN_BUILD:-build-asan}

# Every test folder with sanitized programs. Left out (the main build runs them): firmware/,
# cross-compiled for Cortex-M and run under QEMU, where no host sanitizer applies, and
# build_flags/, compile checks of the language flags and the find_package consumer.
dirs=$(for d in tests/cpp/*/; do d=${d%/}; d=${d##*/}; case $d in firmware|build_flags) ;; *) printf '%s;' "$d" ;; esac; done)
dirs=${dirs%;}

echo "-- sanitizers: configure $BUILD (ASan + UBSan, -O0 -g1, assertions on; folders: $dirs)"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" \
  -DPARDYN_TEST_DIRS="$dirs" -DPARDYN_SANITIZE=ON -DPARDYN_BUILD_TESTS=ON -DPARDYN_BUILD_BENCHMARKS=OFF -DPARDYN_BUILD_EXAMPLES=OFF \
  >/dev/null || { echo "sanitizers: configure failed"; exit 1; }
cmake --build "$BUILD" -j "$JOBS" || { echo "sanitizers: build failed"; exit 1; }

# halt_on_error + abort: any finding is a failed test; detect_leaks needs ptrace-free LSan.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

echo "-- sanitizers: ctest in $BUILD"
(cd "$BUILD" && ctest --output-on-failure -j "$JOBS") || { echo "sanitizers: tests failed under ASan/UBSan"; exit 1; }
echo "-- sanitizers: all C++ tests clean under ASan and UBSan"
