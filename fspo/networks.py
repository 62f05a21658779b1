"""Policy and critics: a diagonal Gaussian actor, three value heads, an observation normaliser;
for the off-policy families also action-value networks Q(s, a).

The actor's per-state distribution is what every loss works with: eqs. 6-7 use its likelihood
ratio, eqs. 11-17 its closed-form KL divergence (Sec. II-C: D(s) = KL(pi(.|s) || pi_B(.|s))).
"""

from __future__ import annotations

import itertools
import math

import torch
from torch import nn

LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0


def mlp(sizes: tuple[int, ...], out_gain: float) -> nn.Sequential:
    """Tanh MLP with orthogonal init (the PPO implementation details: last layer gain small)."""
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(itertools.pairwise(sizes)):
        lin = nn.Linear(a, b)
        last = i == len(sizes) - 2
        nn.init.orthogonal_(lin.weight, out_gain if last else math.sqrt(2.0))
        nn.init.zeros_(lin.bias)
        layers.append(lin)
        if not last:
            layers.append(nn.Tanh())
    return nn.Sequential(*layers)


class GaussianActor(nn.Module):
    """pi_theta(a|s) = N(mean(s), diag(std^2)); log-std is a free vector or a second head."""

    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        hidden: tuple[int, ...],
        state_dependent_std: bool,
        init_log_std: float,
    ) -> None:
        super().__init__()
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.state_dependent_std = state_dependent_std
        self.mean_net = mlp((obs_dim, *hidden, act_dim), out_gain=0.01)
        if state_dependent_std:
            self.log_std_net = mlp((obs_dim, *hidden, act_dim), out_gain=0.01)
            last = self.log_std_net[-1]
            assert isinstance(last, nn.Linear)
            nn.init.constant_(last.bias, init_log_std)
        else:
            self.log_std = nn.Parameter(torch.full((act_dim,), float(init_log_std)))

    @torch.no_grad()
    def scale_std(self, factor: float) -> None:
        """Multiply the std by `factor` in every state: log std + log(factor), on the free
        vector or on the std head's output bias (the clamp to [LOG_STD_MIN, LOG_STD_MAX]
        still applies in `forward`)."""
        shift = math.log(factor)
        if self.state_dependent_std:
            last = self.log_std_net[-1]
            assert isinstance(last, nn.Linear)
            last.bias.add_(shift)
        else:
            self.log_std.add_(shift)

    @torch.no_grad()
    def start_positive_rate(self, dim: int, rate: float) -> float:
        """Set action entry `dim`'s mean output bias so that, at the entry's std now (the
        free vector's, or the std head's bias: its weights are small), the entry is > 0 with
        probability `rate`: P(mean + std z > 0) = Phi(mean / std), so mean = std *
        Phi^-1(rate). The mean set (the last layer's weights are small, so every state starts
        near it)."""
        from statistics import NormalDist

        if self.state_dependent_std:
            head = self.log_std_net[-1]
            assert isinstance(head, nn.Linear)
            log_std = float(head.bias[dim])
        else:
            log_std = float(self.log_std[dim])
        last = self.mean_net[-1]
        assert isinstance(last, nn.Linear)
        value = math.exp(log_std) * NormalDist().inv_cdf(rate)
        last.bias[dim] = value
        return value

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(mean, log_std), both shaped (batch, act_dim)."""
        mean = self.mean_net(obs)
        if self.state_dependent_std:
            log_std = self.log_std_net(obs)
        else:
            log_std = self.log_std.expand_as(mean)
        return mean, log_std.clamp(LOG_STD_MIN, LOG_STD_MAX)


class Critics(nn.Module):
    """Three value functions V^R, V^C, V^D (reward, cost, divergence cost; Sec. II-C)."""

    names = ("reward", "cost", "div")

    def __init__(self, obs_dim: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.nets = nn.ModuleList(mlp((obs_dim, *hidden, 1), out_gain=1.0) for _ in self.names)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Values shaped (batch, 3) in the order of `names`."""
        return torch.cat([net(obs) for net in self.nets], dim=-1)


def gaussian_log_prob(mean: torch.Tensor, log_std: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
    """log N(act; mean, diag(exp(log_std)^2)) summed over action dimensions."""
    z = (act - mean) * torch.exp(-log_std)
    return (-0.5 * z.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)


def gaussian_kl(
    mean_p: torch.Tensor, log_std_p: torch.Tensor, mean_q: torch.Tensor, log_std_q: torch.Tensor
) -> torch.Tensor:
    """Closed-form KL(p || q) of two diagonal Gaussians, per state (summed over dimensions)."""
    var_p, var_q = torch.exp(2 * log_std_p), torch.exp(2 * log_std_q)
    return (log_std_q - log_std_p + (var_p + (mean_p - mean_q).pow(2)) / (2 * var_q) - 0.5).sum(-1)


def gaussian_entropy(log_std: torch.Tensor) -> torch.Tensor:
    return (log_std + 0.5 * math.log(2 * math.pi * math.e)).sum(-1)


class RunningNorm(nn.Module):
    """Running mean/variance of observations (parallel Welford update), saved in checkpoints.

    Stored as buffers so `state_dict` carries them; `frozen` normalisers (the baseline pi_B's)
    are never updated: pi_B must keep seeing inputs the way it was trained.
    """

    mean: torch.Tensor
    var: torch.Tensor
    count: torch.Tensor

    def __init__(self, dim: int, clip: float = 10.0) -> None:
        super().__init__()
        self.clip = clip
        self.register_buffer("mean", torch.zeros(dim, dtype=torch.float64))
        self.register_buffer("var", torch.ones(dim, dtype=torch.float64))
        self.register_buffer("count", torch.tensor(1e-4, dtype=torch.float64))

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        x = x.to(torch.float64).reshape(-1, self.mean.numel())
        batch_mean, batch_var, size = x.mean(0), x.var(0, unbiased=False), x.shape[0]
        delta, total = batch_mean - self.mean, self.count + size
        m2 = self.var * self.count + batch_var * size + delta.pow(2) * self.count * size / total
        self.mean.copy_(self.mean + delta * size / total)
        self.var.copy_(m2 / total)
        self.count.copy_(total)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        z = (x.to(torch.float64) - self.mean) / torch.sqrt(self.var + 1e-8)
        return z.clamp(-self.clip, self.clip).to(torch.float32)


class Policy(nn.Module):
    """Normaliser + actor: what a checkpoint's policy is and what `fspo eval` runs."""

    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        hidden: tuple[int, ...] = (64, 64),
        state_dependent_std: bool = False,
        init_log_std: float = -0.5,
        squash: bool = False,
    ) -> None:
        super().__init__()
        self.norm = RunningNorm(obs_dim)
        self.actor = GaussianActor(obs_dim, act_dim, hidden, state_dependent_std, init_log_std)
        # squash: the actor's Gaussian is over pre-tanh actions u and the policy acts tanh(u)
        # (SAC's squashed Gaussian, Haarnoja et al. 2018b, App. C: the off-policy families);
        # otherwise it acts the Gaussian sample clipped to [-1, 1]
        self.squash = squash

    def dist_raw(self, raw_obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(mean, log_std) for un-normalised observations, through this policy's own normaliser."""
        return self.actor(self.norm(raw_obs))

    @torch.no_grad()
    def act(self, raw_obs: torch.Tensor, deterministic: bool = True) -> torch.Tensor:
        mean, log_std = self.dist_raw(raw_obs)
        a = mean if deterministic else mean + torch.exp(log_std) * torch.randn_like(mean)
        return torch.tanh(a) if self.squash else a.clamp(-1.0, 1.0)


def relu_mlp(sizes: tuple[int, ...]) -> nn.Sequential:
    """ReLU MLP with PyTorch's default init: SAC's critics (Haarnoja et al. 2018b, Table 1:
    ReLU hidden layers) and RCRL's multiplier network."""
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(itertools.pairwise(sizes)):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class QNetwork(nn.Module):
    """Q(s, a): an MLP on the concatenated state and action, one value per row."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: tuple[int, ...]) -> None:
        super().__init__()
        self.net = relu_mlp((obs_dim + act_dim, *hidden, 1))

    def forward(self, obs: torch.Tensor, act: torch.Tensor) -> torch.Tensor:
        """Values shaped (batch,)."""
        return self.net(torch.cat([obs, act], dim=-1)).squeeze(-1)
