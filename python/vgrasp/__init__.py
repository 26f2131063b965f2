"""vgrasp: vision-based planning of fingertip grasps of unknown planar objects.

The algorithms live in the C++ core (``vgrasp._core``); this package re-exports them and
adds configuration handling, the command line, experiments and figures.

Quick start::

    import vgrasp
    result = vgrasp.plan("object.png", seed=(320, 240))
    print(result.quality, result.g)
    json_dict = result.to_dict()
"""

from ._core import (  # noqa: F401  (re-exports)
    FINGER_NAMES,
    Config,
    ConfigError,
    Contour,
    Error,
    ExhaustiveConfig,
    ExhaustiveResult,
    Finger,
    GAConfig,
    GAResult,
    GeneticAlgorithm,
    GraspEvaluation,
    GraspQuality,
    Hand,
    HandConfig,
    InputError,
    ObjectSpec,
    PlanResult,
    Planner,
    PlanTiming,
    QualityConfig,
    RenderParams,
    Segmentation,
    Trajectory,
    TrajectoryConfig,
    VisionConfig,
    __version__,
    exhaustive_search,
    extract_contour,
    frame_for_outline,
    object_names,
    object_spec,
    plan_trajectories,
    read_image,
    render_object,
    segment,
    solve_forces,
    to_grey,
    write_image,
)
from .config import load_config  # noqa: F401
from .outline import read_outline  # noqa: F401
from .plan import Plan, plan, plan_contour  # noqa: F401
from .objects import render_paper_object  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]
