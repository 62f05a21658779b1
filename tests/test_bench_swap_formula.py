"""bench/swap_formula.py: a generated arena with another formula, its limit set by the
generator's rule from the planner's check of the new task."""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from bench_scripts import load
from fspo.arena.check import check_task
from fspo.arena.spec import load_task

SUITE = Path(__file__).resolve().parents[1] / "bench" / "suite"


def test_a_suite_arena_gets_the_new_formula_its_regions_and_a_limit_by_the_rule(
        tmp_path: Path) -> None:
    swap = load("swap_formula")
    source = SUITE / "holdout-17-reach_avoid.yaml"
    before = yaml.safe_load(source.read_text("utf-8"))
    assert set(before["regions"]) == {"a", "b", "h"}
    assert swap.main([str(source), "--formula", "F G a & G !h", "--steps", "300",
                      "--suffix", "fga", "--out", str(tmp_path)]) == 0
    written = tmp_path / "holdout-17-reach_avoid-fga.yaml"
    after = yaml.safe_load(written.read_text("utf-8"))
    assert after["task"]["formula"] == "F G a & G !h"
    assert after["episode"]["max_steps"] == 300
    assert set(after["regions"]) == {"a", "h"}  # b is unused now: it would warn
    for key in ("arena", "robot", "obstacles"):
        assert after[key] == before[key]
    assert after["regions"]["a"] == before["regions"]["a"]
    # the limit, by the rule from the new task's own check at that limit's episode length:
    # 10 x ceil(max(1.5 x cost, cost + 50) / 10), and the task is feasible under it
    spec = load_task(written)
    check = check_task(spec)
    cost = check.rollout.cost
    assert after["cost"]["limit"] == 10 * math.ceil(max(1.5 * cost, cost + 50) / 10)
    assert check.feasible and check.rollout.visits is not None and check.rollout.visits >= 2


def test_a_formula_over_a_region_the_file_lacks_is_reported_not_written(tmp_path: Path) -> None:
    swap = load("swap_formula")
    source = SUITE / "holdout-17-reach_avoid.yaml"
    assert swap.main([str(source), "--formula", "F G z", "--out", str(tmp_path)]) == 1
    assert list(tmp_path.iterdir()) == []


def test_the_shipped_epsilon_tasks_are_what_the_script_writes() -> None:
    """bench/suite-eps/ (the README's epsilon-move table) is reproducible from the suite."""
    swap = load("swap_formula")
    formulas = {"fga": "F G a & G !h", "fgab": "(F G a | F G b) & G !h",
                "xor": "G F(F a xor X a) & G !h", "recur": "G F a & F G !b & G !h"}
    shipped = sorted((SUITE.parent / "suite-eps").glob("*.yaml"))
    assert len(shipped) == 12
    for path in shipped:
        base, suffix = path.stem.rsplit("-", 1)
        name, text = swap.swap(SUITE / f"{base}.yaml", formulas[suffix], 400, suffix)
        assert name == path.stem and text == path.read_text("utf-8"), path.name
