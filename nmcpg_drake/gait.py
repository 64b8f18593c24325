"""Gait metrics from a trial's logs: steps, alternation, flight, slip, speed.

A foot is in stance while its contact force exceeds ``contact_threshold`` (N). A touchdown is
a swing-to-stance transition. The metrics tell a walk (alternating touchdowns, little
flight, stance feet that do not slide, waist high) from a hop, a slide or a crawl.
"""

from __future__ import annotations

import numpy as np

from .biped import UPRIGHT_WAIST_HEIGHT_M


def gait_metrics(logs: dict, built, *, contact_threshold: float = 5.0,
                 settle_time: float = 1.0) -> dict:
    """Metrics over the logged samples after ``settle_time`` (s)."""
    t = logs["time"]
    keep = t >= settle_time
    if keep.sum() < 3:
        return {"steps": 0}
    t = t[keep]
    stance = logs["foot_forces"][:, keep] > contact_threshold
    state = logs["plant_state"][:, keep]
    biped = built.biped
    plant = biped.plant
    context = plant.CreateDefaultContext()
    nq = plant.num_positions()
    sole_x = np.zeros((2, biped.sole_points.shape[1], len(t)))
    waist = np.zeros((2, len(t)))
    for k in range(len(t)):
        plant.SetPositions(context, state[:nq, k])
        waist[:, k] = biped.base_xz(state[:nq, k])
        for i, foot in enumerate(biped.feet):
            p = plant.CalcPointsPositions(context, foot.body_frame(), biped.sole_points,
                                          plant.world_frame())
            sole_x[i, :, k] = p[0]
    touchdowns = []
    for i in range(2):
        for k in np.nonzero(~stance[i, :-1] & stance[i, 1:])[0] + 1:
            touchdowns.append((t[k], i))
    touchdowns.sort()
    sides = [side for _, side in touchdowns]
    alternations = sum(a != b for a, b in zip(sides, sides[1:]))
    # Slip: forward speed of a stance foot's slowest sole point (a planted foot that rolls
    # over its heel or toe keeps that point still; a sliding foot moves all of them).
    dt = np.diff(t)
    foot_speed = np.min(np.abs(np.diff(sole_x, axis=2)), axis=1) / dt
    planted = stance[:, :-1] & stance[:, 1:]
    slip = float(np.mean(foot_speed[planted])) if planted.any() else float("nan")
    duration = t[-1] - t[0]
    terrain = built.terrain
    height_ratio = (waist[1] - terrain.height(waist[0])) / UPRIGHT_WAIST_HEIGHT_M
    distance = terrain.distance_along(waist[0][-1]) - terrain.distance_along(waist[0][0])
    return {
        "steps": len(touchdowns),
        "steps_left": sides.count(0),
        "steps_right": sides.count(1),
        "alternation": alternations / max(len(sides) - 1, 1),
        "flight_fraction": float(np.mean(~stance[0] & ~stance[1])),
        "double_support_fraction": float(np.mean(stance[0] & stance[1])),
        "stance_foot_slip_mps": slip,
        "mean_waist_height_ratio": float(np.mean(height_ratio)),
        "speed_mps": float(distance / duration) if duration > 0 else 0.0,
        "cadence_steps_per_s": len(touchdowns) / duration if duration > 0 else 0.0,
    }
