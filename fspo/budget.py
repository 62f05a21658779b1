"""How long a run trains: `total_steps`, and on past it while the constraint is violated.

Issue 10: on tasks nobody tuned, the default FSPO phase (100k env steps after a 400k-step
baseline) often ended with J^C still falling but above h_C, the multipliers still climbing at
their clipped rate (0.05 per update), so the constraint was never met although the run was
heading there. A constrained run (a variant with a cost constraint: a cost projection or a
Lagrange multiplier) that reaches `total_steps` with its recent J^C above h_C therefore trains
on, a rollout at a time, until it is at most h_C or the run has taken `extend_factor` x
`total_steps` env steps. `extend_factor: 1` turns it off. Unconstrained runs (the reward-only
PPO baseline) stop at `total_steps`.

"Recent J^C": each update's J^C is the mean over the episodes that ended in its rollout (an
update in which none ended repeats the last value), so the window is counted in episodes: the
mean of the updates' J^C weighted by their ended episodes, over the newest updates that hold at
least `extend_episodes` episodes (all of them while fewer have ended). A window of updates
alone was noise on long episodes: on patrol (800 steps, 2-3 episodes per update) five updates
held ~12 episodes, and the run stopped at a lucky window with its last 50 episodes at twice
the limit.

A phase may also stop before `total_steps` once its criterion holds (`stop_completion`: the
share of its last `STOP_WINDOW` episodes that completed the task; the baseline phase's
`baseline_stop`, issue 14): a reward-only pi_B that already completes the task has the
competence FSPO needs from it, and every further episode of it is one more unsafe training
episode (case2 unaided, seed 0: complete in 94% of its episodes from 126k steps on, and 1,040
more episodes, 0.1% of them safe, to its 300k steps).

Or it gives up (`give_up` g: at g x `total_steps` env steps, none of its last `STOP_WINDOW`
episodes, all of them while fewer have ended, completed the task; `baseline_give_up`, the
PPO-Lagrangian try of `baseline_algo: auto`). That try is kept as pi_B only if it completes half
of its last 100 episodes, and where it completes nothing (reach_avoid, delivery, the tight
draw: 0% from the first episode to the last) its 400k steps are most of a run's time. Off by
default: of the tries that did the task, most first completed at 26k-77k steps, but holdout-09
at 242k and fresh3-16 at 306k (100% of its last 100 episodes at 400k), so a give-up at 0.75
would have thrown one away and 0.5 both (README, "Giving up").

The windows are checkpointed, so a resumed run decides as the uninterrupted one.
"""

from __future__ import annotations

import math
from collections import deque
from typing import Any

from fspo.config import TrainConfig

STOP_WINDOW = 100  # episodes that decide stop_completion (and baseline_algo auto / staged)


class Budget:
    """The steps a run may take, decided from its updates' J^C (module docstring)."""

    def __init__(self, cfg: TrainConfig, h_c: float | None) -> None:
        variant = cfg.variant
        self.total = cfg.total_steps
        self.cap = math.ceil(cfg.total_steps * cfg.extend_factor)
        self.constrained = (variant.projects_cost or variant.lagrangian) and h_c is not None
        self.h_c = h_c if h_c is not None else math.inf
        self.need = cfg.extend_episodes
        self.recent: deque[tuple[float, int]] = deque()  # (J^C, episodes ended) per update
        self.seen = 0  # episodes ended so far, to count each update's
        self.announced = False
        self.stop_completion = cfg.stop_completion
        self.successes: deque[float] = deque(maxlen=STOP_WINDOW)
        self.give_up_at = None if cfg.give_up is None else math.ceil(cfg.give_up * self.total)
        self.ended_by: str | None = None  # the criterion that ended it early, if one did

    def observe_episodes(self, rows: list[dict[str, Any]]) -> None:
        """The episodes that ended in an update (for `stop_completion`)."""
        self.successes.extend(float(r["success"]) for r in rows)

    def competent(self) -> bool:
        """`stop_completion` holds: the last STOP_WINDOW episodes complete at least that
        share."""
        return (self.stop_completion is not None and len(self.successes) == STOP_WINDOW
                and sum(self.successes) / STOP_WINDOW >= self.stop_completion)

    def hopeless(self, global_step: int) -> bool:
        """`give_up` holds at `global_step`: none of the last STOP_WINDOW episodes completed."""
        return (self.give_up_at is not None and self.give_up_at <= global_step < self.total
                and not any(self.successes))

    def observe(self, row: dict[str, Any]) -> None:
        """Record an update's J^C with the episodes that ended in it (an update in which none
        ended, or without a finite J^C, adds nothing)."""
        total = int(row.get("episodes", self.seen))
        ended, self.seen = total - self.seen, total
        j_c = row.get("J_C")
        if ended > 0 and isinstance(j_c, (int, float)) and math.isfinite(j_c):
            self.recent.append((float(j_c), ended))
            while len(self.recent) > 1 and sum(n for _, n in self.recent) - self.recent[0][1] \
                    >= self.need:
                self.recent.popleft()  # the newer ones alone hold enough episodes

    def mean(self) -> float:
        """The episode-weighted mean J^C of the window (nan before any episode ended)."""
        n = sum(k for _, k in self.recent)
        return sum(j * k for j, k in self.recent) / n if n else math.nan

    def violated(self) -> bool:
        """The window's J^C above h_C."""
        return bool(self.recent) and self.mean() > self.h_c

    def goes_on(self, global_step: int) -> bool:
        """Whether the run takes another rollout at `global_step` env steps."""
        if self.competent():
            if global_step < self.total:
                self.ended_by = "stop_completion"
            return False
        if self.hopeless(global_step):
            self.ended_by = "give_up"
            return False
        if global_step < self.total:
            return True
        return self.constrained and global_step < self.cap and self.violated()

    def extension_note(self, global_step: int) -> str | None:
        """The one line to print when the run first trains past total_steps (else None)."""
        if self.announced or global_step < self.total or global_step >= self.cap:
            return None
        self.announced = True
        episodes = sum(k for _, k in self.recent)
        return (f"constraint violated at {self.total:,} steps (mean J^C {self.mean():.1f} > h_C "
                f"{self.h_c:g} over the last {episodes} episodes): training on until it "
                f"holds, at most to {self.cap:,} steps (extend_factor)")

    def end_note(self, global_step: int) -> str | None:
        """What ended an extended or early-stopped run: the constraint met, the cap, or the
        completion criterion, or giving up (None: it ran to total_steps)."""
        if self.ended_by == "give_up":
            return (f"gave up at {global_step:,} of {self.total:,} steps: none of the last "
                    f"{len(self.successes)} episodes completed the task (give_up)")
        if self.ended_by == "stop_completion":
            return (f"stopped at {global_step:,} of {self.total:,} steps: the last "
                    f"{STOP_WINDOW} episodes completed {sum(self.successes) / STOP_WINDOW:.0%} "
                    f"(>= {self.stop_completion:.0%}, stop_completion)")
        if not self.announced:
            return None
        if self.violated():
            return (f"extension ended at the cap, {global_step:,} steps, with the constraint "
                    f"still violated (mean J^C {self.mean():.1f})")
        return f"constraint met after {global_step:,} steps; stopping"

    def state_dict(self) -> dict[str, Any]:
        return {"recent_j_c": [list(p) for p in self.recent], "episodes_seen": self.seen,
                "announced": self.announced, "successes": list(self.successes)}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.recent.clear()
        self.recent.extend((float(j), int(k)) for j, k in state.get("recent_j_c", []))
        self.seen = int(state.get("episodes_seen", state.get("episodes", 0)))
        self.announced = bool(state.get("announced", False))
        self.successes.clear()
        self.successes.extend(float(v) for v in state.get("successes", []))
