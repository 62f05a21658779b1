"""LTL -> limit-deterministic Buchi automaton (LDBA), the paper's Definition 3.1.

The pipeline (issue 2):

1. Core form (`ltl2rm.core`): negation normal form over {true, false, p, !p, &, |, X, U, R}.
2. LTL -> generalized Buchi -> Buchi (`ltl2rm.nba`): the very weak alternating automaton
   translation of Gastin & Oddoux, "Fast LTL to Buchi automata translation", CAV 2001, then
   degeneralisation by the counter construction.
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
   Jumping only at accepting NBA states therefore suffices.

Two shortcuts give smaller automata, with every state in the accepting component and no
epsilon-moves: an obligation formula gets its minimal weak deterministic automaton
(`ltl2rm.dfa`; the Buchi states are those of its accepting SCCs), and a deterministic NBA is
returned as it is (whichever of the two is smaller). States from which no accepting cycle is
reachable are removed in every case.
"""

from __future__ import annotations

from ltl2rm.ast import Formula
from ltl2rm.automata import DFA, LDBA, Edge, NotObligationError, Status
from ltl2rm.core import as_formula, bits, to_text
from ltl2rm.dfa import to_dfa
from ltl2rm.nba import NBA, live_states, nba_of, unique_names


def to_ldba(formula: Formula | str) -> LDBA:
    """The LDBA of `formula` (a `Formula` or its text in Spot syntax)."""
    f = as_formula(formula)
    nba = nba_of(f)
    try:
        dfa = to_dfa(f)
    except NotObligationError:
        return ldba_of_nba(nba, to_text(f))
    live = sum(1 for st in dfa.status if st is not Status.VIOLATED)
    if nba.is_deterministic and len(nba.names) < live:
        return ldba_of_nba(nba, to_text(f))
    return ldba_of_dfa(dfa)


def ldba_of_dfa(dfa: DFA) -> LDBA:
    """The minimal weak DBA as an LDBA: Buchi states = states of accepting SCCs.

    A run of a weak automaton ends in one SCC, so it visits accepting states infinitely often
    iff that SCC is accepting. The violation sink (no accepting future) is dropped.
    """
    keep = [q for q in range(len(dfa.states)) if dfa.status[q] is not Status.VIOLATED]
    if dfa.initial not in keep:
        keep = [dfa.initial]
    renum = {old: new for new, old in enumerate(keep)}
    succ = tuple(
        tuple((renum[t],) if t in renum else () for t in dfa.delta[q]) for q in keep
    )
    return LDBA(
        atoms=dfa.atoms,
        states=tuple(dfa.states[q] for q in keep),
        initial=renum[dfa.initial],
        edges=_edges(succ),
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
            edges=_edges(nba.succ),
            epsilon=(),
            accepting=nba.accepting,
            accepting_component=frozenset(range(n)),
            formula=text,
        )
    return semi_determinize(nba, text)


def semi_determinize(nba: NBA, text: str = "") -> LDBA:
    """Step 3 of the module docstring (Courcoubetis & Yannakakis breakpoint construction)."""
    letters = range(1 << len(nba.atoms))
    succ_mask = [[_mask(ts) for ts in row] for row in nba.succ]
    final = _mask(nba.accepting)

    def post(states: int, letter: int) -> int:
        out = 0
        for q in bits(states):
            out |= succ_mask[q][letter]
        return out

    # initial component: subset construction
    subsets = [1 << nba.initial]
    sub_index = {subsets[0]: 0}
    sub_rows: list[list[int]] = []
    i = 0
    while i < len(subsets):
        row = []
        for letter in letters:
            t = post(subsets[i], letter)
            if t and t not in sub_index:
                sub_index[t] = len(subsets)
                subsets.append(t)
            row.append(sub_index[t] if t else -1)
        sub_rows.append(row)
        i += 1

    # accepting component: breakpoints reached by the jumps
    pairs: list[tuple[int, int]] = []
    pair_index: dict[tuple[int, int], int] = {}

    def pair(p: tuple[int, int]) -> int:
        if p not in pair_index:
            pair_index[p] = len(pairs)
            pairs.append(p)
        return pair_index[p]

    jumps = [[pair((1 << q, 0)) for q in bits(s & final)] for s in subsets]
    pair_rows: list[list[int]] = []
    i = 0
    while i < len(pairs):
        r, b = pairs[i]
        base = 0 if b == r else b
        row = []
        for letter in letters:
            r2 = post(r, letter)
            row.append(pair((r2, post(base, letter) | (r2 & final))) if r2 else -1)
        pair_rows.append(row)
        i += 1

    # one graph over both components: subsets 0..m-1, pairs m..m+p-1
    m = len(subsets)
    total = m + len(pairs)
    rows = [[t for t in row] for row in sub_rows] + [
        [t + m if t >= 0 else -1 for t in row] for row in pair_rows
    ]
    eps = [[p + m for p in js] for js in jumps] + [[] for _ in pairs]
    graph = [sorted({t for t in rows[s] if t >= 0} | set(eps[s])) for s in range(total)]
    accepting = {m + j for j, (r, b) in enumerate(pairs) if b == r and r}

    def good(comp: list[int]) -> bool:
        has_cycle = len(comp) > 1 or comp[0] in graph[comp[0]]
        return has_cycle and any(v in accepting for v in comp)

    live = live_states(total, graph, good)
    live[0] = True
    keep = [s for s in range(total) if live[s]]
    renum = {old: new for new, old in enumerate(keep)}
    delta = tuple(tuple(renum[t] if t >= 0 and live[t] else -1 for t in rows[s]) for s in keep)

    def set_name(states: int) -> str:
        return "{" + ", ".join(nba.names[q] for q in bits(states)) + "}"

    names = [set_name(subsets[s]) for s in keep if s < m]
    for s in keep:
        if s >= m:
            r, b = pairs[s - m]
            names.append(f"({set_name(r)} | {set_name(b)})")
    return LDBA(
        atoms=nba.atoms,
        states=unique_names(names),
        initial=0,
        edges=_edges(tuple(tuple(() if t < 0 else (t,) for t in row) for row in delta)),
        epsilon=tuple((renum[s], renum[p]) for s in keep if s < m for p in eps[s] if live[p]),
        accepting=frozenset(renum[s] for s in accepting if live[s]),
        accepting_component=frozenset(renum[s] for s in keep if s >= m),
        formula=text,
    )


def _mask(states) -> int:
    out = 0
    for q in states:
        out |= 1 << q
    return out


def _edges(succ: tuple[tuple[tuple[int, ...], ...], ...]) -> tuple[Edge, ...]:
    """Merged edges (one per state pair) of a per-letter successor table."""
    guards: dict[tuple[int, int], int] = {}
    for q, row in enumerate(succ):
        for letter, targets in enumerate(row):
            for t in targets:
                guards[q, t] = guards.get((q, t), 0) | 1 << letter
    return tuple(Edge(s, t, g) for (s, t), g in sorted(guards.items()))
