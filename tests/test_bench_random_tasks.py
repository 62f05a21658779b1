"""bench/random_tasks.py: random formulas over a generated arena's regions, the filter that keeps
the ones worth a task, and bench/suite-random/ as the script writes it."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
import yaml

from bench_scripts import load
from oracle import random_formula

SHIPPED = Path(__file__).resolve().parents[1] / "bench" / "suite-random"
HOLDOUT = SHIPPED.with_name("suite-random2")  # drawn after the defaults were chosen on SHIPPED


def test_the_filter_keeps_formulas_of_two_atoms_that_some_word_satisfies_and_some_violates(
) -> None:
    rnd = load("random_tasks")
    assert rnd.nontrivial("F a") == "names under two atoms"
    assert rnd.nontrivial("G(c R c) -> F c") == "names under two atoms"  # one atom, written twice
    assert rnd.nontrivial("a & !a & F b") == "unsatisfiable"
    assert rnd.nontrivial("G F b -> (G F b | a)") == "valid"
    assert rnd.nontrivial("F a & G !b") is None
    assert rnd.nontrivial("F G a | G F b") is None


@pytest.mark.parametrize(("suite", "seed"), [(SHIPPED, 11000), (HOLDOUT, 12000)],
                         ids=["suite-random", "suite-random2"])
def test_the_manifest_is_the_draw_of_its_seed_replayed(suite: Path, seed: int) -> None:
    """Formula i of the manifest and of rejected.yaml is the i-th draw of the test suite's
    generator from random.Random(seed) (a repeated draw gets no number's entry)."""
    rnd = load("random_tasks")
    manifest = yaml.safe_load((suite / "manifest.yaml").read_text("utf-8"))
    rejected = yaml.safe_load((suite / "rejected.yaml").read_text("utf-8"))
    written = {m["file"][:-5] for m in manifest}
    assert written == {p.stem for p in suite.glob("rnd-*.yaml")}
    rng = random.Random(seed)
    last = max(int(n.split("-")[1]) for n in written | {r["name"] for r in rejected})
    draws = [str(random_formula(rng, 3, rnd.ATOMS)) for _ in range(last + 1)]
    told = {r["name"]: r for r in rejected}
    with_task = 0
    for i, text in enumerate(draws):
        base = f"rnd-{i:03d}"
        if text in draws[:i]:  # a repeat: skipped
            assert base not in told and not any(n.startswith(base) for n in written)
            continue
        if base in told:  # the formula itself was not worth a task
            assert told[base]["formula"] == text
            assert told[base]["reason"] == rnd.nontrivial(text)
            continue
        assert rnd.nontrivial(text) is None
        forms = {"w": text, "r": f"({text}) & G F a"}
        for v, form in forms.items():
            name = f"{base}-{v}"
            assert (name in written) != (name in told), name  # written, or told why not
            if name in told:
                assert told[name]["formula"] == form
        with_task += any(f"{base}-{v}" in written for v in "wr")
    assert with_task == 20  # the script's default --n
    for m in manifest:
        assert m["moved"] >= rnd.MIN_MOVED
        assert m["seed"] == seed + int(m["file"].split("-")[1])


@pytest.mark.slow
def test_a_shipped_task_is_what_the_script_writes(tmp_path: Path) -> None:
    """The first formula with a task, rnd-002 (its `-w` task is dropped: the planner stays)."""
    rnd = load("random_tasks")
    assert rnd.main(["generate", "--n", "1", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.glob("rnd-*.yaml")) == ["rnd-002-r.yaml"]
    assert (tmp_path / "rnd-002-r.yaml").read_text("utf-8") == (
        SHIPPED / "rnd-002-r.yaml").read_text("utf-8")
    rejected = yaml.safe_load((tmp_path / "rejected.yaml").read_text("utf-8"))
    assert [r["name"] for r in rejected] == ["rnd-000", "rnd-001", "rnd-002-w"]
    assert "nothing to learn but staying" in rejected[-1]["reason"]
