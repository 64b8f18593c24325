"""Every flag of every command changes what the command runs: none can go dead.

Each sub-command is a *plan* (the args -> every typed config, input and output its run
depends on) and a run that reads the plan only (``cli._command``). For each flag (and
positional) of each command, read off the parser itself, the plan with the flag given a
value other than its default must differ from the plan without it. A new flag with no
sample value here fails the walk, and so does a flag that reaches nothing.
"""

import argparse

import pytest

from nmcpg_drake import cli
from tests import REPO

DATA = REPO / "tests" / "data"  # copies of the few run files the walk needs

BASE = {  # each command's least argv (its required arguments)
    ("demo",): [],
    ("simulate",): ["stage1"],
    ("diagram",): [],
    ("evolve",): ["--stage", "2", "--out", "{tmp}/run"],
    ("refine",): ["stage2", "--out", "{tmp}/run"],
    ("plot-history",): [str(DATA / "runs" / "stage1")],
    ("bench",): [],
    ("analyze", "limit-cycle"): ["stage1"],
    ("analyze", "convergence"): ["stage1"],
    ("analyze", "support"): [],
    ("robustness",): ["stage1"],
    ("report",): [],
}
# A flag's sample (a value other than its default), and the flags it needs given too.
SAMPLES = {
    "genome": ["monolithic"], "runs": [str(DATA / "runs" / "stage1_robust")],
    "--duration": ["2"], "--out": ["{tmp}/other"], "--population": ["7"],
    "--generations": ["3"], "--crossover-rate": ["0.5"], "--mutation-rate": ["0.3"],
    "--elite": ["1"], "--tournament": ["4"], "--seed": ["9"], "--workers": ["3"],
    "--dask-scheduler": ["tcp://127.0.0.1:1"], "--from": [str(DATA / "runs" / "stage1")],
    "--sigma": ["0.1"], "--popsize": ["7"], "--iterations": ["3"],
    "--slope-deg": ["3"], "--segments": ["1:0,20:5"], "--initial-speed": ["0.25"],
    "--push-force": ["5"], "--push-start": ["3"],
    "--push-end": ["5"], "--knockout": ["1"], "--base": ["floating"],
    "--log": ["{tmp}/x.npz"], "--meshcat-html": ["{tmp}/x.html"],
    "--generation-size": ["8"], "--repeats": ["2"], "--clearance": ["0.01"],
    "--settle-time": ["5"], "--secant-steps": ["3"], "--newton-steps": ["3"],
    "--returns": ["2"], "--eps": ["0.001"],
    "--figures": ["{tmp}/figures"], "--slopes": ["0"], "--approximations": ["sap"],
    "--base-mutation-rate": ["0.3"], "--terrain": ["slope"],
    "--sole-contacts": ["long_quarter"], "--comparison": [str(DATA / "comparison_ground")],
}
NEEDS = {"--slope-deg": ["--terrain", "slope"], "--segments": ["--terrain", "compound"],
         "--push-start": ["--push-force", "5"], "--push-end": ["--push-force", "5"],
         "--base-mutation-rate": ["--evolve-base"]}
SPECIAL = {  # (command, flag) -> sample, where the shared one does not serve
    (("bench",), "--workers"): ["1"], (("robustness",), "--workers"): ["1"],
    (("analyze", "convergence"), "--numerics"): ["own"],
    (("evolve",), "--config"): ["{tmp}/evolve.yaml"],
    (("refine",), "--config"): ["{tmp}/refine.yaml"],
    (("analyze", "limit-cycle"), "--config"): ["{tmp}/limit.yaml"],
}
CONFIGS = {"evolve.yaml": "population: 7\nnumerics: start\n",
           "refine.yaml": "popsize: 7\nnumerics: start\n",
           "limit.yaml": "eps: 0.001\n"}


def _commands(parser, path=()):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, path + (name,))
            return
    yield path, parser


def _flags(parser):
    """Every flag and positional a user can give (not help, not a retired spelling)."""
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, cli._Retired)):
            continue
        if action.help == argparse.SUPPRESS:
            continue
        yield action


def _sample(path, action) -> list[str]:
    name = action.option_strings[0] if action.option_strings else action.dest
    if (path, name) in SPECIAL:
        value = SPECIAL[(path, name)]
    elif isinstance(action, (argparse._StoreTrueAction, argparse._StoreConstAction)):
        return [name]
    elif action.choices:
        value = [next(c for c in reversed(list(action.choices)) if c != action.default
                      and c not in BASE[path])]  # the last: the first is often the default
    elif name in SAMPLES:
        value = SAMPLES[name]
    else:
        raise AssertionError(f"no sample value for {' '.join(path)} {name}: add one")
    return value if not action.option_strings else [name, *value]


def _plan(parser, path, argv, tmp):
    argv = [a.format(tmp=tmp) for a in argv]
    args = parser.parse_args([*path, *argv])
    return args.plan(args)


CASES = [(path, action) for path, sub in _commands(cli.build_parser())
         for action in _flags(sub)]


def test_every_command_is_walked():
    assert {path for path, _ in CASES} == set(BASE)
    assert len(CASES) > 90


@pytest.mark.parametrize("path, action", CASES, ids=[
    f"{' '.join(path)} {a.option_strings[0] if a.option_strings else a.dest}"
    for path, a in CASES])
def test_each_flag_changes_the_plan(tmp_path, path, action):
    for name, text in CONFIGS.items():
        (tmp_path / name).write_text(text)
    parser = cli.build_parser()
    name = action.option_strings[0] if action.option_strings else action.dest
    base = list(BASE[path])
    sample = _sample(path, action)
    if not action.option_strings:  # a positional: the sample replaces the base's
        given = [sample[0] if a == base[0] else a for a in base] if base else sample
    else:
        base += NEEDS.get(name, [])
        given = base + sample
    assert given != base
    before, after = (_plan(parser, path, argv, tmp_path) for argv in (base, given))
    assert after != before, f"{' '.join(path)} {name} changes nothing the command runs"


def test_a_plan_is_all_the_run_reads():
    """The run of a command takes the plan alone: its one parameter, and the parsed
    args appear nowhere in its source (so a flag cannot reach the run around the plan)."""
    import ast
    import inspect
    import textwrap
    for path, sub in _commands(cli.build_parser()):
        plan, run = sub.get_default("plan"), sub.get_default("run")
        assert list(inspect.signature(plan).parameters) == ["args"], path
        assert list(inspect.signature(run).parameters) == ["plan"], path
        tree = ast.parse(textwrap.dedent(inspect.getsource(run)))
        names = {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)}
        assert "args" not in names, f"{' '.join(path)}'s run reads the args"
