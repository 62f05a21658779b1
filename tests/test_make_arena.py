"""`make_arena` / `fspo/Arena-v0`: the env a user makes is the learner's env, options by name
(an unknown one is one error naming them all), the wrapper stack, errors from inside it."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import fspo  # registers fspo/Arena-v0
import fspo.arena.make
from fspo.arena.env import ArenaEnv
from fspo.arena.guide import GuideObservation
from fspo.arena.options import OPTION_NAMES
from fspo.arena.rm_wrapper import RewardMachineWrapper
from fspo.arena.shaping import PotentialShaping
from fspo.config import TrainConfig

ROOT = Path(__file__).resolve().parents[1]
CASE2 = str(ROOT / "tasks" / "case2.yaml")


def chain(env: gym.Env) -> list[type]:
    out = []
    while isinstance(env, gym.Wrapper):
        out.append(type(env))
        env = env.env
    return out


def rollout(env: gym.Env, steps: int = 40) -> list[tuple]:
    obs, _ = env.reset(seed=3)
    rng = np.random.default_rng(3)
    out = [tuple(obs.tolist())]
    for _ in range(steps):
        obs, r, te, tr, _ = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        out.append((tuple(obs.tolist()), r, te, tr))
    return out


def test_the_registered_env_is_the_learner_s_env() -> None:
    """Same spaces, same stack, same observations and (shaped) rewards as the env built from
    the training config's defaults, and as the trainer's own make_env."""
    from fspo.envs import make_env

    plain = gym.make("fspo/Arena-v0", task=CASE2)
    learner = gym.make("fspo/Arena-v0", task=CASE2, **TrainConfig().arena_options().to_dict())
    trainer = make_env(TrainConfig(task=CASE2), 0)
    assert plain.observation_space == learner.observation_space == trainer.observation_space
    assert chain(plain)[-3:] == [
        GuideObservation, PotentialShaping, RewardMachineWrapper]
    assert rollout(plain) == rollout(learner)
    for env in (plain, learner, trainer):
        env.close()


def test_guide_false_drops_the_three_guide_entries() -> None:
    with_guide = gym.make("fspo/Arena-v0", task=CASE2)
    without = gym.make("fspo/Arena-v0", task=CASE2, guide=False)
    n = with_guide.observation_space.shape[0]
    assert without.observation_space.shape == (n - 3,)
    obs, _ = with_guide.reset(seed=0)
    obs2, _ = without.reset(seed=0)
    assert obs[:-3].tolist() == obs2.tolist()  # the arena's entries and the one-hot, unchanged
    assert GuideObservation not in chain(without)
    with_guide.close()
    without.close()


def test_shaping_none_is_the_reward_machine_alone() -> None:
    env = gym.make("fspo/Arena-v0", task=CASE2, shaping="none", guide=False)
    assert PotentialShaping not in chain(env) and RewardMachineWrapper in chain(env)
    env.reset(seed=0)
    _, r, *_, info = env.step(np.zeros(2, np.float32))
    assert r == info["rm_reward"] == -1.0 and "shaping" not in info
    env.close()


def test_an_unknown_option_names_the_valid_ones() -> None:
    with pytest.raises(ValueError) as err:
        gym.make("fspo/Arena-v0", task=CASE2, shaping_gama=0.9)
    msg = str(err.value)
    assert "unknown option 'shaping_gama'" in msg and "did you mean 'shaping_gamma'" in msg
    assert all(name in msg for name in OPTION_NAMES)


def test_a_bad_value_names_the_option() -> None:
    with pytest.raises(ValueError, match=r"^fspo/Arena-v0: distance 'manhattan' is not one of"):
        gym.make("fspo/Arena-v0", task=CASE2, distance="manhattan")
    # a wrong type is caught by name too, not deep inside a wrapper
    with pytest.raises(ValueError, match=r"^fspo/Arena-v0: stage_weight must be a number"):
        gym.make("fspo/Arena-v0", task=CASE2, stage_weight="20")
    with pytest.raises(ValueError, match=r"^fspo/Arena-v0: shaping must be a string, got 3$"):
        gym.make("fspo/Arena-v0", task=CASE2, shaping=3)


def test_a_type_error_inside_a_wrapper_surfaces_as_itself(monkeypatch) -> None:
    """The defect of issue 8: make_arena reported any TypeError from the wrapper's constructor
    as an unknown keyword. Now it is the wrapper's own error, and the arena is closed."""
    closed = []

    class Broken(RewardMachineWrapper):
        def __init__(self, env, rm, **keywords) -> None:
            raise TypeError("broken inside the wrapper")

    monkeypatch.setattr(fspo.arena.make, "RewardMachineWrapper", Broken)
    close = ArenaEnv.close
    monkeypatch.setattr(ArenaEnv, "close", lambda self: (closed.append(self), close(self)))
    with pytest.raises(TypeError) as err:
        fspo.arena.make.make_arena(CASE2)  # gymnasium.make would append its own words
    assert str(err.value) == "broken inside the wrapper"
    assert len(closed) == 1


def into_the_hazard(task: str, **options) -> tuple[float, float, dict]:
    """Stand at (1.5, 1.5) beside reach_avoid's hazard h ([1.7, 3.3]^2), then at its centre:
    (Phi of the state left, by the env's own potential; F of the step into h; its info)."""
    env = gym.make("fspo/Arena-v0", task=task, **options)
    env.reset(seed=0)
    potential = env.get_wrapper_attr("potential")
    key = env.get_wrapper_attr("state_key")
    stop = np.zeros(2, np.float32)
    env.unwrapped.world.place_robot(1.5, 1.5, 0.0)
    *_, info = env.step(stop)
    phi = potential(info[key], info.get("position"))
    env.unwrapped.world.place_robot(2.5, 2.5, 0.0)
    _, _, terminated, _, info = env.step(stop)
    env.close()
    assert terminated and info["violation"]
    return phi, info["shaping"], info


@pytest.mark.parametrize("formula", ["F(a & F(b & F c)) & G !h", "G F a & G F b & G !h"])
def test_auto_keeps_the_potential_on_an_ldba_and_zeroes_it_on_a_reward_machine(
        tmp_path: Path, formula: str) -> None:
    """The same arena and hazard: the reward machine's violation pays -Phi(s) under auto
    (zero), the LDBA's sink pays nothing (kept); each rule asked for by name holds on both."""
    text = (ROOT / "tasks" / "reach_avoid.yaml").read_text("utf-8")
    task = tmp_path / "task.yaml"
    task.write_text(text.replace('formula: "F(a & F(b & F c)) & G !h"', f'formula: "{formula}"'),
                    "utf-8")
    ldba = formula.startswith("G F")
    phi, f, info = into_the_hazard(str(task))
    assert ("ldba_state" in info) == ldba and phi < -20.0
    assert f == (0.0 if ldba else pytest.approx(-phi))
    assert into_the_hazard(str(task), failure_potential="kept")[1] == 0.0
    phi, f, _ = into_the_hazard(str(task), failure_potential="zero")
    assert f == pytest.approx(-phi)
