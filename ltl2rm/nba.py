"""LTL -> transition-based generalized Buchi automaton -> state-based Buchi automaton.

The translation of Gastin & Oddoux (CAV 2001, "Fast LTL to Buchi automata translation"):

1. The formula's closure (`ltl2rm.closure`) defines a *very weak alternating automaton* whose
   states are its literal and temporal subformulas. Its transition function gives, per
   letter, a set of target sets (a DNF; sets are int bitmasks over node ids):
       delta(p) = {{}} if p holds else {},  delta(a & b) = delta(a) (x) delta(b),
       delta(a | b) = delta(a) u delta(b),  delta(X a) = DNF(a),
       delta(a U b) = delta(b) u (delta(a) (x) {{a U b}}),
       delta(a R b) = delta(b) (x) (delta(a) u {{a R b}}),
   where (x) unions one target of each side. Only subset-minimal targets are kept: fewer
   obligations accept more, and a smaller target loops on a U-state only if a larger one does.
2. The generalized Buchi automaton (TGBA) has sets of alternating states as states; a transition
   from S chooses one target per member and goes to their union S'. There is one acceptance mark
   per U-subformula u: a transition on letter s carries u's mark iff u is not in S' or u has a
   move on s that does not loop on u and whose target lies inside S' (G&O's T_u: a branch that
   stays in `a U b` forever never fulfils b). Marks depend only on (s, S'), so states with the
   same moves merge. Dominated choices (larger target, fewer marks) are dropped, and states with
   an empty language are pruned.
3. Degeneralisation by the counter construction: states (S, i), i = number of marks seen in order
   since the last accepting visit; level k (all marks seen) is accepting. The counter restarts
   at 0 on transitions between SCCs and stays 0 inside SCCs that cannot accept (an accepting
   run ends in one accepting SCC, so only the levels inside it matter). The level a run enters
   an SCC with does not matter either, so a transition into another SCC may go to a copy of its
   target that already exists, at whatever level (Spot's "level cache"; Babiak, Badie,
   Duret-Lutz, Kretinsky & Strejcek, SPIN 2013). That, and the order in which the marks are
   counted, change the size, each way round: `nbas_of` builds the orders (all of them up to 4
   marks) with and without the cache, and `nba_of` keeps the smallest.
4. Both automata are reduced by merging bisimilar states (same acceptance, equivalent
   successors letter by letter), which keeps their languages. The graph algorithms (SCCs,
   live states, bisimulation, renaming) are `ltl2rm.graph`'s.

Symbolic throughout (issue 13): a transition is a (target, guard) pair whose guard
(`ltl2rm.boolean`) is the set of letters it is taken on, so no step goes letter by letter.
"The minimal targets on each letter" becomes: each target's guard loses the letters of its
proper subsets' guards (`minimal_moves`); "the dominated choices on each letter" the same with
the (target, marks) order (`_dominated_free`). State sets and mark sets stay int bitmasks.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from ltl2rm.ast import Formula, to_spot
from ltl2rm.boolean import Booleans, Guard, alphabet, merge, pairwise_disjoint, register_memo
from ltl2rm.closure import (
    K_AND,
    ID_FALSE,
    K_FALSE,
    K_LIT,
    K_OR,
    K_R,
    K_TRUE,
    K_U,
    K_X,
    Closure,
    bits,
    closure_of,
    mask_of,
    minimal,
)
from ltl2rm.graph import (
    Components,
    bisimulation,
    bisimulation_up_to_transients,
    buchi_accepting,
    components,
    generalized_accepting,
    live_states,
    quotient_order,
    unique_names,
)

Moves = tuple[tuple[int, Guard], ...]  # (target set, letters) pairs


def minimal_moves(pairs: Sequence[tuple[int, Guard]], alg: Booleans) -> list[tuple[int, Guard]]:
    """On each letter only the subset-minimal targets: a target keeps the letters on which no
    proper subset of it is a target (step 1 of the module docstring), guards of one target
    merged. (A subset dropped on a letter by a smaller one is dropped with it, so comparing
    with the subsets' guards before pruning is enough.)"""
    merged = sorted(merge(pairs, alg).items(), key=lambda p: (p[0].bit_count(), p[0]))
    if len(merged) < 2 or pairwise_disjoint([g for _, g in merged], alg):
        return merged  # no letter has two targets
    out = []
    for t, g in merged:
        for s, h in merged:
            if s.bit_count() >= t.bit_count():
                break
            if not s & ~t:
                g = g & ~h
                if g == alg.false:
                    break
        if g != alg.false:
            out.append((t, g))
    return out


def product(left: Sequence[tuple[int, Guard]], right: Sequence[tuple[int, Guard]], alg: Booleans
            ) -> list[tuple[int, Guard]]:
    """(x): one target of each side, united, on the letters both are taken on."""
    out = []
    for t, g in left:
        for u, h in right:
            gh = g & h
            if gh != alg.false:
                out.append((t | u, gh))
    return out


class Alternating:
    """The very weak alternating automaton of a closure table, with its transitions memoised."""

    def __init__(self, closure: Closure, alg: Booleans | None = None) -> None:
        self.closure = closure
        self.alg = alg or alphabet(len(closure.atoms))
        self._delta: dict[int, Moves] = {}
        self._dnf: dict[int, tuple[int, ...]] = {}

    def dnf(self, n: int) -> tuple[int, ...]:
        """The minimal DNF of node n over the alternating states (literals and temporal nodes)."""
        got = self._dnf.get(n)
        if got is None:
            k, a = self.closure.kind[n], self.closure.args[n]
            if k == K_TRUE:
                got = (0,)
            elif k == K_FALSE:
                got = ()
            elif k == K_AND:
                acc = [0]
                for c in a:
                    acc = minimal([x | y for x in acc for y in self.dnf(c)])
                got = tuple(acc)
            elif k == K_OR:
                got = tuple(minimal([m for c in a for m in self.dnf(c)]))
            else:
                got = (1 << n,)
            self._dnf[n] = got
        return got

    def delta(self, n: int) -> Moves:
        """Node n's moves: (target set, letters), the targets minimal on each letter."""
        got = self._delta.get(n)
        if got is None:
            got = self._delta[n] = tuple(self._compute(n))
        return got

    def _compute(self, n: int) -> list[tuple[int, Guard]]:
        closure, alg = self.closure, self.alg
        k, a = closure.kind[n], closure.args[n]
        if k == K_TRUE:
            return [(0, alg.true)]
        if k == K_FALSE:
            return []
        if k == K_LIT:
            return [(0, alg.lit(a[0], bool(a[1])))]
        if k == K_AND:
            acc: list[tuple[int, Guard]] = [(0, alg.true)]
            for c in a:
                acc = minimal_moves(product(acc, self.delta(c), alg), alg)
                if not acc:
                    break
            return acc
        if k == K_OR:
            return minimal_moves([m for c in a for m in self.delta(c)], alg)
        if k == K_X:
            return [(c, alg.true) for c in self.dnf(a[0])]
        me = 1 << n
        left = self.delta(a[0])
        right = self.delta(a[1])
        if k == K_U:
            return minimal_moves([*right, *((t | me, g) for t, g in left)], alg)
        assert k == K_R
        return minimal_moves(product(right, [*left, (me, alg.true)], alg), alg)


MarkedMove = tuple[int, int, Guard]  # (target, marks, letters)


@dataclass(frozen=True)
class TGBA:
    """Transition-based generalized Buchi automaton; `succ[q]` = ((target, marks, guard), ...).

    `marks` is a bitmask over the `num_marks` acceptance sets; a run is accepting when it takes
    transitions with every mark infinitely often. `masks[q]` is the set of alternating states
    (-1 for a pseudo-initial state that stands for a disjunction). On a letter, q's transitions
    are the (target, marks) whose guard holds on it.
    """

    atoms: tuple[str, ...]
    names: tuple[str, ...]
    masks: tuple[int, ...]
    initial: int
    succ: tuple[tuple[MarkedMove, ...], ...]
    num_marks: int
    alg: Booleans
    # the table `masks` index (for `implied`); not part of the automaton's identity
    closure: Closure | None = field(default=None, compare=False, repr=False)

    @functools.cached_property
    def implied(self) -> list[int]:
        """Per state q, the states s != q whose formula q's implies, as a bitmask (a sound,
        incomplete syntactic test, `Closure.clause_implies`): L(q) is inside L(s) there.
        Worked out once per automaton."""
        n, c = len(self.names), self.closure
        if c is None:
            return [0] * n
        return [
            mask_of(
                s for s in range(n)
                if s != q and self.masks[q] != -1 and self.masks[s] != -1
                and c.clause_implies(self.masks[q], self.masks[s])
            )
            for q in range(n)
        ]

    def accepting_components(self) -> tuple[list[list[int]], Components, list[bool]]:
        """Successor lists, SCCs, and per SCC whether an accepting run can stay in it."""
        return _accepting_components(self.succ, (1 << self.num_marks) - 1)


@dataclass(frozen=True)
class NBA:
    """State-based Buchi automaton; `succ[q]` = ((target, guard), ...), one per target."""

    atoms: tuple[str, ...]
    names: tuple[str, ...]
    initial: int
    succ: tuple[Moves, ...]
    accepting: frozenset[int]
    alg: Booleans
    # per state, the TGBA states it was made from (bitmask; empty tuple: not known), each with
    # the state's language: degeneralisation copies a TGBA state at several levels, and the
    # quotients below merge only states of equal language (`ltl2rm.ldba.semi_determinize`
    # jumps from subsets of TGBA states by them)
    origins: tuple[int, ...] = ()

    @property
    def is_deterministic(self) -> bool:
        alg = self.alg
        for row in self.succ:
            union = alg.false
            for _, g in row:
                if union & g != alg.false:
                    return False
                union = union | g
        return True

    def graph(self) -> list[list[int]]:
        """Successor lists, letters forgotten."""
        return [sorted({t for t, _ in row}) for row in self.succ]


def _accepting_components(
    rows: Sequence[Sequence[MarkedMove]], all_marks: int
) -> tuple[list[list[int]], Components, list[bool]]:
    graph = [sorted({t for t, _, _ in r}) for r in rows]
    parts = components(graph)
    good = generalized_accepting(parts, lambda v: ((t, m) for t, m, _ in rows[v]), all_marks)
    return graph, parts, good


def _dominated_free(options: Sequence[MarkedMove], alg: Booleans) -> list[MarkedMove]:
    """On each letter, drop (t, m) when another (t2, m2) taken on it has t2 a subset of t and
    m2 a superset of m; options of one (t, m) merged, in the order (|t|, -|m|, t, m)."""
    merged = sorted(
        merge([((t, m), g) for t, m, g in options], alg).items(),
        key=lambda o: (o[0][0].bit_count(), -o[0][1].bit_count(), o[0]),
    )
    # grouped by target; a target whose options are taken on disjoint letters (2^k of them for
    # k absorbed U-nodes, one per set of marks) has none dominated by another of its own
    groups: dict[int, list[tuple[int, Guard]]] = {}
    for (t, m), g in merged:
        groups.setdefault(t, []).append((m, g))
    disjoint = {t: pairwise_disjoint([g for _, g in ms], alg) for t, ms in groups.items()}
    out: list[MarkedMove] = []
    for (t, m), g in merged:
        for t2, members in groups.items():
            if t2 & ~t or (t2 == t and disjoint[t]):
                continue
            for m2, h in members:
                if (t2, m2) != (t, m) and not m & ~m2:
                    g = g & ~h
                    if g == alg.false:
                        break
            if g == alg.false:
                break
        if g != alg.false:
            out.append((t, m, g))
    return out


def build_tgba(closure: Closure, root: int, alg: Booleans | None = None) -> TGBA:
    """Steps 1-2 of the module docstring, for the formula at node `root`."""
    alg = alg or alphabet(len(closure.atoms))
    u_nodes = [n for n in closure.subformulas(root) if closure.kind[n] == K_U]
    masks, rows = _explore(closure, root, u_nodes, alg)
    graph, parts, good = _accepting_components(rows, (1 << len(u_nodes)) - 1)
    live = live_states(parts, graph, good)
    live[0] = True  # keep the initial state even when the language is empty
    renum = {old: new for new, old in enumerate(s for s in range(len(masks)) if live[s])}
    succ = tuple(
        tuple((renum[t], m, g) for t, m, g in rows[s] if live[t]) for s in renum
    )
    names = [_state_name(closure, root, masks[s]) for s in renum]
    return TGBA(
        atoms=closure.atoms,
        names=unique_names(names),
        masks=tuple(masks[s] for s in renum),
        initial=0,
        succ=succ,
        num_marks=len(u_nodes),
        alg=alg,
        closure=closure,
    )


class _Marking:
    """Gastin & Oddoux's acceptance, split by letter: a transition into `target` carries u's
    mark on the letters where u is not in the target or some move of u fits in the target
    without looping on u."""

    def __init__(self, alt: Alternating, u_nodes: list[int]) -> None:
        self.alt = alt
        self.mark_of = {u: i for i, u in enumerate(u_nodes)}
        self.all_marks = (1 << len(u_nodes)) - 1
        self.u_mask = sum(1 << u for u in u_nodes)

    def __call__(self, target: int, g: Guard) -> list[MarkedMove]:
        alg = self.alt.alg
        pieces = [(self.all_marks, g)]
        for u in bits(target & self.u_mask):
            me, bit = 1 << u, 1 << self.mark_of[u]
            fulfil = alg.false
            for tq, h in self.alt.delta(u):
                if not tq & me and not tq & ~target:
                    fulfil = fulfil | h
            split = []
            for m, p in pieces:
                keep, lose = p & fulfil, p & ~fulfil
                if keep != alg.false:
                    split.append((m, keep))
                if lose != alg.false:
                    split.append((m & ~bit, lose))
            pieces = split
        return [(target, m, p) for m, p in pieces]


def _explore(
    closure: Closure, root: int, u_nodes: list[int], alg: Booleans
) -> tuple[list[int], list[list[MarkedMove]]]:
    """The reachable TGBA states (masks of alternating states) and their moves (step 2)."""
    alt = Alternating(closure, alg)
    marking = _Marking(alt, u_nodes)
    # A U-node u next to its G u (= false R u) is absorbed: G u renews u at every step, so in a
    # run that makes the same choice for both copies of u (which loses nothing: the very weak
    # automaton's acceptance game is won positionally) u is pending exactly when it was just
    # put off. So u leaves the target once its mark is known (the mark is the same either way:
    # u's fulfilment fits in the target), and G F p0 & ... & G F pk has one state, not 2^k.
    absorbed = [
        (1 << n, 1 << closure.args[n][1]) for n in closure.subformulas(root)
        if closure.kind[n] == K_R and closure.args[n][0] == ID_FALSE
        and closure.kind[closure.args[n][1]] == K_U
    ]

    def absorb(mask: int) -> int:
        for g_bit, u_bit in absorbed:
            if mask & g_bit:
                mask &= ~u_bit
        return mask

    def step(mask: int) -> list[MarkedMove]:
        # Targets are not pruned before their marks are known: a larger target can carry more
        # marks (a non-looping move of u may need the extra states), so it is not dominated.
        targets: list[tuple[int, Guard]] = [(0, alg.true)]
        for q in bits(mask):
            targets = list(merge(product(targets, alt.delta(q), alg), alg).items())
            if not targets:
                return []
        options = [o for t, g in targets for o in marking(t, g)]
        if absorbed:
            options = [(absorb(t), m, g) for t, m, g in options]
        return _dominated_free(options, alg)

    init_dnf = tuple(absorb(c) for c in alt.dnf(root))
    # a disjunction starts from one pseudo-initial state (-1) with the union of the clauses' moves
    masks: list[int] = [init_dnf[0] if len(init_dnf) == 1 else -1]
    index = {masks[0]: 0}
    rows: list[list[MarkedMove]] = []

    def state(mask: int) -> int:
        if mask not in index:
            index[mask] = len(masks)
            masks.append(mask)
        return index[mask]

    while len(rows) < len(masks):
        mask = masks[len(rows)]
        if mask == -1:
            opts = _dominated_free([o for c in init_dnf for o in step(c)], alg)
        else:
            opts = step(mask)
        # number new states in the order of their smallest letters, as a letter-by-letter
        # exploration would meet them
        opts.sort(key=lambda o: alg.min_letter(o[2]))
        rows.append([(state(t), m, g) for t, m, g in opts])
    return masks, rows


def _state_name(closure: Closure, root: int, mask: int) -> str:
    if mask == -1:
        return closure.name(root)
    return to_spot(closure.clause_formula(mask))


def degeneralize(
    tgba: TGBA, order: Sequence[int] | None = None, level_cache: bool = False
) -> NBA:
    """Step 3: the counter construction (level k = all marks seen = accepting), counting the
    marks in `order` (mark order[0] first; default 0, 1, ..., k - 1); with `level_cache`, a
    transition into another SCC goes to the first copy of its target made."""
    k = tgba.num_marks
    alg = tgba.alg
    if k == 0:  # no U-subformula: every infinite run accepts
        succ = tuple(
            tuple(merge([(t, g) for t, _, g in row], alg).items()) for row in tgba.succ
        )
        acc = frozenset(range(len(succ)))
        nba = NBA(atoms=tgba.atoms, names=tgba.names, initial=0, succ=succ, accepting=acc,
                  alg=alg, origins=tuple(1 << s for s in range(len(succ))))
        keep, trimmed = _trim(nba)
        return replace(trimmed, names=tuple(nba.names[s] for s in keep))
    pairs, rows = _levels(
        tgba, tuple(order) if order is not None else tuple(range(k)), level_cache
    )
    acc = frozenset(i for i, (_, level) in enumerate(pairs) if level == k)
    keep, nba = _trim(
        NBA(atoms=tgba.atoms, names=(), initial=0, succ=rows, accepting=acc, alg=alg,
            origins=tuple(1 << s for s, _ in pairs))
    )
    # the level is part of the name only where one TGBA state survives at several levels
    count: dict[int, int] = {}
    for old in keep:
        count[pairs[old][0]] = count.get(pairs[old][0], 0) + 1
    names = []
    for old in keep:
        s, level = pairs[old]
        names.append(tgba.names[s] if count[s] == 1 else f"{tgba.names[s]} [{level}]")
    return replace(nba, names=tuple(names))


def _levels(
    tgba: TGBA, order: tuple[int, ...], level_cache: bool
) -> tuple[list[tuple[int, int]], tuple[Moves, ...]]:
    """The reachable (TGBA state, level) pairs of the counter construction and their moves;
    level j means the marks order[0], ..., order[j - 1] have been seen."""
    k = tgba.num_marks
    # Levels only matter inside accepting SCCs, where an accepting run ends: a transition into
    # another SCC restarts the count (or reuses a copy of its target that exists already), and
    # SCCs that cannot accept keep level 0 (fewer states).
    _, parts, good_scc = tgba.accepting_components()
    scc_id = parts.of
    pairs: list[tuple[int, int]] = [(tgba.initial, 0)]
    index = {pairs[0]: 0}
    first_copy = {tgba.initial: 0}  # TGBA state -> its first (state, level) pair
    rows: list[Moves] = []
    while len(rows) < len(pairs):
        s, level = pairs[len(rows)]
        start = 0 if level == k else level
        targets = []
        for t, m, g in tgba.succ[s]:
            entering = scc_id[t] != scc_id[s]
            j = 0 if entering else start
            if good_scc[scc_id[t]]:
                while j < k and m >> order[j] & 1:
                    j += 1
            else:
                j = 0
            key = (t, j)
            if level_cache and entering and key not in index and t in first_copy:
                key = pairs[first_copy[t]]
            if key not in index:
                index[key] = len(pairs)
                first_copy.setdefault(t, len(pairs))
                pairs.append(key)
            targets.append((index[key], g))
        rows.append(tuple(merge(targets, tgba.alg).items()))
    return pairs, tuple(rows)


def _trim(nba: NBA) -> tuple[list[int], NBA]:
    """The old numbers of the states from which an accepting cycle is reachable (the initial
    one stays), and the automaton on them without names (the callers name the states)."""
    graph = nba.graph()
    parts = components(graph)
    live = live_states(parts, graph, buchi_accepting(parts, nba.accepting))
    empty = not live[nba.initial]  # empty language: keep the initial state, alone
    live[nba.initial] = True
    keep = [s for s in range(len(graph)) if live[s]]
    renum = {old: new for new, old in enumerate(keep)}
    succ = tuple(tuple((renum[t], g) for t, g in nba.succ[s] if live[t]) for s in keep)
    trimmed = NBA(
        atoms=nba.atoms,
        names=(),
        initial=renum[nba.initial],
        succ=succ,
        accepting=frozenset() if empty else frozenset(renum[s] for s in nba.accepting if live[s]),
        alg=nba.alg,
        origins=tuple(nba.origins[s] for s in keep) if nba.origins else (),
    )
    return keep, trimmed


@functools.lru_cache(maxsize=512)
def tgba_of(formula: Formula, negate: bool = False, suspension: bool = True) -> TGBA:
    """The TGBA of `formula` (or of its negation), memoised: to_ldba and to_dfa share it.
    The formula is rewritten by the suspension rules (`ltl2rm.closure`) unless told not to."""
    closure, root = closure_of(formula, negate, suspension)
    return reduce_tgba(build_tgba(closure, root))


register_memo(tgba_of.cache_clear)


def nba_of(formula: Formula, negate: bool = False, suspension: bool = True) -> NBA:
    """The smallest reduced degeneralisation of the TGBA over the orders of its marks (all of
    them up to `ORDERS_UP_TO` marks, else 0, ..., k - 1 only); ties go to the earliest order
    tried, the identity first."""
    return min(nbas_of(formula, negate, suspension), key=nba_size)


ORDERS_UP_TO = 4


def nbas_of(
    formula: Formula, negate: bool = False, suspension: bool = True, every_order: bool = True
) -> list[NBA]:
    """The reduced degeneralisations of the formula's TGBA, one per mark order tried, without
    and with the level cache (step 3), without repeats, each then reduced by simulation; the
    identity order without the cache first. Unless `every_order`, that one alone, without the
    simulation (the obligations' way: their weak DBA is built anyway)."""
    tgba = tgba_of(formula, negate, suspension)
    k = tgba.num_marks
    if not every_order:
        return [reduce_nba(degeneralize(tgba))]
    orders = list(itertools.permutations(range(k))) if k <= ORDERS_UP_TO else [tuple(range(k))]
    out: list[NBA] = []
    seen = set()
    seen_raw = set()  # orders often give the same counter construction: reduce it once
    for cache in (False, True):
        for order in orders:
            raw = degeneralize(tgba, order, cache)
            raw_key = (raw.initial, raw.succ, raw.accepting)
            if raw_key in seen_raw:
                continue
            seen_raw.add(raw_key)
            nba = reduce_nba(raw)
            key = (nba.initial, nba.succ, nba.accepting)
            if key not in seen:
                seen.add(key)
                out.append(nba)
    return [simulation_reduce(a) for a in out]


def nba_size(nba: NBA) -> tuple[int, int]:
    """(states, edges): the order `nba_of` minimises."""
    return len(nba.names), sum(len(row) for row in nba.succ)


def reduce_tgba(tgba: TGBA) -> TGBA:
    """Merge bisimilar states (same marks to equivalent successors on every letter)."""
    n = len(tgba.names)
    alg = tgba.alg

    def sig(q: int, block: list[int]) -> frozenset[tuple[tuple[int, int], Guard]]:
        return frozenset(merge([((block[t], m), g) for t, m, g in tgba.succ[q]], alg).items())

    block = bisimulation(n, [0] * n, sig)
    if len(set(block)) == n:
        return tgba
    reps = quotient_order(block, tgba.initial, lambda q: [t for t, _, _ in tgba.succ[q]])
    new_of = {block[r]: i for i, r in enumerate(reps)}
    succ = tuple(
        tuple((t, m, g) for (t, m), g in merge(
            [((new_of[block[t]], m), g) for t, m, g in tgba.succ[r]], alg).items())
        for r in reps
    )
    return TGBA(
        atoms=tgba.atoms,
        names=tuple(tgba.names[r] for r in reps),
        masks=tuple(tgba.masks[r] for r in reps),
        initial=0,
        succ=succ,
        num_marks=tgba.num_marks,
        alg=alg,
        closure=tgba.closure,
    )


def reduce_nba(nba: NBA) -> NBA:
    """Merge bisimilar states (same acceptance, equivalent successors on every letter)."""
    n = len(nba.names)
    alg = nba.alg

    def sig(q: int, block: list[int]) -> frozenset[tuple[int, Guard]]:
        return frozenset(merge([(block[t], g) for t, g in nba.succ[q]], alg).items())

    block, accepts = bisimulation_up_to_transients(
        n, [int(q in nba.accepting) for q in range(n)], lambda b: 1 - b, nba.graph(), sig
    )
    if len(set(block)) == n:
        return nba
    reps = quotient_order(block, nba.initial, lambda q: [t for t, _ in nba.succ[q]])
    new_of = {block[r]: i for i, r in enumerate(reps)}
    succ = tuple(
        tuple(merge([(new_of[block[t]], g) for t, g in nba.succ[r]], alg).items())
        for r in reps
    )
    # each block is named after a member that kept its acceptance (not a transient copy that
    # took its partner's)
    named: dict[int, str] = {}
    for q in range(n):
        if (q in nba.accepting) == bool(accepts[q]):
            named.setdefault(block[q], nba.names[q])
    return NBA(
        atoms=nba.atoms,
        names=tuple(named.get(block[r], nba.names[r]) for r in reps),
        initial=0,
        succ=succ,
        # a transient state merged into its partner takes the partner's acceptance
        accepting=frozenset(i for i, r in enumerate(reps) if accepts[r]),
        alg=alg,
        origins=_merged_origins(nba, block, reps),
    )


def _merged_origins(nba: NBA, block: list[int], reps: list[int]) -> tuple[int, ...]:
    """The origins of each kept block: those of all its states (of equal language)."""
    if not nba.origins:
        return ()
    union: dict[int, int] = {}
    for q, b in enumerate(block):
        union[b] = union.get(b, 0) | nba.origins[q]
    return tuple(union[block[r]] for r in reps)


def direct_simulation(nba: NBA) -> list[int]:
    """`sim[q]`: the states that directly simulate q, as a bitmask (q's own bit included).

    s simulates q when s is accepting if q is, and every move of q, on each of its letters, is
    matched by a move of s on that letter to a state that simulates q's target (Dill, Hu &
    Wong, CAV 1991; Etessami, Wilke & Schuller, SIAM J. Comput. 2005). The greatest such
    relation, by refinement from the acceptance condition; letters are handled as guards."""
    alg, n = nba.alg, len(nba.names)
    acc = nba.accepting
    sim = [sum(1 << s for s in range(n) if q not in acc or s in acc) for q in range(n)]
    changed = True
    while changed:
        changed = False
        for q in range(n):
            for s in bits(sim[q] & ~(1 << q)):
                for r, g in nba.succ[q]:
                    cover = alg.false
                    for r2, g2 in nba.succ[s]:
                        if sim[r] >> r2 & 1:
                            cover = cover | g2
                    if g & alg.neg(cover) != alg.false:
                        sim[q] &= ~(1 << s)
                        changed = True
                        break
    return sim


def simulation_reduce(nba: NBA) -> NBA:
    """Direct-simulation reduction (Somenzi & Bloem, CAV 2000; Bustan & Grumberg 2003): a move
    to r is dropped on the letters where the same state moves to a bigger brother s of r (s
    simulates r, strictly or, among equivalent ones, s has the smaller number), then states
    that simulate each other are merged, each into the first one a BFS from the initial state
    meets. Both keep the language, and neither adds a move, so a deterministic state stays
    deterministic."""
    alg, n = nba.alg, len(nba.names)
    sim = direct_simulation(nba)

    def bigger(s: int, r: int) -> bool:
        return s != r and bool(sim[r] >> s & 1) and (not sim[s] >> r & 1 or s < r)

    succ = []
    for row in nba.succ:
        kept = []
        for r, g in row:
            for s, h in row:
                if bigger(s, r):
                    g = g & alg.neg(h)
            if g != alg.false:
                kept.append((r, g))
        succ.append(tuple(kept))
    pruned = replace(nba, succ=tuple(succ))
    sim = direct_simulation(pruned)
    block = [min(bits(sim[q] & _simulated_by(sim, q))) for q in range(n)]
    reps = quotient_order(block, nba.initial, lambda q: [t for t, _ in succ[q]])
    if len(reps) == n:
        return pruned
    new_of = {block[r]: i for i, r in enumerate(reps)}
    return NBA(
        atoms=nba.atoms,
        names=tuple(nba.names[r] for r in reps),
        initial=0,
        succ=tuple(
            tuple(merge([(new_of[block[t]], g) for t, g in succ[r]], alg).items()) for r in reps
        ),
        accepting=frozenset(i for i, r in enumerate(reps) if r in nba.accepting),
        alg=alg,
        origins=_merged_origins(nba, block, reps),
    )


def _simulated_by(sim: list[int], q: int) -> int:
    """The states q simulates, as a bitmask."""
    return sum(1 << r for r in range(len(sim)) if sim[r] >> q & 1)
