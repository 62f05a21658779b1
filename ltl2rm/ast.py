"""The LTL abstract syntax: immutable, typed, hashable formulas.

Every node is a frozen dataclass, so formulas compare structurally (`parse(print(f)) == f`)
and can key dictionaries (the automata constructions use them as state names). Binary
operators stay binary: `a & b & c` is `And(And(a, b), c)`, exactly as Spot associates it,
so the printer can reproduce the parse tree without normalising it.

Nothing here simplifies; see `ltl2rm.simplify` for normal forms.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass


class Formula:
    """Base of all LTL nodes. Subclasses are frozen dataclasses with keyword-free fields."""

    __slots__ = ()

    def children(self) -> tuple[Formula, ...]:
        return ()

    def walk(self) -> Iterator[Formula]:
        """Every node of the formula, parents before children."""
        stack: list[Formula] = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children()))

    def atoms(self) -> frozenset[str]:
        """The atomic propositions the formula mentions."""
        return frozenset(n.name for n in self.walk() if isinstance(n, Atom))

    def size(self) -> int:
        return sum(1 for _ in self.walk())

    def __str__(self) -> str:
        from ltl2rm.printer import to_spot

        return to_spot(self)


@dataclass(frozen=True, slots=True)
class Const(Formula):
    """`true` or `false`."""

    value: bool


@dataclass(frozen=True, slots=True)
class Atom(Formula):
    """An atomic proposition, e.g. a region name; `name` is stored without quotes."""

    name: str

    def __post_init__(self) -> None:
        if not self.name:
            raise ValueError("an atomic proposition needs a non-empty name")


@dataclass(frozen=True, slots=True)
class Not(Formula):
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True, slots=True)
class Next(Formula):
    """`X arg`: arg holds at the next position."""

    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True, slots=True)
class Finally(Formula):
    """`F arg` (`<> arg`): arg holds at some position from now on."""

    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True, slots=True)
class Globally(Formula):
    """`G arg` (`[] arg`): arg holds at every position from now on."""

    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True, slots=True)
class And(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Or(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Implies(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Equiv(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Xor(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Until(Formula):
    """`left U right`: right eventually holds, left holds at every position before."""

    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class WeakUntil(Formula):
    """`left W right`: `left U right` or `G left`."""

    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class Release(Formula):
    """`left R right` (`left V right`): right holds up to and including the first left,
    or forever."""

    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True, slots=True)
class StrongRelease(Formula):
    """`left M right`: `left R right` and left eventually holds."""

    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


TRUE = Const(True)
FALSE = Const(False)

UNARY = (Not, Next, Finally, Globally)
BINARY = (And, Or, Implies, Equiv, Xor, Until, WeakUntil, Release, StrongRelease)
TEMPORAL = (Next, Finally, Globally, Until, WeakUntil, Release, StrongRelease)
