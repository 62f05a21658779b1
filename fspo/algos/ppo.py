"""PPO (reward only, the default baseline pi_B) and PPO-Lagrangian (RCPO-style, Tessler et al.
2019; the paper's PPO_L): step 1 of Algorithm 1 alone, on the reward advantage or on the mixed
advantage (A^R - lambda A^C) / (1 + lambda), with lambda by projected ascent on the episode
cost before the policy step.

With `lambda_anneal` f the limit that rule measures J^C against moves (`annealed_limit`): from
the phase's first J^C down to h_C, linearly over the first f of its updates, then h_C. It is
the Lagrangian's counterpart of step 3's `proj_cost_cut`. From a reward-only policy far over the
limit (staged's Lagrangian stage on reach_avoid: J^C ~1,100 against 150) the violation is
clipped at 1 from the first update, so lambda climbs 0.05 an update whatever the policy does,
and the stage gave the task up at lambda 0.6-2.0, 12-65 updates in, in five seeds of six: at
that price giving up pays more than the route it knows (seed 3's completed episodes earned
~460 more reward than its time-outs and cost ~1,050 more), and no cheaper route was found in
time. A moving limit asks at each update only for the cut the schedule has reached, so lambda
grows only where the cost falls slower than that. The violation stays in the unit of h_C, so
lambda's steps for an excess over the moving limit are those for the same excess over h_C.
Staged's stage reads it from `baseline_lambda_anneal`, off by default: at 0.5 the stage kept
reach_avoid's task in 4 seeds of 6 against 1, but patrol seed 1's gave it up and delivery's
run trained less safely (README, "An annealed limit for the Lagrangian stage").

The start is the phase's first J^C estimate, as measured: where its first rollout ended no
episode, that is the cost so far of the episodes in progress (fspo.algos.onpolicy), short of
a whole episode's. On reach_avoid (256 steps a rollout, episodes of ~280) it was 10-20% short;
on patrol (800-step episodes) about a third of an episode's cost, so patrol's limit starts
barely above h_C. Starting at the first J^C of ended episodes would be the cleaner rule; it was
not measured (README, "An annealed limit for the Lagrangian stage").

With `lambda_hold`, lambda may not rise while the task is being lost: while the phase's last
`anchor_window` episodes complete less than the best full window of the phase by more than
`anchor_tolerance` (fspo.anchor's test of competence). A stage that keeps the task is RCPO as
printed; one that starts losing it stops pricing cost higher there, and lambda falls once the
cost is under the limit. The run's own ppo_lag reads `lambda_hold` (off: --algo ppo_lag is
RCPO as printed, Table I's PPO_L); the pi_B phases read `baseline_lambda_hold`, off by
default: the stage kept reach_avoid's task in 5 seeds of 6, but patrol seed 0's stage, which
swings off the task and back, ended in the swing off it (README, "Holding lambda while the
task is being lost").

With `lambda_kp` or `lambda_kd` above 0, lambda is the PID multiplier of Stooke, Achiam and
Abbeel 2020 ("Responsive Safety in Reinforcement Learning by PID Lagrangian Methods", Algorithm
2; `PIDLambda`): the integral term is the rule above (its step lambda_lr), and a proportional
term on the smoothed violation and a derivative term on the smoothed cost's rise over
`lambda_d_delay` updates answer the cost's level and its rise at once, which damps the swing an
integral alone makes (the stage gives the task up, lambda drains, the task comes back, lambda
climbs). With both gains 0 lambda is the integral: the rule above exactly. The pi_B phases
read `baseline_lambda_kp` / `baseline_lambda_kd`, 0 by default: at kp 0.5, kd 0.05 patrol's
seeds 0 and 1 met the target, but on reach_avoid the P term priced the task out sooner, from a
cost far above the limit (README, "A PID multiplier for the stage")."""

from __future__ import annotations

import math
from collections import deque
from typing import Any

from fspo import losses
from fspo.algos.onpolicy import OnPolicyAgent, reward_step
from fspo.buffer import Batch
from fspo.collector import Collected
from fspo.config import TrainConfig
from fspo.multipliers import relative_violation
from fspo.networks import Policy


def ppo_update(agent: PPOAgent, batch: Batch) -> dict[str, float]:
    cfg = agent.cfg
    if not cfg.variant.lagrangian:
        return reward_step(agent, batch, batch.adv_r)
    assert agent.j_c is not None
    # RCPO: lambda <- max(0, lambda + lr * (J^C - h) / max(h, 1)), then PPO on the mixed
    # advantage in raw units, so that lambda prices cost in reward
    limit = agent.lambda_limit()
    violation = relative_violation(agent.j_c, limit, cfg.violation_clip, unit=agent.h_c)
    held = cfg.lambda_hold and agent.losing_task()
    if held:
        violation = min(violation, 0.0)  # lambda may fall, not rise (module docstring)
    before = agent.lam
    agent.lam = agent.pid.step(violation, agent.j_c / max(agent.h_c, 1.0))
    if held:  # the P and D terms may not raise it either
        agent.lam = min(agent.lam, before)
    adv = losses.lagrangian_advantage(batch.adv_r * agent.scalers[0].scale,
                                      batch.adv_c * agent.scalers[1].scale, agent.lam)
    metrics = reward_step(agent, batch, adv)
    if cfg.lambda_anneal is not None:
        metrics["lambda_limit"] = limit
    if agent.pid.is_pid:
        metrics["lambda_i"] = agent.pid.integral
    return metrics


class PIDLambda:
    """lambda = max(0, I + kp P + kd D) (Stooke et al. 2020, Algorithm 2), in the unit of the
    relative violation v (fspo.multipliers.relative_violation) and of the cost level
    l = J^C / max(h_C, 1), per update:

        I <- max(0, I + lr v)                  the integral: RCPO's projected ascent exactly
        P <- a P + (1 - a) v                   the violation, smoothed (a = lambda_pid_ema)
        L <- a L + (1 - a) l                   the cost level, smoothed
        D  = max(0, L - L `delay` updates ago) the level's rise only, as the paper's

    P and L start at 0 and the delay line holds one 0, as in OmniSafe's PIDLagrangian (read
    for the order of the steps). With kp = kd = 0, lambda = I."""

    def __init__(self, init: float, lr: float, kp: float, kd: float, delay: int,
                 ema: float) -> None:
        self.lr, self.kp, self.kd, self.ema = lr, kp, kd, ema
        self.integral = init
        self.p = 0.0
        self.level = 0.0
        self.levels: deque[float] = deque([0.0], maxlen=delay)

    @property
    def is_pid(self) -> bool:
        return self.kp > 0 or self.kd > 0

    def step(self, violation: float, level: float) -> float:
        self.integral = max(0.0, self.integral + self.lr * violation)
        if not self.is_pid:
            return self.integral
        a = self.ema
        self.p = a * self.p + (1 - a) * violation
        self.level = a * self.level + (1 - a) * level
        rise = max(0.0, self.level - self.levels[0])
        self.levels.append(self.level)
        return max(0.0, self.integral + self.kp * self.p + self.kd * rise)

    def state_dict(self) -> dict[str, Any]:
        return {"integral": self.integral, "p": self.p, "level": self.level,
                "levels": list(self.levels)}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.integral, self.p, self.level = (float(state[k]) for k in ("integral", "p", "level"))
        self.levels.clear()
        self.levels.extend(float(v) for v in state["levels"])


def annealed_limit(h_c: float, start: float, update: int, updates: int) -> float:
    """The limit at a phase's update `update` (0 = its first) of an anneal over `updates`:
    h_C + (start - h_C) max(0, 1 - update / updates) where start > h_C, else h_C."""
    if start <= h_c:
        return h_c
    return h_c + (start - h_c) * max(0.0, 1.0 - update / updates)


class PPOAgent(OnPolicyAgent):
    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        super().__init__(cfg, obs_dim, act_dim, baseline, init_policy)
        self.lam = cfg.lambda_init
        self.pid = PIDLambda(cfg.lambda_init, cfg.lambda_lr, cfg.lambda_kp, cfg.lambda_kd,
                             cfg.lambda_d_delay, cfg.lambda_pid_ema)
        self.anneal_start: float | None = None  # J^C at the phase's first Lagrangian update
        self.lagrangian_updates = 0
        # lambda_hold: the last anchor_window episodes' successes and the best full window
        self.recent: deque[float] = deque(maxlen=cfg.anchor_window)
        self.best_window = 0.0

    def update(self, collected: Collected) -> dict[str, float]:
        if self.cfg.lambda_hold:  # the window only the hold reads
            self.note_episodes([end.row for end in collected.ended])
        return super().update(collected)

    def note_episodes(self, rows: list[dict[str, Any]]) -> None:
        """lambda_hold's window: each ended episode's success, and the best full window."""
        for row in rows:
            self.recent.append(float(row["success"]))
            if len(self.recent) == self.recent.maxlen:
                self.best_window = max(self.best_window, self.window_completion())

    def window_completion(self) -> float:
        return sum(self.recent) / len(self.recent) if self.recent else 0.0

    def losing_task(self) -> bool:
        """The last full window completes less than the best by more than the tolerance."""
        full = len(self.recent) == self.recent.maxlen
        return full and self.window_completion() < self.best_window - self.cfg.anchor_tolerance

    def lambda_limit(self) -> float:
        """The limit of this update's lambda step (h_C, or annealed: module docstring); with an
        anneal each call is one update of the schedule."""
        assert self.h_c is not None and self.j_c is not None
        share = self.cfg.lambda_anneal
        if share is None:
            return self.h_c
        if self.anneal_start is None:
            self.anneal_start = self.j_c
        per_update = self.cfg.num_steps * self.cfg.num_envs
        updates = max(1, math.ceil(share * self.cfg.total_steps / per_update))
        limit = annealed_limit(self.h_c, self.anneal_start, self.lagrangian_updates, updates)
        self.lagrangian_updates += 1
        return limit

    def improve(self, batch: Batch) -> dict[str, float]:
        metrics = ppo_update(self, batch)
        nan = float("nan")
        lam = self.lam if self.cfg.variant.lagrangian else nan
        metrics.update(nu=nan, mu=nan, proj_d_kl=nan, proj_c_kl=nan, D_hat=nan, C_hat=nan,
                       **{"lambda": lam})
        return metrics

    def multipliers(self) -> dict[str, float]:
        return {"lambda": self.lam} if self.cfg.variant.lagrangian else {}

    @property
    def update_columns(self) -> tuple[str, ...]:
        # only with an anneal: a default run's columns are as they were
        lagrangian = self.cfg.variant.lagrangian
        annealed = lagrangian and self.cfg.lambda_anneal is not None
        pid = lagrangian and self.pid.is_pid
        return (super().update_columns + (("lambda_limit",) if annealed else ())
                + (("lambda_i",) if pid else ()))

    def state_dict(self) -> dict[str, Any]:
        return {**super().state_dict(), "lam": self.lam, "anneal_start": self.anneal_start,
                "lagrangian_updates": self.lagrangian_updates, "hold_window": list(self.recent),
                "hold_best": self.best_window, "pid": self.pid.state_dict()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        super().load_state_dict(state)
        self.lam = float(state["lam"])
        self.anneal_start = state.get("anneal_start")  # none in a run recorded before
        self.lagrangian_updates = int(state.get("lagrangian_updates", 0))
        self.recent.clear()
        self.recent.extend(float(v) for v in state.get("hold_window", []))
        self.best_window = float(state.get("hold_best", 0.0))
        if "pid" in state:
            self.pid.load_state_dict(state["pid"])
        else:  # a run recorded before: the integral was lambda itself
            self.pid.integral = self.lam
