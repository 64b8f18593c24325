"""Trials: one genome walking one terrain for up to T seconds, on a reusable diagram."""


import dataclasses
import math
import time

import numpy as np
from pydrake.math import RollPitchYaw
from pydrake.systems.analysis import Simulator

from .model.biped import horizontal_push, waist_height_ratio
from .gait import dominant_period, recurrence, step_census, stride_period
from .builder import CpgBipedDiagram
from .model.genome import Genome
from .model.network import HIP_L, HIP_R, KNEE_L, KNEE_R, ANKLE_L, ANKLE_R

DIVERGED_M = 1e4  # a position (m or rad) beyond this means the simulation blew up
MAX_DURATION_S = 600.0  # s, the longest trial (its fall-check times are held in memory)
MAX_INITIAL_SPEED_MPS = 2.0  # m/s, the largest initial speed along the ground
INITIAL_KNEE_BEND_RAD = 0.1  # rad, the start's knee flexion of both legs
CHECK_INTERVAL_S = 0.02  # s, the fall (and stall) checks' period: the simulator's advances
STALL_DISTANCE_M = 0.1  # m, a stall: less than this along the ground in a stall window


@dataclasses.dataclass(kw_only=True)
class PushConfig:
    force: float = 0.0  # N, constant horizontal force on the waist, + forward
    start: float = 4.05  # s, push start time, >= 0
    end: float = 4.8  # s, push end time, > start


@dataclasses.dataclass(kw_only=True)
class TrialConfig:
    """One trial (typed config). The initial state is the same for every genome."""

    duration: float = 30.0  # s, simulated time, > 0
    fall_height_ratio: float = 0.7  # 1, a fall: waist below this x its upright height
    step_angle: float = 0.2  # rad, initial hip split: leading (left) thigh forward by this
    forward_velocity: float = 0.3  # m/s, initial speed of the whole robot along the ground
    stall_window: float = 0.0  # s, >= 0; > 0: the trial also ends, a stall (not a fall),
    #   when the waist went less than STALL_DISTANCE_M along the ground in this long
    push: PushConfig | None = None
    knockout: list[int] = dataclasses.field(default_factory=list)  # NMs (1-4) removed
    mass_scale: float = 1.0  # 1, [0.5, 2]: every link's mass times this (robustness)
    hip_default_weights: list[float] = dataclasses.field(default_factory=list)  # 1, [] or
    #   [ext, flex]: both hips' default external-input weights w_d instead of the genome's
    #   (any finite value: the weights the receptors can reach; analysis only)

    def validate(self) -> None:
        if not 0 < self.duration <= MAX_DURATION_S:
            raise ValueError(f"duration must be in (0, {MAX_DURATION_S:g}] s, got "
                             f"{self.duration}")
        if not 0 <= self.forward_velocity <= MAX_INITIAL_SPEED_MPS:
            raise ValueError(f"forward_velocity must be in [0, {MAX_INITIAL_SPEED_MPS:g}] m/s, "
                             f"got {self.forward_velocity}")
        if not (math.isfinite(self.stall_window) and 0 <= self.stall_window <= self.duration):
            raise ValueError(f"stall_window must be in [0, duration] s, got "
                             f"{self.stall_window}")
        if not 0 < self.fall_height_ratio < 1:
            raise ValueError("fall_height_ratio must be in (0, 1)")
        if not (math.isfinite(self.mass_scale) and 0.5 <= self.mass_scale <= 2):
            raise ValueError(f"mass_scale must be in [0.5, 2], got {self.mass_scale}")
        if self.push is not None and not 0 <= self.push.start < self.push.end:
            raise ValueError(f"push window must satisfy 0 <= start < end, got "
                             f"[{self.push.start}, {self.push.end}]")
        if len(self.hip_default_weights) not in (0, 2) or not all(
                math.isfinite(w) for w in self.hip_default_weights):
            raise ValueError(f"hip_default_weights takes [] or two finite weights [ext, flex], "
                             f"got {self.hip_default_weights}")
        for k in self.knockout:
            if k not in (1, 2, 3, 4):
                raise ValueError(f"knock-out takes NM numbers 1-4, got {k!r}")


@dataclasses.dataclass
class TrialResult:
    distance_m: float  # along the course, from the start to the waist at the end / the fall
    fell: bool
    fall_time_s: float | None
    min_waist_height_ratio: float
    sim_time_s: float
    wall_time_s: float
    real_time_factor: float
    failed: bool = False  # the simulation itself failed (solver, NaN); distance then 0
    stalled: bool = False  # ended by a stall (TrialConfig.stall_window), standing or rocking
    failure_reason: str | None = None
    recurrence: float = 1.0  # 1, gait.recurrence over the last 10 s (0: periodic); 1 after
    #                          a fall or a failure, or for a trial shorter than 13 s
    recurrence_period_s: float | None = None  # s, the lag that gave it
    flight_share: float = 1.0  # 1, the share of fall checks after the first second with
    #                            neither foot on the ground (gait.step_census); 1 with none
    steps: int = 0  # touchdowns after the first second, from the same checks
    fewer_foot_steps: int = 0  # those of the foot that stepped fewer times
    step_length_m: float = 0.0  # m, the distance walked after the first second / steps
    # Out of the sagittal plane (the floating base; None on the planar one), from the same
    # checks: half the torso's peak-to-peak roll after the first second, the waist's
    # largest heading change from the start, and its sideways drift at the end.
    roll_amplitude_deg: float | None = None  # deg
    heading_drift_deg: float | None = None  # deg, max |yaw(t) - yaw(0)|
    lateral_drift_m: float | None = None  # m, y(end) - y(0), + to the robot's left
    feet_overlap_share: float | None = None  # 1, the share of checks in which the feet's
    #   boxes may intersect (Biped.feet_overlap; the model lets them pass through)
    sway_period_s: float | None = None  # s, the torso roll's period (gait.dominant_period)
    stride_period_s: float | None = None  # s, from a foot's touchdown to its next (gait.
    #   stride_period): one sway a stride where the two agree
    logs: dict = dataclasses.field(default_factory=dict, repr=False)
    replay_html: str = dataclasses.field(default="", repr=False)  # a Meshcat replay, where
    #   the walk recorded one (experiments.walk)

    def summary(self) -> dict:
        out = dataclasses.asdict(self)
        out.pop("logs")
        out.pop("replay_html")
        return out


def _out_of_plane_metrics(t, samples, start, clearances) -> dict:
    """The TrialResult's roll, heading, lateral, feet and sway fields from the checks'
    (torso roll, waist yaw, waist y, feet overlap) ``samples`` and the feet's
    ``clearances`` (2 x checks) at times ``t``, and the samples' value at the ``start``."""
    roll, yaw, y, overlap = samples.T
    late = roll[t >= 1.0] if np.any(t >= 1.0) else roll
    return {"roll_amplitude_deg": float(np.degrees(np.ptp(late) / 2)),
            "heading_drift_deg": float(np.degrees(np.max(np.abs(
                np.angle(np.exp(1j * (yaw - start[1]))))))),
            "lateral_drift_m": float(y[-1] - start[2]),
            "feet_overlap_share": float(np.mean(overlap)),
            "sway_period_s": dominant_period(t, roll),
            "stride_period_s": stride_period(t, clearances)}


def _stalled(samples_t, samples_x, back: int, window: float, terrain) -> tuple:
    """(whether the waist went less than STALL_DISTANCE_M along the ground since the last
    sample at least ``window`` s before the latest, that sample's index, where the next
    check starts looking)."""
    while back + 1 < len(samples_t) and samples_t[back + 1] <= samples_t[-1] - window + 1e-9:
        back += 1
    moved = terrain.distance_along(samples_x[-1]) - terrain.distance_along(samples_x[back])
    return bool(abs(moved) < STALL_DISTANCE_M), back


def initial_joint_angles(config: TrialConfig, slope: float = 0.0) -> np.ndarray:
    """JOINTS-order angles: left thigh forward, right back, knees bent, the body upright and
    the soles parallel to ground of angle ``slope`` (rad, uphill +)."""
    q = np.zeros(7)
    q[HIP_L], q[HIP_R] = -config.step_angle, config.step_angle
    q[KNEE_L] = q[KNEE_R] = -INITIAL_KNEE_BEND_RAD
    # Foot pitch (toes down +) = hip - knee + ankle (axes +y, -y, +y); parallel to the ground
    # is a pitch of -slope.
    q[ANKLE_L] = q[KNEE_L] - q[HIP_L] - slope
    q[ANKLE_R] = q[KNEE_R] - q[HIP_R] - slope
    return q


class TrialRunner:
    """Runs trials on one built diagram, reusing its Simulator and Context."""

    def __init__(self, built: CpgBipedDiagram):
        self.built = built
        self.simulator = Simulator(built.diagram)
        self.context = self.simulator.get_mutable_context()
        self._waist_index = built.biped.waist.index()
        self._torso = built.biped.plant.GetBodyByName("torso")

    def _push_value(self, force: float):
        return horizontal_push(self._waist_index, force)

    def _out_of_plane(self, plant_context) -> tuple:
        """(the torso's roll, the waist's yaw (rad), the waist's y (m) in the world, and 1.0
        where the feet's boxes may intersect, else 0.0)."""
        biped = self.built.biped
        plant = biped.plant
        torso = RollPitchYaw(plant.EvalBodyPoseInWorld(plant_context, self._torso).rotation())
        X_WW = plant.EvalBodyPoseInWorld(plant_context, biped.waist)
        return (torso.roll_angle(), RollPitchYaw(X_WW.rotation()).yaw_angle(),
                X_WW.translation()[1], float(biped.feet_overlap(plant_context)))

    def reset(self, genome: Genome, config: TrialConfig) -> None:
        built, context = self.built, self.context
        built.diagram.SetDefaultContext(context)
        built.set_genome(context, genome, knockout=config.knockout,
                         hip_default_weights=config.hip_default_weights or None)
        slope = float(built.terrain.slope_at(0.0))
        if config.mass_scale != 1.0:
            plant = built.biped.plant
            plant_context = plant.GetMyMutableContextFromRoot(context)
            for body in built.biped.bodies:
                body.SetMass(plant_context, body.default_mass() * config.mass_scale)
        built.biped.set_pose(context, joint_angles=initial_joint_angles(config, slope),
                             forward_velocity=config.forward_velocity)
        built.push_port.FixValue(context, self._push_value(0.0))
        context.SetTime(0.0)
        for logger in built.loggers.values():
            logger.FindMutableLog(context).Clear()

    def run(self, genome: Genome, config: TrialConfig = TrialConfig()) -> TrialResult:
        config.validate()
        self.reset(genome, config)
        built, context, simulator = self.built, self.context, self.simulator
        plant = built.biped.plant
        plant_context = plant.GetMyContextFromRoot(context)
        terrain = built.terrain
        biped = built.biped
        # Times at which the simulator stops: fall checks and push edges.
        stops = list(np.arange(CHECK_INTERVAL_S, config.duration, CHECK_INTERVAL_S))
        stops.append(config.duration)
        if config.push is not None:
            stops += [t for t in (config.push.start, config.push.end) if t < config.duration]
        stops = sorted(set(round(t, 9) for t in stops))
        fell, fall_time, failed, reason, stalled = False, None, False, None, False
        back = 0  # the stall window's first sample
        min_ratio = math.inf
        shape_index = biped.shape_position_indices
        samples_t, samples_q, samples_x, clearances = [], [], [], []
        lateral = biped.base != "planar"  # the walk out of the plane: roll, yaw, y
        samples_3d = [self._out_of_plane(plant_context)] if lateral else []
        start = time.perf_counter()
        try:
            simulator.Initialize()
            for t in stops:
                if config.push is not None:
                    now = context.get_time()
                    active = config.push.start <= now < config.push.end
                    built.push_port.FixValue(
                        context, self._push_value(config.push.force if active else 0.0))
                simulator.AdvanceTo(t)
                q = plant.GetPositions(plant_context)
                ratio = waist_height_ratio(*biped.base_xz(q), terrain)
                if not math.isfinite(ratio) or np.max(np.abs(q)) > DIVERGED_M:
                    failed, reason = True, f"the simulation diverged at t = {t:.3f} s"
                    break
                min_ratio = min(min_ratio, ratio)
                samples_t.append(t)
                samples_q.append(q[shape_index])
                samples_x.append(biped.base_xz(q)[0])
                clearances.append(biped.sole_clearances(plant_context))
                if lateral:
                    samples_3d.append(self._out_of_plane(plant_context))
                if ratio < config.fall_height_ratio:
                    fell, fall_time = True, float(t)
                    break
                if config.stall_window > 0 and t >= config.stall_window:
                    stalled, back = _stalled(samples_t, samples_x, back, config.stall_window,
                                             terrain)
                    if stalled:
                        break
        except RuntimeError as e:
            failed, reason = True, str(e).splitlines()[0]
        wall = time.perf_counter() - start
        sim_time = context.get_time()
        if failed:
            distance = 0.0
        else:
            x, _ = biped.base_xz(plant.GetPositions(plant_context))
            distance = float(terrain.distance_along(x))
        periodicity, period = 1.0, None
        if not (fell or failed) and samples_t:
            periodicity, period = recurrence(np.array(samples_t), np.array(samples_q).T)
            period = None if math.isnan(period) else period
        census, t, clearance = {}, np.array(samples_t), np.array(clearances).T
        if not failed and samples_t:
            census = step_census(t, clearance, terrain.distance_along(np.array(samples_x)))
        if lateral and len(samples_3d) > 1:
            census.update(_out_of_plane_metrics(t, np.array(samples_3d[1:]), samples_3d[0],
                                                clearance))
        return TrialResult(
            distance_m=distance, fell=fell, fall_time_s=fall_time,
            min_waist_height_ratio=float(min_ratio) if math.isfinite(min_ratio) else 0.0,
            sim_time_s=sim_time, wall_time_s=wall,
            real_time_factor=sim_time / wall if wall > 0 else math.inf,
            failed=failed, failure_reason=reason, stalled=stalled, recurrence=periodicity,
            recurrence_period_s=period, logs=self._logs(), **census)

    def _logs(self) -> dict:
        """The loggers' data by name, and their sample times ("time")."""
        logs = {}
        for name, logger in self.built.loggers.items():
            log = logger.FindLog(self.context)
            logs[name] = log.data().copy()
            logs.setdefault("time", log.sample_times().copy())
        return logs
