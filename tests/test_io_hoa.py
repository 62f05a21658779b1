"""HOA output: well-formed v1 documents that, read back, accept the same lasso words."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltl2rm.automata import DFA, LDBA, Edge, Status, letter_of
from ltl2rm.io_hoa import dfa_to_hoa, label_to_guard, ldba_to_hoa, parse_hoa
from tests.strategies import dfas, formulas, ldbas


def _accepts(initial, successors, epsilon, accepting, word_letters, loop_start) -> bool:
    """Buchi acceptance of the lasso on the product (state, position), epsilon-moves included.

    Accepted iff some accepting product node is reachable from the start and lies on a cycle.
    """
    n = len(word_letters)

    def nexts(node):
        q, i = node
        j = i + 1 if i + 1 < n else loop_start
        out = {(t, j) for t in successors(q, word_letters[i])}
        out |= {(d, i) for d in epsilon(q)}
        return out

    def reach(starts):
        seen, todo = set(), list(starts)
        while todo:
            v = todo.pop()
            if v not in seen:
                seen.add(v)
                todo.extend(nexts(v))
        return seen

    reachable = reach({(q, 0) for q in initial})
    return any(node[0] in accepting and node in reach(nexts(node)) for node in reachable)


def _ldba_accepts(a: LDBA, letters, loop_start) -> bool:
    return _accepts(
        [a.initial], a.successors, a.epsilon_successors, a.accepting, letters, loop_start
    )


def _hoa_accepts(h, letters, loop_start) -> bool:
    return _accepts(h.initial, h.successors, lambda q: (), h.accepting, letters, loop_start)


def _dfa_accepts(d: DFA, letters, loop_start) -> bool:
    return _accepts(
        [d.initial], lambda q, x: {d.delta[q][x]}, lambda q: (), d.accepting, letters, loop_start
    )


def _words(n_atoms: int):
    k = 1 << n_atoms
    return st.tuples(
        st.lists(st.integers(0, k - 1), max_size=3),
        st.lists(st.integers(0, k - 1), min_size=1, max_size=3),
    ).map(lambda pl: (tuple(pl[0]) + tuple(pl[1]), len(pl[0])))


def _check_semi_deterministic(h) -> None:
    """Every state reachable from an accepting state has pairwise disjoint guards."""
    succ: dict[int, set[int]] = {}
    for e in h.edges:
        succ.setdefault(e.source, set()).add(e.target)
    seen, todo = set(), list(h.accepting)
    while todo:
        q = todo.pop()
        if q not in seen:
            seen.add(q)
            todo.extend(succ.get(q, ()))
    for q in seen:
        union = 0
        for e in h.edges:
            if e.source == q:
                assert not union & e.guard, f"state {q} is not deterministic"
                union |= e.guard


@settings(max_examples=150, deadline=None)
@given(ldbas(), st.data())
def test_random_ldba_round_trip_accepts_the_same_lassos(a, data) -> None:
    text = ldba_to_hoa(a)
    h = parse_hoa(text)
    assert h.atoms == a.atoms and h.states == a.states and h.initial == (a.initial,)
    assert (h.acc_name, h.acceptance) == ("Buchi", "1 Inf(0)")
    assert "semi-deterministic" in h.properties
    _check_semi_deterministic(h)
    deterministic = all(
        not (e1.guard & e2.guard) for e1 in h.edges for e2 in h.edges
        if e1.source == e2.source and e1 != e2
    )
    assert ("deterministic" in h.properties) == deterministic
    assert (any(k == "comment" for k, _ in h.headers)) == bool(a.epsilon)
    for _ in range(8):
        letters, loop_start = data.draw(_words(len(a.atoms)))
        assert _hoa_accepts(h, letters, loop_start) == _ldba_accepts(a, letters, loop_start)


@settings(max_examples=150, deadline=None)
@given(dfas(), st.data())
def test_random_dfa_round_trip_accepts_the_same_lassos(d, data) -> None:
    h = parse_hoa(dfa_to_hoa(d))
    assert {"deterministic", "complete", "state-acc"} <= h.properties
    assert h.accepting == d.accepting and h.initial == (d.initial,)
    for _ in range(8):
        letters, loop_start = data.draw(_words(len(d.atoms)))
        assert _hoa_accepts(h, letters, loop_start) == _dfa_accepts(d, letters, loop_start)


def test_fga_document_by_hand() -> None:
    # F G a: wait in 0 on anything, guess (epsilon) into 1 which must see a forever.
    a = LDBA(
        atoms=("a",), states=("F G a", "G a"), initial=0,
        edges=(Edge(0, 0, 0b11), Edge(1, 1, 0b10)), epsilon=((0, 1),),
        accepting=frozenset({1}), accepting_component=frozenset({1}), formula="F G a",
    )
    text = ldba_to_hoa(a)
    lines = text.splitlines()
    assert lines[0] == "HOA: v1"
    assert 'name: "F G a"' in lines
    assert "States: 2" in lines and "Start: 0" in lines
    assert 'AP: 1 "a"' in lines
    assert "acc-name: Buchi" in lines and "Acceptance: 1 Inf(0)" in lines
    assert any(s.startswith('comment: "LDBA with 1 epsilon-move(s) eliminated') for s in lines)
    body = lines[lines.index("--BODY--") + 1 : lines.index("--END--")]
    # State 0 keeps its self-loop and gains the a-edge of its epsilon-successor.
    assert body == ['State: 0 "F G a"', "[t] 0", "[0] 1", 'State: 1 "G a" {0}', "[0] 1"]
    props = next(line for line in lines if line.startswith("properties:")).split()[1:]
    assert "semi-deterministic" in props and "deterministic" not in props
    assert "complete" not in props  # state 1 has no move on !a


def test_weak_dfa_document() -> None:
    # G a: state 0 loops on a (accepting), falls into the rejecting sink 1 on !a.
    d = DFA(
        atoms=("a",), states=("G a", "false"), initial=0, delta=((1, 0), (1, 1)),
        accepting=frozenset({0}), status=(Status.OPEN, Status.VIOLATED), formula="G a",
    )
    text = dfa_to_hoa(d)
    assert "properties: trans-labels explicit-labels state-acc deterministic complete weak" in text
    assert 'State: 0 "G a" {0}\n[0] 0\n[!0] 1\nState: 1 "false"\n[t] 1\n' in text
    # Not weak once an accepting and a rejecting state share a cycle.
    d2 = DFA(
        atoms=("a",), states=("p", "q"), initial=0, delta=((1, 1), (0, 0)),
        accepting=frozenset({0}), status=(Status.OPEN, Status.OPEN),
    )
    assert "weak" not in dfa_to_hoa(d2).split("properties:")[1].split("\n")[0]


def test_names_with_quotes_and_backslashes_survive() -> None:
    d = DFA(
        atoms=("door open",), states=('say "hi"', "back\\slash"), initial=0,
        delta=((0, 1), (1, 1)), accepting=frozenset({1}), status=(Status.OPEN, Status.DONE),
        formula='F "door open"',
    )
    h = parse_hoa(dfa_to_hoa(d))
    assert h.states == d.states and h.name == 'F "door open"' and h.atoms == ("door open",)


@pytest.mark.parametrize(
    ("label", "n", "guard"),
    [("[t]", 1, 0b11), ("[f]", 2, 0), ("[0&!1]", 2, 0b0010), ("[!0 | 1]", 2, 0b1101),
     ("[!(0 | 1)]", 2, 0b0001), ("[0 & 1 | !0 & !1]", 2, 0b1001)],
)
def test_label_to_guard(label: str, n: int, guard: int) -> None:
    assert label_to_guard(label, n) == guard


def test_reader_rejects_garbage() -> None:
    with pytest.raises(ValueError, match="HOA: the document must start"):
        parse_hoa("HOB: v1\n")
    with pytest.raises(ValueError, match="names atom 3"):
        label_to_guard("[3]", 2)


@settings(max_examples=25, deadline=None)
@given(formulas(("a", "b"), max_leaves=5), st.data())
def test_constructed_ldbas_round_trip(f, data) -> None:
    ltl2rm = pytest.importorskip("ltl2rm")
    a = ltl2rm.to_ldba(f)
    h = parse_hoa(ldba_to_hoa(a))
    _check_semi_deterministic(h)
    for _ in range(6):
        letters, loop_start = data.draw(_words(len(a.atoms)))
        assert _hoa_accepts(h, letters, loop_start) == _ldba_accepts(a, letters, loop_start)


def test_constructed_dfa_of_paper_case_2() -> None:
    ltl2rm = pytest.importorskip("ltl2rm")
    d = ltl2rm.to_dfa("(!g U y) & (!y U b) & F b")
    h = parse_hoa(dfa_to_hoa(d))
    assert "weak" in h.properties
    word = [letter_of(d.atoms, s) for s in ({"b"}, set(), {"y"}, {"g"})]
    # b, then y, then g: accepted; the loop on {g} stays in the accepting part.
    assert _hoa_accepts(h, word, 3) and _dfa_accepts(d, word, 3)
    bad = [letter_of(d.atoms, s) for s in ({"y"}, {"b"})]
    assert not _hoa_accepts(h, bad, 1)
