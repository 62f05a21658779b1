"""J^C and J^D estimates: from the episodes that ended, topped up with the most recent earlier
ones to at least j_episodes, and before any has ended from the episodes in progress, in the
limit's unit (issue 8)."""

from __future__ import annotations

import gymnasium as gym
import pytest
from test_trainer import PointGoal, collect_and_update, toy_config

from fspo.stats import EpisodeWindow
from fspo.trainer import Trainer

COSTLY_ID = "fspo-test/CostEveryStep-v0"


class CostEveryStep(gym.Wrapper):
    """PointGoal with cost 1 at every step."""

    def step(self, action):
        obs, reward, term, trunc, info = self.env.step(action)
        return obs, reward, term, trunc, {**info, "cost": 1.0}


if COSTLY_ID not in gym.registry:
    gym.register(COSTLY_ID, entry_point=lambda **kw: CostEveryStep(PointGoal(**kw)))


@pytest.mark.parametrize(("measure", "expected"), [
    ("episode", 16.0),  # 16 steps of cost 1 so far: the limit's unit
    ("discounted", (1 - 0.99**16) / (1 - 0.99)),
])
def test_before_the_first_episode_ends_j_c_is_the_cost_so_far(tmp_path, measure, expected):
    cfg = toy_config(algo="spo_m", env_id=COSTLY_ID, num_steps=16, num_minibatches=2,
                     cost_measure=measure)
    tr = Trainer(cfg, tmp_path, log=lambda s: None)
    collected = collect_and_update(tr)
    assert not collected.ended  # 16 steps of a 60-step horizon
    assert tr.agent.j_c == pytest.approx(expected)
    assert tr.agent.j_d == 0.0  # no pi_B, no divergence
    tr.envs.close()


def test_once_episodes_end_j_c_is_their_mean_cost(tmp_path):
    cfg = toy_config(algo="spo_m", env_id=COSTLY_ID, num_steps=64)
    tr = Trainer(cfg, tmp_path, log=lambda s: None)
    collected = collect_and_update(tr)
    lengths = [end.row["length"] for end in collected.ended]
    assert lengths  # 64 steps of a 60-step horizon: every env ended one
    assert tr.agent.j_c == pytest.approx(sum(lengths) / len(lengths))
    tr.envs.close()


def test_the_window_tops_up_a_short_rollout_with_the_latest_earlier_episodes():
    window = EpisodeWindow(3)
    assert window.add([(1.0, 10.0)]) == (1.0, 10.0)
    assert window.add([(2.0, 20.0), (3.0, 30.0)]) == (2.0, 20.0)  # all three so far
    assert window.add([]) is None  # nothing ended: the caller keeps its estimate
    assert window.add([(10.0, 0.0)]) == (5.0, 50 / 3)  # 2, 3 and 10; 20, 30 and 0
    # a rollout that ends `least` or more is averaged alone, as without a window
    assert window.add([(4.0, 4.0)] * 3 + [(8.0, 8.0)]) == (5.0, 5.0)
    restored = EpisodeWindow(3)
    restored.load_state_dict(window.state_dict())
    # kept: the last three, 4, 4, 8; with 1: 4, 8, 1
    assert restored.add([(1.0, 1.0)]) == window.add([(1.0, 1.0)]) == (13 / 3, 13 / 3)
    alone = EpisodeWindow(None)  # the estimate before: each rollout's episodes alone
    assert alone.add([(1.0,), (3.0,)]) == (2.0,) and alone.add([(9.0,)]) == (9.0,)


class CostOfAction(gym.Wrapper):
    """PointGoal with cost |a| at every step: episodes of one length cost differently."""

    def step(self, action):
        obs, reward, term, trunc, info = self.env.step(action)
        return obs, reward, term, trunc, {**info, "cost": float(abs(action).sum())}


VARIED_ID = "fspo-test/CostOfAction-v0"
if VARIED_ID not in gym.registry:
    gym.register(VARIED_ID, entry_point=lambda **kw: CostOfAction(PointGoal(**kw)))


@pytest.mark.parametrize("least", [None, 1000])
def test_the_trainer_estimates_over_the_window(tmp_path, least):
    cfg = toy_config(algo="spo_m", env_id=VARIED_ID, num_steps=64, j_episodes=least)
    tr = Trainer(cfg, tmp_path, log=lambda s: None)
    first = [end.row["cost"] for end in collect_and_update(tr).ended]
    second = [end.row["cost"] for end in collect_and_update(tr).ended]
    assert first and second and sum(first) / len(first) != pytest.approx(sum(second) / len(second))
    expected = second if least is None else first + second
    assert tr.agent.j_c == pytest.approx(sum(expected) / len(expected))
    tr.envs.close()
