"""Hypothesis strategies shared by the ltl2rm tests: random formulas and lasso words.

`formulas()` draws formulas over a few atoms (a bare one, an underscore one, a quoted one
with a space) with every operator of the AST; `lassos(atoms)` draws an ultimately periodic
word `prefix . loop^omega` as two tuples of label sets.
"""

from __future__ import annotations

from hypothesis import strategies as st

from ltl2rm import ast
from ltl2rm.automata import RewardConfig, RewardMachine, Status

ATOMS = ("a", "b", "area_y", "door open")


def eval_guard(f: ast.Formula, true_atoms: set[str] | frozenset[str]) -> bool:
    """Propositional value of a guard formula (only constants, atoms, ! & |), written from the
    semantics and independent of ltl2rm.guards."""
    match f:
        case ast.Const(v):
            return v
        case ast.Atom(name):
            return name in true_atoms
        case ast.Not(x):
            return not eval_guard(x, true_atoms)
        case ast.And(x, y):
            return eval_guard(x, true_atoms) and eval_guard(y, true_atoms)
        case ast.Or(x, y):
            return eval_guard(x, true_atoms) or eval_guard(y, true_atoms)
    raise AssertionError(f"a guard formula contains {f!r}")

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


# ---------------------------------------------------------------- random automata
# Built straight from the data model (ltl2rm.automata), independent of the constructions,
# to test the writers and readers on shapes the constructions may never produce.

_STATE_NAMES = ("F b", "!g U y", "true", "false", 'G "door open"', "{a, b}")


def _atoms(draw, max_atoms: int = 2) -> tuple[str, ...]:
    return tuple(sorted(draw(st.sets(st.sampled_from(ATOMS), max_size=max_atoms))))


def _names(draw, n: int) -> tuple[str, ...]:
    return tuple(f"q{i}: {draw(st.sampled_from(_STATE_NAMES))}" for i in range(n))


@st.composite
def ldbas(draw, max_states: int = 5):
    """A random LDBA: a nondeterministic initial part, a deterministic accepting part."""
    from ltl2rm.automata import LDBA, Edge

    atoms = _atoms(draw)
    k = 1 << len(atoms)
    n = draw(st.integers(1, max_states))
    n_init = draw(st.integers(1, n))  # states 0..n_init-1 form the initial component
    component = frozenset(range(n_init, n))
    guards: dict[tuple[int, int], int] = {}
    for q in range(n):
        if q in component:
            # Deterministic: each letter goes to at most one successor inside the component.
            for letter in range(k):
                t = draw(st.sampled_from([None, *sorted(component)]))
                if t is not None:
                    guards[q, t] = guards.get((q, t), 0) | 1 << letter
        else:
            for t in range(n):
                g = draw(st.integers(0, (1 << k) - 1))
                if g:
                    guards[q, t] = g
    epsilon = tuple(
        (s, t)
        for s in range(n_init)
        for t in sorted(component)
        if draw(st.booleans()) and draw(st.booleans())
    )
    accepting = frozenset(q for q in component if draw(st.booleans()))
    return LDBA(
        atoms=atoms,
        states=_names(draw, n),
        initial=0,
        edges=tuple(Edge(s, t, g) for (s, t), g in sorted(guards.items())),
        epsilon=epsilon,
        accepting=accepting,
        accepting_component=component,
        formula=draw(st.sampled_from(["", "F G a", '(!g U y) & F "door open"'])),
    )


@st.composite
def dfas(draw, max_states: int = 5):
    """A random complete DFA with random status and accepting states."""
    from ltl2rm.automata import DFA, Status

    atoms = _atoms(draw)
    k = 1 << len(atoms)
    n = draw(st.integers(1, max_states))
    delta = tuple(tuple(draw(st.integers(0, n - 1)) for _ in range(k)) for _ in range(n))
    return DFA(
        atoms=atoms,
        states=_names(draw, n),
        initial=draw(st.integers(0, n - 1)),
        delta=delta,
        accepting=frozenset(q for q in range(n) if draw(st.booleans())),
        status=tuple(draw(st.sampled_from(list(Status))) for _ in range(n)),
        formula=draw(st.sampled_from(["", "G a", "a U b"])),
    )


@st.composite
def reward_machines(draw, max_states: int = 5):
    """A random reward machine (rewards may differ between letters of one state pair)."""
    from ltl2rm.automata import RewardConfig, RewardMachine

    d = draw(dfas(max_states))
    k = 1 << len(d.atoms)
    n = len(d.states)
    values = st.sampled_from([-1.0, 20.0, 100.0, -100.0, 0.5, 0.0])
    config = RewardConfig(
        r0=draw(values),
        progress=tuple(draw(st.lists(values, min_size=1, max_size=4))),
        violation=draw(values),
        overrides={(d.states[0], d.states[-1]): draw(values)} if draw(st.booleans()) else {},
    )
    return RewardMachine(
        atoms=d.atoms,
        states=d.states,
        initial=d.initial,
        delta=d.delta,
        reward=tuple(tuple(draw(values) for _ in range(k)) for _ in range(n)),
        status=d.status,
        distance=tuple(draw(st.none() | st.integers(0, 4)) for _ in range(n)),
        config=config,
        formula=d.formula,
    )


def case1_rm() -> RewardMachine:
    """The reward machine of (!y U b) & F b written by hand, independent of ltl2rm's compiler:
    atoms (b, y), letters 0 = {}, 1 = {b}, 2 = {y}, 3 = {b, y}; r0 -1, progress +20, violation
    -100."""
    return RewardMachine(
        atoms=("b", "y"),
        states=("(!y U b) & F b", "true", "false"),
        initial=0,
        delta=((0, 1, 2, 1), (1, 1, 1, 1), (2, 2, 2, 2)),
        reward=((-1.0, 20.0, -100.0, 20.0), (0.0,) * 4, (0.0,) * 4),
        status=(Status.OPEN, Status.DONE, Status.VIOLATED),
        distance=(1, 0, None),
        config=RewardConfig(progress=(20.0,)),
        formula="(!y U b) & F b",
    )
