"""Distance to go: how far the robot is from finishing its task, in each automaton state.

A pure object (no gymnasium): built once from the arena's geometry, its regions and the task's
automaton (its `fspo.arena.progress.Progress`: a reward machine's, or an LDBA's toward the
next accepting visit), then asked `to_go(q, x, y)` every step. The potential of the shaping
(`fspo.arena.shaping`) and the guide observation (`fspo.arena.guide`) both read it; one
instance serves both, so a step's lookup at the robot's position is done once.

`progress_targets(rm, letters)` gives, per RM state, the label sets on an edge that brings the
RM closer to acceptance. Two measures of the way to such a target:
  `GeodesicToGo`  along the shortest path around the obstacles (`geometry.DistanceField`, its
                  steps weighted up near them), and to the end of the task: the way to the next
                  region plus the way from there through the regions of the later stages (each
                  from the middle of the region before), so the distance does not jump up when a
                  stage is reached and the next region turns out to be far.
  `EuclideanToGo` the straight line to the next region only: it leads into obstacles that stand
                  between two regions, and jumps at each stage by the distance to the next.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, Protocol

import numpy as np

from fspo.arena.geometry import DistanceField, distance_to_area, inside_np
from fspo.arena.progress import Progress
from ltl2rm.automata import RewardMachine, Status, labels_of, letter_of

Targets = tuple[tuple[frozenset[str], ...], ...]
Leg = tuple[DistanceField | None, tuple[DistanceField, ...], float]


class DistanceToGo(Protocol):
    """What the shaping and the guide need: the targets per RM state and the distance."""

    targets: Targets

    def __call__(self, q: int, x: float, y: float) -> float: ...


def arena_letters(geometry: Any, rm: RewardMachine) -> list[int]:
    """The RM letters that some point of the arena produces (e.g. `b & y` is not producible
    when b and y do not overlap), sorted."""
    return sorted({letter_of(rm.atoms, ls) for ls in geometry.realisable_letters()})


def progress_targets(rm: RewardMachine, letters: Sequence[int]) -> Targets:
    """For each RM state, the label sets (realisable letters) that move it closer to acceptance."""
    out = []
    for q in range(rm.num_states):
        here = rm.distance[q]
        targets = []
        if rm.status[q] is Status.OPEN:
            for a in letters:
                t = rm.delta[q][a]
                dt = rm.distance[t]
                if t != q and rm.status[t] is not Status.VIOLATED and dt is not None and (
                    here is None or dt < here
                ):
                    targets.append(labels_of(rm.atoms, a))
        out.append(tuple(targets))
    return tuple(out)


class EuclideanToGo:
    """Straight-line distance from (x, y) to the nearest progress target of q (to the farthest
    of its regions, for a target that needs several at once); 0 where q has no target."""

    def __init__(self, targets: Targets, areas: Mapping[str, Any]) -> None:
        self.targets = targets
        self._areas = dict(areas)

    def __call__(self, q: int, x: float, y: float) -> float:
        return min(
            (max((distance_to_area(self._areas[a], x, y) for a in ls), default=0.0)
             for ls in self.targets[q]),
            default=0.0,
        )


class GeodesicToGo:
    """Geodesic distance to the end of the task from (x, y) in automaton state q (0 if q has
    no target): the nearest progress target's (the farthest of its regions, for a target that
    needs several at once) plus the way on from that target's middle, planned through the later
    stages (`fspo.arena.progress.Progress`: a reward machine's stages to acceptance, an LDBA's
    moves to its next accepting visit, where the way ends).

    One `DistanceField` per region that some progress edge asks for (~0.1 s each to build):
    its way keeps the robot's body out of the regions whose label alone violates the task in
    the states that head for that region (`Progress.avoid`), and with `region_halo` d_safe
    away from them as from obstacles.
    """

    def __init__(self, progress: Progress, geometry: Any, areas: Mapping[str, Any], cost: Any,
                 halo_weight: float = 4.0, region_halo: bool = False) -> None:
        targets = progress.targets
        self.targets = targets
        # One field per target region, whose way keeps out of every region forbidden in some
        # state that heads for it (one field per (region, forbidden set) was exact but built
        # 188 fields, 8 s of CPU, for a 20-region `!x U y` chain against 20 for this).
        blocked: dict[str, set[str]] = {}
        for q, ts in enumerate(targets):
            for name in {a for ls in ts for a in ls}:
                blocked.setdefault(name, set()).update(progress.avoid[q])
        self._fields = {
            name: DistanceField(geometry, areas[name], cost, halo_weight=halo_weight,
                                blocked=[areas[a] for a in sorted(avoid) if a != name],
                                blocked_halo=region_halo)
            for name, avoid in sorted(blocked.items())
        }
        # per state, for each progress target: (the field of its first region or None for
        # the letter with no region, the fields of its other regions, the way on from it)
        self._plan: list[list[Leg]] = [[] for _ in targets]
        self._last: tuple[int, float, float, float] | None = None
        # A progress edge lowers the stages left, so states planned in order of rising stages
        # find the plans of the states their targets lead to already done.
        stages = progress.stages
        order = sorted(range(len(targets)), key=lambda q: (stages[q] is None, stages[q] or 0))
        for q in order:
            for ls, nxt in zip(targets[q], progress.after[q], strict=True):
                names = sorted(ls)  # not the frozenset's order: it changes with the hash seed
                rest = 0.0 if nxt is None else self(
                    nxt, *middle(geometry, [areas[a] for a in names]))
                fields = [self._fields[a] for a in names]
                self._plan[q].append((fields[0] if fields else None, tuple(fields[1:]), rest))
        self._last = None

    def __call__(self, q: int, x: float, y: float) -> float:
        # The last answer is kept: a step asks for the same point twice, for the potential and
        # for the guide.
        last = self._last
        if last is not None and last[0] == q and last[1] == x and last[2] == y:
            return last[3]
        plan = self._plan[q]
        best = math.inf if plan else 0.0  # fields are finite: the first target always wins it
        for first, more, rest in plan:
            d = first(x, y) if first is not None else 0.0
            for f in more:
                d = max(d, f(x, y))
            if d + rest < best:
                best = d + rest
        self._last = (q, x, y, best)
        return best


def middle(geometry: Any, areas: list[Any], resolution: float = 0.02) -> tuple[float, float]:
    """A point deep inside all of `areas` (the mean of the free grid points they share, or
    where that mean is not free, their free point with the most clearance), the
    first area's centre when they share none, the arena's centre for no areas at all (a
    progress letter that holds outside every region). The grid is laid over the first area, so
    the answer depends on the order of `areas`: callers pass them in a fixed order."""
    if not areas:
        return geometry.width / 2, geometry.height / 2
    a0 = areas[0]
    half = a0.r if hasattr(a0, "r") else max(a0.w, a0.h) / 2
    xs = np.arange(a0.cx - half, a0.cx + half + 1e-9, resolution)
    ys = np.arange(a0.cy - half, a0.cy + half + 1e-9, resolution)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    keep = geometry.center_clearance(np.stack((gx, gy), -1)) > geometry.radius
    for a in areas:
        keep &= inside_np(a, gx, gy)
    if not keep.any():
        return float(a0.cx), float(a0.cy)
    fx, fy = gx[keep], gy[keep]
    mx, my = float(fx.mean()), float(fy.mean())
    if geometry.center_clearance(np.array([mx, my])) > geometry.radius:
        return mx, my
    # the mean of the free points need not be free (a region around an obstacle: the mean
    # falls inside it, and a planner sent there pushes against it): the free point with the
    # most clearance, the cheapest place to stay (the nearest the mean among equals)
    room = geometry.center_clearance(np.stack((fx, fy), -1))
    best = room >= room.max() - 1e-9
    fx, fy = fx[best], fy[best]
    k = int(np.argmin((fx - mx) ** 2 + (fy - my) ** 2))
    return float(fx[k]), float(fy[k])
