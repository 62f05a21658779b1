"""surrogate_centred (issue 9): D-hat and C-hat with their advantages centred over the batch.
At pi_k itself (ratio 1, no KL) C-hat is then J - h whatever the advantages' mean, and D-hat
J - h plus nothing (D(s) has not changed); uncentred, the mean advantage enters 1/(1 - gamma)
times. Moving the policy changes the centred surrogate by the covariance of ratio and A only."""

from __future__ import annotations

import pytest
import torch

from fspo.algos.fspo import cost_surrogate, divergence_surrogate
from fspo.buffer import Batch
from fspo.networks import GaussianActor, gaussian_kl, gaussian_log_prob

GAMMA = 0.9  # 1 / (1 - gamma) = 10


def batch_with(adv: torch.Tensor) -> tuple[GaussianActor, Batch]:
    """A tiny actor, its own actions, and `adv` as both the cost and the divergence advantage."""
    torch.manual_seed(0)
    actor = GaussianActor(3, 2, (8,), False, -0.5)
    obs = torch.randn(len(adv), 3)
    with torch.no_grad():
        mean, log_std = actor(obs)
        actions = mean + torch.exp(log_std) * torch.randn_like(mean)
        logp = gaussian_log_prob(mean, log_std, actions)
    zeros = torch.zeros(len(adv))
    return actor, Batch(obs, obs, actions, logp, mean, log_std, zeros, adv, adv, zeros, zeros,
                        zeros)


ADV = torch.tensor([1.0, 2.0, 3.0, 6.0])  # mean 3


@pytest.mark.parametrize(("centre", "expected"), [
    (True, 5.0 - 4.0),  # J - h
    (False, 5.0 + 10 * 3.0 - 4.0),  # J + mean(A) / (1 - gamma) - h
])
def test_c_hat_at_pi_k(centre, expected):
    _, batch = batch_with(ADV)
    c_hat = cost_surrogate(batch, 5.0, 1.0, 4.0, GAMMA, centre)
    assert float(c_hat(batch.mean, batch.log_std)) == pytest.approx(expected)


@pytest.mark.parametrize(("centre", "expected"), [(True, 5.0 - 4.0), (False, 5.0 + 30.0 - 4.0)])
def test_d_hat_at_pi_k(centre, expected):
    _, batch = batch_with(ADV)
    with torch.no_grad():
        pi_b = (batch.mean + 0.3, batch.log_std)  # some other pi_B: D(s) > 0, unchanged at pi_k
        div_old = gaussian_kl(batch.mean, batch.log_std, *pi_b)
    d_hat = divergence_surrogate(batch, pi_b, div_old, 1.0, 5.0, 1.0, 4.0, GAMMA, centre)
    assert float(d_hat(batch.mean, batch.log_std)) == pytest.approx(expected)


def test_away_from_pi_k_the_two_differ_by_the_mean_times_the_mean_ratio():
    """E[r (A - m)] = E[r A] - m E[r]: centring takes out m E[r] / (1 - gamma), nothing else."""
    _, batch = batch_with(ADV)
    mean, log_std = batch.mean + 0.2, batch.log_std - 0.1
    ratio = torch.exp(gaussian_log_prob(mean, log_std, batch.actions) - batch.logp)
    raw = float(cost_surrogate(batch, 5.0, 0.0, 4.0, GAMMA, False)(mean, log_std))
    cen = float(cost_surrogate(batch, 5.0, 0.0, 4.0, GAMMA, True)(mean, log_std))
    assert raw - cen == pytest.approx(10 * 3.0 * float(ratio.mean()), rel=1e-5)


def calls_of(monkeypatch, name: str) -> list[tuple]:
    """The positional arguments of every call of fspo.algos.fspo.`name` from now on (the real
    function still runs)."""
    import fspo.algos.fspo as fspo_algo

    seen: list[tuple] = []
    real = getattr(fspo_algo, name)

    def spy(*args):
        seen.append(args)
        return real(*args)

    monkeypatch.setattr(fspo_algo, name, spy)
    return seen


@pytest.mark.parametrize("centre", [True, False])
def test_the_option_reaches_both_projections(tmp_path, monkeypatch, centre):
    from test_trainer import toy_config

    from fspo.trainer import train

    c_calls = calls_of(monkeypatch, "cost_surrogate")
    d_calls = calls_of(monkeypatch, "divergence_surrogate")
    train(toy_config(algo="fspo_m", h_c=0.0, surrogate_centred=centre, extend_factor=1.0),
          tmp_path, log=lambda s: None)
    assert c_calls and {args[-1] for args in c_calls} == {centre}
    assert d_calls and {args[-1] for args in d_calls} == {centre}
