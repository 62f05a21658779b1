"""Graph algorithms of the constructions, on states 0..n-1 given by successor lists.

`sccs` (Tarjan's strongly connected components, sinks first) and `components` (the same with
each state's component and which components have a cycle), `buchi_accepting` and
`generalized_accepting` (the components in which an accepting run can stay), `live_states`
(states that reach one), `reachable`, `bisimulation` (coarsest stable partition) with
`quotient_order` (one representative per block, in BFS order), `Numbering` (the states of a
worklist construction) and `unique_names` (the renaming that makes state names distinct).
`ltl2rm.nba`, `ltl2rm.ldba`, `ltl2rm.dfa`, `ltl2rm.reward_machine` and the writers share them.

Tarjan's algorithm is written out rather than taken from networkx (issue 8, measured): over
the 722 SCC computations of `bench/compile.py`, networkx's `strongly_connected_components`
takes 35 ms against 6 ms here, building its graph included, and importing networkx costs
about 0.15 s, as much as a whole `fspo compile` run. tests/test_graph.py checks these
components, and their sinks-first order, against networkx.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Hashable, Iterable, Sequence
from dataclasses import dataclass
from typing import Generic, TypeVar

T = TypeVar("T", bound=Hashable)

def sccs(succ: list[list[int]]) -> list[list[int]]:
    """Tarjan's strongly connected components (iterative), sinks first (reverse topological):
    the constructions settle every component after the components it reaches."""
    n = len(succ)
    index = [-1] * n
    low = [0] * n
    on = [False] * n
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for s in range(n):
        if index[s] != -1:
            continue
        work = [(s, 0)]
        index[s] = low[s] = counter
        counter += 1
        stack.append(s)
        on[s] = True
        while work:
            v, i = work[-1]
            if i < len(succ[v]):
                work[-1] = (v, i + 1)
                w = succ[v][i]
                if index[w] == -1:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on[w] = True
                    work.append((w, 0))
                elif on[w]:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    u = work[-1][0]
                    low[u] = min(low[u], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on[w] = False
                        comp.append(w)
                        if w == v:
                            break
                    out.append(comp)
    return out


@dataclass(frozen=True)
class Components:
    """The strongly connected components of a graph, sinks first (see `sccs`)."""

    members: list[list[int]]
    of: list[int]  # the component of each state
    cyclic: list[bool]  # whether a component has a cycle: several states or a self-loop


def components(succ: list[list[int]]) -> Components:
    members = sccs(succ)
    of = [0] * len(succ)
    for ci, comp in enumerate(members):
        for v in comp:
            of[v] = ci
    cyclic = [len(comp) > 1 or comp[0] in succ[comp[0]] for comp in members]
    return Components(members, of, cyclic)


def buchi_accepting(parts: Components, accepting: Collection[int]) -> list[bool]:
    """Per component: a cycle through an accepting state (Buchi acceptance can stay there)."""
    return [
        cyclic and any(v in accepting for v in comp)
        for comp, cyclic in zip(parts.members, parts.cyclic, strict=True)
    ]


def generalized_accepting(
    parts: Components, marked_succ: Callable[[int], Iterable[tuple[int, int]]], all_marks: int
) -> list[bool]:
    """Per component: a cycle inside that takes every mark (generalized Buchi acceptance);
    `marked_succ(v)` gives the (target, marks) of v's transitions."""
    out = []
    for ci, comp in enumerate(parts.members):
        seen = 0
        for v in comp:
            for t, m in marked_succ(v):
                if parts.of[t] == ci:
                    seen |= m
        out.append(parts.cyclic[ci] and seen == all_marks)
    return out


def live_states(parts: Components, succ: list[list[int]], good: list[bool]) -> list[bool]:
    """States that reach a component marked in `good` (one flag per component)."""
    live = [False] * len(succ)
    for ci, comp in enumerate(parts.members):  # sinks first: successors are decided before
        if good[ci] or any(live[t] for v in comp for t in succ[v]):
            for v in comp:
                live[v] = True
    return live


def reachable(succ: list[list[int]] | tuple[tuple[int, ...], ...], start: int) -> set[int]:
    """The states reachable from `start`, itself included."""
    seen, todo = {start}, [start]
    while todo:
        for t in succ[todo.pop()]:
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


def bisimulation(
    n: int, initial_block: list[int], signature: Callable[[int, list[int]], Hashable]
) -> list[int]:
    """Coarsest stable refinement of `initial_block`; `signature(q, block)` sees successors.
    Blocks are numbered in the order of their first state."""
    block, count = initial_block, len(set(initial_block))
    while True:
        ids: dict[Hashable, int] = {}
        new = [ids.setdefault((block[q], signature(q, block)), len(ids)) for q in range(n)]
        if len(ids) == count:
            return new
        block, count = new, len(ids)


def bisimulation_up_to_transients(
    n: int,
    initial_block: list[int],
    partner: Callable[[int], int],
    succ: Sequence[Iterable[int]],
    signature: Callable[[int, list[int]], Hashable],
) -> tuple[list[int], list[int]]:
    """`bisimulation`, where a state on no cycle (a transient one) may change its initial
    block to `partner(its block)`, the same but for acceptance: a Buchi run visits it at most
    once, so its acceptance is irrelevant. A transient state takes its partner block where a
    state of that block has its signature, which lets the two merge; repeated until stable.
    (The initial state of a degeneralised G(a -> F b) is the level-0 copy of an accepting
    state with the same moves: this makes the two one state.) Returns the blocks and the
    initial blocks as changed (the block of a merged state is its partner's)."""
    graph = [list(row) for row in succ]
    parts = components(graph)
    transient = [not parts.cyclic[parts.of[q]] for q in range(n)]
    start = list(initial_block)
    while True:
        block = bisimulation(n, start, signature)
        if not any(transient):
            return block, start
        sigs = [signature(q, block) for q in range(n)]
        # partners: the cyclic states, and the transient ones met before (as they now are)
        where = {(start[q], sigs[q]) for q in range(n) if not transient[q]}
        changed = False
        for q in range(n):
            key = (start[q], sigs[q])
            if transient[q] and key not in where and (partner(start[q]), sigs[q]) in where:
                start[q] = partner(start[q])
                transient[q] = False  # moved once: no flipping back
                changed = True
                key = (start[q], sigs[q])
            where.add(key)
        if not changed:
            return block, start


def quotient_order(
    block: list[int], initial: int, succ_states: Callable[[int], Iterable[int]]
) -> list[int]:
    """One representative per block, in BFS order from the initial state."""
    reps, seen = [initial], {block[initial]}
    for q in reps:
        for t in succ_states(q):
            if block[t] not in seen:
                seen.add(block[t])
                reps.append(t)
    return reps


class Numbering(Generic[T]):
    """Numbers for the states of a worklist construction, in the order they are first met:
    `number(state)` gives the state's number, and `items` lists the states met so far."""

    __slots__ = ("_index", "items")

    def __init__(self) -> None:
        self.items: list[T] = []
        self._index: dict[T, int] = {}

    def __call__(self, state: T) -> int:
        got = self._index.get(state)
        if got is None:
            got = self._index[state] = len(self.items)
            self.items.append(state)
        return got


def unique_names(names: list[str]) -> tuple[str, ...]:
    """Append ` #2`, ` #3`, ... to repeated names so that every state has its own name."""
    seen: dict[str, int] = {}
    out = []
    for n in names:
        c = seen.get(n, 0) + 1
        seen[n] = c
        out.append(n if c == 1 else f"{n} #{c}")
    return tuple(out)
