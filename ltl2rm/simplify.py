"""Normal forms and equivalence-preserving rewrites of LTL formulas.

`nnf(f)`: negation normal form. `->`, `<->` and `xor` are eliminated and `!` is pushed down
to the atoms by the dualities of LTL (`!X a = X !a`, `!(a U b) = !a R !b`, `!(a W b) = !a M !b`,
`!(a R b) = !a U !b`, `!(a M b) = !a W !b`, `!F a = G !a`, `!G a = F !a`); F, G, W and M are
kept, not expanded, so the result stays close to what was written. The automata
constructions of `ltl2rm.translate` and `ltl2rm.dfa` start from it.

`simplify(f)`: bottom-up rewrites that never change the set of models and keep automata
small: constant folding, idempotence and absorption, `F F a = F a`, `true U a = F a`,
`F G F a = G F a`, `F(a U b) = F b`, `G(a R b) = G b`, `a U (a U b) = a U b`, and pulling
operators out that distribute: `F a | F b = F(a | b)`, `G a & G b = G(a & b)`, `X` over both,
`G F a | G F b = G F(a | b)`, `(a U c) & (b U c) = (a & b) U c`,
`(a U b) | (a U c) = a U (b | c)`. Each rule is checked against an independent lasso-word
evaluator in tests/test_simplify.py.

    >>> from ltl2rm.parser import parse
    >>> str(nnf(parse("!(a U (b -> X c))")))
    '!a R (b & X !c)'
    >>> str(simplify(parse("F F (true U a) & !!b & true")))
    'F a & b'
"""

from __future__ import annotations

from ltl2rm import ast
from ltl2rm.ast import FALSE, TRUE, Formula


def nnf(f: Formula) -> Formula:
    """Negation normal form: only atoms are negated; no `->`, `<->`, `xor`."""
    return _pos(f)


def _pos(f: Formula) -> Formula:
    match f:
        case ast.Const() | ast.Atom():
            return f
        case ast.Not(arg):
            return _neg(arg)
        case ast.Next(arg):
            return ast.Next(_pos(arg))
        case ast.Finally(arg):
            return ast.Finally(_pos(arg))
        case ast.Globally(arg):
            return ast.Globally(_pos(arg))
        case ast.And(a, b):
            return ast.And(_pos(a), _pos(b))
        case ast.Or(a, b):
            return ast.Or(_pos(a), _pos(b))
        case ast.Implies(a, b):
            return ast.Or(_neg(a), _pos(b))
        case ast.Equiv(a, b):
            return ast.Or(ast.And(_pos(a), _pos(b)), ast.And(_neg(a), _neg(b)))
        case ast.Xor(a, b):
            return ast.Or(ast.And(_pos(a), _neg(b)), ast.And(_neg(a), _pos(b)))
        case ast.Until(a, b):
            return ast.Until(_pos(a), _pos(b))
        case ast.WeakUntil(a, b):
            return ast.WeakUntil(_pos(a), _pos(b))
        case ast.Release(a, b):
            return ast.Release(_pos(a), _pos(b))
        case ast.StrongRelease(a, b):
            return ast.StrongRelease(_pos(a), _pos(b))
    raise TypeError(f"not a formula: {f!r}")


def _neg(f: Formula) -> Formula:
    """NNF of `!f`."""
    match f:
        case ast.Const(value):
            return ast.Const(not value)
        case ast.Atom():
            return ast.Not(f)
        case ast.Not(arg):
            return _pos(arg)
        case ast.Next(arg):  # X is self-dual on infinite words
            return ast.Next(_neg(arg))
        case ast.Finally(arg):
            return ast.Globally(_neg(arg))
        case ast.Globally(arg):
            return ast.Finally(_neg(arg))
        case ast.And(a, b):
            return ast.Or(_neg(a), _neg(b))
        case ast.Or(a, b):
            return ast.And(_neg(a), _neg(b))
        case ast.Implies(a, b):
            return ast.And(_pos(a), _neg(b))
        case ast.Equiv(a, b):
            return _pos(ast.Xor(a, b))
        case ast.Xor(a, b):
            return _pos(ast.Equiv(a, b))
        case ast.Until(a, b):
            return ast.Release(_neg(a), _neg(b))
        case ast.WeakUntil(a, b):
            return ast.StrongRelease(_neg(a), _neg(b))
        case ast.Release(a, b):
            return ast.Until(_neg(a), _neg(b))
        case ast.StrongRelease(a, b):
            return ast.WeakUntil(_neg(a), _neg(b))
    raise TypeError(f"not a formula: {f!r}")


def is_nnf(f: Formula) -> bool:
    """True when `f` is in the form `nnf` produces."""
    for node in f.walk():
        if isinstance(node, ast.Implies | ast.Equiv | ast.Xor):
            return False
        if isinstance(node, ast.Not) and not isinstance(node.arg, ast.Atom):
            return False
    return True


def simplify(f: Formula) -> Formula:
    """Rewrite bottom-up until nothing changes; the result has the same models as `f`."""
    while True:
        g = _simp(f)
        if g == f:
            return g
        f = g


def _simp(f: Formula) -> Formula:
    if isinstance(f, ast.Const | ast.Atom):
        return f
    kids = tuple(_simp(c) for c in f.children())
    if len(kids) == 1:
        return _unary(type(f), kids[0])
    return _binary(type(f), kids[0], kids[1])


def _negate(f: Formula) -> Formula:
    """`!f` with `!!` and constants folded (used by the rules below)."""
    if isinstance(f, ast.Const):
        return ast.Const(not f.value)
    if isinstance(f, ast.Not):
        return f.arg
    return ast.Not(f)


def _complementary(a: Formula, b: Formula) -> bool:
    return a == ast.Not(b) or b == ast.Not(a)


def _unary(kind: type, a: Formula) -> Formula:
    if kind is ast.Not:
        return _negate(a)
    if isinstance(a, ast.Const):  # X true = F true = G true = true, and for false alike
        return a
    if kind is ast.Next:
        return ast.Next(a)
    if kind is ast.Finally:
        if isinstance(a, ast.Finally):  # F F a = F a
            return a
        if isinstance(a, ast.Globally) and isinstance(a.arg, ast.Finally):  # F G F a = G F a
            return a
        if isinstance(a, ast.Until):  # F(a U b) = F b
            return ast.Finally(a.right)
        return ast.Finally(a)
    if kind is ast.Globally:
        if isinstance(a, ast.Globally):  # G G a = G a
            return a
        if isinstance(a, ast.Finally) and isinstance(a.arg, ast.Globally):  # G F G a = F G a
            return a
        if isinstance(a, ast.Release):  # G(a R b) = G b
            return ast.Globally(a.right)
        return ast.Globally(a)
    raise TypeError(kind)


def _merge(kind: type, a: Formula, b: Formula) -> Formula:
    """Operators that distribute over `kind` (And or Or) pulled out of its two operands."""
    same = type(a) is type(b)
    if kind is ast.Or:
        if same and isinstance(a, ast.Finally | ast.Next):  # F a | F b = F(a | b); X alike
            return type(a)(ast.Or(a.children()[0], b.children()[0]))
        if _gf(a) and _gf(b):  # G F a | G F b = G F(a | b)
            return ast.Globally(ast.Finally(ast.Or(_inner(a), _inner(b))))
        if same and isinstance(a, ast.Until) and isinstance(b, ast.Until) and a.left == b.left:
            return ast.Until(a.left, ast.Or(a.right, b.right))  # a U b | a U c = a U (b | c)
        return ast.Or(a, b)
    if same and isinstance(a, ast.Globally | ast.Next):  # G a & G b = G(a & b); X alike
        return type(a)(ast.And(a.children()[0], b.children()[0]))
    if _fg(a) and _fg(b):  # F G a & F G b = F G(a & b)
        return ast.Finally(ast.Globally(ast.And(_inner(a), _inner(b))))
    if same and isinstance(a, ast.Until) and isinstance(b, ast.Until) and a.right == b.right:
        return ast.Until(ast.And(a.left, b.left), a.right)  # a U c & b U c = (a & b) U c
    return ast.And(a, b)


def _gf(f: Formula) -> bool:
    return isinstance(f, ast.Globally) and isinstance(f.arg, ast.Finally)


def _fg(f: Formula) -> bool:
    return isinstance(f, ast.Finally) and isinstance(f.arg, ast.Globally)


def _inner(f: Formula) -> Formula:
    return f.children()[0].children()[0]


def _binary(kind: type, a: Formula, b: Formula) -> Formula:
    if kind is ast.And:
        if a == FALSE or b == FALSE or _complementary(a, b):
            return FALSE
        if a == TRUE or a == b:
            return b
        if b == TRUE:
            return a
        if isinstance(b, ast.Or) and a in (b.left, b.right):  # a & (a | c) = a
            return a
        if isinstance(a, ast.Or) and b in (a.left, a.right):
            return b
        return _merge(ast.And, a, b)
    if kind is ast.Or:
        if a == TRUE or b == TRUE or _complementary(a, b):
            return TRUE
        if a == FALSE or a == b:
            return b
        if b == FALSE:
            return a
        if isinstance(b, ast.And) and a in (b.left, b.right):  # a | (a & c) = a
            return a
        if isinstance(a, ast.And) and b in (a.left, a.right):
            return b
        return _merge(ast.Or, a, b)
    if kind is ast.Implies:
        if a == FALSE or b == TRUE or a == b:
            return TRUE
        if a == TRUE:
            return b
        if b == FALSE:
            return _negate(a)
        return ast.Implies(a, b)
    if kind is ast.Equiv:
        if a == b:
            return TRUE
        if _complementary(a, b):
            return FALSE
        for x, y in ((a, b), (b, a)):
            if x == TRUE:
                return y
            if x == FALSE:
                return _negate(y)
        return ast.Equiv(a, b)
    if kind is ast.Xor:
        if a == b:
            return FALSE
        if _complementary(a, b):
            return TRUE
        for x, y in ((a, b), (b, a)):
            if x == FALSE:
                return y
            if x == TRUE:
                return _negate(y)
        return ast.Xor(a, b)
    if kind is ast.Until:
        if isinstance(b, ast.Until) and b.left == a:  # a U (a U c) = a U c
            return b
        if isinstance(a, ast.Until) and a.right == b:  # (c U b) U b = c U b
            return a
        if b == TRUE or b == FALSE or a == b or a == FALSE:  # a U true, a U false, a U a, false U b
            return b
        if a == TRUE:  # true U b = F b
            return ast.Finally(b)
        return ast.Until(a, b)
    if kind is ast.WeakUntil:
        if b == TRUE or a == TRUE:  # a W true, true W b
            return TRUE
        if a == FALSE or a == b:  # false W b = b, a W a = a
            return b
        if b == FALSE:  # a W false = G a
            return ast.Globally(a)
        return ast.WeakUntil(a, b)
    if kind is ast.Release:
        if b == TRUE or b == FALSE or a == b or a == TRUE:  # true R b = b
            return b
        if a == FALSE:  # false R b = G b
            return ast.Globally(b)
        return ast.Release(a, b)
    if kind is ast.StrongRelease:
        if b == FALSE or a == FALSE:  # a M false, false M b
            return FALSE
        if a == TRUE or a == b:  # true M b = b, a M a = a
            return b
        if b == TRUE:  # a M true = F a
            return ast.Finally(a)
        return ast.StrongRelease(a, b)
    raise TypeError(kind)
