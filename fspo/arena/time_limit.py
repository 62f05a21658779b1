"""The episode's clock, observed (opt-in): time awareness for a task judged within its time limit.

An arena episode ends at `episode.max_steps`, and a task counts as complete only if it is
complete by then. Without this wrapper the learner neither sees the clock nor is told that the
limit ends anything: the time-out is a truncation, the critics bootstrap from the last state
as if the episode went on, so an episode that times out one step before the last region is
valued like one that will still get there. Cost pressure can then slow a route past the limit
at no price the learner sees (issue 9: reach_avoid's time-outs). Pardo et al. 2018, "Time
limits in reinforcement learning" (ICML): where the limit is part of the task, the
remaining time belongs in the state and the time-out is a terminal transition.

`TimeAware` appends the share of the episode left, (max_steps - t) / max_steps (1 at reset, 0 at
the time-out), and turns the time-out into termination (terminated true, truncated false,
`info["time_out"]` true). It sits over the shaping, so the shaping still takes the time-out for
a truncation and keeps Phi(s_T): the episode's shaping sums to about Phi(s_T) - Phi(s_0), and a
time-out is charged what is left to do. Under the shaping instead (Phi(s_T) = 0, invariant in
the sense of Ng et al. 1999) the time-out refunded -Phi(s_T-1), up to a whole task's potential:
standing still to the limit paid as much shaping as finishing, and on reach_avoid (seed 0)
the reward-only pi_B completed none of its first 539 episodes (317k steps; without the option
it is competent by 172k), so that order was measured and dropped.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np


class TimeAware(gym.Wrapper):
    """Appends the share of the episode left; the time limit ends the episode as a terminal."""

    def __init__(self, env: gym.Env, max_steps: int) -> None:
        super().__init__(env)
        if max_steps < 1:
            raise ValueError(f"max_steps must be >= 1, got {max_steps}")
        base = env.observation_space
        if not isinstance(base, gym.spaces.Box):
            raise ValueError(f"TimeAware needs a Box observation space, got {base}")
        self.max_steps = max_steps
        self.observation_space = gym.spaces.Box(
            np.concatenate((base.low, np.zeros(1, np.float32))),
            np.concatenate((base.high, np.ones(1, np.float32))), dtype=np.float32)
        self._t = 0

    def _left(self) -> np.ndarray:
        return np.array([(self.max_steps - self._t) / self.max_steps], dtype=np.float32)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self._t = 0
        return np.concatenate((obs, self._left())), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._t += 1
        time_out = bool(truncated and not terminated)
        info["time_out"] = time_out
        return (np.concatenate((obs, self._left())), float(reward), bool(terminated or truncated),
                False, info)
