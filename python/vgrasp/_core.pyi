"""
vgrasp core: vision, grasp quality, genetic algorithm, trajectories, execution, simulation (C++)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['CameraFaults', 'CameraModel', 'Config', 'ConfigError', 'Contour', 'Error', 'ExecutionReport', 'ExhaustiveConfig', 'ExhaustiveResult', 'FINGER_NAMES', 'Finger', 'FingerGeometry', 'FingerKinematics', 'FingerReport', 'GAConfig', 'GAResult', 'GeneticAlgorithm', 'GraspEvaluation', 'GraspQuality', 'Hand', 'HandConfig', 'HandGeometry', 'HandKinematics', 'InputError', 'ObjectSpec', 'PhaseReport', 'PlanResult', 'PlanTiming', 'Planner', 'QualityConfig', 'RenderParams', 'Segmentation', 'Trajectory', 'TrajectoryConfig', 'TrialOutcome', 'TrialRecording', 'TrialSpec', 'VisionConfig', 'bare_sleep_loop', 'default_hand_geometry', 'detect_leds', 'exhaustive_search', 'extract_contour', 'ferrari_canny_epsilon', 'find_object_seed', 'first_camera_frame', 'frame_for_outline', 'object_names', 'object_spec', 'parse_udp_url', 'plan_trajectories', 'random_trial', 'read_image', 'render_object', 'run_controller', 'run_trial', 'segment', 'solve_forces', 'to_grey', 'write_image']
class Error(RuntimeError):
    pass
class InputError(Error):
    pass
class ConfigError(Error):
    pass
class VisionConfig:
    """
    [vision] section: segmentation and contour (pixels).
    """
    flood_range: str
    def __init__(self) -> None:
        ...
    @property
    def band_px(self) -> float:
        ...
    @band_px.setter
    def band_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def connectivity(self) -> int:
        ...
    @connectivity.setter
    def connectivity(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def flood_tolerance(self) -> int:
        ...
    @flood_tolerance.setter
    def flood_tolerance(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def median_size(self) -> int:
        ...
    @median_size.setter
    def median_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_area_px(self) -> int:
        ...
    @min_area_px.setter
    def min_area_px(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def normal_width_px(self) -> float:
        ...
    @normal_width_px.setter
    def normal_width_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sample_spacing_px(self) -> float:
        ...
    @sample_spacing_px.setter
    def sample_spacing_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def smoothing_sigma_px(self) -> float:
        ...
    @smoothing_sigma_px.setter
    def smoothing_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HandConfig:
    """
    [hand] section (per-finger overrides only through TOML or a dict).
    """
    def __init__(self) -> None:
        ...
    @property
    def force_limit(self) -> float:
        ...
    @force_limit.setter
    def force_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_scale(self) -> float:
        ...
    @range_scale.setter
    def range_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tip_radius_px(self) -> float | None:
        ...
    @tip_radius_px.setter
    def tip_radius_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
class QualityConfig:
    """
    [quality] section.
    """
    fingertip_fit: bool
    force_model: str
    def __init__(self) -> None:
        ...
    @property
    def eps(self) -> float:
        ...
    @eps.setter
    def eps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fingertip_fit_tolerance_px(self) -> float:
        ...
    @fingertip_fit_tolerance_px.setter
    def fingertip_fit_tolerance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GAConfig:
    """
    [ga] section.
    """
    elitism: bool
    init: str
    polish: bool
    def __init__(self) -> None:
        ...
    @property
    def extrapolation_beta(self) -> float:
        ...
    @extrapolation_beta.setter
    def extrapolation_beta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def generations(self) -> int:
        ...
    @generations.setter
    def generations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_sigma(self) -> float:
        ...
    @mutation_sigma.setter
    def mutation_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mutation_sigma_final(self) -> float:
        ...
    @mutation_sigma_final.setter
    def mutation_sigma_final(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def population(self) -> int:
        ...
    @population.setter
    def population(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def random_seed(self) -> int:
        ...
    @random_seed.setter
    def random_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_crossover(self) -> float:
        ...
    @rate_crossover.setter
    def rate_crossover(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_extrapolation(self) -> float:
        ...
    @rate_extrapolation.setter
    def rate_extrapolation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_interpolation(self) -> float:
        ...
    @rate_interpolation.setter
    def rate_interpolation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_mutation(self) -> float:
        ...
    @rate_mutation.setter
    def rate_mutation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rate_replication(self) -> float:
        ...
    @rate_replication.setter
    def rate_replication(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ExhaustiveConfig:
    """
    [exhaustive] section.
    """
    def __init__(self) -> None:
        ...
    @property
    def samples(self) -> int:
        ...
    @samples.setter
    def samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class TrajectoryConfig:
    """
    [trajectory] section (pixels).
    """
    def __init__(self) -> None:
        ...
    @property
    def approach_distance_px(self) -> float:
        ...
    @approach_distance_px.setter
    def approach_distance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def clearance_px(self) -> float:
        ...
    @clearance_px.setter
    def clearance_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def points(self) -> int:
        ...
    @points.setter
    def points(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Config:
    """
    The whole configuration; sections as attributes. See docs/configuration.md.
    """
    exhaustive: ExhaustiveConfig
    ga: GAConfig
    hand: HandConfig
    quality: QualityConfig
    trajectory: TrajectoryConfig
    vision: VisionConfig
    @staticmethod
    def from_toml(text: str, source: str = '<string>') -> Config:
        """
        Parses TOML text; raises ConfigError naming the key.
        """
    @staticmethod
    def load(path: str) -> Config:
        """
        Reads a TOML file; raises ConfigError.
        """
    def __init__(self) -> None:
        ...
    def copy(self) -> Config:
        ...
    def to_toml(self) -> str:
        """
        The whole effective configuration as TOML.
        """
    def validate(self) -> None:
        """
        Raises ConfigError naming the first bad key.
        """
class Segmentation:
    """
    Result of the seeded flood fill and median filter (image pixels).
    """
    @property
    def area_px(self) -> int:
        ...
    @property
    def bbox(self) -> tuple[int, int, int, int]:
        """
        (x, y, width, height) of the region
        """
    @property
    def centroid(self) -> tuple:
        """
        mean pixel coordinate of the region (x, y)
        """
    @property
    def mask(self) -> numpy.ndarray:
        """
        uint8 H x W mask, 255 on the object
        """
    @property
    def seed_grey(self) -> int:
        ...
class Contour:
    """
    Closed sub-pixel contour parameterised by normalised arc length s in [0, 1) (image pixels): s = 0 at the smallest y (then x), counter-clockwise as displayed, outward unit normals.
    """
    @staticmethod
    def from_outline(points: typing.Any, centroid: typing.Any, spacing_px: typing.SupportsFloat | typing.SupportsIndex = 1.0, normal_width_px: typing.SupportsFloat | typing.SupportsIndex = 6.0) -> Contour:
        """
        Builds a contour from an N x 2 outline and the centre of mass.
        """
    def __len__(self) -> int:
        ...
    def normal_at(self, s: typing.SupportsFloat | typing.SupportsIndex) -> tuple:
        """
        outward unit normal at s
        """
    def point_at(self, s: typing.SupportsFloat | typing.SupportsIndex) -> tuple:
        """
        alpha(s)
        """
    @property
    def centroid(self) -> tuple:
        ...
    @property
    def length(self) -> float:
        """
        arc length in px
        """
    @property
    def max_radius(self) -> float:
        """
        largest distance from the centroid to a sample (L)
        """
    @property
    def min_radius(self) -> float:
        """
        smallest distance from the centroid to a sample (l)
        """
    @property
    def normals(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        N x 2 outward unit normals
        """
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        N x 2 samples
        """
class Finger:
    """
    One finger: start, range (centre and polygon) and fingertip radius, in image pixels.
    """
    def range_extent(self, dx: typing.SupportsFloat | typing.SupportsIndex, dy: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        r(theta): distance from the range centre to its boundary in direction (dx, dy).
        """
    def range_ratio(self, point: typing.Any) -> float:
        """
        rho = |p - d| / r(theta): 0 at the range centre, 1 on its boundary.
        """
    @property
    def name(self) -> str:
        ...
    @property
    def range_centre(self) -> tuple:
        ...
    @property
    def range_polygon(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def start(self) -> tuple:
        ...
    @property
    def tip_radius(self) -> float:
        ...
class Hand:
    """
    The four fingers (thumb, index, middle, ring) and the force limit.
    """
    @staticmethod
    def for_frame(x0: typing.SupportsFloat | typing.SupportsIndex, y0: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, height: typing.SupportsFloat | typing.SupportsIndex, config: HandConfig = ...) -> Hand:
        """
        The default hand laid out in a frame (image pixels), with the configuration's overrides.
        """
    @staticmethod
    def for_image(width: typing.SupportsInt | typing.SupportsIndex, height: typing.SupportsInt | typing.SupportsIndex, config: HandConfig = ...) -> Hand:
        """
        The default hand for a width x height image.
        """
    @property
    def fingers(self) -> list[Finger]:
        ...
    @property
    def force_limit(self) -> float:
        ...
class GraspEvaluation:
    """
    Q, its factors g1..g5 and the quantities behind them (image px).
    """
    @property
    def Q(self) -> float:
        ...
    @property
    def contacts(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def cos_psi(self) -> list[float]:
        ...
    @property
    def forces(self) -> list[float]:
        """
        [m0 = 1, m1, m2, m3]
        """
    @property
    def forces_feasible(self) -> bool:
        ...
    @property
    def g(self) -> list[float]:
        ...
    @property
    def inward_normals(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def range_ratio(self) -> list[float]:
        ...
    @property
    def s(self) -> tuple:
        ...
    @property
    def tip_fits(self) -> list[bool]:
        """
        per contact: the fingertip touching there stays out of the object
        """
class GraspQuality:
    """
    Q = g1 g2 g3 g4 g5 of a contour, a hand and [quality] settings.
    """
    def __call__(self, s: typing.Any) -> float:
        """
        Q alone for s = (s0, s1, s2, s3).
        """
    def __init__(self, contour: Contour, hand: Hand, config: QualityConfig = ...) -> None:
        ...
    def evaluate(self, s: typing.Any) -> GraspEvaluation:
        """
        Q with every component.
        """
    def samples_in_range(self, finger: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        """
        Contour sample indices inside the finger's range.
        """
    @property
    def contour(self) -> Contour:
        ...
    @property
    def hand(self) -> Hand:
        ...
class GAResult:
    """
    Best individual of the final population and the run's history.
    """
    @property
    def best_q(self) -> float:
        ...
    @property
    def best_s(self) -> tuple:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def ga_q(self) -> float:
        """
        best Q of the final population, before the polish
        """
    @property
    def history_best(self) -> list[float]:
        ...
    @property
    def history_mean(self) -> list[float]:
        ...
    @property
    def operator_counts(self) -> dict:
        ...
    @property
    def polish_evaluations(self) -> int:
        ...
class GeneticAlgorithm:
    """
    The real-valued GA of §5.1 ([ga] settings).
    """
    @staticmethod
    def crossover(a: typing.Any, b: typing.Any, point: typing.SupportsInt | typing.SupportsIndex) -> tuple[tuple, tuple]:
        ...
    @staticmethod
    def extrapolate(x: typing.Any, y: typing.Any, beta: typing.SupportsFloat | typing.SupportsIndex) -> tuple:
        ...
    @staticmethod
    def interpolate(a: typing.Any, b: typing.Any) -> tuple:
        ...
    @staticmethod
    def mutate(a: typing.Any, sigma: typing.SupportsFloat | typing.SupportsIndex, seed: typing.SupportsInt | typing.SupportsIndex = 1) -> tuple:
        ...
    def __init__(self, config: GAConfig = ...) -> None:
        ...
    def run(self, quality: GraspQuality, seed: typing.SupportsInt | typing.SupportsIndex | None = None) -> GAResult:
        """
        Runs the GA; the same seed gives the same result.
        """
class ExhaustiveResult:
    """
    Best grasp on the N-per-finger grid.
    """
    @property
    def best_q(self) -> float:
        ...
    @property
    def best_s(self) -> tuple:
        ...
    @property
    def candidates(self) -> list[int]:
        ...
    @property
    def combinations(self) -> int:
        ...
    @property
    def evaluations(self) -> int:
        ...
    @property
    def samples(self) -> int:
        ...
class Trajectory:
    """
    A finger's path from its start to the fingertip centre at contact (image px).
    """
    @property
    def clear(self) -> bool:
        ...
    @property
    def min_clearance_px(self) -> float:
        ...
    @property
    def points(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def precontact_index(self) -> int:
        ...
class PlanTiming:
    """
    Milliseconds per stage.
    """
    @property
    def plan_ms(self) -> float:
        ...
    @property
    def total_ms(self) -> float:
        ...
    @property
    def trajectory_ms(self) -> float:
        ...
    @property
    def vision_ms(self) -> float:
        ...
class PlanResult:
    """
    Everything a plan produced (image pixels).
    """
    @property
    def area_px(self) -> int:
        ...
    @property
    def background_grey(self) -> float:
        ...
    @property
    def contour(self) -> Contour:
        ...
    @property
    def feasible(self) -> bool:
        ...
    @property
    def frame(self) -> tuple[float, float, float, float]:
        ...
    @property
    def from_image(self) -> bool:
        ...
    @property
    def ga(self) -> GAResult:
        ...
    @property
    def grasp(self) -> GraspEvaluation:
        ...
    @property
    def hand(self) -> Hand:
        ...
    @property
    def image_height(self) -> int:
        ...
    @property
    def image_width(self) -> int:
        ...
    @property
    def object_grey(self) -> float:
        ...
    @property
    def seed(self) -> tuple:
        ...
    @property
    def timing(self) -> PlanTiming:
        ...
    @property
    def trajectories(self) -> list[Trajectory]:
        ...
class Planner:
    """
    The whole pipeline image -> grasp; keeps its working memory between plans.
    """
    def __init__(self, config: Config = ...) -> None:
        ...
    def analyse(self, image: numpy.ndarray, seed: typing.Any) -> Contour:
        """
        Vision alone: the contour of the object under the seed.
        """
    def plan_contour(self, points: typing.Any) -> PlanResult:
        """
        Plans on an N x 2 outline (px); the centre of mass is its area centroid.
        """
    def plan_file(self, path: str, seed: typing.Any) -> PlanResult:
        """
        Plans on an image file (decoded by the core).
        """
    def plan_image(self, image: numpy.ndarray, seed: typing.Any) -> PlanResult:
        """
        Plans on a uint8 grey or RGB array; seed = (x, y) inside the object.
        """
    @property
    def config(self) -> Config:
        ...
class ObjectSpec:
    """
    An object: outline in mm (centred on its area centroid) and physical data.
    """
    @property
    def friction(self) -> float:
        ...
    @property
    def height_mm(self) -> float:
        ...
    @property
    def mass_g(self) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def outline_mm(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class RenderParams:
    """
    Camera-like rendering of an object's footprint.
    """
    colour: bool
    dark_object: bool
    def __init__(self) -> None:
        ...
    @property
    def angle_rad(self) -> float:
        ...
    @angle_rad.setter
    def angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def background_level(self) -> float:
        ...
    @background_level.setter
    def background_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def blur_sigma_px(self) -> float:
        ...
    @blur_sigma_px.setter
    def blur_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def centre_x(self) -> float:
        ...
    @centre_x.setter
    def centre_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def centre_y(self) -> float:
        ...
    @centre_y.setter
    def centre_y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def height(self) -> int:
        ...
    @height.setter
    def height(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_sigma(self) -> float:
        ...
    @noise_sigma.setter
    def noise_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def object_level(self) -> float:
        ...
    @object_level.setter
    def object_level(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def px_per_mm(self) -> float:
        ...
    @px_per_mm.setter
    def px_per_mm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def vignette(self) -> float:
        ...
    @vignette.setter
    def vignette(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def width(self) -> int:
        ...
    @width.setter
    def width(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class FingerGeometry:
    """
    One finger's kinematic description (hand frame, mm, rad).
    """
    @property
    def base_mm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def heading_rad(self) -> float:
        ...
    @property
    def link_mm(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def q_comfort(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        ...
    @property
    def q_max(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        ...
    @property
    def q_min(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        ...
    @property
    def start_mm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
class HandGeometry:
    """
    The Utah/MIT-like hand (docs/hand.md).
    """
    @property
    def base_height_mm(self) -> float:
        ...
    @property
    def fingers(self) -> typing.Annotated[list[FingerGeometry], "FixedSize(4)"]:
        ...
    @property
    def tip_plane_height_mm(self) -> float:
        ...
    @property
    def tip_radius_mm(self) -> float:
        ...
class FingerKinematics:
    """
    Fingertip kinematics in the tip plane (hand frame, mm).
    """
    def clamp_to_range(self, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def forward(self, q: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(4)"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Fingertip centre (x, y, z above the tip plane) for joints q (rad).
        """
    def inverse(self, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Any:
        """
        Joints putting the fingertip at p (mm), or None outside the range.
        """
    def range_margin(self, p: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        Signed distance to the range boundary (mm, + inside).
        """
    @property
    def geometry(self) -> FingerGeometry:
        ...
    @property
    def range_centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def range_polygon(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class HandKinematics:
    def __init__(self, geometry: HandGeometry = ...) -> None:
        ...
    def finger(self, i: typing.SupportsInt | typing.SupportsIndex) -> FingerKinematics:
        """
        Finger i: 0 thumb, 1 index, 2 middle, 3 ring.
        """
    @property
    def geometry(self) -> HandGeometry:
        ...
class CameraFaults:
    """
    Faults injected into the simulated camera (frames count from 0).
    """
    def __init__(self) -> None:
        ...
    @property
    def drop_frames(self) -> list[int]:
        ...
    @drop_frames.setter
    def drop_frames(self, arg0: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
    @property
    def extra_noise_from(self) -> int:
        ...
    @extra_noise_from.setter
    def extra_noise_from(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def extra_noise_sigma(self) -> float:
        ...
    @extra_noise_sigma.setter
    def extra_noise_sigma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hide_led_finger(self) -> int:
        ...
    @hide_led_finger.setter
    def hide_led_finger(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def hide_led_frames(self) -> int:
        ...
    @hide_led_frames.setter
    def hide_led_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def hide_led_from(self) -> int:
        ...
    @hide_led_from.setter
    def hide_led_from(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CameraModel:
    """
    A pinhole camera (world mm -> image px).
    """
    def project(self, world_mm: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] | None:
        ...
    @property
    def R(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def cx(self) -> float:
        ...
    @property
    def cy(self) -> float:
        ...
    @property
    def fx(self) -> float:
        ...
    @property
    def fy(self) -> float:
        ...
    @property
    def height(self) -> int:
        ...
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def width(self) -> int:
        ...
class TrialSpec:
    """
    One simulated trial: object, strategy, placement, camera and noise seeds, faults.
    """
    faults: CameraFaults
    keep_frames: bool
    object: str
    outline_mm: typing.Any
    strategy: str
    def __init__(self) -> None:
        ...
    @property
    def camera_seed(self) -> int:
        ...
    @camera_seed.setter
    def camera_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_seed(self) -> int:
        ...
    @noise_seed.setter
    def noise_seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def position_mm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @position_mm.setter
    def position_mm(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def yaw_rad(self) -> float:
        ...
    @yaw_rad.setter
    def yaw_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PhaseReport:
    @property
    def end_s(self) -> float:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def ok(self) -> bool:
        ...
    @property
    def start_s(self) -> float:
        ...
class FingerReport:
    @property
    def approach_travel_mm(self) -> float:
        ...
    @property
    def contact(self) -> bool:
        ...
    @property
    def contact_time_s(self) -> float:
        ...
    @property
    def final_image_error_px(self) -> float:
        ...
    @property
    def jacobian(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def led_lost_frames(self) -> int:
        ...
    @property
    def measured_force_n(self) -> float:
        ...
    @property
    def out_of_range_cycles(self) -> int:
        ...
    @property
    def range_margin_min_mm(self) -> float:
        ...
    @property
    def servo_iterations(self) -> int:
        ...
    @property
    def target_force_n(self) -> float:
        ...
class ExecutionReport:
    """
    What the executor did and saw, phase by phase.
    """
    @property
    def dropped_frames(self) -> int:
        ...
    @property
    def estimated_mass_g(self) -> float:
        ...
    @property
    def failed_phase(self) -> str:
        ...
    @property
    def failure(self) -> str:
        ...
    @property
    def fingers(self) -> typing.Annotated[list[FingerReport], "FixedSize(4)"]:
        ...
    @property
    def frame_grasped(self) -> typing.Any:
        ...
    @property
    def frame_initial(self) -> typing.Any:
        ...
    @property
    def frame_lifted(self) -> typing.Any:
        ...
    @property
    def frames(self) -> int:
        ...
    @property
    def grasp_tips_mm(self) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]], "FixedSize(4)"]:
        ...
    @property
    def led_search_steps(self) -> int:
        ...
    @property
    def grasped(self) -> bool:
        ...
    @property
    def grip_n(self) -> float:
        ...
    @property
    def manipulated(self) -> bool:
        ...
    @property
    def phases(self) -> list[PhaseReport]:
        ...
    @property
    def plan(self) -> PlanResult | None:
        ...
    @property
    def plan_attempts(self) -> int:
        ...
    @property
    def range_inset_mm(self) -> float:
        ...
    @property
    def seed_px(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] | None:
        ...
    @property
    def seed_source(self) -> str:
        ...
    @property
    def sim_time_s(self) -> float:
        ...
    @property
    def strategy(self) -> str:
        ...
class TrialOutcome:
    """
    A trial's report and its outcome judged from the simulation's truth.
    """
    @property
    def camera(self) -> CameraModel:
        ...
    @property
    def contact_force_n(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        ...
    @property
    def final_height_mm(self) -> float:
        ...
    @property
    def held(self) -> bool:
        ...
    @property
    def lift_height_mm(self) -> float:
        ...
    @property
    def object_mass_g(self) -> float:
        ...
    @property
    def picked_up(self) -> bool:
        ...
    @property
    def report(self) -> ExecutionReport:
        ...
    @property
    def sim_time_s(self) -> float:
        ...
    @property
    def spec(self) -> TrialSpec:
        ...
    @property
    def wall_time_s(self) -> float:
        ...
class TrialRecording:
    """
    A playback of a trial: observer-camera frames at a reduced rate and size, tactile and true forces over time (see sim/trial.h). Read the lists after the trial.
    """
    frame_period_s: float
    frame_scale: float
    max_frames: int
    force_period_s: float
    def __init__(self) -> None:
        ...
    @property
    def sim_time_s(self) -> float:
        """
        Simulated time so far (may be read while the trial runs).
        """
    @property
    def frame_t_s(self) -> list[float]:
        ...
    @property
    def frames(self) -> list[numpy.ndarray]:
        ...
    @property
    def force_t_s(self) -> list[float]:
        ...
    @property
    def touch_n(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def true_force_n(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
def first_camera_frame(spec: TrialSpec, config: Config = ...) -> numpy.ndarray:
    """
    The simulated camera's first view of a trial's scene (uint8 grey), before anything moves.
    """
def bare_sleep_loop(period_ms: typing.SupportsFloat | typing.SupportsIndex = 1.0, seconds: typing.SupportsFloat | typing.SupportsIndex = 1.0, fifo: bool = False, priority: typing.SupportsInt | typing.SupportsIndex = 80) -> str:
    """
    A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread (the machine's wake-up latency); its figures as JSON text.
    """
def default_hand_geometry() -> HandGeometry:
    """
    The default hand geometry.
    """
def camera_profile_toml(profile: str) -> str:
    """
    A configuration (TOML) whose [camera] section is the named realism profile's camera.
    """
def detect_leds(image: numpy.ndarray) -> numpy.typing.NDArray[numpy.float64]:
    """
    Bright-blob centroids of a grey image (px).
    """
def exhaustive_search(quality: GraspQuality, samples: typing.SupportsInt | typing.SupportsIndex = 128,
                      require_force_closure: bool = False) -> ExhaustiveResult:
    """
    Exact best Q over N samples per finger, restricted to the samples inside each finger's range
    (with require_force_closure: the best among the force-closure grasps when there is one).
    """
def ferrari_canny_epsilon(contacts: typing.Any, inward_normals: typing.Any, centre: typing.Any,
                          friction: float = 0.5, torque_scale: float = 1.0) -> float:
    """
    Planar Ferrari-Canny epsilon (L1) of up to 4 point contacts with friction; 0 when not force closure.
    """
def extract_contour(image: numpy.ndarray, segmentation: Segmentation, config: VisionConfig = ...) -> Contour:
    """
    Sub-pixel outer boundary from the grey levels along the mask's edge, resampled, with normals.
    """
def find_object_seed(image: numpy.ndarray) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] | None:
    """
    A point inside the largest dark object not touching the border, or None.
    """
def frame_for_outline(points: typing.Any) -> tuple[float, float, float, float]:
    """
    The frame (x0, y0, width, height) the default hand is laid out in for an outline.
    """
def object_names() -> list[str]:
    """
    The paper's nine objects.
    """
def object_spec(name: str) -> ObjectSpec:
    """
    One of object_names(); raises InputError otherwise.
    """
def parse_udp_url(url: str) -> tuple[str, int]:
    """
    Splits "udp://HOST:PORT" into (host, port); InputError otherwise.
    """
def plan_trajectories(contour: Contour, hand: Hand, grasp: GraspEvaluation, config: TrajectoryConfig = ..., contact_tolerance_px: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> list[Trajectory]:
    """
    The four approach trajectories of a grasp (see Trajectory).
    """
def random_trial(object: str, strategy: str = 'vision', seed: typing.SupportsInt | typing.SupportsIndex = 1, offset_mm: typing.SupportsFloat | typing.SupportsIndex = 8.0) -> TrialSpec:
    """
    A trial with the object placed within +-offset_mm at any yaw, camera and noise drawn from seed.
    """
def read_image(path: str) -> numpy.ndarray:
    """
    Reads an image file as a uint8 grey H x W array; raises InputError for a missing, empty, truncated or non-image file.
    """
def render_object(outline_mm: typing.Any, params: RenderParams = ...) -> tuple[numpy.ndarray, numpy.typing.NDArray[numpy.float64], tuple]:
    """
    Renders an outline (mm): returns (image uint8 H x W x 3 RGB or H x W, true outline N x 2 px, true centroid).
    """
def run_controller(config: Config, driver: str | None = None, log: str | None = None, idle_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, handle_signals: bool = True) -> str:
    """
    Runs the embedded controller (a grasp, or idle_s seconds of holding) against the driver ("sim" or "udp://HOST:PORT"; default: the configuration's). Returns the result as JSON text.
    """
@typing.overload
def run_trial(spec: TrialSpec, config: Config = ...) -> TrialOutcome:
    """
    Runs one simulated trial (releases the GIL: trials may run in threads).
    """
@typing.overload
def run_trial(spec: TrialSpec, config: Config, recording: TrialRecording) -> TrialOutcome:
    """
    Runs one simulated trial, filling `recording` (the outcome is the same as without it).
    """
def segment(image: numpy.ndarray, seed: typing.Any, config: VisionConfig = ...) -> Segmentation:
    """
    Seeded flood-fill region growing plus median filter. `seed` is (x, y) inside the object. Raises InputError when the seed is outside the image or on the background, or the region is too small.
    """
def solve_forces(u: typing.Any, model: str = 'paper', limit: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> tuple[bool, list[float]]:
    """
    Force magnitudes [1, m1, m2, m3] for unit directions u_i (4 x 2, centre to contact); returns (feasible, m).
    """
def to_grey(image: numpy.ndarray) -> numpy.ndarray:
    """
    Converts a uint8 grey or RGB(A) array to grey (H x W).
    """
def write_image(path: str, image: numpy.ndarray) -> None:
    """
    Writes a uint8 grey or RGB array; the extension picks the codec. Atomic: no partial file on failure.
    """
FINGER_NAMES: tuple = ('thumb', 'index', 'middle', 'ring')
__version__: str = '0.1.0'
