"""Reading outlines for ``vgrasp plan --contour``: a JSON array of [x, y] points, or a
CSV file of x,y rows (an optional header row is skipped). Image pixels."""

from __future__ import annotations

import csv
import json
import math
import os

import numpy as np

from ._core import InputError


def read_outline(path: str | os.PathLike[str]) -> np.ndarray:
    """Reads an outline file and returns an N x 2 float64 array; raises InputError."""
    path = os.fspath(path)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InputError(f"cannot read contour file '{path}': {e.strerror or e}") from None
    except UnicodeDecodeError:
        raise InputError(f"contour file '{path}' is not text") from None
    stripped = text.strip()
    if not stripped:
        raise InputError(f"contour file '{path}' is empty")
    if stripped[0] in "[{":
        try:
            data = json.loads(stripped)
        except json.JSONDecodeError as e:
            raise InputError(f"contour file '{path}': malformed JSON ({e.msg} at line {e.lineno})") from None
        if isinstance(data, dict) and "contour" in data:
            data = data["contour"]
        rows = data
    else:
        rows = []
        for i, row in enumerate(csv.reader(stripped.splitlines())):
            if not row or all(not c.strip() for c in row):
                continue
            if i == 0 and not _is_number(row[0]):
                continue  # header
            rows.append(row)
    return _to_points(rows, path)


def _is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def _to_points(rows, path: str) -> np.ndarray:
    if not isinstance(rows, list):
        raise InputError(f"contour file '{path}': expected a list of [x, y] points")
    pts = []
    for i, r in enumerate(rows):
        if not isinstance(r, (list, tuple)) or len(r) != 2:
            raise InputError(f"contour file '{path}': point {i} is not a pair [x, y]")
        try:
            x, y = float(r[0]), float(r[1])
        except (TypeError, ValueError):
            raise InputError(f"contour file '{path}': point {i} has a non-numeric coordinate") from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise InputError(f"contour file '{path}': point {i} is not finite (NaN or infinite)")
        pts.append((x, y))
    if len(pts) < 3:
        raise InputError(f"contour file '{path}': expected at least 3 points, got {len(pts)}")
    return np.asarray(pts, dtype=np.float64)
