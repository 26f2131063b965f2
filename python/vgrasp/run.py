"""The embedded controller from Python: the same run as ``vgrasp-controller``.

``vgrasp.run(driver="udp://127.0.0.1:5600")`` runs a whole grasp -- camera frames, the
plan, the execution -- through the real-time loop against the driver (``"sim"``: the
simulated hand in-process, in lockstep; ``"udp://HOST:PORT"``: a hand controller such as
``vgrasp-hand-emulator``) and returns the result as a dict (the JSON line the controller
prints), with the typed C++ result behind it as attributes: ``r["exit_code"]`` and
``r.exit_code``, ``r["link"]["accepted"]`` and ``r.link.accepted``, ``r.report`` (the
ExecutionReport). The exit code follows the README's table: 0 success, 3 no feasible
grasp, 4 execution failed, 5 safety stop, 6 refused without real-time guarantees.
``vgrasp.bare_sleep_loop()`` returns its result the same way: a BareRunResult, a dict of the
``--bare-loop`` line with the typed ``BareLoopResult`` behind it.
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

__all__ = ["run", "RunResult", "BareRunResult", "bare_sleep_loop", "executable"]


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


class _TypedResult(dict):
    """A dict of a JSON line the C++ side prints, with the typed C++ result behind it as
    attributes. Subclasses name the result they wrap."""

    def __init__(self, result: Any):
        super().__init__(json.loads(result.to_json()))
        self._result = result

    def __getattr__(self, name: str) -> Any:
        if name == "_result":  # not yet set (copying, unpickling): no recursion
            raise AttributeError(name)
        return getattr(self._result, name)

    def __dir__(self):
        return sorted(set(super().__dir__()) | {n for n in dir(self._result) if not n.startswith("_")})

    def __reduce__(self):  # pickles (and copies) as the plain dict: the C++ object stays here
        return (dict, (dict(self),))

    def to_dict(self) -> dict[str, Any]:
        return dict(self)

    def to_json(self) -> str:
        """The JSON line the C++ side prints, byte for byte."""
        return self._result.to_json()


class RunResult(_TypedResult):
    """The controller's result: a dict of the JSON line ``vgrasp-controller`` prints
    (``r["exit_code"]``, ``json.dumps(r)``), and the typed ``_core.ControllerResult`` behind
    it as attributes (``r.exit_code``, ``r.timing.jitter_p99_us``, ``r.report``)."""

    def __init__(self, result: _core.ControllerResult):
        super().__init__(result)


class BareRunResult(_TypedResult):
    """A bare loop's result: a dict of the JSON line ``vgrasp-controller --bare-loop`` prints
    (``r["event"]``, ``r["cycles"]``), and the typed ``_core.BareLoopResult`` behind it as
    attributes (``r.sched_fifo``, ``r.mlockall``, ``r.timing.cycles``)."""

    def __init__(self, result: _core.BareLoopResult):
        super().__init__(result)


def run(driver: str | None = None, config: ConfigLike = None, log: str | None = None,
        idle_s: float = 0.0) -> RunResult:
    """Runs the controller; ``driver`` and ``log`` override the configuration's [driver]."""
    cfg = load_config(config)
    # Signal handlers can only be installed from the main thread; elsewhere the caller's
    # own handling stays in place.
    main = threading.current_thread() is threading.main_thread()
    return RunResult(_core.run_controller(cfg, driver, log, float(idle_s), main))


def bare_sleep_loop(period_ms: float = 1.0, seconds: float = 1.0, fifo: bool = False) -> BareRunResult:
    """The machine's bare wake-up latency: a clock_nanosleep loop with nothing in it (with fifo: under
    SCHED_FIFO with locked memory, as the controller's real-time thread). The figures of vgrasp-controller
    --bare-loop, as a BareRunResult (a dict of that line, the typed result as attributes)."""
    return BareRunResult(_core.bare_sleep_loop(period_ms, seconds, fifo))
