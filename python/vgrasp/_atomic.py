"""Output files are written whole or not at all: into a temporary file beside the target,
then moved into place. On failure the partial file is removed and an ``OSError`` names the
target and the reason (one line)."""

from __future__ import annotations

import json
import os
from collections.abc import Callable


def write_atomic(path: str, write: Callable[[str], None], tmp: str | None = None) -> None:
    """Calls ``write(tmp)`` to produce the file, then replaces ``path`` with it."""
    tmp = tmp or path + ".part"
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise OSError(f"cannot write '{path}': {e.strerror or e}") from None


def write_text_atomic(path: str, text: str) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)

    write_atomic(path, write)


def write_json_atomic(path: str, data) -> None:
    """Strict JSON (no NaN or infinity), indented, with a final newline."""
    write_text_atomic(path, json.dumps(data, indent=1, allow_nan=False) + "\n")
