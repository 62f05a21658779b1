"""The critics' warm-up (cfg.critic_warmup): a run that starts from a trained pi_0 first fits
V^R, V^C, V^D on pi_0's own rollouts and leaves pi_0, its optimiser and the multipliers alone;
then it updates as before. A fresh pi_0 has no warm-up, and a resumed run warms up only for
the rollouts it had left."""

from __future__ import annotations

import copy
import math

import torch
from test_checkpoint import full_and_resumed, quiet
from test_trainer import collect_and_update, toy_config

from fspo import losses
from fspo.runs import load_checkpoint
from fspo.trainer import Trainer, train


def flat(module: torch.nn.Module) -> torch.Tensor:
    return torch.cat([p.detach().reshape(-1).clone() for p in module.parameters()])


def pi_b_and_run(tmp_path, **kw) -> tuple[Trainer, Trainer]:
    base = Trainer(toy_config(algo="ppo", total_steps=128), tmp_path / "b", log=quiet)
    collect_and_update(base)  # a pi_B that is not the initialisation
    pi_b = base.agent.policy
    tr = Trainer(toy_config(algo="fspo_m", **kw), tmp_path / "run", log=quiet,
                 baseline=copy.deepcopy(pi_b), init_policy=copy.deepcopy(pi_b))
    return base, tr


def test_warm_up_rollouts_fit_the_critics_and_leave_the_policy_and_multipliers(tmp_path):
    base, tr = pi_b_and_run(tmp_path, critic_warmup=2)
    agent = tr.agent
    actor0, critics0 = flat(agent.policy.actor), flat(agent.critics)
    assert torch.equal(actor0, flat(base.agent.policy.actor))  # pi_0 = pi_B
    mu0, nu0 = agent.mu.value, agent.nu.value
    for left in (1, 0):
        collected = tr.collector.collect(agent, agent.rollout_steps, tr.global_step)
        metrics = agent.update(collected)
        assert agent.warmup_left == left
        assert torch.equal(flat(agent.policy.actor), actor0)  # not one step of pi
        assert not agent.actor_opt.state  # no Adam moments either
        assert (agent.mu.value, agent.nu.value) == (mu0, nu0)
        assert math.isnan(metrics["loss_pi"]) and math.isnan(metrics["C_hat"])
        assert math.isfinite(metrics["loss_v"]) and metrics["mu"] == mu0
    assert not torch.equal(flat(agent.critics), critics0)
    collect_and_update(tr)  # the warm-up is over: steps 1-3 move pi again
    assert not torch.equal(flat(agent.policy.actor), actor0)
    assert agent.actor_opt.state and agent.mu.value != mu0
    tr.envs.close()
    base.envs.close()


def test_the_warm_up_lowers_the_critics_error_on_its_batch(tmp_path):
    base, tr = pi_b_and_run(tmp_path, critic_warmup=1)
    agent = tr.agent
    collected = tr.collector.collect(agent, agent.rollout_steps, tr.global_step)
    agent.finish_rollout(collected)
    batch = agent.rollout_batch()

    def error() -> float:
        with torch.no_grad():
            returns = torch.stack([batch.ret_r, batch.ret_c, batch.ret_d], dim=-1)
            return float(losses.value_loss(agent.critics(batch.obs), returns))

    before = error()
    agent.warm_up_critics(batch)
    assert error() < 0.9 * before  # 8 Adam steps of the toy (4 epochs x 2 minibatches)
    tr.envs.close()
    base.envs.close()


def test_a_fresh_pi0_and_the_baseline_itself_have_no_warm_up(tmp_path):
    base, tr = pi_b_and_run(tmp_path, critic_warmup=3)
    assert tr.agent.warmup_left == 3
    fresh = Trainer(toy_config(algo="fspo_m", critic_warmup=3), tmp_path / "fresh", log=quiet,
                    baseline=copy.deepcopy(base.agent.policy))  # pi0: fresh (no init_policy)
    assert fresh.agent.warmup_left == 0
    ppo = Trainer(toy_config(algo="ppo", critic_warmup=3), tmp_path / "ppo", log=quiet)
    assert ppo.agent.warmup_left == 0
    for t in (base, tr, fresh, ppo):
        t.envs.close()


def test_a_run_stopped_in_its_warm_up_resumes_with_the_rollouts_it_had_left(tmp_path):
    # stopped after the first of two warm-up rollouts: resumed with none left it would update
    # pi one rollout early, with two left one rollout late; either way its weights would differ
    cfg = toy_config(algo="fspo_m", critic_warmup=2, total_steps=4 * 128, checkpoint_every=1)
    stopped = train(cfg.replace(total_steps=128), tmp_path / "stopped", log=quiet)
    assert load_checkpoint(stopped)["warmup_left"] == 1
    full, resumed = full_and_resumed(cfg, tmp_path, 128)
    assert load_checkpoint(full)["warmup_left"] == load_checkpoint(resumed)["warmup_left"] == 0


def test_a_checkpoint_from_before_the_warm_up_resumes_without_one(tmp_path):
    base, tr = pi_b_and_run(tmp_path, critic_warmup=3)
    state = tr.agent.state_dict()
    del state["warmup_left"]
    tr.agent.load_state_dict(state)
    assert tr.agent.warmup_left == 0
    tr.envs.close()
    base.envs.close()
