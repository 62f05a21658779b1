"""The scripted planner's epsilon-moves over an LDBA (issue 9): which guess to take, and when.

An LDBA's epsilon-move is a guess about the future (`F G a`: "a holds from now on"). The
planner (`fspo.arena.plan.TaskPlanner`) drives the robot; this class decides its guesses, by two
rules:

- **On entry** (`at_entry`): in a state, the nearest epsilon-successor that is closer to an
  accepting visit (in moves) than the state's own moves and survives the labels that hold now
  (`F G a` inside a: jump to `G a`; of several equally near, the first). Where a guess is only
  as near as the state's own moves, the route decides: it prices the way, and the rule counts
  moves alone (`G((a & !b & F b) -> (!c U b)) & G F a`: taken at the start, the guess made
  every visit a trip through b, where staying in a with the other guess visits every step).
- **Where the route takes one** (`due`): the product search may route through an epsilon-move
  that the first rule skips (`G F(F a xor X a)`'s guess, on the step that leaves a, that a
  ends now). The wrapper takes the move with the step's motion and steps the successor on the
  labels where the step ends, so the move is due once the robot is within `near` of the route's
  point and the successor survives the labels at the robot's next position, guessed from its
  last step.

The product encodes the choice in the action (`LDBAProductWrapper.epsilon_entries`, the
inverse of its `epsilon_move`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from fspo.arena.progress import Progress


class Guesses:
    """The epsilon-moves of one episode's planner (module docstring)."""

    def __init__(self, ldba: Any, progress: Progress, geometry: Any, atoms: frozenset[str],
                 near: float) -> None:
        self.ldba = ldba
        self.progress = progress
        self.geometry = geometry
        self.atoms = atoms
        self.near = near
        self.successors = {q: sorted(ldba.epsilon_successors(q)) for q in range(len(ldba.states))}
        # the route's epsilon-move ahead: (successor, the point where the route takes it), and
        # whether the robot has come near that point; the last pose, for the next one's guess
        self.pending: tuple[int, tuple[float, float]] | None = None
        self.near_point = False
        self.last: tuple[float, float] | None = None

    def at_entry(self, q: int, labels: frozenset[str]) -> int | None:
        """The epsilon-successor worth taking in q now, or None (the first rule)."""
        p = self.progress
        # the moves to the next visit by q's own legs (a leg that visits: 1)
        own = min((1 if t is None else 1 + (p.stages[t] or 0)
                   for t, v in zip(p.after[q], p.via[q], strict=True) if v is None), default=None)
        # the nearest such successor (`G F(a R (a U h))` in h: q3, a visit at once, rather
        # than q2, which needs a and h together), the first of the nearest on a tie
        best: tuple[int, int] | None = None
        for e in self.successors.get(q, []):
            here = p.stages[e]
            if here is not None and (own is None or here < own) and p.moves[e].get(labels) \
                    is not None and (best is None or here < best[0]):
                best = (here, e)
        return None if best is None else best[1]

    def expect(self, successor: int | None, point: tuple[float, float] = (0.0, 0.0)) -> None:
        """The route just planned takes the move to `successor` at `point` (None: no move)."""
        self.pending = None if successor is None else (successor, point)
        self.near_point = False

    def due(self, pose: Sequence[float]) -> int | None:
        """The route's epsilon-move, where it is due now (the second rule), else None."""
        if self.pending is None or self.last is None:
            return None
        e, (jx, jy) = self.pending
        x, y = pose[0], pose[1]
        self.near_point = self.near_point or math.hypot(jx - x, jy - y) <= self.near
        if not self.near_point:
            return None
        nx, ny = 2 * x - self.last[0], 2 * y - self.last[1]
        labels = self.geometry.labels(nx, ny) & self.atoms
        return e if self.ldba.step(e, labels) is not None else None

    def saw(self, pose: Sequence[float]) -> None:
        """The pose of this step, for the next step's guess of where the robot goes."""
        self.last = (pose[0], pose[1])
