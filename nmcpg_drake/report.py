"""``nmcpg report``: the study's experiments in one self-contained HTML page.

Runs what is cheap (the study's experiments, ``studies/``, on the shipped genomes), reads
stored results of what is not (the neuromodulated-vs-monolithic comparison runs, from the
folder the caller names), and writes OUT/index.html with every figure inlined, the tables,
links to the Meshcat replays and the genomes' provenance. :func:`run_experiments` computes,
:func:`sections` and :func:`page` render.
"""

import base64
import html
import json
import time
from pathlib import Path

from .evolve.evolution import read_history
from .model.genome import load_genome
from .plots import plot_histories
from .resources import models_dir
from .studies import compound_course, flat_gait, knockout, push_recovery, slope_gait

# The study's experiments, in the report's order; each result is keyed by its module's name.
STUDIES = (flat_gait, slope_gait, compound_course, push_recovery, knockout)
# The quick report's settings (the report's test: the same code, short runs).
_QUICK = (("duration", 8.0), ("push_duration", 8.0), ("bisections", 1),
          ("settle_time", 2.0), ("window", 4.0))


def comparison_groups(root) -> dict:
    """Stored comparison histories: ROOT/{neuromodulated,monolithic}_*/history.csv (the
    project's: ``runs/comparison_ground``, configs/comparison_ground.yaml: one fitness
    and budget for both, on the chosen numerics). {} where ``root`` is None."""
    if root is None:
        return {}
    root = Path(root)
    groups = {}
    for label in ("neuromodulated", "monolithic"):
        runs = [read_history(p / "history.csv") for p in sorted(root.glob(f"{label}_*"))
                if (p / "history.csv").exists()]
        if runs:
            groups[label] = runs
    return groups


def comparison_test(groups: dict) -> dict | None:
    """The two-sided Mann-Whitney U test (scipy) of the neuromodulated runs' final best
    fitness against the monolithic runs': {"u", "p_value", "n"}; None without both."""
    if not {"neuromodulated", "monolithic"} <= set(groups):
        return None
    from scipy.stats import mannwhitneyu
    finals = [[run[-1]["best"] for run in groups[label]]
              for label in ("neuromodulated", "monolithic")]
    result = mannwhitneyu(*finals, alternative="two-sided")
    return {"u": float(result.statistic), "p_value": float(result.pvalue),
            "n": [len(f) for f in finals]}


def _terrains() -> dict:
    """The report's terrains by label: flat ground, +5 and -5 deg, the compound course."""
    from .model.terrain import TerrainConfig
    return {"flat": TerrainConfig(kind="flat"),
            "+5 deg": TerrainConfig(kind="slope", slope_deg=5.0),
            "-5 deg": TerrainConfig(kind="slope", slope_deg=-5.0),
            "compound": TerrainConfig(kind="compound")}


def distance_table(*, duration: float) -> list:
    """Each shipped genome on flat ground, +5 and -5 deg and the compound course."""
    from .experiments import shipped, walk
    rows = []
    for name in ("stage1", "stage2", "monolithic"):
        genome_file = shipped(name)
        for label, terrain in _terrains().items():
            _, result = walk(genome_file, terrain=terrain, duration=duration, log_period=0.0)
            rows.append({"genome": name, "terrain": label, "distance_m": result.distance_m,
                         "fell": result.fell, "fall_time_s": result.fall_time_s})
    return rows


# What to look for in each figure, shown under it.
CAPTIONS = {
    "flat_gait_snapshots.png": "Stick figures of the stage-1 walk on flat ground, every "
    "0.5 s: look for the legs taking turns and the torso's lean.",
    "flat_gait_angles.png": "Joint angles over the stage-1 walk: a periodic gait repeats "
    "the same trace stride after stride; left and right hips run in antiphase.",
    "slope_gait.png": "The stage-2 genome on each slope: distance, and the hips' "
    "external-input weights (and the knees', where receptors R3 and R4 sit on them). "
    "Neuromodulation shows as weights that differ between slopes; flat lines mean the "
    "weights stayed at w_d.",
    "compound_snapshots.png": "Stick figures along the compound course (down, flat, up): "
    "look for where the robot falls, if it does, and on which stretch.",
    "compound_signals.png": "Signals on the compound course: the incline reading, the four "
    "neuromodulator concentrations and the hip weights (and the knees', where receptors R3 "
    "and R4 sit on them). Look for the weights moving where the gradient changes.",
    "push_recovery.png": "Waist height and speed after a forward and a backward push: a "
    "recovered walk returns to its band before the push.",
    "knockout.png": "Each neuromodulator knocked out in turn: the distance on the compound "
    "course and after a push, against the intact controller. A knock-out that changes "
    "nothing means that neuromodulator plays no part.",
    "comparison.png": "Best fitness over generations, mean and +-1 sd over the stored runs "
    "of each controller (the same fitness, budget and sensor for both): neuromodulated "
    "against the monolithic baseline.",
}


START_SPEEDS = (0.25, 0.275, 0.30, 0.325, 0.35)  # m/s, the starts walked (evolution: 0.30)
START_TERRAINS = {"stage1": ("flat",), "stage2": ("flat", "+5 deg", "-5 deg"),
                  "monolithic": ("flat", "+5 deg", "-5 deg")}


def start_table(*, duration: float) -> list:
    """Each shipped genome on its terrains from each of START_SPEEDS: does a walk hold from
    starts evolution never used, with steps of both legs, and do its NMs act? One built
    diagram (fused, logged every 10 ms) per genome and terrain serves every start."""
    from .builder import ControllerConfig, CpgBipedDiagram
    from .experiments import shipped
    from .gait import gait_metrics, hip_weight_modulation
    from .trial import TrialConfig, TrialRunner
    terrains = _terrains()
    rows = []
    for name, labels in START_TERRAINS.items():
        genome_file = shipped(name)
        for label in labels:
            built = CpgBipedDiagram(controller=genome_file.controller,
                                    terrain=terrains[label],
                                    robot=genome_file.robot,
                                    numerics=genome_file.numerics,
                                    controller_config=ControllerConfig(log_period=0.01,
                                                                       fused=True))
            runner = TrialRunner(built)
            for speed in START_SPEEDS:
                result = runner.run(genome_file.genome, TrialConfig(duration=duration,
                                                                    forward_velocity=speed))
                gait = gait_metrics(result.logs, built)
                row = {"genome": name, "terrain": label, "initial_speed_mps": speed,
                       "distance_m": result.distance_m, "fell": result.fell,
                       "fall_time_s": result.fall_time_s,
                       "steps_left": gait.get("steps_left", 0),
                       "steps_right": gait.get("steps_right", 0),
                       "alternation": gait.get("alternation")}
                if genome_file.controller == "neuromodulated":
                    row.update(hip_weight_modulation(result.logs, genome_file.genome))
                rows.append(row)
    return rows


ROBUSTNESS_GENOMES = ("stage1", "stage2")


def robustness_table(*, quick: bool) -> dict:
    """The robustness suite (``robustness.py``) on each of ROBUSTNESS_GENOMES: its shares
    and the cells that fell."""
    from .experiments import shipped
    from .robustness import RobustnessConfig, run
    out = {}
    for name in ROBUSTNESS_GENOMES:
        result = run(shipped(name), config=RobustnessConfig(quick=quick))
        out[name] = {k: result[k] for k in ("overall_share", "family_shares", "cells", "fell",
                                            "quick")}
    return out


def walk_3d(out: Path, *, duration: float) -> dict | None:
    """The shipped 3D walker (``stage1_3d``, #34, #46) on flat ground from the evolution's
    start: its robot, outcome, heading drift, sideways drift, sway and feet overlap, and
    its walk figure (OUT/walk_3d.png: the hips, the CPG and the sway); None where it is not
    shipped."""
    from .experiments import outcome, shipped, walk
    from .model.terrain import TerrainConfig
    from .plots import plot_walk
    if not (models_dir() / "genomes" / "stage1_3d.json").exists():
        return None
    genome_file = shipped("stage1_3d")
    built, result = walk(genome_file, terrain=TerrainConfig(kind="flat"), duration=duration)
    plot_walk(result.logs, built, out / "walk_3d.png",
              title=f"stage1_3d on flat ground in 3D, {duration:g} s")
    summary = outcome(result, built)
    gait = summary.pop("gait", {})
    summary.update({key: getattr(result, key) for key in (
        "heading_drift_deg", "lateral_drift_m", "roll_amplitude_deg", "feet_overlap_share",
        "sway_period_s", "stride_period_s")})
    summary.update({key: gait.get(key) for key in (
        "steps", "double_support_fraction", "waist_roll_amplitude_deg",
        "waist_roll_peak_phase_deg", "torso_joint_amplitude_deg")})
    summary["robot"] = genome_file.robot.record()
    summary["figures"] = ["walk_3d.png"]
    return summary


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    caption = CAPTIONS.get(path.name, path.name)
    return f'<figure><img alt="{html.escape(path.name)}" src="data:image/png;base64,{data}">' \
           f"<figcaption>{html.escape(caption)} <code>{html.escape(path.name)}</code>" \
           f"</figcaption></figure>"


def _numbered(sections: list) -> list:
    """The sections with their h2 headings numbered one way (1., 2., ...) and anchored,
    and a contents list of them first."""
    items, out = [], []
    for section in sections:
        if section.startswith("<h2>"):
            title = section[4:section.index("</h2>")]
            anchor = f"s{len(items) + 1}"
            title = f"{len(items) + 1}. {title}"
            section = f'<h2 id="{anchor}">{title}</h2>' + section[section.index("</h2>") + 5:]
            items.append(f'<li><a href="#{anchor}">{title}</a></li>')
        out.append(section)
    return [f'<nav><h2>Contents</h2><ul>{"".join(items)}</ul></nav>', *out]


def _table(rows, columns) -> str:
    head = "".join(f"<th>{html.escape(c.replace('_', ' '))}</th>" for c in columns)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(_fmt(r.get(c)))}</td>" for c in columns)
                   + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _fmt(value) -> str:
    if isinstance(value, float):
        return f"{value:.3g}"
    if isinstance(value, list):
        return ", ".join(map(_fmt, value))
    return "" if value is None else str(value)


def _timed(timings: dict, name: str, progress, compute):
    progress(f"report: {name} ...")
    start = time.perf_counter()
    value = compute()
    timings[name] = time.perf_counter() - start
    return value


def run_experiments(out: Path, *, quick: bool, progress=print) -> dict:
    """Runs every experiment of the report (figures into ``out``): {"results", "distances",
    "starts", "timings"}, as report.json stores them."""
    results, timings = {}, {}
    for module in STUDIES:
        name = module.__name__.rsplit(".", 1)[-1]
        config = module.Config(out=str(out))
        if quick:
            for field, value in _QUICK:
                if hasattr(config, field):
                    setattr(config, field, value)
        results[name] = _timed(timings, name, progress, lambda: module.run(config=config))
    duration = 4.0 if quick else 30.0
    distances = _timed(timings, "distance_table", progress,
                       lambda: distance_table(duration=duration))
    starts = _timed(timings, "start_table", progress, lambda: start_table(duration=duration))
    results["robustness"] = _timed(timings, "robustness", progress,
                                   lambda: robustness_table(quick=quick))
    results["walk_3d"] = _timed(timings, "walk_3d", progress,
                                lambda: walk_3d(out, duration=duration))
    return {"results": results, "distances": distances, "starts": starts, "timings": timings}


def _provenance(name: str, metadata: dict) -> dict:
    """A shipped genome's provenance row: how it was made (the command, or the method and
    commands of a named design choice), from what, and the run's budget and best."""
    made = metadata.get("command") or "; ".join(
        [metadata.get("method", "")] + list(metadata.get("commands", [])))
    done, planned = metadata.get("generations_done"), metadata.get("generations")
    return {"genome": name, "stage": metadata.get("stage", "by hand"),
            "made_by": made or "(not recorded)",
            "from": metadata.get("from") or metadata.get("start") or "",
            "population": metadata.get("population"),
            "generations": f"{done} of {planned}" if planned is not None else "",
            "seed": metadata.get("seed"), "fitness": metadata.get("fitness"),
            "commit": str(metadata.get("commit") or metadata.get("date") or "")[:12]}


def walked_on(genome_file) -> str:
    """A genome's robot and numerics in a few words, the numerics that do not converge as
    the step shrinks (``lagged``) said so."""
    plant = genome_file.numerics.plant.multibody
    approximation = plant.discrete_contact_approximation
    return (f"{genome_file.robot.sole_contacts} feet, {genome_file.robot.base} base; "
            f"{approximation} at {plant.time_step * 1e3:g} ms"
            + (" (does not converge)" if approximation == "lagged" else ""))


def _section_genomes(report: dict, out: Path, quick: bool) -> list:
    rows = []
    for name in ("stage1", "stage2", "monolithic"):
        path = models_dir() / "genomes" / f"{name}.json"
        if path.exists():
            genome_file = load_genome(path)
            rows.append(dict(_provenance(name, genome_file.metadata),
                             walked_on=walked_on(genome_file)))
    columns = ["genome", "stage", "made_by", "from", "population", "generations", "seed",
               "fitness", "commit", "walked_on"]
    return ["<h2>Shipped genomes</h2>" + _table(rows, columns),
            "<h2>Distance walked in 30 s</h2>" + _table(
                report["distances"], ["genome", "terrain", "distance_m", "fell",
                                      "fall_time_s"]),
            "<h2>Walks from other starts</h2><p>Each genome from five initial speeds, steps "
            "of each leg, and the share of the time after the first 5 s during which a hip "
            "weight differs from its w_d (its NMs acting).</p>" + _table(
                report["starts"], ["genome", "terrain", "initial_speed_mps", "distance_m",
                                   "fell", "fall_time_s", "steps_left", "steps_right",
                                   "alternation", "hip_weight_modulated_share",
                                   "mean_hip_weights", "knee_weight_modulated_share",
                                   "mean_knee_weights"])]


def _section_robustness(report: dict, out: Path, quick: bool) -> list:
    """The suite as one grid: a family a row, a genome a column, shares to two digits."""
    suites = report["results"]["robustness"]
    families = list(dict.fromkeys(f for r in suites.values() for f in r["family_shares"]))
    grid = [{"family": family, **{name: f"{r['family_shares'].get(family, float('nan')):.2f}"
                                  for name, r in suites.items()}} for family in families]
    grid.append({"family": "overall", **{name: f"{r['overall_share']:.2f}"
                                         for name, r in suites.items()}})
    return ["<h2>Robustness suite</h2><p><code>nmcpg robustness GENOME</code>: the share of "
            "each family's cells walked (30 s without a fall and at least 3 m; the "
            "compound course 90 s), on the genome's own numerics"
            + (" (the quick suite: each family's first and last cell)" if quick else "")
            + ".</p>" + _table(grid, ["family", *suites])]


def _figures(out: Path, names) -> str:
    return "".join(_img(out / f) for f in names)


def _section_gaits(report: dict, out: Path, quick: bool) -> list:
    results = report["results"]
    flat, slope, course = (results[k] for k in ("flat_gait", "slope_gait", "compound_course"))
    replay = (f'<p><a href="{course["replay"]}">Meshcat replay of the compound course</a></p>'
              if course.get("replay") else "")
    fell_at = (f" at {course.get('fall_x_m', 0):.2f} m, on "
               f"{course.get('fall_slope_deg', 0):+.0f} deg" if course["fell"] else "")
    return ["<h2>Stage-1 gait on flat ground</h2>"
            f"<p>{flat['distance_m']:.2f} m, fell: {flat['fell']}</p>"
            + _figures(out, flat["figures"]),
            "<h2>Stage-2 gait on slopes</h2>" + _table(
                [{"slope": k, **v} for k, v in slope["slopes"].items()],
                ["slope", "distance_m", "fell", "mean_extensor_weight", "mean_flexor_weight",
                 "mean_knee_extensor_weight", "mean_knee_flexor_weight"])
            + _figures(out, slope["figures"]),
            "<h2>Compound course</h2>"
            f"<p>{course['distance_m']:.2f} m of {course['course_length_m']:.0f} m; "
            f"fell: {course['fell']}{fell_at}</p>" + replay
            + _figures(out, course["figures"])]


def _section_push_knockout(report: dict, out: Path, quick: bool) -> list:
    push, knock = report["results"]["push_recovery"], report["results"]["knockout"]
    push_replay = (f'<p><a href="{push["replay"]}">Meshcat replay of the forward push</a></p>'
                   if push.get("replay") else "")
    return ["<h2>Push</h2>" + push_replay + _table(
                [{"genome": k, **v} for k, v in push["genomes"].items()],
                ["genome", "forward_push_fell", "forward_recovery_time_s",
                 "backward_push_fell", "backward_recovery_time_s", "largest_forward_push_N",
                 "largest_backward_push_N", "note"]) + _figures(out, push["figures"]),
            "<h2>Knock-out</h2>" + _table(
                [{"controller": r["controller"], "compound_m": r["compound"]["distance_m"],
                  "compound_fell": r["compound"]["fell"], "push_m": r["push"]["distance_m"],
                  "push_fell": r["push"]["fell"]} for r in knock["rows"]],
                ["controller", "compound_m", "compound_fell", "push_m", "push_fell"])
            + _figures(out, knock["figures"])]


def _comparison(report: dict, groups: dict, out: Path) -> list:
    """The comparison's section (and its results into ``report``)."""
    title = "<h2>Neuromodulated vs monolithic</h2>"
    if not groups:
        return [title + "<p>No comparison runs given (<code>nmcpg report --comparison "
                "DIR</code>, as the README's command names them).</p>"]
    plot_histories(groups, out / "comparison.png", title="neuromodulated vs monolithic")
    final = []
    for label, runs in groups.items():
        values = [r[-1]["best"] for r in runs]
        mean = sum(values) / len(values)
        sd = (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5
        final.append({"controller": label, "runs": len(runs), "generations": len(runs[0]),
                      "final_best_mean": mean, "final_best_sd": sd})
    test = comparison_test(groups)
    report["results"]["comparison"], report["results"]["comparison_test"] = final, test
    note = ("" if test is None else
            f"<p>Final best of each run, two-sided Mann-Whitney U test: U = "
            f"{test['u']:g}, p = {test['p_value']:.3g} ({test['n'][0]} against "
            f"{test['n'][1]} runs).</p>")
    return [title + _table(final, ["controller", "runs", "generations", "final_best_mean",
                                   "final_best_sd"]) + note + _img(out / "comparison.png")]


def _section_3d(report: dict, out: Path, quick: bool) -> list:
    three_d = report["results"]["walk_3d"]
    if three_d is None:
        return []
    robot = three_d["robot"]
    torso = ("rolls in the lateral plane (the study's torso)" if robot["torso_axis"] ==
             "forward" else "pitches (ours)")
    return ["<h2>The biped in 3D</h2><p>The shipped <code>stage1_3d</code> on the floating "
            f"base, its feet <code>{robot['sole_contacts']}</code>, from 0.30 m/s on flat "
            f"ground. Its torso joint {torso}; the sway panel shows it and the waist's roll. "
            "<code>feet_overlap_share</code> is the share of checks in which the two feet's "
            "boxes may intersect; the torso rolls once a stride where "
            "<code>sway_period_s</code> is <code>stride_period_s</code>.</p>"
            + _table([three_d], ["distance_m", "fell", "sim_time_s", "heading_drift_deg",
                                 "lateral_drift_m", "roll_amplitude_deg", "sway_period_s",
                                 "stride_period_s", "waist_roll_amplitude_deg",
                                 "waist_roll_peak_phase_deg",
                                 "torso_joint_amplitude_deg", "steps",
                                 "double_support_fraction", "feet_overlap_share"])
            + _figures(out, three_d["figures"])]


def sections(report: dict, out: Path, *, quick: bool, groups: dict) -> list:
    """The page's sections (HTML strings, numbered and with a contents list first) from
    :func:`run_experiments`'s record; the comparison's figure is drawn into ``out``."""
    body = [*_section_genomes(report, out, quick), *_section_robustness(report, out, quick),
            *_section_gaits(report, out, quick), *_section_push_knockout(report, out, quick),
            *_comparison(report, groups, out), *_section_3d(report, out, quick),
            "<h2>Timings</h2>" + _table([{"experiment": k, "wall_s": v}
                                         for k, v in report["timings"].items()],
                                        ["experiment", "wall_s"])]
    title = (f"<h1>nmcpg_drake report</h1><p>Generated {time.strftime('%Y-%m-%d %H:%M')}"
             f" by <code>nmcpg report</code>.</p>")
    return [title, *_numbered(body)]


# Readable at 1280 px with no horizontal scroll: a bounded column, figures scaled to it,
# tables that wrap long cells (commands, commits) instead of widening the page.
_STYLE = ("*{box-sizing:border-box}"
          "body{font-family:system-ui,sans-serif;line-height:1.45;color:#222;"
          "max-width:1100px;margin:0 auto;padding:0 16px}"
          "h1{margin-top:24px}h2{border-bottom:1px solid #ddd;padding-bottom:4px}"
          "nav ul{columns:2;list-style:none;padding-left:0}"
          "img{max-width:100%;height:auto}"
          "figure{margin:16px 0}figcaption{color:#555;font-size:0.9em}"
          "table{border-collapse:collapse;width:100%;table-layout:auto;font-size:0.9em}"
          "td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top;"
          "overflow-wrap:anywhere}"
          "th{background:#f3f3f3;text-align:left}"
          "code{overflow-wrap:anywhere}")
# A self-check a browser runs: every image decoded, no script errors. Tests read it.
_CHECK = ("<div id='nmcpg-status' hidden></div><script>"
          "var errs=[];window.addEventListener('error',function(e){errs.push(String(e.message||e));},true);"
          "window.addEventListener('load',function(){var imgs=document.images,ok=0;"
          "for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0)ok++;}"
          "var de=document.documentElement;"
          "document.getElementById('nmcpg-status').textContent=JSON.stringify("
          "{images:imgs.length,loaded:ok,errors:errs,scroll_width:de.scrollWidth,"
          "inner_width:window.innerWidth});});</script>")


def page(parts: list) -> str:
    """The HTML page of the sections, styled, with the browser self-check."""
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>nmcpg_drake report</title><style>{_STYLE}</style></head><body>"
            f"{''.join(parts)}{_CHECK}</body></html>")


def build(out_dir, *, comparison=None, quick: bool = False, progress=print) -> Path:
    """Runs the experiments and writes OUT/index.html and OUT/report.json; ``comparison``:
    the folder of the neuromodulated-vs-monolithic runs (:func:`comparison_groups`)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    report = run_experiments(out, quick=quick, progress=progress)
    index = out / "index.html"
    index.write_text(page(sections(report, out, quick=quick,
                                   groups=comparison_groups(comparison))))
    (out / "report.json").write_text(json.dumps(report, indent=2, default=float))
    return index
