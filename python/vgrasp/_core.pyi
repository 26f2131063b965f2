"""
vgrasp core: vision, grasp quality, genetic algorithm, trajectories, execution, simulation (C++)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BareLoopResult', 'CameraConfig', 'CameraFaults', 'CameraModel', 'Config', 'ConfigError', 'Contour', 'ControllerResult', 'DriverConfig', 'Error', 'ExecutionConfig', 'ExecutionReport', 'ExhaustiveConfig', 'ExhaustiveResult', 'FINGER_NAMES', 'Finger', 'FingerConfig', 'FingerGeometry', 'FingerKinematics', 'FingerReport', 'GAConfig', 'GAResult', 'GeneticAlgorithm', 'GraspEvaluation', 'GraspQuality', 'Hand', 'HandConfig', 'HandGeometry', 'HandKinematics', 'InputError', 'LinkCounters', 'ObjectSpec', 'PhaseReport', 'PlanResult', 'PlanTiming', 'Planner', 'QualityConfig', 'RealismConfig', 'RealtimeGrant', 'RenderParams', 'SceneConfig', 'Segmentation', 'SimulationConfig', 'TimingSummary', 'Trajectory', 'TrajectoryConfig', 'TrialOutcome', 'TrialRecording', 'TrialSpec', 'VisionConfig', 'bare_sleep_loop', 'camera_profile_toml', 'config_fields', 'config_sections', 'default_hand_geometry', 'detect_leds', 'exhaustive_search', 'extract_contour', 'ferrari_canny_epsilon', 'find_object_seed', 'first_camera_frame', 'frame_for_outline', 'limit_simd_path', 'object_names', 'object_spec', 'parse_udp_url', 'plan_trajectories', 'random_trial', 'read_image', 'render_object', 'run_controller', 'run_trial', 'segment', 'simd_path', 'solve_forces', 'to_grey', 'write_image']
class Error(RuntimeError):
    pass
class InputError(Error):
    pass
class ConfigError(Error):
    pass
class VisionConfig:
    """
    [vision] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def band_px(self) -> float:
        """
        `vision.band_px`: number from 1.0 to 10.0 (px): the sub-pixel edge is searched within this distance of the mask's edge
        """
    @band_px.setter
    def band_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def connectivity(self) -> int:
        """
        `vision.connectivity`: one of 4/8: neighbours of a pixel in the flood fill
        """
    @connectivity.setter
    def connectivity(self, arg1: typing.Any) -> None:
        ...
    @property
    def edge_reach_px(self) -> int:
        """
        `vision.edge_reach_px`: integer from 0.0 to 20.0 (px): after the flood fill the region grows by up to this many pixels into the pixels whose smoothed grey is still on the object's side of the level halfway between the object's median grey and the background's (a ring 3–6 px outside the region), so that the edge is where the object meets the background, not where its texture changes; 0 turns it off
        """
    @edge_reach_px.setter
    def edge_reach_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def fill_holes(self) -> bool:
        """
        `vision.fill_holes`: True or False: fill the region's holes (print, texture, highlights inside the object), so that the centre of mass is that of the outline's area; false keeps the paper's region with its holes
        """
    @fill_holes.setter
    def fill_holes(self, arg1: typing.Any) -> None:
        ...
    @property
    def flood_range(self) -> str:
        """
        `vision.flood_range`: one of fixed/floating: `"fixed"`: `I_ref` is the seed's grey; `"floating"`: the neighbour's (region growing may then drift along gradients)
        """
    @flood_range.setter
    def flood_range(self, arg1: typing.Any) -> None:
        ...
    @property
    def flood_tolerance(self) -> int:
        """
        `vision.flood_tolerance`: integer from 0.0 to 255.0 (grey levels): a pixel joins the region when `|I − I_ref| ≤ tolerance`
        """
    @flood_tolerance.setter
    def flood_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def median_size(self) -> int:
        """
        `vision.median_size`: odd integer from 1.0 to 31.0 (px): the median filter that cleans the region's mask (holes, specks); 1 turns it off
        """
    @median_size.setter
    def median_size(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_area_px(self) -> int:
        """
        `vision.min_area_px`: integer from 1.0 to 2147483647.0 (px²): smaller regions are refused as too small to grasp
        """
    @min_area_px.setter
    def min_area_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def normal_width_px(self) -> float:
        """
        `vision.normal_width_px`: number from more than 0.0 to 200.0 (px): the tangent at a sample is the chord over this much arc length; the normal is it rotated outward
        """
    @normal_width_px.setter
    def normal_width_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def sample_spacing_px(self) -> float:
        """
        `vision.sample_spacing_px`: number from 0.1 to 1000.0 (px): arc-length spacing of the contour samples; an outline may have at most 20000 samples
        """
    @sample_spacing_px.setter
    def sample_spacing_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed_window_px(self) -> int:
        """
        `vision.seed_window_px`: odd integer from 1.0 to 31.0 (px): with `flood_range = "fixed"` the flood's reference grey `I_ref` is the median of this window at the seed, so a seed on a line of print still grows the object (1: the seed pixel's grey, as in the paper)
        """
    @seed_window_px.setter
    def seed_window_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def smoothing_sigma_px(self) -> float:
        """
        `vision.smoothing_sigma_px`: number from 0.0 to 10.0 (px): Gaussian smoothing of the grey levels before the sub-pixel edge (0: none)
        """
    @smoothing_sigma_px.setter
    def smoothing_sigma_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def working_size_px(self) -> int:
        """
        `vision.working_size_px`: integer from 160.0 to 100000.0, or 0 (off) (px): an image whose larger side is at least twice this is segmented on a level reduced by the largest integer factor `f` that keeps that side at least `working_size_px` (3840 × 2880: 6, 640 × 480; 800 × 600 and anything under 1280 px: not reduced; each level pixel the mean of an `f × f` block), and its contour is refined at full resolution along each sample's normal; the other `[vision]` lengths and `min_area_px` are then in the level's pixels (the contour keeps about the samples of a `working_size_px` image). An unreduced image is segmented as before, identically; 0 never reduces
        """
    @working_size_px.setter
    def working_size_px(self, arg1: typing.Any) -> None:
        ...
class FingerConfig:
    """
    [hand.thumb], [hand.index], [hand.middle], [hand.ring]: one finger's overrides of the default hand (docs/configuration.md); HandConfig's attributes of those names.
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def range_centre_px(self) -> tuple[float, float] | None:
        """
        `hand.<finger>.range_centre_px`: point (x, y), or None (unset) (px): `[x, y]` the range centre `d_i` (the default polygon moves with it)
        """
    @range_centre_px.setter
    def range_centre_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def range_polygon_px(self) -> list[tuple[float, float]] | None:
        """
        `hand.<finger>.range_polygon_px`: list of points [(x, y), ...], or None (unset) (px): `[[x, y], …]` the range's boundary (at least 3 points enclosing an area; must contain the centre)
        """
    @range_polygon_px.setter
    def range_polygon_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def start_px(self) -> tuple[float, float] | None:
        """
        `hand.<finger>.start_px`: point (x, y), or None (unset) (px): `[x, y]` fingertip position before the grasp
        """
    @start_px.setter
    def start_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def tip_radius_px(self) -> float | None:
        """
        `hand.<finger>.tip_radius_px`: number from more than 0.0 to 10000000.0, or None (unset) (px): this finger's fingertip radius
        """
    @tip_radius_px.setter
    def tip_radius_px(self, arg1: typing.Any) -> None:
        ...
class HandConfig:
    """
    [hand] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def force_limit(self) -> float:
        """
        `hand.force_limit`: number of at least more than 0.0: largest force of fingers 1–3 as a ratio to the thumb's (`m0 = 1`); g1 is 0 above it
        """
    @force_limit.setter
    def force_limit(self, arg1: typing.Any) -> None:
        ...
    @property
    def index(self) -> FingerConfig:
        """
        [hand.index]: this finger's overrides.
        """
    @property
    def middle(self) -> FingerConfig:
        """
        [hand.middle]: this finger's overrides.
        """
    @property
    def range_scale(self) -> float:
        """
        `hand.range_scale`: number from more than 0.0 to 100.0: scales the default ranges' extents
        """
    @range_scale.setter
    def range_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def ring(self) -> FingerConfig:
        """
        [hand.ring]: this finger's overrides.
        """
    @property
    def thumb(self) -> FingerConfig:
        """
        [hand.thumb]: this finger's overrides.
        """
    @property
    def tip_radius_px(self) -> float | None:
        """
        `hand.tip_radius_px`: number from more than 0.0 to 10000000.0, or None (unset) (px): fingertip radius of all fingers (g5, trajectories); unset: 2.5 % of the frame's smaller side
        """
    @tip_radius_px.setter
    def tip_radius_px(self, arg1: typing.Any) -> None:
        ...
class QualityConfig:
    """
    [quality] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def apply_preset(self, name: str) -> None:
        """
        Resets the section to the preset "default" or "paper".
        """
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def eps(self) -> float:
        """
        `quality.eps`: number of at least more than 0.0: g3's guard against division by zero
        """
    @eps.setter
    def eps(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_fit(self) -> bool:
        """
        `quality.fingertip_fit`: True or False: g5 is also 0 when a fingertip touching at its contact would cut into the object elsewhere (a concave corner narrower than the fingertip): docs/design-decisions.md
        """
    @fingertip_fit.setter
    def fingertip_fit(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_fit_tolerance_px(self) -> float:
        """
        `quality.fingertip_fit_tolerance_px`: number of at least 0.0 (px): overlap allowed before such a contact counts as unreachable
        """
    @fingertip_fit_tolerance_px.setter
    def fingertip_fit_tolerance_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_model(self) -> str:
        """
        `quality.force_model`: one of paper/relaxed: `"paper"`: `m2 = m3`, a 2×2 solve; `"relaxed"`: `m1, m2, m3 ≥ 0` minimising `Σ(m_i − ½)²` subject to equilibrium (closed form: the minimum-norm solution moved along the null space to the nearest feasible point)
        """
    @force_model.setter
    def force_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        `quality.friction`: number from 0.0 to 10.0: Coulomb friction coefficient μ between fingertip and object for the Ferrari–Canny ε reported beside Q (`grasp.epsilon`; docs/design-decisions.md, "Force closure")
        """
    @friction.setter
    def friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def preset(self) -> str:
        """
        `quality.preset`: one of default/paper: applied first, whatever its place in the section; the section's other keys override it. `"paper"` sets `require_force_closure = false` (Q alone, as the paper) Read-only: apply_preset() sets it.
        """
    @property
    def require_force_closure(self) -> bool:
        """
        `quality.require_force_closure`: True or False: the search returns a force-closure grasp (ε > 0) whenever it finds one; when it finds none, the best-Q grasp with ε = 0 and a one-line warning (`warning` in the JSON, on stderr from `vgrasp plan`). `feasible` and the exit codes still mean Q > 0
        """
    @require_force_closure.setter
    def require_force_closure(self, arg1: typing.Any) -> None:
        ...
class GAConfig:
    """
    [ga] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def apply_preset(self, name: str) -> None:
        """
        Resets the section to the preset "default" or "paper".
        """
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def elite_separation(self) -> float:
        """
        `ga.elite_separation`: number from 0.0 to 0.5 (× perimeter): s distance (0.02: 2 % of the perimeter) that makes two elites distinct
        """
    @elite_separation.setter
    def elite_separation(self, arg1: typing.Any) -> None:
        ...
    @property
    def elitism(self) -> bool:
        """
        `ga.elitism`: True or False: carry the best individual over unchanged (false: the paper's best of the final population)
        """
    @elitism.setter
    def elitism(self, arg1: typing.Any) -> None:
        ...
    @property
    def extrapolation_beta(self) -> float:
        """
        `ga.extrapolation_beta`: number of at least more than 0.0: β of the extrapolation
        """
    @extrapolation_beta.setter
    def extrapolation_beta(self, arg1: typing.Any) -> None:
        ...
    @property
    def generations(self) -> int:
        """
        `ga.generations`: integer from 0.0 to 1000000.0: generations after the initial population
        """
    @generations.setter
    def generations(self, arg1: typing.Any) -> None:
        ...
    @property
    def init(self) -> str:
        """
        `ga.init`: one of range/uniform: `"range"`: each gene of the initial population is drawn from the contour samples inside that finger's range where its fingertip fits (all in-range samples when it fits nowhere); `"uniform"`: on all of [0, 1)
        """
    @init.setter
    def init(self, arg1: typing.Any) -> None:
        ...
    @property
    def islands(self) -> int:
        """
        `ga.islands`: integer from 1.0 to 500000.0: sub-populations (at most population / 2) that evolve apart, each with its own selection and elite: restarts within one run and the same evaluation budget; 1 is the paper's single population
        """
    @islands.setter
    def islands(self, arg1: typing.Any) -> None:
        ...
    @property
    def migration_interval(self) -> int:
        """
        `ga.migration_interval`: integer from 1.0 to 2147483647.0: every this many generations a copy of each island's best replaces the worst of the next island (a ring)
        """
    @migration_interval.setter
    def migration_interval(self, arg1: typing.Any) -> None:
        ...
    @property
    def mutation_sigma(self) -> float:
        """
        `ga.mutation_sigma`: number from more than 0.0 to 1.0 (× perimeter): standard deviation of each gene's step in the first generation (0.03: 3 % of the perimeter)
        """
    @mutation_sigma.setter
    def mutation_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def mutation_sigma_final(self) -> float:
        """
        `ga.mutation_sigma_final`: number from more than 0.0 to 1.0 (× perimeter): σ of the last generation; σ falls geometrically from `mutation_sigma` (equal values: a constant step)
        """
    @mutation_sigma_final.setter
    def mutation_sigma_final(self, arg1: typing.Any) -> None:
        ...
    @property
    def polish(self) -> bool:
        """
        `ga.polish`: True or False: refine the GA's best individual by a compass search along each gene (steps of 4 down to ¼ contour sample, improvements only, at most a few hundred evaluations); not in the paper — false returns the GA's individual untouched. The plan's JSON reports both (`ga.ga_quality`, `ga.best_quality`)
        """
    @polish.setter
    def polish(self, arg1: typing.Any) -> None:
        ...
    @property
    def polish_alternatives(self) -> int:
        """
        `ga.polish_alternatives`: integer from 0.0 to 16.0: in each sweep the polish also starts from this many other peaks of each finger's profile (the fitness along its samples, the other three held; a peak more than `elite_separation` from where the finger is), best first, and takes the best result where it improves the grasp: a grasp whose better form needs the other fingers to follow; 0: the best sample alone
        """
    @polish_alternatives.setter
    def polish_alternatives(self, arg1: typing.Any) -> None:
        ...
    @property
    def polish_elites(self) -> int:
        """
        `ga.polish_elites`: integer from 1.0 to 64.0: the polish starts from the best individual and from up to this many − 1 more of the final population, in order of fitness, each differing from those taken (some contact more than `elite_separation` apart), and keeps the best; 1: the best alone
        """
    @polish_elites.setter
    def polish_elites(self, arg1: typing.Any) -> None:
        ...
    @property
    def polish_sweeps(self) -> int:
        """
        `ga.polish_sweeps`: integer from 0.0 to 100.0: after the polish, each finger in turn moves to the best contour sample where it may touch (inside its range, its fingertip fitting) with the other three held, and the grasp is polished again; repeated while a sweep improves, at most this many times (about 4 × the samples in a range evaluations each); 0: none
        """
    @polish_sweeps.setter
    def polish_sweeps(self, arg1: typing.Any) -> None:
        ...
    @property
    def population(self) -> int:
        """
        `ga.population`: integer from 1.0 to 1000000.0: individuals: at least 2, and 2 per island (`population × (generations + 1)` at most 1e8 evaluations)
        """
    @population.setter
    def population(self, arg1: typing.Any) -> None:
        ...
    @property
    def preset(self) -> str:
        """
        `ga.preset`: one of default/paper: applied first, the section's other keys override it. `"paper"`: `islands = 1`, `polish_elites = 1` — the paper's operators and fitness-proportional selection at the rates above, with the polish of the best alone (its sweeps included) Read-only: apply_preset() sets it.
        """
    @property
    def random_seed(self) -> int:
        """
        `ga.random_seed`: integer from 0 to 2**63 - 1: the same seed gives the same result on every run of a build (the generator is xoshiro256**, the mutation's normal steps Marsaglia and Tsang's ziggurat, both written in the project)
        """
    @random_seed.setter
    def random_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_crossover(self) -> float:
        """
        `ga.rate_crossover`: number of at least 0.0: one-point crossover, point p ∈ {0, 1, 2}, two children
        """
    @rate_crossover.setter
    def rate_crossover(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_extrapolation(self) -> float:
        """
        `ga.rate_extrapolation`: number of at least 0.0: `s_x + β (s_x − s_y)` along the shortest arc, `s_x` the fitter; equal fitness → mutation of `s_x`
        """
    @rate_extrapolation.setter
    def rate_extrapolation(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_interpolation(self) -> float:
        """
        `ga.rate_interpolation`: number of at least 0.0: periodic midpoint of two parents
        """
    @rate_interpolation.setter
    def rate_interpolation(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_mutation(self) -> float:
        """
        `ga.rate_mutation`: number of at least 0.0: Gaussian step on all four genes, wrapped into [0, 1)
        """
    @rate_mutation.setter
    def rate_mutation(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_replication(self) -> float:
        """
        `ga.rate_replication`: number of at least 0.0: relative weight of each operator (the five are normalised to sum 1; at least one positive): a copy
        """
    @rate_replication.setter
    def rate_replication(self, arg1: typing.Any) -> None:
        ...
class ExhaustiveConfig:
    """
    [exhaustive] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def samples(self) -> int:
        """
        `exhaustive.samples`: integer from 4.0 to 512.0: N samples per finger, `s = k / N`, restricted to those inside the finger's range
        """
    @samples.setter
    def samples(self, arg1: typing.Any) -> None:
        ...
class TrajectoryConfig:
    """
    [trajectory] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def approach_distance_px(self) -> float:
        """
        `trajectory.approach_distance_px`: number from more than 0.0 to 10000000.0 (px): length of the straight final approach along the force direction (shortened, down to 0.7⁷ of it, where the object's shape leaves no room)
        """
    @approach_distance_px.setter
    def approach_distance_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def clearance_px(self) -> float:
        """
        `trajectory.clearance_px`: number from 0.0 to 10000000.0 (px): gap kept between the fingertip's surface and the object on the way to the pre-contact point
        """
    @clearance_px.setter
    def clearance_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def points(self) -> int:
        """
        `trajectory.points`: integer from 8.0 to 100000.0: samples of each trajectory
        """
    @points.setter
    def points(self, arg1: typing.Any) -> None:
        ...
class SimulationConfig:
    """
    [simulation] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def arm_kp(self) -> float:
        """
        `simulation.arm_kp`: number from 100.0 to 1000000.0 (N/m): lift axis stiffness, N/m (100–1e6; the hand's weight is fed forward)
        """
    @arm_kp.setter
    def arm_kp(self, arg1: typing.Any) -> None:
        ...
    @property
    def contact_timeconst_s(self) -> float:
        """
        `simulation.contact_timeconst_s`: number from 0.0002 to 0.1 (s): MuJoCo `solref` time constant of the contacts, fingertip–object and object–table (at least twice `timestep_s`)
        """
    @contact_timeconst_s.setter
    def contact_timeconst_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_damping(self) -> float:
        """
        `simulation.joint_damping`: number from 0.0 to 1000.0 (N m s/rad): viscous damping of each finger joint
        """
    @joint_damping.setter
    def joint_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_mass_g(self) -> float:
        """
        `simulation.link_mass_g`: number from 0.01 to 10000.0 (g): mass of each finger link
        """
    @link_mass_g.setter
    def link_mass_g(self, arg1: typing.Any) -> None:
        ...
    @property
    def noslip_iterations(self) -> int:
        """
        `simulation.noslip_iterations`: integer from 0.0 to 1000.0: MuJoCo's no-slip solver passes; with the elliptic cone they keep a fingertip grasp from creeping
        """
    @noslip_iterations.setter
    def noslip_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_friction(self) -> float | None:
        """
        `simulation.object_friction`: number from 0.01 to 5.0, or None (unset): overrides the object's documented fingertip friction
        """
    @object_friction.setter
    def object_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_mm(self) -> float | None:
        """
        `simulation.object_height_mm`: number from 0.5 to 1000.0, or None (unset) (mm): overrides the paper object's documented height (docs/objects.md); unset: documented
        """
    @object_height_mm.setter
    def object_height_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_mass_g(self) -> float | None:
        """
        `simulation.object_mass_g`: number from 0.1 to 100000.0, or None (unset) (g): overrides the object's documented mass
        """
    @object_mass_g.setter
    def object_mass_g(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_kp(self) -> float:
        """
        `simulation.servo_kp`: number from 0.1 to 100.0 (N m/rad): joint position servo stiffness
        """
    @servo_kp.setter
    def servo_kp(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction(self) -> float:
        """
        `simulation.table_friction`: number from 0.0 to 5.0: object–table friction
        """
    @table_friction.setter
    def table_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def timestep_s(self) -> float:
        """
        `simulation.timestep_s`: number from 0.0001 to 0.01 (s): physics step; one control cycle is one step
        """
    @timestep_s.setter
    def timestep_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def touch_noise_n(self) -> float:
        """
        `simulation.touch_noise_n`: number from 0.0 to 1.0 (N): Gaussian noise on each tactile reading
        """
    @touch_noise_n.setter
    def touch_noise_n(self, arg1: typing.Any) -> None:
        ...
class CameraConfig:
    """
    [camera] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def background_level(self) -> float:
        """
        `camera.background_level`: number from 0.0 to 255.0 (grey levels): the lit table around the object
        """
    @background_level.setter
    def background_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def blur_sigma_px(self) -> float:
        """
        `camera.blur_sigma_px`: number from 0.0 to 10.0 (px): optical blur
        """
    @blur_sigma_px.setter
    def blur_sigma_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def distance_jitter_mm(self) -> float:
        """
        `camera.distance_jitter_mm`: number from 0.0 to 1000.0 (mm): ± uniform (less than half the distance)
        """
    @distance_jitter_mm.setter
    def distance_jitter_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def distance_mm(self) -> float:
        """
        `camera.distance_mm`: number from 50.0 to 10000.0 (mm): nominal distance from the optical centre to the aim point on the table, along the axis
        """
    @distance_mm.setter
    def distance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def distortion_max(self) -> float:
        """
        `camera.distortion_max`: number from 0.0 to 0.2: radial lens distortion at the image corner, ± this fraction of its radius
        """
    @distortion_max.setter
    def distortion_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_level(self) -> float:
        """
        `camera.fingertip_level`: number from 0.0 to 255.0 (grey levels): the fingertips' silhouettes
        """
    @fingertip_level.setter
    def fingertip_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def flicker(self) -> float:
        """
        `camera.flicker`: number from 0.0 to 0.5: frame-to-frame light change, ± this fraction
        """
    @flicker.setter
    def flicker(self, arg1: typing.Any) -> None:
        ...
    @property
    def focal_jitter(self) -> float:
        """
        `camera.focal_jitter`: number from 0.0 to 0.5: relative ±
        """
    @focal_jitter.setter
    def focal_jitter(self, arg1: typing.Any) -> None:
        ...
    @property
    def focal_px(self) -> float:
        """
        `camera.focal_px`: number from 10.0 to 1000000.0 (px): nominal focal length: 3.2 px/mm on the table at 500 mm
        """
    @focal_px.setter
    def focal_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def hand_silhouette(self) -> bool:
        """
        `camera.hand_silhouette`: True or False: draw the finger links as the camera sees them from below
        """
    @hand_silhouette.setter
    def hand_silhouette(self, arg1: typing.Any) -> None:
        ...
    @property
    def height(self) -> int:
        """
        `camera.height`: integer from 64.0 to 8192.0 (px): image height
        """
    @height.setter
    def height(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_bloom_gain(self) -> float:
        """
        `camera.led_bloom_gain`: number from 0.0 to 4.0: the halo's peak as a fraction of `led_level`
        """
    @led_bloom_gain.setter
    def led_bloom_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_bloom_px(self) -> float:
        """
        `camera.led_bloom_px`: number from 0.0 to 20.0 (px): an over-exposed LED's halo: Gaussian σ beyond its rim; 0: none
        """
    @led_bloom_px.setter
    def led_bloom_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_level(self) -> float:
        """
        `camera.led_level`: number from 0.0 to 255.0 (grey levels): a fingertip LED's disc
        """
    @led_level.setter
    def led_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_radius_mm(self) -> float:
        """
        `camera.led_radius_mm`: number from 0.1 to 20.0 (mm): fingertip LED
        """
    @led_radius_mm.setter
    def led_radius_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def light_gradient_max(self) -> float:
        """
        `camera.light_gradient_max`: number from 0.0 to 0.5: light gradient across the image, drawn per camera up to ± this
        """
    @light_gradient_max.setter
    def light_gradient_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_level(self) -> float:
        """
        `camera.link_level`: number from 0.0 to 255.0 (grey levels): grey level of the links' silhouettes
        """
    @link_level.setter
    def link_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def mirror(self) -> bool:
        """
        `camera.mirror`: True or False: a mirror in the optical path (the image Jacobians then have negative determinants)
        """
    @mirror.setter
    def mirror(self, arg1: typing.Any) -> None:
        ...
    @property
    def mirror_probability(self) -> float:
        """
        `camera.mirror_probability`: number from 0.0 to 1.0: chance a trial's camera is mirrored when `mirror` is false
        """
    @mirror_probability.setter
    def mirror_probability(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_sigma(self) -> float:
        """
        `camera.noise_sigma`: number from 0.0 to 60.0 (grey levels): sensor noise, grey levels
        """
    @noise_sigma.setter
    def noise_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_level(self) -> float:
        """
        `camera.object_level`: number from 0.0 to 255.0 (grey levels): the object's grey (dark: seen through the table)
        """
    @object_level.setter
    def object_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def principal_jitter_px(self) -> float:
        """
        `camera.principal_jitter_px`: number from 0.0 to 1000.0 (px): ± on the principal point
        """
    @principal_jitter_px.setter
    def principal_jitter_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def shift_max_mm(self) -> float:
        """
        `camera.shift_max_mm`: number from 0.0 to 200.0 (mm): aim point off the hand's centre, ± in x and y
        """
    @shift_max_mm.setter
    def shift_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def tilt_max_deg(self) -> float:
        """
        `camera.tilt_max_deg`: number from 0.0 to 30.0 (°): optical axis off vertical, up to this
        """
    @tilt_max_deg.setter
    def tilt_max_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def vignette(self) -> float:
        """
        `camera.vignette`: number from 0.0 to 0.9: the table's light falls off by this fraction to the image corner
        """
    @vignette.setter
    def vignette(self, arg1: typing.Any) -> None:
        ...
    @property
    def width(self) -> int:
        """
        `camera.width`: integer from 64.0 to 8192.0 (px): image width
        """
    @width.setter
    def width(self, arg1: typing.Any) -> None:
        ...
    @property
    def yaw_max_deg(self) -> float:
        """
        `camera.yaw_max_deg`: number from 0.0 to 180.0 (°): rotation about the optical axis, ±; 180 means any rotation
        """
    @yaw_max_deg.setter
    def yaw_max_deg(self, arg1: typing.Any) -> None:
        ...
class ExecutionConfig:
    """
    [execution] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def approach_distance_mm(self) -> float:
        """
        `execution.approach_distance_mm`: number from 0.5 to 100.0 (mm): the pre-contact point is this far out along the approach line (mapped to px through the Jacobians)
        """
    @approach_distance_mm.setter
    def approach_distance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def approach_overrun_mm(self) -> float:
        """
        `execution.approach_overrun_mm`: number from 0.5 to 100.0 (mm): travel beyond the planned contact without a touch: "no contact"
        """
    @approach_overrun_mm.setter
    def approach_overrun_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def approach_speed_mm_s(self) -> float:
        """
        `execution.approach_speed_mm_s`: number from 0.1 to 500.0 (mm/s): guarded approach speed
        """
    @approach_speed_mm_s.setter
    def approach_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_density_g_cm3(self) -> float:
        """
        `execution.assumed_density_g_cm3`: number from 0.01 to 30.0 (g/cm³): weight estimate: footprint area × `assumed_height_mm` × density
        """
    @assumed_density_g_cm3.setter
    def assumed_density_g_cm3(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_friction(self) -> float:
        """
        `execution.assumed_friction`: number from 0.01 to 5.0: the friction the grip is sized for
        """
    @assumed_friction.setter
    def assumed_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_height_mm(self) -> float:
        """
        `execution.assumed_height_mm`: number from 0.5 to 1000.0 (mm): the object height the weight estimate assumes (the image shows only the footprint): the tallest object the fingertip grasp is sized for, so that a tall object is not squeezed for a flat one's weight (a light one is squeezed more than it needs, which costs only force)
        """
    @assumed_height_mm.setter
    def assumed_height_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def broyden(self) -> bool:
        """
        `execution.broyden`: True or False: update each Jacobian online (Broyden's rank-one update)
        """
    @broyden.setter
    def broyden(self, arg1: typing.Any) -> None:
        ...
    @property
    def calibration_both_signs(self) -> bool:
        """
        `execution.calibration_both_signs`: True or False: move − first, then measure from the start to + on each axis (both ends reached moving the same way: a drive's backlash cancels); false: + only, from the start
        """
    @calibration_both_signs.setter
    def calibration_both_signs(self, arg1: typing.Any) -> None:
        ...
    @property
    def calibration_move_mm(self) -> float:
        """
        `execution.calibration_move_mm`: number from 0.5 to 10.0 (mm): size of each calibration move along the hand's x and y (0.5–10; a move the finger cannot make stops the trial)
        """
    @calibration_move_mm.setter
    def calibration_move_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def contact_threshold_n(self) -> float:
        """
        `execution.contact_threshold_n`: number from 0.001 to 10.0 (N): a tactile reading above this, twice in a row, is contact
        """
    @contact_threshold_n.setter
    def contact_threshold_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_gain_mm_s_per_n(self) -> float:
        """
        `execution.force_gain_mm_s_per_n`: number from 0.001 to 1000.0 (mm/s per N): force servo: a fingertip's speed per newton of its share of the grip's error, (1 − s) × its target
        """
    @force_gain_mm_s_per_n.setter
    def force_gain_mm_s_per_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_timeout_s(self) -> float:
        """
        `execution.force_timeout_s`: number from 0.01 to 120.0 (s): the grip must reach its target within this, else the trial stops
        """
    @force_timeout_s.setter
    def force_timeout_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_tolerance(self) -> float:
        """
        `execution.force_tolerance`: number from 0.01 to 0.9: the grip (sum of the normal-force readings over the sum of their targets) within this share of 1
        """
    @force_tolerance.setter
    def force_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def frame_period_s(self) -> float:
        """
        `execution.frame_period_s`: number from 0.001 to 1.0 (s): camera frame / visual servo period (at least `simulation.timestep_s`)
        """
    @frame_period_s.setter
    def frame_period_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_max_n(self) -> float:
        """
        `execution.grip_max_n`: number from 0.01 to 100.0 (N): largest target normal force of any one finger, N: below the tactile sensors' range (the `realistic` class saturates at 5 N) and the driver's force limit (8 N)
        """
    @grip_max_n.setter
    def grip_max_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_min_n(self) -> float:
        """
        `execution.grip_min_n`: number from 0.0 to 100.0 (N): smallest grip scale, N
        """
    @grip_min_n.setter
    def grip_min_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_safety(self) -> float:
        """
        `execution.grip_safety`: number from 1.0 to 100.0: friction capacity over estimated weight (docs/execution.md says why 5)
        """
    @grip_safety.setter
    def grip_safety(self, arg1: typing.Any) -> None:
        ...
    @property
    def hold_s(self) -> float:
        """
        `execution.hold_s`: number from 0.0 to 120.0 (s): the object is held this long after the lift, before the manipulation
        """
    @hold_s.setter
    def hold_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_mm(self) -> float:
        """
        `execution.lift_mm`: number from 5.0 to 200.0 (mm): pick-up height; picked up means the object's bottom above half of it
        """
    @lift_mm.setter
    def lift_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_speed_mm_s(self) -> float:
        """
        `execution.lift_speed_mm_s`: number from 1.0 to 1000.0 (mm/s): pick-up speed
        """
    @lift_speed_mm_s.setter
    def lift_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_move_s(self) -> float:
        """
        `execution.manip_move_s`: number from 0.01 to 10.0 (s): duration of each of the 12 moves (±x, ±y, ±rotation, each out and back)
        """
    @manip_move_s.setter
    def manip_move_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_pause_s(self) -> float:
        """
        `execution.manip_pause_s`: number from 0.0 to 10.0 (s): pause after each move
        """
    @manip_pause_s.setter
    def manip_pause_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_rotation_deg(self) -> float:
        """
        `execution.manip_rotation_deg`: number from 0.0 to 90.0 (°): manipulation amplitude of the ± rotations
        """
    @manip_rotation_deg.setter
    def manip_rotation_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_translation_mm(self) -> float:
        """
        `execution.manip_translation_mm`: number from 0.0 to 50.0 (mm): manipulation amplitude of the ±x and ±y moves
        """
    @manip_translation_mm.setter
    def manip_translation_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_finger_force_n(self) -> float:
        """
        `execution.min_finger_force_n`: number from 0.0 to 100.0 (N): the grip is raised until no finger's target normal force is below this (`grip_max_n` still caps it): a target near the tactile sensors' dead zone, drift and noise (about 0.05 N in `realistic`) cannot be told from a lost contact
        """
    @min_finger_force_n.setter
    def min_finger_force_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def path_clearance_mm(self) -> float:
        """
        `execution.path_clearance_mm`: number from 0.0 to 50.0 (mm): gap kept between fingertip and object on the way to the preshape
        """
    @path_clearance_mm.setter
    def path_clearance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def plan_attempts(self) -> int:
        """
        `execution.plan_attempts`: integer from 1.0 to 100.0: GA runs (seeds `ga.random_seed`, +1, ...) until every route is clear, every contact reachable and no two fingertips meet on the way
        """
    @plan_attempts.setter
    def plan_attempts(self, arg1: typing.Any) -> None:
        ...
    @property
    def range_inset_mm(self) -> float:
        """
        `execution.range_inset_mm`: number from 0.0 to 20.0 (mm): the planner is given each finger's model range shrunk by this on every side (0–20 mm; the sector's inward offset, `FingerKinematics.range_polygon_inset`), so that the model's error cannot put a plan beyond the real finger's reach (docs/execution.md); an inset that leaves no room around a range's centre stops the trial; an object that no grasp within the shrunk ranges reaches is planned again in the full ones
        """
    @range_inset_mm.setter
    def range_inset_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> str:
        """
        `execution.seed`: one of auto/given: segmentation seed: `"auto"` finds it in the image; `"given"` takes the experiment's click (the object's centre as imaged)
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_gain(self) -> float:
        """
        `execution.servo_gain`: number from 0.01 to 1.0: share of the image error corrected per look at the preshape (0.01–1; the next look waits until the LED stands still)
        """
    @servo_gain.setter
    def servo_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_max_iterations(self) -> int:
        """
        `execution.servo_max_iterations`: integer from 1.0 to 100000.0: frames before the servo gives up
        """
    @servo_max_iterations.setter
    def servo_max_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_speed_mm_s(self) -> float:
        """
        `execution.servo_speed_mm_s`: number from 1.0 to 1000.0 (mm/s): fastest fingertip motion under visual feedback (1–1000; a move per frame of this × `frame_period_s`)
        """
    @servo_speed_mm_s.setter
    def servo_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_tolerance_px(self) -> float:
        """
        `execution.servo_tolerance_px`: number from 0.05 to 50.0 (px): the preshape is reached within this image distance
        """
    @servo_tolerance_px.setter
    def servo_tolerance_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def strategy(self) -> str:
        """
        `execution.strategy`: one of vision/tactile: what `vgrasp-controller` / `vgrasp run` execute: `"vision"` (§6) or `"tactile"` (§7.1). The controller always finds the seed itself (`seed = "given"` is refused there)
        """
    @strategy.setter
    def strategy(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_reference(self) -> bool:
        """
        `execution.table_reference`: True or False: before the approach each fingertip is lowered where it stands until its tactile sensor feels the table; where the model then puts it, against one tip radius above the table, corrects that finger's height for the rest of the trial (docs/execution.md: contacts at different heights tip the object when it is lifted); false: the model's tip plane
        """
    @table_reference.setter
    def table_reference(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_search_mm(self) -> float:
        """
        `execution.table_search_mm`: number from 0.5 to 50.0 (mm): the table reference lowers a fingertip at most this far below where the model puts the table; a finger that feels nothing keeps the model's height
        """
    @table_search_mm.setter
    def table_search_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_touch_speed_mm_s(self) -> float:
        """
        `execution.table_touch_speed_mm_s`: number from 0.1 to 100.0 (mm/s): lowering speed of the table reference (its overshoot is this × the servo's lag)
        """
    @table_touch_speed_mm_s.setter
    def table_touch_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_close_speed_mm_s(self) -> float:
        """
        `execution.tactile_close_speed_mm_s`: number from 0.1 to 500.0 (mm/s): closing speed
        """
    @tactile_close_speed_mm_s.setter
    def tactile_close_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_further_mm(self) -> float:
        """
        `execution.tactile_further_mm`: number from 0.0 to 50.0 (mm): the fixed further distance after contact (1 mm squeezes about 3 N in all, near the vision strategy's planned grip; 3 mm squeezes 9 N)
        """
    @tactile_further_mm.setter
    def tactile_further_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_preshape_radius_mm(self) -> float:
        """
        `execution.tactile_preshape_radius_mm`: number from 1.0 to 300.0 (mm): tactile baseline: fingertips start on this circle about the hand's centre
        """
    @tactile_preshape_radius_mm.setter
    def tactile_preshape_radius_mm(self, arg1: typing.Any) -> None:
        ...
class SceneConfig:
    """
    [scene] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def camera_seed(self) -> int:
        """
        `scene.camera_seed`: integer from 0.0 to 2147483647.0: draws the camera's pose and intrinsics within [camera]
        """
    @camera_seed.setter
    def camera_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_seed(self) -> int:
        """
        `scene.noise_seed`: integer from 0.0 to 2147483647.0: image and tactile noise
        """
    @noise_seed.setter
    def noise_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def object(self) -> str:
        """
        `scene.object`: non-empty text: a paper object's name (docs/objects.md)
        """
    @object.setter
    def object(self, arg1: typing.Any) -> None:
        ...
    @property
    def x_mm(self) -> float:
        """
        `scene.x_mm`: number from -200.0 to 200.0 (mm): the object's centroid on the table, hand frame (it must fit between the open hand's fingertips)
        """
    @x_mm.setter
    def x_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def y_mm(self) -> float:
        """
        `scene.y_mm`: number from -200.0 to 200.0 (mm): the object's centroid on the table, hand frame
        """
    @y_mm.setter
    def y_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def yaw_deg(self) -> float:
        """
        `scene.yaw_deg`: number from -3600.0 to 3600.0 (°): its rotation about the vertical
        """
    @yaw_deg.setter
    def yaw_deg(self, arg1: typing.Any) -> None:
        ...
class DriverConfig:
    """
    [driver] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def backoff_speed_rad_s(self) -> float:
        """
        `driver.backoff_speed_rad_s`: number from 0.001 to 100.0 (rad/s): a force-limit stop backs the offending finger off toward the open posture this fast
        """
    @backoff_speed_rad_s.setter
    def backoff_speed_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def camera_timeout_ms(self) -> float:
        """
        `driver.camera_timeout_ms`: number from 1.0 to 60000.0 (ms): a frame not complete within this is dropped
        """
    @camera_timeout_ms.setter
    def camera_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def degraded_min_share(self) -> float:
        """
        `driver.degraded_min_share`: number from 0.0 to 1.0: valid states per cycle over a full window below this: safety stop (0 turns the rule off)
        """
    @degraded_min_share.setter
    def degraded_min_share(self, arg1: typing.Any) -> None:
        ...
    @property
    def degraded_window_ms(self) -> float:
        """
        `driver.degraded_window_ms`: number from 10.0 to 60000.0 (ms): window of the valid-state share (at least 10 periods)
        """
    @degraded_window_ms.setter
    def degraded_window_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def driver(self) -> str:
        """
        `driver.driver`: non-empty text: `"sim"`: the simulated hand in-process, in lockstep; `"udp://HOST:PORT"`: a hand controller speaking docs/protocol.md (camera on PORT+1; PORT 1–65534)
        """
    @driver.setter
    def driver(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_clamp_n(self) -> float:
        """
        `driver.force_clamp_n`: number from 0.01 to 1000.0 (N): a finger reading above stops squeezing: its set-point is held where the finger is (at most `force_limit_n`)
        """
    @force_clamp_n.setter
    def force_clamp_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_filter_m(self) -> int:
        """
        `driver.force_filter_m`: integer from 1.0 to 32.0: M of the force filter
        """
    @force_filter_m.setter
    def force_filter_m(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_filter_n(self) -> int:
        """
        `driver.force_filter_n`: integer from 1.0 to 32.0: the force limit and a negative reading stop after N of the last M states (N ≤ M)
        """
    @force_filter_n.setter
    def force_filter_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_limit_n(self) -> float:
        """
        `driver.force_limit_n`: number from 0.01 to 1000.0 (N): any tactile reading above: safety stop
        """
    @force_limit_n.setter
    def force_limit_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def handshake_timeout_ms(self) -> float:
        """
        `driver.handshake_timeout_ms`: number from 1.0 to 600000.0 (ms): UDP driver: the hand controller must answer the session handshake within this
        """
    @handshake_timeout_ms.setter
    def handshake_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def holding_n(self) -> float:
        """
        `driver.holding_n`: number from 0.0 to 1000.0 (N): two fingers reading at least this at a stop: an object is held (`safe_state = "open"` then holds)
        """
    @holding_n.setter
    def holding_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def insecure(self) -> bool:
        """
        `driver.insecure`: True or False: UDP driver: use the all-zero key everyone knows instead of a key file: lab debugging only, logged as a warning
        """
    @insecure.setter
    def insecure(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_accel_max_rad_s2(self) -> float:
        """
        `driver.joint_accel_max_rad_s2`: number from 0.1 to 1000000.0 (rad/s²): commanded joint acceleration limit, rad/s²
        """
    @joint_accel_max_rad_s2.setter
    def joint_accel_max_rad_s2(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_jerk_max_rad_s3(self) -> float:
        """
        `driver.joint_jerk_max_rad_s3`: number from 1.0 to 1000000000.0 (rad/s³): commanded joint jerk limit while speeding up, rad/s³
        """
    @joint_jerk_max_rad_s3.setter
    def joint_jerk_max_rad_s3(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_margin_deg(self) -> float:
        """
        `driver.joint_margin_deg`: number from 0.0 to 20.0 (°): set-points are clamped this far inside each joint's limits
        """
    @joint_margin_deg.setter
    def joint_margin_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_speed_max_rad_s(self) -> float:
        """
        `driver.joint_speed_max_rad_s`: number from 0.01 to 1000.0 (rad/s): commanded joint velocity limit, rad/s (the command limiter, docs/driver.md)
        """
    @joint_speed_max_rad_s.setter
    def joint_speed_max_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_speed_stop_rad_s(self) -> float:
        """
        `driver.joint_speed_stop_rad_s`: number from 0.01 to 10000.0 (rad/s): a measured joint faster than this over 10 states: safety stop (`joint speed`)
        """
    @joint_speed_stop_rad_s.setter
    def joint_speed_stop_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_stop_tolerance_deg(self) -> float:
        """
        `driver.joint_stop_tolerance_deg`: number from 0.0 to 90.0 (°): a measured joint this far beyond its limit: safety stop (`joint limit`)
        """
    @joint_stop_tolerance_deg.setter
    def joint_stop_tolerance_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def key_file(self) -> str:
        """
        `driver.key_file`: text: UDP driver: the shared key file (64 hex digits, mode 0600; `vgrasp-hand-emulator --keygen FILE` makes one); required unless `insecure` ([protocol](protocol.md#keys-and-the-session))
        """
    @key_file.setter
    def key_file(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_accel_max_mm_s2(self) -> float:
        """
        `driver.lift_accel_max_mm_s2`: number from 1.0 to 1000000.0 (mm/s²): commanded lift acceleration limit
        """
    @lift_accel_max_mm_s2.setter
    def lift_accel_max_mm_s2(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_max_mm(self) -> float:
        """
        `driver.lift_max_mm`: number from 0.0 to 500.0 (mm): commanded lift range, upper end (at least `execution.lift_mm`)
        """
    @lift_max_mm.setter
    def lift_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_min_mm(self) -> float:
        """
        `driver.lift_min_mm`: number from 0.0 to 500.0 (mm): commanded lift range, lower end
        """
    @lift_min_mm.setter
    def lift_min_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_speed_max_mm_s(self) -> float:
        """
        `driver.lift_speed_max_mm_s`: number from 0.1 to 5000.0 (mm/s): commanded lift velocity limit
        """
    @lift_speed_max_mm_s.setter
    def lift_speed_max_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_timeout_ms(self) -> float:
        """
        `driver.link_timeout_ms`: number from 1.0 to 60000.0 (ms): the newest valid state this old (judged after `stall_grace` on-time cycles following an own stall): safety stop (at least one period)
        """
    @link_timeout_ms.setter
    def link_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def log(self) -> str:
        """
        `driver.log`: text: JSON-lines event log: a path, `"-"` for standard error, `""` for none
        """
    @log.setter
    def log(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_packet_age_ms(self) -> float:
        """
        `driver.max_packet_age_ms`: number from 0.0 to 10000.0 (ms): a state delivered this much slower than the fastest delivery seen is late: counted, not acted upon (0: off)
        """
    @max_packet_age_ms.setter
    def max_packet_age_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_state_age_ms(self) -> float:
        """
        `driver.max_state_age_ms`: number from 0.1 to 60000.0 (ms): no command is computed from a state older than this (its age at the loop's now)
        """
    @max_state_age_ms.setter
    def max_state_age_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def open_releases_object(self) -> bool:
        """
        `driver.open_releases_object`: True or False: `safe_state = "open"` opens even while an object is held
        """
    @open_releases_object.setter
    def open_releases_object(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_max_late(self) -> int:
        """
        `driver.overrun_max_late`: integer from 0.0 to 63.0: more own stalls (> `stall_threshold_ms`) than this in the window: safety stop (0–63; `--tolerate-host-stalls`: 63)
        """
    @overrun_max_late.setter
    def overrun_max_late(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_max_stall_ms(self) -> float:
        """
        `driver.overrun_max_stall_ms`: number from 0.1 to 60000.0 (ms): one wake-up later than this: safety stop (`overrun`); `--tolerate-host-stalls`: 1000
        """
    @overrun_max_stall_ms.setter
    def overrun_max_stall_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_window_ms(self) -> float:
        """
        `driver.overrun_window_ms`: number from 1.0 to 600000.0 (ms): the window of the stall budget
        """
    @overrun_window_ms.setter
    def overrun_window_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def period_ms(self) -> float:
        """
        `driver.period_ms`: number from 0.1 to 100.0 (ms): real-time cycle; with `sim`, a whole number of `simulation.timestep_s`
        """
    @period_ms.setter
    def period_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def press_error_deg(self) -> float:
        """
        `driver.press_error_deg`: number from 0.1 to 180.0 (°): ... (pressing without feeling it) ...
        """
    @press_error_deg.setter
    def press_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def require_realtime(self) -> bool:
        """
        `driver.require_realtime`: True or False: refuse to run (exit 6) without `SCHED_FIFO`, `mlockall` and a prefaulted stack
        """
    @require_realtime.setter
    def require_realtime(self, arg1: typing.Any) -> None:
        ...
    @property
    def rt_priority(self) -> int:
        """
        `driver.rt_priority`: integer from 1.0 to 99.0: `SCHED_FIFO` priority
        """
    @rt_priority.setter
    def rt_priority(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_lift(self) -> str:
        """
        `driver.safe_lift`: one of hold/lower: the lift in the safe state: `"hold"`, or `"lower"` to `lift_min_mm` slowly
        """
    @safe_lift.setter
    def safe_lift(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_linger_ms(self) -> float:
        """
        `driver.safe_linger_ms`: number from 0.0 to 10000.0 (ms): the safe command is repeated this long before the controller exits
        """
    @safe_linger_ms.setter
    def safe_linger_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_lower_speed_mm_s(self) -> float:
        """
        `driver.safe_lower_speed_mm_s`: number from 0.01 to 1000.0 (mm/s): how slowly `safe_lift = "lower"` lowers
        """
    @safe_lower_speed_mm_s.setter
    def safe_lower_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_state(self) -> str:
        """
        `driver.safe_state`: one of hold/open: `"hold"`: brake, then hold the last set-points (the grip stays); `"open"`: go to the open (start) posture, unless an object is held (see `open_releases_object`)
        """
    @safe_state.setter
    def safe_state(self, arg1: typing.Any) -> None:
        ...
    @property
    def sched_fifo(self) -> bool:
        """
        `driver.sched_fifo`: True or False: ask for `SCHED_FIFO` and locked memory for the real-time thread
        """
    @sched_fifo.setter
    def sched_fifo(self, arg1: typing.Any) -> None:
        ...
    @property
    def send_fail_cycles(self) -> int:
        """
        `driver.send_fail_cycles`: integer from 1.0 to 1000000.0: commands failing to send this many cycles in a row: safety stop
        """
    @send_fail_cycles.setter
    def send_fail_cycles(self, arg1: typing.Any) -> None:
        ...
    @property
    def stall_threshold_ms(self) -> float:
        """
        `driver.stall_threshold_ms`: number from 0.01 to 10000.0 (ms): a cycle that woke later than this is counted and logged as the controller's own stall
        """
    @stall_threshold_ms.setter
    def stall_threshold_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_negative_n(self) -> float:
        """
        `driver.tactile_negative_n`: number from -1000.0 to 0.0 (N): a tactile reading below this is implausible
        """
    @tactile_negative_n.setter
    def tactile_negative_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_stuck_ms(self) -> float:
        """
        `driver.tactile_stuck_ms`: number from 1.0 to 600000.0 (ms): ... for this long: safety stop (`sensor fault`)
        """
    @tactile_stuck_ms.setter
    def tactile_stuck_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_stuck_n(self) -> float:
        """
        `driver.tactile_stuck_n`: number from 0.0 to 1000.0 (N): a reading at most this while a flexion joint trails its command by `press_error_deg` ...
        """
    @tactile_stuck_n.setter
    def tactile_stuck_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def vision_timeout_ms(self) -> float:
        """
        `driver.vision_timeout_ms`: number from 10.0 to 600000.0 (ms): the vision/servo thread sent no set-point for this long (once it has sent one): safety stop
        """
    @vision_timeout_ms.setter
    def vision_timeout_ms(self, arg1: typing.Any) -> None:
        ...
class RealismConfig:
    """
    [realism] section: one attribute per key (docs/configuration.md).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The section's keys and values (an unset optional is None).
        """
    @property
    def backlash_deg(self) -> float:
        """
        `realism.backlash_deg`: number from 0.0 to 10.0 (°): play of each joint drive: a reversal takes this much command before the joint moves
        """
    @backlash_deg.setter
    def backlash_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def com_offset(self) -> float:
        """
        `realism.com_offset`: number from 0.0 to 0.4: centre of mass off the area centroid (non-uniform density) by up to this × the object's diameter, kept inside the footprint's hull
        """
    @com_offset.setter
    def com_offset(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_friction_max(self) -> float:
        """
        `realism.fingertip_friction_max`: number from 0.0 to 5.0: fingertip–object friction, upper bound
        """
    @fingertip_friction_max.setter
    def fingertip_friction_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_friction_min(self) -> float:
        """
        `realism.fingertip_friction_min`: number from 0.0 to 5.0: fingertip–object friction drawn in [min, max] (both 0: the object's documented value)
        """
    @fingertip_friction_min.setter
    def fingertip_friction_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_noise_deg(self) -> float:
        """
        `realism.joint_noise_deg`: number from 0.0 to 5.0 (°): Gaussian sigma on each joint reading
        """
    @joint_noise_deg.setter
    def joint_noise_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_quantum_deg(self) -> float:
        """
        `realism.joint_quantum_deg`: number from 0.0 to 5.0 (°): joint reading resolution (12-bit over ~200°)
        """
    @joint_quantum_deg.setter
    def joint_quantum_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_collisions(self) -> bool:
        """
        `realism.link_collisions`: True or False: finger links (capsules of 0.75 × the tip radius, at most 5 mm), fingertips and palm collide with the object, the table and the other fingers
        """
    @link_collisions.setter
    def link_collisions(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_base_error_mm(self) -> float:
        """
        `realism.model_base_error_mm`: number from 0.0 to 10.0 (mm): plant finger base = model's ± this in x and y
        """
    @model_base_error_mm.setter
    def model_base_error_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_link_error(self) -> float:
        """
        `realism.model_link_error`: number from 0.0 to 0.2: plant link length = model's × (1 ± this)
        """
    @model_link_error.setter
    def model_link_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_tip_radius_error_mm(self) -> float:
        """
        `realism.model_tip_radius_error_mm`: number from 0.0 to 3.0 (mm): plant fingertip radius = model's ± this
        """
    @model_tip_radius_error_mm.setter
    def model_tip_radius_error_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_zero_error_deg(self) -> float:
        """
        `realism.model_zero_error_deg`: number from 0.0 to 10.0 (°): joint reading = true angle + an offset within ± this
        """
    @model_zero_error_deg.setter
    def model_zero_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_max_mm(self) -> float:
        """
        `realism.object_height_max_mm`: number from 0.0 to 1000.0 (mm): drawn prism height, upper bound
        """
    @object_height_max_mm.setter
    def object_height_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_min_mm(self) -> float:
        """
        `realism.object_height_min_mm`: number from 0.0 to 1000.0 (mm): drawn prism height, lower bound (both 0: the documented height)
        """
    @object_height_min_mm.setter
    def object_height_min_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_mass_error(self) -> float:
        """
        `realism.object_mass_error`: number from 0.0 to 0.9: mass = documented × (height / documented height) × (1 ± this)
        """
    @object_mass_error.setter
    def object_mass_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def profile(self) -> str:
        """
        `realism.profile`: one of ideal/realistic/harsh: the named set of values applied before every key of the file (above)
        """
    @profile.setter
    def profile(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_lag_s(self) -> float:
        """
        `realism.servo_lag_s`: number from 0.0 to 1.0 (s): first-order time constant on every joint set-point
        """
    @servo_lag_s.setter
    def servo_lag_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction_max(self) -> float:
        """
        `realism.table_friction_max`: number from 0.0 to 5.0: object–table friction, upper bound
        """
    @table_friction_max.setter
    def table_friction_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction_min(self) -> float:
        """
        `realism.table_friction_min`: number from 0.0 to 5.0: object–table friction drawn in [min, max] (both 0: `simulation.table_friction`)
        """
    @table_friction_min.setter
    def table_friction_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_dead_zone_n(self) -> float:
        """
        `realism.tactile_dead_zone_n`: number from 0.0 to 1.0 (N): forces below this read 0
        """
    @tactile_dead_zone_n.setter
    def tactile_dead_zone_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_drift_n(self) -> float:
        """
        `realism.tactile_drift_n`: number from 0.0 to 1.0 (N): offset drift, linear in time, reaching ± this after 10 s
        """
    @tactile_drift_n.setter
    def tactile_drift_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_frame_error_deg(self) -> float:
        """
        `realism.tactile_frame_error_deg`: number from 0.0 to 45.0 (°): the sensor reads the force along its own normal, tilted from the true contact normal by up to this
        """
    @tactile_frame_error_deg.setter
    def tactile_frame_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_gain_error(self) -> float:
        """
        `realism.tactile_gain_error`: number from 0.0 to 0.9: each sensor's gain 1 ± this
        """
    @tactile_gain_error.setter
    def tactile_gain_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_hysteresis_n(self) -> float:
        """
        `realism.tactile_hysteresis_n`: number from 0.0 to 1.0 (N): width of the reading's play (it lags reversals of the force)
        """
    @tactile_hysteresis_n.setter
    def tactile_hysteresis_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_noise_n(self) -> float:
        """
        `realism.tactile_noise_n`: number from 0.0 to 1.0 (N): Gaussian sigma, added to `simulation.touch_noise_n` in quadrature
        """
    @tactile_noise_n.setter
    def tactile_noise_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_saturation_n(self) -> float:
        """
        `realism.tactile_saturation_n`: number from 0.0 to 1000.0 (N): readings clip at this
        """
    @tactile_saturation_n.setter
    def tactile_saturation_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tip_compliance_mm_per_n(self) -> float:
        """
        `realism.tip_compliance_mm_per_n`: number from 0.0 to 20.0 (mm/N): fingertip deflection per N along its closing direction at the start posture, realised by each finger's joint servo stiffness (0: `simulation.servo_kp`, about 2.5 mm/N)
        """
    @tip_compliance_mm_per_n.setter
    def tip_compliance_mm_per_n(self, arg1: typing.Any) -> None:
        ...
class Config:
    """
    The whole configuration; sections as attributes. See docs/configuration.md.
    """
    camera: CameraConfig
    driver: DriverConfig
    execution: ExecutionConfig
    exhaustive: ExhaustiveConfig
    ga: GAConfig
    hand: HandConfig
    quality: QualityConfig
    realism: RealismConfig
    scene: SceneConfig
    simulation: SimulationConfig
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
    def apply_profile(self, profile: str) -> None:
        """
        Sets every realism-profile value ([realism], the camera's share) to the named profile's.
        """
    def copy(self) -> Config:
        ...
    def to_dict(self) -> dict:
        """
        The whole effective configuration as a dict of the TOML file's shape (what tomllib.loads(to_toml()) gives, without printing and parsing).
        """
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
    def epsilon(self) -> float:
        """
        Ferrari-Canny epsilon (L1, quality.friction); 0: not force closure
        """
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
    def epsilon(self, s: typing.Any) -> float:
        """
        Ferrari-Canny epsilon of the contacts of s.
        """
    def evaluate(self, s: typing.Any) -> GraspEvaluation:
        """
        Q with every component.
        """
    def fitness(self, s: typing.Any) -> tuple[float, bool]:
        """
        The search's objective and whether s is force closure: (fitness, force_closure).
        """
    def samples_in_range(self, finger: typing.SupportsInt | typing.SupportsIndex) -> list[int]:
        """
        Contour sample indices inside the finger's range.
        """
    @property
    def contour(self) -> Contour:
        ...
    @property
    def friction(self) -> float:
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
    def force_closure(self) -> bool:
        ...
    @property
    def force_closure_found(self) -> bool:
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
    def islands(self) -> int:
        ...
    @property
    def operator_counts(self) -> dict:
        ...
    @property
    def polish_evaluations(self) -> int:
        ...
    @property
    def polished_elites(self) -> int:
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
    def run(self, quality: GraspQuality, seed: typing.Any = None) -> GAResult:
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
    def force_closure(self) -> bool:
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
    def decode_ms(self) -> float:
        ...
    @property
    def epsilon_ms(self) -> float:
        ...
    @property
    def ga_ms(self) -> float:
        ...
    @property
    def plan_ms(self) -> float:
        ...
    @property
    def polish_ms(self) -> float:
        ...
    @property
    def setup_ms(self) -> float:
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
    @property
    def warning(self) -> str:
        """
        one line when no force-closure grasp was found; empty otherwise
        """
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
    def set_random_seed(self, seed: typing.Any) -> None:
        """
        Sets ga.random_seed (0 to 2^63 - 1) for the next plans; the rest of the configuration and the working memory stay.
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
    def range_polygon_inset(self, inset_mm: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        The range shrunk by inset_mm on every side (mm), as the planner is given it.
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
    def height_correction_mm(self) -> float:
        """
        The table reference's height correction: commanded this far above the model's tip plane, mm
        """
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
    def table_found(self) -> bool:
        """
        The table reference felt the table (else the model's height was kept)
        """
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
    def grasped(self) -> bool:
        ...
    @property
    def grip_n(self) -> float:
        ...
    @property
    def led_search_steps(self) -> int:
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
    def contact_error_mm(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        """
        Truth: each fingertip's true contact to the planned contact point at the end of the approach, mm
        """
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
    def judge(self) -> dict:
        """
        What the truth judge saw at the end of the lift and at the end of the trial.
        """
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
    def preshape_led_error_px(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        """
        Truth: each LED's true projection to the planned image goal at the end of the preshape, px
        """
    @property
    def preshape_tip_height_mm(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        """
        Truth: each fingertip centre's height above the table at the end of the preshape, mm
        """
    @property
    def reason(self) -> str:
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
    def truth(self) -> dict:
        """
        The values drawn for this trial within [realism] (never told to the controller).
        """
    @property
    def wall_time_s(self) -> float:
        ...
class TrialRecording:
    """
    A playback of a trial: observer-camera frames at a reduced rate and size, tactile and true forces over time (see sim/trial.h). Read the lists after the trial.
    """
    def __init__(self) -> None:
        ...
    @property
    def force_period_s(self) -> float:
        ...
    @force_period_s.setter
    def force_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def force_t_s(self) -> list[float]:
        ...
    @property
    def frame_period_s(self) -> float:
        ...
    @frame_period_s.setter
    def frame_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frame_scale(self) -> float:
        ...
    @frame_scale.setter
    def frame_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frame_t_s(self) -> list[float]:
        ...
    @property
    def frames(self) -> list:
        ...
    @property
    def max_frames(self) -> int:
        ...
    @max_frames.setter
    def max_frames(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def sim_time_s(self) -> float:
        """
        Simulated time so far (may be read while the trial runs).
        """
    @property
    def touch_n(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def true_force_n(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class RealtimeGrant:
    """
    What the real-time thread was granted.
    """
    def missing(self) -> str:
        """
        What is missing, with the system's reasons (empty: nothing).
        """
    @property
    def mlock_error(self) -> str:
        ...
    @property
    def mlockall(self) -> bool:
        ...
    @property
    def priority(self) -> int:
        ...
    @property
    def sched_error(self) -> str:
        ...
    @property
    def sched_fifo(self) -> bool:
        ...
    @property
    def stack_prefaulted(self) -> bool:
        ...
class LinkCounters:
    """
    Per-link datagram counters: every datagram received lands in exactly one verdict.
    """
    @property
    def accepted(self) -> int:
        ...
    @property
    def bad_version(self) -> int:
        ...
    @property
    def clock_steps(self) -> int:
        ...
    @property
    def corrupt(self) -> int:
        ...
    @property
    def duplicate(self) -> int:
        ...
    @property
    def late(self) -> int:
        ...
    @property
    def off_clock(self) -> int:
        ...
    @property
    def received(self) -> int:
        ...
    @property
    def reordered(self) -> int:
        ...
    @property
    def seq_jump(self) -> int:
        ...
    @property
    def unauthenticated(self) -> int:
        ...
    @property
    def wrong_type(self) -> int:
        ...
class TimingSummary:
    """
    The real-time loop's cycle timing (microseconds).
    """
    @property
    def compute_p50_us(self) -> float:
        ...
    @property
    def compute_p99_us(self) -> float:
        ...
    @property
    def cycles(self) -> int:
        ...
    @property
    def deadline_misses(self) -> int:
        ...
    @property
    def jitter_histogram(self) -> typing.Annotated[list[int], "FixedSize(17)"]:
        ...
    @property
    def jitter_p50_us(self) -> float:
        ...
    @property
    def jitter_p999_us(self) -> float:
        ...
    @property
    def jitter_p99_us(self) -> float:
        ...
    @property
    def jitter_worst_us(self) -> float:
        ...
    @property
    def late_p50_us(self) -> float:
        ...
    @property
    def late_p999_us(self) -> float:
        ...
    @property
    def late_p99_us(self) -> float:
        ...
    @property
    def late_worst_us(self) -> float:
        ...
    @property
    def stalls(self) -> int:
        ...
    @property
    def worst_cycle(self) -> int:
        ...
class ControllerResult:
    """
    The controller's result (docs/driver.md); to_json() is the line vgrasp-controller prints last.
    """
    def to_json(self) -> str:
        """
        The result as the JSON line vgrasp-controller prints.
        """
    @property
    def events_dropped(self) -> int:
        ...
    @property
    def exit_code(self) -> int:
        ...
    @property
    def limited_cycles(self) -> int:
        ...
    @property
    def link(self) -> LinkCounters:
        ...
    @property
    def outcome(self) -> str:
        ...
    @property
    def realtime(self) -> RealtimeGrant:
        ...
    @property
    def reason(self) -> str:
        ...
    @property
    def report(self) -> ExecutionReport | None:
        """
        The execution report (None when no grasp ran).
        """
    @property
    def share_at_stop(self) -> float:
        ...
    @property
    def signal_cycle(self) -> int:
        ...
    @property
    def silence_at_stop_ms(self) -> float:
        ...
    @property
    def since_last_valid_ms(self) -> float:
        ...
    @property
    def stale_states(self) -> int:
        ...
    @property
    def stop(self) -> str:
        ...
    @property
    def stop_cycle(self) -> int:
        ...
    @property
    def timing(self) -> TimingSummary:
        ...
    @property
    def wall_s(self) -> float:
        ...
class BareLoopResult:
    """
    A bare loop's result (docs/driver.md); to_json() is the line vgrasp-controller --bare-loop prints.
    """
    def to_dict(self) -> dict:
        """
        The JSON line as a dict.
        """
    def to_json(self) -> str:
        """
        The result as the JSON line vgrasp-controller --bare-loop prints.
        """
    @property
    def mlockall(self) -> bool:
        ...
    @property
    def sched_fifo(self) -> bool:
        ...
    @property
    def timing(self) -> TimingSummary:
        ...
def bare_sleep_loop(period_ms: typing.SupportsFloat | typing.SupportsIndex = 1.0, seconds: typing.SupportsFloat | typing.SupportsIndex = 1.0, fifo: bool = False, priority: typing.SupportsInt | typing.SupportsIndex = 80) -> BareLoopResult:
    """
    A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread (the machine's wake-up latency); returns a BareLoopResult.
    """
def camera_profile_toml(profile: str) -> str:
    """
    A configuration (TOML) whose [camera] section is the named realism profile's camera.
    """
def config_fields(section: str) -> list:
    """
    The description of every key of a section, in the file's order: name, kind, unit, bounds (lo, hi, lo_open), odd, zero_off, choices, preset, doc and source (docs/configuration.md is made from it).
    """
def config_sections() -> list[str]:
    """
    The configuration's sections in the file's order; "hand.finger" stands for [hand.thumb] ... [hand.ring].
    """
def default_hand_geometry() -> HandGeometry:
    """
    The default hand geometry.
    """
def detect_leds(image: numpy.ndarray) -> numpy.typing.NDArray[numpy.float64]:
    """
    Bright-blob centroids of a grey image (px).
    """
def exhaustive_search(quality: GraspQuality, samples: typing.SupportsInt | typing.SupportsIndex = 128, require_force_closure: bool = False) -> ExhaustiveResult:
    """
    Exact best Q over N samples per finger, restricted to the samples inside each finger's range (with require_force_closure: the best among the force-closure grasps when there is one).
    """
def extract_contour(image: numpy.ndarray, segmentation: Segmentation, config: VisionConfig = ...) -> Contour:
    """
    Sub-pixel outer boundary from the grey levels along the mask's edge, resampled, with normals.
    """
def ferrari_canny_epsilon(contacts: typing.Any, inward_normals: typing.Any, centre: typing.Any, friction: typing.SupportsFloat | typing.SupportsIndex = 0.5, torque_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> float:
    """
    Planar Ferrari-Canny epsilon (L1) of up to 4 point contacts with friction; 0 when not force closure.
    """
def find_object_seed(image: numpy.ndarray) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"] | None:
    """
    A point inside the largest dark object not touching the border, or None.
    """
def first_camera_frame(spec: TrialSpec, config: Config = ...) -> numpy.ndarray:
    """
    The simulated camera's first view of a trial's scene (uint8 grey), before anything moves.
    """
def frame_for_outline(points: typing.Any) -> tuple[float, float, float, float]:
    """
    The frame (x0, y0, width, height) the default hand is laid out in for an outline.
    """
def limit_simd_path(cap: str) -> str:
    """
    Caps the batched grasp quality's instruction set ("scalar", "avx2", "avx512"; a wider cap than the processor has means its widest) for the whole process, as the environment variable VGRASP_SIMD does; returns the cap before.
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
def run_controller(config: Config, driver: str | None = None, log: str | None = None, idle_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, handle_signals: bool = True) -> ControllerResult:
    """
    Runs the embedded controller (a grasp, or idle_s seconds of holding) against the driver ("sim" or "udp://HOST:PORT"; default: the configuration's). Returns a ControllerResult.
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
def simd_path() -> str:
    """
    The instruction set the batched grasp quality uses here: "avx512", "avx2" or "scalar" (every path gives the same values to the bit).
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
