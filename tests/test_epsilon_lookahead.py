"""The epsilon-move's lookahead (`epsilon_lookahead`): a guess that the labels the step ends on
reject at once is not taken; the step is the state's own letter-move instead.

Checked on `F G a` by hand (the guess "a from now on" taken on the step that leaves a), and on
random formulas and random actions against the same product without the lookahead, stepped
beside it with the same actions: the two agree on every step until the other's guess dies on
its own step; there the lookahead's state is the LDBA's letter-move from the state before the
guess; no guess of the lookahead's ever ends in the rejecting sink; and every run it makes is a
run of the LDBA."""

from __future__ import annotations

import random
from typing import Any

import numpy as np
import pytest
from line_env import LineEnv
from oracle import random_formula

from fspo.arena.ldba_wrapper import LDBAProductWrapper
from fspo.config import TrainConfig
from ltl2rm import to_ldba

# a at x in [0.45, 0.55], b at [0.95, 1.05], c at [1.45, 1.55]; steps of 0.1 from x = 0
REGIONS = {"a": (0.45, 0.55), "b": (0.95, 1.05), "c": (1.45, 1.55)}


def product(formula: Any, lookahead: bool, max_steps: int = 60) -> LDBAProductWrapper:
    return LDBAProductWrapper(LineEnv(REGIONS, max_steps=max_steps), to_ldba(formula),
                              lookahead=lookahead)


def step(env: LDBAProductWrapper, move: float, u: float) -> dict:
    _, r, term, trunc, info = env.step(np.array([move, u], np.float32))
    return {**info, "reward": r, "terminated": term, "truncated": trunc}


@pytest.mark.parametrize("lookahead", [False, True])
def test_f_g_a_a_guess_on_the_step_out_of_a(lookahead: bool) -> None:
    env = product("F G a", lookahead)
    ((source, target),) = env.ldba.epsilon
    env.reset(seed=0)
    for _ in range(5):  # into a (x = 0.5 at step 5), no guess
        info = step(env, 1.0, -1.0)
    assert "a" in info["labels"] and info["ldba_state"] == source
    # guess "a from now on" on the step that leaves a (x = 0.6): G a fails on that step
    info = step(env, 1.0, 1.0)
    assert "a" not in info["labels"]
    if not lookahead:  # as before: the guess is taken and the episode ends in the sink
        assert info["epsilon"] and info["violation"] and info["terminated"]
        assert info["ldba_state"] == env.sink
        return
    # the guess is not taken: the step is the letter-move from the state before it
    assert not info["epsilon"] and not info["violation"] and not info["terminated"]
    assert info["ldba_state"] == env.ldba.step(source, frozenset())
    # back into a and guess there, staying: taken, accepting from that step on
    info = step(env, -1.0, -1.0)
    assert info["ldba_state"] == source
    infos = [step(env, 0.0, u) for u in (1.0, -1.0, 1.0)]
    assert [i["epsilon"] for i in infos] == [True, False, False]
    assert [i["ldba_state"] for i in infos] == [target] * 3
    assert [i["accepting_visits"] for i in infos] == [1, 2, 3]
    # leaving a now breaks the guess taken: the lookahead does not undo an earlier move
    info = step(env, 1.0, -1.0)
    assert info["violation"] and info["terminated"] and info["ldba_state"] == env.sink


def test_the_option_reaches_the_arena_and_is_off_by_default() -> None:
    cfg = TrainConfig(task="tasks/patrol.yaml")
    assert cfg.arena_options().epsilon_lookahead is False
    assert cfg.replace(epsilon_lookahead=True).arena_options().epsilon_lookahead is True


def paired_drive(formula: Any, seed: int, steps: int = 80) -> tuple[int, int]:
    """Step the product with and without the lookahead on the same random actions (from the
    same state), checking each step; (steps where the lookahead acted, epsilon-moves taken)."""
    ldba = to_ldba(formula)
    look, plain = product(formula, True, steps), product(formula, False, steps)
    rng = np.random.default_rng(seed)
    look.reset(seed=seed)
    plain.reset(seed=seed)
    q = ldba.initial
    acted = taken = 0
    for _ in range(steps):
        action = rng.uniform(-1.0, 1.0, 1 + plain.width).astype(np.float32)
        plain._q = q  # the same state before the step; the line env moves alike
        plain.env.x, plain.env.t = look.env.x, look.env.t
        _, _, term, trunc, info = look.step(action)
        _, _, _, _, other = plain.step(action)
        labels = info["labels"]
        guessed = plain.epsilon_move(q, action[1:]) if plain.width else None
        letter = ldba.step(q, labels)
        own = look.sink if letter is None else letter
        # the lookahead's guesses never die on their own step
        assert not (info["epsilon"] and info["violation"])
        if other["epsilon"] and other["violation"]:  # the plain guess died: the letter-move
            acted += 1
            assert not info["epsilon"] and info["ldba_state"] == own
        else:  # otherwise the same step
            assert (info["ldba_state"], info["epsilon"]) == (other["ldba_state"],
                                                              other["epsilon"])
        # a run of the LDBA: the move (if any) from q's epsilon-successors, then the letter
        if info["epsilon"]:
            taken += 1
            assert guessed is not None and guessed in ldba.epsilon_successors(q)
            after = ldba.step(guessed, labels)
            assert info["ldba_state"] == (look.sink if after is None else after)
        else:
            assert info["ldba_state"] == own
        q = info["ldba_state"]
        if term or trunc:
            break
    return acted, taken


def test_against_the_product_without_it_on_random_formulas() -> None:
    rng = random.Random(7)
    acted = taken = with_moves = 0
    for i in range(400):
        formula = random_formula(rng, 4)
        if not to_ldba(formula).epsilon:
            continue
        with_moves += 1
        for drive in range(5):
            a, t = paired_drive(formula, 10 * i + drive)
            acted, taken = acted + a, taken + t
    # the draw exercises both branches
    assert with_moves >= 20 and acted >= 50 and taken >= 20
