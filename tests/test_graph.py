"""ltl2rm.graph: SCCs, live states and reachability against networkx; partitions by hand."""

from __future__ import annotations

import networkx as nx
from hypothesis import given, settings
from hypothesis import strategies as st

from ltl2rm.graph import (
    Numbering,
    bisimulation,
    bisimulation_up_to_transients,
    buchi_accepting,
    components,
    generalized_accepting,
    live_states,
    quotient_order,
    reachable,
    sccs,
    unique_names,
)


@st.composite
def graphs(draw, max_states: int = 12) -> list[list[int]]:
    """Successor lists over states 0..n-1, self-loops and several components included."""
    n = draw(st.integers(1, max_states))
    return [sorted(draw(st.sets(st.integers(0, n - 1), max_size=3))) for _ in range(n)]


def _digraph(succ: list[list[int]]) -> nx.DiGraph:
    g = nx.DiGraph()
    g.add_nodes_from(range(len(succ)))
    g.add_edges_from((v, t) for v, ts in enumerate(succ) for t in ts)
    return g


@settings(max_examples=300, deadline=None)
@given(graphs())
def test_sccs_are_networkx_components_sinks_first(succ):
    comps = sccs(succ)
    assert {frozenset(c) for c in comps} == {
        frozenset(c) for c in nx.strongly_connected_components(_digraph(succ))
    }
    assert sorted(v for c in comps for v in c) == list(range(len(succ)))
    # sinks first: every edge stays in its component or goes to one listed earlier
    rank = {v: i for i, c in enumerate(comps) for v in c}
    assert all(rank[t] <= rank[v] for v, ts in enumerate(succ) for t in ts)


@settings(max_examples=200, deadline=None)
@given(graphs())
def test_components_know_their_states_and_cycles(succ):
    g = _digraph(succ)
    parts = components(succ)
    for ci, comp in enumerate(parts.members):
        assert all(parts.of[v] == ci for v in comp)
        has_cycle = len(comp) > 1 or g.has_edge(comp[0], comp[0])
        assert parts.cyclic[ci] is has_cycle


@settings(max_examples=200, deadline=None)
@given(graphs(), st.sets(st.integers(0, 11)))
def test_live_states_reach_an_accepting_cycle(succ, accepting):
    g = _digraph(succ)
    accepting = {q for q in accepting if q < len(succ)}
    parts = components(succ)
    live = live_states(parts, succ, buchi_accepting(parts, accepting))
    # independently: q is live iff it reaches an accepting state that lies on a cycle
    on_cycle = {q for q in accepting if any(q in c for c in nx.simple_cycles(g))}
    for q in range(len(succ)):
        assert live[q] is bool(({q} | nx.descendants(g, q)) & on_cycle)
    assert reachable(succ, 0) == {0} | nx.descendants(g, 0)


def test_generalized_acceptance_needs_every_mark_inside_one_component():
    # 0 <-> 1 with mark 1 on 0->1 and mark 2 on 1->0: both marks inside; 2 loops with mark 1
    # only; 3 has mark 3 on its edge to 0 but no cycle of its own.
    marked = {0: [(1, 0b01)], 1: [(0, 0b10)], 2: [(2, 0b01)], 3: [(0, 0b11)]}
    succ = [[t for t, _ in marked[v]] for v in range(4)]
    parts = components(succ)
    good = generalized_accepting(parts, marked.__getitem__, 0b11)
    assert [good[parts.of[v]] for v in range(4)] == [True, True, False, False]


def test_bisimulation_splits_by_successors_and_numbers_blocks_in_order():
    # a chain 0 -> 1 -> 2 -> 3 (3 loops), all in one initial block: each state is its
    # distance to 3, so all four blocks differ; 4 -> 3 behaves like 2.
    succ = [1, 2, 3, 3, 3]
    block = bisimulation(5, [0, 0, 0, 1, 0], lambda q, b: b[succ[q]])
    assert block == [0, 1, 2, 3, 2]
    assert quotient_order(block, 0, lambda q: [succ[q]]) == [0, 1, 2, 3]


def test_a_transient_state_takes_its_partners_acceptance_to_merge():
    # 0 (rejecting, on no cycle) moves like 1 (accepting, a self-loop) and merges with it;
    # 2 (rejecting, transient) moves to 0 and 3, unlike anyone: it keeps its block; 3 and 4 are
    # rejecting and accepting on a shared cycle (as G F a's two levels): cyclic, so both stay;
    # 5 (transient) moves like 4 and takes its acceptance.
    succ = [[1], [1], [0, 3], [4], [3], [3]]
    accepting = [0, 1, 0, 0, 1, 0]

    def sig(q, b):
        return tuple(b[t] for t in succ[q])

    assert len(set(bisimulation(6, accepting, sig))) == 6
    block, start = bisimulation_up_to_transients(6, accepting, lambda x: 1 - x, succ, sig)
    assert block[0] == block[1] and block[5] == block[4]
    assert len(set(block)) == 4
    assert start == [1, 1, 0, 0, 1, 1]


def test_numbering_and_unique_names():
    number: Numbering[str] = Numbering()
    assert [number(s) for s in ("a", "b", "a", "c")] == [0, 1, 0, 2]
    assert number.items == ["a", "b", "c"]
    assert unique_names(["F a", "G b", "F a", "F a"]) == ("F a", "G b", "F a #2", "F a #3")
