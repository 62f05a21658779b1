"""The scripted planner through either automaton (issue 9) on a small open arena: it takes an
LDBA's epsilon-move where the move pays (F G a: once inside a) by the action's last entry,
stays where the current labels keep it accepting (G F a), and, keeping going after a reward
machine's goal, stops rather than risk the safety part; the shipped tasks' runs are in
tests/test_feasibility.py."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym

import fspo  # noqa: F401
from fspo.arena.plan import TaskPlanner

# a on the left, h (a hazard) below the way back; the robot starts on the right
ARENA = """\
arena: {size: [4.0, 2.0]}
robot: {radius: 0.15, start: {position: [3.5, 1.0]}}
regions:
  a: {shape: circle, center: [0.6, 1.0], radius: 0.25, color: blue}
  h: {shape: circle, center: [2.0, 0.35], radius: 0.2, color: red}
task:
  formula: "FORMULA"
episode: {max_steps: 120EPISODE}
"""


def run(tmp_path: Path, formula: str, episode: str = "") -> list[dict]:
    p = tmp_path / "task.yaml"
    p.write_text(ARENA.replace("FORMULA", formula).replace("EPISODE", episode), "utf-8")
    env = gym.make("fspo/Arena-v0", task=str(p))
    _, info = env.reset(seed=0)
    planner = TaskPlanner(env)
    infos = []
    while True:
        action = planner.action(info)
        assert env.action_space.contains(action)
        _, _, term, trunc, info = env.step(action)
        infos.append({**info, "action": action, "done": term or trunc, "terminated": term})
        if term or trunc:
            break
    env.close()
    return infos


def test_the_planner_jumps_into_g_a_inside_a_and_stays(tmp_path: Path) -> None:
    """F G a: one epsilon-move, taken at a step in a; from then on every step is accepting and
    the episode runs to the time limit without leaving a (the sink would end it)."""
    infos = run(tmp_path, "F G a")
    jumps = [t for t, i in enumerate(infos) if i["epsilon"]]
    assert len(jumps) == 1
    j = jumps[0]
    assert "a" in infos[j]["labels"] and infos[j]["action"][-1] > 0
    assert all(i["action"][-1] <= 0 for t, i in enumerate(infos) if t != j)
    assert all(i["accepting"] and "a" in i["labels"] for i in infos[j:])
    assert len(infos) == 120 and not infos[-1]["terminated"] and not infos[-1]["violation"]
    assert infos[-1]["accepting_visits"] == 120 - j and infos[-1]["is_success"]


def test_the_planner_stays_in_a_for_g_f_a(tmp_path: Path) -> None:
    infos = run(tmp_path, "G F a & G !h")
    first = next(t for t, i in enumerate(infos) if i["accepting"])
    assert all(i["accepting"] for i in infos[first:])  # it stops inside a: a visit per step
    assert infos[-1]["accepting_visits"] == len(infos) - first and not infos[-1]["violation"]
    assert "action" in infos[-1] and infos[-1]["action"].tolist() == [0.0, 0.0]


def test_keeping_going_the_planner_stops_once_the_goal_is_reached(tmp_path: Path) -> None:
    infos = run(tmp_path, "F a & G !h", ", after_success: continue")
    reached = next(t for t, i in enumerate(infos) if i["is_success"])
    assert len(infos) == 120 and not infos[-1]["terminated"]
    assert all(i["is_success"] and not i["violation"] for i in infos[reached:])
    assert infos[-1]["action"].tolist() == [0.0, 0.0]


def test_with_nothing_to_do_the_planner_leaves_the_halo_before_it_stops(tmp_path: Path) -> None:
    """`G !h` asks nothing but to stay out of h, to the time limit. Started 0.30 m (body
    surface) from the bottom wall, standing there costs 50 / (1 + e^(10 (0.30 - 0.2))) = 13.4
    a step, 1,609 over the 120 steps. The planner goes to the cheapest place to stay (toward
    the middle, 0.85 m from both long walls: 0.08 a step) and stops there."""
    import math

    standing = 120 * 50 / (1 + math.exp(10 * (0.30 - 0.2)))
    p = tmp_path / "task.yaml"
    p.write_text(ARENA.replace("FORMULA", "G !h").replace("EPISODE", "")
                 .replace("[3.5, 1.0]", "[3.5, 0.45]"), "utf-8")
    env = gym.make("fspo/Arena-v0", task=str(p))
    _, info = env.reset(seed=0)
    planner = TaskPlanner(env)
    infos = []
    for _ in range(200):
        _, _, term, trunc, info = env.step(planner.action(info))
        infos.append(info)
        if term or trunc:
            break
    env.close()
    assert len(infos) == 120 and all(i["is_success"] for i in infos)
    assert sum(i["cost"] for i in infos) < 0.2 * standing
    assert infos[-1]["cost"] < 0.5  # 0.5 a step: more than 0.47 m from every wall
    x, y = infos[-1]["position"][:2]
    assert abs(x - infos[-2]["position"][0]) < 1e-3 and abs(y - infos[-2]["position"][1]) < 1e-3


def test_on_a_tie_the_route_chooses_the_guess_not_the_entry_rule(tmp_path: Path) -> None:
    """`G((a & !b & F b) -> (!c U b)) & G F a` (Dwyer et al.'s "after Q until R" precedence
    pattern, again and again: bench/patterns.py dac-03-r). Its LDBA offers at the start a guess
    whose next visit is as many moves away as the start's own (a, then b; against a, then a
    with the guess "b never comes", made inside a). The entry rule took it on that tie, and
    then every visit needed a trip to b. Now a tie is left to the route, which stays in a with
    the other guess: a visit a step once inside."""
    p = tmp_path / "task.yaml"
    p.write_text(ARENA.replace("FORMULA", "G((a & !b & F b) -> (!c U b)) & G F a")
                 .replace("EPISODE", "").replace(
                     "regions:\n", "regions:\n  b: {shape: circle, center: [2.0, 1.65], "
                     "radius: 0.2, color: green}\n  c: {shape: circle, center: [3.5, 1.7], "
                     "radius: 0.2, color: yellow}\n"), "utf-8")
    env = gym.make("fspo/Arena-v0", task=str(p))
    _, info = env.reset(seed=0)
    planner = TaskPlanner(env)
    infos = []
    for _ in range(120):
        action = planner.action(info)
        _, _, term, trunc, info = env.step(action)
        infos.append({**info, "action": action})
        if term or trunc:
            break
    env.close()
    assert infos[0]["action"][-1] <= 0.0  # no guess at the start
    inside = next(t for t, i in enumerate(infos) if "a" in i["labels"])
    assert not any("b" in i["labels"] for i in infos)
    assert infos[-1]["accepting_visits"] >= len(infos) - inside - 2
    assert all(i["accepting"] for i in infos[inside + 2:])


# `F a xor X a` is `F a & X !a` (X a implies F a, so the xor's other side, G !a & X a, is
# empty): a visit is a step in a whose next step leaves it. Its LDBA guesses by epsilon-moves:
# out of a, that a comes later and is left (q1 -> q3, whose successor must read !a next);
# in a, that a ends now (q2 -> q4, whose successor must read !a next)
XOR = "G F(F a xor X a)"


def xor_planner(tmp_path: Path) -> tuple[TaskPlanner, gym.Env]:
    p = tmp_path / "task.yaml"
    p.write_text(ARENA.replace("FORMULA", XOR).replace("EPISODE", ""), "utf-8")
    env = gym.make("fspo/Arena-v0", task=str(p))
    env.reset(seed=0)
    return TaskPlanner(env), env


def test_the_route_may_take_an_epsilon_move_the_executor_would_not(tmp_path: Path) -> None:
    """From the start, out of a, the only visits lie past an epsilon-move: q1's own legs never
    reach the accepting part. The executor's rule on entry (`Guesses.at_entry`) skips q1 -> q3
    (q3 is 3 stages from a visit, q1's legs 2), and before the product search had epsilon
    edges it found no route (PlanError). Now the route takes the move on a cell out of a,
    where q3 lives."""
    from fspo.arena.plan import plan_route

    planner, env = xor_planner(tmp_path)
    ldba = planner._automaton
    out = ldba.step(ldba.initial, frozenset())  # q1
    (guess,) = ldba.epsilon_successors(out)  # q3
    assert ldba.step(guess, frozenset({"a"})) is None and ldba.step(guess, frozenset()) is not None
    assert planner.guesses.at_entry(out, frozenset()) is None
    start = (3.5, 1.0)
    route = plan_route(planner.terrain, planner.moves, out, start)
    geometry = env.unwrapped.geometry
    env.close()
    assert route is not None and len(route.jumps) == 1
    (j,) = route.jumps
    before = route.waypoints[j - 1] if j else planner.terrain.centre(
        planner.terrain.cell_of(*start))
    assert route.waypoints[j] == before  # the move changes the state, not the cell
    assert route.states[j] == guess and all(s == out for s in route.states[:j])
    assert "a" not in geometry.labels(*route.waypoints[j])
    assert route.states[-1] == -1 and "a" not in geometry.labels(*route.waypoints[-1])
    assert any("a" in geometry.labels(*w) for w in route.waypoints[j:])  # in a, then out


def test_a_planned_epsilon_move_waits_for_a_step_its_successor_survives(
        tmp_path: Path) -> None:
    """The wrapper steps the successor on the labels where the step ends, so the planner takes
    a planned move (here q2 -> q4, a ends now, planned at a's edge) once the robot is within
    JUMP_NEAR of where it was planned and its next position, guessed from the last step, is
    out of a (a's edge at x = 0.85 by hand: centre 0.6, radius 0.25)."""
    planner, env = xor_planner(tmp_path)
    env.close()
    ldba = planner._automaton
    inside = ldba.step(ldba.initial, frozenset({"a"}))
    (guess,) = ldba.epsilon_successors(inside)
    g = planner.guesses
    g.expect(guess, (0.825, 1.0))
    g.last = (0.70, 1.0)
    assert g.due((0.74, 1.0, 0.0)) is None  # 0.16 m away: not near yet
    g.last = (0.76, 1.0)
    assert g.due((0.80, 1.0, 0.0)) is None  # near, but next at 0.84: in a
    g.last = (0.80, 1.0)
    assert g.due((0.83, 1.0, 0.0)) == guess  # next at 0.86: out of a
    g.last = (0.95, 1.0)
    assert g.due((0.97, 1.0, 0.0)) == guess  # past it: still due (0.145 m)


def test_the_planner_follows_a_route_through_an_epsilon_move(tmp_path: Path) -> None:
    """The whole episode: one epsilon-move (q1 -> q3, out of a), then visits by entering and
    leaving a, and no step into the rejecting sink (a wrong guess would end the run there).
    Before the product search had epsilon edges, the planner raised PlanError at the start."""
    infos = run(tmp_path, XOR)
    assert not any(i["violation"] for i in infos) and len(infos) == 120
    jumps = [t for t, i in enumerate(infos) if i["epsilon"]]
    assert len(jumps) == 1 and "a" not in infos[jumps[0]]["labels"]
    visits = [t for t, i in enumerate(infos) if i["accepting"]]
    assert visits and visits[0] > jumps[0]
    # the language asks a to end again and again: the robot leaves a more than once (the
    # accepting part's visits lag those steps by its own bookkeeping, so they do not pair)
    leaves = sum("a" in infos[t - 1]["labels"] and "a" not in infos[t]["labels"]
                 for t in range(1, len(infos)))
    assert leaves >= 2
    assert infos[-1]["accepting_visits"] >= 2 and infos[-1]["is_success"]


def test_of_two_epsilon_moves_the_planner_takes_the_nearer(tmp_path: Path) -> None:
    """`G F(a R (a U h))` (the fuzz's `G F((true R a) R (a U h))`): staying in h satisfies it
    (a U h holds at every step there). Entering h, the LDBA offers two guesses: q2 (a and h
    together come later: never, here, where a and h lie apart) and q3 (h goes on: accepting,
    a visit at every step in h). The planner used to take the first offered that was no
    farther than q's own moves (q2, so it found no route); it takes the nearer, q3, and
    stays in h, a visit per step to the time limit."""
    infos = run(tmp_path, "G F(a R (a U h))")
    assert len(infos) == 120 and not any(i["violation"] for i in infos)
    jumps = [t for t, i in enumerate(infos) if i["epsilon"]]
    assert len(jumps) == 1 and "h" in infos[jumps[0]]["labels"]
    j = jumps[0]
    assert all(i["accepting"] and "h" in i["labels"] for i in infos[j:])
    assert infos[-1]["accepting_visits"] == 120 - j
