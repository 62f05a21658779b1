"""Potential-based shaping: F = g Phi(s') - Phi(s) by hand on a line, the telescoping sum
sum_t g^t F_t = g^T Phi(s_T) - Phi(s_0) (Phi = 0 at terminal states) on random episodes and on
case2, and the RM potential V*(q) by hand."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from line_env import LineEnv, two_stage_rm

import fspo  # noqa: F401
from fspo.arena.distance_to_go import EuclideanToGo, progress_targets
from fspo.arena.rm_wrapper import RewardMachineWrapper
from fspo.arena.shaping import Potential, PotentialShaping, rm_values, stages_left
from fspo.arena.spec import Circle
from ltl2rm.automata import RewardConfig, RewardMachine, Status

ROOT = Path(__file__).resolve().parents[1]
CASE2 = str(ROOT / "tasks" / "case2.yaml")
STOP = np.zeros(2, dtype=np.float32)

# on the line: a = [0.45, 0.55] (a circle at 0.5, radius 0.05), b = [0.95, 1.05]
REGIONS = {"a": (0.45, 0.55), "b": (0.95, 1.05)}
AREAS = {"a": Circle(0.5, 0.0, 0.05), "b": Circle(1.0, 0.0, 0.05)}
G, K, SCALE, SW = 0.9, 5.0, 2.0, 20.0
RIGHT = np.ones(1, np.float32)


def shaped_line(gamma: float = G, failure_potential: str = "kept", **env_kw) -> gym.Env:
    rm = two_stage_rm()
    targets = progress_targets(rm, [0, 1, 2])  # the line's letters: {}, {a}, {b}
    potential = Potential(stages_left(rm, SW), EuclideanToGo(targets, AREAS), K, SCALE)
    return PotentialShaping(RewardMachineWrapper(LineEnv(REGIONS, **env_kw), rm), potential, gamma,
                            failure_cashes_in=failure_potential == "zero")


def phi_by_hand(q: int, x: float) -> float:
    """-SW * stages left - K * (distance to the next region) / SCALE; 0 once done."""
    if q == 0:
        return -2 * SW - K * max(0.45 - x, x - 0.55, 0.0) / SCALE
    if q == 1:
        return -SW - K * max(0.95 - x, x - 1.05, 0.0) / SCALE
    return 0.0


def test_shaping_by_hand_on_a_line() -> None:
    """Phi(q0, x) = -40 - 2.5 (0.45 - x), Phi(q1, x) = -20 - 2.5 (0.95 - x), g = 0.9."""
    env = shaped_line()
    _, info = env.reset(seed=0)
    assert info["shaping"] == 0.0
    steps = [env.step(RIGHT) for _ in range(10)]
    f = [i["shaping"] for *_, i in steps]
    # x 0 -> 0.1: 0.9 * -40.875 - (-41.125)
    assert f[0] == pytest.approx(4.3375)
    # x 0.4 -> 0.5, into a (q1): 0.9 * Phi(q1, 0.5) - Phi(q0, 0.4) = 0.9 * -21.125 + 40.125
    assert f[4] == pytest.approx(21.1125)
    # x 0.9 -> 1.0, into b: terminal, Phi = 0, so F = -Phi(q1, 0.9) = 20.125
    assert f[9] == pytest.approx(20.125) and steps[9][2] and steps[9][4]["is_success"]
    # the reward is the RM's plus F; rm_reward stays the RM's
    assert [r for _, r, *_ in steps] == [i["rm_reward"] + i["shaping"] for *_, i in steps]
    assert [i["rm_reward"] for *_, i in steps] == [-1.0] * 4 + [5.0] + [-1.0] * 4 + [10.0]


@pytest.mark.parametrize("failure_potential", ["kept", "zero"])
def test_an_end_short_of_the_goal_cashes_nothing_in(failure_potential: str) -> None:
    """From x = 0.7 to the right, b comes before a: the RM's violation at x = 1.0. From x =
    -4.85 to the left, the env's own end (the wall at -5, a collision say) at x = -5.05. With
    "kept" neither step pays shaping; with "zero" each pays -Phi(q0, x) of the state it left:
    40 + 2.5 (0.9 - 0.55) = 40.875 and 40 + 2.5 (0.45 + 4.95) = 53.5."""
    zero = failure_potential == "zero"
    env = shaped_line(failure_potential=failure_potential, start=0.7)
    env.reset(seed=0)
    steps = [env.step(RIGHT) for _ in range(3)]
    f = [i["shaping"] for *_, i in steps]
    assert f[1] == pytest.approx(G * -40.875 + 40.625)  # x 0.8 -> 0.9, still on the way
    _, r, terminated, _, info = steps[2]
    assert terminated and info["violation"] and not info["is_success"]
    assert f[2] == (pytest.approx(40.875) if zero else 0.0) and r == info["rm_reward"] + f[2]
    env = shaped_line(failure_potential=failure_potential, start=-4.85)
    env.reset(seed=0)
    steps = [env.step(-RIGHT) for _ in range(2)]
    assert steps[1][2] and not steps[1][4]["violation"] and not steps[1][4]["is_success"]
    assert steps[1][4]["shaping"] == (pytest.approx(53.5) if zero else 0.0)


def test_shaping_telescopes_on_random_episodes() -> None:
    """sum_t g^t F_t = g^T Phi(s_T) - Phi(s_0), Phi(s_T) = 0 when the episode terminated,
    Phi(s_T) by hand when it was truncated; both kinds of end occur."""
    rng = np.random.default_rng(0)
    env = shaped_line(max_steps=25)
    ends = set()
    for episode in range(40):
        _, info = env.reset(seed=episode)
        phi0 = phi_by_hand(info["rm_state"], info["position"][0])
        total, t = 0.0, 0
        while True:
            action = rng.uniform(-0.5, 1.0, 1).astype(np.float32)
            _, _, terminated, truncated, info = env.step(action)
            total += G**t * info["shaping"]
            t += 1
            if terminated or truncated:
                break
        end = 0.0 if terminated else phi_by_hand(info["rm_state"], info["position"][0])
        assert total == pytest.approx(G**t * end - phi0, abs=1e-9)
        ends.add("terminated" if terminated else "truncated")
    assert ends == {"terminated", "truncated"}


def test_shaping_needs_the_rm_state() -> None:
    env = PotentialShaping(LineEnv(REGIONS), Potential((0.0,)), 0.9)
    with pytest.raises(ValueError, match="RewardMachineWrapper"):
        env.reset(seed=0)


def teleport_step(env: gym.Env, xy: tuple[float, float]):
    """Put the robot at xy (at rest) and take one standing-still step there."""
    env.unwrapped.world.place_robot(xy[0], xy[1], 0.0)
    return env.step(STOP)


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


# case2 region centres and free points between them (checked free of obstacles by the spec)
B, Y, G_REGION = (4.2, 0.9), (3.9, 4.1), (0.9, 4.1)
FREE = (2.0, 1.6)


def test_case2_shaping_telescopes_to_minus_phi0_on_acceptance() -> None:
    """With Phi = 0 at the terminal state, sum_t gamma^t F_t = -Phi(s_0), Phi(s_0) by hand."""
    gamma, k = 0.95, 10.0
    env = gym.make("fspo/Arena-v0", task=CASE2, shaping="rm+distance", shaping_gamma=gamma,
                   distance_weight=k, distance="euclidean", rm_potential="value")
    env.reset(seed=0)
    v2 = 100.0
    v1 = 20.0 + gamma * v2
    v0 = 20.0 + gamma * v1
    start = (0.7, 0.7)
    d_b = math.hypot(B[0] - start[0], B[1] - start[1]) - 0.35  # to b's circle
    phi0 = v0 - k * d_b / math.hypot(5.0, 5.0)
    total, t, info = discounted_shaping(
        env, [FREE, (2.0, 0.8), B, FREE, Y, (1.5, 3.6), G_REGION], gamma)
    assert info["is_success"] and t == 7
    assert total == pytest.approx(-phi0)
    env.close()


def test_case2_shaping_telescopes_on_truncation(tmp_path: Path) -> None:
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
    env = gym.make("fspo/Arena-v0", task=p, shaping="rm", rm_potential="value",
                   shaping_gamma=gamma, automaton=rm)
    env.reset(seed=0)
    # letters {b, y} never occur in case2 (no overlap), so V*(q0) = 5 + 0.8 * 7
    v = (5 + gamma * 7, 7.0, 0.0)
    assert env.get_wrapper_attr("potential").rm_part == pytest.approx(v)
    total, t, info = discounted_shaping(env, [FREE, B, FREE, FREE], gamma)
    assert t == 4 and not info["is_success"] and info["rm_state"] == 1
    assert total == pytest.approx(gamma**4 * v[1] - v[0])
    env.close()


def test_rm_values_by_hand() -> None:
    """V*(q) on case2 with gamma = 0.9 and letters {}, {b}, {y}, {g} (no regions overlap)."""
    env = gym.make("fspo/Arena-v0", task=CASE2, shaping="rm", rm_potential="value",
                   shaping_gamma=0.9)
    rm: RewardMachine = env.get_wrapper_attr("rm")
    values = env.get_wrapper_attr("potential").rm_part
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


def test_rm_values_rejects_bad_gamma() -> None:
    rm = RewardMachine(atoms=("b",), states=("q0", "q1"), initial=0, delta=((0, 1), (1, 1)),
                       reward=((-1, 1), (0, 0)), status=(Status.OPEN, Status.DONE),
                       distance=(1, 0))
    with pytest.raises(ValueError, match="gamma"):
        rm_values(rm, 1.0)
    assert rm_values(rm, 0.5) == pytest.approx((1.0, 0.0))


def test_stages_left_by_hand() -> None:
    assert stages_left(two_stage_rm(), 20.0) == (-40.0, -20.0, 0.0, 0.0)
