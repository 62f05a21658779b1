"""Degeneralisation with a chosen mark order and the level cache, and the direct-simulation
reduction (issue 13, ltl2rm.nba).

Every NBA `nbas_of` builds (each mark order, without and with the level cache, then reduced by
simulation) accepts exactly the models, checked against the lasso oracle; the simulation is
checked on an automaton small enough to work out by hand; the order changes the size, and
`to_ldba` keeps what the smaller NBAs buy on the specification patterns.
"""

from __future__ import annotations

import itertools
import random
import zlib
from pathlib import Path
from dataclasses import replace
from types import SimpleNamespace

import pytest
from oracle import ldba_accepts, random_formula, random_lasso, read_formulas, satisfies

from ltl2rm import parse, to_ldba
from ltl2rm.automata import Edge
from ltl2rm.boolean import alphabet
from ltl2rm.nba import (
    NBA,
    degeneralize,
    direct_simulation,
    nba_of,
    reduce_nba,
    simulation_reduce,
    tgba_of,
)

DATA = Path(__file__).parent / "data"
PATTERNS = read_formulas(DATA / "dac_patterns.ltl") + read_formulas(DATA / "p_patterns.ltl")


def as_automaton(nba: NBA) -> SimpleNamespace:
    """The NBA in the shape the oracle reads (edges, no epsilon-moves)."""
    edges = [Edge(q, t, g) for q, row in enumerate(nba.succ) for t, g in row]
    return SimpleNamespace(atoms=nba.atoms, initial=nba.initial, edges=edges, epsilon=(),
                           accepting=nba.accepting)


def every_degeneralisation(text: str) -> list[NBA]:
    """Each order, without and with the cache, before and after the simulation reduction."""
    tgba = tgba_of(parse(text))
    plain = [
        reduce_nba(degeneralize(tgba, order, cache))
        for cache in (False, True)
        for order in itertools.permutations(range(tgba.num_marks))
    ]
    return plain + [simulation_reduce(a) for a in plain]


def _agree(text: str, nbas: list[NBA], lassos: int, seed: int) -> None:
    f = parse(text)
    atoms = sorted(f.atoms())
    rng = random.Random(seed)
    autos = [as_automaton(a) for a in nbas]
    for _ in range(lassos):
        prefix, loop = random_lasso(rng, atoms)
        expected = satisfies(f, prefix, loop)
        for i, a in enumerate(autos):
            assert ldba_accepts(a, prefix, loop) is expected, (text, i, prefix, loop)


@pytest.mark.parametrize("text", [p for p in PATTERNS if tgba_of(parse(p)).num_marks >= 2])
def test_every_order_with_and_without_the_cache_accepts_the_models(text):
    _agree(text, every_degeneralisation(text), lassos=40, seed=zlib.crc32(text.encode()))


def test_random_formulas_every_order():
    rng = random.Random(13)
    checked = 0
    while checked < 60:
        f = random_formula(rng, 4)
        if tgba_of(f).num_marks < 2:
            continue
        checked += 1
        _agree(str(f), every_degeneralisation(str(f)), lassos=15, seed=checked)


def test_the_order_changes_the_size_and_nba_of_keeps_the_smallest():
    # G(a -> F b) & G F c: counting F c's mark first gives 4 states, F b's first 5 (6 before
    # the transient initial copy could merge with its accepting partner)
    tgba = tgba_of(parse("G(a -> F b) & G F c"))
    sizes = sorted({len(reduce_nba(degeneralize(tgba, o)).names) for o in [(0, 1), (1, 0)]})
    assert sizes == [4, 5]
    assert len(nba_of(parse("G(a -> F b) & G F c")).names) == 4


def test_the_pattern_totals():
    """The LDBA totals bench/compile.py reports (445 and 98 with the identity order only, 401
    and 79 with every order and simulation, 355 and 74 with the initial component over the
    TGBA, 322 and 74 with the W and M rewrites of the suspension closure, 307 and 66 once
    transient states could take their partner's acceptance, 294 and 66 with settled states,
    284 and 66 with the pruned breakpoint DBA; then waiting rooms skipped and subsets trimmed
    by settled states, and a TGBA state without NBA copies no longer taken for settled: 284
    (23: 9 -> 7; 50, 55: 12 -> 13); pruned jump automata where complete: 278 (41: 17 -> 11),
    the issue's target (1.3 x 214 = 278.2)."""
    dac = read_formulas(DATA / "dac_patterns.ltl")
    p = read_formulas(DATA / "p_patterns.ltl")
    assert sum(len(to_ldba(t).states) for t in dac) == 278
    assert sum(len(to_ldba(t).states) for t in p) == 66


def _hand_nba() -> NBA:
    """0 -true-> 1, 0 -a-> 2; 1 accepting, loops on true; 2 accepting, loops on a.

    1 simulates 2 (both accepting; 2's loop on a is matched by 1's loop), 2 does not simulate
    1 (1 moves on !a, 2 cannot); 1 simulates 0 as well (1's loop matches both of 0's moves),
    and 0 simulates neither (it is not accepting)."""
    alg = alphabet(1)
    a = alg.var(0)
    return NBA(atoms=("a",), names=("q0", "q1", "q2"), initial=0,
               succ=(((1, alg.true), (2, a)), ((1, alg.true),), ((2, a),)),
               accepting=frozenset({1, 2}), alg=alg)


def test_direct_simulation_by_hand():
    sim = direct_simulation(_hand_nba())
    assert sim == [0b011, 0b010, 0b110]  # q0 by q0, q1; q1 by q1; q2 by q1, q2


def test_the_move_to_the_little_brother_goes_and_its_state_with_it():
    out = simulation_reduce(_hand_nba())
    assert out.names == ("q0", "q1")
    assert [[t for t, _ in row] for row in out.succ] == [[1], [1]]
    assert out.accepting == frozenset({1})


def test_origins_follow_the_copies_and_the_quotients():
    """Each NBA state names the TGBA states it was made from: the level copies of the counter
    construction, and the union of the merged states after bisimulation and simulation."""
    f = parse("G(p0 -> F(p1 & X F p2))")
    tgba = tgba_of(f)
    raw = degeneralize(tgba)
    for q, name in enumerate(raw.names):
        (origin,) = [s for s in range(len(tgba.names)) if raw.origins[q] >> s & 1]
        assert name.split(" [")[0] == tgba.names[origin]
    for a in (reduce_nba(raw), simulation_reduce(reduce_nba(raw))):
        assert len(a.origins) == len(a.names)
        assert all(0 < o < 1 << len(tgba.names) for o in a.origins)


def test_initial_component_over_the_tgba_is_its_subset_construction():
    """`semi_determinize(nba, over=tgba)`: the initial component's states are reachable sets
    of TGBA states, found here letter by letter (the 2^3 letters one at a time); of the 6 such
    sets, two are bisimilar in the LDBA and merged."""
    from ltl2rm.boolean import admits
    from ltl2rm.ldba import semi_determinize

    f = parse("G(p0 -> F(p1 & X F p2))")
    tgba = tgba_of(f)
    seen, todo = {1 << tgba.initial}, [1 << tgba.initial]
    while todo:
        s = todo.pop()
        for letter in range(8):
            t = 0
            for q in range(len(tgba.names)):
                if s >> q & 1:
                    for target, _, g in tgba.succ[q]:
                        if admits(g, letter):
                            t |= 1 << target
            if t and t not in seen:
                seen.add(t)
                todo.append(t)
    ldba = semi_determinize(nba_of(f), over=tgba)
    initial = [q for q in range(len(ldba.states)) if q not in ldba.accepting_component]
    sets = {
        "{" + ", ".join(tgba.names[q] for q in range(len(tgba.names)) if s >> q & 1) + "}"
        for s in seen
    }
    assert {ldba.states[q] for q in initial} < sets
    assert (len(initial), len(seen)) == (5, 6)
    # 16 with the NBA's own subsets (6 + 10) and no pruning; over the TGBA, whose
    # implications also prune the jumps' breakpoint automata where that is complete: 5 + 5
    assert len(semi_determinize(nba_of(f)).states) == 16
    assert len(ldba.states) == 10
    with pytest.raises(ValueError, match="origins"):
        semi_determinize(replace(nba_of(f), origins=()), over=tgba)


def test_settled_states_leave_the_initial_component():
    """`settle=True`: a state of a bottom SCC where the NBA is deterministic (here G !p0's)
    gets a jump where it appears and is tracked no further in the initial component."""
    from ltl2rm.ldba import semi_determinize

    f = parse("G !p0 | F(p0 & (!p1 W p2))")
    for over in (None, tgba_of(f)):
        plain = semi_determinize(nba_of(f), over=over)
        settled = semi_determinize(nba_of(f), over=over, settle=True)
        initial = [len(a.states) - len(a.accepting_component) for a in (plain, settled)]
        assert initial[1] < initial[0]
        assert any("G !p0" in n for n in settled.states)


def test_the_pruned_breakpoint_dba_where_it_is_complete():
    """G(p0 -> F(p1 & X F p2)) has a DBA: the breakpoint construction on every run, with the
    run that keeps putting off p1 pruned beside one waiting for p2 (its formula implies the
    other's), gives one of 5 states, and the product check proves it complete. F G a has no
    DBA and G(p0 -> F(p1 & !p2 & X(!p2 U p3))) none this way: the check says so (None)."""
    from ltl2rm.ldba import breakpoint_dba

    f = parse("G(p0 -> F(p1 & X F p2))")
    dba = breakpoint_dba(nba_of(f), tgba_of(f))
    assert dba is not None and dba.is_deterministic and len(dba.states) == 5
    assert to_ldba(f).is_deterministic and len(to_ldba(f).states) == 5
    for text in ("F G a", "G(p0 -> F(p1 & !p2 & X(!p2 U p3)))"):
        g = parse(text)
        assert breakpoint_dba(nba_of(g), tgba_of(g)) is None
    # the limit: no candidate beyond it
    assert breakpoint_dba(nba_of(f), tgba_of(f), limit=4) is None


def test_waiting_rooms_and_covered_states_leave_the_initial_component():
    """G !p0 | F(p0 & (!p1 W p2)): once p0 & p2 is read, the formula holds whatever follows.
    The subsets holding the settled state `true` lose every other member (its jump accepts
    all), and the set {true} that only waits for its jump goes: the moves into it lead to the
    accepting component's `true` instead. 9 states before, 7 now."""
    f = parse("G !p0 | F(p0 & (!p1 W p2))")
    ldba = to_ldba(f)
    assert len(ldba.states) == 7
    initial = [ldba.states[q] for q in range(len(ldba.states)) if q not in ldba.accepting_component]
    assert not any("true" in name for name in initial)
    (true,) = [q for q in ldba.accepting_component if ldba.states[q] == "true"]
    assert any(e.target == true and e.source not in ldba.accepting_component for e in ldba.edges)


def test_pruned_jump_automata_where_the_check_passes():
    """G((p0 & X F p1) -> X F(p1 & F p2)): the breakpoint automata the jumps go to follow no
    run inside a bigger state's language where `_nba_included` proves that this accepts all
    the jump's state accepts in its SCC (names marked '). 17 states before, 11 now; without
    the TGBA's implications nothing is pruned."""
    from ltl2rm.ldba import semi_determinize

    f = parse("G((p0 & X F p1) -> X F(p1 & F p2))")
    ldba = to_ldba(f)
    assert len(ldba.states) == 11
    assert any(name.endswith("'") for name in ldba.states)
    plain = semi_determinize(nba_of(f), settle=True)
    assert not any(name.endswith("'") for name in plain.states)
    rng = random.Random(41)
    for _ in range(300):
        prefix, loop = random_lasso(rng, sorted(f.atoms()))
        assert ldba_accepts(ldba, prefix, loop) is satisfies(f, prefix, loop), (prefix, loop)


def test_a_dba_found_first_bounds_the_exponential_variants():
    """G(p0 -> F(p1 & F(p2 & F(p3 & F p4)))): the pruned breakpoint DBA (28 states) is built
    first, and the semi-deterministic variants give up once their initial component outgrows
    it (446 states and 14 s before, at the start of this stop's work)."""
    from ltl2rm.ldba import semi_determinize

    f = parse("G(p0 -> F(p1 & F(p2 & F(p3 & F p4))))")
    ldba = to_ldba(f)
    assert ldba.is_deterministic and len(ldba.states) == 28
    assert semi_determinize(nba_of(f), tgba=tgba_of(f), limit=28) is None
    assert semi_determinize(nba_of(parse("G F a")), limit=28) is not None
