"""Print formulas in Spot's syntax with few parentheses.

`parse(to_spot(f)) == f` for every formula (property-tested in tests/test_printer.py): the
printer follows the precedence levels and associativity of `ltl2rm/ltl.lark`. Parentheses go
where the grammar needs them, and, as Spot's own printer does, around a binary operand of a
*different* binary operator, because few readers know that `U` binds tighter than `&`
(`(a U b) & c`, not `a U b & c`). Chains of one operator (`a & b & c`, `a U b U c`) and
unary operators (`!a`, `G F a`, `F(a U b)`) stay bare.

    >>> from ltl2rm.parser import parse
    >>> to_spot(parse("((!g) U y) & ((!y) U b) & (F b)"))
    '(!g U y) & (!y U b) & F b'
"""

from __future__ import annotations

import re

from ltl2rm import ast

# Precedence levels (higher binds tighter) and associativity, as in ltl2rm/ltl.lark.
_BINARY: dict[type, tuple[str, int, str]] = {
    ast.Implies: ("->", 1, "right"),
    ast.Equiv: ("<->", 1, "right"),
    ast.Or: ("|", 2, "left"),
    ast.Xor: ("xor", 3, "left"),
    ast.And: ("&", 4, "left"),
    ast.Until: ("U", 5, "right"),
    ast.WeakUntil: ("W", 5, "right"),
    ast.Release: ("R", 5, "right"),
    ast.StrongRelease: ("M", 5, "right"),
}
_UNARY: dict[type, str] = {ast.Not: "!", ast.Next: "X", ast.Finally: "F", ast.Globally: "G"}
_UNARY_LEVEL = 6
_PRIMARY_LEVEL = 7
_PLAIN_ATOM = re.compile(r"[a-z_][a-z0-9_]*\Z")
_RESERVED = {"true", "false", "xor"}


def _level(f: ast.Formula) -> int:
    if type(f) in _BINARY:
        return _BINARY[type(f)][1]
    if type(f) in _UNARY:
        return _UNARY_LEVEL
    return _PRIMARY_LEVEL


def atom_to_spot(name: str) -> str:
    """An atom as Spot reads it: bare if a lowercase identifier, else double-quoted."""
    if _PLAIN_ATOM.match(name) and name not in _RESERVED:
        return name
    if '"' in name or "\n" in name:
        raise ValueError(f"atom name {name!r} cannot be written in Spot syntax (quote or newline)")
    return f'"{name}"'


def to_spot(f: ast.Formula) -> str:
    """The formula in Spot syntax, minimal parentheses; parses back to an equal AST."""
    if isinstance(f, ast.Const):
        return "true" if f.value else "false"
    if isinstance(f, ast.Atom):
        return atom_to_spot(f.name)
    if type(f) in _UNARY:
        op = _UNARY[type(f)]
        arg = f.children()[0]
        inner = to_spot(arg)
        if _level(arg) < _UNARY_LEVEL:
            return f"{op}({inner})"
        # `!a`, `!F a`; the temporal letters get a space so `F b` never reads as an atom `Fb`.
        return f"{op}{inner}" if op == "!" else f"{op} {inner}"
    if type(f) in _BINARY:
        op, level, assoc = _BINARY[type(f)]
        left, right = f.children()
        lw = _wrap(left, level, tight=assoc == "right", parent=f)
        rw = _wrap(right, level, tight=assoc == "left", parent=f)
        return f"{lw} {op} {rw}"
    raise TypeError(f"not a formula: {f!r}")


def _wrap(child: ast.Formula, level: int, *, tight: bool, parent: ast.Formula) -> str:
    """Parenthesise `child` when the grammar would otherwise attach it differently.

    `tight` is set on the side where an operand of the same level must be parenthesised
    (the left side of a right-associative operator and vice versa).
    """
    text = to_spot(child)
    cl = _level(child)
    need = cl < level or (cl == level and tight)
    # A binary operand of a different binary operator: parenthesise for readability.
    if type(child) in _BINARY and type(child) is not type(parent):
        need = True
    return f"({text})" if need else text
