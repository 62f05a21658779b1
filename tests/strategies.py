"""Hypothesis strategies shared by the ltl2rm tests: random formulas and lasso words.

`formulas()` draws formulas over a few atoms (a bare one, an underscore one, a quoted one
with a space) with every operator of the AST; `lassos(atoms)` draws an ultimately periodic
word `prefix . loop^omega` as two tuples of label sets.
"""

from __future__ import annotations

from hypothesis import strategies as st

from ltl2rm import ast

ATOMS = ("a", "b", "area_y", "door open")

_UNARY = (ast.Not, ast.Next, ast.Finally, ast.Globally)
_BINARY = (
    ast.And, ast.Or, ast.Implies, ast.Equiv, ast.Xor,
    ast.Until, ast.WeakUntil, ast.Release, ast.StrongRelease,
)


def formulas(
    atoms: tuple[str, ...] = ATOMS, *, max_leaves: int = 12, constants: bool = True
) -> st.SearchStrategy[ast.Formula]:
    """Random formulas over `atoms` (all AST node types; constants unless turned off)."""
    leaves = st.sampled_from([ast.Atom(a) for a in atoms])
    if constants:
        leaves = leaves | st.sampled_from([ast.TRUE, ast.FALSE])

    def extend(children: st.SearchStrategy[ast.Formula]) -> st.SearchStrategy[ast.Formula]:
        unary = st.builds(lambda k, x: k(x), st.sampled_from(_UNARY), children)
        binary = st.builds(lambda k, x, y: k(x, y), st.sampled_from(_BINARY), children, children)
        return unary | binary

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def lassos(
    atoms: tuple[str, ...] = ATOMS, *, max_prefix: int = 4, max_loop: int = 4
) -> st.SearchStrategy[tuple[tuple[frozenset[str], ...], tuple[frozenset[str], ...]]]:
    """A lasso word (prefix, loop) with a non-empty loop; each position a set of atoms."""
    letter = st.frozensets(st.sampled_from(atoms))
    return st.tuples(
        st.lists(letter, max_size=max_prefix).map(tuple),
        st.lists(letter, min_size=1, max_size=max_loop).map(tuple),
    )
