#!/usr/bin/env bash
# Regenerates python/vgrasp/_core.pyi, the type stubs of the C++ module, from the installed
# module with the pybind11-stubgen that the test extra pins. Run it after changing a binding
# and reinstalling; tests/python/test_stubs.py fails while the committed stubs differ.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-.venv/bin/python}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$PY" -m pybind11_stubgen vgrasp._core -o "$out" >/dev/null 2>&1 || {
  echo "generate_stubs: pybind11-stubgen failed (is the test extra installed? pip install -e '.[test]')" >&2
  exit 1
}
cp "$out/vgrasp/_core.pyi" python/vgrasp/_core.pyi
echo "generate_stubs: wrote python/vgrasp/_core.pyi"
