"""Structure rules of the C++ tree that a reviewer would otherwise check by eye."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_no_cpp_function_is_longer_than_120_lines():
    # Binding lists (cpp/**/bind_*.cpp) are left out by the script: they are one statement per name.
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "long_functions.py")], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, "functions over 120 lines:\n" + r.stdout + r.stderr


def test_the_scan_finds_a_long_function(tmp_path):
    # The check above could pass by finding nothing: a 130-line function must be reported.
    body = "\n".join(f"  x += {i};" for i in range(130))
    (tmp_path / "long.cpp").write_text(f"int f() {{\n  int x = 0;\n{body}\n  return x;\n}}\n")
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "long_functions.py"), str(tmp_path)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "long.cpp" in r.stdout, r.stdout + r.stderr
