"""Potential-based shaping over a reward-machine env: F = g * Phi(s') - Phi(s) added to the reward.

`PotentialShaping` wraps an env whose info has `rm_state` (a `RewardMachineWrapper`) and, for a
distance term, `position`; `Potential` is Phi(q, position) (Ng, Harada, Russell 1999). Phi = 0
at the goal, so along an episode of T steps that ends there or at the time limit the
g-discounted sum of F telescopes: sum_t g^t F_t = g^T Phi(s_T) - Phi(s_0). An episode that
ends short of the goal stops the sum at the state its last step left (below, "Ends that
fail"). `info["shaping"]` holds F; `info["rm_reward"]` stays the raw reward, which metrics use.

The potential (make_arena's options, fspo.arena.options.ArenaOptions):
  rm part, "stages": Phi(q) = -stage_weight * (RM stages left). "value": Phi(q) = V*(q), the
                 optimal value of the reward machine alone with discount g, by value iteration
                 over the letters the arena can produce (the RM shaping of Icarte et al., JAIR
                 2022, Sec. 5; Camacho et al., IJCAI 2019). V*(q) assumes progress is instant, so
                 it pre-pays every RM reward in q and a completed stage nets ~0 (< 0 with the
                 distance term): PPO then never learned stage 2 of delivery or case2 (issue 4).
  "rm+distance": minus distance_weight * distance to go / arena diagonal
                 (`fspo.arena.distance_to_go`: geodesic to the end of the task, or Euclidean to
                 the next region).

Which g, and what it costs (issue 8). Ng et al.'s invariance of the optimal policies holds only
when g equals the learner's discount gamma (0.99). The learner keeps g = 0.999, and with
g != gamma OPTIMAL POLICIES MAY CHANGE: under the learner's discount
    sum_t gamma^t F_t = gamma^T Phi(s_T) - Phi(s_0) + (g - gamma) sum_t gamma^t Phi(s_{t+1}),
a potential-based part plus an extra reward (g - gamma) Phi(s') = 0.009 Phi(s') per step.
The learner's Phi (stages, distance) is <= 0 and 0 at the end, so the extra reward favours
being near the end of the task and ending sooner, in line with the task, but it changes the
objective, and not by little: Phi = -220 at the start of case2 and of delivery, an extra -2.0
per step beside the RM's own -1.
g = gamma would keep the optimum, and its cost is in the learning: standing still pays
F = (1 - g) |Phi|, +2.2 per step at those starts with g = 0.99 (vs +0.22 with 0.999), more
than the RM's -1, a local reward for parking far from the target that PPO has to see through.
Measured with the trainer of commit 0debe5e, the one the README reports (`fspo train TASK --algo
ppo --steps 200000 --vector sync`, reward only, seed 0, learner defaults but `shaping_gamma`;
the last 200 training episodes of episodes.csv; with 0.99 delivery's policy learned to park
safely until truncation at 300 steps):
    task      g      complete  safe    cost / episode  length  first success
    case2     0.99    72.5 %    0.0 %  6,342           365     152k steps
    case2     0.999  100.0 %   39.0 %  1,277           204     120k steps
    delivery  0.99     0.0 %  100.0 %  1,542           300     never
    delivery  0.999  100.0 %  100.0 %    404           101      55k steps
so 0.999 is kept (`ArenaOptions.shaping_gamma`); `shaping_gamma: 0.99` in a training config
shapes with the learner's gamma and restores the invariance.

LDBA tasks (issue 9; the product of `fspo.arena.ldba_wrapper`, q the LDBA state). The same two
parts, toward the next accepting visit instead of the end of the task: `ldba_stages`,
-stage_weight * (moves to the next visit of an accepting state, `fspo.arena.progress`), and
the distance to go to the nearest region that moves the LDBA toward an accepting visit, on
through the regions after it up to that visit. Phi = 0 in accepting states. Why: the learner
discounts accepting steps by gamma_B and the others by gamma (Bozkurt et al. 2020, see the
wrapper), and with a step-dependent discount Gamma_t the shaping telescopes only if F_t =
Gamma_t Phi(s_{t+1}) - Phi(s_t); on an accepting step Phi(s') = 0, so F = -Phi(s) whatever the
discount: gamma_B never enters and the env needs no option for it. On the other steps the rule
above holds: with g != gamma every non-accepting step adds (g - gamma) Phi(s'). For a task that
ends that term favours finishing; for a task that cycles it does not: with g > gamma it pays
for lingering in front of an accepting region more than for going round (the potential drops
after each visit, to the whole next round's), and on a task whose sink ends the episode it paid
for entering the sink while the sink's step had Phi = 0 (below, "Ends that fail": the holdout's
rnd-041-r entered it by step 66 in 1,774 of its 1,784 FSPO episodes). The learner's gamma
(`shaping_gamma: null`) keeps the optimum and costs what it costs on the reward machines:
standing still pays (1 - gamma) |Phi| a step, and patrol's seed 0 made no accepting visit in
the whole run (5.21 per episode with 0.999; README, "The LDBA shaping rule, measured at
last"). So LDBA tasks keep 0.999 as well.
`rm_potential: value` is for reward machines only.

Ends that fail (stop 38, `failure_potential`). Until then every terminal step had Phi(s') = 0,
the goal's potential, so the step that ended an episode in a violation, an LDBA's rejecting
sink or a collision (with `terminate_on_collision`) paid F = -Phi(s) = |Phi(s)|: 40 to 300 for
ending where the task had failed. Under the learner's discount standing still at Phi is worth
(1 - g) |Phi| / (1 - gamma) = 0.1 |Phi| for ever, so the sink paid ten times more than staying.
"kept" pays F = 0 on such a step instead: the failed state keeps the potential of the state
the step left, so a violation is worth its `violation_reward` and no more, below standing still.
Only a reward machine's goal (`info["is_success"]` on a terminal step; an LDBA episode never
ends at its goal) has Phi = 0. Under g = gamma, kept moves a failed episode's return by
gamma^T Phi(s_(T-1)) <= 0, a penalty for failing far from the goal, as a violation reward is.
A run none of whose episodes ends short of the goal from a state with Phi != 0 trains bitwise
the same under both rules (a sink entered from an accepting state pays 0 either way).

The default, "auto", is kept on an LDBA product and zero on a reward machine, from the
measurements (README, "Ends that fail pay no shaping on an LDBA task"). An LDBA task's
violation reward is 0, so the cash-in was its only price and a positive one (the holdout's
rnd-041-r entered its sink by step 66 in 1,774 of its 1,784 FSPO episodes; 306 of 462 with
kept), and of the 13 LDBA tasks with sink entries 10 met the suites' criteria with kept
against 9 (two gained, one lost, all three within 5 points of the line). A reward machine
prices a violation itself (r0 x max_steps, -600 on reach_avoid), and there kept met
reach_avoid's target in 1 seed of 6 against 4, two of its evaluations completing nothing.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from fspo.arena.distance_to_go import DistanceToGo
from fspo.arena.progress import Progress
from ltl2rm.automata import RewardMachine, Status


def rm_values(
    rm: RewardMachine, gamma: float, letters: Sequence[int] | None = None, tol: float = 1e-10
) -> tuple[float, ...]:
    """V*(q) = max_letter [R(q, l) + gamma * V*(delta(q, l))], with V* = 0 at terminal states.

    `letters` restricts the maximum to the letters the environment can produce (all by default).
    """
    if not 0.0 <= gamma < 1.0:
        raise ValueError(f"gamma must be in [0, 1), got {gamma}")
    n = rm.num_states
    ls = list(range(1 << len(rm.atoms))) if letters is None else letters
    terminal = [s is not Status.OPEN for s in rm.status]
    v = [0.0] * n
    for _ in range(100_000):
        new = [
            0.0 if terminal[q] else max(rm.reward[q][a] + gamma * v[rm.delta[q][a]] for a in ls)
            for q in range(n)
        ]
        delta = max((abs(a - b) for a, b in zip(new, v, strict=True)), default=0.0)
        v = new
        if delta < tol:
            break
    return tuple(v)


def stages_left(rm: RewardMachine, stage_weight: float) -> tuple[float, ...]:
    """Phi(q) = -stage_weight * (RM distance to acceptance); 0 where acceptance is out of reach
    (the violation sink: terminal, so its potential is never used)."""
    return tuple(0.0 if d is None else -stage_weight * d for d in rm.distance)


def ldba_stages(progress: Progress, stage_weight: float) -> tuple[float, ...]:
    """The LDBA's stage part (issue 9): Phi(q) = -stage_weight * (moves to the next accepting
    visit), 0 in accepting states (`Potential.zero_at`), and below every reachable state
    where no accepting visit can follow (an unreachable goal must not look like a reached one)."""
    finite = [d for d in progress.stages if d is not None]
    worst = 1 + max(finite, default=0)
    return tuple(0.0 if q in progress.accepting else -stage_weight * (worst if d is None else d)
                 for q, d in enumerate(progress.stages))


@dataclass(frozen=True)
class Potential:
    """Phi(q, position) = rm_part[q] - weight * to_go(q, x, y) / scale (the distance term only
    where `to_go` is given, the position known and q has a target to go to); 0 in the states
    of `zero_at` (an LDBA's accepting states, module docstring)."""

    rm_part: tuple[float, ...]
    to_go: DistanceToGo | None = None
    weight: float = 0.0
    scale: float = 1.0  # the arena's diagonal: the distance term in units of it
    zero_at: frozenset[int] = frozenset()

    def __call__(self, q: int, position: Sequence[float] | None) -> float:
        if q in self.zero_at:
            return 0.0
        phi = self.rm_part[q]
        if self.to_go is not None and position is not None and self.to_go.targets[q]:
            phi -= self.weight * self.to_go(q, position[0], position[1]) / self.scale
        return phi


class PotentialShaping(gym.Wrapper):
    """Adds F = gamma * Phi(s') - Phi(s) to the reward; q is `info[state_key]` ("rm_state", or
    "ldba_state" over the LDBA product). A step that ends the episode at the goal (`goal_ends`,
    a reward machine's, and `info["is_success"]`) has Phi(s') = 0; one that ends it otherwise
    pays F = 0, or with `failure_cashes_in` has Phi(s') = 0 as well (`failure_potential`
    "zero"; make_arena resolves the option's words): the module docstring, "Ends that fail"."""

    def __init__(self, env: gym.Env, potential: Potential, gamma: float,
                 state_key: str = "rm_state", *, goal_ends: bool = True,
                 failure_cashes_in: bool = False) -> None:
        super().__init__(env)
        if not 0.0 < gamma <= 1.0:
            raise ValueError(f"the shaping discount must be in (0, 1], got {gamma}")
        self.potential = potential
        self.gamma = gamma
        self.state_key = state_key
        self.goal_ends = goal_ends
        self.failure_cashes_in = failure_cashes_in
        self._phi = 0.0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        if self.state_key not in info:
            raise ValueError(f"PotentialShaping needs info[{self.state_key!r}]: wrap the env in "
                             "a RewardMachineWrapper or LDBAProductWrapper first")
        self._phi = self.potential(info[self.state_key], info.get("position"))
        info["shaping"] = 0.0
        return obs, info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        # truncation is not terminal: s' keeps its potential (STYLE.md principle 4)
        if not terminated:
            phi = self.potential(info[self.state_key], info.get("position"))
            shaping = self.gamma * phi - self._phi
        elif (self.goal_ends and info.get("is_success")) or self.failure_cashes_in:
            phi, shaping = 0.0, -self._phi
        else:  # an end short of the goal: nothing to cash in
            phi, shaping = self._phi, 0.0
        self._phi = phi
        info["shaping"] = float(shaping)
        return obs, float(reward) + shaping, terminated, truncated, info
