"""Each loss of eqs. 6, 7, 11/12, 16/17 and the closed-form KL against values computed by hand."""

from __future__ import annotations

import math

import pytest
import torch

from fspo import losses
from fspo.networks import gaussian_kl, gaussian_log_prob


def test_ppo_clip_eq7_by_hand():
    ratio = torch.tensor([0.5, 1.5, 1.0, 0.5])
    adv = torch.tensor([1.0, 1.0, -2.0, -1.0])
    # min(0.5, 0.8) = 0.5; min(1.5, 1.2) = 1.2; -2; min(-0.5, -0.8) = -0.8  -> mean -0.275
    assert float(losses.ppo_clip_loss(ratio, adv, 0.2)) == pytest.approx(0.275)


def test_kl_penalty_eq6_by_hand():
    ratio, adv = torch.tensor([1.0, 2.0]), torch.tensor([1.0, 3.0])
    kl = torch.tensor([0.04, 0.12])
    # E[ratio A] = 3.5, sqrt(E[KL]) = sqrt(0.08)
    want = -(3.5 - 0.5 * math.sqrt(0.08))
    assert float(losses.kl_penalty_loss(ratio, adv, kl, 0.5)) == pytest.approx(want)


def test_constraint_surrogate_eqs12_17_by_hand():
    ratio, adv = torch.tensor([1.0, 0.5]), torch.tensor([4.0, -2.0])
    kl = torch.tensor([0.01, 0.03])
    # J + E[ratio A] / (1 - gamma) + coef sqrt(E[KL]) - h = 2 + 1.5 / 0.1 + 2 sqrt(0.02) - 1
    want = 2.0 + 15.0 + 2.0 * math.sqrt(0.02) - 1.0
    got = losses.constraint_surrogate(2.0, ratio, adv, kl, 2.0, 1.0, 0.9)
    assert float(got) == pytest.approx(want)


def test_projection_eqs11_16_by_hand():
    kl_anchor = torch.tensor([0.1, 0.3])
    surr = torch.tensor(4.0)
    assert float(losses.projection_loss(kl_anchor, 0.5, surr)) == pytest.approx(0.2 + 2.0)
    # multiplier 0: only the distance to the anchor is minimised
    assert float(losses.projection_loss(kl_anchor, 0.0, surr)) == pytest.approx(0.2)
    # hinge: a violated surrogate counts as printed, a met one (< 0) not at all
    assert float(losses.projection_loss(kl_anchor, 0.5, surr, hinge=True)) == pytest.approx(2.2)
    met = torch.tensor(-3.0)
    assert float(losses.projection_loss(kl_anchor, 0.5, met)) == pytest.approx(0.2 - 1.5)
    assert float(losses.projection_loss(kl_anchor, 0.5, met, hinge=True)) == pytest.approx(0.2)


def test_sqrt_kl_gradient_is_finite_at_the_old_policy():
    # at theta = theta_k the KL is 0 and d sqrt / dx is infinite: the loss must stay finite
    mean = torch.zeros(3, 2, requires_grad=True)
    kl = gaussian_kl(torch.zeros(3, 2), torch.zeros(3, 2), mean, torch.zeros(3, 2))
    loss = losses.kl_penalty_loss(torch.ones(3), torch.ones(3), kl, 1.0)
    loss.backward()
    assert torch.isfinite(mean.grad).all()


def test_lagrangian_advantage():
    a = losses.lagrangian_advantage(torch.tensor([2.0]), torch.tensor([1.0]), 3.0)
    assert float(a) == pytest.approx((2.0 - 3.0) / 4.0)


def test_gaussian_kl_matches_torch_distributions():
    torch.manual_seed(0)
    mp, mq = torch.randn(5, 2), torch.randn(5, 2)
    lp, lq = torch.randn(5, 2) * 0.3, torch.randn(5, 2) * 0.3
    p = torch.distributions.Independent(torch.distributions.Normal(mp, lp.exp()), 1)
    q = torch.distributions.Independent(torch.distributions.Normal(mq, lq.exp()), 1)
    assert torch.allclose(gaussian_kl(mp, lp, mq, lq), torch.distributions.kl_divergence(p, q),
                          atol=1e-5)
    a = torch.randn(5, 2)
    assert torch.allclose(gaussian_log_prob(mp, lp, a), p.log_prob(a), atol=1e-5)


def test_gaussian_kl_by_hand_one_dimension():
    # KL(N(0,1) || N(1, 2^2)) = log 2 + (1 + 1) / 8 - 1/2
    kl = gaussian_kl(torch.tensor([[0.0]]), torch.tensor([[0.0]]), torch.tensor([[1.0]]),
                     torch.tensor([[math.log(2.0)]]))
    assert float(kl) == pytest.approx(math.log(2.0) + 0.25 - 0.5)


def test_divergence_surrogate_eq12_by_hand():
    ratio, adv = torch.tensor([1.0, 0.5]), torch.tensor([4.0, -2.0])
    div_new, div_old = torch.tensor([0.3, 0.1]), torch.tensor([0.1, 0.1])
    kl = torch.tensor([0.01, 0.03])
    # J + (E[ratio A] + E[D_new - D_old]) / (1 - gamma) + beta sqrt(E[KL]) - h
    want = 2.0 + (1.5 + 0.1) / 0.1 + 2.0 * math.sqrt(0.02) - 1.0
    got = losses.divergence_surrogate(2.0, ratio, adv, div_new, div_old, kl, 2.0, 1.0, 0.9)
    assert float(got) == pytest.approx(want)


def test_divergence_surrogate_pulls_toward_the_baseline():
    # one gradient step on D_theta alone moves the mean toward pi_B's mean
    mean = torch.zeros(4, 1, requires_grad=True)
    log_std = torch.zeros(4, 1)
    div_new = gaussian_kl(mean, log_std, torch.ones(4, 1), torch.zeros(4, 1))
    surr = losses.divergence_surrogate(0.0, torch.ones(4), torch.zeros(4), div_new,
                                       torch.zeros(4), torch.zeros(4), 0.0, 0.0, 0.9)
    surr.backward()
    assert (mean.grad < 0).all()  # descent increases the mean toward 1
