"""``nmcpg report``: the study's experiments in one self-contained HTML page.

Runs what is cheap (the ``analysis/`` scripts on the shipped genomes), reuses stored results
of what is not (the neuromodulated-vs-monolithic comparison runs under
``runs/comparison_ground/``), and writes OUT/index.html with every figure inlined, the tables,
links to the Meshcat replays and the genomes' metadata.
"""

import base64
import html
import importlib.util
import json
import time
from pathlib import Path

from .evolve.evolution import read_history
from .plots import plot_histories
from .resources import models_dir

SCRIPTS = ("flat_gait", "slope_gait", "compound_course", "knockout", "push_recovery")


def _analysis_module(name):
    path = models_dir().parent / "analysis" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"nmcpg_analysis_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def comparison_groups(root=None) -> dict:
    """Stored comparison histories:
    runs/comparison_ground/{neuromodulated,monolithic}_*/history.csv (configs/
    comparison_ground.yaml: one fitness and budget for both, on the chosen numerics)."""
    root = Path(root) if root else models_dir().parent / "runs" / "comparison_ground"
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
    "of each controller (runs/comparison_ground: the same fitness, budget and sensor for "
    "both): neuromodulated against the monolithic baseline.",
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
    """The shipped 3D walker (``stage1_3d``, #34) on flat ground from the evolution's start:
    its outcome, heading drift, sideways drift, sway and feet overlap, and its walk figure
    (OUT/walk_3d.png: the hips, the CPG and the sway); None where it is not shipped."""
    from .experiments import outcome, shipped, walk
    from .model.terrain import TerrainConfig
    from .plots import plot_walk
    if not (models_dir() / "genomes" / "stage1_3d.json").exists():
        return None
    built, result = walk(shipped("stage1_3d"), terrain=TerrainConfig(kind="flat"),
                         duration=duration)
    plot_walk(result.logs, built, out / "walk_3d.png",
              title=f"stage1_3d on flat ground in 3D, {duration:g} s")
    summary = outcome(result, built)
    gait = summary.pop("gait", {})
    summary.update({key: getattr(result, key) for key in (
        "heading_drift_deg", "lateral_drift_m", "roll_amplitude_deg", "feet_overlap_share")})
    summary.update({key: gait.get(key) for key in (
        "steps", "double_support_fraction", "waist_roll_amplitude_deg",
        "waist_roll_peak_phase_deg", "torso_joint_amplitude_deg")})
    summary["figures"] = ["walk_3d.png"]
    return summary


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    caption = CAPTIONS.get(path.name, path.name)
    return f'<figure><img alt="{html.escape(path.name)}" src="data:image/png;base64,{data}">' \
           f"<figcaption>{html.escape(caption)} <code>{html.escape(path.name)}</code>" \
           f"</figcaption></figure>"


def _contents(sections: list) -> str:
    """A contents list of the page's h2 headings, each given an anchor."""
    items = []
    for i, section in enumerate(sections):
        if section.startswith("<h2>"):
            title = section[4:section.index("</h2>")]
            anchor = f"s{i}"
            sections[i] = f'<h2 id="{anchor}">{title}</h2>' + section[section.index("</h2>") + 5:]
            items.append(f'<li><a href="#{anchor}">{title}</a></li>')
    return f'<nav><h2>Contents</h2><ol>{"".join(items)}</ol></nav>'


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


def build(out_dir, *, quick: bool = False, progress=print) -> Path:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results, timings = {}, {}
    for name in SCRIPTS:
        module = _analysis_module(name)
        config = module.Config(out=str(out))
        if quick:  # the report's test: same code, short runs
            for field, value in (("duration", 8.0), ("push_duration", 8.0), ("bisections", 1),
                                 ("settle_time", 2.0), ("window", 4.0)):
                if hasattr(config, field):
                    setattr(config, field, value)
        progress(f"report: {name} ...")
        start = time.perf_counter()
        results[name] = module.run(config=config)
        timings[name] = time.perf_counter() - start
    progress("report: distance table ...")
    start = time.perf_counter()
    distances = distance_table(duration=4.0 if quick else 30.0)
    timings["distance_table"] = time.perf_counter() - start
    progress("report: start speeds ...")
    start = time.perf_counter()
    starts = start_table(duration=4.0 if quick else 30.0)
    timings["start_table"] = time.perf_counter() - start
    progress("report: robustness suite ...")
    start = time.perf_counter()
    results["robustness"] = robustness_table(quick=quick)
    timings["robustness"] = time.perf_counter() - start
    progress("report: the 3D walk ...")
    start = time.perf_counter()
    results["walk_3d"] = walk_3d(out, duration=4.0 if quick else 30.0)
    timings["walk_3d"] = time.perf_counter() - start
    groups = comparison_groups()
    if groups:
        plot_histories(groups, out / "comparison.png", title="neuromodulated vs monolithic")
    sections = [f"<h1>nmcpg_drake report</h1><p>Generated {time.strftime('%Y-%m-%d %H:%M')}"
                f" by <code>nmcpg report</code>.</p>"]
    distance_rows = []
    for name in ("stage1", "stage2", "monolithic"):
        path = models_dir() / "genomes" / f"{name}.json"
        if path.exists():
            metadata = json.loads(path.read_text())["metadata"]
            distance_rows.append({"genome": name, **metadata,
                                  "commit": str(metadata.get("commit", ""))[:12]})
    sections.append("<h2>Shipped genomes</h2>" + _table(
        distance_rows, ["genome", "stage", "population", "generations", "generations_done",
                        "seed", "fitness", "commit", "command"]))
    sections.append("<h2>Distance walked in 30 s</h2>" + _table(
        distances, ["genome", "terrain", "distance_m", "fell", "fall_time_s"]))
    sections.append("<h2>Walks from other starts</h2><p>Each genome from five initial "
                    "speeds, steps of each leg, and the share of the time after the first "
                    "5 s during which a hip weight differs from its w_d (its NMs "
                    "acting).</p>" + _table(
                        starts, ["genome", "terrain", "initial_speed_mps", "distance_m", "fell",
                                 "fall_time_s", "steps_left", "steps_right", "alternation",
                                 "hip_weight_modulated_share", "mean_hip_weights",
                                 "knee_weight_modulated_share", "mean_knee_weights"]))
    robust_rows = [{"genome": name, "family": family, "share_walked": share}
                   for name, r in results["robustness"].items()
                   for family, share in list(r["family_shares"].items())
                   + [("overall", r["overall_share"])]]
    sections.append("<h2>Robustness suite</h2><p><code>nmcpg robustness GENOME</code>: "
                    "the share of each family's cells walked (30 s without a fall and at "
                    "least 3 m; the compound course 90 s), on the genome's own numerics"
                    + (" (the quick suite: each family's first and last cell)" if quick
                       else "") + ".</p>"
                    + _table(robust_rows, ["genome", "family", "share_walked"]))
    flat = results["flat_gait"]
    sections.append("<h2>1. Stage-1 gait on flat ground</h2>"
                    f"<p>{flat['distance_m']:.2f} m, fell: {flat['fell']}</p>"
                    + "".join(_img(out / f) for f in flat["figures"]))
    slope = results["slope_gait"]
    sections.append("<h2>2. Stage-2 gait on slopes</h2>" + _table(
        [{"slope": k, **v} for k, v in slope["slopes"].items()],
        ["slope", "distance_m", "fell", "mean_extensor_weight", "mean_flexor_weight",
         "mean_knee_extensor_weight", "mean_knee_flexor_weight"])
        + "".join(_img(out / f) for f in slope["figures"]))
    course = results["compound_course"]
    replay = (f'<p><a href="{course["replay"]}">Meshcat replay of the compound course</a></p>'
              if course.get("replay") else "")
    sections.append("<h2>3. Compound course</h2>"
                    f"<p>{course['distance_m']:.2f} m of {course['course_length_m']:.0f} m; "
                    f"fell: {course['fell']}"
                    + (f" at {course.get('fall_x_m', 0):.2f} m, on "
                       f"{course.get('fall_slope_deg', 0):+.0f} deg" if course["fell"] else "")
                    + "</p>" + replay + "".join(_img(out / f) for f in course["figures"]))
    push = results["push_recovery"]
    push_replay = (f'<p><a href="{push["replay"]}">Meshcat replay of the forward push</a></p>'
                   if push.get("replay") else "")
    sections.append("<h2>4. Push</h2>" + push_replay + _table(
        [{"genome": k, **v} for k, v in push["genomes"].items()],
        ["genome", "forward_push_fell", "forward_recovery_time_s", "backward_push_fell",
         "backward_recovery_time_s", "largest_forward_push_N", "largest_backward_push_N",
         "note"]) + "".join(_img(out / f) for f in push["figures"]))
    knock = results["knockout"]
    sections.append("<h2>5. Knock-out</h2>" + _table(
        [{"controller": r["controller"], "compound_m": r["compound"]["distance_m"],
          "compound_fell": r["compound"]["fell"], "push_m": r["push"]["distance_m"],
          "push_fell": r["push"]["fell"]} for r in knock["rows"]],
        ["controller", "compound_m", "compound_fell", "push_m", "push_fell"])
        + "".join(_img(out / f) for f in knock["figures"]))
    if groups:
        final = []
        for label, runs in groups.items():
            values = [r[-1]["best"] for r in runs]
            mean = sum(values) / len(values)
            sd = (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5
            final.append({"controller": label, "runs": len(runs), "generations": len(runs[0]),
                          "final_best_mean": mean, "final_best_sd": sd})
        results["comparison"] = final
        test = comparison_test(groups)
        results["comparison_test"] = test
        note = ("" if test is None else
                f"<p>Final best of each run, two-sided Mann-Whitney U test: U = "
                f"{test['u']:g}, p = {test['p_value']:.3g} ({test['n'][0]} against "
                f"{test['n'][1]} runs).</p>")
        sections.append("<h2>6. Neuromodulated vs monolithic</h2>"
                        + _table(final, ["controller", "runs", "generations", "final_best_mean",
                                         "final_best_sd"])
                        + note + _img(out / "comparison.png"))
    else:
        sections.append("<h2>6. Neuromodulated vs monolithic</h2><p>No stored comparison runs "
                        "under runs/comparison_ground/ yet.</p>")
    three_d = results["walk_3d"]
    if three_d is not None:
        sections.append(
            "<h2>7. The biped in 3D</h2><p>The shipped <code>stage1_3d</code> on the floating "
            "base, on the study's foot table read literally (0.36-m-wide feet, which overlap "
            "under the midline; <code>feet_overlap_share</code> is the share of checks in "
            "which the two feet's boxes may intersect), from 0.30 m/s on flat ground. Its "
            "torso joint pitches (ours); the sway panel shows it and the waist's roll.</p>"
            + _table([three_d], ["distance_m", "fell", "sim_time_s", "heading_drift_deg",
                                 "lateral_drift_m", "roll_amplitude_deg",
                                 "waist_roll_amplitude_deg", "waist_roll_peak_phase_deg",
                                 "torso_joint_amplitude_deg", "steps",
                                 "double_support_fraction", "feet_overlap_share"])
            + "".join(_img(out / f) for f in three_d["figures"]))
    sections.append("<h2>Timings</h2>" + _table(
        [{"experiment": k, "wall_s": v} for k, v in timings.items()], ["experiment", "wall_s"]))
    contents = _contents(sections)
    sections.insert(1, contents)
    # Readable at 1280 px with no horizontal scroll: a bounded column, figures scaled to it,
    # tables that wrap long cells (commands, commits) instead of widening the page.
    style = ("*{box-sizing:border-box}"
             "body{font-family:system-ui,sans-serif;line-height:1.45;color:#222;"
             "max-width:1100px;margin:0 auto;padding:0 16px}"
             "h1{margin-top:24px}h2{border-bottom:1px solid #ddd;padding-bottom:4px}"
             "nav ol{columns:2}"
             "img{max-width:100%;height:auto}"
             "figure{margin:16px 0}figcaption{color:#555;font-size:0.9em}"
             "table{border-collapse:collapse;width:100%;table-layout:auto;font-size:0.9em}"
             "td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top;"
             "overflow-wrap:break-word}"
             "th{background:#f3f3f3;text-align:left}"
             "code{overflow-wrap:anywhere}")
    # A self-check a browser runs: every image decoded, no script errors. Tests read it.
    check = ("<div id='nmcpg-status' hidden></div><script>"
             "var errs=[];window.addEventListener('error',function(e){errs.push(String(e.message||e));},true);"
             "window.addEventListener('load',function(){var imgs=document.images,ok=0;"
             "for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0)ok++;}"
             "var de=document.documentElement;"
             "document.getElementById('nmcpg-status').textContent=JSON.stringify("
             "{images:imgs.length,loaded:ok,errors:errs,scroll_width:de.scrollWidth,"
             "inner_width:window.innerWidth});});</script>")
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'>"
            f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>nmcpg_drake report"
            f"</title><style>{style}</style></head><body>{''.join(sections)}{check}"
            f"</body></html>")
    index = out / "index.html"
    index.write_text(page)
    (out / "report.json").write_text(json.dumps(
        {"results": results, "distances": distances, "starts": starts, "timings": timings},
        indent=2,
        default=float))
    return index
