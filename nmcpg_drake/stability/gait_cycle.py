"""The evolved gait as a limit cycle: the biped's Poincare return map at a foot's touchdown.

The analysed state is the whole diagram state but the forward position (a cyclic
coordinate on flat ground): the plant's other positions and its velocities, and the CPG's
membrane potentials and adaptation states (the diffuser and synapses have no state). The
section is the chosen foot's touchdown ahead of the waist, taken just before contact: the
height of its lowest sole sphere above the ground falling through ``clearance`` (default
5 mm) while the foot is in front of the waist (a scuff of the swinging foot under or behind
the body does not count), located between plant steps by interpolation
(``limit_cycle.return_map``). The simulation itself detects it, every plant step.

Why not at zero height: velocities jump within the plant step in which a foot lands, so a
section through that step interpolates between pre- and post-impact states, and the
crossing fraction then moves the state by the whole jump. Measured on the stage-1 gaits,
that made the return map's Jacobian meaningless (multipliers in the thousands, and quite
others at 10x the difference step). Floquet multipliers do not depend on where the
section cuts the orbit, so a section a few millimetres before contact loses nothing.
"""

import dataclasses

import numpy as np

from ..model.biped import SOLE_SPHERE_RADIUS_M, RobotConfig, waist_height_ratio
from ..model.intervals import check_intervals
from ..model.numerics import Numerics
from ..builder import ControllerConfig, CpgBipedDiagram
from ..model.genome import Genome
from ..model.network import HIP_L, HIP_R
from .limit_cycle import (DrakeFlow, find_limit_cycle, pattern_returns, perturbation_growth,
                          return_map)
from ..model.terrain import TerrainConfig
from ..trial import TrialConfig, TrialRunner


MIN_WALK_SPEED = 0.05  # m/s, an orbit slower than this is not the walk
FIXED_POINT_TOLERANCE = 1e-3  # 1, residual (relative to the state's scale) of a fixed point


class BipedFlow(DrakeFlow):
    """A DrakeFlow over a built biped diagram, for one genome."""

    def __init__(self, built: CpgBipedDiagram, genome: Genome, *, foot: str = "left",
                 clearance: float = 0.005, min_return_time: float = 0.3):
        if foot not in ("left", "right"):
            raise ValueError(f"foot must be 'left' or 'right', got {foot!r}")
        if built.biped.base != "planar":
            raise ValueError("the limit-cycle analysis needs the planar base")
        if not built.terrain.is_uniform or built.terrain.segments[0][1] != 0.0:
            raise ValueError("the limit-cycle analysis needs flat ground (forward position "
                             "is then a cyclic coordinate)")
        if not clearance >= 0:
            raise ValueError(f"section clearance must be >= 0 m, got {clearance}")
        if genome.tau_incline > 0 or genome.incline_source == 1:  # either controller
            raise ValueError("the limit-cycle analysis does not include the incline neuron's "
                             "or the ground incline's state yet: it needs tau_incline = 0 "
                             "and incline_source 0")
        self.built = built
        self.genome = genome
        self._clearance = clearance
        runner = TrialRunner(built)
        self.runner = runner
        plant = built.biped.plant
        self._plant = plant
        self._plant_context = plant.GetMyMutableContextFromRoot(runner.context)
        cpg = built.cpg
        self._cpg = cpg
        self._cpg_context = cpg.GetMyMutableContextFromRoot(runner.context)
        self._nq = plant.num_positions()
        self._foot = built.biped.feet[0 if foot == "left" else 1]
        self._hip = HIP_L if foot == "left" else HIP_R
        self._sole = built.biped.sole_points
        self._query_context = plant.CreateDefaultContext()
        trial = TrialConfig()
        super().__init__(runner.simulator, dt=built.numerics.plant.multibody.time_step,
                         get_state=self._get_state, set_state=self._set_state,
                         section=self._foot_height, direction=-1,
                         min_return_time=min_return_time,
                         reset=lambda context: runner.reset(genome, trial))

    @property
    def size(self) -> int:
        return self._nq - 1 + self._plant.num_velocities() + 2 * self._cpg.num_neurons

    def settle(self, duration: float, *, window: float = 5.0):
        """Walks the genome from the standard start for ``duration`` s, then ``window`` s
        more to measure: sets ``min_return_time`` to 0.6 of the hip oscillation's period (a
        foot rocking from heel to sole after it lands crosses the section again) and
        returns (the state after ``duration``, each coordinate's range over the window,
        floored at 1e-3: the scale of the residuals)."""
        result = self.runner.run(self.genome, TrialConfig(duration=duration))
        if result.fell or result.failed:
            raise ValueError(f"the gait falls within {duration} s: no limit cycle to analyse")
        x0 = self.state()
        self.start(x0)
        samples = []
        for _ in range(int(window / self.dt)):
            self.advance()
            samples.append(self.state())
        samples = np.array(samples)
        hip = int(self.built.biped.joint_position_indices[self._hip]) - 1
        self.min_return_time = 0.6 * oscillation_period(samples[:, hip], self.dt)
        return x0, np.maximum(np.ptp(samples, axis=0), 1e-3)

    def upright(self, x) -> bool:
        """Whether the waist is above the trials' fall height."""
        waist = self.built.biped.base_xz(np.concatenate([[0.0], x[:self._nq - 1]]))
        return waist_height_ratio(*waist, self.built.terrain) > TrialConfig().fall_height_ratio

    def forward_position(self) -> float:
        return float(self._plant.GetPositions(self._plant_context)[0])

    def _get_state(self, context):
        q = self._plant.GetPositions(self._plant_context)
        v = self._plant.GetVelocities(self._plant_context)
        return np.concatenate([q[1:], v, self._cpg.get_state(self._cpg_context)])

    def _set_state(self, context, x):
        nq, nv = self._nq, self._plant.num_velocities()
        self._plant.SetPositions(self._plant_context, np.concatenate([[0.0], x[:nq - 1]]))
        self._plant.SetVelocities(self._plant_context, x[nq - 1:nq - 1 + nv])
        self._cpg.set_state(self._cpg_context, x[nq - 1 + nv:])

    def _foot_height(self, x) -> float:
        q = np.concatenate([[0.0], x[:self._nq - 1]])
        self._plant.SetPositions(self._query_context, q)
        p = self._plant.CalcPointsPositions(self._query_context, self._foot.body_frame(),
                                            self._sole, self._plant.world_frame())
        # Only a touchdown ahead of the waist (x = 0 here) is the section: a swinging foot
        # that scuffs the ground under or behind the body is not a heel strike.
        if np.max(p[0]) <= 0.0:
            return 1.0
        return float(np.min(p[2]) - SOLE_SPHERE_RADIUS_M - self._clearance)  # ground z = 0


def oscillation_period(signal, dt: float) -> float:
    """Mean period (s) between upward crossings of a sampled signal's mean."""
    signal = np.asarray(signal, dtype=float)
    mean = np.mean(signal)
    k = np.nonzero((signal[:-1] < mean) & (signal[1:] >= mean))[0]
    if len(k) < 2:
        raise ValueError("the hips do not oscillate: no gait cycle to analyse")
    crossings = k + (mean - signal[k]) / (signal[k + 1] - signal[k])
    return float(np.mean(np.diff(crossings)) * dt)


def walk_returns(flow: BipedFlow, x0, scale, *, max_returns: int = 4,
                 strides: int = 16) -> tuple[int, list]:
    """The walk's own period in strides, and each candidate's recurrence error: the return
    map iterated ``strides`` times from x0 (on the section), then
    ``limit_cycle.pattern_returns`` of the iterates."""
    iterates = [np.asarray(x0, dtype=float)]
    for _ in range(strides):
        iterates.append(return_map(flow, iterates[-1], max_time=5.0)[0])
    return pattern_returns(iterates, scale, max_returns=max_returns)


@dataclasses.dataclass(kw_only=True)
class LimitCycleConfig:
    """The analysis' section and solver (typed config; ``nmcpg analyze limit-cycle``)."""

    foot: str = "left"  # the foot whose touchdown is the section, one of FEET
    clearance: float = 0.005  # m, the section: that foot's sole this high above the ground,
    #                           descending, [0, 0.1]
    settle_time: float = 20.0  # s, walked before the search, (0, 600]
    iterations: int = 20  # return-map iterations first, >= 0
    secant_steps: int = 12  # then coarse secant (Broyden) steps, >= 0
    newton_steps: int = 8  # then Newton steps, a fresh Jacobian each, >= 0
    eps: float = 1e-5  # the difference step, relative to each coordinate's scale, (0, 0.1];
    #                    checked at a tenth of it
    returns: int = 0  # strides the map spans, [0, 100]; 0: the walk's own (walk_returns)
    perturbation_returns: int = 10  # strides perturbations are followed, >= 0; 0: none

    def validate(self) -> None:
        if self.foot not in FEET:
            raise ValueError(f"unknown foot {self.foot!r}; choose one of {', '.join(FEET)}")
        check_intervals(self, (("clearance", 0.0, 0.1, False),
                               ("settle_time", 0.0, 600.0, True), ("eps", 0.0, 0.1, True)))
        for name, hi in (("iterations", 10_000), ("secant_steps", 10_000),
                         ("newton_steps", 10_000), ("returns", 100),
                         ("perturbation_returns", 1_000)):
            value = getattr(self, name)
            if not (isinstance(value, int) and 0 <= value <= hi):
                raise ValueError(f"{name} must be an integer in [0, {hi}], got {value!r}")


FEET = ("left", "right")


def analyze(genome: Genome, *, robot: RobotConfig, numerics: Numerics,
            controller: str = "neuromodulated",
            config: LimitCycleConfig = LimitCycleConfig(), progress=None,
            near: dict | None = None) -> dict:
    """Limit-cycle analysis of a genome's flat-ground gait as ``robot`` on ``numerics`` (a
    ``biped.RobotConfig`` and a ``numerics.Numerics``, required: a genome file's own, or
    named); a dict of the results. The map spans ``config.returns`` strides (its multipliers
    are those of that many strides); 0: the walk's own period, from :func:`walk_returns`
    (with ``near``: the earlier analysis's).

    Where a periodic orbit is found, perturbations of 1e-6 ... 1e-3 of the state's range are
    followed for ``config.perturbation_returns`` strides
    (``limit_cycle.perturbation_growth``; 0: not done): the multipliers describe the map
    only where it is smooth.

    ``near``, the result of an earlier analysis (of a genome a small change away), starts
    the search at its fixed point, with its scale and return time, instead of walking
    ``settle_time`` first: a warm start."""
    config.validate()
    foot, clearance, eps = config.foot, config.clearance, config.eps
    built = CpgBipedDiagram(controller=controller, terrain=TerrainConfig(kind="flat"),
                            robot=robot, numerics=numerics,
                            controller_config=ControllerConfig(log_period=0.0, fused=True))
    flow = BipedFlow(built, genome, foot=foot, clearance=clearance)
    x0, scale, returns, recurrence = _start(flow, config, near=near, progress=progress)
    cycle = find_limit_cycle(flow, x0, scale=scale, max_time=5.0,
                             iterations=config.iterations, newton_steps=config.newton_steps,
                             secant_steps=config.secant_steps, eps=eps, valid=flow.upright,
                             progress=progress, returns=returns)
    # Forward travel over one period from the fixed point.
    flow.start(cycle.fixed_point)
    while flow.context.get_time() < cycle.period - 1e-12:
        flow.advance()
    travel = flow.forward_position()
    # An orbit found must be the walk: forward progress, the waist up (a robot that fell
    # while the map was iterated can sit on a "stable orbit" of its own).
    walking = bool(flow.upright(cycle.fixed_point) and travel / cycle.period > MIN_WALK_SPEED)
    found = bool(cycle.residual < FIXED_POINT_TOLERANCE)
    growth, shrinking = _perturbations(flow, cycle, scale=scale, returns=returns,
                                       count=config.perturbation_returns if found else 0)
    return {
        "period_s": cycle.period,
        "returns": returns,
        "walk_recurrence_errors": recurrence,
        "step_length_m": travel / (2 * returns),
        "stride_length_m": travel / returns,
        "speed_mps": travel / cycle.period,
        "fixed_point_residual": cycle.residual,
        "floquet_multipliers": [[float(m.real), float(m.imag)] for m in cycle.multipliers],
        "floquet_multipliers_check": [[float(m.real), float(m.imag)]
                                      for m in cycle.multipliers_check],
        "max_abs_multiplier": cycle.max_abs_multiplier,
        "periodic_orbit_found": found,
        "orbit_is_the_walk": walking,
        "orbitally_stable": bool(cycle.orbitally_stable and walking and found),
        "perturbation_growth": growth,
        "perturbations_shrink_up_to": shrinking,
        "convergence": cycle.convergence,
        "state_size": flow.size,
        "fixed_point": cycle.fixed_point.tolist(),
        "scale": scale.tolist(),
        "section_clearance_m": clearance,
        "min_return_time_s": flow.min_return_time,
        "difference_step": eps,
        "secant_steps": config.secant_steps,
        "newton_steps": config.newton_steps,
        "config": dataclasses.asdict(config),
    }





def _start(flow, config: LimitCycleConfig, *, near, progress):
    """(x0 on the section, scale, returns, recurrence errors or None): after settling, or
    warm from ``near``; the returns the walk's own where ``config.returns`` is 0."""
    if near is None:
        x0, scale = flow.settle(config.settle_time)
        # Land on the section first.
        x0, _ = return_map(flow, x0, max_time=5.0)
    else:
        x0, scale = np.array(near["fixed_point"]), np.array(near["scale"])
        flow.min_return_time = near["min_return_time_s"]
    returns, recurrence = config.returns, None
    if returns == 0:
        if near is not None:
            returns = near["returns"]
        else:
            returns, recurrence = walk_returns(flow, x0, scale)
            if progress:
                progress(f"the walk repeats every {returns} stride(s) (recurrence error "
                         f"per candidate: {', '.join(f'{e:.2g}' for e in recurrence)})")
    return x0, scale, returns, recurrence


def _perturbations(flow, cycle, *, scale, returns, count: int):
    """(growth rows, the largest amplitude up to which every perturbation tried shrank)
    over ``count`` strides from the orbit (0: none followed)."""
    growth = []
    if count > 0:
        growth = perturbation_growth(flow, cycle.fixed_point, scale=scale,
                                     returns_count=count, max_time=5.0,
                                     valid=flow.upright, returns=returns)
    shrinking = 0.0  # the largest amplitude up to which every perturbation tried shrank
    for row in growth:
        if not row["growth"] < 1.0:
            break
        shrinking = row["amplitude"]
    return growth, shrinking


def text(result: dict) -> str:
    """The analysis's result as plain-text lines (``nmcpg analyze limit-cycle``)."""
    lines = [f"period {result['period_s']:.3f} s ({result['returns']} stride(s)), step "
             f"{result['step_length_m']:.3f} m, speed {result['speed_mps']:.3f} m/s",
             f"fixed-point residual {result['fixed_point_residual']:.2e} (relative to the "
             f"state's scale); max |multiplier| {result['max_abs_multiplier']:.3g}"]
    if not result["orbit_is_the_walk"]:
        lines.append("the orbit found is not the walk (the robot fell or stopped while the "
                     "map was iterated): not stable")
    elif not result["periodic_orbit_found"]:
        lines.append("no periodic orbit: the residual is above 1e-3, so the multipliers are "
                     "those of the return map's Jacobian near the walk, not Floquet "
                     "multipliers")
    else:
        lines.append("orbitally stable" if result["orbitally_stable"] else
                     "not stable: a multiplier lies outside the unit circle")
        for row in result["perturbation_growth"]:
            lines.append(f"a perturbation of {row['amplitude']:.0e} of the state's range: x "
                         f"{row['growth']:.3g} over {row['returns']} strides")
    return "\n".join(lines)
