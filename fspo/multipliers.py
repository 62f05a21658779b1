"""Lagrange multipliers nu (divergence, eqs. 18/20) and mu (cost, eqs. 19/21).

Manual rule. The paper prints nu_{k+1} = nu_k + eta (J - h)_+, which can never decrease, while
its Fig. 5 shows the multipliers falling once the agent is safe. We use the projected
(sub)gradient ascent of the dual, nu_{k+1} = max(0, nu_k + eta (J - h)): it rises while the
constraint is violated, falls when it holds, and never goes negative.

Learned rule (eqs. 20-21). The multiplier is a parameter with loss L = -nu * (J - h) stepped
by Adam (step size `lr`, the config's multiplier_lr), then projected to >= 0 after each step
(a clamp, not a softplus parametrisation: a clamp lets nu reach exactly 0, so a satisfied
constraint stops acting on the policy). The paper's eta in L = -nu * eta * (J - h) is left
out: Adam's steps do not depend on a constant scale of the gradient, so eta_nu / eta_mu could
not act there (issue 8); they are the step sizes of the manual rule only.

Units. Both rules see the violation relative to the limit, (J - h) / max(h, 1), clipped to
[-clip, clip] (`relative_violation`).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import torch


def manual_update(value: float, eta: float, j: float, limit: float) -> float:
    """Eqs. 18-19 with projection: max(0, value + eta * (J - h))."""
    return max(0.0, value + eta * (j - limit))


def learned_loss(param: torch.Tensor, j: float, limit: float) -> torch.Tensor:
    """Eqs. 20-21 without eta (see the module docstring): L = -param * (J - h); its gradient
    descent is dual ascent."""
    return -param * (j - limit)


def limit_scale(limit: float) -> float:
    """Units of the multiplier updates: J and h are divided by max(h, 1) before eqs. 18-21.

    The rules themselves are the paper's; measuring the violation relative to the limit lets one
    step size eta serve tasks whose episode costs differ by orders of magnitude (case2's early
    J^C is ~100x its limit; a raw eta fit for it would leave mu stuck high for thousands of
    updates once the agent is safe, against the falling multipliers of Fig. 5).
    """
    return max(abs(limit), 1.0)


def relative_violation(j: float, limit: float, clip: float | None = None,
                       unit: float | None = None) -> float:
    """(J - h) / max(h, 1), clipped to [-clip, clip] when `clip` is set; with `unit` u the
    divisor is max(u, 1) instead (a moving limit measured in the unit of the task's h_C).

    Unclipped, a violation can be many times the limit (case2's first FSPO updates: J^C ~ 4 h)
    while a satisfied constraint gives at most -1: mu climbed to ~14 in 60 updates and then
    needed ~700 updates to come back down, all the while pushing the cost below a limit it
    already met; with the policy's entropy squeezed out, task completion collapsed at ~600k
    steps (case2, seed 1). Clipped at 1, the multipliers rise and fall at the same pace.
    """
    v = (j - limit) / limit_scale(limit if unit is None else unit)
    return v if not clip else max(-clip, min(clip, v))


@dataclass(frozen=True)
class MultiplierSpec:
    mode: str  # "manual" or "learned"
    init: float
    eta: float  # step size eta_nu / eta_mu of the manual rule
    lr: float  # Adam step size of the learned rule


class Multiplier:
    """One multiplier under either rule; `state_dict` round-trips through checkpoints."""

    def __init__(self, spec: MultiplierSpec) -> None:
        if spec.mode not in ("manual", "learned"):
            raise ValueError(f"multiplier mode must be 'manual' or 'learned', not {spec.mode!r}")
        self.spec = spec
        self.param = torch.nn.Parameter(torch.tensor(float(spec.init), dtype=torch.float64))
        self.opt = torch.optim.Adam([self.param], lr=spec.lr)

    @property
    def value(self) -> float:
        return float(self.param.detach())

    def update(self, j: float, limit: float) -> float:
        if self.spec.mode == "manual":
            with torch.no_grad():
                self.param.fill_(manual_update(self.value, self.spec.eta, j, limit))
        else:
            self.opt.zero_grad()
            learned_loss(self.param, j, limit).backward()
            self.opt.step()
            with torch.no_grad():
                self.param.clamp_(min=0.0)
        return self.value

    def state_dict(self) -> dict:
        # deep copy: Adam hands out its live state tensors, which a loader would share
        return {"value": self.param.detach().clone(), "opt": copy.deepcopy(self.opt.state_dict())}

    def load_state_dict(self, state: dict) -> None:
        with torch.no_grad():
            self.param.copy_(state["value"])
        self.opt.load_state_dict(state["opt"])
