"""The LDBA accepts exactly the models: lasso acceptance vs the independent oracle.

Every formula of tests/data/dac_patterns.ltl (Dwyer et al.'s specification patterns, as in
Spot's `genltl --dac-patterns`) and tests/data/p_patterns.ltl is checked on hundreds of
seeded random lassos, for the automaton `to_ldba` returns and for the breakpoint
constructions forced on its NBA (`semi_determinize`), on every NBA `nbas_of` gives with the
initial component over the TGBA (`semi_determinize(nba, over=tgba)`), with and without
settled states (`settle=True`), and on its TGBA (`semi_determinize_tgba`).
"""

from __future__ import annotations

import random
import zlib
from pathlib import Path

import pytest
from oracle import ldba_accepts, random_formula, random_lasso, read_formulas, satisfies

from ltl2rm import parse, to_ldba
from ltl2rm.nba import nba_of, nbas_of, tgba_of
from ltl2rm.ldba import breakpoint_dba, semi_determinize, semi_determinize_tgba

DATA = Path(__file__).parent / "data"
PATTERNS = read_formulas(DATA / "dac_patterns.ltl") + read_formulas(DATA / "p_patterns.ltl")


def test_the_pattern_files_are_complete():
    assert len(read_formulas(DATA / "dac_patterns.ltl")) == 55
    assert len(read_formulas(DATA / "p_patterns.ltl")) == 20


def _agree(text: str, lassos: int, seed: int) -> None:
    f = parse(text)
    atoms = sorted(f.atoms())
    rng = random.Random(seed)
    auto = to_ldba(f)
    semi = semi_determinize(nba_of(f))
    gen = semi_determinize_tgba(tgba_of(f))
    over = [semi_determinize(a, over=tgba_of(f)) for a in nbas_of(f)]
    over += [semi_determinize(a, over=o, settle=True) for a in nbas_of(f)[:2]
             for o in (None, tgba_of(f))]
    # the pruned breakpoint DBA, where its completeness check passes
    over += [d for a in nbas_of(f) if (d := breakpoint_dba(a, tgba_of(f))) is not None]
    for _ in range(lassos):
        prefix, loop = random_lasso(rng, atoms)
        expected = satisfies(f, prefix, loop)
        assert ldba_accepts(auto, prefix, loop) is expected, (text, prefix, loop)
        assert ldba_accepts(semi, prefix, loop) is expected, (text, prefix, loop, "breakpoint")
        assert ldba_accepts(gen, prefix, loop) is expected, (text, prefix, loop, "generalized")
        for i, a in enumerate(over):
            assert ldba_accepts(a, prefix, loop) is expected, (text, prefix, loop, "over", i)


@pytest.mark.parametrize("text", PATTERNS[::5])
def test_pattern_sample(text):
    _agree(text, lassos=60, seed=7)


@pytest.mark.slow
@pytest.mark.parametrize("text", PATTERNS)
def test_every_pattern_on_hundreds_of_lassos(text):
    _agree(text, lassos=200, seed=zlib.crc32(text.encode()))


def test_random_formulas_thousands_of_words():
    """Seeded random formulas over three atoms, 20 lassos each (about 4000 pairs)."""
    rng = random.Random(2024)

    def gen(depth: int):
        return random_formula(rng, depth)

    for _ in range(200):
        f = gen(4)
        ldba = to_ldba(f)
        # the initial component over the TGBA, forced (to_ldba keeps it only where smaller)
        forced = [
            semi_determinize(nba_of(f), over=over, settle=settle)
            for over in (None, tgba_of(f)) for settle in (False, True)
        ]
        dba = breakpoint_dba(nba_of(f), tgba_of(f))
        forced += [dba] if dba is not None else []
        for _ in range(20):
            prefix, loop = random_lasso(rng, ["a", "b", "c"])
            expected = satisfies(f, prefix, loop)
            assert ldba_accepts(ldba, prefix, loop) is expected, (f, prefix, loop)
            for i, a in enumerate(forced):
                assert ldba_accepts(a, prefix, loop) is expected, (f, prefix, loop, i)
