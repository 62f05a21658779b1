"""The seeded task generator and the benchmark suite (issue 10): a seed draws the same task
every time (the files in bench/suite/ are what the generator writes for theirs), every suite
task passes `fspo check` with the limits the generator derives from the check's cheapest
route, the templates' formulas are as written, and what the generator rejects as infeasible
is: no halo-free path on an independent grid (plain-Python distances, networkx components)."""

from __future__ import annotations

import math
from pathlib import Path

import networkx as nx
import pytest
import yaml

from fspo.arena.check import check_task
from fspo.arena.generate import (
    LIMIT_FACTOR,
    LIMIT_SLACK,
    Rejected,
    _formula,
    draw,
    generate_entry,
    settle,
    suite,
)
from fspo.arena.geometry import clearance, inside
from fspo.arena.spec import load_task

SUITE = Path(__file__).resolve().parents[1] / "bench" / "suite"


def safe_components_reach(spec, names: list[str], step: float = 0.025) -> set[str]:
    """The regions of `names` that a centre keeping more than d_safe from every surface
    reaches from the start: grid points `step` apart, 8-neighbours, networkx's components."""
    graph = nx.Graph()
    nx_, ny_ = int(spec.arena.width / step), int(spec.arena.height / step)
    free = {}
    for i in range(nx_):
        for j in range(ny_):
            x, y = (i + 0.5) * step, (j + 0.5) * step
            if clearance(spec.obstacles, spec.arena, x, y) - spec.robot.radius > spec.cost.d_safe:
                free[i, j] = (x, y)
                graph.add_node((i, j))
    for i, j in free:
        for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
            if (i + di, j + dj) in free:
                graph.add_edge((i, j), (i + di, j + dj))
    s = spec.robot.start
    start = min(free, key=lambda c: math.hypot(free[c][0] - s.x, free[c][1] - s.y))
    reached = nx.node_connected_component(graph, start)
    return {n for n in names
            if any(inside(spec.region(n).area, *free[c]) for c in reached)}


def test_the_templates_write_the_formulas_of_the_issue() -> None:
    import numpy as np

    rng = np.random.default_rng(0)
    assert _formula(rng, "sequence", 2) == (["a", "b"], "F(a & F b)")
    assert _formula(rng, "sequence", 4) == (list("abcd"), "F(a & F(b & F(c & F d)))")
    assert _formula(rng, "order", 3) == (list("abc"), "(!b U a) & (!c U b) & F c")
    assert _formula(rng, "choice", None)[1] == "F((a | b) & F c)"
    assert _formula(rng, "reach_avoid", None)[1] == "F(a & F b) & G !h"
    assert _formula(rng, "patrol", None)[1] == "G F a & G F b"


def test_a_seed_draws_the_same_task_and_the_suite_files_are_its_draws() -> None:
    entries = suite()
    assert len(entries) == 24 and sum(e.split == "holdout" for e in entries) == 12
    for entry in (entries[0], entries[16]):  # a sequence and a reach-avoid task
        text = generate_entry(entry).text
        assert text == generate_entry(entry).text
        assert (SUITE / f"{entry.name}.yaml").read_text() == text
    assert draw(1, 0, "sequence", 3, "x") != draw(2, 0, "sequence", 3, "x")


def test_the_manifest_lists_the_suite_half_tune_half_holdout() -> None:
    manifest = yaml.safe_load((SUITE / "manifest.yaml").read_text())
    files = sorted(p.name for p in SUITE.glob("*.yaml") if p.name != "manifest.yaml")
    assert sorted(m["file"] for m in manifest) == files and len(files) == 24
    for m in manifest:
        assert m["file"].startswith(m["split"] + "-")
    assert {m["template"] for m in manifest if m["split"] == "holdout"} == {
        m["template"] for m in manifest if m["split"] == "tune"}


@pytest.mark.slow
def test_every_suite_task_passes_fspo_check_with_the_derived_limit() -> None:
    for path in sorted(SUITE.glob("*-*.yaml")):
        spec = load_task(path)
        assert not spec.warnings, (path.name, spec.warnings)
        c = check_task(spec)
        assert c.feasible, (path.name, c.verdict)
        x = c.cost
        assert spec.cost.limit == 10 * math.ceil(max(LIMIT_FACTOR * x, x + LIMIT_SLACK) / 10)
        if c.rollout.visits is None:
            assert spec.episode.max_steps == 50 * math.ceil(2 * c.rollout.steps / 50)


# a pocket closed on every side around b (its walls overlap), as a generator draw
CLOSED = {
    "name": "closed", "arena": {"size": [5.0, 3.0]},
    "robot": {"radius": 0.15, "start": {"position": [0.6, 1.5], "heading": 0.0}},
    "obstacles": [
        {"name": "w", "shape": "box", "center": [2.4, 1.5], "size": [0.2, 1.7]},
        {"name": "e", "shape": "box", "center": [3.6, 1.5], "size": [0.2, 1.7]},
        {"name": "n", "shape": "box", "center": [3.0, 2.3], "size": [1.4, 0.2]},
        {"name": "s", "shape": "box", "center": [3.0, 0.7], "size": [1.4, 0.2]}],
    "regions": {"a": {"shape": "circle", "center": [1.2, 2.4], "radius": 0.3, "color": "blue"},
                "b": {"shape": "circle", "center": [3.0, 1.5], "radius": 0.3,
                      "color": "yellow"}},
    "task": {"formula": "F(a & F b)"},
    "cost": {"d_safe": 0.2, "limit": 1e9}, "episode": {"max_steps": 1000},
}


def test_a_region_closed_in_is_rejected_and_proven_infeasible() -> None:
    out = settle(CLOSED, "sequence")
    assert isinstance(out, Rejected) and out.proven
    assert out.reason.startswith("region b unreachable from the start")
    spec = load_task(out.task)
    assert safe_components_reach(spec, ["a", "b"]) == {"a"}


def test_a_passage_narrower_than_every_halo_is_rejected_after_the_smallest_d_safe() -> None:
    """b behind a wall whose only gap is 0.5 m: the robot passes 0.1 m from its sides, inside
    d_safe 0.25, 0.2 and 0.15 alike."""
    task = {**CLOSED, "obstacles": [
        {"name": "low", "shape": "box", "center": [2.4, 0.625], "size": [0.2, 1.25]},
        {"name": "high", "shape": "box", "center": [2.4, 2.375], "size": [0.2, 1.25]}],
        "cost": {"d_safe": 0.25, "limit": 1e9}}
    out = settle(task, "sequence")
    assert isinstance(out, Rejected) and out.proven
    assert out.task["cost"]["d_safe"] == 0.15
    assert out.reason.startswith("no route found keeps out of the d_safe halo")
    assert safe_components_reach(load_task(out.task), ["a", "b"]) == {"a"}


def test_a_draw_the_generator_rejected_is_infeasible() -> None:
    """Seed 2's first patrol draw: the generator rejects it (the second draw becomes the
    task), and indeed no halo-free way reaches both regions."""
    task = draw(2, 0, "patrol", None, "patrol-2")
    out = settle(task, "patrol")
    assert isinstance(out, Rejected) and out.proven, out
    assert safe_components_reach(load_task(out.task), ["a", "b"]) != {"a", "b"}


def test_a_fresh_draw_is_named_apart_and_drawn_from_its_own_seeds() -> None:
    default, fresh = suite(), suite(2000, "fresh")
    assert [e.template for e in fresh] == [e.template for e in default]
    assert [e.seed for e in fresh] == [2000 + i for i in range(len(default))]
    assert all(e.name.startswith("fresh-") for e in fresh)
    assert {e.split for e in default} == {"tune", "holdout"}
    assert not {e.name for e in fresh} & {e.name for e in default}
    # the shipped draw (bench/suite-fresh, the README's fresh table) is what its seeds write
    for entry in (fresh[1], fresh[17]):  # a sequence and a reach-avoid task
        assert (SUITE.parent / "suite-fresh" / f"{entry.name}.yaml").read_text() \
            == generate_entry(entry).text
    # and so is the second fresh draw (bench/suite-fresh2, seed 3000)
    fresh2 = suite(3000, "fresh2")
    for entry in (fresh2[5], fresh2[22]):  # a sequence and a patrol task
        assert entry.name.startswith("fresh2-")
        assert (SUITE.parent / "suite-fresh2" / f"{entry.name}.yaml").read_text() \
            == generate_entry(entry).text
    # and the third (bench/suite-fresh3, seed 6000, drawn after baseline_give_up)
    fresh3 = suite(6000, "fresh3")
    for entry in (fresh3[1], fresh3[13]):  # a sequence and a choice task
        assert entry.name.startswith("fresh3-")
        assert (SUITE.parent / "suite-fresh3" / f"{entry.name}.yaml").read_text() \
            == generate_entry(entry).text
    # and the fourth (bench/suite-fresh4, seed 8000, drawn after baseline_algo staged)
    fresh4 = suite(8000, "fresh4")
    for entry in (fresh4[6], fresh4[18]):  # an order and a reach-avoid task
        assert entry.name.startswith("fresh4-")
        assert (SUITE.parent / "suite-fresh4" / f"{entry.name}.yaml").read_text() \
            == generate_entry(entry).text


def test_a_tight_draw_sets_its_limit_by_its_own_rule() -> None:
    """bench/suite-tight (seed 5000, `--limit-factor 1.1 --limit-slack 10`): the same arenas a
    1.5 / 50 draw of those seeds gives, only cost.limit differs, and it is 10 ceil(max(1.1 c,
    c + 10) / 10) of the cheapest route's cost c (tight-00: c = 232 -> max(255.2, 242) -> 260)."""
    tight = suite(5000, "tight")
    for entry in (tight[0], tight[20]):  # a sequence and a patrol task
        g = generate_entry(entry, (1.1, 10.0))
        assert (SUITE.parent / "suite-tight" / f"{entry.name}.yaml").read_text() == g.text
        c = g.check.rollout.cost
        task = yaml.safe_load(g.text)
        assert task["cost"]["limit"] == 10 * math.ceil(max(1.1 * c, c + 10) / 10)
        loose = yaml.safe_load(generate_entry(entry).text)
        assert loose["cost"]["limit"] == 10 * math.ceil(max(1.5 * c, c + 50) / 10)
        assert {k: v for k, v in loose.items() if k != "cost"} == \
            {k: v for k, v in task.items() if k != "cost"}
    assert yaml.safe_load((SUITE.parent / "suite-tight" / "tight-00-sequence2.yaml")
                          .read_text())["cost"]["limit"] == 260
