"""PCPO (pcpo): Projection-based Constrained Policy Optimization, Yang, Rosca, Narasimhan,
Ramadge (ICLR 2020).

Two steps per update, on the local model of fspo.algos.trust_region (g, b, c, F):

    step 1, reward improvement (TRPO):  x_half = sqrt(2 delta / g^T F^-1 g) F^-1 g
    step 2, projection onto the linearised cost constraint {x: c + b^T x <= 0}:
            x = x_half - max(0, (b^T x_half + c) / (b^T L^-1 b)) L^-1 b

i.e. (Sec. 4) theta_{k+1} = theta_k + sqrt(2 delta / q) F^-1 g
    - max(0, (sqrt(2 delta / q) b^T F^-1 g + c) / (b^T L^-1 b)) L^-1 b,
with L = F (the KL projection, `projection_metric: kl`) or L = I (the L2 projection, `l2`).
There is no line search: the projection replaces CPO's (the paper's point, Sec. 1), and the
authors' code (built on CPO's, ConjugateConstraintOptimizerPCPO_KL) switches it off. Nor is
there a separate infeasible-case step: that code computes CPO's optim_case but projects in
every case, so an infeasible theta_k is projected onto the boundary even beyond the trust
region. The critics are fitted as in the reward step (fspo.algos.onpolicy.fit_critics).
"""

from __future__ import annotations


import torch

from fspo.algos.onpolicy import fit_critics
from fspo.algos.trust_region import (
    SolvedMultiplierAgent,
    cost_directions,
    feasibility_case,
    kl_between,
    local_model,
    metric_inverse,
    project_halfspace,
    set_flat_params,
    surrogates,
    trpo_step,
)
from fspo.buffer import Batch


def pcpo_update(agent: PCPOAgent, batch: Batch) -> dict[str, float]:
    """Steps 1 and 2 on the rollout's batch, then the critics."""
    cfg, actor = agent.cfg, agent.policy.actor
    assert agent.j_c is not None
    c = (agent.j_c - agent.h_c) / agent.scalers[1].scale  # in the cost critic's unit
    model = local_model(actor, batch, cfg.gamma, cfg.cg_damping, cfg.cg_iters, cfg.fvp_fraction)
    w, _, s = cost_directions(model, cfg.cg_iters)
    half = trpo_step(model, cfg.trust_delta)  # step 1
    l_inv_b = metric_inverse(model, model.b, cfg.projection_metric, cfg.cg_iters, w)
    step, mu = project_halfspace(half, model.b, c, l_inv_b)  # step 2
    proj_kl = kl_between(actor, batch.obs, model.theta_k + half, model.theta_k + step)
    set_flat_params(actor, model.theta_k + step)
    with torch.no_grad():
        at = surrogates(actor, batch, cfg.gamma)
    nan = float("nan")
    return {
        "loss_pi": model.reward_k - float(at.reward), "loss_v": fit_critics(agent, batch),
        "approx_kl": float(at.kl), "entropy": float(at.entropy),
        "C_hat": c + float(at.cost) - model.cost_k, "mu": mu, "nu": nan, "lambda": nan,
        "proj_d_kl": nan, "proj_c_kl": proj_kl, "D_hat": nan,
        "tr_case": float(feasibility_case(c, s, cfg.trust_delta)), "tr_step": 1.0, "h_D": nan,
    }


class PCPOAgent(SolvedMultiplierAgent):
    """PCPO on the shared on-policy core (its projection's multiplier in the mu column)."""

    def solve(self, batch: Batch) -> dict[str, float]:
        return pcpo_update(self, batch)
