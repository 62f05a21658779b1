"""Automata as immutable values: the LDBA, the minimal deterministic automaton, the reward machine.

The alphabet is 2^AP over `atoms` (a sorted tuple). A *letter* is an int bitmask: bit i is set
iff `atoms[i]` holds. A *guard* is a Boolean function of the atoms (`ltl2rm.boolean`): a truth
table (an int whose bit `letter` is set iff the edge may be taken on that letter) for at most
`ltl2rm.boolean.SMALL` atoms, a BDD beyond (issue 13), so no automaton holds anything of size
2^|AP|. Guards of one state pair are kept merged (one edge per state pair); `ltl2rm.guards`
writes them as Boolean formulas.

A deterministic automaton's transition table `delta[q]` is a `LetterMap`: the state's moves as
(target, guard) pairs whose guards partition the letters, read as the sequence of its 2^|AP|
targets (`delta[q][letter]`, what the tables were before issue 13) by a compiled decision
diagram, one path per lookup. The reward machine's `reward[q]` is the same with rewards.

The constructors below are the formal definitions (keyword-only fields) and validate
themselves; the algorithms that build them live in `ltl2rm.ldba` (LTL -> NBA -> LDBA),
`ltl2rm.dfa` (minimal deterministic automaton) and `ltl2rm.reward_machine`. Explicit tables
(rows of 2^|AP| targets or rewards, or int guards) are accepted too and read as before.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any, Generic, TypeVar

from ltl2rm.boolean import (
    Booleans,
    Decision,
    Guard,
    alphabet,
    alphabet_of,
    compile_partition,
    convert,
    decide,
    dump,
    from_letters,
    load,
    merge,
)
from ltl2rm.boolean import admits as guard_admits


class AutomatonError(ValueError):
    """An automaton that violates its own definition (raised on construction)."""


class NotObligationError(ValueError):
    """The formula's truth is not decided by finite prefixes: no DFA / reward machine exists."""


class Status(StrEnum):
    """What a state of the deterministic automaton knows about the task.

    `ACCEPTED` (issue 9): the run has entered the accepting part of the weak automaton and
    what is left of the formula is a safety property (`G !hazard` after `F a & G !hazard` saw
    `a`): the task is achieved, only a violation can still happen, on a letter leading to the
    violated state. `DONE` is the special case where nothing can happen any more (`true`).
    """

    DONE = "done"  # every continuation satisfies the formula
    ACCEPTED = "accepted"  # achieved: every continuation that never violates satisfies it
    VIOLATED = "violated"  # no continuation satisfies it
    OPEN = "open"  # some continuations do, some do not


ACHIEVED = frozenset({Status.DONE, Status.ACCEPTED})  # the task's goal: where an episode succeeds

# Beyond this many atoms a LetterMap refuses to list its 2^|AP| entries (a hidden loop of a
# billion letters is a hang, not an answer): read its `pairs` instead.
ENUMERABLE = 16


def letter_of(atoms: tuple[str, ...], labels: Iterable[str]) -> int:
    """The letter (bitmask) in which exactly `labels` hold; labels outside `atoms` are ignored."""
    true = set(labels)
    return sum(1 << i for i, a in enumerate(atoms) if a in true)


def labels_of(atoms: tuple[str, ...], letter: int) -> frozenset[str]:
    return frozenset(a for i, a in enumerate(atoms) if letter >> i & 1)


class LetterIndex:
    """`letter_of` in time linear in the number of true labels, not of atoms (issue 13: a
    step of a reward machine over many regions should not scan the false ones)."""

    __slots__ = ("_bit",)

    def __init__(self, atoms: tuple[str, ...]) -> None:
        self._bit = {a: 1 << i for i, a in enumerate(atoms)}

    def __call__(self, labels: Iterable[str]) -> int:
        bit = self._bit
        return sum(bit.get(a, 0) for a in labels)


V = TypeVar("V")


class LetterMap(Sequence[V], Generic[V]):
    """A function from letters to values (a DFA state's successor, a reward), as guarded pairs.

    `pairs` are (value, guard) with distinct values and non-empty, pairwise disjoint guards
    covering every letter. `m[letter]` walks a decision diagram compiled on first use, so its
    cost is one path through the variables the guards depend on; `len(m)` is the number of
    letters, and iterating lists the value of every letter in order (the explicit row, for
    at most `ENUMERABLE` atoms). Two maps are equal when they map every letter alike, so a map
    also equals the explicit row (a sequence of 2^|AP| values) of the same function.
    """

    __slots__ = ("_decision", "alg", "pairs")

    def __init__(self, pairs: Iterable[tuple[V, Guard]], alg: Booleans) -> None:
        self.alg = alg
        self.pairs: tuple[tuple[V, Guard], ...] = tuple(merge(list(pairs), alg).items())
        self._decision: Decision | None = None

    @classmethod
    def of_row(cls, row: Sequence[V], alg: Booleans) -> LetterMap[V]:
        """The map of an explicit row (one value per letter, 2^n of them)."""
        letters: dict[V, int] = {}
        for letter, value in enumerate(row):
            letters[value] = letters.get(value, 0) | 1 << letter
        return cls(((v, from_letters(x, alg)) for v, x in letters.items()), alg)

    def check(self) -> str | None:
        """Why the pairs are not a partition of the letters (None if they are)."""
        alg, union = self.alg, self.alg.false
        for _, g in self.pairs:
            if not alg.owns(g):
                return f"guard {g!r} is not a function of the {alg.n} atoms"
            if union & g != alg.false:
                return "two moves share a letter"
            union = union | g
        if union != alg.true:
            return "some letter has no move"
        return None

    @property
    def values(self) -> tuple[V, ...]:
        return tuple(v for v, _ in self.pairs)

    @property
    def decision(self) -> Decision:
        """The compiled decision diagram: `decide(m.decision, letter)` is the index of the
        pair holding on the letter (`ltl2rm.boolean.compile_partition`)."""
        if self._decision is None:
            self._decision = compile_partition([g for _, g in self.pairs], self.alg)
        return self._decision

    def lookup(self, letter: int) -> V:
        return self.pairs[decide(self.decision, letter)][0]

    def __len__(self) -> int:
        return 1 << self.alg.n

    def __getitem__(self, letter: Any) -> Any:
        if isinstance(letter, slice):
            return [self[x] for x in range(len(self))[letter]]
        if not 0 <= letter < 1 << self.alg.n:
            raise IndexError(f"letter {letter} outside 0..{(1 << self.alg.n) - 1}")
        return self.lookup(letter)

    def __iter__(self) -> Iterator[V]:
        if self.alg.n > ENUMERABLE:
            raise ValueError(
                f"a row over {self.alg.n} atoms has 2^{self.alg.n} letters: read its `pairs` "
                "(value, guard) instead of listing every letter"
            )
        return (self.lookup(x) for x in range(1 << self.alg.n))

    def _canonical(self) -> frozenset[tuple[Any, Any]]:
        """The pairs with truth-table guards where the alphabet is small (so maps of the two
        representations compare), else as they are."""
        if self.alg.kind == "table" or self.alg.n > ENUMERABLE:
            return frozenset(self.pairs)
        table = alphabet(self.alg.n, "table")
        return frozenset((v, convert(g, self.alg, table)) for v, g in self.pairs)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, LetterMap):
            return self.alg.n == other.alg.n and self._canonical() == other._canonical()
        if isinstance(other, Sequence) and not isinstance(other, str):
            return len(other) == len(self) and all(
                a == b for a, b in zip(self, other, strict=True)
            )
        return NotImplemented

    def __hash__(self) -> int:
        return hash((self.alg.n, self._canonical()))

    def __repr__(self) -> str:
        return f"LetterMap({list(self.pairs)!r})"

    def __reduce__(self) -> tuple[Any, ...]:
        # a BDD lives in its process's manager: pickle (and deepcopy) go through plain data
        return (_load_letter_map, (
            tuple((v, dump(g, self.alg)) for v, g in self.pairs), self.alg.kind, self.alg.n))


def _load_letter_map(pairs: tuple[tuple[Any, Any], ...], kind: str, n: int) -> LetterMap[Any]:
    return LetterMap(((v, load(data, n)) for v, data in pairs), alphabet(n, kind))


def _rows(
    rows: Sequence[Sequence[V]], atoms: tuple[str, ...], name: str
) -> tuple[LetterMap[V], ...]:
    """The rows as LetterMaps (explicit rows of 2^n values converted), or AutomatonError."""
    n = len(atoms)
    out: list[LetterMap[V]] = []
    for q, row in enumerate(rows):
        if isinstance(row, LetterMap):
            if row.alg.n != n:
                raise AutomatonError(f"row {q} of {name} is over {row.alg.n} atoms, not {n}")
            why = row.check()
            if why:
                raise AutomatonError(f"row {q} of {name}: {why}")
            out.append(row)
        else:
            if len(row) != 1 << n:
                raise AutomatonError(f"row {q} of {name} must map all {1 << n} letters")
            out.append(LetterMap.of_row(row, alphabet(n)))
    return tuple(out)


def successor_lists(delta: Sequence[LetterMap[int]]) -> list[list[int]]:
    """Per state, its successors (sorted), letters forgotten."""
    return [sorted(set(row.values)) for row in delta]


def forbidden_atoms(
    atoms: tuple[str, ...], delta: Sequence[LetterMap[int]], status: Sequence[Status]
) -> tuple[frozenset[str], ...]:
    """Per state q, the atoms whose truth in the next letter can violate the task from q.

    Atom a is forbidden in q iff some letter without a keeps the run out of the violated
    state while the same letter with a added leads into it (issue 9: the atoms the remaining
    safety part forbids). So `G !h` forbids h, `G !(a & b)` forbids a and b, `G (a -> b)`
    forbids a (not b: adding b never violates), and `G b` forbids nothing although leaving b
    violates it: an atom is never blamed for a violation that another atom's absence causes
    (which "some letter containing a violates" would do, for every atom but b). Violated and
    done states forbid nothing. Symbolically (issue 13), with V the letters into the
    violated state: a is forbidden iff (not V)[a := 0] and V[a := 1] share a letter.
    """
    out = []
    for row in delta:
        alg = row.alg
        bad = alg.false
        for t, g in row.pairs:
            if status[t] is Status.VIOLATED:
                bad = bad | g
        safe = alg.neg(bad)
        support = alg.support(bad)
        names = [
            a for i, a in enumerate(atoms)
            if support >> i & 1
            and alg.cofactor(safe, i, False) & alg.cofactor(bad, i, True) != alg.false
        ]
        out.append(frozenset(names))
    return tuple(out)


def all_letters_guard(atoms: tuple[str, ...]) -> Guard:
    """The guard that holds on every letter (`true`), in the default representation."""
    return alphabet(len(atoms)).true


def merged_edges(delta: Sequence[LetterMap[int]]) -> tuple[Edge, ...]:
    """One edge per state pair of a deterministic transition table, in the order of each
    state's smallest letter per target (the order the letter-by-letter tables gave)."""
    out = []
    for q, row in enumerate(delta):
        for t, g in sorted(row.pairs, key=lambda p: row.alg.min_letter(p[1])):
            out.append(Edge(q, t, g))
    return tuple(out)


@dataclass(frozen=True, slots=True)
class Edge:
    source: int
    target: int
    guard: Guard  # a Boolean function of the atoms, see the module docstring

    def admits(self, letter: int) -> bool:
        return guard_admits(self.guard, letter)

    def __reduce__(self) -> tuple[Any, ...]:
        # a BDD lives in its process's manager: pickle (and deepcopy) go through plain data
        if isinstance(self.guard, int):
            return (Edge, (self.source, self.target, self.guard))
        alg = alphabet(_variables(self.guard), "bdd")
        return (_load_edge, (self.source, self.target, dump(self.guard, alg), alg.n))


def _variables(g: Guard) -> int:
    """How many variables a BDD guard needs: one past the highest it depends on."""
    return max((int(v[1:]) + 1 for v in g.bdd.support(g)), default=0)


def _load_edge(source: int, target: int, data: tuple[Any, ...], n: int) -> Edge:
    return Edge(source, target, load(data, n))


def _check_atoms(atoms: tuple[str, ...]) -> None:
    if tuple(sorted(set(atoms))) != atoms:
        raise AutomatonError(f"atoms must be sorted and distinct, got {atoms!r}")


@dataclass(frozen=True, kw_only=True)
class LDBA:
    """A limit-deterministic Buchi automaton (the paper's Definition 3.1).

    `states` are human-readable names. States in `accepting_component` form the deterministic
    part: their edges have pairwise disjoint guards and stay in the component. Epsilon-moves
    go only from the initial component into the accepting component, and all of `accepting`
    (Buchi acceptance: visited infinitely often) lies in the accepting component. Edge guards
    given as ints are sets of letters (truth tables, see the module docstring).
    """

    atoms: tuple[str, ...]
    states: tuple[str, ...]
    initial: int
    edges: tuple[Edge, ...]
    epsilon: tuple[tuple[int, int], ...]
    accepting: frozenset[int]
    accepting_component: frozenset[int]
    formula: str = ""

    def __post_init__(self) -> None:
        _check_atoms(self.atoms)
        n = len(self.states)
        if not 0 <= self.initial < n:
            raise AutomatonError(f"initial state {self.initial} out of range")
        alg = self.alg
        seen: set[tuple[int, int]] = set()
        union: dict[int, Guard] = {}
        for e in self.edges:
            if not (0 <= e.source < n and 0 <= e.target < n):
                raise AutomatonError(f"edge {e} leaves the state range")
            if not alg.owns(e.guard) or e.guard == alg.false:
                raise AutomatonError(f"edge {e} has an empty or out-of-alphabet guard")
            if (e.source, e.target) in seen:
                raise AutomatonError(f"two edges {e.source}->{e.target}: merge their guards")
            seen.add((e.source, e.target))
            if e.source in self.accepting_component:
                if e.target not in self.accepting_component:
                    raise AutomatonError(f"edge {e} leaves the accepting component")
                before = union.get(e.source, alg.false)
                if before & e.guard != alg.false:
                    raise AutomatonError(
                        f"state {e.source} of the accepting component is not deterministic"
                    )
                union[e.source] = before | e.guard
        for src, dst in self.epsilon:
            if src in self.accepting_component or dst not in self.accepting_component:
                raise AutomatonError(
                    f"epsilon-move {src}->{dst} must go initial -> accepting component"
                )
        if not self.accepting <= self.accepting_component:
            raise AutomatonError("accepting states must lie in the accepting component")

    @property
    def alg(self) -> Booleans:
        """The representation of the edge guards (`ltl2rm.boolean`)."""
        return alphabet_of([e.guard for e in self.edges[:1]], len(self.atoms))

    @property
    def is_deterministic(self) -> bool:
        """True when no epsilon-moves exist and every state has disjoint guards."""
        if self.epsilon:
            return False
        alg = self.alg
        union: dict[int, Guard] = {}
        for e in self.edges:
            before = union.get(e.source, alg.false)
            if before & e.guard != alg.false:
                return False
            union[e.source] = before | e.guard
        return True

    def without(self, states: Iterable[int]) -> LDBA:
        """This LDBA with `states` cut off: every edge and epsilon-move into or out of them
        dropped, so a letter-move into one is the rejecting sink (`step` gives None) and no
        epsilon-move leads there. The states keep their indices and names (a product's one-hot
        keeps its width); they are no longer reachable. For states from which no accepting
        cycle can be reached over the letters that can occur (an arena whose regions never
        overlap never reads `a & b`), the language over those letters is unchanged."""
        cut = frozenset(states)
        if self.initial in cut:
            raise AutomatonError("the initial state cannot be cut off")
        return replace(
            self, accepting=self.accepting - cut,
            edges=tuple(e for e in self.edges if e.source not in cut and e.target not in cut),
            epsilon=tuple((s, d) for s, d in self.epsilon if s not in cut and d not in cut),
        )

    def successors(self, q: int, letter: int) -> frozenset[int]:
        return frozenset(e.target for e in self.edges if e.source == q and e.admits(letter))

    def epsilon_successors(self, q: int) -> frozenset[int]:
        return frozenset(d for s, d in self.epsilon if s == q)

    def step(self, q: int, labels: Iterable[str]) -> int | None:
        """The letter-move of q on the letter in which exactly `labels` hold (labels outside
        `atoms` are ignored): its one successor, or None where q has no edge on that letter
        (the run dies: `ltl2rm.ldba` removes the states from which no accepting cycle is
        reachable, so this is the rejecting sink). Epsilon-moves are apart
        (`epsilon_successors`). For the product with an environment (issue 9), which needs
        the letter-moves deterministic, as `ltl2rm.ldba` builds them (the initial component
        is a subset construction, the accepting component deterministic by definition); an
        LDBA with two successors on one letter raises AutomatonError.
        """
        # issue 13: one path through q's compiled edge guards and a look-up per true label,
        # whatever the number of atoms; a state whose guards overlap is read edge by edge
        true = frozenset(labels)
        decision, targets = self._moves[q]
        if decision is not None:
            k = decide(decision, self._letter(true))
            return None if k < 0 else targets[k]
        found = self.successors(q, self._letter(true))
        if len(found) > 1:
            raise AutomatonError(
                f"state {q} has {len(found)} successors on {sorted(true)}: the "
                "letter-moves of this LDBA are not deterministic"
            )
        return next(iter(found), None)

    @functools.cached_property
    def _letter(self) -> LetterIndex:
        return LetterIndex(self.atoms)

    @functools.cached_property
    def _moves(self) -> tuple[tuple[Decision | None, tuple[int, ...]], ...]:
        """Per state, a decision diagram over its edges' guards (None where two overlap)."""
        alg = self.alg
        out: list[tuple[Decision | None, tuple[int, ...]]] = []
        for q in range(len(self.states)):
            edges = [e for e in self.edges if e.source == q]
            union, disjoint = alg.false, True
            for e in edges:
                disjoint = disjoint and union & e.guard == alg.false
                union = union | e.guard
            decision = compile_partition([e.guard for e in edges], alg) if disjoint else None
            out.append((decision, tuple(e.target for e in edges)))
        return tuple(out)


@dataclass(frozen=True, kw_only=True)
class DFA:
    """The minimal deterministic automaton of a formula decided by finite prefixes.

    `delta[q]` is state q's `LetterMap` of successors (`delta[q][letter]`, complete; explicit
    rows of 2^|AP| successors are accepted and converted). `status[q]` says whether the task
    is done, accepted (achieved, only a violation can still happen), violated or open in q;
    `accepting` is the weak Buchi acceptance (states in accepting strongly connected parts),
    so the automaton read on infinite words accepts exactly the formula's models. `states`
    name each state by its remaining formula.
    """

    atoms: tuple[str, ...]
    states: tuple[str, ...]
    initial: int
    delta: tuple[LetterMap[int], ...]
    accepting: frozenset[int]
    status: tuple[Status, ...]
    formula: str = ""

    def __post_init__(self) -> None:
        _check_atoms(self.atoms)
        n = len(self.states)
        if len(self.delta) != n or len(self.status) != n:
            raise AutomatonError("delta and status need one row per state")
        if not 0 <= self.initial < n:
            raise AutomatonError(f"initial state {self.initial} out of range")
        object.__setattr__(self, "delta", _rows(self.delta, self.atoms, "delta"))
        for q, row in enumerate(self.delta):
            if not all(0 <= t < n for t in row.values):
                raise AutomatonError(f"row {q} of delta must map all letters into the states")

    def run(self, word: Iterable[int]) -> int:
        q = self.initial
        for letter in word:
            q = self.delta[q].lookup(letter)
        return q

    def graph(self) -> list[list[int]]:
        """Successor lists, letters forgotten."""
        return successor_lists(self.delta)

    def edges(self) -> tuple[Edge, ...]:
        """Merged edges, one per state pair."""
        return merged_edges(self.delta)


@dataclass(frozen=True, kw_only=True)
class RewardConfig:
    """Rewards of Sec. III-C / IV-A: r0 on edges without progress, r_k on the k-th progress step.

    `progress[k-1]` is r_k; a step that passes several stages at once earns the sum of their
    rewards; stages beyond the list earn its last entry. `violation` is paid on the edge into
    the violation sink. `overrides` maps (source name, target name) to a reward.
    """

    r0: float = -1.0
    progress: tuple[float, ...] = (20.0, 20.0, 100.0, 100.0)
    violation: float = -100.0
    overrides: Mapping[tuple[str, str], float] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class RewardMachine:
    """`<Q, q0, 2^P, R, delta, rho>` over the states of the minimal DFA.

    `delta[q]` and `reward[q]` are `LetterMap`s: `delta[q][letter]` is the successor and
    `reward[q][letter]` the reward of that transition (explicit rows of 2^|AP| entries are
    accepted and converted). `distance[q]` is the number of stages left to an accepting state
    (None: unreachable). The episode contract of `step`, `accepting` and `ends_episode` is
    written down in `ltl2rm.reward_machine`.
    """

    atoms: tuple[str, ...]
    states: tuple[str, ...]
    initial: int
    delta: tuple[LetterMap[int], ...]
    reward: tuple[LetterMap[float], ...]
    status: tuple[Status, ...]
    distance: tuple[int | None, ...]
    config: RewardConfig = field(default_factory=RewardConfig)
    formula: str = ""

    def __post_init__(self) -> None:
        _check_atoms(self.atoms)
        n, k = len(self.states), 1 << len(self.atoms)
        for name, rows in (("delta", self.delta), ("reward", self.reward)):
            if len(rows) != n or any(
                not isinstance(r, LetterMap) and len(r) != k for r in rows
            ):
                raise AutomatonError(f"{name} must have {n} rows of {k} letters")
            object.__setattr__(self, name, _rows(rows, self.atoms, name))
        if len(self.status) != n or len(self.distance) != n:
            raise AutomatonError("status and distance need one entry per state")
        for q, row in enumerate(self.delta):
            if not all(0 <= t < n for t in row.values):
                raise AutomatonError(f"row {q} of delta must map all letters into the states")

    @property
    def num_states(self) -> int:
        return len(self.states)

    def letter(self, labels: Iterable[str]) -> int:
        return self._letter(labels)

    @functools.cached_property
    def _letter(self) -> LetterIndex:
        return LetterIndex(self.atoms)

    @functools.cached_property
    def _moves(self) -> tuple[tuple[Decision, tuple[tuple[int, float], ...]], ...]:
        """Per state, a decision diagram over its (target, reward) pairs (compiled once; the
        successor row's own where each target earns one reward, as compiled machines do)."""
        out = []
        for row, rewards in zip(self.delta, self.reward, strict=True):
            alg = row.alg
            pieces = [
                ((t, r), g & h) for t, g in row.pairs for r, h in rewards.pairs
                if g & h != alg.false
            ]
            if len(pieces) == len(row.pairs):  # one reward per target: the row's diagram
                decision = row.decision
                by_target = {t: r for (t, r), _ in pieces}
                pairs = tuple((t, by_target[t]) for t, _ in row.pairs)
            else:
                decision = compile_partition([g for _, g in pieces], alg)
                pairs = tuple(p for p, _ in pieces)
            out.append((decision, pairs))
        return tuple(out)

    def step(self, q: int, labels: Iterable[str]) -> tuple[int, float, bool, bool]:
        """One transition on the set of atoms that hold: (q_next, reward, done, violated).

        `done`: q_next is accepting (the task is achieved there: done or accepted);
        `violated`: q_next is the violated state. Stepping on from an accepted state is
        allowed; it stays accepting until a violation. The cost is one path through q's
        compiled guards and a look-up per true label, whatever the number of atoms (issue 13).
        """
        decision, pairs = self._moves[q]
        nxt, reward = pairs[decide(decision, self._letter(labels))]
        st = self.status[nxt]
        return nxt, reward, st in ACHIEVED, st is Status.VIOLATED

    @property
    def accepting(self) -> frozenset[int]:
        """The states where the task is achieved: status done or accepted (issue 9).

        Not the weak Buchi set `DFA.accepting`: a transient state whose remaining formula is
        a safety property, entered from an accepted one, is accepting here.
        """
        return frozenset(q for q, st in enumerate(self.status) if st in ACHIEVED)

    @property
    def achievable(self) -> bool:
        """Whether an accepting state is reachable from the initial state (False for an
        unsatisfiable formula): the task loader reports a task that no episode can achieve."""
        return self.distance[self.initial] is not None

    @functools.cached_property
    def forbidden(self) -> tuple[frozenset[str], ...]:
        """Per state, the atoms whose truth in the next letter can violate the task
        (`forbidden_atoms`): in an accepted state, what the remaining safety part forbids."""
        return forbidden_atoms(self.atoms, self.delta, self.status)

    def ends_episode(self, q: int, *, keep_going: bool = False) -> bool:
        """Whether an episode that has reached q is over: violated or done always, accepted
        unless `keep_going` (the task asked to keep checking its safety part)."""
        st = self.status[q]
        return st is Status.VIOLATED or st is Status.DONE or (
            st is Status.ACCEPTED and not keep_going
        )

    def graph(self) -> list[list[int]]:
        """Successor lists, letters forgotten."""
        return successor_lists(self.delta)

    def edges(self) -> tuple[Edge, ...]:
        """Merged edges, one per state pair."""
        return merged_edges(self.delta)

    def reward_edges(self) -> dict[tuple[int, int, float], Guard]:
        """Merged guards per (source, target, reward): one per state pair unless the reward of
        that pair differs by letter (a per-edge override, for instance); each state's in the
        order of their smallest letters."""
        out: dict[tuple[int, int, float], Guard] = {}
        for q, (row, rewards) in enumerate(zip(self.delta, self.reward, strict=True)):
            alg = row.alg
            pieces = merge(
                [((q, t, r), g & h) for t, g in row.pairs for r, h in rewards.pairs], alg
            )
            out.update(sorted(pieces.items(), key=lambda p: alg.min_letter(p[1])))
        return out
