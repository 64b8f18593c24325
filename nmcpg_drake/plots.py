"""Figures shared by the CLI and the analysis scripts (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .gait import waist_roll  # noqa: E402
from .model.network import HIP_L, HIP_R, KNEE_L, TORSO, ext, flex  # noqa: E402


def save_figure(fig, path, *, dpi: int = 110) -> None:
    """Lays out, writes and closes a figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def plot_walk(logs: dict, built, path, *, title: str = "") -> None:
    """Hip angles, hip oscillator outputs, modulated hip weights (and the knees', where
    they move), and the ground's slope with the torso's pitch and the incline neuron's
    reading; on the floating base, also the lateral sway: the torso joint's angle (a roll
    on the waist with the study's torso axis, a pitch with ours) and the waist's roll, on
    the hip angles' time axis."""
    t = logs["time"]
    biped = built.biped
    state = logs["plant_state"]
    q = state[biped.joint_position_indices]
    x, _ = biped.base_xz(state)
    sways = biped.base != "planar"
    fig, axes = plt.subplots(5 if sways else 4, 1, figsize=(9, 11 if sways else 9),
                             sharex=True)
    axes[0].plot(t, -q[HIP_L], label="left hip flexion")
    axes[0].plot(t, -q[HIP_R], label="right hip flexion")
    axes[0].set_ylabel("rad")
    if sways:
        turn = "roll" if built.robot.torso_axis == "forward" else "pitch"
        axes[-1].plot(t, np.degrees(q[TORSO]), label=f"torso {turn} on the waist (torso joint)")
        axes[-1].plot(t, np.degrees(waist_roll(state[:4])), label="waist roll")
        axes[-1].set_ylabel("deg")
    y = logs["neuron_outputs"]
    for j, side in ((HIP_L, "left"), (HIP_R, "right")):
        axes[1].plot(t, y[ext(j)], label=f"{side} hip extensor")
        axes[1].plot(t, y[flex(j)], "--", label=f"{side} hip flexor")
    axes[1].set_ylabel("neuron output")
    w = logs["weights"]
    axes[2].plot(t, w[ext(HIP_L)], label="hip extensor w")
    axes[2].plot(t, w[flex(HIP_L)], label="hip flexor w")
    if np.ptp(w[[ext(KNEE_L), flex(KNEE_L)]], axis=1).any():  # R3, R4 on the knees
        axes[2].plot(t, w[ext(KNEE_L)], label="knee extensor w")
        axes[2].plot(t, w[flex(KNEE_L)], label="knee flexor w")
    axes[2].set_ylabel("weight")
    axes[3].plot(t, np.degrees(built.terrain.slope_at(x)), label="ground slope under waist")
    axes[3].plot(t, np.degrees(logs["incline"][0]), label="torso pitch (incline sensor)")
    axes[3].plot(t, np.degrees(logs["incline_reading"][0]),
                 label="incline neuron's reading (what the NMs see)")
    axes[3].set_ylabel("deg")
    axes[-1].set_xlabel("time (s)")
    for ax in axes:
        ax.legend(loc="upper right", fontsize=7)
        ax.grid(alpha=0.3)
    if title:
        axes[0].set_title(title)
    save_figure(fig, path)


def plot_histories(groups: dict, path, *, title: str = "") -> None:
    """The best fitness over generations: per group, the mean over its runs, +-1 sd band
    (the study's Figure 13 style); a group of one run is drawn as a line.

    ``groups`` maps a label to a list of histories (lists of dicts from history.csv).
    """
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, runs in groups.items():
        length = min(len(run) for run in runs)
        values = np.array([[row["best"] for row in run[:length]] for run in runs])
        generations = np.arange(length)
        mean = values.mean(axis=0)
        (line,) = ax.plot(generations, mean, label=f"{label} (n={len(runs)})")
        if len(runs) > 1:
            sd = values.std(axis=0)
            ax.fill_between(generations, mean - sd, mean + sd, color=line.get_color(),
                            alpha=0.25)
    ax.set_xlabel("generation")
    ax.set_ylabel("best fitness")
    ax.grid(alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(title)
    save_figure(fig, path)


def body_points(built, q) -> dict:
    """World x-z of the stick figure's points for plant positions q."""
    plant = built.biped.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    world = plant.world_frame()

    def at(body, offset):
        p = plant.CalcPointsPositions(context, plant.GetBodyByName(body).body_frame(),
                                      np.array(offset, float).reshape(3, 1), world)
        return p[0, 0], p[2, 0]

    points = {"head": at("torso", [0, 0, 0.56]), "neck": at("torso", [0, 0, 0])}
    for side in ("left", "right"):
        points[f"{side}_hip"] = at(f"{side}_thigh", [0, 0, 0])
        points[f"{side}_knee"] = at(f"{side}_shank", [0, 0, 0])
        points[f"{side}_ankle"] = at(f"{side}_foot", [0, 0, 0])
        points[f"{side}_heel"] = at(f"{side}_foot", [-0.03, 0, -0.05])
        points[f"{side}_toe"] = at(f"{side}_foot", [0.07, 0, -0.05])
    return points


def plot_stick_figures(logs: dict, built, path, *, times, title: str = "") -> None:
    """Snapshots of the robot at the given times, drawn along the ground (Figure 5 style)."""
    t = logs["time"]
    nq = built.biped.plant.num_positions()
    fig, ax = plt.subplots(figsize=(11, 3.2))
    colors = {"left": "tab:green", "right": "tab:orange"}
    xs = []
    for k, when in enumerate(times):
        i = int(np.argmin(np.abs(t - when)))
        pts = body_points(built, logs["plant_state"][:nq, i])
        shade = 0.3 + 0.7 * k / max(len(times) - 1, 1)
        ax.plot(*zip(pts["neck"], pts["head"]), color=(0.2, 0.3, 0.7, shade), lw=3)
        for side, color in colors.items():
            chain = [pts[f"{side}_hip"], pts[f"{side}_knee"], pts[f"{side}_ankle"],
                     pts[f"{side}_heel"], pts[f"{side}_toe"], pts[f"{side}_ankle"]]
            ax.plot(*zip(*chain), color=color, alpha=shade, lw=2)
        xs += [p[0] for p in pts.values()]
    ground_x = np.linspace(min(xs) - 0.3, max(xs) + 0.3, 200)
    ax.plot(ground_x, built.terrain.height(ground_x), "k-", lw=1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    if title:
        ax.set_title(title)
    save_figure(fig, path)


def plot_limit_cycle(analysis: dict, logs: dict, built, out_dir) -> list:
    """Hip phase portraits, the return map's convergence, multipliers on the unit circle."""
    from pathlib import Path
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    biped = built.biped
    q = logs["plant_state"][biped.joint_position_indices]
    v = logs["plant_state"][biped.joint_velocity_indices]
    keep = logs["time"] > logs["time"][-1] / 2
    fig, ax = plt.subplots(figsize=(5, 4))
    for j, side in ((HIP_L, "left"), (HIP_R, "right")):
        ax.plot(-q[j, keep], -v[j, keep], lw=0.8, label=f"{side} hip")
    ax.set_xlabel("hip flexion (rad)")
    ax.set_ylabel("hip flexion rate (rad/s)")
    ax.legend()
    ax.set_title("hip phase portraits (second half of the walk)")
    paths.append(out_dir / "hip_phase_portraits.png")
    save_figure(fig, paths[-1])
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.semilogy(analysis["convergence"], "o-")
    ax.set_xlabel("return-map iteration (then secant and Newton steps)")
    ax.set_ylabel("|P(x) - x| / scale")
    ax.grid(alpha=0.3)
    paths.append(out_dir / "return_map_convergence.png")
    save_figure(fig, paths[-1])
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    circle = np.linspace(0, 2 * np.pi, 300)
    ax.plot(np.cos(circle), np.sin(circle), "k-", lw=0.8)
    m = np.array(analysis["floquet_multipliers"]).reshape(-1, 2)
    ax.plot(m[:, 0], m[:, 1], "x", color="tab:red")
    lim = max(1.2, float(np.max(np.abs(m))) * 1.1) if len(m) else 1.2
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_title(f"Floquet multipliers (max |m| = {analysis['max_abs_multiplier']:.3g})")
    paths.append(out_dir / "floquet_multipliers.png")
    save_figure(fig, paths[-1])
    return paths


def read_history_groups(specs) -> dict:
    """``[LABEL=]RUN`` specs (a ``history.csv`` or a run folder) -> {label: [history, ...]}:
    runs that share a label are one group (drawn as their mean and a +-1 sd band); a run
    without a label is its folder's name. A missing, malformed or empty history raises
    ValueError in one line."""
    from .evolve.evolution import HISTORY_NAME, read_history
    groups = {}
    for spec in specs:
        label, _, location = spec.rpartition("=")
        path = Path(location)
        if path.is_dir():
            path = path / HISTORY_NAME
        try:
            history = read_history(path)
        except FileNotFoundError:
            raise ValueError(f"history not found: {path}") from None
        except (ValueError, KeyError) as e:
            raise ValueError(f"malformed history {path}: {e}") from None
        if not history:
            raise ValueError(f"empty history: {path}")
        groups.setdefault(label or path.parent.name, []).append(history)
    return groups


def limit_cycle_figures(result: dict, genome_file, *, settle_time: float, out_dir) -> list:
    """The limit-cycle analysis's figures (:func:`plot_limit_cycle`) of ``genome_file``,
    its walk logged over the analysis's ``settle_time``; returns the paths written."""
    from .builder import ControllerConfig, CpgBipedDiagram
    from .trial import TrialConfig, TrialRunner
    built = CpgBipedDiagram.from_genome_file(
        genome_file, controller_config=ControllerConfig(log_period=0.005, fused=True))
    logs = TrialRunner(built).run(genome_file.genome, TrialConfig(duration=settle_time)).logs
    return [str(p) for p in plot_limit_cycle(result, logs, built, out_dir)]
