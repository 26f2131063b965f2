"""The committed type stubs are what the pinned generator writes for the installed module."""

import pathlib
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[2]


def test_committed_stubs_match_the_module(tmp_path):
    committed = REPO / "python" / "vgrasp" / "_core.pyi"
    run = subprocess.run([sys.executable, "-m", "pybind11_stubgen", "vgrasp._core", "-o", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"pybind11-stubgen (the test extra's) failed: {run.stderr[-2000:]}"
    generated = (tmp_path / "vgrasp" / "_core.pyi").read_text()
    assert generated == committed.read_text(), (
        "python/vgrasp/_core.pyi differs from the module's bindings: run scripts/generate_stubs.sh")
