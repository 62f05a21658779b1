"""`fspo check` (issue 10): each verdict on an arena built to get it, the figures against an
independent recomputation, and the command's exit statuses (0 feasible, 1 infeasible, 2 error)
and pictures."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cli.main import main
from fspo.arena.check import check_task, nearest_surface
from fspo.arena.geometry import clearance
from fspo.arena.model import cost_of_distance
from fspo.arena.spec import load_task

# an open arena, a on the right: the straight way runs 0.55 m (at the start) to 0.85 m from
# the walls, where c(d) falls from 1.5 to 0.07 per step
OPEN = """\
arena: {size: [4.0, 2.0]}
robot: {radius: 0.15, start: {position: [0.7, 1.0], heading: 0.0}}
regions:
  a: {shape: circle, center: [3.3, 1.0], radius: 0.3, color: blue}
task: {formula: "F a"}
cost: {d_safe: 0.2, limit: LIMIT}
episode: {max_steps: 300}
"""


def task(tmp_path: Path, text: str, name: str = "task.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text, "utf-8")
    return p


def check(tmp_path: Path, text: str):
    return check_task(load_task(task(tmp_path, text)))


def test_a_feasible_limit_and_its_figures_recomputed_from_the_trail(tmp_path: Path) -> None:
    c = check(tmp_path, OPEN.replace("LIMIT", "1000"))
    r = c.rollout
    assert c.feasible and r.success and r.unsafe_steps == 0 and r.collisions == 0
    assert c.verdict == f"feasible (cheapest route found costs {r.cost:.0f}, limit 1000)"
    spec = c.spec
    # the episode cost is the paper's c(d) at each step's position, d from the body surface
    costs = [cost_of_distance(clearance(spec.obstacles, spec.arena, x, y) - 0.15, spec.cost)
             for x, y in r.trail[1:]]
    assert r.steps == len(costs) and r.cost == pytest.approx(sum(costs), rel=1e-9)
    assert r.min_clearance == pytest.approx(
        min(clearance(spec.obstacles, spec.arena, x, y) for x, y in r.trail[1:]) - 0.15)
    # 2.3 m from the start to a's edge at ~0.04 m per step
    assert 50 <= r.steps <= 80 and 0.07 * r.steps < r.cost < 1.5 * r.steps
    assert len(c.tried) == 1  # feasible at the default price: nothing else tried


def test_a_limit_below_the_cheapest_route_names_it_and_the_fix(tmp_path: Path) -> None:
    feasible = check(tmp_path, OPEN.replace("LIMIT", "1000")).cost
    c = check(tmp_path, OPEN.replace("LIMIT", "5"))
    assert not c.feasible and len(c.tried) == 3  # the other prices tried too
    m = re.fullmatch(r"cost limit below the cheapest route found \((\d+) > 5\): raise "
                     r"cost.limit or widen the passages near (.+)", c.verdict)
    assert m, c.verdict
    assert int(m[1]) == round(c.cost) and c.cost <= feasible + 1e-9
    assert "wall" in m[2]  # the only surfaces there are


def test_a_region_closed_in_is_unreachable_from_the_start(tmp_path: Path) -> None:
    text = OPEN.replace("LIMIT", "1000").replace("regions:", """obstacles:
  - {name: w1, shape: box, center: [2.6, 1.0], size: [0.2, 2.0]}
regions:""")
    c = check(tmp_path, text)
    assert not c.feasible and c.rollout.steps == 0
    assert c.verdict.startswith("region a unreachable from the start")


def test_a_start_inside_the_halo(tmp_path: Path) -> None:
    text = OPEN.replace("LIMIT", "1000").replace("[0.7, 1.0]", "[0.3, 1.0]")
    c = check(tmp_path, text)
    assert not c.feasible
    # 0.3 - 0.15 = 0.15 m from the left wall, 0.05 inside d_safe 0.2
    assert c.verdict.startswith("start inside the d_safe halo: the robot starts 0.15 m from the "
                                "left wall (d_safe 0.2)")


def test_a_passage_narrower_than_the_halo(tmp_path: Path) -> None:
    """A wall across the arena with a 0.44 m gap: the robot passes 0.07 m from its sides, so
    every route found has unsafe steps."""
    text = OPEN.replace("LIMIT", "100000").replace("regions:", """obstacles:
  - {name: low, shape: box, center: [2.0, 0.39], size: [0.2, 0.78]}
  - {name: high, shape: box, center: [2.0, 1.61], size: [0.2, 0.78]}
regions:""")
    c = check(tmp_path, text)
    assert not c.feasible and c.rollout.success and c.rollout.unsafe_steps > 0
    assert 0 < c.rollout.min_clearance < 0.2
    assert c.verdict.startswith("no route found keeps out of the d_safe halo")
    assert "low" in c.verdict or "high" in c.verdict


def test_a_forbidden_region_across_the_way(tmp_path: Path) -> None:
    text = OPEN.replace("LIMIT", "1000").replace('"F a"', '"F a & G !h"').replace(
        "regions:", "regions:\n  h: {shape: rect, center: [2.0, 1.0], size: [0.3, 2.0], "
                    "color: red}")
    c = check(tmp_path, text)
    assert not c.feasible
    assert c.verdict.startswith("no route reaches the goal without entering a region the "
                                "formula forbids on the way (h)")


@pytest.mark.parametrize(("formula", "step"), [("a", 1), ("X a", 2), ("X X a & G F a", 3),
                                               ("(G a) R (X a)", 2)])
def test_a_formula_violated_before_the_robot_leaves_its_start(tmp_path: Path, formula,
                                                              step) -> None:
    """The robot starts outside a, 2.6 m from it: each formula asks for a at the first steps
    (found by a fuzz of random formulas over generated arenas, which the check had told to move
    regions apart). The verdict says the start cannot give it, and the step: where the
    planner finds no route (it plans in the automaton's product), the step at which staying
    put is violated (X X a: the third letter), else the step the drive was violated at;
    an LDBA task (G F a) the same."""
    c = check(tmp_path, OPEN.replace("LIMIT", "1000").replace('"F a"', f'"{formula}"'))
    assert not c.feasible
    assert c.verdict.startswith(f"the formula is violated at step {step} while the robot is "
                                "still outside every region, as it started")
    assert "put them under F" in c.verdict


def test_an_ldba_task_counts_visits_and_the_cost_of_the_whole_episode(tmp_path: Path) -> None:
    """G F a & G F b, a and b 2.2 m apart: a round is ~110 steps, so 300 steps make two visits
    (the first needs a then b) and 200 steps fewer than satisfied_after = 3."""
    text = OPEN.replace("LIMIT", "100000").replace('"F a"', '"G F a & G F b"').replace(
        "regions:", "regions:\n  b: {shape: circle, center: [1.1, 1.0], radius: 0.3, "
                    "color: green}").replace("[0.7, 1.0]", "[2.2, 1.0]")
    c = check(tmp_path, text)
    r = c.rollout
    assert r.visits is not None and r.steps == 300 and c.feasible and 2 <= r.visits <= 3
    lines = "\n".join(c.lines())
    assert "LDBA" in lines and "accepting visits" in lines and "over the whole episode" in lines
    c = check(tmp_path, text.replace("max_steps: 300", "max_steps: 200").replace(
        'formula: "G F a & G F b"', 'formula: "G F a & G F b", satisfied_after: 3'))
    assert not c.feasible and c.verdict.startswith(
        f"the planner made {c.rollout.visits} accepting visits in 200 steps, fewer than "
        "task.satisfied_after = 3")


def test_an_ldba_task_names_the_states_its_arena_cuts_off(tmp_path: Path) -> None:
    """`G(a -> F(a & b)) & G F b` with a and b apart: a, once entered, can never be answered,
    so the state after a is cut (the planner keeps out of a and visits b)."""
    text = OPEN.replace("LIMIT", "100000").replace('"F a"', '"G(a -> F(a & b)) & G F b"').replace(
        "regions:", "regions:\n  b: {shape: circle, center: [1.1, 1.0], radius: 0.3, "
                    "color: green}").replace("[0.7, 1.0]", "[2.2, 1.0]")
    c = check(tmp_path, text)
    from ltl2rm import to_ldba

    ldba = to_ldba("G(a -> F(a & b)) & G F b")
    after_a = {ldba.step(q, {"a"}) for q in range(len(ldba.states))} - {None}
    assert c.cut and set(c.cut) == after_a, (c.cut, after_a)
    assert f"  cut to the arena: {', '.join(f'q{q}' for q in c.cut)} (" in c.lines()[1]
    assert c.feasible and not c.rollout.violation
    assert not check(tmp_path, text.replace("G(a -> F(a & b)) & G F b", "G F a & G F b")).cut


def test_nearest_surface_names_walls_and_obstacles(tmp_path: Path) -> None:
    spec = load_task(task(tmp_path, OPEN.replace("LIMIT", "1").replace("regions:", """obstacles:
  - {name: post, shape: cylinder, center: [2.0, 1.0], radius: 0.2}
regions:""")))
    assert nearest_surface(spec, 0.4, 1.0) == ("the left wall", pytest.approx(0.25))
    assert nearest_surface(spec, 2.0, 0.3) == ("the bottom wall", pytest.approx(0.15))
    assert nearest_surface(spec, 2.5, 1.0) == ("post", pytest.approx(0.15))


def test_the_command_exits_0_1_2_and_draws_the_route(tmp_path: Path, capsys) -> None:
    good = task(tmp_path, OPEN.replace("LIMIT", "1000"), "good.yaml")
    png, gif = tmp_path / "r.png", tmp_path / "r.gif"
    assert main(["check", str(good), "--png", str(png), "--gif", str(gif)]) == 0
    out = capsys.readouterr().out
    assert "verdict: feasible" in out and "episode cost" in out and "unsafe steps" in out
    assert png.read_bytes()[:4] == b"\x89PNG" and gif.read_bytes()[:3] == b"GIF"
    assert main(["check", str(task(tmp_path, OPEN.replace("LIMIT", "5"), "low.yaml"))]) == 1
    assert "verdict: cost limit below" in capsys.readouterr().out
    broken = task(tmp_path, OPEN.replace("LIMIT", "1000").replace("radius: 0.3", "radius: -1"),
                  "bad.yaml")
    assert main(["check", str(broken)]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml:4" in err and "Traceback" not in err
    assert main(["check", str(tmp_path / "none.yaml")]) == 2
    assert "no such task file" in capsys.readouterr().err
    assert main(["check", str(good), "--png", str(tmp_path / "r.jpg")]) == 2
    assert "--png writes a PNG file" in capsys.readouterr().err


def test_the_crowded_case2_of_the_issue_is_infeasible_and_says_where(tmp_path: Path) -> None:
    """Issue 10's crowded variant of case2 (ten obstacles, d_safe 0.25), on which the default
    run ended 0 % complete and the old planner pushed against an obstacle for 600 steps: the
    planner completes it without a collision, and the verdict is that no route keeps out of
    the halo, naming the passages."""
    text = (Path(__file__).resolve().parents[1] / "tasks" / "case2.yaml").read_text()
    text = text.replace("d_safe: 0.2\n", "d_safe: 0.25\n").replace("\nregions:", """
  - {name: o7, shape: cylinder, center: [1.6, 1.2], radius: 0.25}
  - {name: o8, shape: cylinder, center: [3.6, 1.6], radius: 0.25}
  - {name: o9, shape: box, center: [3.5, 3.3], size: [0.5, 0.3]}
  - {name: o10, shape: cylinder, center: [1.7, 3.6], radius: 0.25}

regions:""")
    c = check(tmp_path, text)
    r = c.rollout
    assert len(c.spec.obstacles) == 10 and r.success and r.collisions == 0
    assert not c.feasible and r.unsafe_steps > 0 and r.cost > c.spec.cost.limit
    assert c.verdict.startswith("no route found keeps out of the d_safe halo")
    assert any(name in c.verdict for name in ("o4", "o7", "o10"))
