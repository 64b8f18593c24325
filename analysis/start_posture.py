"""How a trial starts on each slope: which sole touches the ground at t = 0, and how high the
other is (beyond the study).

Every trial starts in one posture (``trial.initial_joint_angles``: the left thigh forward,
the right back, both knees bent, the body upright, the soles parallel to the ground),
placed with its lowest sole sphere just above the ground. The legs are not the same shape
(the knee bend shortens the rear leg's reach more), so the two feet are not at one height,
and a slope moves the ground under them by the feet's spacing times its tangent. For each
slope: the clearance of each foot's lowest sole sphere above the ground (mm) and which foot
the robot stands on. Then, for comparison, each genome walked ``duration`` s from that start
on the slope and, after ``run_up`` m of flat ground, onto it. Writes OUT/start_posture.json.
"""

import dataclasses
from pathlib import Path

from nmcpg_drake.evolve.evaluation import trial_runner
from nmcpg_drake.experiments import load, parse_slopes, script_main, slope_terrain, write_json
from nmcpg_drake.model.genome import Genome
from nmcpg_drake.model.terrain import TerrainConfig
from nmcpg_drake.trial import TrialConfig


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"
    slopes: str = "0,0.5,-0.5,5,-5"  # deg, comma-separated; 0 is flat ground
    duration: float = 30.0  # s per walk
    run_up: float = 4.0  # m of flat ground before the slope, for the second walk; > 0
    out: str = "out/analysis"


def start_clearances(runner) -> list:
    """Each foot's lowest sole sphere above the ground at a trial's start (m; left, right),
    on ``runner``'s diagram: the pose does not depend on the genome."""
    runner.reset(Genome(), TrialConfig())
    biped = runner.built.biped
    return biped.sole_clearances(biped.plant.GetMyContextFromRoot(runner.context))


def run(*, config: Config) -> dict:
    slopes = parse_slopes(config.slopes)
    if not config.run_up > 0:
        raise ValueError(f"--run-up must be > 0 m, got {config.run_up}")
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    summary = {"genome": config.genome, "run_up_m": config.run_up, "slopes": []}
    for slope in slopes:
        rows = {}
        for label, terrain in (("start", slope_terrain(slope)),
                               ("run_up", TerrainConfig(kind="compound", segments=[
                                   (config.run_up, 0.0), (40.0, slope)]))):
            runner = trial_runner(genome_file.controller, terrain, genome_file.robot,
                                  genome_file.numerics)
            if label == "start":
                left, right = start_clearances(runner)
                rows["clearance_mm"] = [1000 * left, 1000 * right]
                rows["stands_on"] = "left (front)" if left < right else "right (rear)"
            result = runner.run(genome_file.genome, TrialConfig(duration=config.duration))
            rows[label] = {"distance_m": result.distance_m, "fell": result.fell,
                           "fall_time_s": result.fall_time_s}
        summary["slopes"].append({"slope_deg": slope, **rows})
    write_json(out / "start_posture.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
