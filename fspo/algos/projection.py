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
            cfg: TrainConfig, target_kl: float | None = None,
            keep: Surrogate | None = None, hinge: bool | None = None) -> tuple[float, float]:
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

    `keep` (a surrogate to maximise, e.g. `reward_surrogate`): no step may lower it to first
    order. Each Adam step Delta whose inner product with keep's gradient g is negative has its
    component along g taken out, Delta - (Delta.g / g.g) g (`keep_step`), so the step moves
    only along directions that leave keep unchanged or raise it: the gradient surgery of Yu et
    al. 2020 ("Gradient surgery for multi-task learning", PCGrad), applied to the reward and
    cost of safe RL as in Gu et al. 2024 ("Balance reward and safety optimization for safe
    reinforcement learning: a perspective of gradient manipulation", PCRPO). It is applied to
    the step Adam takes, not to the gradient fed to it: Adam rescales each coordinate, so a
    gradient orthogonal to g need not give a step orthogonal to g. First order is not all: over
    several steps the curvature still lowers keep. With cfg.proj_backtracks = K (None, the
    default: first order only) the projection ends with a backtracking line search
    (`backtrack`): its displacement from the anchor is halved until keep is at least its value
    at the anchor and the surrogate at most its own, up to K times, and undone if they never
    are (README, issue 9: it keeps the task and gives up the cost).

    `hinge` (default cfg.projection_hinge) says whether the surrogate enters as max(surrogate,
    0) and a feasible anchor ends the projection at once; the caller turns it off for one
    update where it has measured the constraint as violated (TrainConfig.cost_active).
    """
    hinge = cfg.projection_hinge if hinge is None else hinge
    target_kl = cfg.proj_target_kl if target_kl is None else target_kl
    optimizer = torch.optim.Adam(actor.parameters(), lr=cfg.proj_lr)
    with torch.no_grad():
        anchor_mean, anchor_log_std = actor(batch.obs)
    kl_anchor_value, surrogate_value = 0.0, float("nan")
    search = keep is not None and cfg.proj_backtracks is not None
    start = [p.detach().clone() for p in actor.parameters()] if search else []
    for it in range(cfg.proj_iters):
        mean, log_std = actor(batch.obs)
        surr = surrogate(mean, log_std)
        kl_anchor = gaussian_kl(anchor_mean, anchor_log_std, mean, log_std)
        loss = losses.projection_loss(kl_anchor, multiplier, surr, hinge)
        kl_anchor_value, surrogate_value = float(kl_anchor.mean().detach()), float(surr.detach())
        if target_kl and kl_anchor_value > target_kl:
            break
        if it == 0 and (multiplier == 0.0 or (hinge and surrogate_value <= 0.0)):
            break
        params = list(actor.parameters())
        if keep is not None:
            keep_grad = torch.autograd.grad(keep(mean, log_std), params, retain_graph=True)
            before = [p.detach().clone() for p in params]
        optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(actor.parameters(), cfg.max_grad_norm)
        optimizer.step()
        if keep is not None:
            keep_step(params, before, keep_grad)
    if search:
        assert keep is not None and cfg.proj_backtracks is not None
        kl_anchor_value, surrogate_value = backtrack(actor, batch, surrogate, keep, start,
                                                     cfg.proj_backtracks,
                                                     (kl_anchor_value, surrogate_value))
    return kl_anchor_value, surrogate_value


def backtrack(actor: GaussianActor, batch: Batch, surrogate: Surrogate, keep: Surrogate,
              start: list[torch.Tensor], tries: int, last: tuple[float, float]
              ) -> tuple[float, float]:
    """Halves the actor's displacement from `start` until keep(pi) >= keep(pi_start) and
    surrogate(pi) <= surrogate(pi_start), at most `tries` times, and sets the actor back to
    `start` if that never holds. Returns (KL to the start policy, surrogate) at the policy
    kept (`last`, the loop's own values, where the whole step is kept)."""
    params = list(actor.parameters())
    end = [p.detach().clone() for p in params]
    with torch.no_grad():
        for p, s in zip(params, start, strict=True):
            p.copy_(s)
        # clones: an actor's output may be a view of a parameter (a state-independent log_std)
        start_mean, start_log_std = (t.clone() for t in actor(batch.obs))
        floor = float(keep(start_mean, start_log_std))
        ceiling = float(surrogate(start_mean, start_log_std))
        for k in range(tries + 1):
            for p, s, e in zip(params, start, end, strict=True):
                p.copy_(s + (e - s) * 0.5 ** k)
            mean, log_std = actor(batch.obs)
            if float(keep(mean, log_std)) >= floor and float(surrogate(mean, log_std)) <= ceiling:
                if k == 0:
                    return last
                kl = float(gaussian_kl(start_mean, start_log_std, mean, log_std).mean())
                return kl, float(surrogate(mean, log_std))
        for p, s in zip(params, start, strict=True):
            p.copy_(s)
        return 0.0, ceiling


def keep_step(params: list[torch.nn.Parameter], before: list[torch.Tensor],
              grad: tuple[torch.Tensor, ...]) -> bool:
    """Sets each parameter to before + Delta', Delta = params - before the step just taken and
    Delta' = Delta - (Delta.g / g.g) g where Delta.g < 0 (Delta itself otherwise); returns
    whether the step was changed."""
    with torch.no_grad():
        delta = [p - b for p, b in zip(params, before, strict=True)]
        dot = sum(float((d * g).sum()) for d, g in zip(delta, grad, strict=True))
        norm2 = sum(float((g * g).sum()) for g in grad)
        if dot >= 0.0 or norm2 == 0.0:
            return False
        for p, b, d, g in zip(params, before, delta, grad, strict=True):
            p.copy_(b + d - (dot / norm2) * g)
    return True
