#!/usr/bin/env bash
# Runs every pardyn test: the C++ suite (ctest) and the Python suite (pytest).
# Installs what it needs first (scripts/install_deps.sh) and skips what is there.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
JOBS=${JOBS:-$(nproc)}
failed=0

bash scripts/install_deps.sh all || exit 1

echo "== C++: configure and build (build/)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPARDYN_BUILD_TESTS=ON -DPARDYN_BUILD_BENCHMARKS=ON -DPARDYN_BUILD_EXAMPLES=ON >/dev/null || exit 1
cmake --build build -j "$JOBS" || exit 1

# Extra stages (sanitizers, firmware, fuzzing) register themselves in scripts/stages/.
for stage in scripts/stages/*.sh; do
  [ -f "$stage" ] || continue
  echo "== stage: $stage"
  bash "$stage" || failed=1
done

echo "== Python: pip install . and pytest"
python3 -m pip install -q --disable-pip-version-check --no-build-isolation . || failed=1

echo "== ctest (build/)"
(cd build && ctest --output-on-failure -j "$JOBS") || failed=1

echo "== pytest"
(cd "$ROOT/tests/python" && python3 -m pytest -q -p no:cacheprovider .)
rc=$?
[ $rc -ne 0 ] && failed=1
exit $failed
