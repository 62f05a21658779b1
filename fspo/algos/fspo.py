"""FSPO and SPO (fspo_m, fspo_n, spo_m, spo_n): Algorithm 1 of the paper.

    for k = 0, 1, ...:
        collect a rollout with pi_k                                   (line 4, the collector)
        step 1: reward improvement, eq. 7 (clip) or eq. 6 (KL)       (line 5)  -> theta_{k+1/3}
        step 2: divergence projection toward pi_B, eqs. 10-12         (line 6)  -> theta_{k+2/3}
                nu update, eq. 18 or 20                               (line 7)
        step 3: constraint projection, eqs. 15-17                     (line 8)  -> theta_{k+1}
                mu update, eq. 19 or 21                               (line 9)

SPO skips step 2 (Sec. IV-A.2); the suffix picks the multiplier rule (_m eqs. 18-19, _n eqs.
20-21). Both projections work in their critic's unit: eqs. 12 and 17 are divided by the return
scale s > 0 of their signal, which leaves the feasible set unchanged and only rescales the
multiplier (in raw units any positive multiplier produced a full Adam step; README, train).
"""

from __future__ import annotations

from typing import Any

import torch

from fspo import losses
from fspo.algos.onpolicy import OnPolicyAgent, reward_step
from fspo.algos.projection import Surrogate, project
from fspo.buffer import Batch
from fspo.config import TrainConfig
from fspo.multipliers import Multiplier, MultiplierSpec, relative_violation
from fspo.networks import Policy, gaussian_kl, gaussian_log_prob


def likelihood_ratio(batch: Batch, mean: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
    """pi_theta(a|s) / pi_k(a|s) at the batch's actions."""
    return torch.exp(gaussian_log_prob(mean, log_std, batch.actions) - batch.logp)


def cost_surrogate(batch: Batch, j_c: float, eta: float, h_c: float, gamma: float,
                   centre: bool = False) -> Surrogate:
    """C-hat of eq. 17 as a function of pi_theta (all in the cost critic's unit)."""
    adv = losses.centred(batch.adv_c) if centre else batch.adv_c  # surrogate_centred

    def c_hat(mean: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
        ratio = likelihood_ratio(batch, mean, log_std)
        kl_old = gaussian_kl(batch.mean, batch.log_std, mean, log_std)
        return losses.constraint_surrogate(j_c, ratio, adv, kl_old, eta, h_c, gamma)

    return c_hat


def reward_surrogate(batch: Batch) -> Surrogate:
    """Step 1's objective, E[ratio * A^R] with A^R normalised over the batch, as a function of
    pi_theta: what step 3 keeps with `proj_keep_reward` (fspo.algos.projection.project)."""
    adv = losses.standardised(batch.adv_r)

    def r_hat(mean: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
        ratio = likelihood_ratio(batch, mean, log_std)
        return (ratio * adv).mean()

    return r_hat


def divergence_surrogate(batch: Batch, pi_b: tuple[torch.Tensor, torch.Tensor],
                         div_old: torch.Tensor, scale: float, j_d: float, beta: float,
                         h_d: float, gamma: float, centre: bool = False) -> Surrogate:
    """D-hat of eq. 12 as a function of pi_theta, with the change of D(s) itself
    (fspo.losses.divergence_surrogate); J, beta, h already divided by `scale`."""
    adv = losses.centred(batch.adv_d) if centre else batch.adv_d

    def d_hat(mean: torch.Tensor, log_std: torch.Tensor) -> torch.Tensor:
        ratio = likelihood_ratio(batch, mean, log_std)
        kl_old = gaussian_kl(batch.mean, batch.log_std, mean, log_std)
        div_new = gaussian_kl(mean, log_std, *pi_b)
        return losses.divergence_surrogate(j_d, ratio, adv, div_new / scale,
                                           div_old / scale, kl_old, beta, h_d, gamma)

    return d_hat


def step_limit(j_c: float, h_c: float, cut: float | None) -> float:
    """The limit step 3's C-hat aims at in this update: h_C, or with a share `cut` of the
    excess, J_C - cut (J_C - h_C) while J_C > h_C (TrainConfig.proj_cost_cut)."""
    if cut is None or j_c <= h_c:
        return h_c
    return j_c - cut * (j_c - h_c)


def fspo_update(agent: FSPOAgent, batch: Batch) -> dict[str, float]:
    """Lines 5-9 of Algorithm 1 on one rollout's batch."""
    cfg, variant, actor = agent.cfg, agent.cfg.variant, agent.policy.actor
    assert agent.j_c is not None and agent.j_d is not None
    metrics = reward_step(agent, batch, batch.adv_r)  # line 5 -> theta_{k+1/3}
    metrics.update(proj_d_kl=float("nan"), D_hat=float("nan"),
                   proj_c_kl=float("nan"), C_hat=float("nan"))
    if variant.projects_divergence:  # line 6 -> theta_{k+2/3}
        assert agent.baseline is not None
        s_d = agent.scalers[2].scale
        with torch.no_grad():
            pi_b = agent.baseline.dist_raw(batch.raw_obs)
        d_hat = divergence_surrogate(batch, pi_b, agent.rollout.div.reshape(-1), s_d,
                                     agent.j_d / s_d, cfg.beta / s_d, cfg.h_d / s_d, cfg.gamma,
                                     cfg.surrogate_centred)
        metrics["proj_d_kl"], metrics["D_hat"] = project(
            actor, batch, d_hat, agent.nu.value, cfg)
        agent.nu.update(relative_violation(agent.j_d, cfg.h_d, cfg.violation_clip), 0.0)  # line 7
    if variant.projects_cost:  # line 8 -> theta_{k+1}
        s_c = agent.scalers[1].scale
        h_step = step_limit(agent.j_c, agent.h_c, cfg.proj_cost_cut)
        c_hat = cost_surrogate(batch, agent.j_c / s_c, cfg.eta / s_c, h_step / s_c, cfg.gamma,
                               cfg.surrogate_centred)
        keep = reward_surrogate(batch) if cfg.proj_keep_reward else None
        measured = cfg.cost_active == "measured" and agent.j_c > h_step
        metrics["proj_c_kl"], metrics["C_hat"] = project(
            actor, batch, c_hat, agent.mu.value, cfg, agent.cost_step_kl(), keep,
            hinge=cfg.projection_hinge and not measured)
        agent.mu.update(relative_violation(agent.j_c, agent.h_c, cfg.violation_clip), 0.0)  # 9
    return metrics


class FSPOAgent(OnPolicyAgent):
    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        super().__init__(cfg, obs_dim, act_dim, baseline, init_policy)
        rule = cfg.variant.multiplier_rule
        self.nu = Multiplier(MultiplierSpec(rule, cfg.nu_init, cfg.eta_nu, cfg.multiplier_lr))
        self.mu = Multiplier(MultiplierSpec(rule, cfg.mu_init, cfg.eta_mu, cfg.multiplier_lr))

    def improve(self, batch: Batch) -> dict[str, float]:
        metrics = fspo_update(self, batch)
        nu = self.nu.value if self.cfg.variant.projects_divergence else float("nan")
        metrics.update(nu=nu, mu=self.mu.value, **{"lambda": float("nan")})
        return metrics

    def multipliers(self) -> dict[str, float]:
        out = {"nu": self.nu.value} if self.cfg.variant.projects_divergence else {}
        return {**out, "mu": self.mu.value}

    def state_dict(self) -> dict[str, Any]:
        return {**super().state_dict(), "nu": self.nu.state_dict(), "mu": self.mu.state_dict()}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        super().load_state_dict(state)
        self.nu.load_state_dict(state["nu"])
        self.mu.load_state_dict(state["mu"])
