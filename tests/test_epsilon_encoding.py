"""How the action chooses among an LDBA state's epsilon-successors (`epsilon_encoding`).

"argmax": one entry per successor (as many as the most any state has), the largest of the
state's entries taken if it is > 0. "share": one entry whose (0, 1] is cut in one share per
successor. Checked: the action's width per encoding; argmax's decoding by hand; where no
state has two successors the two encodings are the same env, step for step; a uniformly
random policy's move rates (3/4 of the steps in a state with two successors, each successor
half of those; hand-computed from the uniform entries); and why argmax is there: a policy
that means the first successor and draws its entry with noise gets the second one under
share, and never under argmax."""

from __future__ import annotations

import numpy as np
import pytest
from line_env import LineEnv

from fspo.arena.ldba_wrapper import LDBAProductWrapper
from fspo.config import TrainConfig
from ltl2rm import to_ldba

REGIONS = {"a": (0.45, 0.55), "b": (0.95, 1.05), "h": (1.45, 1.55)}
TWO = "(F G a | F G b) & G !h"  # a state with two guesses: stay in a, or in b


def product(formula: str, encoding: str, max_steps: int = 60) -> LDBAProductWrapper:
    return LDBAProductWrapper(LineEnv(REGIONS, max_steps=max_steps), to_ldba(formula),
                              encoding=encoding)


def two_successor_state(env: LDBAProductWrapper) -> tuple[int, int, int]:
    ldba = env.ldba
    (q,) = [q for q in range(len(ldba.states)) if len(ldba.epsilon_successors(q)) == 2][:1]
    e0, e1 = sorted(ldba.epsilon_successors(q))
    return q, e0, e1


def test_the_width_of_the_action() -> None:
    assert product("G F a", "argmax").action_space.shape == (1,)  # no epsilon-moves
    assert product("F G a", "argmax").action_space.shape == (2,)  # one successor at most
    assert product("F G a", "share").action_space.shape == (2,)
    env = product(TWO, "argmax")
    assert env.width == 2 and env.action_space.shape == (3,)
    assert env.action_space.low[-2:].tolist() == [-1.0, -1.0]
    assert product(TWO, "share").action_space.shape == (2,)


def test_argmax_decodes_the_largest_positive_entry() -> None:
    env = product(TWO, "argmax")
    q, e0, e1 = two_successor_state(env)
    cases = {(-1.0, -1.0): None, (0.0, 0.0): None, (0.2, -1.0): e0, (0.2, 0.3): e1,
             (0.9, 0.3): e0, (-0.5, 0.01): e1, (float("nan"), 1.0): None, (7.0, 1.0): e0,
             (1.0, 1.0): e0}  # a tie (both clipped to 1) goes to the first
    assert {u: env.epsilon_move(q, u) for u in cases} == cases
    # a state with one successor reads only the first entry
    (one,) = [p for p in range(len(env.ldba.states))
              if len(env.ldba.epsilon_successors(p)) == 1][:1] or [None]
    if one is not None:
        (e,) = env.ldba.epsilon_successors(one)
        assert env.epsilon_move(one, (0.5, -1.0)) == e
        assert env.epsilon_move(one, (-0.5, 1.0)) is None


def test_with_one_successor_at_most_the_encodings_are_the_same_env() -> None:
    rng = np.random.default_rng(3)
    share, argmax = product("F G a & G !h", "share"), product("F G a & G !h", "argmax")
    for episode in range(20):
        o1, _ = share.reset(seed=episode)
        o2, _ = argmax.reset(seed=episode)
        while True:
            action = rng.uniform(-1.0, 1.0, 2).astype(np.float32)
            action[0] = rng.uniform(-0.2, 1.0)
            o1, r1, t1, u1, i1 = share.step(action)
            o2, r2, t2, u2, i2 = argmax.step(action)
            assert o1.tolist() == o2.tolist() and (r1, t1, u1) == (r2, t2, u2)
            assert (i1["ldba_state"], i1["epsilon"]) == (i2["ldba_state"], i2["epsilon"])
            if t1 or u1:
                break


@pytest.mark.parametrize("encoding", ["argmax", "share"])
def test_a_uniform_policys_moves_in_a_state_with_two_successors(encoding: str) -> None:
    """Uniform entries in [-1, 1]: argmax moves unless both are <= 0 (3/4), each successor on
    half of the moves; share moves on u > 0 (1/2), each successor on half of those."""
    env = product(TWO, encoding)
    q, e0, e1 = two_successor_state(env)
    rng = np.random.default_rng(0)
    counts = {None: 0, e0: 0, e1: 0}
    for _ in range(4000):
        counts[env.epsilon_move(q, rng.uniform(-1.0, 1.0, env.width))] += 1
    moved = (counts[e0] + counts[e1]) / 4000
    assert moved == pytest.approx(0.75 if encoding == "argmax" else 0.5, abs=0.03)
    assert counts[e0] / (counts[e0] + counts[e1]) == pytest.approx(0.5, abs=0.04)


def test_a_noisy_choice_of_the_first_successor() -> None:
    """A Gaussian policy meaning e0, with std 0.3 on each entry: under share its mean sits in
    e0's share's middle (0.25) and the neighbouring share, or no move, is drawn with
    probability 2 Phi(-0.25 / 0.3) = 0.40; under argmax, means +0.9 and -0.9 draw e0 unless
    u0 <= 0 or u1 > u0: under 0.02 (Phi(-3) + Phi(-1.8 / (0.3 sqrt 2)) = 0.0013 + 0.0000)."""
    rng = np.random.default_rng(1)
    share, argmax = product(TWO, "share"), product(TWO, "argmax")
    q, e0, _ = two_successor_state(share)
    n = 5000
    miss_share = sum(share.epsilon_move(q, 0.25 + 0.3 * rng.standard_normal()) != e0
                     for _ in range(n)) / n
    miss_argmax = sum(argmax.epsilon_move(q, np.array([0.9, -0.9]) + 0.3 * rng.standard_normal(2))
                      != e0 for _ in range(n)) / n
    assert miss_share == pytest.approx(0.40, abs=0.03)
    assert miss_argmax < 0.02


def test_the_option_reaches_the_arena_and_argmax_is_the_default() -> None:
    cfg = TrainConfig(task="tasks/patrol.yaml")
    assert cfg.epsilon_encoding == "argmax" == cfg.arena_options().epsilon_encoding
    assert cfg.replace(epsilon_encoding="share").arena_options().epsilon_encoding == "share"
    with pytest.raises(ValueError, match="encoding 'x'"):
        product(TWO, "x")
