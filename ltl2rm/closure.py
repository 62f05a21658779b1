"""The closure of a formula: the table of its subformulas in the core form of the constructions,
interned formulas over {true, false, p, !p, &, |, X, U, R}.

`Closure.add` puts a formula in negation normal form and expands the derived operators (issue 2,
B.1): `F a = true U a`, `G a = false R a`, `a W b = b R (a | b)`, `a M b = b U (a & b)`,
`a -> b = !a | b`, `a <-> b = (a & b) | (!a & !b)`, `a xor b = !(a <-> b)`. Conjunctions and
disjunctions are n-ary with sorted, duplicate-free arguments, so equal subformulas get one id
and the automata constructions can represent *sets* of subformulas as int bitmasks (bit i =
node i). Cheap rewrites keep the closure small: constant folding, `p & !p = false`,
`X true = true`, `a U a = a`, `F F a = F a`, ...

Nodes are numbered in creation order, so children always have smaller ids than their parents.
Letters are int bitmasks over `atoms` (see `ltl2rm.automata`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from ltl2rm.ast import (
    FALSE,
    TRUE,
    And,
    Atom,
    Const,
    Equiv,
    Finally,
    Formula,
    Globally,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongRelease,
    Until,
    WeakUntil,
    Xor,
    to_spot,
)

# node kinds
K_TRUE, K_FALSE, K_LIT, K_AND, K_OR, K_X, K_U, K_R = range(8)
STATE_KINDS = (K_LIT, K_X, K_U, K_R)  # the states of the very weak alternating automaton

ID_TRUE, ID_FALSE = 0, 1


@dataclass
class Closure:
    """The interned core-form nodes over a fixed, sorted tuple of atoms (mutable while built)."""

    atoms: tuple[str, ...]
    kind: list[int] = field(default_factory=lambda: [K_TRUE, K_FALSE])
    args: list[tuple[int, ...]] = field(default_factory=lambda: [(), ()])
    # K_LIT: args = (atom index, 1 for p / 0 for !p)
    _index: dict[tuple[int, tuple[int, ...]], int] = field(default_factory=dict)
    _implies: dict[tuple[int, int], bool] = field(default_factory=dict)
    # issue 13: the suspension rewrites below, for the Buchi constructions (not for the DFA,
    # whose state names are its residuals: they stay the formula's own subformulas)
    suspension: bool = False
    _eventual: dict[int, bool] = field(default_factory=dict)
    _universal: dict[int, bool] = field(default_factory=dict)

    # ---- constructors with cheap simplification -------------------------------------------
    def _intern(self, k: int, a: tuple[int, ...]) -> int:
        key = (k, a)
        got = self._index.get(key)
        if got is None:
            got = len(self.kind)
            self.kind.append(k)
            self.args.append(a)
            self._index[key] = got
        return got

    def lit(self, atom: str, positive: bool) -> int:
        return self._intern(K_LIT, (self.atoms.index(atom), int(positive)))

    def neg_lit(self, n: int) -> int | None:
        """The id of the complementary literal if it exists already."""
        i, pos = self.args[n]
        return self._index.get((K_LIT, (i, 1 - pos)))

    def conj(self, parts: list[int]) -> int:
        return self._junction(K_AND, parts, ID_TRUE, ID_FALSE)

    def disj(self, parts: list[int]) -> int:
        return self._junction(K_OR, parts, ID_FALSE, ID_TRUE)

    def _junction(self, k: int, parts: list[int], unit: int, zero: int) -> int:
        flat: set[int] = set()
        for p in parts:
            if p == zero:
                return zero
            if p == unit:
                continue
            if self.kind[p] == k:
                flat.update(self.args[p])
            else:
                flat.add(p)
        for p in flat:  # p & !p = false, p | !p = true
            if self.kind[p] == K_LIT and self.neg_lit(p) in flat:
                return zero
        if not flat:
            return unit
        if len(flat) == 1:
            return next(iter(flat))
        return self._intern(k, tuple(sorted(flat)))

    def nxt(self, a: int) -> int:
        if a in (ID_TRUE, ID_FALSE):
            return a
        if self.suspension and self.suspendable(a):  # X s = s
            return a
        return self._intern(K_X, (a,))

    def until(self, a: int, b: int) -> int:
        if b in (ID_TRUE, ID_FALSE) or a == ID_FALSE or a == b:
            return b
        if self.kind[b] == K_U and self.args[b][0] == a:  # a U (a U b) = a U b
            return b
        if self.suspension and a == ID_TRUE:
            got = self._finally(b)
            if got is not None:
                return got
        if self.suspension and a != ID_TRUE and self.kind[b] == K_OR:
            # a U (c | G a) = a W c = c R (a | c)
            ga = self.release(ID_FALSE, a)
            if ga in self.args[b]:
                c = self.disj([d for d in self.args[b] if d != ga])
                return self.release(c, self.disj([a, c]))
        return self._intern(K_U, (a, b))

    def release(self, a: int, b: int) -> int:
        if b in (ID_TRUE, ID_FALSE) or a == ID_TRUE or a == b:
            return b
        if self.kind[b] == K_R and self.args[b][0] == a:  # a R (a R b) = a R b
            return b
        if self.suspension and a == ID_FALSE:
            got = self._globally(b)
            if got is not None:
                return got
        if self.suspension and a != ID_FALSE and self.kind[b] == K_AND:
            # a R (c & F a) = a M c = c U (a & c), the dual
            fa = self.until(ID_TRUE, a)
            if fa in self.args[b]:
                c = self.conj([d for d in self.args[b] if d != fa])
                return self.until(c, self.conj([a, c]))
        return self._intern(K_R, (a, b))

    # ---- suspension (issue 13): Babiak, Badie, Duret-Lutz, Kretinsky & Strejcek,
    # "Compositional approach to suspension and other improvements to LTL translation",
    # SPIN 2013; Etessami & Holzmann, CONCUR 2000, for eventualities and universalities.
    # An *eventual* formula e satisfies F e = e (it holds at a prefix-closed set of positions),
    # a *universal* u satisfies G u = u, a *suspendable* one is both, so its truth is the same
    # at every position (G F a, F G a): it can be checked from wherever is convenient. So
    # F(a & s) = F a & s, G(a | s) = G a | s, X s = s, and G F(a & e) = G F a & G F e,
    # F G(a | u) = F G a | F G u; G distributes over &, F over |, and F X a = X F a,
    # G X a = X G a bring X out where it meets a suspendable formula.
    # `G(p0 & X F(p1 & X F(p2 & X F p3)))` becomes `G p0 & G F p1 & G F p2 & G F p3`.
    # Two rules of Spot's simplifier ride along (also Buchi constructions only, so that the
    # DFA's residual names stay the formula's own): a U (c | G a) = a W c and its dual
    # a R (c & F a) = a M c, in the core form c R (a | c) and c U (a & c); in the Dwyer
    # patterns the first turns "a holds until c, or for ever" back into the W it was.
    def eventual(self, n: int) -> bool:
        got = self._eventual.get(n)
        if got is None:
            k, a = self.kind[n], self.args[n]
            if k in (K_TRUE, K_FALSE):
                got = True
            elif k in (K_AND, K_OR):
                got = all(self.eventual(c) for c in a)
            elif k == K_X:
                got = self.eventual(a[0])
            elif k == K_U:  # F b; and a U b for an eventual b
                got = a[0] == ID_TRUE or self.eventual(a[1])
            elif k == K_R:  # G e for an eventual e holds everywhere or nowhere
                got = a[0] == ID_FALSE and self.eventual(a[1])
            else:
                got = False
            self._eventual[n] = got
        return got

    def universal(self, n: int) -> bool:
        got = self._universal.get(n)
        if got is None:
            k, a = self.kind[n], self.args[n]
            if k in (K_TRUE, K_FALSE):
                got = True
            elif k in (K_AND, K_OR):
                got = all(self.universal(c) for c in a)
            elif k == K_X:
                got = self.universal(a[0])
            elif k == K_R:  # G b; and a R b for a universal b
                got = a[0] == ID_FALSE or self.universal(a[1])
            elif k == K_U:  # F u for a universal u holds everywhere or nowhere
                got = a[0] == ID_TRUE and self.universal(a[1])
            else:
                got = False
            self._universal[n] = got
        return got

    def suspendable(self, n: int) -> bool:
        return self.eventual(n) and self.universal(n)

    def _finally(self, b: int) -> int | None:
        """F b rewritten, or None to keep it."""
        k, a = self.kind[b], self.args[b]
        if self.eventual(b):
            return b
        if k == K_X:
            return self.nxt(self.until(ID_TRUE, a[0]))
        if k == K_AND:
            keep = [c for c in a if self.suspendable(c)]
            if keep:
                rest = self.conj([c for c in a if not self.suspendable(c)])
                return self.conj([self.until(ID_TRUE, rest), *keep])
        if k == K_R and a[0] == ID_FALSE and self.kind[a[1]] == K_OR:  # F G(a | u)
            universal = [c for c in self.args[a[1]] if self.universal(c)]
            if universal:
                rest = self.disj([c for c in self.args[a[1]] if not self.universal(c)])
                fg = [self.until(ID_TRUE, self.release(ID_FALSE, c)) for c in (rest, *universal)]
                return self.disj(fg)
        return None

    def _globally(self, b: int) -> int | None:
        """G b rewritten, or None to keep it."""
        k, a = self.kind[b], self.args[b]
        if self.universal(b):
            return b
        if k == K_X:
            return self.nxt(self.release(ID_FALSE, a[0]))
        if k == K_AND:  # G(a & b) = G a & G b (suspendable conjuncts lose their G)
            return self.conj([self.release(ID_FALSE, c) for c in a])
        if k == K_OR:
            keep = [c for c in a if self.suspendable(c)]
            if keep:
                rest = self.disj([c for c in a if not self.suspendable(c)])
                return self.disj([self.release(ID_FALSE, rest), *keep])
        if k == K_U and a[0] == ID_TRUE and self.kind[a[1]] == K_AND:  # G F(a & e)
            eventual = [c for c in self.args[a[1]] if self.eventual(c)]
            if eventual:
                rest = self.conj([c for c in self.args[a[1]] if not self.eventual(c)])
                gf = [self.release(ID_FALSE, self.until(ID_TRUE, c)) for c in (rest, *eventual)]
                return self.conj(gf)
        return None

    # ---- translation from the AST -------------------------------------------------------------
    def add(self, f: Formula, negate: bool = False) -> int:
        """The node of `f` (of `!f` when `negate`), in negation normal form."""
        memo: dict[tuple[Formula, bool], int] = {}
        return self._add(f, negate, memo)

    def _add(self, f: Formula, neg: bool, memo: dict[tuple[Formula, bool], int]) -> int:
        key = (f, neg)
        got = memo.get(key)
        if got is None:
            got = self._translate(f, neg, memo)
            memo[key] = got
        return got

    def _translate(self, f: Formula, neg: bool, memo: dict[tuple[Formula, bool], int]) -> int:
        def rec(g: Formula, n: bool = neg) -> int:
            return self._add(g, n, memo)

        if isinstance(f, Const):
            return ID_TRUE if f.value != neg else ID_FALSE
        if isinstance(f, Atom):
            return self.lit(f.name, not neg)
        if isinstance(f, Not):
            return rec(f.arg, not neg)
        if isinstance(f, Next):  # X is self-dual
            return self.nxt(rec(f.arg))
        if isinstance(f, Finally):  # !F a = G !a
            a = rec(f.arg)
            return self.release(ID_FALSE, a) if neg else self.until(ID_TRUE, a)
        if isinstance(f, Globally):
            a = rec(f.arg)
            return self.until(ID_TRUE, a) if neg else self.release(ID_FALSE, a)
        if isinstance(f, And):
            parts = [rec(f.left), rec(f.right)]
            return self.disj(parts) if neg else self.conj(parts)
        if isinstance(f, Or):
            parts = [rec(f.left), rec(f.right)]
            return self.conj(parts) if neg else self.disj(parts)
        if isinstance(f, Implies):  # !(a -> b) = a & !b
            if neg:
                return self.conj([rec(f.left, False), rec(f.right, True)])
            return self.disj([rec(f.left, True), rec(f.right, False)])
        if isinstance(f, (Equiv, Xor)):
            equiv = isinstance(f, Equiv) != neg
            a, na = rec(f.left, False), rec(f.left, True)
            b, nb = rec(f.right, False), rec(f.right, True)
            if equiv:
                return self.disj([self.conj([a, b]), self.conj([na, nb])])
            return self.disj([self.conj([a, nb]), self.conj([na, b])])
        if isinstance(f, Until):  # !(a U b) = !a R !b
            a, b = rec(f.left), rec(f.right)
            return self.release(a, b) if neg else self.until(a, b)
        if isinstance(f, Release):
            a, b = rec(f.left), rec(f.right)
            return self.until(a, b) if neg else self.release(a, b)
        if isinstance(f, WeakUntil):  # a W b = b R (a | b);  !(a W b) = !b U (!a & !b)
            a, b = rec(f.left), rec(f.right)
            return self.until(b, self.conj([a, b])) if neg else self.release(b, self.disj([a, b]))
        if isinstance(f, StrongRelease):  # a M b = b U (a & b);  !(a M b) = !b R (!a | !b)
            a, b = rec(f.left), rec(f.right)
            return self.release(b, self.disj([a, b])) if neg else self.until(b, self.conj([a, b]))
        raise TypeError(f"not an LTL formula node: {f!r}")

    # ---- syntactic implication (Somenzi & Bloem, CAV 2000, "Efficient Buchi automata from LTL
    # formulae", Sec. 4), used to drop redundant conjuncts and disjuncts of automaton states
    def implies(self, a: int, b: int) -> bool:
        """A sound (incomplete) test of `a -> b` being valid."""
        if a == b or b == ID_TRUE or a == ID_FALSE:
            return True
        key = (a, b)
        got = self._implies.get(key)
        if got is None:
            self._implies[key] = False  # cut cycles; the recursion only descends anyway
            got = self._implies_rules(a, b)
            self._implies[key] = got
        return got

    def _implies_rules(self, a: int, b: int) -> bool:
        ka, aa = self.kind[a], self.args[a]
        kb, ab = self.kind[b], self.args[b]
        if ka == K_OR:
            return all(self.implies(x, b) for x in aa)
        if kb == K_AND:
            return all(self.implies(a, y) for y in ab)
        if ka == K_AND and any(self.implies(x, b) for x in aa):
            return True
        if kb == K_OR and any(self.implies(a, y) for y in ab):
            return True
        if kb == K_U:  # a -> y gives a -> x U y;  x' -> x, y' -> x U y give x' U y' -> x U y
            if self.implies(a, ab[1]):
                return True
            if ka == K_U and self.implies(aa[0], ab[0]) and self.implies(aa[1], b):
                return True
        if ka == K_U and self.implies(aa[0], b) and self.implies(aa[1], b):
            return True  # x' U y' holds at 0 through x' or y'
        if ka == K_R:  # x' R y' -> y';  and R is monotone in both arguments
            if self.implies(aa[1], b):
                return True
            if kb == K_R and self.implies(aa[0], ab[0]) and self.implies(aa[1], ab[1]):
                return True
        if kb == K_R and self.implies(a, ab[0]) and self.implies(a, ab[1]):
            return True  # x & y at 0 releases y at once
        if ka == K_X and kb == K_X:
            return self.implies(aa[0], ab[0])
        if kb == K_U and ab[0] == ID_TRUE:  # b = F y holds now once it holds later
            if ka == K_X and self.implies(aa[0], b):
                return True  # x -> F y gives X x -> F y
            if ka == K_U and self.implies(aa[1], b):
                return True  # y' -> F y gives x' U y' -> F y' -> F y
        if ka == K_R and aa[0] == ID_FALSE:  # a = G x holds later once it holds now
            if kb == K_X and self.implies(a, ab[0]):
                return True  # G x -> y gives G x -> X y
            if kb == K_R and self.implies(a, ab[1]):
                return True  # G x -> y gives G x -> G y -> x R y
        return False

    def reduce_clause(self, mask: int) -> int:
        """Drop the members of a conjunction that another member implies."""
        nodes = bits(mask)
        if len(nodes) < 2:
            return mask
        out = mask
        for n in nodes:
            if any(m != n and out >> m & 1 and self.implies(m, n) for m in nodes):
                out &= ~(1 << n)
        return out

    def clause_implies(self, c1: int, c2: int) -> bool:
        """Whether the conjunction c1 implies the conjunction c2 (sound, incomplete)."""
        n1 = bits(c1)
        return all(any(self.implies(a, b) for a in n1) for b in bits(c2))

    def reduce_dnf(self, clauses: list[int]) -> list[int]:
        """A minimal DNF without clauses implied by another kept clause."""
        cs = minimal([self.reduce_clause(c) for c in clauses])
        if len(cs) < 2:
            return cs
        out: list[int] = []
        for i, c in enumerate(cs):
            if not any(
                j != i and ((j < i and c2 in out) or j > i) and self.clause_implies(c, c2)
                for j, c2 in enumerate(cs)
            ):
                out.append(c)
        return out

    # ---- queries ---------------------------------------------------------------------------
    def subformulas(self, root: int) -> list[int]:
        """The nodes below `root`, itself included, ascending."""
        seen, stack = {root}, [root]
        while stack:
            n = stack.pop()
            for c in () if self.kind[n] == K_LIT else self.args[n]:
                if c not in seen:
                    seen.add(c)
                    stack.append(c)
        return sorted(seen)

    def syntactic_obligation(self, root: int) -> bool:
        """Whether the formula at `root` is a Boolean (and X) combination of syntactic
        guarantee formulas (literals, &, |, X, U) and syntactic safety formulas (literals, &,
        |, X, R): an obligation formula (Manna & Pnueli, "A hierarchy of temporal
        properties", PODC 1990; Cerna & Pelanek, MFCS 2003, for the syntactic classes)."""
        guarantee: dict[int, bool] = {}
        safety: dict[int, bool] = {}
        obligation: dict[int, bool] = {}
        for n in self.subformulas(root):  # ascending: children first
            k, a = self.kind[n], self.args[n]
            kids = () if k == K_LIT else a
            guarantee[n] = k != K_R and all(guarantee[c] for c in kids)
            safety[n] = k != K_U and all(safety[c] for c in kids)
            obligation[n] = guarantee[n] or safety[n] or (
                k in (K_AND, K_OR, K_X) and all(obligation[c] for c in kids)
            )
        return obligation[root]

    def sat(self, n: int, letter: int) -> bool:
        """Whether literal node `n` holds in `letter`."""
        i, pos = self.args[n]
        return (letter >> i & 1) == pos

    def to_formula(self, n: int) -> Formula:
        """Back to the AST, for state names; `true U a` reads as `F a`, `false R a` as `G a`."""
        k, a = self.kind[n], self.args[n]
        if k == K_TRUE:
            return TRUE
        if k == K_FALSE:
            return FALSE
        if k == K_LIT:
            atom = Atom(self.atoms[a[0]])
            return atom if a[1] else Not(atom)
        if k in (K_AND, K_OR):
            return _chain(And if k == K_AND else Or, [self.to_formula(c) for c in a])
        if k == K_X:
            return Next(self.to_formula(a[0]))
        if k == K_U:
            if a[0] == ID_TRUE:
                return Finally(self.to_formula(a[1]))
            return Until(self.to_formula(a[0]), self.to_formula(a[1]))
        if a[0] == ID_FALSE:
            return Globally(self.to_formula(a[1]))
        return Release(self.to_formula(a[0]), self.to_formula(a[1]))

    def name(self, n: int) -> str:
        return to_spot(self.to_formula(n))

    def clause_formula(self, mask: int) -> Formula:
        """The conjunction of the nodes in bitmask `mask` (`true` for the empty set)."""
        nodes = bits(mask)
        return _chain(And, [self.to_formula(n) for n in nodes]) if nodes else TRUE

    def dnf_formula(self, clauses: Sequence[int]) -> Formula:
        """The disjunction of the clauses (bitmasks of conjoined nodes); `false` if none."""
        return _chain(Or, [self.clause_formula(c) for c in clauses]) if clauses else FALSE


def _chain(op: type[And] | type[Or], parts: list[Formula]) -> Formula:
    """`((p0 op p1) op p2) ...`: left-nested, as the parser associates `&` and `|`."""
    out = parts[0]
    for p in parts[1:]:
        out = op(out, p)
    return out


def mask_of(states: Iterable[int]) -> int:
    """The bitmask with the bits of `states` set (the inverse of `bits`)."""
    out = 0
    for q in states:
        out |= 1 << q
    return out


def bits(mask: int) -> list[int]:
    """The positions of the set bits of `mask`, ascending."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def minimal(masks: list[int]) -> list[int]:
    """The antichain of subset-minimal masks (a minimal DNF / a set of non-dominated targets)."""
    if len(masks) <= 1:
        return list(masks)
    out: list[int] = []
    for m in sorted(set(masks), key=int.bit_count):
        if all(o & ~m for o in out):
            out.append(m)
    return out


def closure_of(
    formula: Formula, negate: bool = False, suspension: bool = False
) -> tuple[Closure, int]:
    """A fresh closure table over the formula's atoms and the node of `formula` (or `!formula`),
    with the suspension rewrites if asked (the Buchi constructions ask)."""
    closure = Closure(tuple(sorted(formula.atoms())), suspension=suspension)
    return closure, closure.add(formula, negate)
