"""bench/patterns.py: the specification patterns over a generated arena's regions (p0..p3 ->
a..d), the two variants of each, and bench/suite-patterns/ as the script writes it."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from bench_scripts import load
from ltl2rm.parser import parse

SHIPPED = Path(__file__).resolve().parents[1] / "bench" / "suite-patterns"


def test_atoms_are_renamed_where_they_stand_alone_or_after_an_operator() -> None:
    patterns = load("patterns")
    assert patterns.renamed("Gp0") == "Ga"
    assert patterns.renamed("G((p0 & XFp1) -> XF(p1 & Fp2))") == "G((a & XFb) -> XF(b & Fc))"
    assert patterns.renamed("!p3 W p1") == "!d W b"
    assert patterns.renamed("G(p0 -> Fp4)") is None  # five regions: no arena has them
    # the renamed formula is the pattern with other names: same shape, atoms a..d
    f = patterns.renamed("Fp0 -> (!p1 U (p0 | p2))")
    assert parse(f).atoms() == {"a", "b", "c"}
    assert parse(f.replace("a", "p0").replace("b", "p1").replace("c", "p2")) == parse(
        "Fp0 -> (!p1 U (p0 | p2))")


def test_the_files_hold_the_papers_pattern_counts() -> None:
    patterns = load("patterns")
    dac = patterns.read_patterns(patterns.FILES["dac"])
    beem = patterns.read_patterns(patterns.FILES["beem"])
    assert (len(dac), len(beem)) == (55, 20)
    # 12 DAC patterns name p4 or p5 (more regions than the arena's four): reported, not written
    assert sum(patterns.renamed(p) is None for p in dac) == 12
    assert all(patterns.renamed(p) is not None for p in beem)


def test_the_manifest_accounts_for_every_pattern_and_variant() -> None:
    manifest = yaml.safe_load((SHIPPED / "manifest.yaml").read_text("utf-8"))
    rejected = yaml.safe_load((SHIPPED / "rejected.yaml").read_text("utf-8"))
    written = {m["file"][:-5] for m in manifest}
    assert written == {p.stem for p in SHIPPED.glob("*-?.yaml")}
    # per pattern: two tasks, or the reason for each missing one (or for the pattern)
    for split, n in (("dac", 55), ("beem", 20)):
        for i in range(n):
            base = f"{split}-{i:02d}"
            told = {r["name"] for r in rejected if r["name"].startswith(base)}
            if base in told:
                continue
            for v in "wr":
                assert (f"{base}-{v}" in written) != (f"{base}-{v}" in told), (base, v)
    patterns = load("patterns")
    for m in manifest:
        f = patterns.renamed(m["pattern"])
        assert m["formula"] == (f if m["variant"] == "w" else f"({f}) & G F a")
        # an episode that ends at its goal gets twice the route's steps; one that runs to the
        # time limit (an LDBA task, a reward machine that keeps going) keeps --steps
        steps = m["planner_steps"]
        assert m["max_steps"] == (400 if steps == m["max_steps"] else 50 * math.ceil(steps / 25))
        assert steps == m["max_steps"] or m["class"] in ("guarantee", "obligation")


@pytest.mark.slow
@pytest.mark.parametrize("name", ["dac-02-w", "dac-25-r"])
def test_a_shipped_task_is_what_the_script_writes(tmp_path: Path, name: str) -> None:
    """dac-02-w: `G(a -> G!b)`, a safety formula (a reward machine that keeps going); dac-25-r:
    `G(a -> Fb) & G F a` (the LDBA)."""
    patterns = load("patterns")
    assert patterns.main(["generate", "--only", name[:-2], "--out", str(tmp_path)]) == 0
    assert (tmp_path / f"{name}.yaml").read_text("utf-8") == (
        SHIPPED / f"{name}.yaml").read_text("utf-8")
