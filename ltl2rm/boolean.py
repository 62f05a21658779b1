"""Guards: Boolean functions over an automaton's atoms (issue 13: no 2^AP enumeration).

Atom i of an automaton (`atoms[i]`, sorted) is Boolean variable i; a *letter* is an int whose
bit i says whether atom i holds. A guard is a Boolean function of the variables, held in one of
two representations behind one interface, `Booleans`:

* `TruthTables(n)` for alphabets of at most `SMALL` atoms: a guard is an int whose bit `letter`
  is set iff the function is true on that letter (the representation every automaton used
  before issue 13, so their guards, JSON `0x..` documents and tests read as before). An
  operation is one machine-word-parallel int operation over at most 2^8 bits.
* `Bdds(n)` beyond: a guard is a reduced ordered binary decision diagram of the `dd` package
  (its CUDD bindings where the wheel has them, its pure-Python `dd.autoref` otherwise), with
  variable i named `x{i}` in one manager per process, variable order = atom order. Its size
  depends on the function, not on 2^n.

Both are canonical (equal functions are equal values), hashable, and combine with Python's
operators: `g & h`, `g | h` and `p & ~h` (the complement only under a conjunction:
`~h` of a truth table is a negative int, which `p & ~h` brings back into the alphabet); the
complement alone is `alg.neg(h)`, and `g == alg.false` tests emptiness (a BDD is never falsy).
The constructions (`ltl2rm.nba`, `ltl2rm.ldba`, `ltl2rm.dfa`) are written once against this
interface; `alphabet(n)` picks the representation, and `use(kind)` forces one (the tests
compare the two on formulas of up to 6 atoms, `bench/compile.py` times both).

Measured (issue 13, bench/compile.py): truth tables make the DAC batch about twice as fast as
BDDs at 2-5 atoms, where an int operation costs a few tens of nanoseconds against about a
microsecond for a CUDD call through Python; BDDs win from about 10 atoms on, and a table of
2^20 bits per guard would not be a representation at all.

`dd` is imported only when a BDD alphabet is first made: `import ltl2rm` stays light and
formulas of few atoms never load it.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
from collections.abc import Callable, Hashable, Iterator, Sequence
from typing import Any, Protocol

Guard = Any  # an int (truth table) or a dd BDD function; see the module docstring
Decision = Any  # a compiled decision diagram: a leaf (int) or (variable, low, high)

SMALL = 8  # up to this many atoms guards are truth tables (measured, module docstring)
_FORCED: str | None = None  # "table" or "bdd" while `use` is in force


class Booleans(Protocol):
    """The Boolean functions of n variables (the guards over n atoms)."""

    n: int
    kind: str
    true: Guard
    false: Guard

    def var(self, i: int) -> Guard: ...
    def lit(self, i: int, positive: bool) -> Guard: ...
    def neg(self, g: Guard) -> Guard: ...
    def cofactor(self, g: Guard, i: int, value: bool) -> Guard: ...
    def top(self, g: Guard) -> int: ...
    def branches(self, g: Guard, i: int) -> tuple[Guard, Guard]: ...
    def support(self, g: Guard) -> int: ...
    def admits(self, g: Guard, letter: int) -> bool: ...
    def min_letter(self, g: Guard) -> int: ...
    def owns(self, g: object) -> bool: ...


class TruthTables:
    """Guards as ints: bit `letter` set iff the function holds on that letter."""

    kind = "table"

    def __init__(self, n: int) -> None:
        if n > 16:
            raise ValueError(f"truth tables of {n} atoms would have 2^{n} bits: use BDDs")
        self.n = n
        self.letters = 1 << n
        self.true = (1 << self.letters) - 1
        self.false = 0
        self._vars = [_var_table(i, self.letters) for i in range(n)]

    def var(self, i: int) -> int:
        return self._vars[i]

    def lit(self, i: int, positive: bool) -> int:
        return self._vars[i] if positive else self.true ^ self._vars[i]

    def neg(self, g: int) -> int:
        return self.true ^ g

    def cofactor(self, g: int, i: int, value: bool) -> int:
        """g with variable i fixed to `value` (a function that no longer depends on i)."""
        shift = 1 << i
        if value:
            half = g & self._vars[i]
            return half | half >> shift
        half = g & ~self._vars[i]
        return half | half << shift

    def top(self, g: int) -> int:
        """The lowest variable g depends on (n for a constant)."""
        support = self.support(g)
        return (support & -support).bit_length() - 1 if support else self.n

    def branches(self, g: int, i: int) -> tuple[int, int]:
        """The cofactors of g at variable i = 0 and 1."""
        return self.cofactor(g, i, False), self.cofactor(g, i, True)

    def support(self, g: int) -> int:
        """The variables g depends on, as a bitmask."""
        out = 0
        for i, v in enumerate(self._vars):
            if (g & v) >> (1 << i) != g & ~v:
                out |= 1 << i
        return out

    def admits(self, g: int, letter: int) -> bool:
        return bool(g >> letter & 1)

    def min_letter(self, g: int) -> int:
        """The smallest letter (as an int) on which g holds; g must not be false."""
        return (g & -g).bit_length() - 1

    def owns(self, g: object) -> bool:
        return isinstance(g, int) and not isinstance(g, bool) and 0 <= g <= self.true


def _var_table(i: int, letters: int) -> int:
    """The truth table of variable i: blocks of 2^i zeros then 2^i ones, repeated."""
    width = 1 << (i + 1)
    pattern = ((1 << (1 << i)) - 1) << (1 << i)
    while width < letters:
        pattern |= pattern << width
        width <<= 1
    return pattern


@functools.cache
def _manager() -> Any:
    """The process's one BDD manager (CUDD's when the wheel has it), reordering off so that
    variable i stays at level i."""
    try:
        from dd import cudd as backend
    except ImportError:  # no CUDD wheel for this platform: dd's pure-Python BDDs
        from dd import autoref as backend
    bdd = backend.BDD()
    bdd.configure(reordering=False)
    if backend.__name__ == "dd.cudd":
        # CUDD's garbage collection stopped the process now and then in the test suite
        # ("cuddGarbageCollect: problem in table 0, dead count != deleted": a node released
        # once too often, somewhere between dd and CUDD). The compiler's diagrams are small, so
        # they are kept: nothing is collected, nothing can be collected twice.
        bdd.configure(garbage_collection=False)
    # The manager lives as long as the process: at shutdown the garbage collector may free it
    # before the last guards of some cycle, and CUDD's manager then prints "Still n nodes
    # referenced upon shutdown" from its destructor. One reference that is never released
    # keeps it for the OS to reclaim with the process.
    ctypes.pythonapi.Py_IncRef(ctypes.py_object(bdd))
    return bdd


class Bdds:
    """Guards as BDDs of the process's manager; variable i is `x{i}`."""

    kind = "bdd"

    def __init__(self, n: int) -> None:
        self.n = n
        self.bdd = _manager()
        self.names = [f"x{i}" for i in range(n)]
        missing = [v for v in self.names if v not in self.bdd.vars]
        if missing:
            self.bdd.declare(*missing)
        self.true = self.bdd.true
        self.false = self.bdd.false
        self._vars = [self.bdd.var(v) for v in self.names]
        self._index = {v: i for i, v in enumerate(self.names)}

    def var(self, i: int) -> Guard:
        return self._vars[i]

    def lit(self, i: int, positive: bool) -> Guard:
        return self._vars[i] if positive else ~self._vars[i]

    def neg(self, g: Guard) -> Guard:
        return ~g

    def cofactor(self, g: Guard, i: int, value: bool) -> Guard:
        return self.bdd.let({self.names[i]: value}, g)

    def top(self, g: Guard) -> int:
        """The lowest variable g depends on: its root's (the order is the atoms'); n if
        constant."""
        return self.n if g.var is None else self._index[g.var]

    def branches(self, g: Guard, i: int) -> tuple[Guard, Guard]:
        """The cofactors at variable i, which must be at or above g's root: the root's
        children (complemented with it), or g itself twice. No `let`, no new diagram."""
        if g.var is None or self._index[g.var] != i:
            return g, g
        if g.negated:
            return ~g.low, ~g.high
        return g.low, g.high

    def support(self, g: Guard) -> int:
        out = 0
        for v in self.bdd.support(g):
            out |= 1 << self._index[v]
        return out

    def admits(self, g: Guard, letter: int) -> bool:
        return _bdd_admits(g, letter)

    def min_letter(self, g: Guard) -> int:
        """The smallest letter on which g holds (g not false), by one pass over the diagram:
        variable i weighs 2^i and lies above the heavier ones, so a node's smallest letter
        is the smaller of its low child's and 2^i plus its high child's."""
        infinity = 1 << self.n
        memo: dict[Guard, int] = {}
        true, false = self.true, self.false

        def smallest(f: Guard) -> int:
            if f == true:
                return 0
            if f == false:
                return infinity
            got = memo.get(f)
            if got is None:
                low, high = (~f.low, ~f.high) if f.negated else (f.low, f.high)
                got = min(smallest(low), smallest(high) + (1 << self._index[f.var]))
                memo[f] = got
            return got

        return smallest(g)

    def owns(self, g: object) -> bool:
        return getattr(g, "bdd", None) is self.bdd


def _bdd_admits(g: Guard, letter: int) -> bool:
    # Walk the diagram: a node's children are those of its regular (uncomplemented) node, so
    # the value is the parity of the complement marks on the path (dd's Function API).
    flip = False
    true = _manager().true
    while g.var is not None:
        flip ^= g.negated
        g = g.high if letter >> int(g.var[1:]) & 1 else g.low
    return (g == true) != flip


def admits(g: Guard, letter: int) -> bool:
    """Whether guard g (of either representation) holds on `letter`."""
    if isinstance(g, int):
        return bool(g >> letter & 1)
    return _bdd_admits(g, letter)


@functools.cache
def _tables(n: int) -> TruthTables:
    return TruthTables(n)


@functools.cache
def _bdds(n: int) -> Bdds:
    return Bdds(n)


def alphabet(n: int, kind: str | None = None) -> Booleans:
    """The guards over n atoms: truth tables up to `SMALL` atoms, BDDs beyond (or `kind`)."""
    kind = kind or _FORCED or ("table" if n <= SMALL else "bdd")
    return _tables(n) if kind == "table" else _bdds(n)


def alphabet_of(guards: Sequence[Guard], n: int) -> Booleans:
    """The representation that `guards` (over n atoms) are held in."""
    if guards and not isinstance(guards[0], int):
        return _bdds(n)
    return _tables(n)


@contextlib.contextmanager
def use(kind: str) -> Iterator[None]:
    """Build every automaton with `kind` guards ("table" or "bdd") inside the block (tests and
    benchmarks; the constructions' memo is cleared on entry and exit)."""
    if kind not in ("table", "bdd"):
        raise ValueError(f"guard kind must be 'table' or 'bdd', got {kind!r}")
    global _FORCED
    before = _FORCED
    _clear_memos()
    _FORCED = kind
    try:
        yield
    finally:
        _FORCED = before
        _clear_memos()


_MEMOS: list[Callable[[], None]] = []


def register_memo(clear: Callable[[], None]) -> None:
    """A construction's cache, cleared whenever the guard representation changes."""
    _MEMOS.append(clear)


def _clear_memos() -> None:
    for clear in _MEMOS:
        clear()


# ---------------------------------------------------------------- derived operations


def convert(g: Guard, src: Booleans, dst: Booleans) -> Guard:
    """The same function in another representation (Shannon expansion on its support)."""
    if src is dst:
        return g
    memo: dict[Hashable, Guard] = {}

    def rec(h: Guard) -> Guard:
        if h == src.true:
            return dst.true
        if h == src.false:
            return dst.false
        got = memo.get(h)
        if got is None:
            support = src.support(h)
            i = (support & -support).bit_length() - 1
            hi, lo = rec(src.cofactor(h, i, True)), rec(src.cofactor(h, i, False))
            got = memo[h] = (dst.var(i) & hi) | (dst.neg(dst.var(i)) & lo)
        return got

    return rec(g)


def dump(g: Guard, alg: Booleans) -> tuple[Any, ...]:
    """The guard as plain data (pickling: a BDD lives in its process's manager): the truth
    table, or the diagram's nodes (variable, low, high), children first (-1 false, -2 true)."""
    if alg.kind == "table":
        return ("table", g)
    nodes: list[tuple[int, int, int]] = []
    memo: dict[Hashable, int] = {}

    def rec(h: Guard) -> int:
        if h == alg.true:
            return -2
        if h == alg.false:
            return -1
        got = memo.get(h)
        if got is None:
            support = alg.support(h)
            i = (support & -support).bit_length() - 1
            low, high = rec(alg.cofactor(h, i, False)), rec(alg.cofactor(h, i, True))
            nodes.append((i, low, high))
            got = memo[h] = len(nodes) - 1
        return got

    root = rec(g)
    return ("bdd", tuple(nodes), root)


def load(data: tuple[Any, ...], n: int) -> Guard:
    """The guard `dump` wrote, in this process's representation for n atoms."""
    if data[0] == "table":
        return data[1]
    alg = alphabet(n, "bdd")
    built: list[Guard] = []

    def ref(k: int) -> Guard:
        return alg.true if k == -2 else alg.false if k == -1 else built[k]

    for i, low, high in data[1]:
        built.append((alg.var(i) & ref(high)) | (alg.neg(alg.var(i)) & ref(low)))
    return ref(data[2])


def letters_of(g: Guard, alg: Booleans) -> int:
    """The guard as a set of letters (bit `letter`): the truth table, for small alphabets."""
    return g if alg.kind == "table" else convert(g, alg, _tables(alg.n))


def from_letters(letters: int, alg: Booleans) -> Guard:
    """The guard that holds exactly on `letters` (a truth table over alg.n atoms)."""
    return letters if alg.kind == "table" else convert(letters, _tables(alg.n), alg)


def compile_partition(guards: Sequence[Guard], alg: Booleans) -> Decision:
    """A decision diagram that maps a letter to the index of the guard holding on it.

    `guards` must be pairwise disjoint (a letter on none of them gives -1). The diagram splits
    on the lowest variable the candidates still depend on and drops the candidates that turn
    false; where one is left it is the answer (the guards are disjoint, and where they
    partition the letters it holds on all that is left). So it tests only variables that tell
    the candidates apart, and `decide` walks one path: a step of an automaton costs that
    path, whatever the number of atoms.
    """
    memo: dict[tuple[tuple[int, Guard], ...], Decision] = {}
    union = alg.false
    for g in guards:
        union = union | g
    complete = union == alg.true  # then the one candidate left decides

    def rec(items: tuple[tuple[int, Guard], ...]) -> Decision:
        if not items:
            return -1
        if len(items) == 1 and (complete or items[0][1] == alg.true):
            return items[0][0]
        got = memo.get(items)
        if got is None:
            i = min(alg.top(g) for _, g in items)
            low, high = [], []
            for k, g in items:
                g0, g1 = alg.branches(g, i)
                if g0 != alg.false:
                    low.append((k, g0))
                if g1 != alg.false:
                    high.append((k, g1))
            got = memo[items] = (i, rec(tuple(low)), rec(tuple(high)))
        return got

    return rec(tuple((k, g) for k, g in enumerate(guards) if g != alg.false))


def decide(node: Decision, letter: int) -> int:
    """The leaf of a compiled decision diagram (`compile_partition`) for one letter."""
    while type(node) is tuple:
        node = node[2] if letter >> node[0] & 1 else node[1]
    return node


def partition(items: Sequence[tuple[int, Guard]], alg: Booleans) -> list[tuple[int, Guard]]:
    """Split the letters by which items hold on them: `items` are (mask, guard) pairs, the
    result the pairs (union of the masks of the items that hold, the letters where exactly
    those hold), the guards non-empty and pairwise disjoint, covering every letter (mask 0
    where no item holds). The symbolic form of "for each letter, the set of moves it takes"."""
    disjoint = _disjoint_split(items, alg)
    if disjoint is not None:
        return disjoint
    pieces: dict[int, Guard] = {0: alg.true}
    for mask, g in items:
        if g == alg.false:
            continue
        split: dict[int, Guard] = {}
        for m, p in pieces.items():
            inside = p & g
            if inside != alg.false:
                key = m | mask
                split[key] = split[key] | inside if key in split else inside
                rest = p & ~g
                if rest != alg.false:
                    split[m] = split[m] | rest if m in split else rest
            else:
                split[m] = split[m] | p if m in split else p
        pieces = split
    return list(pieces.items())


def _disjoint_split(items: Sequence[tuple[int, Guard]], alg: Booleans
                    ) -> list[tuple[int, Guard]] | None:
    """`partition` where no letter is in two items' guards (one pass, as for the 2^k targets of
    k independent obligations), else None; the pieces in the order `partition` gives them."""
    guards = [g for _, g in items if g != alg.false]
    if not pairwise_disjoint(guards, alg):
        return None
    out = merge(list(items), alg)
    rest = alg.neg(merge([(0, g) for g in guards], alg).get(0, alg.false))
    return list(out.items()) + ([(0, rest)] if rest != alg.false else [])


def pairwise_disjoint(guards: Sequence[Guard], alg: Booleans) -> bool:
    """No letter lies in two of the guards."""
    seen = alg.false
    for g in guards:
        if seen & g != alg.false:
            return False
        seen = seen | g
    return True


def merge(pairs: Sequence[tuple[Hashable, Guard]], alg: Booleans) -> dict[Any, Guard]:
    """The guards of equal keys or-ed together, empty ones dropped, in first-seen order."""
    out: dict[Any, Guard] = {}
    for key, g in pairs:
        if g == alg.false:
            continue
        out[key] = out[key] | g if key in out else g
    return out
