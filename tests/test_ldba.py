"""LTL -> LDBA (ltl2rm.ldba): shape, determinism, names and acceptance on known words."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import ldba_accepts, satisfies
from strategies import formulas, lassos

from ltl2rm import LDBA, parse, to_ldba
from ltl2rm.automata import all_letters_guard
from ltl2rm.nba import degeneralize, nba_of, reduce_nba, tgba_of
from ltl2rm.ldba import semi_determinize, semi_determinize_tgba

A = frozenset({"a"})
B = frozenset({"b"})
NONE: frozenset[str] = frozenset()


def check_shape(ldba: LDBA) -> None:
    """Definition 3.1, checked again here, independently of LDBA.__post_init__."""
    comp = ldba.accepting_component
    for q in comp:
        union = 0
        for e in ldba.edges:
            if e.source == q:
                assert e.target in comp
                assert not union & e.guard, "accepting component must be deterministic"
                union |= e.guard
    for s, d in ldba.epsilon:
        assert s not in comp and d in comp
    assert ldba.accepting <= comp
    assert len(set(ldba.states)) == len(ldba.states), "state names must be distinct"


def test_accepts_a_string_and_validates():
    ldba = to_ldba("G F a")
    check_shape(ldba)
    assert ldba.atoms == ("a",)
    assert ldba.formula == "G F a"


def test_g_f_a_is_deterministic_and_accepts_exactly_infinitely_many_a():
    ldba = to_ldba("G F a")
    assert ldba.is_deterministic
    assert ldba_accepts(ldba, (), (A, NONE))
    assert not ldba_accepts(ldba, (A, A, A), (NONE,))


@pytest.mark.parametrize(
    ("text", "states"),
    [
        # one TGBA state with F a's mark on the a-loop, degeneralised: levels 0 and 1
        ("G F a", 2),
        # one TGBA state with two marks: levels 0, 1, 2
        ("G F a & G F b", 3),
        # waiting for b after an a, or not: Spot's two (the initial level-0 copy of the
        # accepting state is transient, so its acceptance is free and the two merge)
        ("G(a -> F b)", 2),
    ],
)
def test_recurrence_formulas_are_small_deterministic_automata(text, states):
    ldba = to_ldba(text)
    assert ldba.is_deterministic
    assert len(ldba.states) == states


def test_f_g_a_needs_an_epsilon_move():
    # F G a has no deterministic Buchi automaton. The NBA is deterministic inside the SCC of
    # G a, so the jump goes to a plain copy of that state: {F G a} -> {F G a, G a} -eps-> G a.
    ldba = to_ldba("F G a")
    check_shape(ldba)
    assert ldba.states == ("{F G a}", "{F G a, G a}", "G a")
    assert ldba.epsilon == ((1, 2),)
    assert ldba.accepting == ldba.accepting_component == frozenset({2})
    assert ldba_accepts(ldba, (NONE, NONE), (A,))
    assert not ldba_accepts(ldba, (A,), (A, NONE))


def test_obligation_formula_gets_the_minimal_weak_automaton():
    # (!y U b) & F b: wait in q0, b finishes, y first violates (the sink is dropped).
    ldba = to_ldba("((!y) U b) & F b")
    assert ldba.is_deterministic and not ldba.epsilon
    assert ldba.states == ("!y U b", "true")
    assert ldba.accepting == frozenset({1})
    y_b = [e for e in ldba.edges if e.source == 0 and e.target == 0]
    # self-loop of q0 exactly on the letters without b and without y: {} (letter 0)
    assert [e.guard for e in y_b] == [0b0001]


def test_unsatisfiable_formula_gives_an_automaton_without_accepting_states():
    ldba = to_ldba("G a & F !a")
    check_shape(ldba)
    assert not ldba.accepting
    assert not ldba_accepts(ldba, (), (A,))


def test_valid_formula_accepts_every_word():
    ldba = to_ldba("G F a | F G !a")
    assert ldba_accepts(ldba, (), (A, NONE))
    assert ldba_accepts(ldba, (A,), (NONE,))


def test_true_and_false():
    t, f = to_ldba("true"), to_ldba("false")
    assert t.accepting and t.atoms == ()
    assert all(e.guard == all_letters_guard(()) for e in t.edges)
    assert not f.accepting


def test_generalized_breakpoint_names_levels():
    # two marks (F a and F b under G): level suffixes [0] / [1] on the breakpoint states
    ldba = semi_determinize_tgba(tgba_of(parse("G F a & G F b")))
    check_shape(ldba)
    assert ldba.epsilon
    names = [ldba.states[q] for q in ldba.accepting_component]
    assert any(n.endswith("[0]") for n in names) and any(n.endswith("[1]") for n in names)
    assert all(ldba.states[q].endswith("[1]") for q in ldba.accepting)
    both = frozenset({"a", "b"})
    assert ldba_accepts(ldba, (), (A, B))
    assert ldba_accepts(ldba, (), (both,))
    assert not ldba_accepts(ldba, (B,), (A,))


def test_semi_determinize_names_and_shape():
    # G F (a & X F b): the NBA is nondeterministic inside its accepting SCC -> breakpoints
    # (without the suspension rewrites of issue 13, which make it G F a & G F b, and without
    # the simulation reduction, which makes that SCC deterministic)
    plain = reduce_nba(degeneralize(tgba_of(parse("G F (a & X F b)"), suspension=False)))
    assert not plain.is_deterministic
    ldba = semi_determinize(plain)
    check_shape(ldba)
    assert ldba.epsilon
    init = [ldba.states[q] for q in range(len(ldba.states)) if q not in ldba.accepting_component]
    assert all(n.startswith("{") and n.endswith("}") for n in init)
    pairs = [ldba.states[q] for q in ldba.accepting_component if ldba.states[q].startswith("({")]
    assert pairs and all(" | " in n for n in pairs)
    assert all(ldba.states[q].startswith("({") for q in ldba.accepting)
    ab = (A, B)
    assert ldba_accepts(ldba, (), ab)
    assert not ldba_accepts(ldba, (A,), (B,))


@pytest.mark.parametrize(
    ("text", "prefix", "loop", "expected"),
    [
        ("a U b", (A, A), (B,), True),
        ("a U b", (A, NONE), (B,), False),
        ("a W b", (), (A,), True),
        ("a M b", (B,), (frozenset({"a", "b"}),), True),
        ("a M b", (), (B,), False),
        ("a R b", (), (B,), True),
        ("X X a", (NONE, NONE), (A,), True),
        ("X X a", (NONE,), (A, NONE), False),
        ("(a <-> X b) xor a", (A, B), (NONE,), False),
    ],
)
def test_known_words(text, prefix, loop, expected):
    f = parse(text)
    assert satisfies(f, prefix, loop) is expected  # the oracle agrees with the hand answer
    assert ldba_accepts(to_ldba(f), prefix, loop) is expected
    assert ldba_accepts(semi_determinize(nba_of(f)), prefix, loop) is expected
    assert ldba_accepts(semi_determinize_tgba(tgba_of(f)), prefix, loop) is expected


@settings(max_examples=150, deadline=None)
@given(
    formulas(("a", "b", "door open"), max_leaves=8),
    st.lists(lassos(("a", "b", "door open")), min_size=1, max_size=6),
)
def test_random_formulas_against_the_oracle(f, words):
    ldba = to_ldba(f)
    check_shape(ldba)
    semi = semi_determinize(nba_of(f))
    gen = semi_determinize_tgba(tgba_of(f))
    check_shape(semi)
    check_shape(gen)
    for prefix, loop in words:
        expected = satisfies(f, prefix, loop)
        assert ldba_accepts(ldba, prefix, loop) is expected
        assert ldba_accepts(semi, prefix, loop) is expected
        assert ldba_accepts(gen, prefix, loop) is expected
