"""An LDBA task's automaton cut to its arena (`dead_states_sink`, on by default): the states from
which no label set of the arena leads to an accepting cycle become the rejecting sink.

Checked three ways: `LDBA.without` on a hand-made automaton; the cut against the LTL semantics
(tests/oracle.py) on every lasso word over the letters of an arena whose regions never overlap;
and in the arena env, where the move that dooms an episode is no longer offered (dac-18's
pattern), a step into a dead state ends the episode as a violation (`G(a -> F(b & c))`), and a
task without dead states is stepped exactly as with the option off."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import satisfies
from strategies import formulas
from test_ldba_step import product_accepts

import fspo  # noqa: F401 - registers fspo/Arena-v0
from fspo.arena.progress import dead_states, ldba_progress
from fspo.arena.spec import load_task
from fspo.config import TrainConfig
from ltl2rm import LDBA, parse, to_ldba
from ltl2rm.automata import AutomatonError, Edge

NONE: frozenset[str] = frozenset()
A, B, C = frozenset({"a"}), frozenset({"b"}), frozenset({"c"})
APART = (NONE, A, B, C)  # the letters of an arena whose regions a, b, c never overlap


def test_without_drops_the_states_edges_and_moves_and_keeps_the_indices() -> None:
    # i --a--> j (accepting, loops on a); i --eps--> k (accepting, loops on !a); i loops on !a
    ldba = LDBA(atoms=("a",), states=("i", "j", "k"), initial=0,
                edges=(Edge(0, 0, 0b01), Edge(0, 1, 0b10), Edge(1, 1, 0b10), Edge(2, 2, 0b01)),
                epsilon=((0, 2),), accepting=frozenset({1, 2}),
                accepting_component=frozenset({1, 2}))
    cut = ldba.without({2})
    assert cut.states == ldba.states and cut.initial == 0
    assert cut.epsilon == () and cut.epsilon_successors(0) == frozenset()
    assert cut.accepting == frozenset({1}) and cut.step(2, NONE) is None
    assert (cut.step(0, A), cut.step(1, A), cut.step(1, NONE)) == (1, 1, None)
    assert ldba.epsilon_successors(0) == frozenset({2})  # the original is untouched
    with pytest.raises(AutomatonError, match="initial state"):
        ldba.without({0})


def _cut(ldba: LDBA) -> LDBA:
    dead = dead_states(ldba_progress(ldba, APART, ["a", "b", "c"]))
    return ldba.without(dead) if dead else ldba


def test_the_dac_18_pattern_loses_the_guess_that_dooms_it() -> None:
    """`G((a & !b & F b) -> (c U b)) & G F a`: guessed at the start, "the implication's
    premise never holds again" needs a with b or c at each later a, which these letters never
    give; guessed inside a, "b never comes" visits at every step in a. So the start's move goes,
    the other stays."""
    ldba = to_ldba("G((a & !b & F b) -> (c U b)) & G F a")
    cut = _cut(ldba)
    assert ldba.epsilon_successors(ldba.initial) and not cut.epsilon_successors(cut.initial)
    inside = cut.step(cut.initial, A)
    assert inside is not None and cut.epsilon_successors(inside)
    (e,) = cut.epsilon_successors(inside)
    assert cut.step(e, A) in cut.accepting and cut.step(cut.step(e, A), A) in cut.accepting
    # both accept a in, out, in, ... as the formula does
    assert product_accepts(cut, (), (A, NONE)) and satisfies(parse(
        "G((a & !b & F b) -> (c U b)) & G F a"), (), (A, NONE))


# a random formula alone has no dead state over these letters (none in 200 draws: the LDBA
# construction already removes the states dead over every letter); joined with one of these,
# which ask for two regions at once, 78 of 200 draws have one
TWO_AT_ONCE = ("G F (a & b)", "F G (b & c)", "G(a -> F(b & c))", "F(a & c)",
               "G F a & G(b -> X(a & c))")


@settings(max_examples=200, deadline=None)
@given(st.data())
def test_the_cut_accepts_exactly_the_formula_s_models_over_the_arena_s_letters(data) -> None:
    g = data.draw(formulas(("a", "b", "c"), max_leaves=5))
    op, other = data.draw(st.sampled_from("|&")), data.draw(st.sampled_from(TWO_AT_ONCE))
    f = parse(f"({g}) {op} ({other})")
    letter = st.sampled_from(APART)
    prefix = tuple(data.draw(st.lists(letter, max_size=3)))
    loop = tuple(data.draw(st.lists(letter, min_size=1, max_size=3)))
    ldba = to_ldba(f)
    progress = ldba_progress(ldba, APART, ["a", "b", "c"])
    if not progress.achievable:  # no model over these letters: the loader's error, no cut
        assert not satisfies(f, prefix, loop), (str(f), prefix, loop)
        return
    assert product_accepts(_cut(ldba), prefix, loop) == satisfies(f, prefix, loop), (
        str(f), prefix, loop)


def _task(formula: str, start: tuple[float, float]) -> object:
    return load_task({
        "name": "dead",
        "arena": {"size": [4.0, 2.0]},
        "robot": {"radius": 0.15, "start": {"position": list(start)}},
        "regions": {"a": {"shape": "circle", "center": [0.7, 1.0], "radius": 0.4},
                    "b": {"shape": "circle", "center": [2.0, 1.0], "radius": 0.3},
                    "c": {"shape": "circle", "center": [3.3, 1.0], "radius": 0.3}},
        "task": {"formula": formula},
        "cost": {"d_safe": 0.2},
        "episode": {"max_steps": 50},
    })


def _first_steps(task: object, action: list[float], on: bool, n: int = 3) -> list[dict]:
    env = gym.make("fspo/Arena-v0", task=task, dead_states_sink=on)
    env.reset(seed=0)
    out = []
    for _ in range(n):
        *_, term, trunc, info = env.step(np.array(action, np.float32))
        out.append({**info, "terminated": term})
        if term or trunc:
            break
    env.close()
    return out


def test_in_the_env_the_doomed_guess_is_not_offered() -> None:
    task = _task("G((a & !b & F b) -> (c U b)) & G F a", (2.6, 1.6))  # outside every region
    off = _first_steps(task, [0.0, 0.0, 1.0], on=False)  # the epsilon entry at its maximum
    on = _first_steps(task, [0.0, 0.0, 1.0], on=True)
    assert off[0]["epsilon"] and not on[0]["epsilon"]
    assert on[0]["ldba_state"] == to_ldba(task.task.formula).initial


def test_in_the_env_a_step_into_a_dead_state_ends_the_episode_as_a_violation() -> None:
    """`G(a -> F(b & c))` with b and c apart: a, once entered, can never be answered."""
    task = _task("G(a -> F(b & c))", (0.7, 1.0))  # the robot starts in a
    off = _first_steps(task, [0.0, 0.0], on=False)
    on = _first_steps(task, [0.0, 0.0], on=True)
    assert len(on) == 1 and on[0]["violation"] and on[0]["terminated"]
    assert not on[0]["is_success"]
    assert len(off) == 3 and not any(i["violation"] or i["terminated"] or i["accepting"]
                                     for i in off)


def test_a_task_without_dead_states_steps_as_with_the_option_off() -> None:
    task = _task("F G a | F G b", (2.6, 1.6))
    runs = []
    for on in (True, False):
        env = gym.make("fspo/Arena-v0", task=task, dead_states_sink=on)
        rng = np.random.default_rng(3)  # the same actions, as wide as the env's
        actions = rng.uniform(-1, 1, size=(40, env.action_space.shape[0])).astype(np.float32)
        obs, _ = env.reset(seed=0)
        seen = [obs]
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            seen.append(np.append(obs, [r, info["ldba_state"], info["epsilon"]]))
            if term or trunc:
                break
        runs.append(seen)
        env.close()
    assert len(runs[0]) == len(runs[1]) and all(
        np.array_equal(x, y) for x, y in zip(*runs, strict=True))


def test_the_config_carries_the_option_to_the_env() -> None:
    assert TrainConfig(task="tasks/patrol.yaml").arena_options().dead_states_sink is True
    off = TrainConfig(task="tasks/patrol.yaml", dead_states_sink=False)
    assert off.arena_options().dead_states_sink is False
