#!/usr/bin/env bash
# Runs every test: the C++ core's GoogleTest suites through ctest, then pytest on the
# installed package. Expects scripts/setup.sh to have run.
#   QUICK=1 bash scripts/test.sh   leaves out the slow tests (ctest -E Slow, pytest -m "not slow")
#   SANITIZE=1 bash scripts/test.sh
#                                  instead: the GoogleTest suites only, built with AddressSanitizer and
#                                  UBSan (-DVGRASP_SANITIZE=ON) in build/asan; a separate command, too
#                                  slow for every run on two cores (the build alone takes minutes).
#                                  Extra arguments then go to ctest (e.g. -R RtLoop).
# Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-2}
if [[ -n "${SANITIZE:-}" ]]; then
  cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVGRASP_BUILD_TESTS=ON \
    -DVGRASP_BUILD_PYTHON=OFF -DVGRASP_WERROR=ON -DVGRASP_SANITIZE=ON >/dev/null
  cmake --build build/asan -j "$JOBS"
  # halt_on_error: the first report fails the test; leaks are reported too.
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1} \
    UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    ctest --test-dir build/asan --output-on-failure -j "$JOBS" --timeout 600 "$@"
  exit 0
fi
bash scripts/format.sh --check  # the C++ sources as clang-format writes them
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DVGRASP_BUILD_TESTS=ON -DVGRASP_BUILD_PYTHON=OFF \
  -DVGRASP_WERROR=ON >/dev/null
cmake --build build/cpp -j "$JOBS"
if [[ -n "${QUICK:-}" ]]; then
  ctest --test-dir build/cpp --output-on-failure -j "$JOBS" -E Slow
  .venv/bin/ruff check python tests bench
  .venv/bin/python -m pytest -m "not slow" "$@"
else
  ctest --test-dir build/cpp --output-on-failure -j "$JOBS"
  .venv/bin/ruff check python tests bench
  .venv/bin/python -m pytest "$@"
fi
