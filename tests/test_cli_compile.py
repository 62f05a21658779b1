"""`fspo compile`: outputs, fallbacks, user errors (exit 2, no traceback), light imports."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from cli.main import main
from ltl2rm.automata import RewardConfig, Status
from ltl2rm.io_hoa import parse_hoa
from ltl2rm.io_json import from_json

ROOT = Path(__file__).resolve().parents[1]
CASE2 = "((!g) U y) & ((!y) U b) & F b"
HAS_SPEC = importlib.util.find_spec("fspo.arena.spec") is not None


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    rc = main(["compile", *argv])
    out, err = capsys.readouterr()
    return rc, out, err


def _edge_rows(out: str) -> set[tuple[str, ...]]:
    """(from, to, guard, reward) rows of the text table (columns split on 2+ spaces)."""
    import re

    rows = out.split("\nedges\n", 1)[1].strip().splitlines()[1:]
    return {tuple(re.split(r"\s{2,}", r.strip())) for r in rows}


def test_reward_machine_text_of_paper_case(capsys) -> None:
    rc, out, err = _run(capsys, CASE2)
    assert rc == 0 and err == ""
    assert "formula     (!g U y) & (!y U b) & F b" in out
    assert "atoms       b, g, y" in out
    assert "kind        guarantee (co-safety)" in out
    assert "reward machine on the minimal DFA: 4 states" in out
    assert "rewards     r0=-1 r1=+20 r2=+20 r3=+100 r4=+100 violation=-100" in out
    rows = _edge_rows(out)
    # Hand-computed with the default rewards: b first (+20), then y (+20); y or g too early
    # is a violation (-100); b and y at once passes both stages (+40); waiting costs r0.
    assert ("q0", "q0", "!b & !g & !y", "-1") in rows
    assert ("q0", "q1", "b & !g & !y", "+20") in rows
    assert ("q0", "q3", "(!b & y) | (g & !y)", "-100") in rows
    assert ("q0", "q2", "b & y", "+40") in rows
    assert ("q1", "q2", "y", "+20") in rows
    assert ("q1", "q3", "g & !y", "-100") in rows
    states = out.split("\nedges\n")[0]
    assert "->q0   open           2" in states
    assert "q3     violated       -" in states
    assert "q2     done      *    0                  true" in states


def test_obligation_with_a_safety_residual_shows_its_accepted_state(capsys) -> None:
    """Issue 9: "go to a, then b, never enter the hazard" reaches G !h, accepted; h stays
    forbidden all along; the progress edges pay r1, r2 (both at once: r1 + r2)."""
    rc, out, err = _run(capsys, "F(a & F b) & G !h")
    assert rc == 0 and err == ""
    assert "kind        obligation" in out
    assert "acceptance  reach an accepting state (*): q2;" in out
    assert "accepted    q2: the task is achieved; only a violation" in out
    table = out.split("\n\n")[1].splitlines()
    assert table == [
        "  state  status    acc  distance  forbids  name",
        "  ->q0   open           2         h        F(a & F b) & G !h",
        "  q1     open           1         h        F b & G !h",
        "  q2     accepted  *    0         h        G !h",
        "  q3     violated       -                  false",
    ]
    rows = _edge_rows(out)
    assert ("q0", "q1", "a & !b & !h", "+20") in rows
    assert ("q0", "q2", "a & b & !h", "+40") in rows
    assert ("q1", "q2", "b & !h", "+20") in rows
    assert ("q2", "q2", "!h", "0") in rows and ("q2", "q3", "h", "-100") in rows


def test_unsatisfiable_task_is_shown_with_a_warning(capsys) -> None:
    rc, out, err = _run(capsys, "F a & G !a")
    assert rc == 0 and "kind        unsatisfiable" in out
    assert err.startswith("warning: `F a & G !a` is unsatisfiable")


def test_non_obligation_falls_back_to_ldba_and_says_so(capsys) -> None:
    rc, out, err = _run(capsys, "G F a")
    assert rc == 0
    assert "is not decided by finite prefixes" in err and "showing its LDBA" in err
    assert "LDBA (limit-deterministic Buchi)" in out
    assert "beyond obligation" in out


def test_asking_for_a_dfa_of_a_non_obligation_is_a_user_error(capsys) -> None:
    rc, out, err = _run(capsys, "G F a", "--automaton", "dfa")
    assert rc == 2 and out == ""
    assert err.startswith("fspo compile: no DFA for `G F a`")
    assert "--automaton ldba" in err


def test_syntax_error_prints_caret_and_exits_2(capsys) -> None:
    rc, out, err = _run(capsys, "a U (b")
    assert rc == 2 and out == ""
    lines = err.splitlines()
    assert lines[0] == "fspo compile: syntax error, line 1, column 7: unbalanced parenthesis"
    assert lines[1] == "  a U (b"
    assert lines[2] == "        ^"
    assert lines[3].startswith("hint: ")


def test_syntax_error_in_a_subprocess_has_no_traceback() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "cli.main", "compile", "F G"],
        capture_output=True, text=True, cwd=ROOT, timeout=60,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "missing operand" in proc.stderr


def test_json_output_reads_back_to_the_machine(capsys) -> None:
    import ltl2rm

    rc, out, _ = _run(capsys, CASE2, "--format", "json", "--rewards", "r0=-2,r1=5,violation=-50")
    assert rc == 0
    rm = from_json(out)
    config = RewardConfig(r0=-2.0, progress=(5.0, 20.0, 100.0, 100.0), violation=-50.0)
    assert rm == ltl2rm.to_reward_machine(CASE2, config)
    assert rm.step(rm.initial, {"b"})[1] == 5.0


def test_hoa_output_of_dfa_and_ldba(capsys) -> None:
    rc, out, _ = _run(capsys, "F a & G !b", "--automaton", "dfa", "--format", "hoa")
    assert rc == 0
    h = parse_hoa(out)
    assert h.atoms == ("a", "b") and "weak" in h.properties
    rc, out, _ = _run(capsys, "F G a", "--format", "hoa")
    assert rc == 0 and "semi-deterministic" in parse_hoa(out).properties
    rc, out, err = _run(capsys, "F a", "--automaton", "rm", "--format", "hoa")
    assert rc == 2 and "HOA has no rewards" in err


def test_dot_output_to_file(capsys, tmp_path) -> None:
    target = tmp_path / "rm.dot"
    rc, out, err = _run(capsys, CASE2, "--format", "dot", "-o", str(target))
    assert rc == 0 and out == "" and f"wrote {target}" in err
    text = target.read_text()
    assert text.startswith("digraph reward_machine {")
    assert 'label="b & !g & !y / +20"' in text


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("r0=-1,bonus=3", "unknown key `bonus`"),
        ("r1=20,r6=100", "r5 is missing"),  # the defaults give r1..r4
        ("r1=lots", "`r1` needs a number"),
        ("r1", "must be KEY=VALUE"),
    ],
)
def test_bad_rewards_are_user_errors(capsys, spec: str, message: str) -> None:
    rc, out, err = _run(capsys, "F a", "--rewards", spec)
    assert rc == 2 and out == "" and message in err


def test_missing_formula_and_formula_with_task(capsys) -> None:
    rc, _, err = _run(capsys)
    assert rc == 2 and "no formula" in err
    rc, _, err = _run(capsys, "F a", "--task", "tasks/case2.yaml")
    assert rc == 2 and "not both" in err


@pytest.mark.skipif(not HAS_SPEC, reason="fspo.arena.spec (helper C) is not there yet")
def test_task_file_formula_and_rewards(capsys, monkeypatch) -> None:
    from fspo.arena.spec import load_task

    monkeypatch.chdir(ROOT)
    spec = load_task("tasks/case2.yaml")
    rc, out, _ = _run(capsys, "--task", "tasks/case2.yaml", "--format", "json")
    assert rc == 0
    rm = from_json(out)
    assert rm.config == spec.task.rewards
    assert rm.status.count(Status.DONE) == 1


@pytest.mark.skipif(not HAS_SPEC, reason="fspo.arena.spec (helper C) is not there yet")
def test_broken_task_file_is_a_user_error(capsys, tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("task: [unclosed\n")
    rc, out, err = _run(capsys, "--task", str(bad))
    assert rc == 2 and out == "" and "bad.yaml" in err
    rc, _, err = _run(capsys, "--task", str(tmp_path / "nowhere.yaml"))
    assert rc == 2 and "nowhere.yaml" in err


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz is not installed")
def test_svg_picture(capsys, tmp_path) -> None:
    svg = tmp_path / "rm.svg"
    rc, out, err = _run(capsys, CASE2, "--svg", str(svg))
    assert rc == 0 and "formula" in out and f"wrote {svg}" in err
    assert "<svg" in svg.read_text()


def test_picture_without_graphviz_says_how_to_install(capsys, tmp_path, monkeypatch) -> None:
    monkeypatch.setattr("ltl2rm.io_dot.shutil.which", lambda _name: None)
    rc, _, err = _run(capsys, "F a", "--png", str(tmp_path / "a.png"))
    assert rc == 1
    assert "install Graphviz (apt-get install graphviz) to render SVG/PNG" in err


_HEAVY = ("torch", "pybullet", "gymnasium", "numpy")
_PROBE = (
    "import sys, io, contextlib\n"
    "from cli.main import main\n"
    "with contextlib.redirect_stdout(io.StringIO()):\n"
    "    rc = main(['compile', *sys.argv[1:]])\n"
    "print(rc, ' '.join(sorted({m.split('.')[0] for m in sys.modules})))\n"
)


def _loaded(*argv: str) -> tuple[int, set[str]]:
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE, *argv], capture_output=True, text=True, cwd=ROOT,
        timeout=120, env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    rc, _, mods = proc.stdout.strip().partition(" ")
    return int(rc), set(mods.split())


def test_compile_imports_no_heavy_module() -> None:
    rc, mods = _loaded(CASE2, "--format", "json")
    assert rc == 0 and "ltl2rm" in mods
    assert not mods & set(_HEAVY), mods & set(_HEAVY)


@pytest.mark.skipif(not HAS_SPEC, reason="fspo.arena.spec (helper C) is not there yet")
def test_compile_of_a_task_imports_neither_torch_nor_pybullet() -> None:
    for task in ("tasks/case2.yaml", "tasks/patrol.yaml"):  # an LDBA task reads its arena too
        rc, mods = _loaded("--task", task)
        assert rc == 0
        assert not mods & {"torch", "pybullet"}, (task, mods & {"torch", "pybullet"})


@pytest.mark.skipif(not HAS_SPEC, reason="fspo.arena.spec (helper C) is not there yet")
def test_every_task_class_compiles_and_an_unachievable_task_is_refused(capsys, monkeypatch,
                                                                       tmp_path) -> None:
    """Issue 9: the LDBA of a beyond-obligation task with a note on its episodes, a keeping-
    going task's note, and an unsatisfiable task file refused with file, line and reason."""
    monkeypatch.chdir(ROOT)
    rc, out, err = _run(capsys, "--task", "tasks/patrol.yaml")
    assert rc == 0 and "LDBA (limit-deterministic Buchi)" in out
    assert ("task: tasks/patrol.yaml trains on the product of its arena and this LDBA: 100 per "
            "accepting visit, satisfied after 2 visits without violation (violation reward 0)"
            in err)
    safety = tmp_path / "safe.yaml"
    text = (ROOT / "tasks" / "reach_avoid.yaml").read_text()
    safety.write_text(text.replace('"F(a & F(b & F c)) & G !h"', '"G !h"'))
    rc, out, err = _run(capsys, "--task", str(safety))
    assert rc == 0 and "keeps going once achieved" in err and "accepted" in out
    # b and c never overlap in reach_avoid: after a, `F(b & c)` is left, which no run there meets
    dead = tmp_path / "dead.yaml"
    dead.write_text(text.replace('"F(a & F(b & F c)) & G !h"', '"G(a -> F(b & c))"'))
    rc, out, err = _run(capsys, "--task", str(dead))
    assert rc == 0 and "LDBA (limit-deterministic Buchi)" in out
    after_a = next(line.split()[0] for line in out.splitlines()  # the state named F(b & c) & ..
                   if "  F(b & c) & G(" in line)
    assert (f"in this arena {after_a} is the rejecting sink (no label set of the arena leads "
            "from there to an accepting cycle)") in err, err
    assert "rejecting sink" not in _run(capsys, "--task", "tasks/patrol.yaml")[2]
    unsat = tmp_path / "unsat.yaml"
    unsat.write_text(text.replace('"F(a & F(b & F c)) & G !h"', '"F h & G !h"'))
    rc, out, err = _run(capsys, "--task", str(unsat))
    line = next(i for i, s in enumerate(text.splitlines(), 1) if s.strip().startswith("formula:"))
    assert rc == 2 and out == "" and f"unsat.yaml:{line}: task.formula: " in err
    assert "unsatisfiable" in err


def test_assume_regions_apart_gives_one_region_per_edge(capsys) -> None:
    # issue 13: with b, g, y apart the letter b & y cannot occur, so Case 2 reads b, then y
    rc, out, err = _run(capsys, CASE2, "--assume", "!(b & g) & !(b & y) & !(g & y)")
    assert rc == 0 and err == ""
    rows = _edge_rows(out)
    assert ("q0", "q1", "b", "+20") in rows and ("q1", "q2", "y", "+20") in rows
    assert "reward machine on the minimal DFA: 4 states" in out
    assert not any(r[:2] == ("q0", "q2") for r in rows)  # no b & y shortcut


@pytest.mark.parametrize(
    ("assume", "message"),
    [
        ("a &", "--assume: syntax error"),
        ("F a", "is not a Boolean formula"),
        ("a & !a", "leaves no letter that can occur"),
    ],
)
def test_bad_assumptions_are_user_errors(capsys, assume, message) -> None:
    rc, out, err = _run(capsys, "F a", "--assume", assume)
    assert rc == 2 and out == "" and message in err and "Traceback" not in err
