"""nnf and simplify keep the models of a formula, checked on random lasso words.

The evaluator below is written for this file only (independent of ltl2rm.semantics): it
labels each position of the lasso `prefix . loop^omega` (a finite graph in which every
position has one successor) with the subformulas true there, computing U and M as least
and R and W as greatest fixpoints of their one-step unfoldings.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltl2rm import ast
from ltl2rm.parser import parse
from ltl2rm.simplify import is_nnf, nnf, simplify
from tests.strategies import formulas, lassos


def _positions(prefix, loop, f) -> frozenset[int]:
    word = tuple(prefix) + tuple(loop)
    n = len(word)
    succ = [i + 1 if i + 1 < n else len(prefix) for i in range(n)]
    everything = frozenset(range(n))

    def pre(z: frozenset[int]) -> frozenset[int]:
        return frozenset(i for i in range(n) if succ[i] in z)

    def lfp(step) -> frozenset[int]:
        z: frozenset[int] = frozenset()
        while (nz := step(z)) != z:
            z = nz
        return z

    def gfp(step) -> frozenset[int]:
        z = everything
        while (nz := step(z)) != z:
            z = nz
        return z

    def sat(g) -> frozenset[int]:
        match g:
            case ast.Const(value):
                return everything if value else frozenset()
            case ast.Atom(name):
                return frozenset(i for i in range(n) if name in word[i])
            case ast.Not(x):
                return everything - sat(x)
            case ast.Next(x):
                return pre(sat(x))
            case ast.Finally(x):
                sx = sat(x)
                return lfp(lambda z: sx | pre(z))
            case ast.Globally(x):
                sx = sat(x)
                return gfp(lambda z: sx & pre(z))
            case ast.And(x, y):
                return sat(x) & sat(y)
            case ast.Or(x, y):
                return sat(x) | sat(y)
            case ast.Implies(x, y):
                return (everything - sat(x)) | sat(y)
            case ast.Equiv(x, y):
                return everything - (sat(x) ^ sat(y))
            case ast.Xor(x, y):
                return sat(x) ^ sat(y)
            case ast.Until(x, y):
                sx, sy = sat(x), sat(y)
                return lfp(lambda z: sy | (sx & pre(z)))
            case ast.WeakUntil(x, y):
                sx, sy = sat(x), sat(y)
                return gfp(lambda z: sy | (sx & pre(z)))
            case ast.Release(x, y):
                sx, sy = sat(x), sat(y)
                return gfp(lambda z: sy & (sx | pre(z)))
            case ast.StrongRelease(x, y):
                sx, sy = sat(x), sat(y)
                return lfp(lambda z: sy & (sx | pre(z)))
        raise TypeError(g)

    return sat(f)


def holds(f, prefix, loop) -> bool:
    return 0 in _positions(prefix, loop, f)


def test_evaluator_on_hand_computed_words() -> None:
    a, b = frozenset({"a"}), frozenset({"b"})
    none = frozenset()
    assert holds(parse("a U b"), (a, a, b), (none,))
    assert not holds(parse("a U b"), (a, none, b), (none,))
    assert not holds(parse("a U b"), (), (a,))
    assert holds(parse("a W b"), (), (a,))
    assert holds(parse("G F a"), (none,), (none, a))
    assert not holds(parse("F G a"), (a,), (none, a))
    assert holds(parse("X X b"), (a, a, b), (none,))
    assert holds(parse("b R a"), (), (a,))
    assert not holds(parse("b M a"), (), (a,))
    assert holds(parse("b M a"), (a, a | b), (none,))


@settings(max_examples=300, deadline=None)
@given(formulas(), st.lists(lassos(), min_size=6, max_size=6))
def test_nnf_is_equivalent_and_in_normal_form(f, words) -> None:
    g = nnf(f)
    assert is_nnf(g)
    for prefix, loop in words:
        assert holds(f, prefix, loop) == holds(g, prefix, loop), (str(f), str(g), prefix, loop)


@settings(max_examples=300, deadline=None)
@given(formulas(max_leaves=10), st.lists(lassos(), min_size=6, max_size=6))
def test_simplify_is_equivalent_and_never_grows(f, words) -> None:
    g = simplify(f)
    assert g.size() <= f.size()
    assert simplify(g) == g  # a fixed point
    for prefix, loop in words:
        assert holds(f, prefix, loop) == holds(g, prefix, loop), (str(f), str(g), prefix, loop)


# Each rewrite on its own: the rule's left side, the expected right side. The lasso check in
# test_each_rule_is_sound runs the evaluator on every lasso over {a, b} up to a size.
RULES = [
    ("!true", "false"),
    ("!!a", "a"),
    ("a & a", "a"),
    ("a | a", "a"),
    ("a & !a", "false"),
    ("a | !a", "true"),
    ("a & true", "a"),
    ("a & false", "false"),
    ("a | false", "a"),
    ("a | true", "true"),
    ("a -> a", "true"),
    ("a -> false", "!a"),
    ("true -> a", "a"),
    ("a <-> true", "a"),
    ("a <-> false", "!a"),
    ("a xor true", "!a"),
    ("a xor a", "false"),
    ("X true", "true"),
    ("X false", "false"),
    ("F F a", "F a"),
    ("G G a", "G a"),
    ("F G F a", "G F a"),
    ("G F G a", "F G a"),
    ("F true", "true"),
    ("G false", "false"),
    ("true U a", "F a"),
    ("false U a", "a"),
    ("a U a", "a"),
    ("a U true", "true"),
    ("a U false", "false"),
    ("false R a", "G a"),
    ("true R a", "a"),
    ("a R a", "a"),
    ("a R false", "false"),
    ("a W false", "G a"),
    ("false W a", "a"),
    ("true W a", "true"),
    ("a M true", "F a"),
    ("true M a", "a"),
    ("false M a", "false"),
    ("a M a", "a"),
    ("F(a U b)", "F b"),
    ("G(a R b)", "G b"),
    ("a U (a U b)", "a U b"),
    ("(a U b) U b", "a U b"),
    ("a & (a | b)", "a"),
    ("(b | a) & a", "a"),
    ("a | (b & a)", "a"),
    ("F a | F b", "F(a | b)"),
    ("G a & G b", "G(a & b)"),
    ("X a & X b", "X(a & b)"),
    ("X a | X b", "X(a | b)"),
    ("G F a | G F b", "G F(a | b)"),
    ("F G a & F G b", "F G(a & b)"),
    ("(a U b) & (!a U b)", "b"),  # (a & !a) U b = false U b
    ("(a U b) | (a U !b)", "true"),  # a U (b | !b) = a U true
    ("(a U !b) & (b U !b)", "(a & b) U !b"),
    ("(b U a) | (b U X a)", "b U (a | X a)"),
]


def _all_lassos(max_prefix: int = 2, max_loop: int = 3):
    import itertools

    letters = [frozenset(), frozenset({"a"}), frozenset({"b"}), frozenset({"a", "b"})]
    for p in range(max_prefix + 1):
        for lo in range(1, max_loop + 1):
            for word in itertools.product(letters, repeat=p + lo):
                yield word[:p], word[p:]


_LASSOS = list(_all_lassos())


@pytest.mark.parametrize(("lhs", "rhs"), RULES)
def test_each_rule_rewrites_and_is_sound(lhs: str, rhs: str) -> None:
    f, g = parse(lhs), parse(rhs)
    assert simplify(f) == g
    for prefix, loop in _LASSOS:
        assert holds(f, prefix, loop) == holds(g, prefix, loop), (lhs, prefix, loop)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("!(a U b)", "!a R !b"),
        ("!(a W b)", "!a M !b"),
        ("!(a R b)", "!a U !b"),
        ("!(a M b)", "!a W !b"),
        ("!X a", "X !a"),
        ("!F a", "G !a"),
        ("!G a", "F !a"),
        ("a -> b", "!a | b"),
        ("!(a -> b)", "a & !b"),
        ("a <-> b", "(a & b) | (!a & !b)"),
        ("a xor b", "(a & !b) | (!a & b)"),
        ("!!a", "a"),
        ("!true", "false"),
        ("G(a -> F b)", "G(!a | F b)"),
    ],
)
def test_nnf_dualities(text: str, expected: str) -> None:
    assert nnf(parse(text)) == parse(expected)
