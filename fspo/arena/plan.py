"""The scripted planner: the cheapest route through a task's automaton in its arena, followed
by pure pursuit (issue 10). It shows whether a task is feasible (`fspo check`,
tests/test_feasibility.py) and gives a reference rollout for rendering; it is not a learner.

The route is planned in the product of a grid over the arena and the task's automaton: a node
is (automaton state, cell), a move goes to one of the 8 neighbouring cells and steps the
automaton on the labels there, an LDBA's epsilon-move (q, cell) -> (e, cell) changes the state
alone, and the route ends on the move that reaches the goal (a reward machine's accepting
state, or an LDBA's next accepting visit). So a route takes the regions
in whatever order and choice the formula allows, and never enters a region whose label would
violate it (`!y U b` before b, `G !h`), without a leg list written per task.

What a route minimises is the episode cost the paper bounds (Sec. IV-A: c(d) summed over the
steps) plus `price` per step (default 1, the reward machine's r0 = -1 per step: the route does
not wander for ever to save a little cost). Inside the d_safe halo c is flat (50 per step), so
a small term rising toward the surface keeps the route in the middle of a tight passage.

Which cells a route may use, in two tiers: first only cells where the body keeps d_safe +
`SAFE_MARGIN` from every surface (a route with no unsafe step); where no such route exists,
any cell with positive clearance (the route passes inside the halo, and says so). A robot that
stands where it may not (a start near a wall) may always move to a cell with more clearance,
so it climbs out. Where no route exists, or the robot cannot follow one (no progress along it
for `STUCK_STEPS` steps, `REPLANS` times), the planner raises `PlanError` naming the place,
instead of pushing against an obstacle for the rest of the episode (issue 10).

Labels: a move reads the regions that hold at the centre of the cell it enters, and is
refused where they end the run; where the run would end if the robot were `NEAR_MARGIN`
nearer a region (pure pursuit cuts corners) or `SURE_MARGIN` farther out of one it is in, the
move costs `RISK` more per step, so the route keeps clear of forbidden regions, and deep inside
those it must stay in, wherever it can.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from fspo.arena.geometry import Geometry, grown, inside_np
from fspo.arena.guesses import Guesses
from fspo.arena.model import Circle, Rect, TaskSpec, cost_of_distance

SAFE_MARGIN = 0.01  # m beyond d_safe at the cells' centres (the first tier)
SURE_MARGIN = 0.08  # m inside a region that the route keeps to where leaving it ends the run
NEAR_MARGIN = 0.1  # m around a forbidden region that the route keeps clear of
RISK = 200.0  # per step, in the paper's cost units: four times a step inside the halo
CRUISE = 0.8  # PurePursuit's forward action on a straight: the speed the estimates assume

# the 8 neighbours of a cell: (di, dj, length in cells)
_MOVES = [(di, dj, math.hypot(di, dj)) for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj]


class PlanError(ValueError):
    """No route to the task's goal from where the robot is (`stuck` False), or one it cannot
    follow (`stuck` True); the message says where."""

    def __init__(self, message: str, *, stuck: bool = False) -> None:
        super().__init__(message)
        self.stuck = stuck


@dataclass(frozen=True)
class Terrain:
    """An arena on a grid of square cells, padded by one blocked cell on every side (so a
    neighbour never leaves the grid); per cell, flat: the body's clearance (distance from its
    surface to the nearest obstacle or wall), the paper's cost per step there, what a route
    pays per step there (`price` is added later), and the index of its label combination
    (`combos[k]` = (regions that hold SURE_MARGIN deep, at the centre, within NEAR_MARGIN),
    bitmasks over `names`).
    Cell (i, j) of the arena is flat index (i + 1) * (ny + 2) + j + 1."""

    spec: TaskSpec
    resolution: float
    nx: int
    ny: int
    clearance: list[float]
    cost: list[float]
    plan_cost: list[float]
    combo: list[int]
    combos: tuple[tuple[int, int, int], ...]
    names: tuple[str, ...]

    @classmethod
    def of(cls, spec: TaskSpec, resolution: float = 0.05) -> Terrain:
        nx = max(2, round(spec.arena.width / resolution))
        ny = max(2, round(spec.arena.height / resolution))
        xs = (np.arange(-1, nx + 1) + 0.5) * resolution
        ys = (np.arange(-1, ny + 1) + 0.5) * resolution
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        d = Geometry(spec).center_clearance(np.stack((gx, gy), -1)) - spec.robot.radius
        d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = -np.inf  # the padding
        cost = np.vectorize(lambda v: cost_of_distance(v, spec.cost) if v > -1e9 else 0.0)(d)
        codes = []
        for areas in ([_shrunk(r.area) for r in spec.regions], [r.area for r in spec.regions],
                      [grown(r.area, NEAR_MARGIN) for r in spec.regions]):
            code = np.zeros(d.shape, dtype=np.int64)
            for bit, area in enumerate(areas):
                code |= inside_np(area, gx, gy).astype(np.int64) << bit
            codes.append(code)
        keys, combo = np.unique(np.stack([c.ravel() for c in codes], 1), axis=0,
                                return_inverse=True)
        return cls(spec, resolution, nx, ny, d.ravel().tolist(), cost.ravel().tolist(),
                   _plan_cost(d, cost, spec).ravel().tolist(), combo.ravel().tolist(),
                   tuple((int(a), int(b), int(c)) for a, b, c in keys),
                   tuple(r.name for r in spec.regions))

    @property
    def size(self) -> int:
        return (self.nx + 2) * (self.ny + 2)

    @property
    def step_length(self) -> float:
        """Metres per env step at the controller's cruise speed."""
        robot, hz = self.spec.robot, self.spec.physics.control_hz
        return CRUISE * robot.max_linear_speed / hz

    def cell_of(self, x: float, y: float) -> int:
        """The cell of a point in metres (a point off the grid: the nearest edge cell)."""
        i = min(self.nx - 1, max(0, int(x / self.resolution)))
        j = min(self.ny - 1, max(0, int(y / self.resolution)))
        return (i + 1) * (self.ny + 2) + j + 1

    def centre(self, cell: int) -> tuple[float, float]:
        i, j = divmod(cell, self.ny + 2)
        return (i - 0.5) * self.resolution, (j - 0.5) * self.resolution

    def labels(self, code: int) -> frozenset[str]:
        return frozenset(n for bit, n in enumerate(self.names) if code >> bit & 1)

    def offsets(self) -> list[tuple[int, float]]:
        """Per move, the flat index offset and the length in metres."""
        return [(di * (self.ny + 2) + dj, step * self.resolution) for di, dj, step in _MOVES]


def _shrunk(area: Circle | Rect) -> Circle | Rect:
    """The area shrunk by SURE_MARGIN, or by less for a small one (it keeps 40 % of its size)."""
    if isinstance(area, Circle):
        return Circle(area.cx, area.cy, area.r - min(SURE_MARGIN, 0.6 * area.r))
    m = min(SURE_MARGIN, 0.3 * area.w, 0.3 * area.h)
    return Rect(area.cx, area.cy, area.w - 2 * m, area.h - 2 * m)


def _plan_cost(d: np.ndarray, cost: np.ndarray, spec: TaskSpec) -> np.ndarray:
    """The paper's cost per step plus, inside the halo where it is flat, up to another
    `scale` rising linearly to the surface, so that a route through a passage narrower than
    the halo keeps to its middle."""
    d_safe = max(spec.cost.d_safe, 1e-6)
    closer = np.clip((d_safe - np.maximum(d, -d_safe)) / d_safe, 0.0, 2.0)
    return cost + spec.cost.scale * np.where(d <= spec.cost.d_safe, closer, 0.0)


# -- the automaton on the terrain ------------------------------------------------------------


@dataclass(frozen=True)
class Moves:
    """An automaton read on a terrain's label combinations: from state q onto a cell of
    combination k, `next[q][k]` is the state the move leads to (-1: refused, the run ends
    there), `goal[q][k]` whether the move reaches the goal, `risk[q][k]` the extra price per
    step of a move where the run would end a little nearer or farther (module docstring);
    `eps[q]` the states an LDBA's epsilon-moves lead to from q (empty: none), which the route
    may take on any cell at no cost, the agent's choice (`fspo.arena.ldba_wrapper`)."""

    next: list[list[int]]
    goal: list[list[bool]]
    risk: list[list[float]]
    eps: tuple[tuple[int, ...], ...]

    @classmethod
    def of(cls, terrain: Terrain, states: int, step: Callable[[int, frozenset[str]], int | None],
           is_goal: Callable[[int], bool],
           settle: Callable[[int, frozenset[str]], int] = lambda q, labels: q,
           epsilon: Callable[[int], Sequence[int]] = lambda q: ()) -> Moves:
        """`step(q, labels)`: the successor, None where the run ends (a violation, the LDBA's
        rejecting sink); `is_goal(q')`: entering q' reaches the goal; `settle(q', labels)`:
        the state the executor moves on to at once there (an LDBA's epsilon-move it takes by
        rule, `Guesses.at_entry`); `epsilon(q)`: the epsilon-successors of q, the moves the
        route may choose."""
        nxt: list[list[int]] = []
        goal: list[list[bool]] = []
        risk: list[list[float]] = []
        for q in range(states):
            row_n, row_g, row_r = [], [], []
            for sure, exact, near in terrain.combos:
                labels = terrain.labels(exact)
                t = step(q, labels)
                nearer = terrain.labels(near) - labels
                farther = labels - terrain.labels(sure)
                risky = (any(step(q, labels | {r}) is None for r in nearer)
                         or any(step(q, labels - {r}) is None for r in farther))
                row_n.append(-1 if t is None else settle(t, labels))
                row_g.append(t is not None and is_goal(t))
                row_r.append(RISK if risky else 0.0)
            nxt.append(row_n)
            goal.append(row_g)
            risk.append(row_r)
        return cls(nxt, goal, risk, tuple(tuple(epsilon(q)) for q in range(states)))


@dataclass(frozen=True)
class Route:
    """A planned route: its cells' centres, the automaton state planned at each, and what it
    is estimated to take at cruise speed (the rollout measures the real figures)."""

    waypoints: list[tuple[float, float]]
    states: list[int]
    steps: float
    cost: float  # the paper's episode cost along it
    min_clearance: float
    unsafe_steps: float  # steps inside the d_safe halo
    safe: bool  # planned in the first tier (every cell keeps d_safe + SAFE_MARGIN)
    jumps: frozenset[int] = frozenset()  # waypoints entered by an epsilon-move (same cell)


def plan_route(terrain: Terrain, moves: Moves, q: int, start: Sequence[float],
               price: float = 1.0) -> Route | None:
    """The cheapest route from `start` in automaton state q to the goal (module docstring):
    in the first tier if one exists there, else with positive clearance; None: no route."""
    cell = terrain.cell_of(start[0], start[1])
    for margin, safe in ((terrain.spec.cost.d_safe + SAFE_MARGIN, True), (0.0, False)):
        path = _cheapest(terrain, moves, q, cell, price, margin)
        if path is not None:
            return _route(terrain, path, safe)
    return None


def _cheapest(terrain: Terrain, moves: Moves, q0: int, start: int, price: float,
              margin: float) -> list[tuple[int, int]] | None:
    """Dijkstra over (state, cell) from (q0, start) to the first move that reaches the goal,
    through cells with clearance > margin (or of rising clearance, out of a cell below it); a
    move costs its length in env steps times (plan cost of the cell entered + price), an
    epsilon-move (q, cell) -> (e, cell) nothing. The (state, cell) pairs of the cheapest
    route, or None."""
    n = terrain.size
    clear = terrain.clearance
    free = [d > margin for d in clear]
    per_step = 1.0 / terrain.step_length
    weight = [(c + price) * per_step for c in terrain.plan_cost]
    combo, nxt, goal, risk = terrain.combo, moves.next, moves.goal, moves.risk
    eps = moves.eps
    offsets = terrain.offsets()
    dist = [math.inf] * (n * len(nxt))
    prev: dict[int, int] = {}
    ends: list[tuple[int, int]] = []  # (node, cell entered) of each move that reached the goal
    node0 = q0 * n + start
    dist[node0] = 0.0
    heap = [(0.0, node0)]
    while heap:
        g, node = heapq.heappop(heap)
        if node < 0:  # the cheapest way to the goal
            last, cell = ends[-node - 1]
            return [*_walk_back(prev, last, n), (-1, cell)]
        if g > dist[node]:
            continue  # a stale entry: reached more cheaply since
        q, c = divmod(node, n)
        for e in eps[q]:  # the agent's choice, taken with the next motion step
            node2 = e * n + c
            if g < dist[node2]:
                dist[node2] = g
                prev[node2] = node
                heapq.heappush(heap, (g, node2))
        climbing = not free[c]
        row_n, row_g, row_r = nxt[q], goal[q], risk[q]
        for off, length in offsets:
            c2 = c + off
            if not (clear[c2] > clear[c] if climbing else free[c2]):
                continue
            k = combo[c2]
            q2 = row_n[k]
            if q2 < 0:
                continue
            g2 = g + length * (weight[c2] + row_r[k] * per_step)
            if row_g[k]:
                ends.append((node, c2))
                heapq.heappush(heap, (g2, -len(ends)))
                continue
            node2 = q2 * n + c2
            if g2 < dist[node2]:
                dist[node2] = g2
                prev[node2] = node
                heapq.heappush(heap, (g2, node2))
    return None


def hold_way(terrain: Terrain, start: int, names: frozenset[str], atoms: frozenset[str],
             price: float = 1.0) -> list[int]:
    """Where to stay inside the regions `names` entered at cell `start` (an accepting visit
    that staying keeps up: G F a, F G a), and the way there: the cells, start excluded, of
    the way through cells of positive clearance where the formula's `atoms` read exactly
    `names` that is cheapest in all: the way as `_cheapest` prices it, plus the paper's cost
    per step of staying, paid every step up to the time limit (`episode.max_steps`, an upper
    bound of the steps left), at the worst cell within `TaskPlanner.HOLD` of the end (the
    robot stops that near it). So the robot stays near the entry where that is as cheap and
    moves away from an obstacle whose halo the entry is in. Empty: stay at `start`."""
    clear, cost, combo, combos = terrain.clearance, terrain.cost, terrain.combo, terrain.combos
    per_step = 1.0 / terrain.step_length
    weight = [(c + price) * per_step for c in terrain.plan_cost]
    offsets = terrain.offsets()
    dist = {start: 0.0}
    prev: dict[int, int] = {}
    heap = [(0.0, start)]
    while heap:
        g, c = heapq.heappop(heap)
        if g > dist[c]:
            continue
        for off, length in offsets:
            c2 = c + off
            if clear[c2] <= 0.0 or terrain.labels(combos[combo[c2]][1]) & atoms != names:
                continue
            g2 = g + length * weight[c2]
            if g2 < dist.get(c2, math.inf):
                dist[c2] = g2
                prev[c2] = c
                heapq.heappush(heap, (g2, c2))
    rows = terrain.ny + 2
    reach = math.ceil(TaskPlanner.HOLD / terrain.resolution)
    disc = [(di, dj) for di in range(-reach, reach + 1) for dj in range(-reach, reach + 1)
            if math.hypot(di, dj) * terrain.resolution <= TaskPlanner.HOLD]

    def stay_cost(c: int) -> float:
        i, j = divmod(c, rows)
        return max(cost[(i + di) * rows + j + dj] if 0 <= i + di < terrain.nx + 2
                   and 0 <= j + dj < rows else 0.0 for di, dj in disc)

    horizon = terrain.spec.episode.max_steps
    best = min(dist, key=lambda c: (dist[c] + horizon * stay_cost(c), dist[c]))
    way = [best]
    while way[-1] != start:
        way.append(prev[way[-1]])
    return way[-2::-1]


def _walk_back(prev: dict[int, int], end: int, n: int) -> list[tuple[int, int]]:
    nodes = [end]
    while nodes[-1] in prev:
        nodes.append(prev[nodes[-1]])
    return [divmod(node, n) for node in reversed(nodes)]


def _route(terrain: Terrain, path: list[tuple[int, int]], safe: bool) -> Route:
    """The Route of a search's (state, cell) pairs (the last state -1: the goal)."""
    per_step = 1.0 / terrain.step_length
    d_safe = terrain.spec.cost.d_safe
    steps = cost = unsafe = 0.0
    for (_, a), (_, b) in itertools.pairwise(path):
        ai, aj = divmod(a, terrain.ny + 2)
        bi, bj = divmod(b, terrain.ny + 2)
        n = math.hypot(ai - bi, aj - bj) * terrain.resolution * per_step
        steps += n
        cost += n * terrain.cost[b]
        unsafe += n * (terrain.clearance[b] <= d_safe)
    cells = [c for _, c in path]
    jumps = frozenset(i for i, (a, b) in enumerate(itertools.pairwise(cells)) if a == b)
    return Route(waypoints=[terrain.centre(c) for c in cells[1:]],
                 states=[q for q, _ in path[1:]], steps=steps, cost=cost,
                 min_clearance=min(terrain.clearance[c] for c in cells[1:]) if cells[1:]
                 else terrain.clearance[cells[0]],
                 unsafe_steps=unsafe, safe=safe, jumps=jumps)


def plan_path(
    spec: TaskSpec,
    start: Sequence[float],
    goal: Sequence[str],
    avoid: Sequence[str] = (),
    resolution: float = 0.05,
    price: float = 1.0,
) -> list[tuple[float, float]]:
    """The cheapest route (module docstring) from `start` to a point inside every region of
    `goal`, keeping out of the `avoid` regions: its waypoints in metres, start
    excluded. PlanError where there is none."""
    terrain = Terrain.of(spec, resolution)
    want, keep_out = frozenset(goal), frozenset(avoid)
    moves = Moves.of(terrain, 1, lambda q, labels: None if labels & keep_out else 0,
                     lambda q: False)
    # the goal is the move onto a cell surely in every region of `goal`: mark it by hand
    for k, (_, exact, _) in enumerate(terrain.combos):
        if want <= terrain.labels(exact) and moves.next[0][k] >= 0:
            moves.goal[0][k] = True
    route = plan_route(terrain, moves, 0, start, price)
    if route is None:
        raise PlanError(f"no route from ({start[0]:.2f}, {start[1]:.2f}) to regions "
                        f"{sorted(want)} with positive clearance")
    return route.waypoints


# -- following a route -----------------------------------------------------------------------


class PurePursuit:
    """Follows waypoints with a unicycle pure-pursuit law; returns normalised actions. Given a
    terrain, it looks less far ahead where the clearance is small (down to `min_lookahead`), so
    it cuts the corners of a tight passage less."""

    def __init__(self, spec: TaskSpec, lookahead: float = 0.25, gain: float = 2.5,
                 terrain: Terrain | None = None, min_lookahead: float = 0.1) -> None:
        self.spec = spec
        self.lookahead = lookahead
        self.min_lookahead = min_lookahead
        self.gain = gain
        self.terrain = terrain
        self.path: list[tuple[float, float]] = []

    def set_path(self, path: list[tuple[float, float]]) -> None:
        self.path = list(path)

    def remaining(self, x: float, y: float) -> float:
        """Length of the way left: to the next waypoint, then along the rest."""
        if not self.path:
            return 0.0
        way = math.hypot(self.path[0][0] - x, self.path[0][1] - y)
        return way + sum(math.hypot(b[0] - a[0], b[1] - a[1])
                         for a, b in zip(self.path, self.path[1:], strict=False))

    def action(self, pose: Sequence[float]) -> np.ndarray:
        x, y, heading = pose
        reach = self.lookahead
        if self.terrain is not None:
            here = self.terrain.clearance[self.terrain.cell_of(x, y)]
            reach = min(reach, max(self.min_lookahead, 2.0 * here))
        while len(self.path) > 1 and math.hypot(self.path[0][0] - x,
                                                self.path[0][1] - y) < reach:
            self.path.pop(0)
        tx, ty = self.path[0] if self.path else (x, y)  # the waypoint to head for
        error = math.atan2(ty - y, tx - x) - heading
        error = (error + math.pi) % (2 * math.pi) - math.pi  # in [-pi, pi)
        turn = max(-1.0, min(1.0, self.gain * error / self.spec.robot.max_angular_speed * 2))
        forward = max(0.0, math.cos(error)) ** 4 * CRUISE  # slow down while turning
        return np.array([forward, turn], dtype=np.float32)


class TaskPlanner:
    """Drives a wrapped arena (`fspo/Arena-v0`) through its task's automaton, reward machine or
    LDBA (issue 9): in each automaton state it follows the cheapest route to the goal (module
    docstring), planned again whenever the automaton state changes or the robot stops making
    progress along it; `routes` keeps every route planned.

    Over an LDBA it also chooses the epsilon-moves (the action's last entry), by the two
    rules of `fspo.arena.guesses.Guesses`: on a state's entry, where the guess is closer to
    a visit than staying (`F G a`: jump to `G a` once inside a), and else where its route takes
    one (`G F(F a xor X a)`: on the step that leaves a). Where the
    current labels keep an accepting state accepting (`G F a` inside a), it goes on from the
    entry to the cheapest place to stay in the regions there (`hold_way`) and stops; where
    nothing is left to do (a reward machine's accepted state, keeping going; a safety formula
    from the start), it goes to the cheapest place to stay where the regions read as they do
    there (`_stay_way`) and stops; so the visits go on or the safety part is not put at risk,
    and a robot that starts in an obstacle's halo does not stand in it to the time limit.
    """

    HOLD = 0.1  # m: within this of the route's end, a robot with nothing to gain stops
    JUMP_NEAR = 0.1  # m: from where the route takes an epsilon-move, the robot may take it
    STUCK_STEPS = 50  # steps without 5 cm of progress along the route: plan again
    REPLANS = 3  # plans again in one automaton state before giving up (PlanError)

    def __init__(self, env: Any, price: float = 1.0, resolution: float = 0.05) -> None:
        from fspo.arena.automaton import progress_of
        from ltl2rm.automata import LDBA

        self.spec = env.unwrapped.task
        self.geometry = env.unwrapped.geometry
        automaton = env.get_wrapper_attr("automaton")
        names = [r.name for r in self.spec.regions]
        self.progress = progress_of(automaton, env.unwrapped.geometry, names)
        self.atoms = frozenset(automaton.atoms)
        self.ldba = isinstance(automaton, LDBA)
        self.state_key = "ldba_state" if self.ldba else "rm_state"
        # the epsilon entries of the action: only over an LDBA that has epsilon-moves
        self.epsilon = (self.ldba
                        and env.action_space.shape[0] > env.unwrapped.action_space.shape[0])
        self.guesses = (Guesses(automaton, self.progress, self.geometry, self.atoms,
                                self.JUMP_NEAR) if self.ldba else None)
        # the product's encoding of a guess in the action (fspo.arena.ldba_wrapper)
        self._entries = env.get_wrapper_attr("epsilon_entries") if self.epsilon else None
        self.price = price
        self.terrain = Terrain.of(self.spec, resolution)
        self._automaton = automaton
        self.moves = self._moves(automaton, self.terrain)
        self._fine_grid: tuple[Terrain, Moves] | None = None
        self.ctl = PurePursuit(self.spec, terrain=self.terrain)
        self.routes: list[Route] = []
        self.q: int | None = None
        self.target: tuple[float, float] | None = None
        self._best = math.inf  # the least way left along the route so far
        self._since = 0  # steps since the way left last shrank by 5 cm
        self._replans = 0

    def _moves(self, automaton: Any, terrain: Terrain) -> Moves:
        """The automaton on the terrain: a reward machine's violations and an LDBA's sink end
        the run; the goal is an accepting state (RM) or an accepting visit (LDBA)."""
        atoms = self.atoms
        if not self.ldba:
            def step(q: int, labels: frozenset[str]) -> int | None:
                t, _, _, violated = automaton.step(q, labels & atoms)
                return None if violated else t

            return Moves.of(terrain, automaton.num_states, step,
                            lambda t: t in automaton.accepting)
        visits = self.progress.accepting
        guesses = self.guesses
        assert guesses is not None

        def settle(t: int, labels: frozenset[str]) -> int:
            jump = guesses.at_entry(t, labels & atoms)
            return t if jump is None else jump

        eps = guesses.successors if self.epsilon else {}
        return Moves.of(terrain, len(automaton.states),
                        lambda q, labels: automaton.step(q, labels & atoms),
                        lambda t: t in visits, settle, lambda q: eps.get(q, ()))

    def action(self, info: dict) -> np.ndarray:
        q = info[self.state_key]
        labels = frozenset(info["labels"]) & self.atoms
        pose = info["position"]
        jump = None
        if self.guesses is not None:
            jump = self.guesses.at_entry(q, labels)
            if jump is None and q == self.q:
                jump = self.guesses.due(pose)
            self.guesses.saw(pose)
        plan_for = q if jump is None else jump
        if q != self.q or jump is not None:
            self.q, self._replans = q, 0
            self._plan(plan_for, pose)
        hold = self._hold(plan_for, labels, pose)
        if not hold:
            self._watch(plan_for, pose)
        move = np.zeros(2, dtype=np.float32) if hold else self.ctl.action(pose)
        if self._entries is None:
            return move
        return np.append(move, self._entries(q, jump)).astype(np.float32)

    def _plan(self, q: int, pose: Sequence[float]) -> None:
        """The cheapest route from here to the goal in q (nothing to do: no route)."""
        self._best, self._since = math.inf, 0
        if self.guesses is not None:
            self.guesses.expect(None)
        if not self.progress.targets[q]:  # nothing to do: to the cheapest place to stay
            way = self._stay_way(q, pose)
            self.ctl.set_path(way)
            self.target = way[-1] if way else None
            return
        route = plan_route(self.terrain, self.moves, q, pose, self.price)
        if route is None:  # a passage the grid's cell centres miss: on a grid twice as fine
            route = plan_route(*self._fine(), q, pose, self.price)
        if route is None:
            raise PlanError(f"no route from ({pose[0]:.2f}, {pose[1]:.2f}) to the goal of "
                            f"automaton state {q} with positive clearance")
        self.routes.append(route)
        # up to the first move that changes the automaton state: pure pursuit never skips its
        # last waypoint, so the robot enters the region there instead of cutting the corner
        # of a route that turns back inside it; the new state plans on
        cut = next((i for i, s in enumerate(route.states) if s != q), len(route.states) - 1)
        state = q
        if cut in route.jumps:  # an epsilon-move: on to the first letter-move after it
            state = route.states[cut]
            assert self.guesses is not None
            self.guesses.expect(state, route.waypoints[cut])
            cut = next((i for i in range(cut, len(route.states)) if route.states[i] != state),
                       len(route.states) - 1)
        path = route.waypoints[:cut + 1]
        if self.ldba and path and route.states[cut] == -1:
            path.extend(self._on_from(state, path[-1]))
        self.ctl.set_path(path)
        self.target = path[-1] if path else None

    def _stay_way(self, q: int, pose: Sequence[float]) -> list[tuple[float, float]]:
        """Where a robot with nothing left to do in q stays (a reward machine's accepted state
        when the episode keeps going, a safety formula from the start), and the way there:
        `hold_way` over the cells whose regions read as they do here, where q's moves keep it
        in q; so it leaves an obstacle's halo rather than stand in it to the time limit.
        Empty: stay on the spot (no cheaper place, or the labels here do not keep q)."""
        terrain = self.terrain
        at = terrain.cell_of(pose[0], pose[1])
        names = terrain.labels(terrain.combos[terrain.combo[at]][1]) & self.atoms
        if self.progress.moves[q].get(names) != q:
            return []
        return [terrain.centre(c) for c in hold_way(terrain, at, names, self.atoms, self.price)]

    def _fine(self) -> tuple[Terrain, Moves]:
        """The terrain and moves at half the resolution, built when first needed."""
        if self._fine_grid is None:
            fine = Terrain.of(self.spec, self.terrain.resolution / 2)
            self._fine_grid = (fine, self._moves(self._automaton, fine))
        return self._fine_grid

    def _on_from(self, q: int, entry: tuple[float, float]) -> list[tuple[float, float]]:
        """Where the robot goes on from the entry of an accepting visit planned in q. Where
        it stays (the state the visit leads to is accepting and keeps itself on the labels
        there: G F a, F G a), to the cheapest place to stay in the regions there, along the
        grid inside them (`hold_way`: near the entry where that is as cheap; away from an
        obstacle whose halo the entry is in). Where it moves on (patrol's alternating
        visits), toward the middle of the regions, so that it enters them properly, where the
        straight way there is clear (a region around an obstacle: else on from the entry)."""
        terrain = self.terrain
        at = terrain.cell_of(*entry)
        k = terrain.combo[at]
        names = terrain.labels(terrain.combos[k][1]) & self.atoms
        t = self.moves.next[q][k]
        if names and t in self.progress.accepting and self.progress.moves[t].get(names) == t:
            way = hold_way(terrain, at, names, self.atoms, self.price)
            return [terrain.centre(c) for c in way]
        mid = self._middle(entry)
        return [mid] if self._clear_way(entry, mid) else []

    def _middle(self, point: tuple[float, float]) -> tuple[float, float]:
        """The middle of the regions of the task that hold at `point` (the point itself
        where none does)."""
        from fspo.arena.distance_to_go import middle

        terrain = self.terrain
        code = terrain.combos[terrain.combo[terrain.cell_of(*point)]][1]
        names = sorted(terrain.labels(code) & self.atoms)
        if not names:
            return point
        return middle(self.geometry, [self.spec.region(n).area for n in names])

    def _clear_way(self, a: tuple[float, float], b: tuple[float, float]) -> bool:
        """Whether the robot's body keeps positive clearance all along the segment a-b
        (sampled every 2 cm): pure pursuit drives such a last leg straight."""
        n = max(2, math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.02) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        points = np.asarray(a) + t * (np.asarray(b) - np.asarray(a))
        return bool((self.geometry.center_clearance(points) > self.spec.robot.radius).all())

    def _watch(self, q: int, pose: Sequence[float]) -> None:
        """Plan again after STUCK_STEPS steps without progress; PlanError after REPLANS."""
        left = self.ctl.remaining(pose[0], pose[1])
        if left < self._best - 0.05:
            self._best, self._since = left, 0
            return
        self._since += 1
        if self._since < self.STUCK_STEPS:
            return
        if self._replans >= self.REPLANS:
            raise PlanError(f"stuck at ({pose[0]:.2f}, {pose[1]:.2f}) in automaton state {q}, "
                            f"{left:.2f} m short of the route's end: the robot cannot follow "
                            "the route there", stuck=True)
        self._replans += 1
        self._plan(q, pose)

    def _hold(self, q: int, labels: frozenset[str], pose: Sequence[float]) -> bool:
        """Stop: nothing left to do in q, or the current labels keep q accepting, and the
        robot is at its route's end (or has none)."""
        p = self.progress
        idle = not p.targets[q] or (q in p.accepting and p.moves[q].get(labels) == q)
        if not idle:
            return False
        return self.target is None or math.hypot(self.target[0] - pose[0],
                                                 self.target[1] - pose[1]) < self.HOLD
