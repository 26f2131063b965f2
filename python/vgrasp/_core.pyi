"""
vgrasp core: vision, grasp quality, genetic algorithm, trajectories, execution, simulation (C++)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BareLoopResult', 'CameraConfig', 'CameraFaults', 'CameraModel', 'Config', 'ConfigError', 'Contour', 'ControllerResult', 'DriverConfig', 'Error', 'ExecutionConfig', 'ExecutionReport', 'ExhaustiveConfig', 'ExhaustiveResult', 'FINGER_NAMES', 'Finger', 'FingerGeometry', 'FingerKinematics', 'FingerReport', 'GAConfig', 'GAResult', 'GeneticAlgorithm', 'GraspEvaluation', 'GraspQuality', 'Hand', 'HandConfig', 'HandGeometry', 'HandKinematics', 'InputError', 'LinkCounters', 'ObjectSpec', 'PhaseReport', 'PlanResult', 'PlanTiming', 'Planner', 'QualityConfig', 'RealismConfig', 'RealtimeGrant', 'RenderParams', 'SceneConfig', 'Segmentation', 'SimulationConfig', 'TimingSummary', 'Trajectory', 'TrajectoryConfig', 'TrialOutcome', 'TrialRecording', 'TrialSpec', 'VisionConfig', 'bare_sleep_loop', 'camera_profile_toml', 'default_hand_geometry', 'detect_leds', 'exhaustive_search', 'extract_contour', 'ferrari_canny_epsilon', 'find_object_seed', 'first_camera_frame', 'frame_for_outline', 'object_names', 'object_spec', 'parse_udp_url', 'plan_trajectories', 'random_trial', 'read_image', 'render_object', 'run_controller', 'run_trial', 'segment', 'solve_forces', 'to_grey', 'write_image']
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
    fill_holes: bool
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
    def edge_reach_px(self) -> int:
        ...
    @edge_reach_px.setter
    def edge_reach_px(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def seed_window_px(self) -> int:
        ...
    @seed_window_px.setter
    def seed_window_px(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def smoothing_sigma_px(self) -> float:
        ...
    @smoothing_sigma_px.setter
    def smoothing_sigma_px(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def working_size_px(self) -> int:
        ...
    @working_size_px.setter
    def working_size_px(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    require_force_closure: bool
    def __init__(self) -> None:
        ...
    def apply_preset(self, name: str) -> None:
        """
        Resets the section to the preset "default" or "paper".
        """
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
    @property
    def friction(self) -> float:
        ...
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def preset(self) -> str:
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
    def apply_preset(self, name: str) -> None:
        """
        Resets the section to the preset "default" or "paper".
        """
    @property
    def elite_separation(self) -> float:
        ...
    @elite_separation.setter
    def elite_separation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def islands(self) -> int:
        ...
    @islands.setter
    def islands(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def migration_interval(self) -> int:
        ...
    @migration_interval.setter
    def migration_interval(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def polish_elites(self) -> int:
        ...
    @polish_elites.setter
    def polish_elites(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def population(self) -> int:
        ...
    @population.setter
    def population(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def preset(self) -> str:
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
        `simulation.arm_kp`: number from 100.0 to 1000000.0
        """
    @arm_kp.setter
    def arm_kp(self, arg1: typing.Any) -> None:
        ...
    @property
    def contact_timeconst_s(self) -> float:
        """
        `simulation.contact_timeconst_s`: number from 0.0002 to 0.1
        """
    @contact_timeconst_s.setter
    def contact_timeconst_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_damping(self) -> float:
        """
        `simulation.joint_damping`: number from 0.0 to 1000.0
        """
    @joint_damping.setter
    def joint_damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_mass_g(self) -> float:
        """
        `simulation.link_mass_g`: number from 0.01 to 10000.0
        """
    @link_mass_g.setter
    def link_mass_g(self, arg1: typing.Any) -> None:
        ...
    @property
    def noslip_iterations(self) -> int:
        """
        `simulation.noslip_iterations`: integer from 0.0 to 1000.0
        """
    @noslip_iterations.setter
    def noslip_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_friction(self) -> float | None:
        """
        `simulation.object_friction`: number from 0.01 to 5.0, or None (unset)
        """
    @object_friction.setter
    def object_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_mm(self) -> float | None:
        """
        `simulation.object_height_mm`: number from 0.5 to 1000.0, or None (unset)
        """
    @object_height_mm.setter
    def object_height_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_mass_g(self) -> float | None:
        """
        `simulation.object_mass_g`: number from 0.1 to 100000.0, or None (unset)
        """
    @object_mass_g.setter
    def object_mass_g(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_kp(self) -> float:
        """
        `simulation.servo_kp`: number from 0.1 to 100.0
        """
    @servo_kp.setter
    def servo_kp(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction(self) -> float:
        """
        `simulation.table_friction`: number from 0.0 to 5.0
        """
    @table_friction.setter
    def table_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def timestep_s(self) -> float:
        """
        `simulation.timestep_s`: number from 0.0001 to 0.01
        """
    @timestep_s.setter
    def timestep_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def touch_noise_n(self) -> float:
        """
        `simulation.touch_noise_n`: number from 0.0 to 1.0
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
        `camera.background_level`: number from 0.0 to 255.0
        """
    @background_level.setter
    def background_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def blur_sigma_px(self) -> float:
        """
        `camera.blur_sigma_px`: number from 0.0 to 10.0
        """
    @blur_sigma_px.setter
    def blur_sigma_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def distance_jitter_mm(self) -> float:
        """
        `camera.distance_jitter_mm`: number from 0.0 to 1000.0
        """
    @distance_jitter_mm.setter
    def distance_jitter_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def distance_mm(self) -> float:
        """
        `camera.distance_mm`: number from 50.0 to 10000.0
        """
    @distance_mm.setter
    def distance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def distortion_max(self) -> float:
        """
        `camera.distortion_max`: number from 0.0 to 0.2
        """
    @distortion_max.setter
    def distortion_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_level(self) -> float:
        """
        `camera.fingertip_level`: number from 0.0 to 255.0
        """
    @fingertip_level.setter
    def fingertip_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def flicker(self) -> float:
        """
        `camera.flicker`: number from 0.0 to 0.5
        """
    @flicker.setter
    def flicker(self, arg1: typing.Any) -> None:
        ...
    @property
    def focal_jitter(self) -> float:
        """
        `camera.focal_jitter`: number from 0.0 to 0.5
        """
    @focal_jitter.setter
    def focal_jitter(self, arg1: typing.Any) -> None:
        ...
    @property
    def focal_px(self) -> float:
        """
        `camera.focal_px`: number from 10.0 to 1000000.0
        """
    @focal_px.setter
    def focal_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def hand_silhouette(self) -> bool:
        """
        `camera.hand_silhouette`: True or False
        """
    @hand_silhouette.setter
    def hand_silhouette(self, arg1: typing.Any) -> None:
        ...
    @property
    def height(self) -> int:
        """
        `camera.height`: integer from 64.0 to 8192.0
        """
    @height.setter
    def height(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_bloom_gain(self) -> float:
        """
        `camera.led_bloom_gain`: number from 0.0 to 4.0
        """
    @led_bloom_gain.setter
    def led_bloom_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_bloom_px(self) -> float:
        """
        `camera.led_bloom_px`: number from 0.0 to 20.0
        """
    @led_bloom_px.setter
    def led_bloom_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_level(self) -> float:
        """
        `camera.led_level`: number from 0.0 to 255.0
        """
    @led_level.setter
    def led_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def led_radius_mm(self) -> float:
        """
        `camera.led_radius_mm`: number from 0.1 to 20.0
        """
    @led_radius_mm.setter
    def led_radius_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def light_gradient_max(self) -> float:
        """
        `camera.light_gradient_max`: number from 0.0 to 0.5
        """
    @light_gradient_max.setter
    def light_gradient_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_level(self) -> float:
        """
        `camera.link_level`: number from 0.0 to 255.0
        """
    @link_level.setter
    def link_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def mirror(self) -> bool:
        """
        `camera.mirror`: True or False
        """
    @mirror.setter
    def mirror(self, arg1: typing.Any) -> None:
        ...
    @property
    def mirror_probability(self) -> float:
        """
        `camera.mirror_probability`: number from 0.0 to 1.0
        """
    @mirror_probability.setter
    def mirror_probability(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_sigma(self) -> float:
        """
        `camera.noise_sigma`: number from 0.0 to 60.0
        """
    @noise_sigma.setter
    def noise_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_level(self) -> float:
        """
        `camera.object_level`: number from 0.0 to 255.0
        """
    @object_level.setter
    def object_level(self, arg1: typing.Any) -> None:
        ...
    @property
    def principal_jitter_px(self) -> float:
        """
        `camera.principal_jitter_px`: number from 0.0 to 1000.0
        """
    @principal_jitter_px.setter
    def principal_jitter_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def shift_max_mm(self) -> float:
        """
        `camera.shift_max_mm`: number from 0.0 to 200.0
        """
    @shift_max_mm.setter
    def shift_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def tilt_max_deg(self) -> float:
        """
        `camera.tilt_max_deg`: number from 0.0 to 30.0
        """
    @tilt_max_deg.setter
    def tilt_max_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def vignette(self) -> float:
        """
        `camera.vignette`: number from 0.0 to 0.9
        """
    @vignette.setter
    def vignette(self, arg1: typing.Any) -> None:
        ...
    @property
    def width(self) -> int:
        """
        `camera.width`: integer from 64.0 to 8192.0
        """
    @width.setter
    def width(self, arg1: typing.Any) -> None:
        ...
    @property
    def yaw_max_deg(self) -> float:
        """
        `camera.yaw_max_deg`: number from 0.0 to 180.0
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
        `execution.approach_distance_mm`: number from 0.5 to 100.0
        """
    @approach_distance_mm.setter
    def approach_distance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def approach_overrun_mm(self) -> float:
        """
        `execution.approach_overrun_mm`: number from 0.5 to 100.0
        """
    @approach_overrun_mm.setter
    def approach_overrun_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def approach_speed_mm_s(self) -> float:
        """
        `execution.approach_speed_mm_s`: number from 0.1 to 500.0
        """
    @approach_speed_mm_s.setter
    def approach_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_density_g_cm3(self) -> float:
        """
        `execution.assumed_density_g_cm3`: number from 0.01 to 30.0
        """
    @assumed_density_g_cm3.setter
    def assumed_density_g_cm3(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_friction(self) -> float:
        """
        `execution.assumed_friction`: number from 0.01 to 5.0
        """
    @assumed_friction.setter
    def assumed_friction(self, arg1: typing.Any) -> None:
        ...
    @property
    def assumed_height_mm(self) -> float:
        """
        `execution.assumed_height_mm`: number from 0.5 to 1000.0
        """
    @assumed_height_mm.setter
    def assumed_height_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def broyden(self) -> bool:
        """
        `execution.broyden`: True or False
        """
    @broyden.setter
    def broyden(self, arg1: typing.Any) -> None:
        ...
    @property
    def calibration_both_signs(self) -> bool:
        """
        `execution.calibration_both_signs`: True or False
        """
    @calibration_both_signs.setter
    def calibration_both_signs(self, arg1: typing.Any) -> None:
        ...
    @property
    def calibration_move_mm(self) -> float:
        """
        `execution.calibration_move_mm`: number from 0.5 to 10.0
        """
    @calibration_move_mm.setter
    def calibration_move_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def contact_threshold_n(self) -> float:
        """
        `execution.contact_threshold_n`: number from 0.001 to 10.0
        """
    @contact_threshold_n.setter
    def contact_threshold_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_gain_mm_s_per_n(self) -> float:
        """
        `execution.force_gain_mm_s_per_n`: number from 0.001 to 1000.0
        """
    @force_gain_mm_s_per_n.setter
    def force_gain_mm_s_per_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_timeout_s(self) -> float:
        """
        `execution.force_timeout_s`: number from 0.01 to 120.0
        """
    @force_timeout_s.setter
    def force_timeout_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_tolerance(self) -> float:
        """
        `execution.force_tolerance`: number from 0.01 to 0.9
        """
    @force_tolerance.setter
    def force_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def frame_period_s(self) -> float:
        """
        `execution.frame_period_s`: number from 0.001 to 1.0
        """
    @frame_period_s.setter
    def frame_period_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_max_n(self) -> float:
        """
        `execution.grip_max_n`: number from 0.01 to 100.0
        """
    @grip_max_n.setter
    def grip_max_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_min_n(self) -> float:
        """
        `execution.grip_min_n`: number from 0.0 to 100.0
        """
    @grip_min_n.setter
    def grip_min_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def grip_safety(self) -> float:
        """
        `execution.grip_safety`: number from 1.0 to 100.0
        """
    @grip_safety.setter
    def grip_safety(self, arg1: typing.Any) -> None:
        ...
    @property
    def hold_s(self) -> float:
        """
        `execution.hold_s`: number from 0.0 to 120.0
        """
    @hold_s.setter
    def hold_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_mm(self) -> float:
        """
        `execution.lift_mm`: number from 5.0 to 200.0
        """
    @lift_mm.setter
    def lift_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_speed_mm_s(self) -> float:
        """
        `execution.lift_speed_mm_s`: number from 1.0 to 1000.0
        """
    @lift_speed_mm_s.setter
    def lift_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_move_s(self) -> float:
        """
        `execution.manip_move_s`: number from 0.01 to 10.0
        """
    @manip_move_s.setter
    def manip_move_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_pause_s(self) -> float:
        """
        `execution.manip_pause_s`: number from 0.0 to 10.0
        """
    @manip_pause_s.setter
    def manip_pause_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_rotation_deg(self) -> float:
        """
        `execution.manip_rotation_deg`: number from 0.0 to 90.0
        """
    @manip_rotation_deg.setter
    def manip_rotation_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def manip_translation_mm(self) -> float:
        """
        `execution.manip_translation_mm`: number from 0.0 to 50.0
        """
    @manip_translation_mm.setter
    def manip_translation_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def path_clearance_mm(self) -> float:
        """
        `execution.path_clearance_mm`: number from 0.0 to 50.0
        """
    @path_clearance_mm.setter
    def path_clearance_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def plan_attempts(self) -> int:
        """
        `execution.plan_attempts`: integer from 1.0 to 100.0
        """
    @plan_attempts.setter
    def plan_attempts(self, arg1: typing.Any) -> None:
        ...
    @property
    def range_inset_mm(self) -> float:
        """
        `execution.range_inset_mm`: number from 0.0 to 20.0
        """
    @range_inset_mm.setter
    def range_inset_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> str:
        """
        `execution.seed`: one of auto/given
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_gain(self) -> float:
        """
        `execution.servo_gain`: number from 0.01 to 1.0
        """
    @servo_gain.setter
    def servo_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_max_iterations(self) -> int:
        """
        `execution.servo_max_iterations`: integer from 1.0 to 100000.0
        """
    @servo_max_iterations.setter
    def servo_max_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_speed_mm_s(self) -> float:
        """
        `execution.servo_speed_mm_s`: number from 1.0 to 1000.0
        """
    @servo_speed_mm_s.setter
    def servo_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_tolerance_px(self) -> float:
        """
        `execution.servo_tolerance_px`: number from 0.05 to 50.0
        """
    @servo_tolerance_px.setter
    def servo_tolerance_px(self, arg1: typing.Any) -> None:
        ...
    @property
    def strategy(self) -> str:
        """
        `execution.strategy`: one of vision/tactile
        """
    @strategy.setter
    def strategy(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_close_speed_mm_s(self) -> float:
        """
        `execution.tactile_close_speed_mm_s`: number from 0.1 to 500.0
        """
    @tactile_close_speed_mm_s.setter
    def tactile_close_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_further_mm(self) -> float:
        """
        `execution.tactile_further_mm`: number from 0.0 to 50.0
        """
    @tactile_further_mm.setter
    def tactile_further_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_preshape_radius_mm(self) -> float:
        """
        `execution.tactile_preshape_radius_mm`: number from 1.0 to 300.0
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
        `scene.camera_seed`: integer from 0.0 to 2147483647.0
        """
    @camera_seed.setter
    def camera_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise_seed(self) -> int:
        """
        `scene.noise_seed`: integer from 0.0 to 2147483647.0
        """
    @noise_seed.setter
    def noise_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def object(self) -> str:
        """
        `scene.object`: non-empty text
        """
    @object.setter
    def object(self, arg1: typing.Any) -> None:
        ...
    @property
    def x_mm(self) -> float:
        """
        `scene.x_mm`: number from -200.0 to 200.0
        """
    @x_mm.setter
    def x_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def y_mm(self) -> float:
        """
        `scene.y_mm`: number from -200.0 to 200.0
        """
    @y_mm.setter
    def y_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def yaw_deg(self) -> float:
        """
        `scene.yaw_deg`: number from -3600.0 to 3600.0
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
        `driver.backoff_speed_rad_s`: number from 0.001 to 100.0
        """
    @backoff_speed_rad_s.setter
    def backoff_speed_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def camera_timeout_ms(self) -> float:
        """
        `driver.camera_timeout_ms`: number from 1.0 to 60000.0
        """
    @camera_timeout_ms.setter
    def camera_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def degraded_min_share(self) -> float:
        """
        `driver.degraded_min_share`: number from 0.0 to 1.0
        """
    @degraded_min_share.setter
    def degraded_min_share(self, arg1: typing.Any) -> None:
        ...
    @property
    def degraded_window_ms(self) -> float:
        """
        `driver.degraded_window_ms`: number from 10.0 to 60000.0
        """
    @degraded_window_ms.setter
    def degraded_window_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def driver(self) -> str:
        """
        `driver.driver`: non-empty text
        """
    @driver.setter
    def driver(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_clamp_n(self) -> float:
        """
        `driver.force_clamp_n`: number from 0.01 to 1000.0
        """
    @force_clamp_n.setter
    def force_clamp_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_filter_m(self) -> int:
        """
        `driver.force_filter_m`: integer from 1.0 to 32.0
        """
    @force_filter_m.setter
    def force_filter_m(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_filter_n(self) -> int:
        """
        `driver.force_filter_n`: integer from 1.0 to 32.0
        """
    @force_filter_n.setter
    def force_filter_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def force_limit_n(self) -> float:
        """
        `driver.force_limit_n`: number from 0.01 to 1000.0
        """
    @force_limit_n.setter
    def force_limit_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def handshake_timeout_ms(self) -> float:
        """
        `driver.handshake_timeout_ms`: number from 1.0 to 600000.0
        """
    @handshake_timeout_ms.setter
    def handshake_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def holding_n(self) -> float:
        """
        `driver.holding_n`: number from 0.0 to 1000.0
        """
    @holding_n.setter
    def holding_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def insecure(self) -> bool:
        """
        `driver.insecure`: True or False
        """
    @insecure.setter
    def insecure(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_accel_max_rad_s2(self) -> float:
        """
        `driver.joint_accel_max_rad_s2`: number from 0.1 to 1000000.0
        """
    @joint_accel_max_rad_s2.setter
    def joint_accel_max_rad_s2(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_jerk_max_rad_s3(self) -> float:
        """
        `driver.joint_jerk_max_rad_s3`: number from 1.0 to 1000000000.0
        """
    @joint_jerk_max_rad_s3.setter
    def joint_jerk_max_rad_s3(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_margin_deg(self) -> float:
        """
        `driver.joint_margin_deg`: number from 0.0 to 20.0
        """
    @joint_margin_deg.setter
    def joint_margin_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_speed_max_rad_s(self) -> float:
        """
        `driver.joint_speed_max_rad_s`: number from 0.01 to 1000.0
        """
    @joint_speed_max_rad_s.setter
    def joint_speed_max_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_speed_stop_rad_s(self) -> float:
        """
        `driver.joint_speed_stop_rad_s`: number from 0.01 to 10000.0
        """
    @joint_speed_stop_rad_s.setter
    def joint_speed_stop_rad_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_stop_tolerance_deg(self) -> float:
        """
        `driver.joint_stop_tolerance_deg`: number from 0.0 to 90.0
        """
    @joint_stop_tolerance_deg.setter
    def joint_stop_tolerance_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def key_file(self) -> str:
        """
        `driver.key_file`: text
        """
    @key_file.setter
    def key_file(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_accel_max_mm_s2(self) -> float:
        """
        `driver.lift_accel_max_mm_s2`: number from 1.0 to 1000000.0
        """
    @lift_accel_max_mm_s2.setter
    def lift_accel_max_mm_s2(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_max_mm(self) -> float:
        """
        `driver.lift_max_mm`: number from 0.0 to 500.0
        """
    @lift_max_mm.setter
    def lift_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_min_mm(self) -> float:
        """
        `driver.lift_min_mm`: number from 0.0 to 500.0
        """
    @lift_min_mm.setter
    def lift_min_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def lift_speed_max_mm_s(self) -> float:
        """
        `driver.lift_speed_max_mm_s`: number from 0.1 to 5000.0
        """
    @lift_speed_max_mm_s.setter
    def lift_speed_max_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_timeout_ms(self) -> float:
        """
        `driver.link_timeout_ms`: number from 1.0 to 60000.0
        """
    @link_timeout_ms.setter
    def link_timeout_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def log(self) -> str:
        """
        `driver.log`: text
        """
    @log.setter
    def log(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_packet_age_ms(self) -> float:
        """
        `driver.max_packet_age_ms`: number from 0.0 to 10000.0
        """
    @max_packet_age_ms.setter
    def max_packet_age_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_state_age_ms(self) -> float:
        """
        `driver.max_state_age_ms`: number from 0.1 to 60000.0
        """
    @max_state_age_ms.setter
    def max_state_age_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def open_releases_object(self) -> bool:
        """
        `driver.open_releases_object`: True or False
        """
    @open_releases_object.setter
    def open_releases_object(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_max_late(self) -> int:
        """
        `driver.overrun_max_late`: integer from 0.0 to 63.0
        """
    @overrun_max_late.setter
    def overrun_max_late(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_max_stall_ms(self) -> float:
        """
        `driver.overrun_max_stall_ms`: number from 0.1 to 60000.0
        """
    @overrun_max_stall_ms.setter
    def overrun_max_stall_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def overrun_window_ms(self) -> float:
        """
        `driver.overrun_window_ms`: number from 1.0 to 600000.0
        """
    @overrun_window_ms.setter
    def overrun_window_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def period_ms(self) -> float:
        """
        `driver.period_ms`: number from 0.1 to 100.0
        """
    @period_ms.setter
    def period_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def press_error_deg(self) -> float:
        """
        `driver.press_error_deg`: number from 0.1 to 180.0
        """
    @press_error_deg.setter
    def press_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def require_realtime(self) -> bool:
        """
        `driver.require_realtime`: True or False
        """
    @require_realtime.setter
    def require_realtime(self, arg1: typing.Any) -> None:
        ...
    @property
    def rt_priority(self) -> int:
        """
        `driver.rt_priority`: integer from 1.0 to 99.0
        """
    @rt_priority.setter
    def rt_priority(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_lift(self) -> str:
        """
        `driver.safe_lift`: one of hold/lower
        """
    @safe_lift.setter
    def safe_lift(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_linger_ms(self) -> float:
        """
        `driver.safe_linger_ms`: number from 0.0 to 10000.0
        """
    @safe_linger_ms.setter
    def safe_linger_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_lower_speed_mm_s(self) -> float:
        """
        `driver.safe_lower_speed_mm_s`: number from 0.01 to 1000.0
        """
    @safe_lower_speed_mm_s.setter
    def safe_lower_speed_mm_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def safe_state(self) -> str:
        """
        `driver.safe_state`: one of hold/open
        """
    @safe_state.setter
    def safe_state(self, arg1: typing.Any) -> None:
        ...
    @property
    def sched_fifo(self) -> bool:
        """
        `driver.sched_fifo`: True or False
        """
    @sched_fifo.setter
    def sched_fifo(self, arg1: typing.Any) -> None:
        ...
    @property
    def send_fail_cycles(self) -> int:
        """
        `driver.send_fail_cycles`: integer from 1.0 to 1000000.0
        """
    @send_fail_cycles.setter
    def send_fail_cycles(self, arg1: typing.Any) -> None:
        ...
    @property
    def stall_threshold_ms(self) -> float:
        """
        `driver.stall_threshold_ms`: number from 0.01 to 10000.0
        """
    @stall_threshold_ms.setter
    def stall_threshold_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_negative_n(self) -> float:
        """
        `driver.tactile_negative_n`: number from -1000.0 to 0.0
        """
    @tactile_negative_n.setter
    def tactile_negative_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_stuck_ms(self) -> float:
        """
        `driver.tactile_stuck_ms`: number from 1.0 to 600000.0
        """
    @tactile_stuck_ms.setter
    def tactile_stuck_ms(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_stuck_n(self) -> float:
        """
        `driver.tactile_stuck_n`: number from 0.0 to 1000.0
        """
    @tactile_stuck_n.setter
    def tactile_stuck_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def vision_timeout_ms(self) -> float:
        """
        `driver.vision_timeout_ms`: number from 10.0 to 600000.0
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
        `realism.backlash_deg`: number from 0.0 to 10.0
        """
    @backlash_deg.setter
    def backlash_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def com_offset(self) -> float:
        """
        `realism.com_offset`: number from 0.0 to 0.4
        """
    @com_offset.setter
    def com_offset(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_friction_max(self) -> float:
        """
        `realism.fingertip_friction_max`: number from 0.0 to 5.0
        """
    @fingertip_friction_max.setter
    def fingertip_friction_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def fingertip_friction_min(self) -> float:
        """
        `realism.fingertip_friction_min`: number from 0.0 to 5.0
        """
    @fingertip_friction_min.setter
    def fingertip_friction_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_noise_deg(self) -> float:
        """
        `realism.joint_noise_deg`: number from 0.0 to 5.0
        """
    @joint_noise_deg.setter
    def joint_noise_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def joint_quantum_deg(self) -> float:
        """
        `realism.joint_quantum_deg`: number from 0.0 to 5.0
        """
    @joint_quantum_deg.setter
    def joint_quantum_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def link_collisions(self) -> bool:
        """
        `realism.link_collisions`: True or False
        """
    @link_collisions.setter
    def link_collisions(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_base_error_mm(self) -> float:
        """
        `realism.model_base_error_mm`: number from 0.0 to 10.0
        """
    @model_base_error_mm.setter
    def model_base_error_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_link_error(self) -> float:
        """
        `realism.model_link_error`: number from 0.0 to 0.2
        """
    @model_link_error.setter
    def model_link_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_tip_radius_error_mm(self) -> float:
        """
        `realism.model_tip_radius_error_mm`: number from 0.0 to 3.0
        """
    @model_tip_radius_error_mm.setter
    def model_tip_radius_error_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_zero_error_deg(self) -> float:
        """
        `realism.model_zero_error_deg`: number from 0.0 to 10.0
        """
    @model_zero_error_deg.setter
    def model_zero_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_max_mm(self) -> float:
        """
        `realism.object_height_max_mm`: number from 0.0 to 1000.0
        """
    @object_height_max_mm.setter
    def object_height_max_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_height_min_mm(self) -> float:
        """
        `realism.object_height_min_mm`: number from 0.0 to 1000.0
        """
    @object_height_min_mm.setter
    def object_height_min_mm(self, arg1: typing.Any) -> None:
        ...
    @property
    def object_mass_error(self) -> float:
        """
        `realism.object_mass_error`: number from 0.0 to 0.9
        """
    @object_mass_error.setter
    def object_mass_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def profile(self) -> str:
        """
        `realism.profile`: one of ideal/realistic/harsh
        """
    @profile.setter
    def profile(self, arg1: typing.Any) -> None:
        ...
    @property
    def servo_lag_s(self) -> float:
        """
        `realism.servo_lag_s`: number from 0.0 to 1.0
        """
    @servo_lag_s.setter
    def servo_lag_s(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction_max(self) -> float:
        """
        `realism.table_friction_max`: number from 0.0 to 5.0
        """
    @table_friction_max.setter
    def table_friction_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def table_friction_min(self) -> float:
        """
        `realism.table_friction_min`: number from 0.0 to 5.0
        """
    @table_friction_min.setter
    def table_friction_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_dead_zone_n(self) -> float:
        """
        `realism.tactile_dead_zone_n`: number from 0.0 to 1.0
        """
    @tactile_dead_zone_n.setter
    def tactile_dead_zone_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_drift_n(self) -> float:
        """
        `realism.tactile_drift_n`: number from 0.0 to 1.0
        """
    @tactile_drift_n.setter
    def tactile_drift_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_frame_error_deg(self) -> float:
        """
        `realism.tactile_frame_error_deg`: number from 0.0 to 45.0
        """
    @tactile_frame_error_deg.setter
    def tactile_frame_error_deg(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_gain_error(self) -> float:
        """
        `realism.tactile_gain_error`: number from 0.0 to 0.9
        """
    @tactile_gain_error.setter
    def tactile_gain_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_hysteresis_n(self) -> float:
        """
        `realism.tactile_hysteresis_n`: number from 0.0 to 1.0
        """
    @tactile_hysteresis_n.setter
    def tactile_hysteresis_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_noise_n(self) -> float:
        """
        `realism.tactile_noise_n`: number from 0.0 to 1.0
        """
    @tactile_noise_n.setter
    def tactile_noise_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tactile_saturation_n(self) -> float:
        """
        `realism.tactile_saturation_n`: number from 0.0 to 1000.0
        """
    @tactile_saturation_n.setter
    def tactile_saturation_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def tip_compliance_mm_per_n(self) -> float:
        """
        `realism.tip_compliance_mm_per_n`: number from 0.0 to 20.0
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
