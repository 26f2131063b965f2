"""The embedded controller from Python: the same run as ``vgrasp-controller``.

``vgrasp.run(driver="udp://127.0.0.1:5600")`` runs a whole grasp -- camera frames, the
plan, the execution -- through the real-time loop against the driver (``"sim"``: the
simulated hand in-process, in lockstep; ``"udp://HOST:PORT"``: a hand controller such as
``vgrasp-hand-emulator``) and returns the result as a dict (the JSON line the controller
prints). ``result["exit_code"]`` follows the README's table: 0 success, 3 no feasible
grasp, 4 execution failed, 5 safety stop, 6 refused without real-time guarantees.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import threading
from typing import Any

from . import _core
from .config import ConfigLike, load_config

__all__ = ["run", "bare_sleep_loop", "executable"]


def executable(name: str) -> str:
    """Path of an executable installed with vgrasp (``vgrasp-controller``,
    ``vgrasp-hand-emulator``): beside the Python interpreter (a virtual environment's
    bin/), then $VGRASP_BIN_DIR, then PATH. Raises FileNotFoundError naming it."""
    places = [os.path.dirname(sys.executable), os.environ.get("VGRASP_BIN_DIR", "")]
    for d in places:
        p = os.path.join(d, name) if d else ""
        if p and os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    found = shutil.which(name)
    if found:
        return found
    raise FileNotFoundError(f"{name}: not found beside {sys.executable} nor on PATH (is vgrasp installed?)")


def run(driver: str | None = None, config: ConfigLike = None, log: str | None = None,
        idle_s: float = 0.0) -> dict[str, Any]:
    """Runs the controller; ``driver`` and ``log`` override the configuration's [driver]."""
    cfg = load_config(config)
    # Signal handlers can only be installed from the main thread; elsewhere the caller's
    # own handling stays in place.
    main = threading.current_thread() is threading.main_thread()
    text = _core.run_controller(cfg, driver, log, float(idle_s), main)
    return json.loads(text)


def bare_sleep_loop(period_ms: float = 1.0, seconds: float = 1.0, fifo: bool = False) -> dict[str, Any]:
    """The machine's bare wake-up latency: a clock_nanosleep loop with nothing in it (with fifo: under
    SCHED_FIFO with locked memory, as the controller's real-time thread). The figures of vgrasp-controller
    --bare-loop, as a dict."""
    return json.loads(_core.bare_sleep_loop(period_ms, seconds, fifo))
