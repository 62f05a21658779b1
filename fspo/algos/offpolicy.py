"""What the off-policy families share: soft actor-critic (SAC; Haarnoja et al. 2018b, "Soft
actor-critic algorithms and applications") with a safety critic beside its twin reward critics.

An `OffPolicyAgent` is driven by the collector; every env step goes to the replay buffer D and
the gradient steps happen in `observe`, SAC's Algorithm 1 line by line:

    for each env step:                                   (the collector calls `observe`)
        a_t ~ pi(.|s_t) (uniform for the first learning_starts steps); store the transition in D
        for each gradient step (updates_per_step per env step):
            critics: Q_1, Q_2 to the soft target with the smaller target critic (Sec. 4.2, 6),
                     the safety critic to its family's target (`safety_target`)
            actor:   E[alpha log pi(a|s) - min_i Q_i(s, a)] + the family's penalty (`penalty`),
                     a = tanh(u) reparameterised (App. C)
            alpha:   -E[log alpha (log pi(a|s) + target entropy)], target entropy -|A| (Sec. 5)
            targets: theta' <- tau theta + (1 - tau) theta' (target update interval 1)
            the family's per-step extra (`after_step`: RCRL's multiplier network)
    after each collect call (`update`): J^C, the family's multiplier, the row's metrics.

Families: fspo.algos.sac (SAC-Lagrangian: cost critic, scalar lambda) and fspo.algos.rcrl
(safety value Q_h, multiplier network lambda(s)). Both act, train and are saved with the
tanh-squashed Gaussian of App. C: the saved policy is a `fspo.networks.Policy` with
`squash=True` (its Gaussian is over pre-tanh actions; it acts tanh(u)), described by the
checkpoint's `policy_spec` so that `fspo eval` builds it as trained (fspo.evaluate).

SAC uses no observation normaliser: the policy's RunningNorm stays at its initial identity
(mean 0, variance 1; only its clip at +-10 acts) and is applied alike in training and in eval.
Rewards are not rescaled (reward scale 1, the temperature adapts to it).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable
from typing import Any

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from fspo.collector import Collected, EnvStep
from fspo.config import TrainConfig
from fspo.networks import Policy, QNetwork, gaussian_log_prob
from fspo.replay import ReplayBatch, ReplayBuffer
from fspo.stats import EpisodeWindow

LOG_2 = math.log(2.0)
NAN = float("nan")


def adam(params: Iterable[torch.Tensor], lr: float) -> torch.optim.Adam:
    """Adam with the fused kernel where the build has it for CPU tensors (torch >= 2.4): the
    for-loop one took 1.7 ms of a critic step's ~15 ms on 3 critics of 256 x 256, fused 0.7."""
    fused = tuple(int(x) for x in torch.__version__.split(".")[:2]) >= (2, 4)
    return torch.optim.Adam(params, lr=lr, fused=fused or None)


# -- SAC's equations, one function each ------------------------------------------------------


def squashed_sample(mean: torch.Tensor, log_std: torch.Tensor, noise: torch.Tensor
                    ) -> tuple[torch.Tensor, torch.Tensor]:
    """a = tanh(u), u = mean + std * noise, and log pi(a|s) = log N(u; mean, std) -
    sum_i log(1 - tanh(u_i)^2) (App. C), the last term written 2 (log 2 - u - softplus(-2u)),
    which stays finite where tanh(u) rounds to +-1."""
    u = mean + torch.exp(log_std) * noise
    log_det = (2.0 * (LOG_2 - u - F.softplus(-2.0 * u))).sum(-1)
    return torch.tanh(u), gaussian_log_prob(mean, log_std, u) - log_det


def soft_target(rewards: torch.Tensor, terminated: torch.Tensor, discount: torch.Tensor | float,
                q1_next: torch.Tensor, q2_next: torch.Tensor, logp_next: torch.Tensor,
                alpha: torch.Tensor | float) -> torch.Tensor:
    """SAC's critic target with the clipped double-Q trick (Sec. 6): r + gamma (1 - term)
    (min(Q'_1, Q'_2)(s', a') - alpha log pi(a'|s')), a' ~ pi(.|s'). A truncated step
    bootstraps from its true s' (the replay's next_obs); a terminated one does not."""
    soft_value = torch.minimum(q1_next, q2_next) - alpha * logp_next
    return rewards + discount * (~terminated).float() * soft_value


def actor_loss(logp: torch.Tensor, q1: torch.Tensor, q2: torch.Tensor,
               alpha: torch.Tensor | float) -> torch.Tensor:
    """J_pi (Sec. 4.2) with the smaller of the twin critics: E[alpha log pi(a|s) - min_i Q_i(s,
    a)], a = tanh(u) reparameterised."""
    return (alpha * logp - torch.minimum(q1, q2)).mean()


def temperature_loss(log_alpha: torch.Tensor, logp: torch.Tensor,
                     target_entropy: float) -> torch.Tensor:
    """J(alpha) (Sec. 5): -E[alpha (log pi(a|s) + target entropy)], with log alpha as the
    parameter (softlearning's form: alpha stays positive) and log pi held fixed; its gradient
    raises alpha while the entropy -E[log pi] is below the target, lowers it above."""
    return -(log_alpha * (logp.detach() + target_entropy)).mean()


@torch.no_grad()
def polyak_update(targets: Iterable[torch.Tensor], sources: Iterable[torch.Tensor],
                  tau: float) -> None:
    """theta' <- tau theta + (1 - tau) theta', in place."""
    for target, source in zip(targets, sources, strict=True):
        target.lerp_(source, tau)


def episode_cost_estimate(previous: float | None, collected: Collected, measure: str,
                          window: EpisodeWindow) -> float:
    """J^C as the on-policy families estimate it (fspo.algos.onpolicy): the mean cost of the
    episodes that ended in this collect call, topped up with the most recent earlier ones to
    the window's least (undiscounted for cost_measure "episode", the unit of h_C; discounted
    for "discounted"); the previous estimate when none ended; before the first ends, the mean
    cost so far of the episodes in progress (a lower bound)."""
    episodes = measure == "episode"
    means = window.add([(end.row["cost" if episodes else "discounted_cost"],)
                        for end in collected.ended])
    if means is not None:
        return means[0]
    if previous is not None:
        return previous
    running = collected.running_cost if episodes else collected.running_discounted_cost
    return float(np.mean(running))


# -- the shared agent ------------------------------------------------------------------------


class OffPolicyAgent:
    """Subclasses implement `safety_target`, `penalty`, `update_multiplier`, `multipliers`
    (and may implement `after_step`); everything else is SAC's."""

    # updates.csv columns beyond fspo.runlog.UPDATE_COLUMNS (the trainer appends them)
    update_columns: tuple[str, ...] = (
        "alpha", "loss_alpha", "loss_safety", "q_mean", "safety_q_mean", "gradient_steps",
        "replay_size")

    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        del baseline, init_policy  # no pi_B: uses_baseline is False for these families
        self.cfg, self.obs_dim, self.act_dim = cfg, obs_dim, act_dim
        assert cfg.h_c is not None, "resolve_cost_limit first"
        self.h_c = cfg.h_c
        self.rollout_steps = cfg.num_steps  # one updates.csv row per collect call
        # the saved policy's shape (fspo.evaluate reads it back): a pre-tanh Gaussian whose
        # log-std is a head of its own, unit std at the start
        self.policy_spec = {"hidden": list(cfg.sac_hidden), "state_dependent_std": True,
                            "init_log_std": 0.0, "squash": True}
        self.policy = Policy(obs_dim, act_dim, cfg.sac_hidden, True, 0.0, squash=True)
        # Q_1, Q_2 (reward) and the family's safety critic, with their target copies
        self.critics = nn.ModuleList(QNetwork(obs_dim, act_dim, cfg.sac_hidden) for _ in range(3))
        self.critic_targets = copy.deepcopy(self.critics).requires_grad_(False)
        self.log_alpha = torch.tensor(math.log(cfg.sac_init_alpha), requires_grad=True)
        self.target_entropy = -float(act_dim)  # Sec. 5 / Table 1: -dim(A)
        self.actor_params = list(self.policy.actor.parameters())
        self.actor_opt = adam(self.actor_params, cfg.sac_lr)
        self.critic_opt = adam(self.critics.parameters(), cfg.sac_lr)
        self.alpha_opt = adam([self.log_alpha], cfg.sac_lr)
        self.replay = ReplayBuffer(cfg.replay_size, obs_dim, act_dim)
        self.env_steps = 0  # transitions stored so far
        self.gradient_steps = 0
        self.owed = 0.0  # gradient steps due but not yet taken (fractional updates_per_step)
        self.j_c: float | None = None
        self.j_window = EpisodeWindow(cfg.j_episodes)
        self.step_sums: dict[str, float] = {}  # this collect call's metrics, summed per step
        self.step_count = 0

    # -- the collector's side ----------------------------------------------------------------

    def act(self, t: int, obs: torch.Tensor) -> torch.Tensor:
        """a ~ pi(.|s) squashed into [-1, 1]; uniform before learning_starts (softlearning's
        initial exploration)."""
        if self.env_steps < self.cfg.learning_starts:
            return torch.rand(obs.shape[0], self.act_dim) * 2.0 - 1.0
        mean, log_std = self.policy.dist_raw(obs)
        return torch.tanh(mean + torch.exp(log_std) * torch.randn_like(mean))

    def observe(self, t: int, step: EnvStep) -> None:
        """Store the vector step's transitions; take the gradient steps now due."""
        self.replay.add(step.obs, step.action, step.reward, step.cost, step.next_obs,
                        step.terminated, step.accepting)
        before, self.env_steps = self.env_steps, self.env_steps + step.obs.shape[0]
        new = self.env_steps - max(before, self.cfg.learning_starts)
        if new <= 0:
            return
        self.owed += new * self.cfg.updates_per_step  # for the transitions past learning_starts
        with torch.enable_grad():  # the collector steps under no_grad
            while self.owed >= 1.0:
                self.gradient_step(self.replay.sample(self.cfg.sac_batch_size))
                self.owed -= 1.0

    # -- one gradient step -------------------------------------------------------------------

    def sample_action(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """a ~ pi(.|s) reparameterised, and log pi(a|s), for normalised observations."""
        mean, log_std = self.policy.actor(obs)
        return squashed_sample(mean, log_std, torch.randn_like(mean))

    def discounts(self, batch: ReplayBatch) -> torch.Tensor | float:
        """gamma, or gamma_B on steps that visited an accepting LDBA state (issue 9)."""
        gamma_b = self.cfg.gamma_accepting
        if gamma_b is None or not bool(batch.accepting.any()):
            return self.cfg.gamma
        return torch.where(batch.accepting, gamma_b, self.cfg.gamma)

    def gradient_step(self, batch: ReplayBatch) -> None:
        """One pass of the inner loop of the module docstring on a minibatch."""
        obs = self.policy.norm(batch.obs)
        next_obs = self.policy.norm(batch.next_obs)
        alpha = self.log_alpha.detach().exp()
        loss_q, loss_safety = self.critic_step(batch, obs, next_obs, alpha)
        action, logp = self.sample_action(obs)
        q1, q2, safety_q = (critic(obs, action) for critic in self.critics)
        loss_pi = actor_loss(logp, q1, q2, alpha) + self.penalty(obs, safety_q)
        self.actor_opt.zero_grad()
        loss_pi.backward(inputs=self.actor_params)  # no gradient into the critics
        self.actor_opt.step()
        loss_alpha = temperature_loss(self.log_alpha, logp, self.target_entropy)
        self.alpha_opt.zero_grad()
        loss_alpha.backward()
        self.alpha_opt.step()
        polyak_update(self.critic_targets.parameters(), self.critics.parameters(),
                      self.cfg.sac_tau)
        self.gradient_steps += 1
        self.step_count += 1
        self.record(loss_pi=float(loss_pi.detach()), loss_v=loss_q, loss_safety=loss_safety,
                    loss_alpha=float(loss_alpha.detach()), alpha=float(alpha),
                    entropy=-float(logp.detach().mean()),
                    q_mean=float(torch.minimum(q1, q2).detach().mean()),
                    safety_q_mean=float(safety_q.detach().mean()))
        self.after_step(obs, safety_q.detach())

    def critic_step(self, batch: ReplayBatch, obs: torch.Tensor, next_obs: torch.Tensor,
                    alpha: torch.Tensor) -> tuple[float, float]:
        """Q_1, Q_2 and the safety critic, one Adam step on the sum of their 0.5 * MSE losses."""
        with torch.no_grad():
            next_action, next_logp = self.sample_action(next_obs)
            q1_next, q2_next, safety_next = (target(next_obs, next_action)
                                             for target in self.critic_targets)
            discount = self.discounts(batch)
            target = soft_target(batch.rewards, batch.terminated, discount, q1_next, q2_next,
                                 next_logp, alpha)
            safety_target = self.safety_target(batch, discount, safety_next)
        q1, q2, safety_q = (critic(obs, batch.actions) for critic in self.critics)
        loss_q = 0.5 * ((q1 - target).pow(2).mean() + (q2 - target).pow(2).mean())
        loss_safety = 0.5 * (safety_q - safety_target).pow(2).mean()
        self.critic_opt.zero_grad()
        (loss_q + loss_safety).backward()
        self.critic_opt.step()
        return float(loss_q.detach()), float(loss_safety.detach())

    def record(self, **values: float) -> None:
        """Add to this collect call's sums (their means go to the updates.csv row)."""
        for key, value in values.items():
            self.step_sums[key] = self.step_sums.get(key, 0.0) + value

    # -- the family's parts ------------------------------------------------------------------

    def safety_target(self, batch: ReplayBatch, discount: torch.Tensor | float,
                      safety_next: torch.Tensor) -> torch.Tensor:
        """The safety critic's target, given its target network's value at (s', a')."""
        raise NotImplementedError

    def penalty(self, obs: torch.Tensor, safety_q: torch.Tensor) -> torch.Tensor:
        """The actor loss's constraint term, from the safety critic at (s, a ~ pi)."""
        raise NotImplementedError

    def after_step(self, obs: torch.Tensor, safety_q: torch.Tensor) -> None:
        """After each gradient step (safety_q detached): nothing unless the family needs it."""

    def update_multiplier(self) -> dict[str, float]:
        """Once per collect call, after J^C: the family's multiplier; its metrics."""
        raise NotImplementedError

    def multipliers(self) -> dict[str, float]:
        raise NotImplementedError

    # -- after each collect call -------------------------------------------------------------

    def update(self, collected: Collected) -> dict[str, float]:
        """The updates.csv row's metrics: J^C, the multiplier, the means of this call's
        gradient steps (nan before the first)."""
        for end in collected.ended:
            end.row["discounted_div"] = 0.0  # no pi_B, so no divergence (as PPO without one)
        self.j_c = episode_cost_estimate(self.j_c, collected, self.cfg.cost_measure, self.j_window)
        means = {key: value / self.step_count for key, value in self.step_sums.items()}
        self.step_sums, self.step_count = {}, 0
        metrics = {key: NAN for key in (
            "J_D", "nu", "mu", "div_mean", "approx_kl", "proj_d_kl", "proj_c_kl", "D_hat",
            "C_hat", "lambda", "loss_pi", "loss_v", "entropy", "alpha", "loss_alpha", "loss_safety",
            "q_mean", "safety_q_mean")}
        metrics.update(means, J_C=self.j_c, gradient_steps=float(self.gradient_steps),
                       replay_size=float(len(self.replay)))
        metrics.update(self.update_multiplier())
        return metrics

    # -- checkpoints -------------------------------------------------------------------------

    def state_dict(self) -> dict[str, Any]:
        # deep copies of the optimisers' states: Adam hands out its live tensors
        return {
            "policy": self.policy.state_dict(),
            "policy_spec": dict(self.policy_spec),
            "critics": self.critics.state_dict(),
            "critic_targets": self.critic_targets.state_dict(),
            "log_alpha": self.log_alpha.detach().clone(),
            **{name: copy.deepcopy(getattr(self, name).state_dict())
               for name in ("actor_opt", "critic_opt", "alpha_opt")},
            "replay": self.replay.state_dict(),
            "env_steps": self.env_steps,
            "gradient_steps": self.gradient_steps,
            "owed": self.owed,
            "j_c": self.j_c,
            "j_window": self.j_window.state_dict(),
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.policy.load_state_dict(state["policy"])
        self.critics.load_state_dict(state["critics"])
        self.critic_targets.load_state_dict(state["critic_targets"])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        for name in ("actor_opt", "critic_opt", "alpha_opt"):
            getattr(self, name).load_state_dict(state[name])
        self.replay.load_state_dict(state["replay"])
        self.env_steps, self.gradient_steps = int(state["env_steps"]), int(state["gradient_steps"])
        self.owed, self.j_c = float(state["owed"]), state["j_c"]
        self.j_window.load_state_dict(state.get("j_window"))  # none in a run recorded before
