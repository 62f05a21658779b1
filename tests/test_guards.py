"""Guards print as small Boolean formulas that admit exactly the guard's letters."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltl2rm.guards import cover, guard_to_formula, guard_to_hoa, prime_implicants
from ltl2rm.parser import parse
from tests.strategies import eval_guard


def _eval_hoa(label: str, letter: int) -> bool:
    """HOA label of ints, t, f, ! & | (same precedence as Python's not/and/or)."""
    assert label.startswith("[") and label.endswith("]")
    body = label[1:-1]
    assert re.fullmatch(r"[0-9tf!&| ()]+", body), body
    words = {"!": "not", "&": "and", "|": "or", "t": "True", "f": "False", "(": "(", ")": ")"}
    tokens = re.findall(r"\d+|\S", body)
    expr = " ".join(str(bool(letter >> int(t) & 1)) if t.isdigit() else words[t] for t in tokens)
    return bool(eval(expr, {"__builtins__": {}}))


ATOMS = ("a", "area_b", "c", "door open")


@st.composite
def _guards(draw) -> tuple[int, tuple[str, ...]]:
    n = draw(st.integers(0, 4))
    atoms = ATOMS[:n]
    return draw(st.integers(0, (1 << (1 << n)) - 1)), tuple(sorted(atoms))


def _labels(atoms: tuple[str, ...], letter: int) -> frozenset[str]:
    return frozenset(a for i, a in enumerate(atoms) if letter >> i & 1)


@settings(max_examples=400, deadline=None)
@given(_guards())
def test_formula_admits_exactly_the_guard(case) -> None:
    guard, atoms = case
    f = parse(guard_to_formula(guard, atoms))
    for letter in range(1 << len(atoms)):
        assert eval_guard(f, _labels(atoms, letter)) == bool(guard >> letter & 1), letter


@settings(max_examples=400, deadline=None)
@given(_guards())
def test_hoa_label_admits_exactly_the_guard(case) -> None:
    guard, atoms = case
    label = guard_to_hoa(guard, atoms)
    for letter in range(1 << len(atoms)):
        assert _eval_hoa(label, letter) == bool(guard >> letter & 1), (label, letter)


@pytest.mark.parametrize(
    ("guard", "atoms", "text", "hoa"),
    [
        (0b1111, ("b", "y"), "true", "[t]"),
        (0b0000, ("b", "y"), "false", "[f]"),
        (0b0010, ("b", "y"), "b & !y", "[0&!1]"),
        (0b1101, ("g", "y"), "!g | y", "[!0 | 1]"),
        (0b1010, ("b", "y"), "b", "[0]"),
        (0b0101, ("b", "y"), "!b", "[!0]"),
        (0b0110, ("a", "b"), "(a & !b) | (!a & b)", "[0&!1 | !0&1]"),
        (0b01, (), "true", "[t]"),
        (0b10, ("door open",), '"door open"', "[0]"),
        # Every letter but all-false / all-true over 3 atoms: 3 terms suffice (not 4).
        (0b01111110, ("a", "b", "c"), "(a & !b) | (!a & c) | (b & !c)", "[0&!1 | !0&2 | 1&!2]"),
    ],
)
def test_known_guards(guard: int, atoms, text: str, hoa: str) -> None:
    assert guard_to_formula(guard, atoms) == text
    assert guard_to_hoa(guard, atoms) == hoa


def test_prime_implicants_by_hand() -> None:
    # f(a, b, c) = minterms {0, 1, 2, 5, 6, 7}: its primes are the six two-letter cubes.
    guard = sum(1 << m for m in (0, 1, 2, 5, 6, 7))
    primes = prime_implicants(guard, 3)
    assert len(primes) == 6
    assert all(bin(care).count("1") == 2 for _, care in primes)
    assert len(cover(guard, 3)) == 3  # the cyclic core needs 3 of them


def test_out_of_alphabet_guard_is_refused() -> None:
    with pytest.raises(ValueError, match="not a set of letters"):
        guard_to_formula(1 << 4, ("a", "b"))
