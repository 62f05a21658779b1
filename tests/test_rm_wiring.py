"""Reward-machine wiring: scripted drives through case2, violations, resets, shaping."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import fspo  # noqa: F401
from fspo.arena.wrappers import rm_values
from ltl2rm.automata import RewardConfig, RewardMachine, Status

ROOT = Path(__file__).resolve().parents[1]
CASE2 = str(ROOT / "tasks" / "case2.yaml")
STOP = np.zeros(2, dtype=np.float32)

# case2 region centres and free points between them (checked free of obstacles by the spec)
B, Y, G = (4.2, 0.9), (3.9, 4.1), (0.9, 4.1)
FREE = (2.0, 1.6)


def teleport_step(env: gym.Env, xy: tuple[float, float]):
    """Put the robot at xy (at rest) and take one standing-still step there."""
    env.unwrapped.world.place_robot(xy[0], xy[1], 0.0)
    return env.step(STOP)


def drive(env: gym.Env, points) -> list[tuple[float, bool, dict]]:
    out = []
    for xy in points:
        _, r, term, trunc, info = teleport_step(env, xy)
        out.append((r, term, info))
        if term or trunc:
            break
    return out


def test_case2_in_order_reaches_acceptance() -> None:
    env = gym.make("fspo/Arena-v0", task=CASE2)
    env.reset(seed=0)
    steps = drive(env, [FREE, B, FREE, Y, FREE, G])
    rewards = [r for r, _, _ in steps]
    # r0 = -1 without progress, r1 = r2 = 20, r3 = 100 (Sec. IV-A)
    assert rewards == [-1.0, 20.0, -1.0, 20.0, -1.0, 100.0]
    assert [t for _, t, _ in steps] == [False] * 5 + [True]
    last = steps[-1][2]
    assert last["is_success"] and not last["violation"]
    assert [s[2]["labels"] for s in steps] == [frozenset(), {"b"}, frozenset(), {"y"},
                                               frozenset(), {"g"}]
    # rm_reward is the raw RM reward (no shaping here, so equal to the reward)
    assert [s[2]["rm_reward"] for s in steps] == rewards
    env.close()


@pytest.mark.parametrize("order", [[Y], [B, G], [G]])
def test_case2_wrong_order_violates(order) -> None:
    env = gym.make("fspo/Arena-v0", task=CASE2)
    env.reset(seed=0)
    steps = drive(env, [FREE, *order])
    r, term, info = steps[-1]
    assert term and info["violation"] and not info["is_success"]
    # the default violation reward: r0 * max_steps = -1 * 500
    assert r == -500.0
    env.close()


def test_reset_resets_the_rm_state() -> None:
    env = gym.make("fspo/Arena-v0", task=CASE2)
    obs0, info0 = env.reset(seed=0)
    drive(env, [B])
    info = teleport_step(env, FREE)[4]
    assert info["rm_state"] != info0["rm_state"]
    obs, info = env.reset(seed=0)
    assert info["rm_state"] == info0["rm_state"] and np.array_equal(obs, obs0)
    # after the reset, b pays r1 again
    assert teleport_step(env, B)[1] == 20.0
    env.close()


def test_rm_values_by_hand() -> None:
    """V*(q) on case2 with gamma = 0.9 and letters {}, {b}, {y}, {g} (no regions overlap)."""
    env = gym.make("fspo/Arena-v0", task=CASE2, shaping="rm", gamma=0.9)
    w = env.unwrapped  # noqa: F841
    rm: RewardMachine = env.get_wrapper_attr("rm")
    values = env.get_wrapper_attr("values")
    q0 = rm.initial
    q1 = rm.step(q0, {"b"})[0]
    q2 = rm.step(q1, {"y"})[0]
    v2 = 100.0  # take g now; waiting costs -1 + 0.9 * 100 < 100
    v1 = 20.0 + 0.9 * v2
    v0 = 20.0 + 0.9 * v1
    assert values[q2] == pytest.approx(v2)
    assert values[q1] == pytest.approx(v1)
    assert values[q0] == pytest.approx(v0)
    assert values[rm.step(q0, {"y"})[0]] == 0.0  # the violation sink is terminal
    env.close()


def test_realisable_letters_respect_overlaps() -> None:
    """Delivery's water and food overlap (a kitchen counter): {water, food} is realisable,
    {books, water} is not."""
    env = gym.make("fspo/Arena-v0", task=str(ROOT / "tasks" / "delivery.yaml"))
    sets = env.unwrapped.geometry.realisable_letters()
    assert frozenset({"water", "food"}) in sets and frozenset({"water"}) in sets
    assert frozenset({"books", "water"}) not in sets and frozenset() in sets
    env.close()


def discounted_shaping(env: gym.Env, points, gamma: float) -> tuple[float, int, dict]:
    total, t, info = 0.0, 0, {}
    for xy in points:
        _, r, term, trunc, info = teleport_step(env, xy)
        assert r == pytest.approx(info["rm_reward"] + info["shaping"])
        total += gamma**t * info["shaping"]
        t += 1
        if term or trunc:
            break
    return total, t, info


def test_shaping_telescopes_to_minus_phi0_on_acceptance() -> None:
    """With Phi = 0 at the terminal state, sum_t gamma^t F_t = -Phi(s_0), Phi(s_0) by hand."""
    gamma, k = 0.95, 10.0
    env = gym.make("fspo/Arena-v0", task=CASE2, shaping="rm+distance", gamma=gamma,
                   distance_weight=k, distance="euclidean")
    env.reset(seed=0)
    v2 = 100.0
    v1 = 20.0 + gamma * v2
    v0 = 20.0 + gamma * v1
    start = (0.7, 0.7)
    d_b = math.hypot(B[0] - start[0], B[1] - start[1]) - 0.35  # to b's circle
    phi0 = v0 - k * d_b / math.hypot(5.0, 5.0)
    total, t, info = discounted_shaping(env, [FREE, (2.0, 0.8), B, FREE, Y, (1.5, 3.6), G], gamma)
    assert info["is_success"] and t == 7
    assert total == pytest.approx(-phi0)
    env.close()


def test_shaping_telescopes_on_truncation(tmp_path: Path) -> None:
    """Truncated episode: sum_t gamma^t F_t = gamma^T Phi(s_T) - Phi(s_0), with a hand-built RM
    (independent of ltl2rm): q0 --b--> q1 --y--> q2 (done), rewards 5 and 7, else -1."""
    text = (ROOT / "tasks" / "case2.yaml").read_text().replace("max_steps: 500", "max_steps: 4")
    p = tmp_path / "short.yaml"
    p.write_text(text)
    atoms = ("b", "y")  # letters: 0 = {}, 1 = {b}, 2 = {y}, 3 = {b, y}
    rm = RewardMachine(
        atoms=atoms,
        states=("q0", "q1", "q2"),
        initial=0,
        delta=((0, 1, 0, 1), (1, 1, 2, 2), (2, 2, 2, 2)),
        reward=((-1, 5, -1, 5), (-1, -1, 7, 7), (0, 0, 0, 0)),
        status=(Status.OPEN, Status.OPEN, Status.DONE),
        distance=(2, 1, 0),
        config=RewardConfig(),
    )
    gamma = 0.8
    env = gym.make("fspo/Arena-v0", task=p, shaping="rm", gamma=gamma, rm=rm)
    env.reset(seed=0)
    # letters {b, y} never occur in case2 (no overlap), so V*(q0) = 5 + 0.8 * 7
    v = (5 + gamma * 7, 7.0, 0.0)
    assert env.get_wrapper_attr("values") == pytest.approx(v)
    total, t, info = discounted_shaping(env, [FREE, B, FREE, FREE], gamma)
    assert t == 4 and not info["is_success"] and info["rm_state"] == 1
    assert total == pytest.approx(gamma**4 * v[1] - v[0])
    env.close()


def test_rm_values_rejects_bad_gamma() -> None:
    rm = RewardMachine(atoms=("b",), states=("q0", "q1"), initial=0, delta=((0, 1), (1, 1)),
                       reward=((-1, 1), (0, 0)), status=(Status.OPEN, Status.DONE),
                       distance=(1, 0))
    with pytest.raises(ValueError, match="gamma"):
        rm_values(rm, 1.0)
    assert rm_values(rm, 0.5) == pytest.approx((1.0, 0.0))
