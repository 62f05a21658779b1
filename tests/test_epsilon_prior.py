"""epsilon_move_rate: a fresh policy over an LDBA product with epsilon-moves takes a move on
the given share of its steps (an epsilon entry of the action > 0), not on half of them."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from fspo.config import TrainConfig
from fspo.networks import GaussianActor
from fspo.trainer import Trainer

ROOT = Path(__file__).resolve().parents[1]


def test_the_entry_is_positive_at_the_asked_rate() -> None:
    torch.manual_seed(0)
    actor = GaussianActor(6, 3, (16, 16), False, -0.5)
    mean = actor.start_positive_rate(2, 0.01)
    # Phi^-1(0.01) = -2.3263 (a normal table), times the std e^-0.5 = 0.6065
    assert mean == pytest.approx(-2.3263 * 0.60653, abs=1e-3)
    obs = torch.randn(20000, 6)
    m, log_std = actor(obs)
    u = m + log_std.exp() * torch.randn_like(m)
    assert float((u[:, 2] > 0).float().mean()) == pytest.approx(0.01, abs=0.004)
    # the wheel entries keep their mean near 0: a move half the time would be 0.5 here
    assert float((u[:, 0] > 0).float().mean()) == pytest.approx(0.5, abs=0.03)
    # a std from the state: the rule reads the std head's bias, the same std here
    torch.manual_seed(0)
    heads = GaussianActor(6, 3, (16, 16), True, -0.5)
    assert heads.start_positive_rate(2, 0.01) == pytest.approx(mean, abs=1e-6)


def _config(task: Path, **kw) -> TrainConfig:
    return TrainConfig(task=str(task), num_envs=1, num_steps=64, num_minibatches=2,
                       total_steps=128, hidden=(16, 16), vector="sync", seed=0, algo="ppo",
                       **kw)


def test_the_trainer_sets_it_only_where_the_task_has_epsilon_moves(tmp_path: Path) -> None:
    # F G a & G !h: one epsilon-move
    eps_task = ROOT / "bench" / "suite-eps" / "holdout-17-reach_avoid-fga.yaml"
    lines: list[str] = []
    tr = Trainer(_config(eps_task, epsilon_move_rate=0.05), tmp_path / "a", log=lines.append)
    bias = tr.policy.actor.mean_net[-1].bias.detach()
    assert tr.act_dim == 3
    assert float(bias[2]) == pytest.approx(math.exp(-0.5) * -1.6449, abs=1e-3)
    assert float(bias[0]) == float(bias[1]) == 0.0
    assert any("epsilon entry's mean starts at -0.998" in ln for ln in lines)
    tr.envs.close()
    # null: the same task starts at mean 0, a move on half the steps
    tr = Trainer(_config(eps_task, epsilon_move_rate=None), tmp_path / "b", log=lambda s: None)
    assert np.allclose(tr.policy.actor.mean_net[-1].bias.detach().numpy(), 0.0)
    tr.envs.close()
    # the default, 0.01: Phi^-1(0.01) = -2.3263 (a normal table), times the std e^-0.5
    assert TrainConfig.model_fields["epsilon_move_rate"].default == 0.01
    tr = Trainer(_config(eps_task), tmp_path / "d", log=lambda s: None)
    assert float(tr.policy.actor.mean_net[-1].bias[2]) == pytest.approx(
        math.exp(-0.5) * -2.3263, abs=1e-3)
    tr.envs.close()
    # patrol's LDBA has no epsilon-moves: no entry to set, and nothing to say about it
    lines = []
    tr = Trainer(_config(ROOT / "tasks" / "patrol.yaml", epsilon_move_rate=0.05),
                 tmp_path / "c", log=lines.append)
    assert tr.act_dim == 2
    assert np.allclose(tr.policy.actor.mean_net[-1].bias.detach().numpy(), 0.0)
    assert not any("epsilon_move_rate" in ln for ln in lines)
    tr.envs.close()


def test_with_one_entry_per_guess_some_entry_is_positive_at_the_rate(tmp_path: Path) -> None:
    """(F G a | F G b) & G !h: a state with two guesses, so two entries (argmax); each is set
    to 1 - sqrt(1 - 0.05) = 0.02532, so that P(some entry > 0) = 1 - (1 - 0.02532)^2 = 0.05:
    Phi^-1(0.02532) = -1.9545, times the std e^-0.5."""
    task = ROOT / "bench" / "suite-eps" / "holdout-17-reach_avoid-fgab.yaml"
    lines: list[str] = []
    tr = Trainer(_config(task, epsilon_move_rate=0.05), tmp_path / "a", log=lines.append)
    bias = tr.policy.actor.mean_net[-1].bias.detach()
    assert tr.act_dim == 4
    assert [float(b) for b in bias[2:]] == pytest.approx([math.exp(-0.5) * -1.9545] * 2,
                                                         abs=1e-3)
    assert float(bias[0]) == float(bias[1]) == 0.0
    assert any("the epsilon 2 entries' means start at" in ln for ln in lines)
    tr.envs.close()
