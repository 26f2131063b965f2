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
    BareLoopResult,
    CameraConfig,
    CameraFaults,
    CameraModel,
    Config,
    ConfigError,
    Contour,
    ControllerResult,
    DriverConfig,
    Error,
    ExecutionConfig,
    ExecutionReport,
    ExhaustiveConfig,
    ExhaustiveResult,
    Finger,
    FingerConfig,
    FingerKinematics,
    GAConfig,
    GAResult,
    GeneticAlgorithm,
    GraspEvaluation,
    GraspQuality,
    Hand,
    HandConfig,
    HandKinematics,
    InputError,
    LinkCounters,
    ObjectSpec,
    Planner,
    PlanResult,
    PlanTiming,
    QualityConfig,
    RealismConfig,
    RealtimeGrant,
    RenderParams,
    SceneConfig,
    Segmentation,
    SimulationConfig,
    TimingSummary,
    Trajectory,
    TrajectoryConfig,
    TrialOutcome,
    TrialRecording,
    TrialSpec,
    VisionConfig,
    __version__,
    config_fields,
    config_sections,
    default_hand_geometry,
    detect_leds,
    exhaustive_search,
    extract_contour,
    ferrari_canny_epsilon,
    find_object_seed,
    first_camera_frame,
    frame_for_outline,
    limit_simd_path,
    object_names,
    object_spec,
    plan_trajectories,
    random_trial,
    read_image,
    render_object,
    run_trial,
    segment,
    simd_path,
    solve_forces,
    to_grey,
    write_image,
)
from .config import load_config  # noqa: F401
from .objects import render_paper_object  # noqa: F401
from .outline import read_outline  # noqa: F401
from .plan import Plan, plan, plan_contour  # noqa: F401
from .run import BareRunResult, RunResult, bare_sleep_loop, executable, run  # noqa: F401
from .simulate import Trial, simulate  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]
