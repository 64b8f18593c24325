"""The ground incline sensor (ours): the pitch of a foot held still, held between readings.

The study's incline sensor reads the body's pitch (``incline_sensor``): on this biped the
torso's, which rocks through every NM threshold within each stride and starts every trial
upright whatever the slope (docs/design.md, "The incline reading"). A foot standing flat on
the ground lies along it, so its pitch is the ground's incline, from the first instant of a
trial. A foot is taken to stand when its pitch rate has stayed below ``still_rate`` for
``still_periods`` control periods in a row (what a foot-mounted gyroscope's zero-velocity
test does): a swinging foot turns through zero rate only for an instant. Sampled every
control period P:

    n_f <- n_f + 1 if |d pitch_f / dt| < still_rate else 0          (each foot f)
    g   <- mean of pitch_f over the feet with n_f >= still_periods, if any; else g

with pitch positive leaning forward, as the incline sensor's: a foot standing on an uphill
of a degrees reads -a, on a downhill +a. Before its initialization event the reading is the
two feet's mean pitch (a trial starts with both soles parallel to the ground, though one
foot may be lifted: ``analysis/start_posture.py``), and the event sets
the state to it, so a system initialized alongside (the incline neuron) reads the same.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

NUM_FEET = 2


@dataclasses.dataclass(frozen=True, kw_only=True)
class GroundInclineParams:
    still_rate: float = 0.05  # rad/s, a foot turning slower than this is still, > 0
    still_periods: int = 5  # control periods a foot must stay still to be read, >= 1

    def __post_init__(self):
        if not (math.isfinite(self.still_rate) and self.still_rate > 0):
            raise ValueError(f"still_rate must be > 0 rad/s, got {self.still_rate}")
        if isinstance(self.still_periods, bool) or not (
                isinstance(self.still_periods, int) and self.still_periods >= 1):
            raise ValueError(f"still_periods must be a positive integer, got "
                             f"{self.still_periods!r}")


@numba.njit(cache=True)
def _feet_pitch_and_rate(plant_state, foot_maps):
    """(pitch, pitch rate) of each foot (compiled) from the state [q; v] of a planar robot
    with nq = nv: foot_maps (2, nq) holds each foot's pitch coefficients over q."""
    nq = foot_maps.shape[1]
    pitch = np.zeros(NUM_FEET)
    rate = np.zeros(NUM_FEET)
    for f in range(NUM_FEET):
        for i in range(nq):
            a = foot_maps[f, i]
            if a != 0.0:
                pitch[f] += a * plant_state[i]
                rate[f] += a * plant_state[nq + i]
    return pitch, rate


@numba.njit(cache=True)
def _ground_incline_update(g, plant_state, foot_maps, still_rate, still_periods):
    """The next state [reading, n_left, n_right] (compiled) from the state g and one
    sample of the plant state."""
    pitch, rate = _feet_pitch_and_rate(plant_state, foot_maps)
    g_next = g.copy()
    total, count = 0.0, 0
    for f in range(NUM_FEET):
        g_next[1 + f] = g[1 + f] + 1.0 if abs(rate[f]) < still_rate else 0.0
        if g_next[1 + f] >= still_periods:
            total += pitch[f]
            count += 1
    if count > 0:
        g_next[0] = total / count
    return g_next


@numba.njit(cache=True)
def _ground_incline_start(plant_state, foot_maps):
    """The state at a trial's start (compiled): the feet's mean pitch, no still count."""
    pitch, _ = _feet_pitch_and_rate(plant_state, foot_maps)
    g = np.zeros(1 + NUM_FEET)
    g[0] = pitch.mean()
    return g


def foot_pitch_maps(plant, feet) -> np.ndarray:
    """(2, nq): each foot's pitch coefficients over the positions of a planar plant (the
    ``incline_sensor.planar_pitch_map`` of each foot's body); raises for any other base."""
    from .incline_sensor import planar_pitch_map
    nq = plant.num_positions()
    if plant.num_velocities() != nq:
        raise ValueError("the ground incline sensor needs the planar base (nq = nv)")
    rows = []
    for foot in feet:
        row = planar_pitch_map(plant, foot)
        if row is None:
            raise ValueError("the ground incline sensor needs the planar base")
        rows.append(row[:nq])
    return np.array(rows)


class GroundInclineSensor(LeafSystem):
    """The ground's incline under a still foot (rad), held from one reading to the next.

    .. pydrake_system::

        name: GroundInclineSensor
        input_ports:
        - plant_state
        output_ports:
        - ground_incline

    Input ports:
      plant_state (nq + nv): the plant's state, of a planar robot (nq = nv).

    Output ports:
      ground_incline (1): [0] g (rad, positive on a downhill): the state's reading; before
        the initialization event, the feet's mean pitch now.

    State (discrete, 3): [0] g, the held reading (rad); [1], [2] how many control periods
    in a row the left and right foot have been still (1). Advanced every ``period`` s; set
    by an initialization event to [the feet's mean pitch, 0, 0]. Parameters: one
    ``GroundInclineParams`` (fixed at construction).
    """

    def __init__(self, *, foot_maps, period: float,
                 params: GroundInclineParams = GroundInclineParams()):
        super().__init__()
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period}")
        self._foot_maps = np.asarray(foot_maps, dtype=float)
        if self._foot_maps.ndim != 2 or self._foot_maps.shape[0] != NUM_FEET:
            raise ValueError(f"foot_maps must have {NUM_FEET} rows")
        self._params = params
        nq = self._foot_maps.shape[1]
        self._state_input = self.DeclareVectorInputPort("plant_state", 2 * nq)
        # NaN until the initialization event: the output then reads the plant directly.
        self._state_index = self.DeclareDiscreteState(
            BasicVector(np.array([np.nan, 0.0, 0.0])))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self._incline_output = self.DeclareVectorOutputPort(
            "ground_incline", 1, self._calc_ground_incline)

    def get_plant_state_input_port(self):
        return self._state_input

    def get_ground_incline_output_port(self):
        return self._incline_output

    def _calc_ground_incline(self, context, output):
        g = context.get_discrete_state(self._state_index).GetAtIndex(0)
        if math.isnan(g):
            g = _ground_incline_start(self._state_input.Eval(context), self._foot_maps)[0]
        output.SetAtIndex(0, g)

    def _discrete_update(self, context, discrete_state):
        discrete_state.set_value(self._state_index, _ground_incline_update(
            context.get_discrete_state(self._state_index).value(),
            self._state_input.Eval(context), self._foot_maps,
            self._params.still_rate, self._params.still_periods))

    def _initialize(self, context, discrete_state):
        discrete_state.set_value(self._state_index, _ground_incline_start(
            self._state_input.Eval(context), self._foot_maps))
