"""Steps 2 and 3 of Algorithm 1 share one solver: minimise eq. 11 (or 16),

    E_s[KL(pi_anchor, pi_theta)[s]] + multiplier * surrogate(pi_theta),

by full-batch gradient steps from the anchor (the policy the previous step produced). The
surrogate (D-hat of eq. 12, C-hat of eq. 17) is a function of pi_theta's distribution at the
batch states, built by the caller (`fspo.algos.fspo`).
"""

from __future__ import annotations

from collections.abc import Callable

import torch

from fspo import losses
from fspo.buffer import Batch
from fspo.config import TrainConfig
from fspo.networks import GaussianActor, gaussian_kl

# (mean, log_std) of pi_theta at the batch states -> the surrogate's value (a scalar tensor)
Surrogate = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


def project(actor: GaussianActor, batch: Batch, surrogate: Surrogate, multiplier: float,
            cfg: TrainConfig, target_kl: float | None = None) -> tuple[float, float]:
    """At most cfg.proj_iters Adam steps; stops once KL(anchor || pi_theta) exceeds
    `target_kl` (default proj_target_kl: stay in the anchor's neighbourhood), and at once when
    the anchor already meets the constraint under the hinge (the projection of a feasible point
    is the point itself) or when the multiplier is 0 (the objective is then KL(anchor,
    pi_theta) alone, minimised by the anchor). Returns (KL to the anchor, surrogate at the last
    evaluated policy).

    Each projection is its own optimisation problem, so its optimiser starts fresh: Adam's
    moments kept from the previous update stepped even where this problem's gradient was zero
    (issue 8). And Adam's first step is ~lr whatever the gradient's size, so a gradient of
    rounding noise alone (KL's at the anchor, about 1e-8) still moved the policy by a full
    step: that is why a zero multiplier returns the anchor without stepping.
    """
    target_kl = cfg.proj_target_kl if target_kl is None else target_kl
    optimizer = torch.optim.Adam(actor.parameters(), lr=cfg.proj_lr)
    with torch.no_grad():
        anchor_mean, anchor_log_std = actor(batch.obs)
    kl_anchor_value, surrogate_value = 0.0, float("nan")
    for it in range(cfg.proj_iters):
        mean, log_std = actor(batch.obs)
        surr = surrogate(mean, log_std)
        kl_anchor = gaussian_kl(anchor_mean, anchor_log_std, mean, log_std)
        loss = losses.projection_loss(kl_anchor, multiplier, surr, cfg.projection_hinge)
        kl_anchor_value, surrogate_value = float(kl_anchor.mean().detach()), float(surr.detach())
        if target_kl and kl_anchor_value > target_kl:
            break
        if it == 0 and (multiplier == 0.0 or (cfg.projection_hinge and surrogate_value <= 0.0)):
            break
        optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(actor.parameters(), cfg.max_grad_norm)
        optimizer.step()
    return kl_anchor_value, surrogate_value
