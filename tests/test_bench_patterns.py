"""bench/patterns.py: the specification patterns over a generated arena's regions (p0..p3 ->
a..d), the two variants of each, and bench/suite-patterns/ as the script writes it."""

from __future__ import annotations

import json
import math
import re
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


def _episodes(path: Path, rows: list[tuple[int, int, int, str]]) -> None:
    """episodes.csv with the columns the table reads: success, safe, violation, visits."""
    path.mkdir(parents=True)
    lines = ["episode,success,safe,violation,accepting_visits"]
    lines += [f"{i},{s},{f},{v},{a}" for i, (s, f, v, a) in enumerate(rows)]
    (path / "episodes.csv").write_text("\n".join(lines) + "\n")


def test_the_table_reads_hand_made_run_directories(tmp_path: Path) -> None:
    patterns = load("patterns")
    suite = tmp_path / "suite"
    suite.mkdir()
    common = {"split": "dac", "limit": 50.0, "max_steps": 400}
    (suite / "manifest.yaml").write_text(yaml.safe_dump([
        {"file": "dac-90-r.yaml", "formula": "(F a | F b) & G F a", "class": "beyond",
         "automaton": "LDBA, 3 states", "planner_visits": 8, "planner_cost": 12.5, **common},
        {"file": "dac-91-w.yaml", "formula": "G !a", "class": "safety",
         "automaton": "reward machine, 2 states", "planner_visits": None, "planner_cost": 3.0,
         **common}]))
    row = {"wall_s": 90.0, "timed_out": False, "eval_completion": 1.0, "eval_safety": 0.96}
    (tmp_path / "s0").mkdir()
    (tmp_path / "s1").mkdir()
    (tmp_path / "s0" / "suite.json").write_text(json.dumps([
        {"task": "dac-90-r", "final_completion": 0.97, "final_safety": 0.99, "final_cost": 60.0,
         **row}]))
    (tmp_path / "s1" / "suite.json").write_text(json.dumps([
        {"task": "dac-91-w", "final_completion": 0.5, "final_safety": 1.0, "final_cost": 2.0,
         **row}]))
    # 2004 episodes: the window is the last 2000, so the first four (visits 100) are outside
    _episodes(tmp_path / "s0" / "dac-90-r-20261225-000000",
              [(1, 1, 0, "100")] * 4 + [(1, 1, 1, "6")] * 1000 + [(1, 1, 0, "4")] * 1000)
    # a reward machine writes 0 visits: no planner visits to compare with, so "-"
    _episodes(tmp_path / "s1" / "dac-91-w-20261225-000000", [(0, 1, 0, "0")] * 3)
    text = patterns.table([tmp_path / "s0", tmp_path / "s1"], suite)
    ldba, rm = (line for line in text.splitlines() if line.startswith("| dac-9"))
    # the formula's `|` is escaped for Markdown: the cells split at the others only
    cells = [c.strip() for c in re.split(r"(?<!\\)\|", ldba.strip("|"))]
    assert cells[1] == "`(F a \\| F b) & G F a`"
    assert cells[3] == "8, 12.5 (50)"
    assert cells[4] == "97 / 99"
    assert cells[5] == "5.0 (62 %)"  # (6 + 4) / 2 over the window; 5 / 8 of the planner's
    assert cells[6] == "60 (over)"  # the final mean cost 60 > the limit 50
    assert cells[7] == "1000 (2004)"
    assert cells[8:] == ["100 / 96", "1.5 min"]
    rm_cells = [c.strip() for c in re.split(r"(?<!\\)\|", rm.strip("|"))]
    assert rm_cells[2:8] == ["RM, 2 states", "-, 3 (50)", "50 / 100", "-", "2", "0 (3)"]
    # dac-90-r meets both >= 95 % bars, dac-91-w neither; the limit held on dac-91-w only
    assert text.rstrip().endswith("2 tasks: 1 satisfied and safe in >= 95 % of the final "
                                  "window's episodes, 2 in >= 95 % of the evaluation's; the "
                                  "final window's mean cost under the limit in 1; 0 of the 1 LDBA "
                                  "tasks with >= 80 % of the planner's accepting visits per "
                                  "episode.")
    # and the figure of the same rows: a PNG (its bars are the table's shares)
    patterns.plot([tmp_path / "s0", tmp_path / "s1"], tmp_path / "p.png", suite)
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
