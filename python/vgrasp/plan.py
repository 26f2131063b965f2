"""One call from an image (or an outline) to a planned grasp, and its JSON form.

``plan(image, seed=(x, y), config=None)`` and ``plan_contour(points, config=None)`` return
a :class:`Plan`, whose ``to_dict()`` is the JSON that ``vgrasp plan`` writes (keys fixed by
docs/plan-json.md). Image-frame pixels throughout.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Sequence
from typing import Any, Union

import numpy as np

from ._core import InputError, Planner, PlanResult, __version__
from .config import ConfigLike, config_to_dict, load_config
from .outline import read_outline

ImageLike = Union[str, "os.PathLike[str]", np.ndarray]


class Plan:
    """A planned grasp: the core's :class:`PlanResult` plus where it came from."""

    def __init__(self, result: PlanResult, config, image_path: str | None, contour_path: str | None,
                 image: np.ndarray | None = None):
        self.result = result
        self.config = config
        self.image_path = image_path
        self.contour_path = contour_path
        self.image = image  #: the image planned on (array), when there was one
        self.decode_ms = 0.0  #: reading the image file, when the plan was given a path

    @property
    def epsilon(self) -> float:
        """Ferrari-Canny epsilon of the grasp at quality.friction (0: not force closure)."""
        return float(self.result.grasp.epsilon)

    @property
    def warning(self) -> str | None:
        """One line when force closure was required and none was found; None otherwise."""
        return self.result.warning or None

    # Short-hands users reach for first.
    @property
    def feasible(self) -> bool:
        return bool(self.result.feasible)

    @property
    def quality(self) -> float:
        return float(self.result.grasp.Q)

    Q = quality

    @property
    def g(self) -> list:
        return list(self.result.grasp.g)

    @property
    def contacts(self) -> np.ndarray:
        return self.result.grasp.contacts

    @property
    def forces(self) -> list:
        return list(self.result.grasp.forces)

    def to_dict(self, include_contour: bool = False) -> dict:
        """The plan as the JSON-ready dict of docs/plan-json.md (contour and normals on request)."""
        r = self.result
        cfg = config_to_dict(self.config)
        if r.from_image:
            inp: dict = {"image": self.image_path, "seed": [float(r.seed[0]), float(r.seed[1])]}
        else:
            inp = {"contour": self.contour_path}
        contour = r.contour
        obj: dict = {
            "centroid": list(map(float, contour.centroid)),
            "area_px": int(r.area_px),
            "contour_length_px": float(contour.length),
            "contour_points": int(len(contour)),
        }
        if r.from_image:
            obj["image_size"] = [int(r.image_width), int(r.image_height)]
            obj["object_grey"] = float(r.object_grey)
            obj["background_grey"] = float(r.background_grey)
        if include_contour:
            obj["contour"] = contour.points.tolist()
            obj["normals"] = contour.normals.tolist()
        hand = {
            "force_limit": float(r.hand.force_limit),
            "frame": list(map(float, r.frame)),
            "fingers": [
                {
                    "name": f.name,
                    "start": list(map(float, f.start)),
                    "range_centre": list(map(float, f.range_centre)),
                    "range_polygon": f.range_polygon.tolist(),
                    "tip_radius": float(f.tip_radius),
                }
                for f in r.hand.fingers
            ],
        }
        ga = dict(cfg["ga"])
        ga.update(
            {
                "evaluations": int(r.ga.evaluations),
                "best_quality": float(r.ga.best_q),
                "ga_quality": float(r.ga.ga_q),
                "polish_evaluations": int(r.ga.polish_evaluations),
                "history_best": [float(x) for x in r.ga.history_best],
                "history_mean": [float(x) for x in r.ga.history_mean],
                "operator_counts": dict(r.ga.operator_counts),
                "islands_used": int(r.ga.islands),
                "polished_elites": int(r.ga.polished_elites),
            }
        )
        grasp = grasp_dict(r.grasp)
        trajs = r.trajectories if r.feasible else None
        t = r.timing
        return {
            "version": __version__,
            "input": inp,
            "object": obj,
            "hand": hand,
            "quality": dict(cfg["quality"]),
            "vision": dict(cfg["vision"]),
            "trajectory_config": dict(cfg["trajectory"]),
            "ga": ga,
            "feasible": bool(r.feasible),
            "warning": r.warning or None,
            "grasp": grasp,
            # four entries always, thumb first; empty (null) when no grasp is feasible
            "trajectories": [tr.points.tolist() for tr in trajs] if trajs else [[] for _ in range(4)],
            "precontact_index": [int(tr.precontact_index) for tr in trajs] if trajs else [None] * 4,
            "trajectories_clear": [bool(tr.clear) for tr in trajs] if trajs else [None] * 4,
            "timing_ms": {
                "vision": float(t.vision_ms),
                "plan": float(t.plan_ms),
                "trajectory": float(t.trajectory_ms),
                "total": float(t.total_ms) + self.decode_ms,
                "decode": float(t.decode_ms) + self.decode_ms,
                "setup": float(t.setup_ms),
                "ga": float(t.ga_ms),
                "polish": float(t.polish_ms),
                "epsilon": float(t.epsilon_ms),
                "trajectories": float(t.trajectory_ms),
            },
        }

    def __repr__(self) -> str:
        g = ", ".join(f"{x:.3f}" for x in self.g)
        return f"<vgrasp.Plan feasible={self.feasible} Q={self.quality:.4f} g=[{g}]>"


def grasp_dict(e) -> dict:
    """The "grasp" part of the plan JSON for one evaluation of the quality (a GraspEvaluation)."""
    return {
        "s": [float(x) for x in e.s],
        "contacts": e.contacts.tolist(),
        "inward_normals": e.inward_normals.tolist(),
        "forces": [float(x) for x in e.forces],
        "forces_feasible": bool(e.forces_feasible),
        "quality": float(e.Q),
        "g": [float(x) for x in e.g],
        "cos_psi": [float(x) for x in e.cos_psi],
        "range_ratio": [float(x) for x in e.range_ratio],
        "tip_fits": [bool(x) for x in e.tip_fits],
        "epsilon": float(e.epsilon),
        "force_closure": bool(e.epsilon > 0.0),
    }


def _with_seed(config: ConfigLike, random_seed: int | None):
    cfg = load_config(config)
    if random_seed is not None:
        if not isinstance(random_seed, (int, np.integer)) or isinstance(random_seed, bool) \
                or not 0 <= int(random_seed) < 2**63:
            from ._core import ConfigError

            raise ConfigError(f"ga.random_seed: expected an integer from 0 to 2^63 - 1, got {random_seed!r}")
        cfg = cfg.copy()
        cfg.ga.random_seed = int(random_seed)
    return cfg


def _seed_pair(seed: Any) -> tuple[float, float]:
    try:
        x, y = seed
        return float(x), float(y)
    except (TypeError, ValueError):
        raise InputError(f"seed: expected a point (x, y), got {seed!r}") from None


_default_planners = threading.local()


def _planner_for(config: ConfigLike, cfg) -> Planner:
    """A Planner for cfg. With the default configuration (config None) each thread keeps one
    and reuses it with the plan's seed: a new Planner's working memory is fresh memory, which
    costs about 0.3 ms of a plan (measured from Python on the 640 x 480 hexagon). Any other
    configuration gets a new Planner; hold a ``vgrasp.Planner`` to reuse one."""
    if config is not None:
        return Planner(cfg)
    planner = getattr(_default_planners, "planner", None)
    if planner is None:
        planner = _default_planners.planner = Planner(cfg)
    planner.set_random_seed(cfg.ga.random_seed)
    return planner


def plan(image: ImageLike, seed: Sequence[float], config: ConfigLike = None,
         random_seed: int | None = None) -> Plan:
    """Plans a grasp on an image (a path, or a uint8 H x W / H x W x 3 RGB array).

    ``seed`` is the point (x, y) inside the object where a user would click (§4).
    ``random_seed`` overrides ``[ga] random_seed``. Raises InputError / ConfigError.
    With the default configuration the calling thread's Planner (and its working memory)
    is reused from call to call.
    """
    cfg = _with_seed(config, random_seed)
    s = _seed_pair(seed)
    if isinstance(image, (str, os.PathLike)):
        path = os.fspath(image)
        from ._core import read_image

        t0 = time.perf_counter()
        arr = read_image(path)
        decode_ms = (time.perf_counter() - t0) * 1e3
        p = Plan(_plan_image(config, cfg, arr, s), cfg, path, None, arr)
        p.decode_ms = decode_ms
        return p
    if not isinstance(image, np.ndarray):
        raise InputError(f"image: expected a path or a numpy uint8 array, got {type(image).__name__}")
    arr = np.ascontiguousarray(image)
    return Plan(_plan_image(config, cfg, arr, s), cfg, None, None, arr)


def _plan_image(config: ConfigLike, cfg, arr: np.ndarray, s: tuple[float, float]) -> PlanResult:
    planner = _planner_for(config, cfg)
    try:
        return planner.plan_image(arr, s)
    except BaseException:
        if config is None:  # a failed plan leaves nothing behind: the next one starts afresh
            _default_planners.planner = None
        raise


def plan_contour(points: np.ndarray | Sequence[Sequence[float]] | str | os.PathLike[str],
                 config: ConfigLike = None, random_seed: int | None = None) -> Plan:
    """Plans a grasp on an outline (N x 2 pixels, or a JSON/CSV outline file) without vision.

    The centre of mass is the polygon's area centroid; the default hand is laid out in the
    frame of :func:`vgrasp.frame_for_outline`.
    """
    cfg = _with_seed(config, random_seed)
    path = None
    if isinstance(points, (str, os.PathLike)):
        path = os.fspath(points)
        points = read_outline(path)
    arr = np.asarray(points, dtype=np.float64) if not isinstance(points, np.ndarray) else points
    return Plan(Planner(cfg).plan_contour(arr), cfg, None, path)
