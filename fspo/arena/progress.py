"""What a task's automaton says about progress in its arena: per automaton state, how many moves
are left to the goal, which label sets make progress, where they lead, what to keep out of.

Built once per env (the distance to go, the shaping's stage part and the planner read it) and
by the task loader (whether the arena can achieve the task at all), over the label sets that
some point of the arena produces (`arena_label_sets`: when regions a and b do not overlap, no
step reads `a & b`). It reads the automata only through their stepping methods,
`RewardMachine.step(q, labels)`, `LDBA.step(q, labels)` and `LDBA.epsilon_successors(q)`.

The goal (issue 9):
  reward machine  reach an accepting state (done or accepted). `stages` is the RM's own
                  `distance` (progress stages left) and `targets` its progress edges
                  (`fspo.arena.distance_to_go.progress_targets`), as before the LDBA existed.
  LDBA            visit an accepting state again and again (Buchi). A state's `stages` is the
                  least number of state-changing moves up to the next *visit* of a recurrent
                  accepting state (one that lies on a cycle the arena's label sets can run: an
                  accepting state visited once and never again does not satisfy the formula),
                  an epsilon-move costing nothing (the agent takes it at will). A self-loop
                  into an accepting state is a visit (staying in `a` visits `G F a`'s accepting
                  state at every step); other self-loops are no progress. `targets` are the
                  label sets of the moves that lower `stages` or visit, and those of an
                  epsilon-successor that is as close (each such leg starts with that
                  epsilon-move, `via`). A visit ends the way (`after` None): the next way
                  starts from the visited state.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from ltl2rm.automata import LDBA, RewardMachine
from ltl2rm.graph import buchi_accepting, components, live_states, reachable

LabelSet = frozenset[str]


@dataclass(frozen=True)
class Progress:
    """Per automaton state q (index q; an LDBA's rejecting sink is the last, n):

    `stages[q]`   moves left to the goal (None: it cannot be reached from q in this arena)
    `targets[q]`  the label sets of q's progress legs, in a fixed order
    `via[q]`      per leg, the epsilon-successor it starts with (None: no epsilon-move)
    `after[q]`    per leg, the state it leads to (None: the leg is an accepting visit)
    `avoid[q]`    regions whose label alone violates the task from q (the planner's no-go)
    `moves[q]`    the state each of the arena's label sets leads to (None: the rejecting sink)
    `accepting`   the states where the goal is met (the potential is 0 there for an LDBA)
    `achievable`  whether the goal can be reached from the initial state in this arena
    """

    stages: tuple[int | None, ...]
    targets: tuple[tuple[LabelSet, ...], ...]
    via: tuple[tuple[int | None, ...], ...]
    after: tuple[tuple[int | None, ...], ...]
    avoid: tuple[tuple[str, ...], ...]
    moves: tuple[dict[LabelSet, int | None], ...]
    accepting: frozenset[int]
    achievable: bool


def arena_label_sets(geometry: Any, atoms: Iterable[str]) -> tuple[LabelSet, ...]:
    """The label sets over `atoms` that some point of the arena has, by size, then names."""
    keep = frozenset(atoms)
    found = {labels & keep for labels in geometry.realisable_letters()}
    return tuple(sorted(found, key=lambda s: (len(s), sorted(s))))


def dead_states(progress: Progress) -> frozenset[int]:
    """An LDBA's states (its rejecting sink, the last, apart) from which no accepting visit of
    a recurrent state can be reached in this arena; none where the goal is not achievable at
    all (the loader's error, not a cut)."""
    if not progress.achievable:
        return frozenset()
    return frozenset(q for q, s in enumerate(progress.stages[:-1]) if s is None)


def rm_progress(rm: RewardMachine, letters: Sequence[int], label_sets: Sequence[LabelSet],
                names: Sequence[str]) -> Progress:
    """The reward machine's progress: its distances and progress edges over the arena's
    `letters` (the same label sets as bitmasks, which `progress_targets` and the RM's value
    iteration read; kept so that the reward-machine envs stay bitwise as they were)."""
    from fspo.arena.distance_to_go import progress_targets

    targets = progress_targets(rm, letters)
    n = rm.num_states
    moves: tuple[dict[LabelSet, int | None], ...] = tuple(
        {ls: rm.step(q, ls)[0] for ls in label_sets} for q in range(n))
    succ = [sorted({t for t in row.values() if t is not None}) for row in moves]
    return Progress(
        stages=rm.distance,
        targets=targets,
        via=tuple(tuple(None for _ in ts) for ts in targets),
        after=tuple(tuple(rm.step(q, ls)[0] for ls in ts) for q, ts in enumerate(targets)),
        avoid=tuple(tuple(a for a in names if rm.step(q, {a})[3]) for q in range(n)),
        moves=moves,
        accepting=rm.accepting,
        achievable=bool(reachable(succ, rm.initial) & rm.accepting),
    )


def ldba_progress(ldba: LDBA, label_sets: Sequence[LabelSet], names: Sequence[str]) -> Progress:
    """The LDBA's progress toward its next accepting visit (module docstring)."""
    n = len(ldba.states)
    moves = tuple({ls: ldba.step(q, ls) for ls in label_sets} for q in range(n))
    eps = [sorted(ldba.epsilon_successors(q)) for q in range(n)]
    succ = [sorted({t for t in moves[q].values() if t is not None} | set(eps[q]))
            for q in range(n)]
    parts = components(succ)
    good = buchi_accepting(parts, ldba.accepting)
    live = live_states(parts, succ, good)
    recurrent = frozenset(q for q in ldba.accepting if good[parts.of[q]])
    stages = _stages_to_visit(moves, eps, recurrent, live)
    targets: list[tuple[LabelSet, ...]] = []
    via: list[tuple[int | None, ...]] = []
    after: list[tuple[int | None, ...]] = []
    own = [_own_legs(q, moves[q], recurrent, stages) for q in range(n)]
    for q in range(n):
        legs: list[tuple[LabelSet, int | None, int | None]] = [(ls, None, t) for ls, t in own[q]]
        for e in eps[q]:  # an epsilon-successor as close as q: its legs, after the move
            if stages[e] is not None and stages[e] == stages[q]:
                legs += [(ls, e, t) for ls, t in own[e]]
        targets.append(tuple(ls for ls, _, _ in legs))
        via.append(tuple(v for _, v, _ in legs))
        after.append(tuple(t for _, _, t in legs))
    # the rejecting sink, state n of the product (`fspo.arena.ldba_wrapper`): nothing to do
    return Progress(
        stages=(*stages, None),
        targets=(*targets, ()),
        via=(*via, ()),
        after=(*after, ()),
        avoid=(*(tuple(a for a in names if ldba.step(q, {a}) is None) for q in range(n)), ()),
        moves=(*moves, dict.fromkeys(label_sets)),
        accepting=recurrent,
        achievable=stages[ldba.initial] is not None,
    )


def _stages_to_visit(moves: Sequence[dict[LabelSet, int | None]], eps: Sequence[list[int]],
                     recurrent: frozenset[int], live: Sequence[bool]) -> tuple[int | None, ...]:
    """Least state-changing moves to the next visit of a recurrent accepting state, through
    live states; epsilon-moves cost 0 (Bellman-Ford: a shortest way has at most n moves)."""
    n = len(moves)
    far = n + 2  # more moves than any shortest way has: not reachable
    stages = [far] * n
    for _ in range(n + 1):
        changed = False
        for q in range(n):
            best = stages[q]
            for t in moves[q].values():
                if t is not None and live[t]:
                    if t in recurrent:
                        best = min(best, 1)
                    elif t != q:
                        best = min(best, 1 + stages[t])
            for e in eps[q]:
                best = min(best, stages[e])
            if best < stages[q]:
                stages[q], changed = best, True
        if not changed:
            break
    return tuple(None if s >= far else s for s in stages)


def _own_legs(q: int, row: dict[LabelSet, int | None], recurrent: frozenset[int],
              stages: Sequence[int | None]) -> list[tuple[LabelSet, int | None]]:
    """q's letter-moves that visit a recurrent accepting state (after: None) or lower its
    stages (after: the state they lead to), in the order of the arena's label sets."""
    here = stages[q]
    legs: list[tuple[LabelSet, int | None]] = []
    if here is None:
        return legs
    for ls, t in row.items():
        if t is None:
            continue
        if t in recurrent:
            legs.append((ls, None))
        else:
            there = stages[t]
            if t != q and there is not None and there < here:
                legs.append((ls, t))
    return legs
