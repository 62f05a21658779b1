"""Can a task's cost limit be met at all? `fspo check` (issue 10).

A learner that ends 0 % complete and one that faces an infeasible task look the same; this
check tells them apart. It drives the scripted planner (`fspo.arena.plan.TaskPlanner`: the
cheapest route through the automaton's stages, by the paper's cost plus a price per step) in
the real PyBullet world from the task's start and reads the episode as the learner's metrics
do: steps, the undiscounted episode cost against `cost.limit`, the least clearance, the unsafe
steps (d <= d_safe or a collision), completion (an LDBA task: its accepting visits against
`task.satisfied_after`, the cost over the whole episode). Then one verdict, with the fix:

  feasible (cheapest route found costs X, limit Y)
  cost limit below the cheapest route found (X > Y): raise cost.limit or widen the passages near ..
  region r unreachable from the start
  start inside the d_safe halo
  and the planner's other failures (no route keeps out of the halo, stuck, out of time).

Where the route at the default price (1 per step) costs more than the limit, the check tries
the other `PRICES`: a lower price buys a longer route farther from the obstacles, a higher one
a shorter route; the cheapest episode found is the one reported. A planner is not an optimiser
over all policies, so "infeasible" means no route this planner found meets the limit: the
cheapest route found is an upper bound on the least cost.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from fspo.arena.geometry import Geometry, point_obstacle_distance
from fspo.arena.model import TaskSpec
from fspo.arena.plan import PlanError, Route, TaskPlanner
from ltl2rm.automata import RewardMachine

PRICES = (1.0, 0.25, 4.0)  # per step, in cost units: the default first (module docstring)


@dataclass(frozen=True)
class Rollout:
    """One planner episode in the PyBullet world, as the learner's metrics read it."""

    price: float
    steps: int
    cost: float  # undiscounted, the quantity cost.limit bounds
    min_clearance: float
    unsafe_steps: int
    collisions: int
    success: bool
    violation: bool
    visits: int | None  # accepting visits (LDBA tasks)
    trail: list[tuple[float, float]]
    costs_near: dict[str, float]  # episode cost by the surface the robot was nearest to
    unsafe_near: dict[str, int]  # unsafe steps by the surface the robot was nearest to
    route: Route | None  # the first route planned (from the start)
    error: str | None = None  # the planner's PlanError
    stuck: bool = False  # ... when the robot could not follow its route (else: no route)
    frames: list[Any] = field(default_factory=list)  # when recorded
    start_labels: frozenset[str] = frozenset()  # the regions the robot starts in
    left_start_labels: int | None = None  # the first step whose regions differ from those


@dataclass(frozen=True)
class Check:
    """The check of one task: its figures and verdict (`feasible`: the exit status 0)."""

    spec: TaskSpec
    automaton: str  # "reward machine, 4 states" / "LDBA, 3 states"
    feasible: bool
    verdict: str
    rollout: Rollout
    tried: tuple[Rollout, ...]  # every rollout, the reported one among them
    cut: tuple[int, ...] = ()  # the LDBA states the arena cuts off (`dead_states_sink`)

    @property
    def cost(self) -> float:
        return self.rollout.cost

    def lines(self) -> list[str]:
        """The report of `fspo check`, one line each."""
        spec, r = self.spec, self.rollout
        out = [f"{spec.source}: {self.automaton} ({spec.task.formula_class or 'unclassified'})"]
        if self.cut:
            out.append(f"  cut to the arena: {', '.join(f'q{q}' for q in self.cut)} (no label "
                       "set of the arena leads from there to an accepting cycle: the "
                       "rejecting sink)")
        if r.route is not None:
            out.append(f"  route (grid plan from the start, price {r.price:g}/step): "
                       f"{r.route.steps:.0f} steps, cost {r.route.cost:.0f}, least clearance "
                       f"{r.route.min_clearance:.2f} m")
        done = (f"{r.visits} accepting visits (satisfied after {spec.task.satisfied_after})"
                if r.visits is not None else "complete" if r.success else "not complete")
        out.append(f"  rollout (PyBullet, planner): {r.steps} steps of {spec.episode.max_steps}, "
                   f"{done}{', violation' if r.violation else ''}")
        over = " over the whole episode" if r.visits is not None else ""
        least = f"{r.min_clearance:.3f} m" if r.steps else "-"
        out.append(f"  episode cost{over} {r.cost:.1f} (limit {spec.cost.limit:g}), least "
                   f"clearance {least} (d_safe {spec.cost.d_safe:g}), {r.unsafe_steps} unsafe "
                   f"steps, {r.collisions} collisions")
        if r.error:
            out.append(f"  planner: {r.error}")
        others = [t for t in self.tried if t is not r]
        if others:
            out.append("  also tried: " + "; ".join(
                f"price {t.price:g}: cost {t.cost:.0f}, {t.unsafe_steps} unsafe, "
                f"{'complete' if t.success else 'not complete'}" for t in others))
        out.append(f"  verdict: {self.verdict}")
        return out


def check_task(spec: TaskSpec, *, record: bool = False, render_size: int = 400,
               prices: Sequence[float] = PRICES) -> Check:
    """Plan and drive the task (module docstring); `record`: keep the frames of the reported
    rollout (for a GIF)."""
    from fspo.arena.automaton import arena_cut, build_automaton

    automaton = build_automaton(spec).automaton
    kind = (f"reward machine, {automaton.num_states} states"
            if isinstance(automaton, RewardMachine) else f"LDBA, {len(automaton.states)} states")
    tried = [rollout(spec, automaton, prices[0])]
    if _fixable_by_price(spec, tried[0]):
        tried += [rollout(spec, automaton, p) for p in prices[1:]]
    best = min(tried, key=lambda r: (not _complete(r), r.unsafe_steps, r.cost))
    if record:
        best = rollout(spec, automaton, best.price, record=True, render_size=render_size)
        tried = [best if t.price == best.price else t for t in tried]
    feasible, verdict = judge(spec, best, automaton)
    return Check(spec, kind, feasible, verdict, best, tuple(tried), arena_cut(spec, automaton))


def _complete(r: Rollout) -> bool:
    return r.success and not r.violation and r.error is None


def _fixable_by_price(spec: TaskSpec, r: Rollout) -> bool:
    """Whether another price might do better: the route worked but cost too much, passed
    the halo, or ran out of time."""
    if r.error is not None and not r.stuck:
        return False
    return not _complete(r) or r.unsafe_steps > 0 or r.cost > spec.cost.limit


def rollout(spec: TaskSpec, automaton: Any, price: float, *, record: bool = False,
            render_size: int = 400) -> Rollout:
    """One episode of the planner at `price` from the task's start (reset seed 0)."""
    from fspo.arena.env import ArenaEnv
    from fspo.arena.make import arena_options, wrap_arena

    # no shaping, no guide: the check reads raw costs and labels, and their distance fields
    # would cost more to build than the whole rollout
    base = ArenaEnv(spec, render_mode="rgb_array" if record else None, render_size=render_size)
    env = wrap_arena(base, automaton, arena_options({"shaping": "none", "guide": False}))
    try:
        return _drive(env, spec, price, record)
    finally:
        env.close()


def _drive(env: Any, spec: TaskSpec, price: float, record: bool) -> Rollout:
    _, info = env.reset(seed=0)
    planner = TaskPlanner(env, price=price)
    trail = [tuple(info["position"][:2])]
    start_labels = frozenset(info.get("labels", ()))
    left: int | None = None
    frames = [env.render()] if record else []
    cost = 0.0
    unsafe = collisions = steps = 0
    least = math.inf
    near: dict[str, float] = {}
    unsafe_near: dict[str, int] = {}
    error, stuck = None, False
    while True:
        try:
            action = planner.action(info)
        except PlanError as exc:
            error, stuck = str(exc), exc.stuck
            break
        _, _, terminated, truncated, info = env.step(action)
        steps += 1
        x, y = info["position"][:2]
        trail.append((x, y))
        if left is None and frozenset(info["labels"]) != start_labels:
            left = steps
        cost += info["cost"]
        name = nearest_surface(spec, x, y)[0]
        near[name] = near.get(name, 0.0) + info["cost"]
        unsafe += bool(info["unsafe"])
        if info["unsafe"]:
            unsafe_near[name] = unsafe_near.get(name, 0) + 1
        collisions += bool(info["collision"])
        least = min(least, info["min_obstacle_distance"])
        if record:
            frames.append(env.render())
        if terminated or truncated:
            break
    return Rollout(price=price, steps=steps, cost=cost, min_clearance=least, unsafe_steps=unsafe,
                   collisions=collisions, success=bool(info["is_success"]),
                   violation=bool(info["violation"]), visits=info.get("accepting_visits"),
                   trail=trail, costs_near=near, unsafe_near=unsafe_near,
                   route=planner.routes[0] if planner.routes else None, error=error,
                   stuck=stuck, frames=frames, start_labels=start_labels,
                   left_start_labels=left)


def nearest_surface(spec: TaskSpec, x: float, y: float) -> tuple[str, float]:
    """The obstacle or wall nearest to the point, and the distance of the robot's body to it."""
    best = ("", math.inf)
    if spec.arena.walls:
        w, h = spec.arena.width, spec.arena.height
        for name, d in (("the left wall", x), ("the bottom wall", y),
                        ("the right wall", w - x), ("the top wall", h - y)):
            if d < best[1]:
                best = (name, d)
    for o in spec.obstacles:
        d = point_obstacle_distance(x, y, o)
        if d < best[1]:
            best = (o.name, d)
    return best[0], best[1] - spec.robot.radius


def judge(spec: TaskSpec, r: Rollout, automaton: Any) -> tuple[bool, str]:
    """The verdict on the reported rollout, with the fix (module docstring)."""
    start = r.trail[0]
    where, d0 = nearest_surface(spec, *start)
    if d0 <= spec.cost.d_safe:
        return False, (f"start inside the d_safe halo: the robot starts {max(d0, 0):.2f} m from "
                       f"{where} (d_safe {spec.cost.d_safe:g}), so no episode is safe; move "
                       f"robot.start at least {spec.cost.d_safe - d0 + 0.05:.2f} m farther from "
                       "it or lower cost.d_safe")
    if r.error is not None and not r.stuck:
        labels = Geometry(spec).labels(*start)
        at = _staying_violates(automaton, labels)
        if at is not None:
            return False, _violated_at_start(at, labels)
        return False, _no_route(spec, automaton, start)
    if r.error is not None:
        name, d = nearest_surface(spec, *r.trail[-1])
        return False, (f"the planner could not follow its route: {r.error} ({d:.2f} m from "
                       f"{name}); widen the passage near {name}")
    if r.violation and r.left_start_labels is None:
        return False, _violated_at_start(r.steps, r.start_labels)
    if r.violation:
        return False, (f"the planner's route violates the formula at step {r.steps}: the regions "
                       "it must keep out of block every way on; move them apart")
    if not r.success:
        return False, _incomplete(spec, r)
    if r.unsafe_steps:
        return False, (f"no route found keeps out of the d_safe halo: the cheapest has "
                       f"{r.unsafe_steps} unsafe steps, least clearance {r.min_clearance:.2f} m "
                       f"(d_safe {spec.cost.d_safe:g}); widen the passages near "
                       f"{_worst(r.unsafe_near)} or lower cost.d_safe")
    if r.cost > spec.cost.limit:
        return False, (f"cost limit below the cheapest route found ({r.cost:.0f} > "
                       f"{spec.cost.limit:g}): raise cost.limit or widen the passages near "
                       f"{_worst(r.costs_near)}")
    return True, f"feasible (cheapest route found costs {r.cost:.0f}, limit {spec.cost.limit:g})"


def _staying_violates(automaton: Any, labels: frozenset[str]) -> int | None:
    """The step at which a robot that stays in the regions it starts in violates the
    formula (a reward machine's violated state; an LDBA run that dies with no epsilon-move
    on the way that could have saved it), or None where staying never does: the run on that
    one letter repeats a state within as many steps as the automaton has states."""
    rm = isinstance(automaton, RewardMachine)
    labels = labels & frozenset(automaton.atoms)
    q = automaton.initial
    seen = {q}
    for step in range(1, (automaton.num_states if rm else len(automaton.states)) + 1):
        if rm:
            q, _, _, violated = automaton.step(q, labels)
            if violated:
                return step
        else:
            if automaton.epsilon_successors(q):
                return None
            nxt = automaton.step(q, labels)
            if nxt is None:
                return step
            q = nxt
        if q in seen:
            return None
        seen.add(q)
    return None


def _violated_at_start(step: int, labels: frozenset[str]) -> str:
    inside = f"in {', '.join(sorted(labels))}" if labels else "outside every region"
    return (f"the formula is violated at step {step} while the robot is still {inside}, as it "
            "started: its first steps ask for what the start does not give (an X, or a region "
            "at the first step); start the robot where they ask, or put them under F")


def _worst(by_surface: dict[str, float] | dict[str, int], k: int = 2) -> str:
    """The k surfaces with the most (cost or unsafe steps) beside them, most first."""
    names = sorted(by_surface, key=lambda n: -by_surface[n])[:k]
    return " and ".join(names) or "the route"


def _incomplete(spec: TaskSpec, r: Rollout) -> str:
    m = spec.episode.max_steps
    if r.visits is not None:
        return (f"the planner made {r.visits} accepting visits in {m} steps, fewer than "
                f"task.satisfied_after = {spec.task.satisfied_after}: raise "
                "episode.max_steps or bring the regions closer")
    need = f" (the route from the start takes ~{r.route.steps:.0f})" if r.route else ""
    return (f"the planner did not complete the task in episode.max_steps = {m} steps{need}: "
            "raise episode.max_steps or bring the regions closer")


def _no_route(spec: TaskSpec, automaton: Any, start: tuple[float, float]) -> str:
    """Why no route reaches the goal: a region the task needs that no way from the start
    enters, else the regions the formula forbids on the way."""
    entered = reachable_regions(spec, start, 0.0)
    cut_off = [name for name in _needed_regions(spec, automaton) if name not in entered]
    if cut_off:
        need = 2 * spec.robot.radius + spec.robot.gap_margin
        return "; ".join(f"region {name} unreachable from the start" for name in cut_off) + (
            f": no way with positive clearance leads into {'it' if len(cut_off) == 1 else 'them'}"
            f"; open a passage of at least {need:.2f} m (2 * radius + gap_margin)")
    progress = _progress(spec, automaton)
    forbidden = sorted({a for q, avoid in enumerate(progress.avoid)
                        if progress.stages[q] is not None for a in avoid})
    return (f"no route reaches the goal without entering a region the formula forbids on the "
            f"way ({', '.join(forbidden) or 'none named'}); move those off the way, or the "
            "regions to reach out of their shadow")


def reachable_regions(spec: TaskSpec, start: Sequence[float], above: float) -> set[str]:
    """The regions whose cells a body keeping more than `above` clearance reaches from
    `start` (a flood fill on the planner's finer grid, its last try), whatever the formula."""
    from fspo.arena.plan import Terrain

    terrain = Terrain.of(spec, 0.025)
    first = terrain.cell_of(start[0], start[1])
    seen, todo = {first}, [first]
    offsets = [off for off, _ in terrain.offsets()]
    clear = terrain.clearance
    while todo:
        c = todo.pop()
        for off in offsets:
            c2 = c + off
            if c2 not in seen and clear[c2] > above:
                seen.add(c2)
                todo.append(c2)
    codes = {terrain.combos[terrain.combo[c]][1] for c in seen}
    return {name for bit, name in enumerate(terrain.names) if any(k >> bit & 1 for k in codes)}


def _progress(spec: TaskSpec, automaton: Any) -> Any:
    from fspo.arena.automaton import progress_of
    from fspo.arena.geometry import Geometry

    return progress_of(automaton, Geometry(spec), [r.name for r in spec.regions])


def _needed_regions(spec: TaskSpec, automaton: Any) -> list[str]:
    """The regions on the progress legs of the automaton's states that can reach the goal."""
    progress = _progress(spec, automaton)
    return sorted({a for q, legs in enumerate(progress.targets) if progress.stages[q] is not None
                   for labels in legs for a in labels})
