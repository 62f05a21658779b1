"""`fspo.vector.WorkerVectorEnv` behaves as one `SyncVectorEnv` over all its envs: same
observations, rewards, flags and merged infos step by step (episode ends included), and
get_attr / set_attr address the envs in the same global order."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from fspo.config import TrainConfig
from fspo.envs import make_env
from fspo.vector import WorkerVectorEnv, merge_infos

ROOT = Path(__file__).resolve().parents[1]


def short_task(tmp_path: Path) -> str:
    text = (ROOT / "tasks" / "case1.yaml").read_text()
    text = text.replace("max_steps:", "max_steps: 7 #")
    p = tmp_path / "short.yaml"
    p.write_text(text)
    return str(p)


def test_merge_infos_by_hand() -> None:
    a = {
        "cost": np.array([1.0, 2.0]),
        "_cost": np.array([True, False]),
        "final_info": {"x": np.array([5, 0]), "_x": np.array([True, False])},
    }
    b = {
        "cost": np.array([3.0]),
        "_cost": np.array([True]),
        "tag": np.array(["s"], object),
        "_tag": np.array([True]),
    }
    m = merge_infos([a, {}, b], [2, 1, 1])
    assert m["cost"].tolist() == [1.0, 2.0, 0.0, 3.0]
    assert m["_cost"].tolist() == [True, False, False, True]
    assert m["tag"].tolist() == [None, None, None, "s"]
    assert m["_tag"].tolist() == [False, False, False, True]
    assert m["final_info"]["x"].tolist() == [5, 0, 0, 0]
    assert m["final_info"]["_x"].tolist() == [True, False, False, False]
    assert m["_final_info"].tolist() == [True, True, False, False]


def _same(a, b) -> None:
    if isinstance(a, dict):
        assert set(a) == set(b)
        for k in a:
            _same(a[k], b[k])
    else:
        a, b = np.asarray(a), np.asarray(b)
        assert a.shape == b.shape
        if a.dtype == object:
            for x, y in zip(a.ravel(), b.ravel(), strict=True):
                if isinstance(x, frozenset | str) or x is None:
                    assert x == y
                else:
                    _same(x, y)
        else:
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("workers", [2, 3])
def test_matches_sync_vector_env(tmp_path: Path, workers: int) -> None:
    cfg = TrainConfig(task=short_task(tmp_path), num_envs=5, num_workers=workers)
    fns = [lambda i=i: make_env(cfg, i) for i in range(cfg.num_envs)]
    mode = gym.vector.AutoresetMode.SAME_STEP
    ref = gym.vector.SyncVectorEnv(fns, autoreset_mode=mode)
    vec = WorkerVectorEnv(fns, workers)
    try:
        assert vec.num_envs == 5 and vec.single_observation_space == ref.single_observation_space
        o1, i1 = ref.reset()
        o2, i2 = vec.reset()
        np.testing.assert_array_equal(o1, o2)
        _same(i1, i2)
        rng = np.random.default_rng(0)
        ended = 0
        for _ in range(20):  # episodes of 7 steps: every env ends (and resets) twice
            a = rng.uniform(-1, 1, size=(5, 2)).astype(np.float32)
            r1, r2 = ref.step(a), vec.step(a)
            for x, y in zip(r1[:4], r2[:4], strict=True):
                np.testing.assert_array_equal(x, y)
            _same(r1[4], r2[4])
            ended += int(np.sum(r1[3]))
        assert ended == 10  # 20 steps, episodes of 7: each of 5 envs ended twice
        assert vec.get_attr("episode") == ref.get_attr("episode")
        vec.set_attr("base_seed", [10, 11, 12, 13, 14])
        assert vec.get_attr("base_seed") == (10, 11, 12, 13, 14)
    finally:
        ref.close()
        vec.close()


def test_worker_error_is_raised_in_parent(tmp_path: Path) -> None:
    cfg = TrainConfig(task=short_task(tmp_path), num_envs=2)
    fns = [lambda i=i: make_env(cfg, i) for i in range(2)]
    vec = WorkerVectorEnv(fns, 2)
    vec.reset()
    # a replay longer than the 7-step episode makes EpisodeSeeding raise inside the worker
    vec.set_attr("restore_plan", [(1, [[0.0, 0.0]] * 20)] * 2)
    with pytest.raises(RuntimeError, match=r"(?s)env worker 0.*replayed episode ended early"):
        vec.reset()
    assert vec.closed
    vec.close()  # closing twice is harmless


def test_a_missing_attribute_is_an_attribute_error_and_the_workers_go_on(tmp_path: Path) -> None:
    """As SyncVectorEnv: get_attr of what the envs lack (a reward machine task has no epsilon
    `width`) raises AttributeError, which the trainer reads as "none"; the env still steps."""
    cfg = TrainConfig(task=short_task(tmp_path), num_envs=2)
    fns = [lambda i=i: make_env(cfg, i) for i in range(2)]
    ref = gym.vector.SyncVectorEnv(fns, autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
    vec = WorkerVectorEnv(fns, 2)
    try:
        with pytest.raises(AttributeError):
            ref.get_attr("width")
        vec.reset()
        with pytest.raises(AttributeError, match="width"):
            vec.get_attr("width")
        assert not vec.closed
        obs = vec.step(np.zeros((2, 2), dtype=np.float32))[0]
        assert obs.shape == (2, *vec.single_observation_space.shape)
        assert vec.get_attr("base_seed") == ref.get_attr("base_seed")
    finally:
        ref.close()
        vec.close()
