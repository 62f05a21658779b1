"""One pure function per equation of the paper (Sec. III-B). All return scalars to *minimise*.

Notation: `ratio` = pi_theta(a|s) / pi_k(a|s) on the rollout samples, which turns the paper's
E_{a ~ pi_theta}[A_{pi_k}(s, a)] into an importance-sampled mean over actions drawn from pi_k;
`kl_old` = KL(pi_k(.|s) || pi_theta(.|s)) per state (the trust-region term under the sqrt).
"""

from __future__ import annotations

import torch

# sqrt has an infinite slope at 0 and the KL is exactly 0 at theta = theta_k; clamping keeps
# the gradient finite (zero) there instead of nan.
_SQRT_FLOOR = 1e-12


def standardised(adv: torch.Tensor) -> torch.Tensor:
    """Advantages to mean 0, std 1 over the batch (the reward step's, and what the surrogates
    that keep or compare to it use)."""
    return (adv - adv.mean()) / (adv.std() + 1e-8)


def centred(adv: torch.Tensor) -> torch.Tensor:
    """Advantages to mean 0 over the batch, their scale kept (the cost surrogates of CPO and
    PCPO, after Achiam et al.'s implementation in OpenAI's safety-starter-agents; FSPO's D-hat
    and C-hat with `surrogate_centred`). E[A] under pi_k is 0 in theory, so its sample mean,
    which eqs. 12 and 17 multiply by 1/(1 - gamma), is the critic's error."""
    return adv - adv.mean()


def sqrt_mean_kl(kl_old: torch.Tensor) -> torch.Tensor:
    """sqrt(E_s[KL(pi_k, pi_theta)[s]]), the trust-region penalty of eqs. 6, 12, 17."""
    return torch.sqrt(kl_old.mean().clamp_min(_SQRT_FLOOR))


def kl_penalty_loss(
    ratio: torch.Tensor, adv: torch.Tensor, kl_old: torch.Tensor, alpha: float
) -> torch.Tensor:
    """Eq. 6: -(E[ratio * A^R] - alpha * sqrt(E[KL(pi_k, pi_theta)]))."""
    return -((ratio * adv).mean() - alpha * sqrt_mean_kl(kl_old))


def ppo_clip_loss(ratio: torch.Tensor, adv: torch.Tensor, clip_eps: float) -> torch.Tensor:
    """Eq. 7: -E[min(ratio * A, clip(ratio, 1 - eps, 1 + eps) * A)]."""
    clipped = torch.clamp(ratio, 1.0 - clip_eps, 1.0 + clip_eps)
    return -torch.min(ratio * adv, clipped * adv).mean()


def constraint_surrogate(
    j_old: float,
    ratio: torch.Tensor,
    adv: torch.Tensor,
    kl_old: torch.Tensor,
    trust_coef: float,
    limit: float,
    gamma: float,
) -> torch.Tensor:
    """Eqs. 12 and 17: J(pi_k) + 1/(1-gamma) E[ratio * A] + coef * sqrt(E[KL(pi_k, pi_theta)]) - h.

    With A = A^D, coef = beta, h = h^D it is D-hat (eq. 12); with A = A^C, coef = eta,
    h = h^C it is C-hat (eq. 17). The 1/(1-gamma) factor is the performance-difference
    identity (eqs. 2 and 4).
    """
    return j_old + (ratio * adv).mean() / (1.0 - gamma) + trust_coef * sqrt_mean_kl(kl_old) - limit


def divergence_surrogate(
    j_old: float,
    ratio: torch.Tensor,
    adv: torch.Tensor,
    div_new: torch.Tensor,
    div_old: torch.Tensor,
    kl_old: torch.Tensor,
    beta: float,
    limit: float,
    gamma: float,
) -> torch.Tensor:
    """Eq. 12 (D-hat) for a cost that depends on the policy itself.

    D(s) = KL(pi(.|s) || pi_B(.|s)) is a function of pi, so the performance difference of eq. 4
    has, besides the advantage term, the change of the per-state cost under the new policy:
    J^D(pi_theta) - J^D(pi_k) ~ 1/(1-gamma) E_s[ratio A^D + D_theta(s) - D_k(s)]. The extra term
    is exact and low-variance (closed-form KL), and it is what pulls pi_theta toward pi_B; with
    it left out (the printed eq. 12) the divergence grew to ~11 nats per state within ten
    updates on case2 while nu rose without bound.
    """
    change = (ratio * adv).mean() + (div_new - div_old).mean()
    return j_old + change / (1.0 - gamma) + beta * sqrt_mean_kl(kl_old) - limit


def projection_loss(
    kl_anchor: torch.Tensor, multiplier: float, surrogate: torch.Tensor, hinge: bool = False
) -> torch.Tensor:
    """Eqs. 11 and 16: E_s[KL(pi_anchor, pi_theta)[s]] + multiplier * surrogate.

    The anchor is pi_{k+1/3} for the divergence projection (eq. 11, multiplier nu) and
    pi_{k+2/3} for the constraint projection (eq. 16, multiplier mu).

    With `hinge`, the surrogate enters as max(surrogate, 0): a constraint that the new policy
    meets contributes nothing (complementary slackness: the multiplier of an inactive
    constraint is zero), so the step moves the policy onto the constraint's boundary and not
    beyond it, whatever the multiplier still remembers from earlier violations.
    """
    term = torch.clamp(surrogate, min=0.0) if hinge else surrogate
    return kl_anchor.mean() + multiplier * term


def lagrangian_advantage(adv_r: torch.Tensor, adv_c: torch.Tensor, lam: float) -> torch.Tensor:
    """PPO-Lagrangian (RCPO-style) mixed advantage (A^R - lambda A^C) / (1 + lambda).

    Dividing by 1 + lambda keeps the advantage's scale bounded as lambda grows.
    """
    return (adv_r - lam * adv_c) / (1.0 + lam)


def value_loss(values: torch.Tensor, returns: torch.Tensor) -> torch.Tensor:
    """Mean squared error of the critics against their GAE targets (0.5 * MSE)."""
    return 0.5 * (values - returns).pow(2).mean()
