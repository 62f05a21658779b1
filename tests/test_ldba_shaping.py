"""Shaping over the LDBA product (issue 9): the progress toward the next accepting visit and
the potential by hand on a line, the telescoping sum with the rejecting sink and truncation,
the geodesic way on to the next visit in patrol, and what make_arena refuses."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from line_env import LineEnv

import fspo  # noqa: F401
from fspo.arena.distance_to_go import EuclideanToGo, middle
from fspo.arena.geometry import DistanceField
from fspo.arena.ldba_wrapper import LDBAProductWrapper
from fspo.arena.progress import ldba_progress
from fspo.arena.shaping import Potential, PotentialShaping, ldba_stages
from fspo.arena.spec import Circle
from ltl2rm import to_ldba

ROOT = Path(__file__).resolve().parents[1]
PATROL = str(ROOT / "tasks" / "patrol.yaml")

# on the line: a = [0.45, 0.55], b = [0.95, 1.05], h = [1.45, 1.55]
REGIONS = {"a": (0.45, 0.55), "b": (0.95, 1.05), "h": (1.45, 1.55)}
AREAS = {n: Circle((lo + hi) / 2, 0.0, (hi - lo) / 2) for n, (lo, hi) in REGIONS.items()}
LINE_SETS = (frozenset(), frozenset({"a"}), frozenset({"b"}), frozenset({"h"}))
G, K, SCALE, SW = 0.9, 5.0, 2.0, 20.0
FORMULA = "G F a & G F b & G !h"


def states(ldba):
    """(q0, q1, q2) by meaning: the initial state, the one after a (a seen, b to go), the
    accepting one (a round done)."""
    q0 = ldba.initial
    q1 = ldba.step(q0, {"a"})
    (q2,) = ldba.accepting
    return q0, q1, q2


def test_progress_toward_the_next_visit_by_hand() -> None:
    ldba = to_ldba(FORMULA)
    q0, q1, q2 = states(ldba)
    p = ldba_progress(ldba, LINE_SETS, ["a", "b", "h"])
    sink = len(ldba.states)
    # moves to the next visit: a then b from q0 and from q2 (a round), b from q1
    assert [p.stages[q] for q in (q0, q1, q2, sink)] == [2, 1, 2, None]
    assert p.targets[q0] == (frozenset({"a"}),) and p.after[q0] == (q1,)
    assert p.targets[q1] == (frozenset({"b"}),) and p.after[q1] == (None,)  # b is the visit
    assert p.targets[q2] == (frozenset({"a"}),) and p.after[q2] == (q1,)
    assert p.avoid[q0] == p.avoid[q1] == p.avoid[q2] == ("h",) and p.targets[sink] == ()
    assert p.accepting == {q2} and p.achievable
    assert ldba_stages(p, SW) == tuple(
        {q0: -2 * SW, q1: -SW, q2: 0.0, sink: -3 * SW}[q] for q in range(sink + 1))


def test_an_epsilon_successor_s_legs_count_for_its_source() -> None:
    """F G a: the state 'a seen' is as close as G a, by its epsilon-move (0 moves): its leg
    into a starts with that move, and it is a visit."""
    ldba = to_ldba("F G a")
    ((source, target),) = ldba.epsilon
    p = ldba_progress(ldba, LINE_SETS[:2], ["a"])
    assert p.stages[ldba.initial] == 2 and p.stages[source] == 1 and p.stages[target] == 1
    assert p.targets[source] == (frozenset({"a"}),) and p.via[source] == (target,)
    assert p.after[source] == (None,) and p.targets[target] == (frozenset({"a"}),)
    assert p.accepting == {target}


def shaped_line(failure_potential: str = "kept", **env_kw) -> gym.Env:
    ldba = to_ldba(FORMULA)
    p = ldba_progress(ldba, LINE_SETS, ["a", "b", "h"])
    potential = Potential(ldba_stages(p, SW), EuclideanToGo(p.targets, AREAS), K, SCALE,
                          zero_at=p.accepting)
    env = LDBAProductWrapper(LineEnv(REGIONS, **env_kw), ldba)
    return PotentialShaping(env, potential, G, state_key="ldba_state", goal_ends=False,
                            failure_cashes_in=failure_potential == "zero")


def phi_by_hand(ldba, q: int, x: float) -> float:
    """-SW * moves to the next visit - K * (distance to the next region) / SCALE; 0 in the
    accepting state; q0 and q2 head for a, q1 for b."""
    q0, q1, q2 = states(ldba)
    if q == q2:
        return 0.0
    if q == q1:
        return -SW - K * max(0.95 - x, x - 1.05, 0.0) / SCALE
    assert q == q0
    return -2 * SW - K * max(0.45 - x, x - 0.55, 0.0) / SCALE


def test_ldba_shaping_by_hand_on_a_line() -> None:
    env = shaped_line()
    ldba = env.get_wrapper_attr("ldba")
    _, info = env.reset(seed=0)
    assert info["shaping"] == 0.0
    steps = [env.step(np.ones(1, np.float32)) for _ in range(11)]
    f = [i["shaping"] for *_, i in steps]
    # x 0 -> 0.1 in q0: 0.9 * (-40 - 2.5 * 0.35) - (-40 - 2.5 * 0.45)
    assert f[0] == pytest.approx(0.9 * -40.875 + 41.125)
    # x 0.4 -> 0.5, into a (q1): 0.9 * Phi(q1, 0.5) - Phi(q0, 0.4) = 0.9 * -21.125 + 40.125
    assert f[4] == pytest.approx(0.9 * -21.125 + 40.125)
    # x 0.9 -> 1.0, into b: the accepting visit, Phi = 0 there: F = -Phi(q1, 0.9) = 20.125,
    # whatever discount the learner puts on that step
    assert steps[9][4]["accepting"] and f[9] == pytest.approx(20.125)
    # x 1.0 -> 1.1, out of b: back to q0 (a round to go), the drop to a whole round's
    assert f[10] == pytest.approx(0.9 * (-40 - 2.5 * 0.55))
    assert [r for _, r, *_ in steps] == [i["rm_reward"] + i["shaping"] for *_, i in steps]
    assert [phi_by_hand(ldba, i["ldba_state"], i["position"][0]) for *_, i in steps[:3]] == [
        pytest.approx(-40 - 2.5 * x) for x in (0.35, 0.25, 0.15)]


@pytest.mark.parametrize("failure_potential", ["kept", "zero"])
def test_the_step_into_the_sink_cashes_nothing_in(failure_potential: str) -> None:
    """From x = 1.3 to the right, h at x = 1.5 sends q0 to the rejecting sink: with "kept"
    that step pays no shaping; with "zero" it paid -Phi(q0, 1.4) = 40 + 2.5 (1.4 - 0.55) =
    42.125, more than any step toward a earns (about 4 to 6 here)."""
    env = shaped_line(failure_potential=failure_potential, start=1.3)
    env.reset(seed=0)
    first = env.step(np.ones(1, np.float32))
    assert first[4]["shaping"] == pytest.approx(G * -42.125 + 41.875)
    _, r, terminated, _, info = env.step(np.ones(1, np.float32))
    assert terminated and info["violation"] and r == info["rm_reward"] + info["shaping"]
    assert info["shaping"] == (pytest.approx(42.125) if failure_potential == "zero" else 0.0)


def test_ldba_shaping_telescopes_on_random_episodes() -> None:
    """sum_t g^t F_t = g^T Phi(s_T) - Phi(s_0) where the time limit ended the episode (Phi by
    hand), and g^(T-1) Phi(s_(T-1)) - Phi(s_0) where the rejecting sink (h) did, its step
    paying nothing; both ends and visits occur."""
    rng = np.random.default_rng(0)
    env = shaped_line(max_steps=30)
    ldba = env.get_wrapper_attr("ldba")
    ends, visits = set(), 0
    for episode in range(60):
        env.unwrapped.start = float(rng.uniform(0.0, 1.4))
        _, info = env.reset(seed=episode)
        phi0 = phi_by_hand(ldba, info["ldba_state"], info["position"][0])
        total, t = 0.0, 0
        while True:
            action = rng.uniform(-0.6, 1.0, 1).astype(np.float32)
            _, _, terminated, truncated, step_info = env.step(action)
            total += G**t * step_info["shaping"]
            t += 1
            if terminated or truncated:
                break
            info = step_info
        # the sink: the sum stops at the state the last step left
        end, n = (info, t - 1) if terminated else (step_info, t)
        expected = G**n * phi_by_hand(ldba, end["ldba_state"], end["position"][0])
        assert total == pytest.approx(expected - phi0)
        ends.add("sink" if terminated else "limit")
        visits += step_info["accepting_visits"]
    assert ends == {"sink", "limit"} and visits > 0


def test_patrol_s_geodesic_way_on_ends_at_the_next_visit() -> None:
    """to_go(q0, x) = the way to a + the way on from a's middle to b, where the visit ends it;
    to_go(q1, x) = the way to b; the accepting state heads for a again."""
    env = gym.make("fspo/Arena-v0", task=PATROL)
    to_go = env.get_wrapper_attr("to_go")
    ldba = env.get_wrapper_attr("ldba")
    q0, q1, q2 = states(ldba)
    base = env.unwrapped
    areas = {r.name: r.area for r in base.task.regions}
    field = {n: DistanceField(base.geometry, areas[n], base.task.cost, halo_weight=4.0)
             for n in ("a", "b")}
    on_from_a = field["b"](*middle(base.geometry, [areas["a"]]))
    for x, y in ((2.5, 0.6), (0.6, 3.5), (4.4, 3.5)):
        assert to_go(q0, x, y) == pytest.approx(field["a"](x, y) + on_from_a)
        assert to_go(q1, x, y) == pytest.approx(field["b"](x, y))
        assert to_go(q2, x, y) == pytest.approx(to_go(q0, x, y))
    env.close()


def test_make_arena_refuses_the_value_potential_for_an_ldba_task() -> None:
    with pytest.raises(ValueError, match="rm_potential 'value' is for reward-machine tasks"):
        gym.make("fspo/Arena-v0", task=PATROL, rm_potential="value")
