"""What a foot allows: the push and the slope the robot stands, held rigid on its feet.

Every joint is held at 0 by Drake's implicit PD (each actuator's ``PdControllerGains``,
computed inside the discrete plant's contact solve, within the URDF's effort limits), so
the robot is one rigid body on its feet: the ankle strategy, without stepping. Then:

* **push**: standing on flat ground, a constant horizontal force on the waist through the
  plant's applied-spatial-force input over the study's window length (0.75 s); the
  capacity is the largest force on a ``force_step`` grid after which it still stands (the
  waist above the fall height to the end), forward and backward;
* **slope**: the robot set down with its soles flat on a uniform slope; the capacity is
  the steepest angle on a ``slope_step`` grid it stands on, up and down.

On the study's torso (``torso_axis: forward``), one more bound, from the kinematics
alone (:func:`one_foot_reach`): the legs have pitch joints only, so the torso's roll is the
one joint that moves the weight sideways; at rest the robot stands on one foot only if it
carries the centre of mass over that sole's inner contact line. And what the torso's
rhythm does (:func:`torso_rocking`): the legs held rigid, the torso's roll driven through a
sine of each amplitude and period on a grid; where the whole body rocks from foot to foot,
each foot is unloaded (free to swing) for part of every cycle, far below that static roll.

Each is reported beside the static bound of a rigid body tipping about its sole's edge,
F = m g r / h (r: the edge's horizontal reach past the centre of mass, h: the push's
height above the ground) and tan(theta) = r / h_c (h_c: the centre of mass's height above
the sole), with r from the contact spheres' centres. A walker can beat these only by
stepping, so a push or slope result is read against them (``nmcpg robustness``).
"""

import dataclasses
import math

import numpy as np
from pydrake.multibody.tree import PdControllerGains
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from .model.biped import (SOLE_SPHERE_RADIUS_M, RobotConfig, add_biped, horizontal_push,
                          waist_height_ratio)
from .gait import STANCE_FORCE_N
from .model.numerics import PlantConfig
from .model.intervals import check_intervals
from .model.terrain import Terrain, slope_terrain
from .systems.foot_contact import FootContactSensor
from .systems.roll_sensor import roll

GRAVITY = 9.81  # m/s^2, Drake's default gravity's magnitude
UNLOADED_N = STANCE_FORCE_N  # N, a foot that bears less is free to swing
ROCKING_AMPLITUDES_DEG = (5.0, 10.0, 15.0, 20.0)  # the torso's roll, torso_rocking's grid
ROCKING_PERIODS_S = (0.5, 0.6, 0.7, 0.8, 1.0)  # s, its period (the hips' cycle's range)


@dataclasses.dataclass(kw_only=True)
class SupportConfig:
    """The rigid-posture probe (typed config)."""

    push_window: float = 0.75  # s, the push's length (the study's 4.05-4.8 s), (0, 5]
    settle: float = 1.0  # s, standing before the push, [0, 5]
    after: float = 3.0  # s, standing after the push (or on the slope), (0, 20]
    force_step: float = 0.5  # N, the push grid, (0, 10]
    max_force: float = 60.0  # N, the largest push tried, (0, 500]
    slope_step: float = 0.5  # deg, the slope grid, (0, 5]
    max_slope: float = 25.0  # deg, the steepest slope tried, (0, 30]
    kp: float = 3000.0  # N m/rad, each joint's PD stiffness, (0, 1e6]
    kd: float = 30.0  # N m s/rad, each joint's PD damping, [0, 1e4]
    fall_height_ratio: float = 0.7  # 1, a fall: the waist below this x its upright height

    def validate(self) -> None:
        check_intervals(self, (("push_window", 0.0, 5.0, True),
                               ("settle", 0.0, 5.0, False), ("after", 0.0, 20.0, True),
                               ("force_step", 0.0, 10.0, True),
                               ("max_force", 0.0, 500.0, True),
                               ("slope_step", 0.0, 5.0, True),
                               ("max_slope", 0.0, 30.0, True), ("kp", 0.0, 1e6, True),
                               ("kd", 0.0, 1e4, False),
                               ("fall_height_ratio", 0.0, 1.0, True)), label="support ")


class RigidStance:
    """The biped held rigid by implicit PD on one terrain, in one reusable Simulator."""

    def __init__(self, robot: RobotConfig, plant_config: PlantConfig, terrain: Terrain,
                 config: SupportConfig):
        builder = DiagramBuilder()
        self.biped = biped = add_biped(builder, terrain=terrain, robot=robot,
                                       plant_config=plant_config, finalize=False)
        plant = biped.plant
        for actuator in biped.actuators:
            actuator.set_controller_gains(PdControllerGains(p=config.kp, d=config.kd))
        plant.Finalize()
        instance = biped.joints[0].model_instance()
        self._desired = builder.ExportInput(plant.get_desired_state_input_port(instance),
                                            "desired_state")
        self._actuation = builder.ExportInput(plant.get_actuation_input_port(), "actuation")
        self._push = builder.ExportInput(plant.get_applied_spatial_force_input_port(), "push")
        feet = builder.AddSystem(FootContactSensor(
            foot_body_indices=[foot.index() for foot in biped.feet]))
        builder.Connect(plant.get_contact_results_output_port(),
                        feet.get_contact_results_input_port())
        self._foot_forces = builder.ExportOutput(feet.get_forces_output_port(), "foot_forces")
        self.diagram = builder.Build()
        self.simulator = Simulator(self.diagram)
        self.context = self.simulator.get_mutable_context()
        self.config = config
        self.terrain = terrain

    def _push_value(self, force: float) -> list:
        return horizontal_push(self.biped.waist.index(), force)

    def reset(self) -> None:
        """The robot at rest, every joint at 0, its soles flat on the ground under x = 0."""
        diagram, context = self.diagram, self.context
        diagram.SetDefaultContext(context)
        n_joints = len(self.biped.joints)
        diagram.get_input_port(self._desired).FixValue(context, np.zeros(2 * n_joints))
        diagram.get_input_port(self._actuation).FixValue(
            context, np.zeros(self.biped.plant.num_actuated_dofs()))
        diagram.get_input_port(self._push).FixValue(context, [])
        slope = float(self.terrain.slope_at(0.0))
        self.biped.set_pose(context, joint_angles=np.zeros(n_joints), pitch=-slope)
        context.SetTime(0.0)
        self.simulator.Initialize()

    def stands(self, *, force: float = 0.0) -> bool:
        """Whether the robot still stands ``config.after`` s after a push of ``force`` N (+
        forward; 0: no push) held for ``config.push_window`` s."""
        cfg = self.config
        self.reset()
        port = self.diagram.get_input_port(self._push)
        edges = [(cfg.settle, force), (cfg.settle + cfg.push_window, 0.0),
                 (cfg.settle + cfg.push_window + cfg.after, None)]
        for end, next_force in edges:
            t = self.context.get_time()
            while t < end - 1e-9:
                t = min(end, t + 0.05)
                self.simulator.AdvanceTo(t)
                if self._fallen():
                    return False
            if next_force is not None:
                port.FixValue(self.context, self._push_value(next_force))
        return True

    def _fallen(self) -> bool:
        """Whether the waist is below ``fall_height_ratio`` of its upright height (or the
        state is no longer finite)."""
        plant = self.biped.plant
        q = plant.GetPositions(plant.GetMyContextFromRoot(self.context))
        ratio = waist_height_ratio(*self.biped.base_xz(q), self.terrain)
        return not math.isfinite(ratio) or ratio < self.config.fall_height_ratio

    def rock(self, amplitude_deg: float, period: float, *, cycles: int = 10) -> dict:
        """The torso's joint driven through A sin(2 pi t / T) (the PD's set point and rate,
        A ramped in over the first period) from ``settle`` s, the legs held at 0; over
        ``cycles`` periods after two more, sampled every 8 ms (the control period): the
        share of the time each foot bears less than ``UNLOADED_N`` and its longest such
        bout (s), the waist's roll amplitude (deg), or the time of a fall."""
        cfg, n = self.config, len(self.biped.joints)
        self.reset()
        port = self.diagram.get_input_port(self._desired)
        plant, dt = self.biped.plant, 0.008
        plant_context = plant.GetMyContextFromRoot(self.context)
        forces_port = self.diagram.get_output_port(self._foot_forces)
        a, w = math.radians(amplitude_deg), 2 * math.pi / period
        steps = int(round((cfg.settle + (cycles + 2) * period) / dt))
        unloaded, rolls, desired = [], [], np.zeros(2 * n)
        for k in range(1, steps + 1):
            t = max(0.0, k * dt - cfg.settle)
            ramp = min(1.0, t / period)
            desired[0], desired[n] = ramp * a * math.sin(w * t), ramp * a * w * math.cos(w * t)
            port.FixValue(self.context, desired)
            self.simulator.AdvanceTo(k * dt)
            if self._fallen():
                return {"fell_s": k * dt}
            if t >= 2 * period:
                unloaded.append(forces_port.Eval(self.context) < UNLOADED_N)
                rolls.append(roll(plant.EvalBodyPoseInWorld(plant_context, self.biped.waist)))
        free = np.array(unloaded).T
        return {"fell_s": None, "waist_roll_deg": math.degrees(np.ptp(rolls) / 2),
                "unloaded_share": [float(f.mean()) for f in free],
                "longest_unloaded_s": [dt * _longest_run(f) for f in free]}

    def static_bounds(self) -> dict:
        """The static bounds of the rigid robot at rest (after ``settle`` s on its terrain):
        the push forward and backward (N) at the waist and the slope up and down (deg) at
        which the weight's line leaves the sole's edge."""
        self.reset()
        self.simulator.AdvanceTo(max(self.config.settle, 0.5))
        plant = self.biped.plant
        plant_context = plant.GetMyContextFromRoot(self.context)
        com = plant.CalcCenterOfMassPositionInWorld(plant_context)
        mass = plant.CalcTotalMass(plant_context)
        soles = np.hstack([plant.CalcPointsPositions(plant_context, foot.body_frame(),
                                                     self.biped.sole_points,
                                                     plant.world_frame())
                           for foot in self.biped.feet])
        ground = float(np.min(soles[2])) - SOLE_SPHERE_RADIUS_M
        toe, heel = float(np.max(soles[0])) - com[0], com[0] - float(np.min(soles[0]))
        waist = plant.EvalBodyPoseInWorld(plant_context, self.biped.waist).translation()
        height = waist[2] - ground
        com_height = com[2] - ground
        weight = mass * GRAVITY
        return {"mass_kg": mass, "com_height_m": com_height, "push_height_m": height,
                "toe_reach_m": toe, "heel_reach_m": heel,
                "push_forward_n": weight * toe / height,
                "push_backward_n": weight * heel / height,
                "slope_up_deg": math.degrees(math.atan2(heel, com_height)),
                "slope_down_deg": math.degrees(math.atan2(toe, com_height))}


def one_foot_reach(robot: RobotConfig, *, roll_step_deg: float = 0.1) -> dict:
    """How far the torso's roll carries the centre of mass sideways, against where one
    sole's support begins: the rigid robot on the floating base, every leg joint at 0, the
    torso rolled over its joint's range on a ``roll_step_deg`` grid. Keys:
    ``com_reach_m`` (the largest lateral offset of the centre of mass from the midline),
    ``inner_contact_m`` (the stance sole's contact nearest the other foot: its inner sphere
    centres' offset from the midline, negative where the soles overlap it),
    ``torso_limit_deg``, and ``torso_roll_needed_deg``, the least roll that puts the centre
    of mass over the stance sole (None: beyond the joint's limit, so the robot cannot
    stand on one foot at rest; every single support is then a fall toward the swing foot,
    caught by its landing or by a rocking of the whole body).
    ``body_roll_needed_deg``: how far the whole robot, held rigid with the torso upright,
    must tip over about the stance sole's inner contact (lifting the other foot) to bring
    the centre of mass (``com_height_m`` above the sole, the torso upright) over it;
    ``body_roll_needed_at_limit_deg`` the same with the torso at its limit."""
    if robot.torso_axis != "forward":
        raise ValueError("the one-foot reach is the rolling torso's (torso_axis forward): "
                         f"a torso about the {robot.torso_axis} axis moves no weight sideways")
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(slope_terrain(0.0)),
                      robot=dataclasses.replace(robot, base="floating"),
                      plant_config=PlantConfig())
    plant = biped.plant
    context = plant.CreateDefaultContext()
    torso = biped.joints[0]
    limit = min(-float(torso.position_lower_limits()[0]),
                float(torso.position_upper_limits()[0]))
    # The right sole (the feet are mirror images): its contact nearest the left foot,
    # measured from the midline toward the right (negative: the sole reaches past it).
    soles = plant.CalcPointsPositions(context, biped.feet[1].body_frame(), biped.sole_points,
                                      plant.world_frame())
    inner = float(np.min(-soles[1]))
    ground = float(np.min(soles[2])) - SOLE_SPHERE_RADIUS_M

    def com(roll: float) -> tuple[float, float]:  # rad -> m: off the midline, above the sole
        torso.set_angle(context, roll)
        position = plant.CalcCenterOfMassPositionInWorld(context)
        return abs(float(position[1])), float(position[2]) - ground

    def body_roll(roll: float) -> float:  # deg: the robot tipped about the inner contact
        reach, height = com(roll)
        return math.degrees(math.atan2(max(0.0, inner - reach), height))

    grid = (k * roll_step_deg for k in range(int(math.degrees(limit) / roll_step_deg) + 1))
    needed = next((deg for deg in grid if com(math.radians(deg))[0] >= inner), None)
    return {"com_reach_m": com(limit)[0], "inner_contact_m": inner,
            "torso_limit_deg": math.degrees(limit), "torso_roll_needed_deg": needed,
            "com_height_m": com(0.0)[1], "body_roll_needed_deg": body_roll(0.0),
            "body_roll_needed_at_limit_deg": body_roll(limit)}


def torso_rocking(robot: RobotConfig, plant_config: PlantConfig, *,
                  amplitudes_deg=ROCKING_AMPLITUDES_DEG, periods_s=ROCKING_PERIODS_S,
                  config: SupportConfig = SupportConfig()) -> dict:
    """What the torso's rhythm alone does to the feet (the rolling torso's): the rigid
    robot on the floating base on flat ground, its torso rolled through each amplitude and
    period of the grid (:meth:`RigidStance.rock`). Keys: ``rows``, one a grid cell
    (``amplitude_deg``, ``period_s`` and ``rock``'s keys), and ``unloaded_n``."""
    if robot.torso_axis != "forward":
        raise ValueError("the torso's rocking is the rolling torso's (torso_axis forward)")
    probe = RigidStance(dataclasses.replace(robot, base="floating"), plant_config,
                        Terrain.from_config(slope_terrain(0.0)), config)
    rows = [{"amplitude_deg": float(a), "period_s": float(t), **probe.rock(a, t)}
            for a in amplitudes_deg for t in periods_s]
    return {"rows": rows, "unloaded_n": UNLOADED_N}


def _longest_run(flags) -> int:
    """The length of the longest run of Trues in ``flags``."""
    best = run = 0
    for flag in flags:
        run = run + 1 if flag else 0
        best = max(best, run)
    return best


def _grid_capacity(stands, step: float, largest: float) -> float:
    """The largest multiple of ``step`` up to ``largest`` for which ``stands(value)`` holds,
    found by bisection on the grid: standing is taken to be monotone in the value (a
    rigid body that tips at one push tips at every larger one), which the tests check
    against a full scan. 0 when the first grid value fails."""
    lo, hi = 0, int(round(largest / step))  # lo stands (0: nothing applied), hi unknown
    if stands(hi * step):
        return hi * step
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if stands(mid * step):
            lo = mid
        else:
            hi = mid
    return lo * step


def support_capacity(robot: RobotConfig, plant_config: PlantConfig, *,
                     config: SupportConfig = SupportConfig()) -> dict:
    """The rigid robot's push and slope capacity on ``robot``'s feet (on the planar base) and
    ``plant_config``'s numerics, beside the static bounds. Keys: ``push_forward_n``,
    ``push_backward_n``, ``slope_up_deg``, ``slope_down_deg`` (the measured grid
    capacities), ``bound`` (the static bounds, :meth:`RigidStance.static_bounds`),
    ``sole_contacts`` and the probe's settings."""
    config.validate()
    robot = dataclasses.replace(robot, base="planar")
    robot.validate()
    plant_config.validate()
    flat = RigidStance(robot, plant_config, Terrain.from_config(slope_terrain(0.0)), config)
    if not flat.stands():
        raise ValueError(f"the rigid robot does not stand on flat ground on "
                         f"{robot.sole_contacts} feet")
    out = {"sole_contacts": robot.sole_contacts,
           "push_forward_n": _grid_capacity(lambda f: flat.stands(force=f),
                                            config.force_step, config.max_force),
           "push_backward_n": _grid_capacity(lambda f: flat.stands(force=-f),
                                             config.force_step, config.max_force)}

    def on_slope(deg: float) -> bool:
        return RigidStance(robot, plant_config, Terrain.from_config(slope_terrain(deg)),
                           config).stands()

    out["slope_up_deg"] = _grid_capacity(on_slope, config.slope_step, config.max_slope)
    out["slope_down_deg"] = _grid_capacity(lambda d: on_slope(-d), config.slope_step,
                                           config.max_slope)
    out["bound"] = flat.static_bounds()
    if robot.torso_axis == "forward":
        out["one_foot"] = one_foot_reach(robot)
        out["rocking"] = torso_rocking(robot, plant_config, config=config)
    out["probe"] = dataclasses.asdict(config)
    out["robot"] = robot.record()
    out["numerics"] = plant_config.record()
    return out


def text(result: dict) -> str:
    """``support_capacity``'s result as a table: each capacity beside its static bound."""
    bound = result["bound"]
    rows = [("push forward", result["push_forward_n"], bound["push_forward_n"], "N"),
            ("push backward", result["push_backward_n"], bound["push_backward_n"], "N"),
            ("slope up", result["slope_up_deg"], bound["slope_up_deg"], "deg"),
            ("slope down", result["slope_down_deg"], bound["slope_down_deg"], "deg")]
    probe = result["probe"]
    lines = [f"the rigid robot on {result['sole_contacts']} feet (every joint held at 0; "
             f"grid {probe['force_step']:g} N, {probe['slope_step']:g} deg)",
             f"{'':14s} {'stands':>8s} {'static bound':>13s}"]
    lines += [f"{name:14s} {value:8.2f} {limit:9.2f} {unit}" for name, value, limit, unit
              in rows]
    one_foot = result.get("one_foot")
    if one_foot:
        needed = one_foot["torso_roll_needed_deg"]
        lines.append(
            f"one foot: the torso's roll carries the centre of mass "
            f"{one_foot['com_reach_m']:.4f} m sideways at its "
            f"{one_foot['torso_limit_deg']:.1f}-deg limit; the sole's support begins "
            f"{one_foot['inner_contact_m']:.4f} m out: "
            + (f"stands on one foot from {needed:.1f} deg of roll" if needed is not None
               else "cannot stand on one foot at rest")
            + f"; the whole body must tip {one_foot['body_roll_needed_deg']:.1f} deg onto it "
              f"({one_foot['body_roll_needed_at_limit_deg']:.1f} deg with the torso at its "
              "limit)")
    if result.get("rocking"):
        lines += _rocking_text(result["rocking"])
    return "\n".join(lines)


def _rocking_text(rocking: dict) -> list[str]:
    """The rocking grid as rows of amplitudes, columns of periods: the lesser foot's share
    of the time unloaded (a fall: "falls")."""
    rows = rocking["rows"]
    periods = sorted({row["period_s"] for row in rows})
    lines = ["rocking: the torso rolled through A sin(2 pi t / T), the legs rigid;",
             f"the share of the time the less free foot bears < {rocking['unloaded_n']:g} N",
             "  A \\ T " + "".join(f"{t:7.2f} s" for t in periods)]
    for amplitude in sorted({row["amplitude_deg"] for row in rows}):
        cells = {row["period_s"]: row for row in rows if row["amplitude_deg"] == amplitude}
        lines.append(f"{amplitude:4.0f} deg" + "".join(
            f"{'falls':>9s}" if cells[t]["fell_s"] is not None
            else f"{min(cells[t]['unloaded_share']):9.2f}" for t in periods))
    return lines
