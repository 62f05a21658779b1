"""CPO (cpo): Constrained Policy Optimization, Achiam, Held, Tamar, Abbeel (ICML 2017).

Each update solves the approximate problem of Sec. 6.1 (Algorithm 1) around theta_k (the local
model of fspo.algos.trust_region: g, b, c and the Fisher F by conjugate gradient),

    max_x  g^T x   s.t.   c + b^T x <= 0,   1/2 x^T F x <= delta,

through its dual (Sec. 6.1, Theorem 2, proved in Appendix 10.2), with q = g^T F^-1 g,
r = g^T F^-1 b, s = b^T F^-1 b:

    min_{lambda > 0, nu >= 0}  (q - 2 nu r + nu^2 s) / (2 lambda) - nu c + lambda delta,
    x* = (F^-1 g - nu* F^-1 b) / lambda*,   nu* = max(0, (lambda* c + r) / s).

Put nu* back in and the dual is one-dimensional and piecewise, with A = q - r^2 / s >= 0 and
B = 2 delta - c^2 / s:
    nu* > 0 (lambda c + r > 0):   d_a(lambda) = A / (2 lambda) + B lambda / 2 - r c / s,
                                  minimised at lambda_a = sqrt(A / B);
    nu* = 0 (lambda c + r <= 0):  d_b(lambda) = q / (2 lambda) + lambda delta,
                                  minimised at lambda_b = sqrt(q / (2 delta));
each projected onto its own interval of lambda (split at -r / c), and the smaller of the two
wins (d is convex in (lambda, nu), so its partial minimum over nu is convex in lambda). The
cases of the reference code (jachiam/cpo, ConjugateConstraintOptimizer's optim_case):
    4  b ~ 0: no cost direction, the TRPO step;
    3  c <= 0, B < 0: the whole trust region is feasible, the TRPO step;
    2  c <= 0, B >= 0: feasible theta_k, the boundary cuts the trust region: the dual;
    1  c > 0, B >= 0: infeasible theta_k, a feasible part exists: the dual (recovery);
    0  c > 0, B < 0: no feasible point: the recovery step of Sec. 6.2 (Feasibility),
       x = -sqrt(2 delta / s) F^-1 b (purely decreasing the cost to the trust region's edge).
Written for 1/2 x^T F x <= delta (delta the mean-KL bound, trust_delta), as the reference code
uses it (its delta = 2 * max_quad_constraint_val), with the signs of the maximisation above
(the reference code minimises -g, hence its lam c - r); tests/test_cpo.py checks the solution
against a brute-force solve of the 2-D problem.

Algorithm 1's last line: the step is then backtracked (x, 0.8 x, 0.8^2 x, ...) until the
sample estimates hold: mean KL(pi_k || pi_theta) <= delta, the cost surrogate rises by at most
max(-c, 0) (the reference code's threshold max(h - J^C, 0) with diff_threshold), and, in the
feasible cases 2-4, the reward surrogate improves; cases 0 and 1 check the KL and the cost
only. When no fraction passes, theta stays at theta_k.

The critics are fitted as in the reward step (fspo.algos.onpolicy.fit_critics).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import torch

from fspo.algos.onpolicy import fit_critics
from fspo.algos.trust_region import (
    SolvedMultiplierAgent,
    INFEASIBLE,
    INSIDE,
    NO_COST_GRADIENT,
    RECOVERY,
    backtracking_line_search,
    cost_directions,
    feasibility_case,
    local_model,
    set_flat_params,
    surrogates,
)
from fspo.buffer import Batch

class DualSolution(NamedTuple):
    lam: float  # lambda*, the trust region's multiplier (0 in case 0)
    nu: float  # nu*, the cost constraint's multiplier
    case: int  # the reference code's optim_case (module docstring)


def _interval(c: float, r: float, region_a: bool) -> tuple[float, float]:
    """The lambdas >= 0 where lambda c + r > 0 (region a, nu* > 0) or <= 0 (region b); an empty
    interval as (1, 0)."""
    if c == 0.0:
        inside = (r > 0.0) == region_a
        return (0.0, math.inf) if inside else (1.0, 0.0)
    mid = -r / c
    below = (c < 0.0) == region_a  # region a lies below mid when c < 0
    if below:
        return (0.0, mid) if mid > 0.0 else (1.0, 0.0)
    return (max(mid, 0.0), math.inf)


def cpo_dual(q: float, r: float, s: float, c: float, delta: float) -> DualSolution:
    """(lambda*, nu*, case) of the module docstring's subproblem."""
    lam_b = math.sqrt(q / (2.0 * delta))
    case = feasibility_case(c, s, delta)
    if case in (NO_COST_GRADIENT, INSIDE):
        return DualSolution(lam_b, 0.0, case)
    if case == INFEASIBLE:
        return DualSolution(0.0, math.sqrt(2.0 * delta / s), case)
    big_a, big_b = max(q - r * r / s, 0.0), 2.0 * delta - c * c / s

    def d_a(lam: float) -> float:
        return big_a / (2.0 * lam) + big_b * lam / 2.0 - r * c / s

    def d_b(lam: float) -> float:
        return q / (2.0 * lam) + lam * delta

    lam_a = math.sqrt(big_a / big_b) if big_b > 0.0 else 1e12
    candidates = []
    for region_a, best, dual in ((True, lam_a, d_a), (False, lam_b, d_b)):
        low, high = _interval(c, r, region_a)
        if low <= high:
            lam = min(max(best, low, 1e-12), high)
            candidates.append((dual(lam), lam))
    lam = min(candidates)[1]
    return DualSolution(lam, max(0.0, (lam * c + r) / s), case)


def recovery_step(w: torch.Tensor, s: float, delta: float) -> torch.Tensor:
    """-sqrt(2 delta / s) F^-1 b: the steepest decrease of the linearised cost to the trust
    region's edge (Sec. 6.2, Feasibility)."""
    return -math.sqrt(2.0 * delta / s) * w


def cpo_step(solution: DualSolution, v: torch.Tensor, w: torch.Tensor, s: float,
             delta: float) -> torch.Tensor:
    """x* = (F^-1 g - nu* F^-1 b) / lambda*, or the recovery step in case 0."""
    if solution.case == INFEASIBLE:
        return recovery_step(w, s, delta)
    return (v - solution.nu * w) / max(solution.lam, 1e-12)


def cpo_accepts(reward_gain: float, cost_rise: float, kl: float, c: float, delta: float,
                case: int) -> bool:
    """The line search's test of one candidate step (module docstring)."""
    if not (math.isfinite(reward_gain) and math.isfinite(cost_rise) and math.isfinite(kl)):
        return False
    improves = reward_gain > 0.0 or case in (INFEASIBLE, RECOVERY)  # recovery: cost only
    return improves and kl <= delta and cost_rise <= max(-c, 0.0)


def cpo_update(agent: CPOAgent, batch: Batch) -> dict[str, float]:
    """One CPO update of the actor on the rollout's batch, then the critics."""
    cfg, actor = agent.cfg, agent.policy.actor
    assert agent.j_c is not None
    c = (agent.j_c - agent.h_c) / agent.scalers[1].scale  # in the cost critic's unit
    model = local_model(actor, batch, cfg.gamma, cfg.cg_damping, cfg.cg_iters, cfg.fvp_fraction)
    w, r, s = cost_directions(model, cfg.cg_iters)
    solution = cpo_dual(model.q, r, s, c, cfg.trust_delta)
    full_step = cpo_step(solution, model.v, w, s, cfg.trust_delta)

    def accept(step: torch.Tensor) -> bool:
        set_flat_params(actor, model.theta_k + step)
        with torch.no_grad():
            at = surrogates(actor, batch, cfg.gamma)
        return cpo_accepts(float(at.reward) - model.reward_k, float(at.cost) - model.cost_k,
                           float(at.kl), c, cfg.trust_delta, solution.case)

    fraction = backtracking_line_search(full_step, accept, cfg.backtrack_ratio,
                                        cfg.max_backtracks)
    set_flat_params(actor, model.theta_k + fraction * full_step)
    with torch.no_grad():
        at = surrogates(actor, batch, cfg.gamma)
    nan = float("nan")
    return {
        "loss_pi": model.reward_k - float(at.reward), "loss_v": fit_critics(agent, batch),
        "approx_kl": float(at.kl), "entropy": float(at.entropy),
        "C_hat": c + float(at.cost) - model.cost_k, "mu": solution.nu, "nu": nan,
        "lambda": nan, "proj_d_kl": nan, "proj_c_kl": nan, "D_hat": nan,
        "tr_case": float(solution.case), "tr_step": fraction, "h_D": nan,
    }


class CPOAgent(SolvedMultiplierAgent):
    """CPO on the shared on-policy core (its multiplier nu* in the mu column)."""

    def solve(self, batch: Batch) -> dict[str, float]:
        return cpo_update(self, batch)
