"""LTL -> limit-deterministic Buchi automaton (LDBA), the paper's Definition 3.1.

The pipeline (issue 2):

1. Closure (`ltl2rm.closure`): the subformula table, in negation normal form over
   {true, false, p, !p, &, |, X, U, R}.
2. LTL -> generalized Buchi -> Buchi (`ltl2rm.nba`): the very weak alternating automaton
   translation of Gastin & Oddoux, "Fast LTL to Buchi automata translation", CAV 2001, then
   degeneralisation by the counter construction, in every order of the marks (up to 4) with and
   without the level cache, each reduced by direct simulation (`ltl2rm.nba.nbas_of`); the
   smallest is semi-determinised below.
3. Buchi -> LDBA by the breakpoint semi-determinisation of Courcoubetis & Yannakakis
   ("Verifying temporal properties of finite-state probabilistic programs", FOCS 1988; JACM
   1995), as used by Seminator (Blahoudek et al., CAV 2017/2020) and by Hahn et al. (TACAS 2015)
   for probabilistic model checking and RL. For direct LTL -> LDBA translations see Sickert,
   Esparza, Jaksic & Kretinsky, "Limit-deterministic Buchi automata for linear temporal logic",
   CAV 2016. Here:

   * initial component: the subset construction of the NBA (deterministic), states named
     `{q1, q2, ...}` after the NBA states they hold;
   * from a subset state S an epsilon-move to the breakpoint state ({q}, {}) for every
     *accepting* NBA state q in S;
   * accepting component: breakpoint pairs (R, B), named `(R | B)`, with
         R' = delta(R, a),   base = {} if B == R else B,   B' = delta(base, a) u (R' n F),
     accepting exactly when B == R != {}.

   Correctness: if the breakpoint run from ({q}, {}) sees B == R infinitely often then, by
   Konig's lemma on the runs inside R, some NBA run from q visits F infinitely often.
   Conversely, take an accepting NBA run rho and its accepting positions i1 < i2 < ...; if the
   jump to ({rho(i_j)}, {}) failed for every j, each failure leaves a run of R that avoids F
   forever, and these give an infinite strictly decreasing chain of subsets, which cannot exist.
   Jumping only at accepting NBA states therefore suffices. An accepting run also ends in one
   SCC of the NBA, so the accepting component follows only the runs that stay in the SCC of
   the state jumped to (delta restricted to that SCC), as Seminator does; the same argument
   applies inside the SCC, and the breakpoint sets stay small. Where the NBA is already
   deterministic inside that SCC, the jump goes to a plain copy of the state instead (named
   like the NBA state, accepting iff it is), since the SCC's only run needs no breakpoint.

The initial component may also be the subset construction of the TGBA that the NBA
degeneralises (`semi_determinize(nba, over=tgba)`): a set of TGBA states is the projection of
the NBA's subset, without the level copies, and the jumps go to the accepting NBA states whose
TGBA state (`NBA.origins`) is in the set; why that is sound and complete is in the function's
docstring. It is never larger in the initial component but may jump to more states, so
`to_ldba` builds both and keeps the smaller (on the DAC patterns, with the rest as it was
then: 401 -> 355 LDBA states in all, dac 45 97 -> 65).

A state of a bottom SCC in which the NBA is deterministic (no move leaves it, one path per
word inside) can be *settled* (`settle=True`): the initial component offers the jump to a copy
of it wherever it appears, accepting or not, and tracks it no further, since the copy follows
the one run from there. Fewer and smaller subsets, but more jumps: kept where smaller (DAC 50
and 55: 18 -> 12 states).

The same breakpoint idea also runs on the generalized automaton directly
(`semi_determinize_tgba`, as Seminator does for transition-based generalized Buchi automata):
accepting-component states (R, B, i) track the runs that took a transition with mark i since
the last breakpoint, and the level i advances at each breakpoint; jumps go only to states of
accepting SCCs (an accepting run ends in one). `to_ldba` no longer builds it: on the DAC and
BEEM patterns it never gave a smaller LDBA than the two above.

Given the TGBA's syntactic implications between states (`TGBA.implied`), a jump's breakpoint
automaton may also leave out the runs whose state's language lies inside another tracked
state's (`_breakpoints(bigger=...)`), where a product check shows that the pruned automaton
still accepts every word the jumped-to state accepts inside its SCC; elsewhere the jump goes
to the plain one (G((p0 & X F p1) -> X F(p1 & F p2)): 17 -> 11 states).

One more candidate has every state in the accepting component: the breakpoint construction
started at the initial state over every run, with runs inside a bigger state's language not
followed (`breakpoint_dba`); it is kept only where a product check proves it complete
(G(p0 -> F(p1 & X F p2)): 15 -> 5 states).

Two shortcuts give smaller automata still, with every state in the accepting component and no
epsilon-moves: an obligation formula gets its minimal weak deterministic automaton
(`ltl2rm.dfa`; the Buchi states are those of its accepting SCCs), and a deterministic NBA is
returned as it is (whichever of the two is smaller). States from which no accepting cycle is
reachable are removed in every case.

Symbolic (issue 13): the subset and breakpoint successors of a state are computed once for all
letters, by splitting the letters by which NBA transitions they take (`ltl2rm.boolean.partition`):
one piece per distinct successor, never one step per letter.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

from ltl2rm.ast import Formula, to_spot
from ltl2rm.automata import DFA, LDBA, Edge, NotObligationError, Status
from ltl2rm.boolean import Booleans, Guard, alphabet, alphabet_of, merge, partition
from ltl2rm.closure import bits, mask_of
from ltl2rm.dfa import clear_cache as dfa_cache_clear
from ltl2rm.dfa import to_dfa
from ltl2rm.graph import (
    Components,
    Numbering,
    bisimulation_up_to_transients,
    buchi_accepting,
    components,
    live_states,
    unique_names,
)
from ltl2rm.nba import NBA, TGBA, nba_size, nbas_of, tgba_of
from ltl2rm.parser import as_formula

Moves = list[tuple[int, Guard]]  # (successor, letters); letters on no move have no successor
Posts = list[list[tuple[int, Guard]]]  # per state: (bit of the successor set, letters)


def _set_name(names: tuple[str, ...], states: int) -> str:
    """The name of a subset-construction state: its NBA states' names in braces."""
    return "{" + ", ".join(names[q] for q in bits(states)) + "}"


def _breakpoint_name(names: tuple[str, ...], r: int, b: int, suffix: str = "") -> str:
    """`({R} | {B})` for a breakpoint state, `suffix` naming the level where there are several."""
    return f"({_set_name(names, r)} | {_set_name(names, b)}){suffix}"


def to_ldba(formula: Formula | str) -> LDBA:
    """The LDBA of `formula` (a `Formula` or its text in Spot syntax)."""
    f = as_formula(formula)
    text = to_spot(f)
    candidates = []
    try:
        candidates.append(ldba_of_dfa(to_dfa(f)))
    except NotObligationError:
        pass
    # an obligation has its minimal weak DBA already: its NBA is tried in one order only
    nbas = nbas_of(f, every_order=not candidates)
    deterministic = [a for a in nbas if a.is_deterministic]
    if deterministic:
        candidates.append(ldba_of_nba(min(deterministic, key=lambda a: len(a.names)), text))
    if not candidates:
        # the smallest NBA, its initial component over the NBA's subsets and over the TGBA's,
        # with and without settled states (no variant always gives the smaller LDBA).
        # Measured on the DAC and BEEM patterns, the identity order's NBA and the generalised
        # construction (`semi_determinize_tgba`) never gave a smaller one beside these, so
        # they are not built.
        smallest = min(nbas, key=nba_size)
        tgba = tgba_of(f)
        # variants that cannot differ are not built: nothing to settle, or one NBA state
        # per TGBA state (the two subset constructions are the same)
        settles = (False, True) if _settled(smallest) else (False,)
        one_to_one = sorted(smallest.origins) == [1 << t for t in range(len(tgba.names))]
        overs = (None,) if one_to_one else (None, tgba)
        # first a deterministic Buchi automaton where the breakpoint construction on every
        # run gives one the product check proves complete (`breakpoint_dba`): where there is
        # one, a variant whose initial component alone outgrows it is given up (the subset
        # constructions are exponential: G(p0 -> F(p1 & F(p2 & ... F p5))) has a DBA)
        dba = breakpoint_dba(smallest, tgba, text, max(DBA_LIMIT, 8 * len(smallest.names)))
        bound = len(dba.states) if dba is not None else None
        candidates = [
            a for over in overs for settle in settles
            if (a := semi_determinize(smallest, text, over, settle, tgba, bound)) is not None
        ]
        if dba is not None:
            candidates.append(dba)  # last: on ties the semi-deterministic one is kept
    # the smallest; on ties the first (the DFA's residual names read best)
    return min(candidates, key=lambda a: len(a.states))


def clear_caches() -> None:
    """Forget the memoised TGBAs and DFAs (for benchmarks that time each formula afresh)."""
    tgba_of.cache_clear()
    dfa_cache_clear()


def ldba_of_dfa(dfa: DFA) -> LDBA:
    """The minimal weak DBA as an LDBA: Buchi states = states of accepting SCCs.

    A run of a weak automaton ends in one SCC, so it visits accepting states infinitely often
    iff that SCC is accepting. The violation sink (no accepting future) is dropped.
    """
    keep = [q for q in range(len(dfa.states)) if dfa.status[q] is not Status.VIOLATED]
    if dfa.initial not in keep:
        keep = [dfa.initial]
    renum = {old: new for new, old in enumerate(keep)}
    edges = [
        Edge(renum[q], renum[t], g) for q in keep for t, g in dfa.delta[q].pairs if t in renum
    ]
    return LDBA(
        atoms=dfa.atoms,
        states=tuple(dfa.states[q] for q in keep),
        initial=renum[dfa.initial],
        edges=tuple(sorted(edges, key=lambda e: (e.source, e.target))),
        epsilon=(),
        accepting=frozenset(renum[q] for q in dfa.accepting if q in renum),
        accepting_component=frozenset(range(len(keep))),
        formula=dfa.formula,
    )


def ldba_of_nba(nba: NBA, text: str = "") -> LDBA:
    """The NBA itself when it is deterministic, else its breakpoint semi-determinisation."""
    if nba.is_deterministic:
        n = len(nba.names)
        return LDBA(
            atoms=nba.atoms,
            states=nba.names,
            initial=nba.initial,
            edges=_edges(nba.succ, nba.alg),
            epsilon=(),
            accepting=nba.accepting,
            accepting_component=frozenset(range(n)),
            formula=text,
        )
    ldba = semi_determinize(nba, text)
    assert ldba is not None  # None only where a size limit is given
    return ldba


def semi_determinize(
    nba: NBA,
    text: str = "",
    over: TGBA | None = None,
    settle: bool = False,
    tgba: TGBA | None = None,
    limit: int | None = None,
) -> LDBA | None:
    """Step 3 of the module docstring (Courcoubetis & Yannakakis breakpoint construction).

    With `over`, the TGBA that `nba` degeneralises (its `origins` name the TGBA state of each
    NBA state), the initial component is the subset construction of the TGBA instead: a set T
    of TGBA states, the projection of the NBA's subset (one state per TGBA state, not one per
    level copy), so never more states. The jumps from T go to the accepting NBA states with an
    origin in T. Sound: an NBA state has the language of each of its origins (the counter
    construction only delays acceptance; the quotients merge states of equal language), and
    the prefix read reaches that origin. Complete: every NBA state that a run reaches has an
    origin in T (runs of the quotients are images of runs of the degeneralisation), so the
    jumps along an accepting run are all there and the argument of the module docstring holds.

    With `settle`, a subset state also loses the states whose language a settled member's
    holds (syntactic implication between TGBA states: those of `tgba`, by default `over`,
    through the NBA's origins): the jump to that member's copy accepts all they would. The
    same implications prune the jumps' breakpoint automata where that is checked complete
    (`_breakpoints`); without a TGBA neither happens. With `limit`, None as soon as the
    initial component has more states than that (the LDBA would be larger).
    """
    tgba = tgba or over
    parts = components(nba.graph())
    # the accepting component follows only runs that stay in the SCC of the jump (see module)
    post_in = _inside_posts(nba, parts)
    final = mask_of(q for q in nba.accepting if parts.cyclic[parts.of[q]])
    settled = _settled(nba, parts, post_in) if settle else 0
    built = _initial_component(nba, over, tgba, final, settled, limit)
    if built is None:
        return None
    subsets, sub_rows, targets, names = built

    # accepting component: breakpoints reached by the jumps
    bigger = _bigger(nba, tgba) if tgba is not None else None
    pairs, jumps, pair_rows = _breakpoints(targets, post_in, final, parts, nba, bigger)
    accepting = {
        j for j, (r, b, _) in enumerate(pairs.items)
        if (b == r and r) or (b == COPY and r & final)
    }

    def pair_name(r: int, b: int) -> str:
        return nba.names[bits(r)[0]] if b == COPY else _breakpoint_name(nba.names, r, b)

    return _assemble(
        nba.atoms,
        [_set_name(names, s) for s in subsets],
        sub_rows,
        jumps,
        [pair_name(r, b) + (" '" if pruned else "") for r, b, pruned in pairs.items],
        pair_rows,
        accepting,
        text,
    )


def _initial_component(
    nba: NBA, over: TGBA | None, tgba: TGBA | None, final: int, settled: int,
    limit: int | None,
) -> tuple[list[int], list[Moves], list[int], tuple[str, ...]] | None:
    """The subset construction, of the NBA or of the TGBA `over`, and the jump targets of each
    subset (NBA states, a bitmask) and the names its members come from (`semi_determinize`);
    None where it grows past `limit`."""
    alg = nba.alg
    if over is None:
        post_all: Posts = [[(1 << t, g) for t, g in row] for row in nba.succ]
        covered = _covered_nba(nba, tgba, settled) if tgba is not None and settled else None
        built = _subset_construction(1 << nba.initial, post_all, alg, settled, covered, limit)
        if built is None:
            return None
        subsets, sub_rows = built
        return subsets, sub_rows, [s & (final | settled) for s in subsets], nba.names
    if len(nba.origins) != len(nba.names):
        raise ValueError("semi_determinize over a TGBA needs the NBA's origins")
    # a TGBA state with NBA copies, all of them settled, is settled (one with none, which
    # the NBA's reductions merged away, moves on: its successors may have copies)
    settled_t = 0
    for t in range(len(over.names)) if settled else ():
        copies = [q for q in range(len(nba.names)) if nba.origins[q] >> t & 1]
        if copies and all(settled >> q & 1 for q in copies):
            settled_t |= 1 << t
    post_tgba: Posts = [[(1 << t, g) for t, _, g in row] for row in over.succ]
    covered = [i & settled_t for i in over.implied] if settled_t else None
    built = _subset_construction(1 << over.initial, post_tgba, alg, settled_t, covered, limit)
    if built is None:
        return None
    subsets, sub_rows = built
    targets = [
        mask_of(
            q for q in range(len(nba.names))
            if nba.origins[q] & s and (final >> q & 1 or nba.origins[q] & s & settled_t)
        )
        for s in subsets
    ]
    return subsets, sub_rows, targets, over.names


def _inside_posts(nba: NBA, parts: Components) -> Posts:
    """Each NBA state's moves inside its own SCC, as (successor bit, letters)."""
    return [
        [(1 << t, g) for t, g in row if parts.of[t] == parts.of[q]]
        for q, row in enumerate(nba.succ)
    ]


def _deterministic_sccs(parts: Components, post_in: Posts, alg: Booleans) -> list[bool]:
    """Per SCC, whether the moves inside it are deterministic (pairwise disjoint per state)."""
    det = [True] * len(parts.members)
    for q, row in enumerate(post_in):
        union = alg.false
        for _, g in row:
            if union & g != alg.false:
                det[parts.of[q]] = False
            union = union | g
    return det


def _origin_implied(nba: NBA, tgba: TGBA) -> list[int]:
    """Per NBA state, the TGBA states its origins imply (`TGBA.implied`), as a bitmask."""
    implied = tgba.implied
    out = []
    for q in range(len(nba.names)):
        m = 0
        for x in bits(nba.origins[q]):
            m |= implied[x]
        out.append(m)
    return out


def _covered_nba(nba: NBA, tgba: TGBA, settled: int) -> list[int] | None:
    """Per NBA state q, the settled states other than q whose language holds q's: a copy of
    the same TGBA state (equal languages), or one whose origin q's origin implies."""
    n = len(nba.names)
    if len(nba.origins) != n:
        return None
    holds = [o | i for o, i in zip(nba.origins, _origin_implied(nba, tgba), strict=True)]
    return [mask_of(z for z in bits(settled) if z != q and nba.origins[z] & holds[q])
            for q in range(n)]


def _settled(
    nba: NBA, parts: Components | None = None, post_in: Posts | None = None
) -> int:
    """The states of bottom SCCs (no move leaves them) in which the NBA is deterministic: a
    run that enters one stays, on the one path the letters give, so a jump to a copy of the
    state it entered follows it exactly, accepting or not yet. The initial component offers
    that jump where the state appears and tracks it no further."""
    if parts is None or post_in is None:
        parts = components(nba.graph())
        post_in = _inside_posts(nba, parts)
    det = _deterministic_sccs(parts, post_in, nba.alg)
    bottom = [True] * len(parts.members)
    for q, row in enumerate(nba.succ):
        c = parts.of[q]
        if any(parts.of[t] != c for t, _ in row):
            bottom[c] = False
    return mask_of(
        q for q in range(len(nba.names))
        if det[parts.of[q]] and bottom[parts.of[q]] and parts.cyclic[parts.of[q]]
    )


COPY = -1  # marks an accepting-component state that copies one NBA state (no breakpoint)


def _breakpoints(
    targets: list[int],
    post_in: Posts,
    final: int,
    parts: Components,
    nba: NBA,
    bigger: list[int] | None = None,
) -> tuple[Numbering[tuple[int, int, bool]], list[list[int]], list[Moves]]:
    """The breakpoint states (R, B, pruned) reached by the jumps, the jumps of each
    initial-component state (to the NBA states in its bitmask of `targets`), and their
    moves. `post_in` keeps each NBA state's SCC only.

    With `bigger` (per NBA state, the states whose languages hold its own), a jump target q
    whose *pruned* breakpoint automaton (runs inside a bigger state's language not followed,
    as in `breakpoint_dba`) accepts every word that q accepts inside its SCC, checked by
    `_nba_included`, jumps into that one instead (flag `pruned`). Sound, as every breakpoint
    automaton over a subset of the runs; complete: an accepting run jumps at one of its
    accepting states q, either checked (then the pruned automaton accepts what q does) or
    not (then the plain ones at the run's later accepting states do, by the module's
    argument, which only needs those jumps)."""
    alg = nba.alg
    # An SCC in which the NBA is already deterministic needs no breakpoint: the jump goes to a
    # copy of the state (pair (q, COPY)) that follows the SCC's only run (as Seminator does).
    det = _deterministic_sccs(parts, post_in, alg)

    def step(r: int, b: int, pruned: bool) -> list[tuple[tuple[int, int], Guard]]:
        if b == COPY:
            return [((r2, COPY), g) for r2, g in partition(_post_items(r, post_in), alg) if r2]
        return _breakpoint_step(r, b, post_in, final, alg, bigger if pruned else None)

    checked: dict[int, bool] = {}

    def prunes(q: int) -> bool:
        if bigger is None or not any(bigger):
            return False
        if q not in checked:
            checked[q] = _pruned_complete(q, post_in, final, nba, bigger)
        return checked[q]

    pair: Numbering[tuple[int, int, bool]] = Numbering()
    jumps = [
        [
            pair((1 << q, COPY, False) if det[parts.of[q]] else (1 << q, 0, prunes(q)))
            for q in bits(s)
        ]
        for s in targets
    ]
    pair_rows: list[Moves] = []
    while len(pair_rows) < len(pair.items):
        r, b, pruned = pair.items[len(pair_rows)]
        moves = [((r2, b2, pruned), g) for (r2, b2), g in step(r, b, pruned)]
        pair_rows.append([(pair(p), g) for p, g in _by_first_letter(moves, alg)])
    return pair, jumps, pair_rows


def _breakpoint_step(
    r: int, b: int, posts: Posts, final: int, alg: Booleans, bigger: list[int] | None = None
) -> list[tuple[tuple[int, int], Guard]]:
    """The moves of the breakpoint state (R, B) (module docstring, step 3), merged per
    successor; with `bigger`, the runs inside a bigger member's language dropped from R'."""
    n = len(posts)
    low = (1 << n) - 1
    # R' on the low bits, the successors of the base on the high ones, in one split
    base = 0 if b == r else b
    items = _post_items(r, posts) + _post_items(base, posts, shift=n)
    moves = []
    for both, g in partition(items, alg):
        r2 = both & low
        if bigger is not None:
            r2 = mask_of(q for q in bits(r2) if not bigger[q] & r2)
        if r2:
            moves.append(((r2, ((both >> n) | (r2 & final)) & r2), g))
    return list(merge(moves, alg).items())


def _pruned_complete(q: int, post_in: Posts, final: int, nba: NBA, bigger: list[int]) -> bool:
    """Whether the pruned breakpoint automaton from ({q}, {}) accepts every word q accepts
    inside its SCC (`_nba_included`; no, where it has over _CHECK_LIMIT states)."""
    local: Numbering[tuple[int, int]] = Numbering()
    local((1 << q, 0))
    rows: list[Moves] = []
    while len(rows) < len(local.items) <= _CHECK_LIMIT:
        r, b = local.items[len(rows)]
        moves = _breakpoint_step(r, b, post_in, final, nba.alg, bigger)
        rows.append([(local(p), g) for p, g in moves])
    if len(rows) < len(local.items):
        return False
    inside = replace(
        nba, initial=q, succ=tuple(tuple((_bit_index(t), g) for t, g in row) for row in post_in)
    )
    acc = {j for j, (r, b) in enumerate(local.items) if b == r and r}
    return _nba_included(inside, rows, acc)


_CHECK_LIMIT = 64  # states of a pruned breakpoint automaton built to check a jump target


def _bit_index(bit: int) -> int:
    return bit.bit_length() - 1


def _post_items(states: int, posts: Posts, shift: int = 0) -> list[tuple[int, Guard]]:
    """The moves of a set of states as (successor bit << shift, letters), for `partition`."""
    return [(bit << shift, g) for q in bits(states) for bit, g in posts[q]]


def _by_first_letter(moves: Sequence[tuple[object, Guard]], alg: Booleans) -> list:
    """The moves in the order of their smallest letters: new states get numbers in the order
    a letter-by-letter construction met them."""
    return sorted(moves, key=lambda m: alg.min_letter(m[1]))


def _assemble(
    atoms: tuple[str, ...],
    sub_names: list[str],
    sub_rows: list[Moves],
    jumps: list[list[int]],
    acc_names: list[str],
    acc_rows: list[Moves],
    acc_states: set[int],
    text: str,
) -> LDBA:
    """Both components as one LDBA, without the states that reach no accepting cycle.

    Rows give the moves (successor, letters); accepting-component indices in `jumps`,
    `acc_rows` and `acc_states` count from 0 within that component.
    """
    m = len(sub_rows)
    total = m + len(acc_rows)
    rows = [list(row) for row in sub_rows] + [[(t + m, g) for t, g in row] for row in acc_rows]
    eps = [[p + m for p in js] for js in jumps] + [[] for _ in acc_rows]
    graph = [sorted({t for t, _ in rows[s]} | set(eps[s])) for s in range(total)]
    accepting = {m + j for j in acc_states}
    parts = components(graph)
    live = live_states(parts, graph, buchi_accepting(parts, accepting))
    live[0] = True
    keep = [s for s in range(total) if live[s]]
    start = [int(s in accepting) + 2 * (s >= m) for s in keep]
    alg = _alg_of(rows, atoms)
    reps, target, accepts = _merge_bisimilar(keep, rows, eps, start, alg)
    edges = [
        [(target(t), g) for t, g in rows[s] if target(t) >= 0] for s in reps
    ]
    epsilon = sorted({(i, target(p)) for i, s in enumerate(reps) for p in eps[s] if live[p]})
    names = [sub_names[s] if s < m else acc_names[s - m] for s in reps]
    in_acc = [s >= m for s in reps]
    edges, epsilon, kept = _skip_waiting_rooms(edges, epsilon, in_acc)
    return LDBA(
        atoms=atoms,
        states=unique_names([names[i] for i in kept]),
        initial=0,
        edges=_edges(edges, alg),
        epsilon=tuple(epsilon),
        accepting=frozenset(j for j, i in enumerate(kept) if accepts[i]),
        accepting_component=frozenset(j for j, i in enumerate(kept) if in_acc[i]),
        formula=text,
    )


def _skip_waiting_rooms(
    edges: list[list[tuple[int, Guard]]], epsilon: list[tuple[int, int]], in_acc: list[bool]
) -> tuple[list[list[tuple[int, Guard]]], list[tuple[int, int]], list[int]]:
    """Initial-component states without letter-moves and with one epsilon-move (a set of
    settled states with one jump, such as {true}) only wait for that jump: the moves into one
    go straight to its target instead (a letter-move into the accepting component; the
    letter-moves stay deterministic), and it goes. The initial state stays. Returns the
    moves, the epsilon-moves and the old numbers of the states kept, all renumbered."""
    n = len(edges)
    jumps: dict[int, list[int]] = {}
    for src, dst in epsilon:
        jumps.setdefault(src, []).append(dst)
    skip = {
        i: jumps[i][0] for i in range(1, n)
        if not in_acc[i] and not edges[i] and len(jumps.get(i, ())) == 1
    }
    if not skip:
        return edges, epsilon, list(range(n))
    kept = [i for i in range(n) if i not in skip]
    new = {old: j for j, old in enumerate(kept)}
    out = [[(new[skip.get(t, t)], g) for t, g in edges[i]] for i in kept]
    eps = sorted((new[src], new[dst]) for src, dst in epsilon if src not in skip)
    return out, eps, kept


def _alg_of(rows: Sequence[Moves], atoms: tuple[str, ...]) -> Booleans:
    """The representation of the rows' guards (the default one where there are none)."""
    first = [g for row in rows for _, g in row[:1]][:1]
    return alphabet_of(first, len(atoms)) if first else alphabet(len(atoms))


def _merge_bisimilar(
    keep: list[int], rows: list[Moves], eps: list[list[int]], start: list[int], alg: Booleans
) -> tuple[list[int], Callable[[int], int], list[bool]]:
    """Merge bisimilar states among `keep` (same `start` block: component and acceptance, the
    acceptance of a state on no cycle being free (`bisimulation_up_to_transients`);
    equivalent successors on every letter and epsilon): the language stays, and both
    components stay deterministic. Returns one representative per block (the first, so the
    initial state stays first), the new number of each old state (-1: none, or dropped) and
    whether each representative accepts."""
    pos = {s: q for q, s in enumerate(keep)}

    def sig(q: int, block: list[int]) -> tuple[object, ...]:
        s = keep[q]
        moves = merge([(block[pos[t]], g) for t, g in rows[s] if t in pos], alg)
        return frozenset(moves.items()), frozenset(block[pos[p]] for p in eps[s] if p in pos)

    succ = [
        [pos[t] for t, _ in rows[s] if t in pos] + [pos[p] for p in eps[s] if p in pos]
        for s in keep
    ]
    block, start = bisimulation_up_to_transients(len(keep), start, lambda b: b ^ 1, succ, sig)
    first: dict[int, int] = {}
    for q, b in enumerate(block):
        first.setdefault(b, q)
    reps = sorted(first.values())
    new_of = {block[q]: i for i, q in enumerate(reps)}

    def target(t: int) -> int:
        return new_of[block[pos[t]]] if t in pos else -1

    return [keep[q] for q in reps], target, [bool(start[q] & 1) for q in reps]


def _subset_construction(
    start: int,
    posts: Posts,
    alg: Booleans,
    settled: int = 0,
    covered: list[int] | None = None,
    limit: int | None = None,
) -> tuple[list[int], list[Moves]] | None:
    """Reachable subsets from `start` and their moves (index of the successor subset); the
    states in `settled` have no moves here (their jumps follow them), and a state whose
    `covered` mask meets another member of its set leaves it (that member's jump accepts all
    it would; of two that cover each other, the first stays). None once there are more than
    `limit` subsets."""

    def trim(states: int) -> int:
        if covered is not None:
            for q in bits(states):
                if covered[q] & states & ~(1 << q):
                    states &= ~(1 << q)
        return states

    start = trim(start)
    subsets = [start]
    index = {start: 0}
    rows: list[Moves] = []
    i = 0
    while i < len(subsets):
        row: Moves = []
        moving = subsets[i] & ~settled
        for t, g in _by_first_letter(partition(_post_items(moving, posts), alg), alg):
            t = trim(t)
            if not t:
                continue
            if t not in index:
                index[t] = len(subsets)
                subsets.append(t)
                if limit is not None and len(subsets) > limit:
                    return None
            row.append((index[t], g))
        rows.append(row)
        i += 1
    return subsets, rows


def _edges(rows: Sequence[Sequence[tuple[int, Guard]]], alg: Booleans) -> tuple[Edge, ...]:
    """Merged edges (one per state pair, sorted) of per-state moves."""
    guards = merge([((q, t), g) for q, row in enumerate(rows) for t, g in row], alg)
    return tuple(Edge(s, t, g) for (s, t), g in sorted(guards.items(), key=lambda p: p[0]))


def semi_determinize_tgba(tgba: TGBA, text: str = "") -> LDBA:
    """Generalised breakpoint construction on the TGBA itself (no degeneralisation first).

    Accepting-component states are (R, B, i): R the TGBA states reached since the jump, B those
    reached by a path that took a transition with mark i since the last breakpoint. When B == R
    (a breakpoint for mark i) the next level i + 1 (mod k) starts from B = {}; the states with
    B == R != {} at level k - 1 are the Buchi states. Jumps go to ({q}, {}, 0) for the TGBA
    states q of accepting SCCs only, and R, B follow only transitions inside q's SCC: an
    accepting run ends in one accepting SCC.
    """
    k = max(tgba.num_marks, 1)
    alg, n = tgba.alg, len(tgba.names)
    _, parts, good = tgba.accepting_components()
    post_all, post_in, post_mark = _marked_posts(tgba, parts, k)
    in_good = mask_of(s for s in range(n) if good[parts.of[s]])
    built = _subset_construction(1 << tgba.initial, post_all, alg)
    assert built is not None  # no limit
    subsets, sub_rows = built

    triple: Numbering[tuple[int, int, int]] = Numbering()
    jumps = [[triple((1 << q, 0, 0)) for q in bits(s & in_good)] for s in subsets]
    rows_acc: list[Moves] = []
    low = (1 << n) - 1
    while len(rows_acc) < len(triple.items):
        r, b, level = triple.items[len(rows_acc)]
        if b == r:
            level, base = (level + 1) % k, 0
        else:
            base = b
        # R' on the low bits; B' = post(base) | post_mark[level](R) on the high ones
        items = (
            _post_items(r, post_in)
            + _post_items(base, post_in, shift=n)
            + _post_items(r, post_mark[level], shift=n)
        )
        moves = [
            ((both & low, both >> n, level), g)
            for both, g in partition(items, alg) if both & low
        ]
        rows_acc.append([(triple(t), g) for t, g in _by_first_letter(moves, alg)])
    triples = triple.items
    accepting = {j for j, (r, b, level) in enumerate(triples) if b == r and r and level == k - 1}
    return _assemble(
        tgba.atoms,
        [_set_name(tgba.names, s) for s in subsets],
        sub_rows,
        jumps,
        [_breakpoint_name(tgba.names, r, b, f" [{i}]" if k > 1 else "") for r, b, i in triples],
        rows_acc,
        accepting,
        text,
    )


def _marked_posts(tgba: TGBA, parts: Components, k: int) -> tuple[Posts, Posts, list[Posts]]:
    """Moves per state as (successor bit, letters): all, inside the state's SCC, and inside
    the SCC on a transition with mark i (every transition when the TGBA has no marks)."""
    n = len(tgba.names)
    post_all: Posts = [[] for _ in range(n)]
    post_in: Posts = [[] for _ in range(n)]
    post_mark: list[Posts] = [[[] for _ in range(n)] for _ in range(k)]
    for s in range(n):
        for t, m, g in tgba.succ[s]:
            post_all[s].append((1 << t, g))
            if parts.of[t] != parts.of[s]:
                continue
            post_in[s].append((1 << t, g))
            for i in range(k):
                if tgba.num_marks == 0 or m >> i & 1:
                    post_mark[i][s].append((1 << t, g))
    return post_all, post_in, post_mark


DBA_LIMIT = 32  # states of a breakpoint DBA candidate at least (8 per NBA state beyond)


def breakpoint_dba(nba: NBA, tgba: TGBA, text: str = "", limit: int = 64) -> LDBA | None:
    """A deterministic Buchi automaton of the NBA's language with at most `limit` states, or
    None where this does not find one: the breakpoint construction of the module docstring
    started at the initial state and following every run (no jump, no SCC restriction), all
    of it accepting component.

    Runs whose state's language lies inside that of another state of the same set are not
    followed (the TGBA's syntactic implications between the NBA states' origins, `TGBA.implied`):
    in G(a -> F(b & X F c)), a run that keeps putting off b beside one that took b and waits
    for c would keep the sets from ever being breakpoints. Sound whatever is pruned (B == R
    infinitely often gives, by Konig's lemma, a run through F infinitely often among the runs
    followed), but complete only for some NBAs (and only DBA-recognisable languages): so
    completeness is checked, not assumed (`_nba_included`), and the candidate kept only then.
    """
    alg = nba.alg
    bigger = _bigger(nba, tgba)
    post: Posts = [[(1 << t, g) for t, g in row] for row in nba.succ]
    final = mask_of(nba.accepting)
    pair: Numbering[tuple[int, int]] = Numbering()
    pair((1 << nba.initial, 0))
    rows: list[Moves] = []
    while len(rows) < len(pair.items):
        if len(pair.items) > limit:
            return None
        r, b = pair.items[len(rows)]
        moves = _breakpoint_step(r, b, post, final, alg, bigger)
        rows.append([(pair(p), g) for p, g in _by_first_letter(moves, alg)])
    accepting = {j for j, (r, b) in enumerate(pair.items) if b == r and r}
    if not _nba_included(nba, rows, accepting):
        return None
    names = [_breakpoint_name(nba.names, r, b) for r, b in pair.items]
    ldba = _assemble(nba.atoms, [], [], [], names, rows, accepting, text)
    return ldba if len(ldba.states) <= limit else None


def _bigger(nba: NBA, tgba: TGBA) -> list[int]:
    """Per NBA state q, the states s whose languages hold q's by the TGBA's syntactic
    implications between their origins (`TGBA.implied`); of two equal ones, the first is the
    bigger. All zero where the NBA has no origins."""
    n = len(nba.names)
    if len(nba.origins) != n:
        return [0] * n
    origin_implied = _origin_implied(nba, tgba)
    # of two states of equal language, the one whose formula has more members (more of the
    # progress made is written in it), then the later one, is the bigger: pruning the one
    # that has made progress on an obligation keeps a run that never does
    size = [
        max((bin(tgba.masks[x]).count("1") for x in bits(nba.origins[q])), default=0)
        for q in range(n)
    ]
    bigger = [0] * n
    for q in range(n):
        for s in range(n):
            if s != q and nba.origins[s] & origin_implied[q]:
                if not nba.origins[q] & origin_implied[s] or (size[s], s) > (size[q], q):
                    bigger[q] |= 1 << s
    return bigger


def _nba_included(nba: NBA, rows: Sequence[Moves], accepting: set[int]) -> bool:
    """Whether every word the NBA accepts is accepted by the deterministic Buchi automaton
    `rows` (initial state 0; a move on every letter on which some run of the NBA it follows
    goes on, as the breakpoint construction gives). A counterexample is an accepting cycle of
    the NBA along which the deterministic run avoids its accepting states: a cycle through an
    NBA-accepting state in the reachable product, restricted to the DBA's rejecting states."""
    alg = nba.alg
    pairs: Numbering[tuple[int, int]] = Numbering()
    pairs((nba.initial, 0))
    succ: list[list[int]] = []
    while len(succ) < len(pairs.items):
        q, d = pairs.items[len(succ)]
        succ.append([
            pairs((t, d2)) for t, g in nba.succ[q] for d2, h in rows[d] if g & h != alg.false
        ])
    rejecting = [d not in accepting for _, d in pairs.items]
    graph = [
        [t for t in row if rejecting[t]] if rejecting[v] else [] for v, row in enumerate(succ)
    ]
    parts = components(graph)
    return not any(
        parts.cyclic[c] and rejecting[comp[0]]
        and any(pairs.items[v][0] in nba.accepting for v in comp)
        for c, comp in enumerate(parts.members)
    )
