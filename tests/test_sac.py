"""SAC and SAC-Lagrangian against hand computations: the squashed Gaussian's log-likelihood, the
soft target with the smaller target critic, the actor loss's twin-Q minimum, the temperature
loss, the Polyak update of the target critics, the cost target, and the multiplier rising
while the episode cost is above h_C and falling below it."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from test_trainer import toy_config

from fspo.algos.offpolicy import (
    actor_loss,
    polyak_update,
    soft_target,
    squashed_sample,
    temperature_loss,
)
from fspo.algos.sac import SACLagAgent, cost_target
from fspo.collector import Collected, EpisodeEnd
from fspo.config import resolve_cost_limit


def test_the_squashed_log_likelihood_is_the_change_of_variables():
    mean = torch.tensor([[0.3, -1.2], [2.0, 0.0]], dtype=torch.float64)
    log_std = torch.tensor([[-0.5, 0.2], [0.1, -1.0]], dtype=torch.float64)
    noise = torch.tensor([[1.0, -0.5], [3.0, 0.25]], dtype=torch.float64)
    action, logp = squashed_sample(mean, log_std, noise)
    u = mean + log_std.exp() * noise
    assert torch.allclose(action, torch.tanh(u))
    # torch.distributions' tanh-transformed Normal: an independent implementation
    dist = torch.distributions.TransformedDistribution(
        torch.distributions.Normal(mean, log_std.exp()), torch.distributions.TanhTransform())
    assert torch.allclose(logp, dist.log_prob(action).sum(-1), atol=1e-6)
    # by hand for the first row: sum of log N(u_i) - log(1 - tanh(u_i)^2)
    by_hand = sum(-0.5 * float(noise[0, i]) ** 2 - float(log_std[0, i])
                  - 0.5 * math.log(2 * math.pi) - math.log(1 - math.tanh(float(u[0, i])) ** 2)
                  for i in range(2))
    assert float(logp[0]) == pytest.approx(by_hand, rel=1e-9)
    far = squashed_sample(torch.tensor([[30.0]]), torch.tensor([[0.0]]), torch.tensor([[0.0]]))
    assert torch.isfinite(far[1]).all()  # tanh(30) rounds to 1: still a finite log-likelihood


def test_the_soft_target_bootstraps_the_smaller_target_critic_unless_terminated():
    rewards = torch.tensor([1.0, 1.0, -0.5])
    terminated = torch.tensor([False, True, False])
    q1 = torch.tensor([2.0, 2.0, 4.0])
    q2 = torch.tensor([3.0, 3.0, 1.0])
    logp = torch.tensor([-0.5, -0.5, 0.5])
    target = soft_target(rewards, terminated, 0.9, q1, q2, logp, 0.2)
    # 1 + 0.9 (min(2, 3) + 0.1); 1 (absorbing); -0.5 + 0.9 (min(4, 1) - 0.1)
    assert target.tolist() == pytest.approx([2.89, 1.0, 0.31])
    per_step = soft_target(rewards, terminated, torch.tensor([0.9, 0.9, 0.5]), q1, q2, logp, 0.2)
    assert per_step[2] == pytest.approx(-0.5 + 0.5 * 0.9)  # gamma_B on an accepting step


def test_the_actor_loss_takes_the_smaller_critic():
    logp = torch.tensor([0.1, -0.2])
    q1, q2 = torch.tensor([1.0, 5.0]), torch.tensor([3.0, 2.0])
    # mean(0.5 * 0.1 - 1, 0.5 * -0.2 - 2)
    assert float(actor_loss(logp, q1, q2, 0.5)) == pytest.approx(-1.525)


@pytest.mark.parametrize(("logp", "grad"), [([0.5, 1.5], 1.0), ([3.0, 5.0], -2.0)])
def test_the_temperature_loss_pulls_the_entropy_to_its_target(logp, grad):
    # target entropy -2: -E[log pi] = -1 is above it (alpha falls: d/dlog alpha > 0),
    # -4 below it (alpha rises)
    log_alpha = torch.tensor(math.log(0.3), requires_grad=True)
    loss = temperature_loss(log_alpha, torch.tensor(logp), -2.0)
    assert float(loss.detach()) == pytest.approx(-math.log(0.3) * (np.mean(logp) - 2.0))
    loss.backward()
    assert float(log_alpha.grad) == pytest.approx(grad)


def test_polyak_by_hand():
    target, source = torch.tensor([0.0, 10.0]), torch.tensor([1.0, 20.0])
    polyak_update([target], [source], 0.1)
    assert target.tolist() == pytest.approx([0.1, 11.0])
    assert source.tolist() == [1.0, 20.0]


def sac_agent(**kw) -> SACLagAgent:
    cfg = resolve_cost_limit(toy_config(algo="sac_lag", sac_hidden=(8, 8), learning_starts=0,
                                        sac_batch_size=16, **kw))
    return SACLagAgent(cfg, 5, 2)


def test_a_gradient_step_moves_the_targets_by_tau_toward_the_critics():
    agent = sac_agent(sac_tau=0.25)
    n = 32
    agent.replay.add(torch.randn(n, 5), torch.rand(n, 2) * 2 - 1, np.random.randn(n),
                     np.random.rand(n), np.random.randn(n, 5).astype(np.float32),
                     np.zeros(n, bool), np.zeros(n, bool))
    before = [p.detach().clone() for p in agent.critic_targets.parameters()]
    assert all(torch.equal(a, b) for a, b in zip(before, agent.critics.parameters(),
                                                 strict=True))  # targets start as copies
    actor_before = [p.detach().clone() for p in agent.policy.parameters()]
    with torch.enable_grad():
        agent.gradient_step(agent.replay.sample(16))
    for old, new, critic in zip(before, agent.critic_targets.parameters(),
                                agent.critics.parameters(), strict=True):
        assert torch.allclose(new, 0.75 * old + 0.25 * critic.detach())
    assert not all(torch.equal(a, b) for a, b in zip(actor_before, agent.policy.parameters(),
                                                     strict=True))
    assert agent.gradient_steps == 1


def test_the_cost_target_is_a_bellman_target_without_entropy_floored_at_zero():
    target = cost_target(torch.tensor([50.0, 0.0, 2.0, 1.0]),
                         torch.tensor([False, False, True, False]), 0.99,
                         torch.tensor([100.0, 10.0, 1000.0, -30.0]))
    # 50 + 0.99 * 100; 0.99 * 10; 2 (absorbing); 1 + 0.99 * max(-30, 0): costs are >= 0
    assert target.tolist() == pytest.approx([149.0, 9.9, 2.0, 1.0])


def ended(cost: float) -> Collected:
    row = {"cost": cost, "discounted_cost": cost / 2}
    return Collected([EpisodeEnd(0, 0, row)], np.zeros((1, 1), np.int64), np.zeros((1, 5)),
                     np.zeros(1), np.zeros(1))


def test_the_multiplier_rises_above_the_limit_and_falls_below_it():
    # j_episodes null: J^C is each call's one episode (the window is tested below)
    agent = sac_agent(h_c=10.0, lambda_lr=0.05, lambda_init=0.0, violation_clip=1.0,
                      j_episodes=None)
    seen = []
    for cost in (15.0, 30.0, 12.0, 5.0, 0.0, 0.0):
        metrics = agent.update(ended(cost))
        seen.append(metrics["lambda"])
        assert metrics["J_C"] == cost and agent.multipliers() == {"lambda": agent.lam}
    # (J - h) / h clipped to [-1, 1]: +0.5, +1 (clipped from 2), +0.2, -0.5, -1, -1; never < 0
    assert seen == pytest.approx([0.025, 0.075, 0.085, 0.06, 0.01, 0.0])
    assert float(agent.penalty(torch.zeros(2, 5), torch.tensor([3.0, 5.0]))) == 0.0
    agent.lam = 0.5
    assert float(agent.penalty(torch.zeros(2, 5), torch.tensor([3.0, 5.0]))) == 2.0


def test_without_an_episode_end_the_last_estimate_stands():
    agent = sac_agent(h_c=10.0)
    none_ended = Collected([], np.zeros((1, 1), np.int64), np.zeros((1, 5)), np.array([4.0]),
                           np.array([3.0]))
    assert agent.update(none_ended)["J_C"] == 4.0  # before any end: the running cost
    agent.update(ended(20.0))
    assert agent.update(none_ended)["J_C"] == 20.0


def test_j_c_averages_the_last_j_episodes_across_calls():
    agent = sac_agent(h_c=10.0, j_episodes=3)
    # one episode per call: 6, then (6+12)/2, (6+12+30)/3, then the last three (12+30+0)/3
    assert [agent.update(ended(c))["J_C"] for c in (6.0, 12.0, 30.0, 0.0)] == [6, 9, 16, 14]
    state = agent.state_dict()
    again = sac_agent(h_c=10.0, j_episodes=3)
    again.load_state_dict(state)
    assert again.update(ended(3.0))["J_C"] == agent.update(ended(3.0))["J_C"] == 11.0
