"""Simulated grasping trials (§6-§7): the executor of the C++ core on the MuJoCo hand.

    trials = vgrasp.simulate("hexagon", strategy="vision", trials=10, random_seed=1)
    for t in trials:
        print(t.result, t.to_dict()["outcome"])

Each trial places the object at a random position (within +-8 mm of the hand's centre) and
yaw, draws a camera pose and intrinsics within the [camera] bounds, and runs one strategy
through calibration, planning, visual servoing, contact, force control, lift and
manipulation. The outcome is judged from the simulation's truth: a *grasping failure*
when the object was not picked up, a *manipulation failure* when it was dropped while
being manipulated (paper §7.1).
"""

from __future__ import annotations

import math
import operator
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _core
from .config import ConfigLike, config_to_dict, load_config
from .outline import read_outline
from .plan import Plan

STRATEGIES = ("vision", "tactile")
SUCCESS, GRASP_FAILURE, MANIP_FAILURE = "success", "grasping failure", "manipulation failure"


def _finite(x: float, ndigits: int = 4):
    x = float(x)
    return round(x, ndigits) if math.isfinite(x) else None


def _pt(p, ndigits: int = 3) -> list:
    return [_finite(p[0], ndigits), _finite(p[1], ndigits)]


class Trial:
    """One simulated trial: the core's :class:`TrialOutcome` plus its place in a run."""

    def __init__(self, outcome: _core.TrialOutcome, config, index: int = 0, random_seed: int = 1,
                 object_name: str = ""):
        self.outcome = outcome
        self.config = config
        self.index = index
        self.random_seed = random_seed
        self.object_name = object_name or outcome.spec.object

    @property
    def report(self) -> _core.ExecutionReport:
        return self.outcome.report

    @property
    def result(self) -> str:
        """"success", "grasping failure" or "manipulation failure" (judged from the truth)."""
        if not self.outcome.picked_up:
            return GRASP_FAILURE
        if not self.outcome.held:
            return MANIP_FAILURE
        return SUCCESS

    @property
    def controller_result(self) -> str:
        """What the controller believed: "success", "grasping failure" or "manipulation failure"."""
        r = self.report
        if not r.grasped:
            return GRASP_FAILURE
        if not r.manipulated:
            return MANIP_FAILURE
        return SUCCESS

    @property
    def profile(self) -> str:
        """The realism profile the trial's world was drawn from."""
        return self.outcome.truth["profile"]

    @property
    def plan(self) -> Plan | None:
        r = self.report.plan
        return None if r is None else Plan(r, self.config, None, None, image=self.report.frame_initial)

    def to_dict(self) -> dict:
        o, r = self.outcome, self.report
        cam = o.camera
        fingers = []
        for i, f in enumerate(r.fingers):
            fingers.append({
                "name": _core.FINGER_NAMES[i],
                "jacobian_px_per_mm": [[_finite(v) for v in row] for row in np.asarray(f.jacobian)],
                "servo_iterations": int(f.servo_iterations),
                "final_image_error_px": _finite(f.final_image_error_px, 3),
                "contact": bool(f.contact),
                "approach_travel_mm": _finite(f.approach_travel_mm, 3),
                "table_found": bool(f.table_found),
                "height_correction_mm": _finite(f.height_correction_mm, 3),
                "planned_force_n": _finite(f.target_force_n),
                "measured_force_n": _finite(f.measured_force_n),
                "true_force_n": _finite(o.contact_force_n[i]),
                "range_margin_min_mm": _finite(f.range_margin_min_mm, 3),
                "out_of_range_cycles": int(f.out_of_range_cycles),
                "led_lost_frames": int(f.led_lost_frames),
            })
        plan = self.plan
        return {
            "version": _core.__version__,
            "object": self.object_name,
            "strategy": r.strategy,
            "trial": self.index,
            "random_seed": self.random_seed,
            "placement": {"position_mm": _pt(o.spec.position_mm), "yaw_deg": _finite(math.degrees(o.spec.yaw_rad), 3),
                          "mass_g": _finite(o.object_mass_g, 2)},
            "camera_truth": {"fx": _finite(cam.fx, 3), "fy": _finite(cam.fy, 3), "cx": _finite(cam.cx, 3),
                             "cy": _finite(cam.cy, 3), "R": [[_finite(v, 6) for v in row] for row in np.asarray(cam.R)],
                             "t_mm": [_finite(v, 3) for v in np.asarray(cam.t).ravel()]},
            "profile": self.profile,
            "truth": _truth_dict(o),
            "outcome": {
                "result": self.result,
                "picked_up": bool(o.picked_up),
                "held_through_manipulation": bool(o.held),
                "reason": o.reason or None,
                "judge": {k: (_finite(v, 3) if isinstance(v, float) else v) for k, v in o.judge.items()},
                "controller_result": self.controller_result,
                "controller_agrees": self.controller_result == self.result,
                "controller_grasped": bool(r.grasped),
                "controller_manipulated": bool(r.manipulated),
                "failed_phase": r.failed_phase or None,
                "failure": r.failure or None,
                "lift_height_mm": _finite(o.lift_height_mm, 3),
                "final_height_mm": _finite(o.final_height_mm, 3),
            },
            "phases": [{"name": p.name, "ok": bool(p.ok), "start_s": _finite(p.start_s), "end_s": _finite(p.end_s),
                        "message": p.message} for p in r.phases],
            "fingers": fingers,
            "seed": {"source": r.seed_source or None, "point_px": None if r.seed_px is None else _pt(r.seed_px)},
            "plan_attempts": int(r.plan_attempts),
            "range_inset_mm": _finite(r.range_inset_mm, 3),
            "grip_n": _finite(r.grip_n),
            "estimated_mass_g": _finite(r.estimated_mass_g, 2),
            "frames": {"captured": int(r.frames), "dropped": int(r.dropped_frames)},
            "plan": None if plan is None else plan.to_dict(),
            "timing": {"sim_s": _finite(o.sim_time_s, 3), "wall_s": _finite(o.wall_time_s, 3),
                       "real_time_factor": _finite(o.sim_time_s / o.wall_time_s if o.wall_time_s > 0 else 0.0, 2)},
        }


def _rounded(v, ndigits: int = 4):
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return v
    if isinstance(v, (int, float)):
        return _finite(v, ndigits)
    return [_rounded(x, ndigits) for x in v]


def _truth_dict(o) -> dict:
    """The trial's drawn realism and the truth oracles (never read by the controller)."""
    d = {k: _rounded(v) for k, v in o.truth.items() if k != "profile"}
    d["preshape_led_error_px"] = [_finite(v, 3) for v in o.preshape_led_error_px]
    d["contact_error_mm"] = [_finite(v, 3) for v in o.contact_error_mm]
    d["preshape_tip_height_mm"] = [_finite(v, 3) for v in o.preshape_tip_height_mm]
    return d


def _spec_for(obj: str | np.ndarray | Sequence, strategy: str, seed: int, offset_mm: float):
    """A random trial for a paper object's name, an outline file (mm) or an array of points (mm)."""
    if strategy not in STRATEGIES:
        raise _core.InputError(f"strategy: expected one of {', '.join(STRATEGIES)}, got '{strategy}'")
    if isinstance(obj, str) and obj in _core.object_names():
        return _core.random_trial(obj, strategy, seed, offset_mm), obj
    if isinstance(obj, (str, os.PathLike)):
        path = os.fspath(obj)
        if not os.path.exists(path):
            known = ", ".join(_core.object_names())
            raise _core.InputError(f"object: '{path}' is neither a paper object ({known}) nor an outline file")
        pts = read_outline(path)
        name = os.path.splitext(os.path.basename(path))[0]
    else:
        pts, name = np.asarray(obj, dtype=float), "outline"
    spec = _core.random_trial("hexagon", strategy, seed, offset_mm)
    spec.outline_mm = pts
    spec.object = name
    return spec, name


def trial_seed(random_seed: int, index: int) -> int:
    """The seed of trial `index` of a run: distinct, reproducible, independent of the object."""
    return int(random_seed) * 1000003 + int(index)


def check_random_seed(random_seed, trials: int = 1) -> int:
    """The run's seed as an int, or InputError: every trial's seed must fit the core's uint64."""
    try:
        seed = operator.index(random_seed)
    except TypeError:
        raise _core.InputError(f"random_seed: expected an integer, got {random_seed!r}") from None
    top = (2**64 - 1 - (int(trials) - 1)) // 1000003
    if not 0 <= seed <= top:
        raise _core.InputError(f"random_seed: expected an integer from 0 to {top}, got {seed}")
    return seed


def simulate(obj, strategy: str = "vision", trials: int = 1, random_seed: int = 1, config: ConfigLike = None,
             faults: _core.CameraFaults | None = None, keep_frames: bool = False, offset_mm: float = 8.0,
             jobs: int = 1, progress: Callable[[Trial], None] | None = None,
             profile: str | None = None) -> list[Trial]:
    """Runs `trials` randomised trials of one strategy on one object.

    profile: the realism profile ("ideal", "realistic", "harsh"; default: the
    configuration's, "realistic" unless it says otherwise), applied before its keys.

    obj: a paper object's name, an outline file (JSON/CSV, millimetres) or an N x 2 array (mm).
    jobs: trials run in this many threads (the core releases the GIL).
    progress: called with each finished trial.
    """
    if trials < 1:
        raise _core.InputError(f"trials: expected at least 1, got {trials}")
    if jobs < 1:
        raise _core.InputError(f"jobs: expected at least 1, got {jobs}")
    random_seed = check_random_seed(random_seed, trials)
    cfg = load_config(config, profile=profile)
    specs = []
    name = ""
    for i in range(trials):
        spec, name = _spec_for(obj, strategy, trial_seed(random_seed, i), offset_mm)
        if faults is not None:
            spec.faults = faults
        spec.keep_frames = keep_frames
        specs.append(spec)
    return run_specs(specs, cfg, name, random_seed, jobs, progress)


def run_specs(specs: Iterable, cfg, name: str, random_seed: int, jobs: int = 1,
              progress: Callable[[Trial], None] | None = None) -> list[Trial]:
    specs = list(specs)

    def one(i_spec):
        i, spec = i_spec
        t = Trial(_core.run_trial(spec, cfg), cfg, index=i, random_seed=random_seed, object_name=name)
        if progress is not None:
            progress(t)
        return t

    if jobs == 1:
        return [one(x) for x in enumerate(specs)]
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(one, enumerate(specs)))


def config_dict(cfg) -> dict:
    return config_to_dict(cfg)
