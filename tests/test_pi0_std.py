"""pi_0's exploration noise (cfg.pi0_std): FSPO starts from pi_B's weights with the std
multiplied by pi0_std in every state and the mean unchanged; null keeps pi_B's own std; a
resumed run keeps the std it had learned instead of scaling it again."""

from __future__ import annotations

import copy
import math

import pytest
import torch
from test_checkpoint import full_and_resumed, quiet
from test_critic_warmup import pi_b_and_run
from test_trainer import toy_config

from fspo.networks import GaussianActor
from fspo.runs import load_checkpoint
from fspo.trainer import Trainer


@pytest.mark.parametrize("state_dependent", [False, True])
def test_scale_std_multiplies_the_std_and_keeps_the_mean(state_dependent):
    torch.manual_seed(0)
    actor = GaussianActor(4, 2, (8,), state_dependent, -0.5)
    if state_dependent:  # a std head that varies with the state, as after training
        torch.nn.init.normal_(actor.log_std_net[-1].weight, std=0.3)
    obs = torch.randn(6, 4)
    mean0, log_std0 = actor(obs)
    actor.scale_std(0.25)
    mean1, log_std1 = actor(obs)
    assert torch.equal(mean0, mean1)
    # std 0.25x in every state: log std down by log 4 (about 1.386), state by state
    assert torch.allclose(torch.exp(log_std1), 0.25 * torch.exp(log_std0), atol=1e-6)
    assert torch.allclose(log_std0 - log_std1, torch.full_like(log_std0, math.log(4)))


def test_pi0_has_pi_bs_mean_and_a_scaled_std_and_pi_b_keeps_its_own(tmp_path):
    base, tr = pi_b_and_run(tmp_path, pi0_std=0.5)
    pi_b, pi_0, anchor = base.agent.policy, tr.agent.policy, tr.agent.baseline
    obs = torch.randn(5, pi_b.actor.obs_dim) * 3
    mean_b, log_std_b = pi_b.dist_raw(obs)
    mean_0, log_std_0 = pi_0.dist_raw(obs)
    assert torch.equal(mean_b, mean_0)  # same weights, same normaliser
    assert torch.allclose(torch.exp(log_std_0), 0.5 * torch.exp(log_std_b))
    assert torch.equal(anchor.dist_raw(obs)[1], log_std_b)  # step 2's pi_B is not quieted
    for t in (base, tr):
        t.envs.close()


def test_no_pi0_std_is_pi_b_itself_and_a_fresh_pi0_is_not_scaled(tmp_path):
    base, tr = pi_b_and_run(tmp_path)
    assert torch.equal(tr.agent.policy.actor.log_std, base.agent.policy.actor.log_std)
    fresh = Trainer(toy_config(algo="fspo_m", pi0_std=0.5), tmp_path / "fresh", log=quiet,
                    baseline=copy.deepcopy(base.agent.policy))  # pi0: fresh (no init_policy)
    init = toy_config().init_log_std
    assert torch.equal(fresh.agent.policy.actor.log_std,
                       torch.full_like(fresh.agent.policy.actor.log_std, init))
    for t in (base, tr, fresh):
        t.envs.close()


def test_a_resumed_run_does_not_scale_its_std_again(tmp_path):
    # resumed, pi_0 is built from pi_B (scaled) and then the checkpoint's policy replaces it; a
    # second scaling would show in the log std and so in every later update's weights
    cfg = toy_config(algo="fspo_m", pi0_std=0.5, total_steps=3 * 128, checkpoint_every=1)

    def log_std(path):
        return load_checkpoint(path)["policy"]["actor.log_std"]

    full, resumed = full_and_resumed(cfg, tmp_path, 128, weights=log_std)
    assert torch.equal(log_std(full), log_std(resumed))
