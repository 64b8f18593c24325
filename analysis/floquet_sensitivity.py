"""How a gait's stability depends on its genes (beyond the study): the largest Floquet
multiplier of each genome one step of the GA's grid away.

The genome's orbit is found first (``nmcpg analyze limit-cycle``'s search). Then each gene
in ``genes`` (default: every stage-1 gene) is moved ``grid_steps`` steps of its 10-bit grid
up and down (a value the GA can reach), and the neighbour's orbit is searched from the
genome's fixed point (a warm start: no walk, no iteration; secant steps, then Newton). For
each neighbour: its residual, its largest multipliers at the difference step and at a
tenth of it, and whether the orbit is found (residual below 1e-6, the two steps agreeing
to 1 %), and up to which size a perturbation of it shrinks over 10 strides. Writes
OUT/floquet_sensitivity.json and OUT/floquet_sensitivity.png; with ``--write-stable``, the
found neighbour with the smallest largest multiplier, if that is below 1 and perturbations
up to 1e-4 of the state's range shrink, as OUT/stable_neighbour.json (its metadata says
where it came from). One neighbour takes one to two minutes on an idle core.
"""

import dataclasses
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.experiments import load, script_main, write_json  # noqa: E402
from nmcpg_drake.stability.gait_cycle import LimitCycleConfig, analyze  # noqa: E402
from nmcpg_drake.model.genome import BITS_PER_GENE, gene_range, save_genome, stage_genes  # noqa: E402
from nmcpg_drake.plots import save_figure  # noqa: E402

FOUND_RESIDUAL = 1e-6  # 1, a neighbour's orbit counts as found below this residual
CHECK_RTOL = 1e-2  # 1, and when the two difference steps agree this well
SHRINK_AMPLITUDE = 1e-4  # 1, --write-stable also needs perturbations up to this to shrink


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"  # a shipped name or a genome file
    genes: str = ""  # comma-separated gene names; empty: every stage-1 gene
    grid_steps: int = 1  # steps of the 10-bit grid each gene is moved, >= 1
    secant_steps: int = 12  # secant steps for each neighbour's orbit first, >= 0
    newton_steps: int = 4  # then Newton steps, >= 1
    eps: float = 1e-5  # 1, difference step relative to each coordinate's range
    write_stable: bool = False  # write the most stable found neighbour, if stable
    out: str = "out/analysis"


def _moduli(pairs, count=2):
    return sorted((abs(complex(*m)) for m in pairs), reverse=True)[:count]


def neighbours(genome, genes, grid_steps):
    """(gene, signed grid steps, genome) for each gene moved up and down its grid, within
    range (a value off the grid is first put on its nearest level)."""
    top = 2 ** BITS_PER_GENE - 1
    for name in genes:
        lo, hi = gene_range(name)
        level = round((getattr(genome, name) - lo) / (hi - lo) * top)
        for sign in (+1, -1):
            moved = level + sign * grid_steps
            if 0 <= moved <= top:
                value = lo + (hi - lo) * moved / top
                yield name, sign * grid_steps, genome.replace(**{name: value})


def run(*, config: Config) -> dict:
    if config.grid_steps < 1 or config.newton_steps < 1 or config.secant_steps < 0:
        raise ValueError("grid_steps and newton_steps must be >= 1, secant_steps >= 0")
    genes = [g for g in config.genes.split(",") if g] or list(stage_genes(1))
    unknown = sorted(set(genes) - set(stage_genes(1)))
    if unknown:
        raise ValueError(f"not stage-1 genes: {', '.join(unknown)}")
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    base = analyze(genome_file.genome, controller=genome_file.controller,
                   robot=genome_file.robot, numerics=genome_file.numerics,
                   config=LimitCycleConfig(eps=config.eps))
    if not base["periodic_orbit_found"]:
        raise ValueError(f"{config.genome}: no periodic orbit (residual "
                         f"{base['fixed_point_residual']:.1e}): nothing to start from")
    summary = {"genome": config.genome, "grid_steps": config.grid_steps,
               "base": {"fixed_point_residual": base["fixed_point_residual"],
                        "max_abs_multiplier": base["max_abs_multiplier"],
                        "period_s": base["period_s"]},
               "rows": []}
    best = None
    for name, steps, neighbour in neighbours(genome_file.genome, genes, config.grid_steps):
        result = analyze(neighbour, controller=genome_file.controller, near=base,
                         robot=genome_file.robot, numerics=genome_file.numerics,
                         config=LimitCycleConfig(
                             iterations=0, secant_steps=config.secant_steps,
                             newton_steps=config.newton_steps, eps=config.eps))
        moduli = _moduli(result["floquet_multipliers"])
        check = _moduli(result["floquet_multipliers_check"])
        found = bool(result["fixed_point_residual"] < FOUND_RESIDUAL
                     and result["orbit_is_the_walk"]
                     and np.allclose(moduli, check, rtol=CHECK_RTOL))
        row = {"gene": name, "grid_steps": steps, "value": getattr(neighbour, name),
               "fixed_point_residual": result["fixed_point_residual"],
               "max_abs_multiplier": moduli[0], "max_abs_multiplier_check": check[0],
               "second_abs_multiplier": moduli[1], "period_s": result["period_s"],
               "orbit_found": found,
               "perturbations_shrink_up_to": result["perturbations_shrink_up_to"]}
        summary["rows"].append(row)
        print(json.dumps(row), flush=True)
        stable = (found and moduli[0] < 1.0
                  and result["perturbations_shrink_up_to"] >= SHRINK_AMPLITUDE)
        if stable and (best is None or moduli[0] < best[0]["max_abs_multiplier"]):
            best = (row, neighbour)
    fig, ax = plt.subplots(figsize=(max(6, 0.35 * len(summary["rows"])), 3.5))
    labels = [f"{r['gene']} {r['grid_steps']:+d}" for r in summary["rows"]]
    values = [r["max_abs_multiplier"] if r["orbit_found"] else np.nan for r in summary["rows"]]
    ax.bar(range(len(values)), values, color="tab:blue")
    ax.axhline(base["max_abs_multiplier"], color="k", lw=1, label=f"{config.genome}")
    ax.axhline(1.0, color="tab:red", lw=1, ls="--", label="unit circle")
    ax.set_xticks(range(len(labels)), labels, rotation=90, fontsize=7)
    ax.set_ylabel("largest |multiplier|")
    ax.set_title("neighbours one grid step away (no bar: orbit not found)")
    ax.legend(fontsize=8)
    save_figure(fig, out / "floquet_sensitivity.png")
    summary["figures"] = ["floquet_sensitivity.png"]
    if config.write_stable and best is not None:
        row, neighbour = best
        metadata = dict(genome_file.metadata)
        metadata["refined"] = (
            f"{config.genome} with {row['gene']} moved {row['grid_steps']:+d} step(s) of its "
            f"10-bit grid by analysis/floquet_sensitivity.py: largest |multiplier| "
            f"{row['max_abs_multiplier']:.4f} against {base['max_abs_multiplier']:.4f}")
        save_genome(out / "stable_neighbour.json", neighbour,
                    controller=genome_file.controller, metadata=metadata)
        summary["stable_neighbour"] = "stable_neighbour.json"
    write_json(out / "floquet_sensitivity.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
