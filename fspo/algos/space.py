"""SPACE (space): Safe Policy Adaptation with Constrained Exploration, Yang, Rosca,
Narasimhan, Ramadge, "Accelerating safe reinforcement learning with constraint-mismatched
baseline policies" (ICML 2021; earlier "... constraint-mismatched policies").

PCPO (fspo.algos.pcpo) with a projection onto the region around the baseline pi_B between
its two steps, on the local model of fspo.algos.trust_region:

    step 1, reward improvement (TRPO):    x1 = sqrt(2 delta / g^T F^-1 g) F^-1 g
    step 2, toward pi_B:                  x2 = x1 - max(0, (a^T x1 + b_D) / (a^T L^-1 a)) L^-1 a
    step 3, onto the cost constraint:     x3 = x2 - max(0, (b^T x2 + c) / (b^T L^-1 b)) L^-1 b

with J_D(theta) = E_{s ~ d_k}[KL(pi_theta(.|s) || pi_B(.|s))] linearised at theta_k:
a = grad J_D(theta_k) (the KL is closed-form for Gaussians, so its gradient is taken directly,
no advantage), b_D = J_D(theta_k) - h_D^k, and L = F or I (`projection_metric`, as PCPO).
D(s) = KL(pi_k(.|s) || pi_B(.|s)) is the divergence the on-policy core already computes
(Sec. II-C of the FSPO paper), so J_D(theta_k) is the rollout's mean D(s), in nats per state.

h_D adapts (Sec. 4, the lemma on updating h_D): when the cost rose, J^C(pi_k) > J^C(pi_{k-1}),
the region around pi_B is widened so that it reaches the constraint set, h_D^{k+1} = h_D^k +
O((J^C(pi_k) - h^C)^2). The lemma gives the order only; we take the constant from the
quadratic model: the KL from theta_k to the linearised cost boundary, max(c, 0)^2 / (2 s),
s = b^T F^-1 b (what step 3 would need at most if pi_k lies on the region's edge). A rise
while the constraint holds widens nothing (the region already meets the constraint set at
pi_k). h_D^0 is FSPO's divergence limit per state, (1 - gamma) h_d (a constant D per state
sums to D / (1 - gamma) over an episode, h_d's unit): the two methods start from the same
bound. pi_0 = pi_B, as for FSPO (`fspo train` starts a baseline run from pi_B).
"""

from __future__ import annotations

from typing import Any

import torch

from fspo.algos.onpolicy import OnPolicyAgent, fit_critics
from fspo.algos.trust_region import (
    NO_GRADIENT,
    LocalModel,
    cost_directions,
    feasibility_case,
    flat_grad,
    kl_between,
    local_model,
    metric_inverse,
    project_halfspace,
    set_flat_params,
    surrogates,
    trpo_step,
)
from fspo.buffer import Batch
from fspo.config import TrainConfig
from fspo.networks import Policy, gaussian_kl


def updated_h_d(h_d: float, cost_rose: bool, c: float, s: float) -> float:
    """h_D^{k+1} (module docstring): + max(c, 0)^2 / (2 s) when the cost rose, else h_D^k;
    c = J^C(pi_k) - h^C and s = b^T F^-1 b in the cost critic's unit."""
    if not cost_rose or s <= NO_GRADIENT:
        return h_d
    return h_d + max(c, 0.0) ** 2 / (2.0 * s)


def divergence_model(agent: SPACEAgent, batch: Batch) -> tuple[float, torch.Tensor]:
    """J_D(theta_k) and a = grad_theta E_s[KL(pi_theta(.|s) || pi_B(.|s))] at theta_k."""
    assert agent.baseline is not None
    actor = agent.policy.actor
    with torch.no_grad():
        b_mean, b_log_std = agent.baseline.dist_raw(batch.raw_obs)
    mean, log_std = actor(batch.obs)
    j_d = gaussian_kl(mean, log_std, b_mean, b_log_std).mean()
    return float(j_d.detach()), flat_grad(j_d, list(actor.parameters()))


def space_step(agent: SPACEAgent, batch: Batch, model: LocalModel, c: float,
               w: torch.Tensor) -> tuple[list[torch.Tensor], dict[str, float]]:
    """x1, x2, x3 of the module docstring, and the two projections' multipliers and
    linearised values after the step."""
    cfg = agent.cfg
    j_d, a = divergence_model(agent, batch)
    b_d = j_d - agent.h_d
    x1 = trpo_step(model, cfg.trust_delta)
    l_inv_a = metric_inverse(model, a, cfg.projection_metric, cfg.cg_iters)
    x2, nu = project_halfspace(x1, a, b_d, l_inv_a)
    l_inv_b = metric_inverse(model, model.b, cfg.projection_metric, cfg.cg_iters, w)
    x3, mu = project_halfspace(x2, model.b, c, l_inv_b)
    return [x1, x2, x3], {"nu": nu, "mu": mu, "D_hat": b_d + float(a.dot(x3))}


def space_update(agent: SPACEAgent, batch: Batch) -> dict[str, float]:
    """Steps 1-3 on the rollout's batch, the h_D update, then the critics."""
    cfg, actor = agent.cfg, agent.policy.actor
    assert agent.j_c is not None
    c = (agent.j_c - agent.h_c) / agent.scalers[1].scale  # in the cost critic's unit
    model = local_model(actor, batch, cfg.gamma, cfg.cg_damping, cfg.cg_iters, cfg.fvp_fraction)
    w, _, s = cost_directions(model, cfg.cg_iters)
    (x1, x2, x3), parts = space_step(agent, batch, model, c, w)
    theta = model.theta_k
    proj_d_kl = kl_between(actor, batch.obs, theta + x1, theta + x2)
    proj_c_kl = kl_between(actor, batch.obs, theta + x2, theta + x3)
    set_flat_params(actor, theta + x3)
    with torch.no_grad():
        at = surrogates(actor, batch, cfg.gamma)
    h_d_used = agent.h_d
    cost_rose = agent.prev_j_c is not None and agent.j_c > agent.prev_j_c
    agent.h_d = updated_h_d(agent.h_d, cost_rose, c, s)
    agent.prev_j_c = agent.j_c
    return {
        "loss_pi": model.reward_k - float(at.reward), "loss_v": fit_critics(agent, batch),
        "approx_kl": float(at.kl), "entropy": float(at.entropy),
        "C_hat": c + float(at.cost) - model.cost_k, "mu": parts["mu"], "nu": parts["nu"],
        "lambda": float("nan"), "proj_d_kl": proj_d_kl, "proj_c_kl": proj_c_kl,
        "D_hat": parts["D_hat"], "tr_case": float(feasibility_case(c, s, cfg.trust_delta)),
        "tr_step": 1.0, "h_D": h_d_used,
    }


class SPACEAgent(OnPolicyAgent):
    """SPACE on the shared on-policy core; it keeps h_D and the previous J^C (checkpointed)."""

    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        super().__init__(cfg, obs_dim, act_dim, baseline, init_policy)
        self.h_d = (1.0 - cfg.gamma) * cfg.h_d  # h_D^0, nats per state (module docstring)
        self.prev_j_c: float | None = None
        self.last = {"nu": 0.0, "mu": 0.0}

    def improve(self, batch: Batch) -> dict[str, float]:
        metrics = space_update(self, batch)
        self.last = {"nu": metrics["nu"], "mu": metrics["mu"]}
        return metrics

    def multipliers(self) -> dict[str, float]:
        return {**self.last, "h_D": self.h_d}

    def state_dict(self) -> dict[str, Any]:
        return {**super().state_dict(), "h_D": self.h_d, "prev_j_c": self.prev_j_c}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        super().load_state_dict(state)
        self.h_d = float(state["h_D"])
        self.prev_j_c = state["prev_j_c"]
