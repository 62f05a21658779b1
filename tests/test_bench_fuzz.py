"""bench/fuzz.py's parts: a verdict's kind without its figures, and one case's outcome."""

from __future__ import annotations

from bench_scripts import load

fuzz = load("fuzz")

DOC = {
    "arena": {"size": [3.0, 2.0]},
    "robot": {"radius": 0.15, "start": {"position": [0.5, 1.0]}},
    "regions": {"a": {"shape": "circle", "center": [2.5, 1.0], "radius": 0.3}},
    "task": {"formula": "F a"},
    "episode": {"max_steps": 300},
}


def test_a_verdicts_kind_drops_its_figures_and_fix() -> None:
    assert fuzz.verdict_kind("cost limit below the cheapest route found (1202 > 500): raise "
                             "cost.limit") == "cost limit below the cheapest route found"
    assert fuzz.verdict_kind("the formula is violated at step 2 while the robot is still "
                             "outside every region, as it started: its first steps") == (
        "the formula is violated at step while the robot is still outside every region, "
        "as it started")


def test_a_case_is_a_reward_machine_an_ldba_or_a_spec_error() -> None:
    assert fuzz.run_case(DOC, check=False) == "reward machine"
    assert fuzz.run_case({**DOC, "task": {"formula": "G F a"}}, check=False) == "LDBA"
    assert fuzz.run_case({**DOC, "task": {"formula": "F a & G !a"}},
                         check=False) == "SpecError at load"
    assert fuzz.run_case(DOC, check=True) == "reward machine, check: feasible"
