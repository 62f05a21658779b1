"""The LDBA product wrapper alone (issue 9), on a labelled line: LDBA states, accepting steps
and visit counts along scripted drives for G F a, G F a & G F b and F G a (which needs an
epsilon-move), the epsilon entry of the action, the rejecting sink, rewards, the satisfied
verdict and reset. The expected flags are worked out from the formulas' meaning, not read off
the automaton."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from line_env import LineEnv

from fspo.arena.ldba_wrapper import LDBAProductWrapper
from ltl2rm import to_ldba

# a at x in [0.45, 0.55], b at [0.95, 1.05], h at [1.45, 1.55]; steps of 0.1 from x = 0:
# driving right reaches a at step 5, b at step 10, h at step 15
REGIONS = {"a": (0.45, 0.55), "b": (0.95, 1.05), "h": (1.45, 1.55)}
R, L, S = 1.0, -1.0, 0.0  # right, left, stay


def product(formula: str, **kw) -> LDBAProductWrapper:
    return LDBAProductWrapper(LineEnv(REGIONS, max_steps=kw.pop("max_steps", 60)),
                              to_ldba(formula), **kw)


def drive(env: gym.Env, moves, epsilon=None) -> list[dict]:
    """Step with `moves` (and, where the product has the entry, the epsilon entries); the
    infos, up to the episode's end."""
    infos = []
    for t, m in enumerate(moves):
        action = [m] if epsilon is None else [m, epsilon[t]]
        _, r, term, trunc, info = env.step(np.array(action, np.float32))
        infos.append({**info, "reward": r, "terminated": term, "truncated": trunc})
        if term or trunc:
            break
    return infos


def visits_of_gfa_gfb(labels_seq) -> list[bool]:
    """G F a & G F b is accepting where b holds and a has held since the last accepting step
    (the same step included): each round that saw both."""
    seen_a, out = False, []
    for labels in labels_seq:
        seen_a = seen_a or "a" in labels
        out.append(seen_a and "b" in labels)
        if out[-1]:
            seen_a = False
    return out


def test_g_f_a_accepts_at_every_step_in_a() -> None:
    env = product("G F a")
    ldba = env.ldba
    (acc,) = ldba.accepting
    assert env.action_space.shape == (1,)  # deterministic: no epsilon entry
    obs, info = env.reset(seed=0)
    assert obs.tolist() == [0.0] + [float(q == ldba.initial) for q in range(3)]
    assert (info["ldba_state"], info["accepting"], info["accepting_visits"]) == (
        ldba.initial, False, 0)
    infos = drive(env, [R] * 5 + [S, S] + [R] * 3 + [L] * 3 + [S])  # into a, stay, out, back
    in_a = ["a" in i["labels"] for i in infos]
    assert in_a == [False] * 4 + [True] * 3 + [False] * 5 + [True, True]
    assert [i["accepting"] for i in infos] == in_a
    assert [i["ldba_state"] == acc for i in infos] == in_a
    assert [i["accepting_visits"] for i in infos] == [0] * 4 + [1, 2, 3] + [3] * 5 + [4, 5]
    assert [i["reward"] for i in infos] == [float(x) for x in in_a]
    assert [i["rm_reward"] for i in infos] == [i["reward"] for i in infos]
    # satisfied from the second visit (satisfied_after = 2, the default); never terminated
    assert [i["is_success"] for i in infos] == [False] * 5 + [True] * 9
    assert not any(i["terminated"] or i["epsilon"] or i["violation"] for i in infos)


def test_g_f_a_and_g_f_b_accepts_once_per_round() -> None:
    env = product("G F a & G F b", accepting_reward=2.5, satisfied_after=3)
    # rounds a -> b and back, b twice without a between (no visit the second time)
    moves = [R] * 10 + [L] * 5 + [R] * 5 + [L] * 2 + [R] * 2 + [L] * 10
    infos = drive(env, moves)
    expected = visits_of_gfa_gfb([i["labels"] for i in infos])
    assert sum(expected) == 2 and expected[9] and expected[19]  # b at steps 10 and 20
    assert [i["accepting"] for i in infos] == expected
    assert [i["reward"] for i in infos] == [2.5 * x for x in expected]
    assert infos[-1]["accepting_visits"] == 2 and not infos[-1]["is_success"]  # 2 < 3
    # the accepting state is the one the product is in at those steps, and only there
    assert {i["ldba_state"] for i, x in zip(infos, expected, strict=True) if x} == set(
        env.ldba.accepting)


def test_f_g_a_needs_its_epsilon_move_and_the_action_entry_takes_it() -> None:
    env = product("F G a")
    ldba = env.ldba
    ((source, target),) = ldba.epsilon
    assert env.action_space.shape == (2,) and env.action_space.low[-1] == -1.0
    env.reset(seed=0)
    # into a with the entry at -1 (no move): the run stays in the initial component,
    # never accepting, however long it stays in a
    infos = drive(env, [R] * 5 + [S] * 5, epsilon=[-1.0] * 10)
    assert [i["ldba_state"] == source for i in infos] == [False] * 4 + [True] * 6
    assert not any(i["accepting"] or i["epsilon"] for i in infos)
    # 0 is no move either (u <= 0); then u > 0 takes it: accepting from that step on
    infos = drive(env, [S, S, S, S], epsilon=[0.0, 0.3, -1.0, 1.0])
    assert [i["epsilon"] for i in infos] == [False, True, False, False]
    assert [i["ldba_state"] for i in infos] == [source, target, target, target]
    assert [i["accepting"] for i in infos] == [False, True, True, True]
    assert [i["accepting_visits"] for i in infos] == [0, 1, 2, 3]
    # leaving a after the jump: the guess G a failed, the rejecting sink ends the episode
    infos = drive(env, [R, R], epsilon=[-1.0, -1.0])
    last = infos[-1]
    assert len(infos) == 1 and last["terminated"] and not last["truncated"]
    assert last["violation"] and not last["is_success"] and last["ldba_state"] == env.sink
    assert last["reward"] == 0.0 and last["accepting_visits"] == 3  # violation reward 0


def test_an_offered_move_is_taken_only_where_q_has_one() -> None:
    """u > 0 in the initial state (no epsilon-move there) changes nothing."""
    env = product("F G a")
    env.reset(seed=0)
    infos = drive(env, [R] * 3, epsilon=[1.0] * 3)
    assert [i["epsilon"] for i in infos] == [False] * 3
    assert all(i["ldba_state"] == env.ldba.initial for i in infos)


def test_several_epsilon_successors_split_the_positive_half() -> None:
    """The share encoding. F G a | G F b: the state after a & b has two epsilon-successors
    e0 < e1; u in (0, 1/2) takes e0, [1/2, 1] e1, u <= 0 none."""
    env = product("F G a | G F b", encoding="share")
    ldba = env.ldba
    multi = [q for q in range(len(ldba.states)) if len(ldba.epsilon_successors(q)) == 2]
    assert multi, "the construction's LDBA for this formula has such a state"
    q = multi[0]
    e0, e1 = sorted(ldba.epsilon_successors(q))
    assert [env.epsilon_move(q, u) for u in (-1.0, 0.0, 1e-6, 0.49, 0.5, 0.99, 1.0, 7.0)] == [
        None, None, e0, e0, e1, e1, e1, e1]
    assert env.epsilon_move(q, float("nan")) is None


@pytest.mark.parametrize("encoding", ["share", "argmax"])
def test_the_planners_epsilon_entries_are_decoded_to_the_successor_it_chose(encoding) -> None:
    """A round trip: `epsilon_entries` (the scripted planner's side) through `epsilon_move`
    gives back each successor of every state, and no move for None."""
    for formula in ("F G a | G F b", "F G a", "(F G a | F G b) & G !h"):
        env = product(formula, encoding=encoding)
        for q in range(len(env.ldba.states)):
            assert env.epsilon_move(q, env.epsilon_entries(q, None)) is None
            for e in env.ldba.epsilon_successors(q):
                assert env.epsilon_move(q, env.epsilon_entries(q, e)) == e, (formula, q, e)


def test_the_violation_reward_and_the_sink_of_a_deterministic_ldba() -> None:
    env = product("G F a & G !h", violation_reward=-7.0)
    env.reset(seed=0)
    infos = drive(env, [R] * 20)
    last = infos[-1]
    assert len(infos) == 15 and "h" in last["labels"]  # h at step 15
    assert last["terminated"] and last["violation"] and last["reward"] == -7.0
    assert infos[-2]["is_success"] is False  # one visit only (a at step 5), 1 < 2
    assert last["ldba_state"] == env.sink and env.observation_space.contains(
        np.concatenate(([1.5], np.eye(len(env.ldba.states) + 1)[env.sink])).astype(np.float32))


def test_reset_restarts_the_automaton_and_the_count() -> None:
    env = product("G F a")
    env.reset(seed=0)
    drive(env, [R] * 6)
    _, info = env.reset(seed=0)
    assert info["ldba_state"] == env.ldba.initial and info["accepting_visits"] == 0
    assert drive(env, [R] * 5)[-1]["accepting_visits"] == 1


def test_the_time_limit_truncates_and_keeps_the_verdict() -> None:
    env = product("G F a", max_steps=8)
    env.reset(seed=0)
    infos = drive(env, [R] * 5 + [S] * 10)
    assert len(infos) == 8 and infos[-1]["truncated"] and not infos[-1]["terminated"]
    assert infos[-1]["is_success"] and infos[-1]["accepting_visits"] == 4


def test_a_random_policy_uses_the_epsilon_entry_about_half_the_time_it_is_offered() -> None:
    """Uniform actions: u > 0 with probability 1/2, so of the steps that start in the
    epsilon-move's source about half take it; no other step ever does."""
    env = product("F G a", max_steps=40)
    env.action_space.seed(0)
    ((source, _),) = env.ldba.epsilon
    offered = taken = 0
    rng = np.random.default_rng(0)
    for episode in range(300):
        _, info = env.reset(seed=episode)
        env.unwrapped.x = 0.5  # start inside a: the move is offered at once
        q = env.ldba.initial
        while True:
            action = env.action_space.sample()
            action[0] = rng.uniform(-0.3, 0.3)  # stay near a
            _, _, term, trunc, info = env.step(action)
            if q == source:
                offered += 1
                taken += info["epsilon"]
            else:
                assert not info["epsilon"]
            q = info["ldba_state"]
            if term or trunc:
                break
    assert offered > 200
    assert taken / offered == pytest.approx(0.5, abs=0.1)


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="satisfied_after must be >= 1"):
        product("G F a", satisfied_after=0)


def test_a_letter_move_into_the_accepting_component_needs_no_epsilon_entry() -> None:
    """G !a | F(a & (!h W b)): after a and then b (steps 5 and 10, driving right) the formula
    holds whatever follows. The LDBA goes there by a letter-move from its initial component
    into `true` (the waiting state {true} and its jump are skipped): the product follows that
    move with no epsilon choice, and every step after is accepting."""
    env = product("G !a | F(a & (!h W b))")
    ldba = env.ldba
    (true,) = [q for q in ldba.accepting_component if ldba.states[q] == "true"]
    assert any(e.target == true and e.source not in ldba.accepting_component
               for e in ldba.edges)
    env.reset(seed=0)
    infos = drive(env, [R] * 12, epsilon=[-1.0] * 12)  # never take an epsilon-move
    assert [i["ldba_state"] == true for i in infos] == [False] * 9 + [True] * 3
    assert [i["accepting"] for i in infos] == [False] * 9 + [True] * 3
    assert not any(i["epsilon"] or i["violation"] for i in infos)
