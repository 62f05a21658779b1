"""pi_0's critics from pi_B (cfg.pi0_critics "baseline"): V^R and V^C and their return scales
are read from pi_B's checkpoint, V^D and its scale stay new, and a run that does not read them
starts with new critics as before."""

from __future__ import annotations

import pytest
import torch
from test_checkpoint import quiet
from test_trainer import toy_config

from fspo.networks import Critics
from fspo.runs import CheckpointError, load_checkpoint
from fspo.trainer import Trainer, policy_from_state, train

HEADS = {name: i for i, name in enumerate(Critics.names)}


def head(critics: dict[str, torch.Tensor], name: str) -> list[torch.Tensor]:
    """The weights of one value function (nets.i.*) of a Critics state dict."""
    i = HEADS[name]
    return [v for k, v in sorted(critics.items()) if k.split(".")[1] == str(i)]


def fspo_from(state: dict, where, **kw) -> Trainer:
    """An FSPO_M trainer with pi_0 = pi_B = the checkpoint's policy, its critics new."""
    return Trainer(toy_config(algo="fspo_m", **kw), where, log=quiet,
                   baseline=policy_from_state(state), init_policy=policy_from_state(state))


def same(a: list[torch.Tensor], b: list[torch.Tensor]) -> bool:
    return len(a) == len(b) and all(torch.equal(x, y) for x, y in zip(a, b, strict=True))


@pytest.fixture()
def pi_b(tmp_path):
    """A trained reward-only PPO run (two updates: its critics and scales are not new)."""
    return train(toy_config(algo="ppo", total_steps=2 * 128), tmp_path / "b", log=quiet)


def test_pi0_takes_pi_bs_reward_and_cost_values_and_a_new_divergence_value(tmp_path, pi_b):
    state = load_checkpoint(pi_b)
    tr = fspo_from(state, tmp_path / "run", num_envs=4)  # pi_B ran 2 envs
    new = {k: v.clone() for k, v in tr.agent.critics.state_dict().items()}
    new_d = tr.agent.scalers[HEADS["div"]].state_dict()
    tr.agent.take_critics(state, "pi_B")
    mine = tr.agent.critics.state_dict()
    for name in ("reward", "cost"):
        assert same(head(mine, name), head(state["critics"], name))
        assert not same(head(new, name), head(state["critics"], name))  # a real change
        i = HEADS[name]
        scale, theirs = tr.agent.scalers[i], state["scalers"][i]
        assert (scale.mean, scale.var, scale.count) == (theirs["mean"], theirs["var"],
                                                        theirs["count"])
        assert scale.ret.shape == (4,) and not torch.any(scale.ret)  # this run's 4 envs at 0
    assert same(head(mine, "div"), head(new, "div"))
    assert tr.agent.scalers[HEADS["div"]].state_dict()["var"] == new_d["var"]
    # the values themselves: pi_B's V^R and V^C at any state
    base = Trainer(toy_config(algo="ppo"), tmp_path / "base", log=quiet)
    base.agent.critics.load_state_dict(state["critics"])
    obs = torch.randn(5, tr.obs_dim)
    with torch.no_grad():
        assert torch.equal(tr.agent.critics(obs)[:, :2], base.agent.critics(obs)[:, :2])
    for t in (tr, base):
        t.envs.close()


@pytest.mark.parametrize("critics", ["fresh", "baseline"])
def test_fspo_from_a_baseline_run_starts_with_the_critics_asked_for(tmp_path, pi_b, critics):
    # with critic_lr 0 no critic moves, so the run's saved critics are the ones it started with
    cfg = toy_config(algo="fspo_m", total_steps=128, critic_lr=0.0, pi0_critics=critics)
    run = train(cfg, tmp_path / critics, baseline_ckpt=pi_b, log=quiet)
    mine, theirs = load_checkpoint(run)["critics"], load_checkpoint(pi_b)["critics"]
    assert same(head(mine, "reward"), head(theirs, "reward")) == (critics == "baseline")
    assert same(head(mine, "cost"), head(theirs, "cost")) == (critics == "baseline")
    assert not same(head(mine, "div"), head(theirs, "div"))


def test_a_resumed_run_keeps_its_own_critics(tmp_path, pi_b):
    cfg = toy_config(algo="fspo_m", total_steps=3 * 128, checkpoint_every=1,
                     pi0_critics="baseline")
    full = train(cfg, tmp_path / "full", baseline_ckpt=pi_b, log=quiet)
    train(cfg.replace(total_steps=128), tmp_path / "part", baseline_ckpt=pi_b, log=quiet)
    resumed = train(cfg, tmp_path / "part", baseline_ckpt=pi_b, resume=True, log=quiet)
    a, b = load_checkpoint(full)["critics"], load_checkpoint(resumed)["critics"]
    assert all(torch.equal(a[k], b[k]) for k in a)
    assert not same(head(a, "reward"), head(load_checkpoint(pi_b)["critics"], "reward"))


def test_a_baseline_without_critics_of_this_shape_is_one_clear_error(tmp_path, pi_b):
    state = load_checkpoint(pi_b)
    tr = fspo_from(state, tmp_path / "run")
    with pytest.raises(CheckpointError, match="leave pi0_critics fresh"):
        tr.agent.take_critics({k: v for k, v in state.items() if k != "critics"}, "old.pt")
    wide = Trainer(toy_config(algo="fspo_m", hidden=(32, 32)), tmp_path / "wide", log=quiet,
                   baseline=policy_from_state(state))  # pi_0 new: only the critics' shape differs
    with pytest.raises(CheckpointError, match=r"old\.pt: no critics of this run's shape"):
        wide.agent.take_critics(state, "old.pt")
    for t in (tr, wide):
        t.envs.close()
