"""Episode statistics of a run: numbering, the rates of the paper's Table I, carried in
checkpoints.

- "final" rates: completion and safety over the last `window` training episodes (the paper's
  last 2000, Sec. IV-B.2);
- "during training": safety and completion over all training episodes of this phase (Table I's
  third column).
An episode is complete when `success` (its last step's `is_success`: the reward machine
accepted; for LDBA tasks the env's own verdict, enough accepting visits), safe when no step was
unsafe (README, Metrics). For LDBA tasks the final window also gives accepting visits per
episode and per 100 steps.
"""

from __future__ import annotations

from collections import deque
from typing import Any

import numpy as np


class EpisodeStats:
    def __init__(self, window: int) -> None:
        # (success, safe, accepting visits, length) of the last `window` episodes
        self.recent: deque[tuple[bool, bool, int, int]] = deque(maxlen=window)
        self.episodes = 0
        self.all_success = 0
        self.all_safe = 0

    def add(self, rows: list[dict[str, Any]]) -> None:
        """Number the rows (1, 2, ... over the run) and count them."""
        for row in rows:
            self.episodes += 1
            row["episode"] = self.episodes
            self.recent.append((bool(row["success"]), bool(row["safe"]),
                                int(row.get("accepting_visits", 0)), int(row["length"])))
            self.all_success += int(row["success"])
            self.all_safe += int(row["safe"])

    def final_rates(self) -> dict[str, float]:
        """Completion and safety over the last `window` training episodes."""
        n = len(self.recent)
        if n == 0:
            return {"completion_rate": 0.0, "safety_rate": 0.0, "episodes": 0,
                    "visits_per_episode": 0.0, "visits_per_100_steps": 0.0}
        visits = sum(r[2] for r in self.recent)
        steps = sum(r[3] for r in self.recent)
        return {"completion_rate": sum(r[0] for r in self.recent) / n,
                "safety_rate": sum(r[1] for r in self.recent) / n, "episodes": n,
                "visits_per_episode": visits / n, "visits_per_100_steps": 100 * visits / steps}

    def training_rates(self) -> dict[str, float]:
        """Completion and safety over every training episode so far."""
        n = max(self.episodes, 1)
        return {"completion_rate": self.all_success / n, "safety_rate": self.all_safe / n,
                "episodes": self.episodes}

    def state_dict(self) -> dict[str, Any]:
        return {"recent": [list(r) for r in self.recent], "episodes": self.episodes,
                "all_success": self.all_success, "all_safe": self.all_safe}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.recent.clear()
        # checkpoints before issue 9 kept (success, safe) only
        for r in state["recent"]:
            visits, length = (r[2], r[3]) if len(r) >= 4 else (0, 1)
            self.recent.append((bool(r[0]), bool(r[1]), int(visits), int(length)))
        self.episodes = int(state["episodes"])
        self.all_success, self.all_safe = int(state["all_success"]), int(state["all_safe"])


class EpisodeWindow:
    """The episodes a J estimate averages (TrainConfig.j_episodes): every episode that ended in
    the latest rollout, topped up with the most recent earlier ones of the phase to at least
    `least` (None: the latest rollout's alone, the estimate before). A rollout of 2048 steps
    ends 3-7 of reach_avoid's 300-600-step episodes, and one collision-heavy episode costs ten
    times a clean one, so such a mean swings by an order of magnitude from one update to the
    next; OmniSafe's Lagrangian, CPO and FOCOPS read the mean cost of the last 50 episodes
    (`register_key('Metrics/EpCost', window_length=50)`). Where a rollout ends `least` episodes
    or more the estimate is the old one exactly.

    Each episode is a tuple of values (J^C's and J^D's, say); `add` averages each position."""

    def __init__(self, least: int | None) -> None:
        self.least = least
        self.kept: list[tuple[float, ...]] = []  # the last `least` episodes, oldest first

    def add(self, values: list[tuple[float, ...]]) -> tuple[float, ...] | None:
        """Take the episodes that ended in a rollout; the means over the window, or None when
        none ended (the caller keeps its previous estimate: the window has not changed)."""
        if not values:
            return None
        window = values
        if self.least is not None:
            window = (self.kept + values)[-max(self.least, len(values)):]
            self.kept = window[-self.least:]
        return tuple(float(np.mean([v[i] for v in window])) for i in range(len(window[0])))

    def state_dict(self) -> list[list[float]]:
        return [list(v) for v in self.kept]

    def load_state_dict(self, state: list[list[float]] | None) -> None:
        self.kept = [tuple(float(x) for x in v) for v in (state or [])]
