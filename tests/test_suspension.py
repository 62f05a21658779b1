"""The suspension rewrites of the Buchi constructions (issue 13, ltl2rm.closure).

Each rule is checked on a formula written for it: the rewritten formula (by hand), and the
LDBA built from it against the lasso oracle on seeded random words; random formulas rich in
F, G and X are checked the same way. The issue's example goes from 108 states to Spot's 5.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from oracle import ldba_accepts, random_lasso, satisfies
from strategies import formulas

from ltl2rm import parse, to_ldba
from ltl2rm.closure import closure_of

RULES = [
    # F(a & s) = F a & s; X s = s for the suspendable s = G F b
    ("F(a & X G F b)", "G F b & F a"),
    # G(a | s) = G a | s
    ("G(a | F G b)", "F G b | G a"),
    # G F(a & e) = G F a & G F e for the eventual e = F b
    ("G F(a & F b)", "G F a & G F b"),
    # F G(a | u) = F G a | F G u for the universal u = G b
    ("F G(a | G b)", "F G a | F G b"),
    # G X a = X G a, F X a = X F a, and X s = s
    ("G F X a", "G F a"),
    ("F X a & G X b", "X F a & X G b"),
    # G distributes over &
    ("G(a & X b)", "G a & X G b"),
    # F e = e, G u = u
    ("F G F a", "G F a"),
    ("G F G a", "F G a"),
    # a U (b | G a) = a W b = b R (a | b), and its dual a R (b & F a) = a M b = b U (a & b)
    # (Spot's simplifier has both; they halve DAC pattern 45's LDBA)
    ("a U (b | G a)", "b R (a | b)"),
    ("a R (b & F a)", "b U (a & b)"),
    ("(a & X c) U (b | G(a & X c))", "b R ((a & X c) | b)"),
]


@pytest.mark.parametrize(("text", "rewritten"), RULES)
def test_each_rule_rewrites_as_written_and_keeps_the_language(text, rewritten) -> None:
    closure, root = closure_of(parse(text), suspension=True)
    assert closure.name(root) == rewritten
    plain, plain_root = closure_of(parse(text))
    assert plain.name(plain_root) != rewritten or text == rewritten
    f = parse(text)
    ldba = to_ldba(f)
    rng = random.Random(text)
    for _ in range(150):
        prefix, loop = random_lasso(rng, sorted(f.atoms()))
        assert ldba_accepts(ldba, prefix, loop) is satisfies(f, prefix, loop), (prefix, loop)


@pytest.mark.parametrize(
    ("text", "eventual", "universal"),
    [
        ("F a", True, False),
        ("G a", False, True),
        ("G F a", True, True),
        ("F G a", True, True),
        ("a U F b", True, False),
        ("a R G b", False, True),
        ("X F a & F b", True, False),
        ("a", False, False),
        ("a U b", False, False),
    ],
)
def test_eventual_and_universal_formulas(text, eventual, universal) -> None:
    closure, root = closure_of(parse(text))
    assert closure.eventual(root) is eventual
    assert closure.universal(root) is universal


def test_the_issues_chain_of_eventualities_is_spots_size() -> None:
    # issue 13: 108 LDBA states before, 5 for Spot's ltl2tgba -D
    ldba = to_ldba("G(p0 & X F(p1 & X F(p2 & X F(p3 & X F p4))))")
    assert len(ldba.states) == 5 and ldba.is_deterministic


@settings(max_examples=150, deadline=None)
@given(formulas(("a", "b", "c"), max_leaves=8))
def test_rewritten_ldbas_accept_exactly_the_models(f) -> None:
    ldba = to_ldba(f)
    rng = random.Random(str(f))
    for _ in range(12):
        prefix, loop = random_lasso(rng, ["a", "b", "c"])
        assert ldba_accepts(ldba, prefix, loop) is satisfies(f, prefix, loop), (prefix, loop)


def test_implications_between_eventualities_and_invariants():
    """The rules `TGBA.implied` and the pruned breakpoint DBA rest on, by hand: F(b & X F c)
    -> F c (x U y -> F z when y -> F z; X x -> F z when x -> F z), G a -> X G a, G(a & b) ->
    b R a; and not the converses."""
    closure, _ = closure_of(parse("a & b & c"), suspension=True)

    def node(text):
        return closure.add(parse(text))

    assert closure.implies(node("F(b & X F c)"), node("F c"))
    assert not closure.implies(node("F c"), node("F(b & X F c)"))
    assert closure.implies(node("X F c"), node("F c"))
    assert not closure.implies(node("F c"), node("X F c"))
    assert closure.implies(node("G a"), node("X G a"))
    assert closure.implies(node("G a"), node("b R a"))
    assert not closure.implies(node("b R a"), node("G a"))
