"""`time_aware` (fspo.arena.time_limit): the clock observed, the time limit a terminal state
for the learner while the shaping keeps the time-out's potential; without the option the env
is as it was."""

from __future__ import annotations

import numpy as np
import pytest
from small_arenas import OPEN

from fspo.arena.make import make_arena
from fspo.config import TrainConfig

MAX_STEPS = 5


@pytest.fixture
def task(tmp_path):
    path = tmp_path / "open.yaml"
    path.write_text(OPEN + f"episode: {{max_steps: {MAX_STEPS}}}\n")
    return path


def run(task, **options):
    """The robot standing still to the time limit: the observations, step returns, infos."""
    env = make_arena(task, guide=False, **options)
    obs, info = env.reset(seed=0)
    observations, steps, infos = [obs], [], [info]
    for _ in range(MAX_STEPS):
        obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape))
        observations.append(obs)
        steps.append((reward, terminated, truncated))
        infos.append(info)
    return env, observations, steps, infos


def test_the_clock_is_one_more_entry_that_falls_to_zero_and_nothing_else_changes(task):
    plain_env, plain, _, _ = run(task)
    timed_env, timed, _, _ = run(task, time_aware=True)
    assert timed_env.observation_space.shape[0] == plain_env.observation_space.shape[0] + 1
    for t, (a, b) in enumerate(zip(plain, timed, strict=True)):
        assert b[-1] == pytest.approx((MAX_STEPS - t) / MAX_STEPS)  # 1, 0.8, ..., 0
        np.testing.assert_array_equal(a, b[:-1])
    for env in (plain_env, timed_env):
        env.close()


def test_the_time_limit_is_terminal_with_the_option_and_a_truncation_without(task):
    plain_env, _, plain, plain_infos = run(task)
    timed_env, _, timed, timed_infos = run(task, time_aware=True)
    assert [s[1:] for s in plain] == [(False, False)] * (MAX_STEPS - 1) + [(False, True)]
    assert [s[1:] for s in timed] == [(False, False)] * (MAX_STEPS - 1) + [(True, False)]
    assert [i.get("time_out") for i in timed_infos[1:]] == [False] * (MAX_STEPS - 1) + [True]
    assert "time_out" not in plain_infos[-1]
    for env in (plain_env, timed_env):
        env.close()


def test_the_shaping_takes_the_time_out_for_a_truncation_and_keeps_its_potential(task):
    # F = g Phi(s_T) - Phi(s_T-1) at the limit with the option as without it (Phi < 0 here: the
    # goal is 3 m away, so no refund of -Phi(s_T-1)); every step's reward is the same
    plain_env, _, plain, _ = run(task)
    timed_env, _, timed, timed_infos = run(task, time_aware=True)
    shaping = timed_env.env  # TimeAware over PotentialShaping
    before = shaping.potential(timed_infos[-2]["rm_state"], timed_infos[-2]["position"])
    last = shaping.potential(timed_infos[-1]["rm_state"], timed_infos[-1]["position"])
    assert before < -1.0
    assert timed_infos[-1]["shaping"] == pytest.approx(shaping.gamma * last - before)
    assert [s[0] for s in timed] == pytest.approx([s[0] for s in plain])
    for env in (plain_env, timed_env):
        env.close()


def test_the_config_passes_the_option_to_the_env_with_or_without_the_aids():
    assert TrainConfig().arena_options().time_aware is False
    assert TrainConfig(time_aware=True).arena_options().time_aware is True
    assert TrainConfig(time_aware=True, aids="none").arena_options().time_aware is True
