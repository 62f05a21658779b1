"""What the second-order families (CPO, PCPO, SPACE) share: the local model of one update around
pi_k on the Gaussian actor of `fspo.networks`, solved in the flat parameter space.

    g = grad_theta E[ratio A^R]                      the reward surrogate's gradient at theta_k
    b = grad_theta E[ratio A^C] / (1 - gamma)        the cost surrogate's (performance difference)
    c = (J^C(pi_k) - h^C)                            the constraint's value at theta_k
    F v = grad_theta (grad_theta KL-bar . v)         Fisher-vector product (double backprop)
    KL-bar(theta) = E_s[KL(pi_k(.|s) || pi_theta(.|s))] ~ 1/2 x^T F x,  x = theta - theta_k

TRPO (Schulman et al. 2015, Appendix C) solves F x = g by conjugate gradient (a few F v
products, never F itself) and steps sqrt(2 delta / g^T F^-1 g) F^-1 g: the largest step along
the natural gradient with 1/2 x^T F x <= delta. CPO, PCPO and SPACE add the linearised cost
constraint c + b^T x <= 0 to that problem, each in its own way (their modules).

Units are the critics' (the FSPO projections' choice, fspo.algos.fspo): A^C is in the cost
critic's unit and c is divided by the same return scale, which leaves the set c + b^T x <= 0
unchanged. The reward advantages are standardised (as in the reward step): the trust-region
step does not depend on the scale of g. The cost advantages are centred only (the CPO
reference code's `center_safety_vals`): their scale must stay that of c.

Parameters are flattened with torch.nn.utils.parameters_to_vector / vector_to_parameters.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import NamedTuple

import torch
from torch.nn.utils import parameters_to_vector, vector_to_parameters

from fspo.algos.onpolicy import OnPolicyAgent
from fspo.losses import centred, standardised
from fspo.buffer import Batch
from fspo.config import TrainConfig
from fspo.networks import (
    GaussianActor,
    Policy,
    gaussian_entropy,
    gaussian_kl,
    gaussian_log_prob,
)

MatVec = Callable[[torch.Tensor], torch.Tensor]

# below this b^T b the cost surrogate has no direction (e.g. no cost in the rollout): the CPO
# reference code then drops the linear constraint (its optim_case 4)
NO_GRADIENT = 1e-8

# Where the linearised constraint c + b^T x <= 0 stands against the trust region
# 1/2 x^T F x <= delta: the optim_case numbers of the CPO reference code (jachiam/cpo), which
# the PCPO reference code logs too. B = 2 delta - c^2 / s, s = b^T F^-1 b: the boundary's KL
# distance from theta_k is c^2 / (2 s), so B < 0 when it lies beyond the trust region.
INFEASIBLE = 0  # c > 0, B < 0: no point of the trust region is feasible
RECOVERY = 1  # c > 0, B >= 0: theta_k infeasible, part of the trust region feasible
BOUNDARY = 2  # c <= 0, B >= 0: theta_k feasible, the boundary cuts the trust region
INSIDE = 3  # c <= 0, B < 0: the whole trust region is feasible
NO_COST_GRADIENT = 4  # b ~ 0: the constraint gives no direction


def feasibility_case(c: float, s: float, delta: float) -> int:
    if s <= NO_GRADIENT:
        return NO_COST_GRADIENT
    if 2.0 * delta - c * c / s < 0.0:
        return INSIDE if c <= 0.0 else INFEASIBLE
    return BOUNDARY if c <= 0.0 else RECOVERY


def flat_params(actor: GaussianActor) -> torch.Tensor:
    return parameters_to_vector(actor.parameters()).detach().clone()


def set_flat_params(actor: GaussianActor, flat: torch.Tensor) -> None:
    with torch.no_grad():
        vector_to_parameters(flat, actor.parameters())


def flat_grad(value: torch.Tensor, params: Sequence[torch.nn.Parameter],
              create_graph: bool = False, retain_graph: bool | None = None) -> torch.Tensor:
    grads = torch.autograd.grad(value, params, create_graph=create_graph,
                                retain_graph=retain_graph)
    return parameters_to_vector(grads)


def conjugate_gradient(matvec: MatVec, b: torch.Tensor, iters: int,
                       residual_tol: float = 1e-10) -> torch.Tensor:
    """x ~ A^-1 b for a symmetric positive definite A given only by x -> A x (Hestenes and
    Stiefel; TRPO's solver): exact after n iterations in exact arithmetic for A n x n, stopped
    earlier once r^T r < residual_tol."""
    x = torch.zeros_like(b)
    r = b.clone()  # residual b - A x at x = 0
    p = r.clone()
    rr = r.dot(r)
    for _ in range(iters):
        if rr < residual_tol:
            break
        ap = matvec(p)
        alpha = rr / p.dot(ap)
        x += alpha * p
        r -= alpha * ap
        rr_next = r.dot(r)
        p = r + (rr_next / rr) * p
        rr = rr_next
    return x


def fisher_vector_product(actor: GaussianActor, obs: torch.Tensor, damping: float) -> MatVec:
    """v -> (F + damping I) v at the actor's current parameters theta_k, F the Hessian of the
    mean KL(pi_k || pi_theta) over `obs` at theta = theta_k (the Fisher information of the
    Gaussian policy, averaged over the states), by double backprop: the KL's gradient is built
    once with its graph, and each product differentiates grad . v (Pearlmutter's trick).
    `damping` is the CPO reference code's reg_coeff (A -> A + reg I)."""
    params = list(actor.parameters())
    mean, log_std = actor(obs)
    kl = gaussian_kl(mean.detach(), log_std.detach(), mean, log_std).mean()
    grad_kl = flat_grad(kl, params, create_graph=True)

    def product(v: torch.Tensor) -> torch.Tensor:
        hv = flat_grad(grad_kl.dot(v), params, retain_graph=True)
        return hv + damping * v

    return product


def fvp_states(obs: torch.Tensor, fraction: float) -> torch.Tensor:
    """Every k-th state of the batch, k = round(1 / fraction): the CPO reference code computes
    F v on a subsample of the batch (its subsample_factor 0.2, drawn at random; a fixed stride
    is as representative of a rollout and keeps the RNG untouched)."""
    stride = max(1, round(1.0 / fraction))
    return obs[::stride]


class LocalModel(NamedTuple):
    """The update's linear and quadratic model around theta_k (module docstring)."""

    theta_k: torch.Tensor
    g: torch.Tensor
    b: torch.Tensor
    fvp: MatVec
    v: torch.Tensor  # F^-1 g (conjugate gradient)
    fv: torch.Tensor  # F v (~ g)
    q: float  # g^T F^-1 g, as v^T F v
    reward_k: float  # the surrogates at theta_k (for the line search)
    cost_k: float


class Surrogates(NamedTuple):
    """At one theta: E[ratio A^R] (standardised A^R), E[ratio A^C] / (1 - gamma) (centred A^C,
    the cost critic's unit) and the mean KL(pi_k || pi_theta) over the batch."""

    reward: torch.Tensor
    cost: torch.Tensor
    kl: torch.Tensor
    entropy: torch.Tensor


def surrogates(actor: GaussianActor, batch: Batch, gamma: float) -> Surrogates:
    mean, log_std = actor(batch.obs)
    ratio = torch.exp(gaussian_log_prob(mean, log_std, batch.actions) - batch.logp)
    adv_r = standardised(batch.adv_r)
    adv_c = centred(batch.adv_c)
    return Surrogates(
        reward=(ratio * adv_r).mean(),
        cost=(ratio * adv_c).mean() / (1.0 - gamma),
        kl=gaussian_kl(batch.mean, batch.log_std, mean, log_std).mean(),
        entropy=gaussian_entropy(log_std).mean(),
    )


def local_model(actor: GaussianActor, batch: Batch, gamma: float, damping: float,
                cg_iters: int, fvp_fraction: float) -> LocalModel:
    """g, b, F v and the natural gradient F^-1 g at the actor's current parameters."""
    params = list(actor.parameters())
    at_k = surrogates(actor, batch, gamma)
    g = flat_grad(at_k.reward, params, retain_graph=True)
    b = flat_grad(at_k.cost, params)
    fvp = fisher_vector_product(actor, fvp_states(batch.obs, fvp_fraction), damping)
    v = conjugate_gradient(fvp, g, cg_iters)
    fv = fvp(v)
    q = float(v.dot(fv))  # g^T F^-1 g through the F that was inverted (always > 0)
    return LocalModel(flat_params(actor), g, b, fvp, v, fv, q, float(at_k.reward.detach()),
                      float(at_k.cost.detach()))


def cost_directions(model: LocalModel, cg_iters: int) -> tuple[torch.Tensor, float, float]:
    """w = F^-1 b, r = g^T F^-1 b and s = b^T F^-1 b (as w^T F v and w^T F w, through the F
    that was inverted); w = 0, r = s = 0 without a cost direction."""
    if float(model.b.dot(model.b)) <= NO_GRADIENT:
        return torch.zeros_like(model.b), 0.0, 0.0
    w = conjugate_gradient(model.fvp, model.b, cg_iters)
    return w, float(w.dot(model.fv)), float(w.dot(model.fvp(w)))


def project_halfspace(x: torch.Tensor, a: torch.Tensor, b: float, l_inv_a: torch.Tensor
                      ) -> tuple[torch.Tensor, float]:
    """argmin_z 1/2 (z - x)^T L (z - x) s.t. a^T z + b <= 0 in closed form (PCPO, Yang et al.
    2020, Sec. 4): z = x - max(0, (a^T x + b) / (a^T L^-1 a)) L^-1 a, and the multiplier
    max(0, .). `l_inv_a` is L^-1 a (F^-1 a for the KL projection, a itself for the
    L2 projection); a point that meets the constraint is its own projection."""
    curvature = float(a.dot(l_inv_a))
    if curvature <= NO_GRADIENT:
        return x, 0.0
    multiplier = max(0.0, (float(a.dot(x)) + b) / curvature)
    return x - multiplier * l_inv_a, multiplier


def metric_inverse(model: LocalModel, a: torch.Tensor, metric: str, cg_iters: int,
                   f_inv_a: torch.Tensor | None = None) -> torch.Tensor:
    """L^-1 a of a projection: F^-1 a by conjugate gradient ('kl', or `f_inv_a` when already
    solved), a itself ('l2')."""
    if metric == "l2":
        return a
    return f_inv_a if f_inv_a is not None else conjugate_gradient(model.fvp, a, cg_iters)


def trpo_step(model: LocalModel, delta: float) -> torch.Tensor:
    """The TRPO step sqrt(2 delta / g^T F^-1 g) F^-1 g: 1/2 x^T F x = delta along F^-1 g."""
    return (2.0 * delta / (model.q + 1e-12)) ** 0.5 * model.v


def backtracking_line_search(full_step: torch.Tensor, accept: Callable[[torch.Tensor], bool],
                             ratio: float, max_backtracks: int) -> float:
    """The first fraction ratio^j (j = 0 .. max_backtracks - 1) of `full_step` that `accept`
    takes; 0.0 when none is (the update is then rejected and theta stays at theta_k)."""
    for j in range(max_backtracks):
        fraction = ratio ** j
        if accept(fraction * full_step):
            return fraction
    return 0.0


def kl_between(actor: GaussianActor, obs: torch.Tensor, theta_p: torch.Tensor,
               theta_q: torch.Tensor) -> float:
    """Mean KL(pi_p || pi_q) over `obs` for two flat parameter vectors; the actor is left at
    theta_q."""
    with torch.no_grad():
        set_flat_params(actor, theta_p)
        mean_p, log_std_p = actor(obs)
        set_flat_params(actor, theta_q)
        mean_q, log_std_q = actor(obs)
        return float(gaussian_kl(mean_p, log_std_p, mean_q, log_std_q).mean())


class SolvedMultiplierAgent(OnPolicyAgent):
    """An on-policy agent whose update (`solve`, its family's module function) solves its cost
    multiplier afresh each time and reports it as `mu`: CPO's nu*, PCPO's projection
    multiplier. No state beyond the core's, so nothing more to checkpoint."""

    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        super().__init__(cfg, obs_dim, act_dim, baseline, init_policy)
        self.last_mu = 0.0

    def improve(self, batch: Batch) -> dict[str, float]:
        metrics = self.solve(batch)
        self.last_mu = metrics["mu"]
        return metrics

    def multipliers(self) -> dict[str, float]:
        return {"mu": self.last_mu}

    def solve(self, batch: Batch) -> dict[str, float]:
        raise NotImplementedError
