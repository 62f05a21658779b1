"""Lagrange multipliers nu (divergence, eqs. 18/20) and mu (cost, eqs. 19/21).

Manual rule. The paper prints nu_{k+1} = nu_k + eta (J - h)_+, which can never decrease, while
its Fig. 5 shows the multipliers falling once the agent is safe. We use the projected
(sub)gradient ascent of the dual, nu_{k+1} = max(0, nu_k + eta (J - h)): it rises while the
constraint is violated, falls when it holds, and never goes negative.

Learned rule (eqs. 20-21). The multiplier is a parameter with loss L = -nu * eta * (J - h)
stepped by an optimiser (Adam), then projected to >= 0 after each step (a clamp, not a
softplus parametrisation: a clamp lets nu reach exactly 0, so a satisfied constraint stops
acting on the policy).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import torch


def manual_update(value: float, eta: float, j: float, limit: float) -> float:
    """Eqs. 18-19 with projection: max(0, value + eta * (J - h))."""
    return max(0.0, value + eta * (j - limit))


def learned_loss(param: torch.Tensor, eta: float, j: float, limit: float) -> torch.Tensor:
    """Eqs. 20-21: L = -param * eta * (J - h); its gradient descent is dual ascent."""
    return -param * eta * (j - limit)


@dataclass(frozen=True)
class MultiplierSpec:
    mode: str  # "manual" or "learned"
    init: float
    eta: float  # step size eta_nu / eta_mu
    lr: float  # optimiser learning rate for the learned rule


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
            learned_loss(self.param, self.spec.eta, j, limit).backward()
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
