import json
import os
import subprocess
import sys

import numpy as np
import pytest
import vgrasp


@pytest.fixture(scope="session")
def objects_dir(tmp_path_factory):
    """The nine paper objects rendered once as PNG files, with objects.json."""
    d = tmp_path_factory.mktemp("objects")
    from vgrasp.objects import write_paper_objects

    write_paper_objects(str(d))
    return d


@pytest.fixture(scope="session")
def manifest(objects_dir):
    with open(objects_dir / "objects.json") as f:
        return json.load(f)


@pytest.fixture(scope="session")
def hexagon():
    """(rgb image, true outline px, true centroid) of the hexagon."""
    return vgrasp.render_paper_object("hexagon")


def run_cli(*args, cwd=None):
    """Runs the command line in a subprocess; returns (code, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-m", "vgrasp.cli", *map(str, args)], capture_output=True, text=True,
                       cwd=cwd, timeout=300, env={**os.environ, "MPLBACKEND": "Agg"})
    return p.returncode, p.stdout, p.stderr


def assert_clean_error(code, err, expected_code, *fragments):
    """A failure is one line on stderr, no traceback, the documented exit code."""
    assert code == expected_code, err
    assert "Traceback" not in err
    lines = [ln for ln in err.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("vgrasp: "), err
    for frag in fragments:
        assert frag in lines[0], lines[0]


def circle_outline(cx=320.0, cy=240.0, r=90.0, n=360):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1)
