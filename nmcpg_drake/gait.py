"""Gait metrics from a trial's logs: steps, alternation, flight, slip, speed.

A foot is in stance while its contact force exceeds ``contact_threshold`` (N); gaps shorter
than ``min_swing_s`` are closed. A touchdown is a swing-to-stance transition; a contact
shorter than ``min_stance_s`` is a scuff of the swinging foot, not a step. The metrics tell
a walk (alternating steps, little flight, stance feet that do not slide, waist high) from a
hop, a slide or a crawl.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from .model.biped import waist_height_ratio
from .model.network import HIPS, KNEES, TORSO, ext, flex

GAIT_SETTLE_S = 1.0  # s, the metrics skip the start's first second
MIN_SWING_S = 0.06  # s, a foot's contact gaps shorter than this are closed
MIN_STANCE_S = 0.1  # s, a contact shorter than this is a scuff, not a step
STANCE_FORCE_N = 5.0  # N, a foot whose logged contact force exceeds this is in stance
# A walk, as the fitness's gait credit and the robustness suite see it (step_census):
WALK_MAX_FLIGHT_SHARE = 0.15  # 1, both feet off the ground at most this share of the time
WALK_MIN_STEP_M = 0.15  # m, steps at least this long on average (the shipped walks:
#                         0.16-0.4 m; the GA's hop-shuffles: 0.07 m)
WALK_SHUFFLE_M = 0.10  # m, steps at most this long on average earn no step credit (the 3D
#                        rolling torso's shuffles: 0.04-0.09 m; its rocking steps 0.12-0.22)
WALK_MAX_STEP_M = 0.6  # m, steps at most this long on average (2/3 of the 0.91-m leg, a
#                        38-deg split): what goes farther a touchdown slides or skates


def gait_metrics(logs: dict, built, *, contact_threshold: float = STANCE_FORCE_N,
                 settle_time: float = GAIT_SETTLE_S, min_swing_s: float = MIN_SWING_S,
                 min_stance_s: float = MIN_STANCE_S) -> dict:
    """Metrics over the logged samples after ``settle_time`` (s).

    Gaps in a foot's contact shorter than ``min_swing_s`` are closed first, so contact
    chatter within one stance (a bouncing heel) does not count as steps; a contact shorter
    than ``min_stance_s`` is a scuff of the swinging foot, counted apart from the steps.
    """
    t = logs["time"]
    keep = t >= settle_time
    if keep.sum() < 3:
        return {"steps": 0}
    t = t[keep]
    forces = logs["foot_forces"][:, keep]
    stance = forces > contact_threshold
    state = logs["plant_state"][:, keep]
    biped = built.biped
    plant = biped.plant
    context = plant.CreateDefaultContext()
    sole_x, waist = _sole_and_waist(biped, context, state)
    touchdowns, scuffs = _touchdowns(stance, t, min_swing_s, min_stance_s)
    bouts = np.array([_close_gaps(stance[i], t, min_swing_s) for i in range(2)])
    touchdowns.sort()
    sides = [side for _, side in touchdowns]
    alternations = sum(a != b for a, b in zip(sides, sides[1:]))
    # Slip: forward speed of a stance foot's slowest sole point (a planted foot that rolls
    # over its heel or toe keeps that point still; a sliding foot moves all of them).
    dt = np.diff(t)
    foot_speed = np.min(np.abs(np.diff(sole_x, axis=2)), axis=1) / dt
    planted = stance[:, :-1] & stance[:, 1:]
    slip = float(np.mean(foot_speed[planted])) if planted.any() else float("nan")
    # Sliding under load: how far feet carrying at least half the robot's weight slid, as a
    # fraction of the distance walked (0 for a walk, near 1 for a skate).
    mass = plant.CalcTotalMass(context)
    loaded = 0.5 * (forces[:, 1:] + forces[:, :-1]) > 0.5 * mass * 9.81
    slid = float(np.sum(foot_speed * dt * loaded))
    duration = t[-1] - t[0]
    # Mechanical cost of transport: positive and negative joint work alike, per weight and
    # distance: sum |tau . qdot| dt / (m g d).
    cost_of_transport = float("nan")
    if "torques" in logs:
        qdot = state[biped.joint_velocity_indices]
        power = np.abs(logs["torques"][:, keep] * qdot).sum(axis=0)
        work = float(np.sum(0.5 * (power[1:] + power[:-1]) * dt))
    terrain = built.terrain
    height_ratio = waist_height_ratio(waist[0], waist[1], terrain)
    distance = terrain.distance_along(waist[0][-1]) - terrain.distance_along(waist[0][0])
    if "torques" in logs and distance > 0:
        cost_of_transport = work / (mass * 9.81 * distance)
    sway = _sway(biped, state, t, touchdowns) if biped.base != "planar" else {}
    return {**sway,
        "steps": len(touchdowns),
        "steps_left": sides.count(0),
        "steps_right": sides.count(1),
        "scuffs": scuffs,
        "alternation": alternations / max(len(sides) - 1, 1),
        "flight_fraction": float(np.mean(~stance[0] & ~stance[1])),
        "double_support_fraction": float(np.mean(stance[0] & stance[1])),
        "duty_factor": float(np.mean(bouts)),
        "mechanical_cost_of_transport": cost_of_transport,
        "stance_foot_slip_mps": slip,
        "loaded_slide_fraction": slid / distance if distance > 0 else float("nan"),
        "mean_waist_height_ratio": float(np.mean(height_ratio)),
        "speed_mps": float(distance / duration) if duration > 0 else 0.0,
        "cadence_steps_per_s": len(touchdowns) / duration if duration > 0 else 0.0,
    }


def _sole_and_waist(biped, context, state) -> tuple[np.ndarray, np.ndarray]:
    """The sole points' x (foot, point, sample) and the waist's (x, z) (2, sample) of each
    logged state."""
    plant = biped.plant
    nq = plant.num_positions()
    n = state.shape[1]
    sole_x = np.zeros((2, biped.sole_points.shape[1], n))
    waist = np.zeros((2, n))
    for k in range(n):
        plant.SetPositions(context, state[:nq, k])
        waist[:, k] = biped.base_xz(state[:nq, k])
        for i, foot in enumerate(biped.feet):
            p = plant.CalcPointsPositions(context, foot.body_frame(), biped.sole_points,
                                          plant.world_frame())
            sole_x[i, :, k] = p[0]
    return sole_x, waist


def _sway(biped, state, t, touchdowns) -> dict:
    """On the floating base, the lateral sway: the torso joint's angle (the torso's turn on
    the waist about the joint's axis: a roll with the study's axis, a pitch with ours) and
    the waist's roll, each as half its range and as the phase of its peak in the left
    foot's stride (peak_phase)."""
    sway = {}
    left = np.array([time for time, side in touchdowns if side == 0])
    torso = state[biped.joint_position_indices[TORSO]]
    for name, angle in (("torso_joint", torso), ("waist_roll", waist_roll(state[:4]))):
        sway[f"{name}_amplitude_deg"] = float(np.degrees(0.5 * np.ptp(angle)))
        sway[f"{name}_peak_phase_deg"] = peak_phase(t, angle, left)
    return sway


def waist_roll(quaternions: np.ndarray) -> np.ndarray:
    """The roll (rad) about its forward axis of a body whose orientations are the unit
    quaternions [w, x, y, z] in the columns of ``quaternions`` (4 x samples; the floating
    base's first four positions): roll-pitch-yaw's roll, as ``RollSensor`` reads it."""
    w, x, y, z = quaternions
    return np.arctan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))


def peak_phase(t: np.ndarray, signal: np.ndarray, touchdowns: np.ndarray) -> float | None:
    """Where in a foot's stride ``signal`` peaks (deg, 0 at the foot's touchdown, 360 at
    its next): each stride's time of the signal's maximum as a fraction of the stride, the
    circular mean over the strides between consecutive ``touchdowns`` (s); None with fewer
    than two touchdowns."""
    phases = []
    for start, end in zip(touchdowns[:-1], touchdowns[1:]):
        inside = (t >= start) & (t < end)
        if inside.sum() >= 2:
            peak = t[inside][np.argmax(signal[inside])]
            phases.append(2.0 * np.pi * (peak - start) / (end - start))
    if not phases:
        return None
    mean = np.arctan2(np.mean(np.sin(phases)), np.mean(np.cos(phases)))
    return float(np.degrees(mean) % 360.0)


def step_census(t: np.ndarray, clearances: np.ndarray, distance: np.ndarray, *,
                settle_time: float = GAIT_SETTLE_S) -> dict:
    """A trial's gait from its fall checks alone (no logs): ``clearances`` (2 x samples,
    m) is each foot's lowest sole sphere above the ground (``Biped.sole_clearances``; in
    stance where < 0) at times ``t`` (s), ``distance`` the waist's distance along the
    ground then (m). After ``settle_time``: ``flight_share``, the share of samples with
    neither foot down; ``steps``, the touchdowns (the gaps and scuffs of
    :func:`gait_metrics`); ``fewer_foot_steps``, those of the foot that stepped fewer
    times (as many as ``steps`` / 2 for alternating steps, 0 for a hop on one foot);
    ``step_length_m``, the distance walked over the steps (0 with none). 1, 0, 0 and 0
    with fewer than three samples after ``settle_time``."""
    keep, stance, touchdowns = _settled_touchdowns(t, clearances, settle_time)
    if keep.sum() < 3:
        return {"flight_share": 1.0, "steps": 0, "fewer_foot_steps": 0,
                "step_length_m": 0.0}
    distance = np.asarray(distance)[keep]
    sides = [side for _, side in touchdowns]
    steps = len(sides)
    return {"flight_share": float(np.mean(~stance[0] & ~stance[1])), "steps": steps,
            "fewer_foot_steps": min(sides.count(0), sides.count(1)),
            "step_length_m": float(max(0.0, distance[-1] - distance[0]) / steps)
            if steps else 0.0}


def _settled_touchdowns(t, clearances, settle_time: float) -> tuple:
    """The fall checks after ``settle_time``: (which checks they are, each foot's stance in
    them (2 x checks), their touchdowns [(time, foot)]: none with fewer than three)."""
    keep = np.asarray(t) >= settle_time
    stance = np.asarray(clearances)[:, keep] < 0.0
    if keep.sum() < 3:
        return keep, stance, []
    return keep, stance, _touchdowns(stance, np.asarray(t)[keep], MIN_SWING_S, MIN_STANCE_S)[0]


def stride_period(t, clearances, *, settle_time: float = GAIT_SETTLE_S) -> float | None:
    """The mean stride (s): the time from a foot's touchdown to its next (the touchdowns
    of :func:`step_census`, from the same ``clearances``), averaged over the feet that
    touched down at least twice after ``settle_time``; None if neither did."""
    touchdowns = _settled_touchdowns(t, clearances, settle_time)[2]
    strides = []
    for foot in (0, 1):
        times = [time for time, side in touchdowns if side == foot]
        if len(times) >= 2:
            strides.append((times[-1] - times[0]) / (len(times) - 1))
    return float(np.mean(strides)) if strides else None


def dominant_period(t, signal, *, settle_time: float = GAIT_SETTLE_S) -> float | None:
    """The period (s) of ``signal``'s strongest oscillation after ``settle_time``: where the
    magnitude of its Fourier transform (its mean removed, evenly sampled at times ``t``)
    peaks, the FFT's peak bin refined on a grid a hundred times finer; None with fewer
    than two cycles of the lowest frequency the samples resolve, or a constant signal."""
    keep = np.asarray(t) >= settle_time
    t, x = np.asarray(t)[keep], np.asarray(signal, dtype=float)[keep]
    if len(t) < 8 or np.ptp(x) == 0.0:
        return None
    x = x - x.mean()
    dt = (t[-1] - t[0]) / (len(t) - 1)
    bins = np.abs(np.fft.rfft(x))
    k = int(np.argmax(bins[2:])) + 2  # at least two cycles in the window
    df = 1.0 / (len(t) * dt)
    grid = np.linspace((k - 1) * df, (k + 1) * df, 201)
    power = np.abs(np.exp(-2j * np.pi * np.outer(grid, t - t[0])) @ x)
    return float(1.0 / grid[np.argmax(power)])


def walk_credit(trial: dict) -> float:
    """How much a trial's gait is a walk, in [0, 1]: 1 for flight at most
    ``WALK_MAX_FLIGHT_SHARE`` and steps at least ``WALK_MIN_STEP_M`` long on average, down
    linearly to 0 at a flight share of 0.5 (a hop) and at steps of ``WALK_SHUFFLE_M`` (a
    shuffle); the two factors multiplied. A trial without a census (a failure), or whose
    steps average more than ``WALK_MAX_STEP_M`` (a skate: the distance is not the steps'),
    gets 0."""
    if "flight_share" not in trial or trial["step_length_m"] > WALK_MAX_STEP_M:
        return 0.0
    flight = (0.5 - trial["flight_share"]) / (0.5 - WALK_MAX_FLIGHT_SHARE)
    step = (trial["step_length_m"] - WALK_SHUFFLE_M) / (WALK_MIN_STEP_M - WALK_SHUFFLE_M)
    return float(min(1.0, max(0.0, flight)) * min(1.0, max(0.0, step)))


def _close_gaps(on: np.ndarray, t: np.ndarray, min_gap: float) -> np.ndarray:
    """``on`` with its runs of False shorter than ``min_gap`` (s) between Trues set True."""
    out = on.copy()
    k = 0
    n = len(on)
    while k < n:
        if not on[k]:
            start = k
            while k < n and not on[k]:
                k += 1
            if start > 0 and k < n and t[k] - t[start] < min_gap:
                out[start:k] = True
        else:
            k += 1
    return out


def _touchdowns(stance, t, min_swing_s, min_stance_s):
    """([(time, foot)], scuffs): steps of each foot from its (closed) stance bouts."""
    touchdowns, scuffs = [], 0
    for i in range(2):
        bouts = _close_gaps(stance[i], t, min_swing_s)
        starts = np.nonzero(~bouts[:-1] & bouts[1:])[0] + 1
        ends = np.nonzero(bouts[:-1] & ~bouts[1:])[0] + 1
        for k in starts:
            later = ends[ends > k]
            if not len(later):  # a stance cut short by the end of the log: a step if long
                if t[-1] - t[k] >= min_stance_s:
                    touchdowns.append((t[k], i))
                continue
            if t[later[0]] - t[k] < min_stance_s:
                scuffs += 1  # a brief touch of a swinging foot, not a step
            else:
                touchdowns.append((t[k], i))
    return sorted(touchdowns), scuffs


def touchdowns(logs: dict, *, contact_threshold: float = STANCE_FORCE_N,
               min_swing_s: float = MIN_SWING_S, min_stance_s: float = MIN_STANCE_S) -> list:
    """Both feet's steps over the whole log, in time order: [(time (s), foot (0 left, 1
    right))]."""
    stance = logs["foot_forces"] > contact_threshold
    return _touchdowns(stance, logs["time"], min_swing_s, min_stance_s)[0]


def touchdown_times(logs: dict, *, foot: int = 0, **census) -> np.ndarray:
    """Times (s) of one foot's steps (0 left, 1 right) over the whole log (``census``:
    :func:`touchdowns`' thresholds)."""
    return np.array([time for time, side in touchdowns(logs, **census) if side == foot])


def recurrence(t: np.ndarray, q: np.ndarray, *, window: float = 10.0,
               lags: tuple = (0.3, 3.0)) -> tuple[float, float]:
    """(P, T): how far a trajectory is from periodic over its last ``window`` seconds.

    ``q`` (coordinates x samples at times ``t``) holds the shape coordinates of a walk
    (every position but the cyclic forward one). P is the least, over lags T in ``lags``
    (s), of the RMS difference between q(t) and q(t - T) over the window, divided by the
    RMS spread of q there: 0 for a periodic walk (period T, or a multiple of it), near 1
    for one that does not repeat. q(t - T) is interpolated by a cubic spline (a floor of
    about 1e-5 under P for smooth signals sampled 0.02 s apart; the kinks of contact raise
    it). Returns (1.0, nan) when the record is too short for the window and the longest
    lag.
    """
    t = np.asarray(t, dtype=float)
    q = np.atleast_2d(np.asarray(q, dtype=float))
    if len(t) < 3 or t[-1] - t[0] < window + lags[1]:
        return 1.0, float("nan")
    keep = t >= t[-1] - window
    now = q[:, keep]
    scale = np.sqrt(np.mean(np.var(now, axis=1)))
    if not scale > 0:
        return 1.0, float("nan")

    spline = CubicSpline(t, q, axis=1)

    def error(lag):
        return np.sqrt(np.mean((spline(t[keep] - lag) - now) ** 2)) / scale

    # The sampling interval first, then 20 finer lags around the best of those.
    dt = float(np.median(np.diff(t)))
    coarse = np.arange(lags[0], lags[1] + dt / 2, dt)
    best = coarse[int(np.argmin([error(lag) for lag in coarse]))]
    fine = np.linspace(best - dt, best + dt, 21)
    errors = [error(lag) for lag in fine]
    i = int(np.argmin(errors))
    return float(errors[i]), float(fine[i])


def hip_weight_modulation(logs: dict, genome, *, settle_time: float = 5.0) -> dict:
    """How much the neuromodulation moved the hips' external-input weights (eq 6), over the
    logged samples after ``settle_time`` (s):

    * ``hip_weight_modulated_share``: the fraction of those samples at which either hip's
      extensor or flexor weight differs from its default w_d (the genome's);
    * ``mean_hip_weights``: [extensor, flexor], each averaged over both hips and the same
      samples (w_d where no NM acts).

    Where the genome puts receptors R3 and R4 on the knees (``receptor_site_34`` 1), the
    same two for the knees' weights: ``knee_weight_modulated_share``, ``mean_knee_weights``.
    """
    groups = [("hip", HIPS, (genome.wd_hip_ext, genome.wd_hip_flex))]
    if genome.receptor_site_34 == 1:
        groups.append(("knee", KNEES, (genome.wd_knee_ext, genome.wd_knee_flex)))
    keep = logs["time"] >= settle_time
    if not keep.any():
        return {key: None for name, _, _ in groups
                for key in (f"{name}_weight_modulated_share", f"mean_{name}_weights")}
    weights = logs["weights"][:, keep]
    summary = {}
    for name, joints, (wd_ext, wd_flex) in groups:
        extensor = weights[[ext(j) for j in joints]]
        flexor = weights[[flex(j) for j in joints]]
        moved = (np.any(np.abs(extensor - wd_ext) > 1e-9, axis=0)
                 | np.any(np.abs(flexor - wd_flex) > 1e-9, axis=0))
        summary |= {f"{name}_weight_modulated_share": float(moved.mean()),
                    f"mean_{name}_weights": [float(extensor.mean()), float(flexor.mean())]}
    return summary
