"""The anchor pi_B of step 2, kept fixed (Algorithm 1) or moved on to the policy being trained
where that policy is better in the constrained sense (`anchor: ratchet`, issue 14).

Algorithm 1 takes pi_B as a fixed input. Where pi_B breaks the cost limit (a reward-only
baseline that cuts through the halo), step 2 pulls the policy back toward the route step 3 is
pushing it off, and the two fight for the whole run (README, "Unaided"). The ratchet keeps
step 2's part, holding the policy near a competent policy, but lets the anchor follow a
policy that is at least as competent and cheaper:

    a window: the last `anchor_window` episodes that ended (the extension's window, issue 10)
    its record: completion c (share of successes) and excess e = max(J^C - h_C, 0), J^C the
        window's mean episode cost in the unit of h_C (cost_measure)
    pi_k replaces pi_B when the window is full and
        c_window >= c_best - anchor_tolerance     (c_best: the best completion of a record)
        and (e_window < e_record, or e_window = e_record = 0 and c_window > c_record)

The first full window is pi_B's own record (pi_0 = pi_B), and the anchor never changes
before it. An anchor under the limit (e = 0) is replaced only by a policy under the limit that
completes more often, so a feasible pi_B stays unless the policy beats it on both counts;
completion can fall at most `anchor_tolerance` below the best record in all (c_best only
grows), so the ratchet cannot walk the anchor away from the task a tolerance at a time.
The window mixes the last few policies' episodes (a rollout ends 4-8 episodes here); pi_k,
which collected the latest, is the one taken.

The same rule picks the kept.pt of a phase with `keep: best` (TrainConfig.keep; the staged
baseline's Lagrangian stage with `baseline_keep: best`, off by default): a second ratchet, with
no anchor of step 2 behind it, whose moves take a copy of pi_k as it acted; kept.pt is the
copy of the last move.

The guard (`anchor_guard` g, issue 9): the ratchet keeps the anchor competent, but nothing kept
pi_k near it. Step 2's bound h_D is loose (nu fell to 0 in the first 20 updates of every
reach_avoid run), and where the task's cheapest route is hard to find, the cheapest policy in
reach is the one that gives the task up: the updates walked reach_avoid from 100% to 0-50%
completion in a few updates (seeds 0 and 2; the failed episodes cost 10-190 against the
completed ones' 300-400, h_C 150). So when a full window completes less than the best record by
more than g,

    c_window < c_best - g

pi_k has lost the task: it is rolled back to the anchor (the cheapest competent policy found),
and the window restarts empty, so the next verdict is on the restored policy's own episodes.
A rollback also shrinks step 3's trust region, as a line search shrinks a step that failed:
the KL bound of the cost projection becomes `trust` x proj_target_kl, trust multiplied by
`anchor_guard_shrink` at each rollback and divided by it (up to 1) at each move of the anchor.

Measured, it is not the fix, and it is off by default (`anchor_guard: null`): at g = 0.2 the
walk away from the task repeated after every rollback, with step 3's bound shrunk or not
(reach_avoid final completion, seed 0: 63.1% unguarded, 60.9% rollback only, 66.2% with the
shrink, eval 0% throughout; seed 2: 44.4%, 60.8%, 51.7%; fresh-15 of the fresh draw: eval
complete / safe 0% / 100% -> 100% / 0%). Step 1 alone from the same pi_B keeps 100%: the
anchor the cost pressure has led to is a route that only just completes, and a rollback
restores it. Replayed on the finished case2 runs the guard would have fired in their first
6-15 updates, on dips those runs climb out of by themselves (README, issue 9).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any
from collections.abc import Iterable


@dataclass(frozen=True)
class Record:
    completion: float  # share of the window's episodes that completed the task
    cost: float  # the window's mean episode cost, in the unit of h_C


class AnchorRatchet:
    def __init__(self, window: int, tolerance: float, h_c: float, cost_key: str = "cost",
                 guard: float | None = None, shrink: float = 1.0) -> None:
        self.window, self.tolerance, self.h_c, self.cost_key = window, tolerance, h_c, cost_key
        self.guard, self.shrink = guard, shrink
        self.trust = 1.0  # the share of proj_target_kl that step 3 may move (module docstring)
        self.episodes: deque[tuple[float, float]] = deque(maxlen=window)  # (success, cost)
        self.record: Record | None = None
        self.best_completion = 0.0
        self.moves = 0
        self.rollbacks = 0

    def offer(self, rows: Iterable[dict[str, Any]]) -> bool:
        """Add the episodes that ended in this rollout; True when the policy that collected
        them is to become the anchor."""
        for row in rows:
            self.episodes.append((float(row["success"]), float(row[self.cost_key])))
        now = self.window_record()
        if now is None:
            return False
        if self.record is None:  # pi_B's own record
            self.record, self.best_completion = now, now.completion
            return False
        if not self.better(now, self.record):
            return False
        self.record = now
        self.best_completion = max(self.best_completion, now.completion)
        self.moves += 1
        self.trust = min(1.0, self.trust / self.shrink)  # a step that paid: trust grows back
        return True

    def lost(self) -> bool:
        """The guard (module docstring): the full window completes less than the best record
        by more than `guard` (never before pi_B's own record, never without a guard)."""
        now = self.window_record()
        if self.guard is None or self.record is None or now is None:
            return False
        return now.completion < self.best_completion - self.guard

    def window_record(self) -> Record | None:
        """The window's completion and mean cost (None until it is full)."""
        if len(self.episodes) < self.window:
            return None
        return Record(sum(s for s, _ in self.episodes) / self.window,
                      sum(c for _, c in self.episodes) / self.window)

    def roll_back(self) -> None:
        """pi_k has been set back to the anchor: count it and judge afresh."""
        self.episodes.clear()
        self.rollbacks += 1
        self.trust *= self.shrink  # the steps that walked off were too long

    def excess(self, record: Record) -> float:
        """How far the record's cost is over the limit (0 under it)."""
        return max(record.cost - self.h_c, 0.0)

    def better(self, now: Record, record: Record) -> bool:
        if now.completion < self.best_completion - self.tolerance:
            return False
        e_now, e_record = self.excess(now), self.excess(record)
        if e_now < e_record:
            return True
        return e_now == e_record == 0.0 and now.completion > record.completion

    def state_dict(self) -> dict[str, Any]:
        record = None if self.record is None else [self.record.completion, self.record.cost]
        return {"episodes": [list(e) for e in self.episodes], "record": record,
                "best_completion": self.best_completion, "moves": self.moves,
                "rollbacks": self.rollbacks, "trust": self.trust}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.episodes.clear()
        self.episodes.extend((float(s), float(c)) for s, c in state["episodes"])
        record = state["record"]
        # [completion, cost]; checkpoints before this form held [completion, excess, cost]
        self.record = None if record is None else Record(float(record[0]), float(record[-1]))
        self.best_completion = float(state["best_completion"])
        self.moves = int(state["moves"])
        self.rollbacks = int(state.get("rollbacks", 0))  # 0 in checkpoints before the guard
        self.trust = float(state.get("trust", 1.0))
