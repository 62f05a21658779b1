"""A U-node next to its G absorbed in the generalized Buchi automaton (issue 13, ltl2rm.nba).

`G F p0 & ... & G F pk` had 2^k TGBA states (one per set of pending `F pi`); with u absorbed
by G u it has one, the k marks on its edges. Checked: the counts worked out by hand, and the
automata built from formulas where a U-node sits under its own G against the lasso oracle.
"""

from __future__ import annotations

import random

import pytest
from oracle import ldba_accepts, random_formula, random_lasso, satisfies
from test_degeneralize import as_automaton

from ltl2rm import ast, parse, to_ldba
from ltl2rm.nba import nba_of, tgba_of


def gf_conjunction(k: int) -> str:
    return " & ".join(f"G F p{i}" for i in range(k))


@pytest.mark.parametrize("k", [2, 4, 6])
def test_g_f_conjunction_has_one_state(k):
    tgba = tgba_of(parse(gf_conjunction(k)))
    # one state, k marks; an edge per set of atoms true (the marks they earn), 2^k in all
    assert len(tgba.names) == 1 and tgba.num_marks == k
    assert len(tgba.succ[0]) == 2**k
    assert sorted(m for _, m, _ in tgba.succ[0]) == list(range(2**k))
    # the counter construction: one state per level 0..k, and it is deterministic
    nba = nba_of(parse(gf_conjunction(k)))
    assert len(nba.names) == k + 1 and nba.is_deterministic
    assert len(to_ldba(gf_conjunction(k)).states) == k + 1


FORMULAS = [
    "G F a & G F b & F G c",
    "G F (a & X F b)",
    "G (a -> F b) & G F c",
    "F a & G F a",
    "G F a | G F b",
    "(a U b) & G F (b U c)",
    "G (F a & F b) & X G F c",
    "G F a & G (b -> X G F c)",
]


def _agree(f: ast.Formula, lassos: int, rng: random.Random) -> None:
    atoms = sorted(f.atoms()) or ["a"]
    nba, ldba = as_automaton(nba_of(f)), to_ldba(f)
    for _ in range(lassos):
        prefix, loop = random_lasso(rng, atoms)
        expected = satisfies(f, prefix, loop)
        assert ldba_accepts(nba, prefix, loop) is expected, (f, prefix, loop, "nba")
        assert ldba_accepts(ldba, prefix, loop) is expected, (f, prefix, loop, "ldba")


@pytest.mark.parametrize("text", FORMULAS)
def test_formulas_with_a_u_under_its_g(text):
    _agree(parse(text), 80, random.Random(text))


def test_random_formulas_under_g_f():
    """Random formulas put under G F and conjoined with another G F: every one has an absorbed
    U-node."""
    rng = random.Random(31)
    for _ in range(60):
        f = ast.And(ast.Globally(ast.Finally(random_formula(rng, 3))),
                    ast.Globally(ast.Finally(random_formula(rng, 2))))
        _agree(f, 15, rng)
