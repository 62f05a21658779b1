"""A region laid around an obstacle (found by bench/fuzz.py: a generated reach_avoid arena
whose hazard h covers obstacle o2, with the formula G F h). The mean of the region's free
points then lies inside the obstacle: the planner, sent there to stay and keep visiting,
pushed against it for the rest of the episode (218 collisions here) and `fspo check` said
"stuck"."""

from __future__ import annotations

import math

import numpy as np
import yaml

from fspo.arena.check import check_task
from fspo.arena.distance_to_go import middle
from fspo.arena.geometry import Geometry
from fspo.arena.plan import TaskPlanner, Terrain, hold_way
from fspo.arena.spec import load_task

TASK = """\
arena: {size: [4.0, 2.0]}
robot: {radius: 0.15, start: {position: [0.7, 1.0], heading: 0.0}}
obstacles:
  - {name: post, shape: box, center: [3.0, 1.0], size: [0.3, 0.2]}
regions:
  h: {shape: rect, center: [3.0, 1.0], size: [0.9, 0.7], color: red}
task: {formula: "G F h"}
cost: {d_safe: 0.1, limit: 100000}
episode: {max_steps: 300}
"""


def test_the_middle_of_a_region_around_an_obstacle_is_a_free_corner() -> None:
    """The region's free points are symmetric about the post, so their mean is the post's
    centre (3, 1). By hand, the centre clearance to the post (half sizes 0.15, 0.1) is largest
    at the region's corners (half sizes 0.45, 0.35): hypot(0.45 - 0.15, 0.35 - 0.1) = 0.39,
    against 0.30 at the middle of the short sides and 0.25 of the long ones; the walls are
    farther (0.65). So the middle is a corner, at most a grid step (0.02 m) inside."""
    spec = load_task(yaml.safe_load(TASK))
    geometry = Geometry(spec)
    x, y = middle(geometry, [spec.region("h").area])
    assert abs(abs(x - 3.0) - 0.45) <= 0.02 + 1e-9 and abs(abs(y - 1.0) - 0.35) <= 0.02 + 1e-9
    clearance = float(geometry.center_clearance(np.array([x, y])))
    assert clearance > 0.36  # beyond any side's middle (0.30): a corner's


def test_the_planner_stays_in_such_a_region_without_touching_the_obstacle() -> None:
    c = check_task(load_task(yaml.safe_load(TASK)))
    assert c.feasible, c.verdict
    assert c.rollout.collisions == 0 and c.rollout.min_clearance > 0.0
    assert c.rollout.visits is not None and c.rollout.visits >= 2


# the post off the region's middle (found by reading the planner after bench/fuzz.py): the
# region's free points average inside the post, so their middle is the corner with the most
# clearance, (3.53, 0.66), on the far side from where the route enters (the top right corner,
# (3.525, 1.325)); the straight way down between the two passes the post's right face 0.375 m
# off, and pure pursuit, still turning from the way in, cut it inside the 0.2 m halo
OFF_MIDDLE = TASK.replace("center: [3.0, 1.0], size: [0.9, 0.7]",
                          "center: [3.05, 1.0], size: [1.0, 0.7]") \
    .replace("size: [4.0, 2.0]", "size: [4.5, 2.0]").replace("d_safe: 0.1", "d_safe: 0.2")


def test_a_robot_that_stays_in_the_region_stays_where_it_entered_when_that_is_cheapest() -> None:
    """Before: 11 steps inside the halo on the way to the far corner (and 4,896 cost). The
    entry corner is as clear of the post as the far one (hypot(0.375, 0.225) = 0.437 m from
    the post's corner at the centre, the body 0.287 m), so staying there is the cheapest."""
    spec = load_task(yaml.safe_load(OFF_MIDDLE))
    assert spec.region("h").area.cx == 3.05
    c = check_task(spec)
    assert c.feasible, c.verdict
    assert c.rollout.unsafe_steps == 0 and c.rollout.collisions == 0
    assert c.rollout.visits is not None and c.rollout.visits >= 200
    x, y = c.rollout.trail[-1]
    assert math.hypot(x - 3.525, y - 1.325) < 0.1 + TaskPlanner.HOLD


# a region laid across a post so that its part left of the post is 0.65 m wide; a robot that
# enters it next to the post stands inside the halo
ACROSS = TASK.replace("center: [3.0, 1.0], size: [0.9, 0.7]",
                      "center: [3.0, 1.0], size: [1.6, 0.5]").replace("d_safe: 0.1",
                                                                       "d_safe: 0.2")


def test_the_place_to_stay_is_out_of_the_halo_and_reached_inside_the_region() -> None:
    """Entered at (2.6, 1.0): the body is 2.85 - 2.6 - 0.15 = 0.10 m from the post's left
    face, inside the 0.2 m halo, where staying costs the flat 50 a step. The region reaches
    to x = 2.2 on that side, where the body is 0.5 m clear, so hold_way must end where the
    robot, stopping up to HOLD short, is out of the halo: the body more than d_safe + HOLD
    from the post (the geometry's clearance, not the grid's), by a way inside h."""
    spec = load_task(yaml.safe_load(ACROSS))
    terrain = Terrain.of(spec)
    geometry = Geometry(spec)
    entry = terrain.cell_of(2.6, 1.0)
    body = float(geometry.center_clearance(np.array(terrain.centre(entry)))) - 0.15
    assert 0.0 < body < 0.2
    way = hold_way(terrain, entry, frozenset({"h"}), frozenset({"h"}))
    assert way
    end = np.array(terrain.centre(way[-1]))
    assert float(geometry.center_clearance(end)) - 0.15 > 0.2 + TaskPlanner.HOLD
    area = spec.region("h").area
    rows = terrain.ny + 2
    for a, b in zip([entry, *way], way, strict=False):
        assert max(abs(a // rows - b // rows), abs(a % rows - b % rows)) == 1  # neighbours
        px, py = terrain.centre(b)
        assert abs(px - area.cx) <= area.w / 2 and abs(py - area.cy) <= area.h / 2
        assert terrain.clearance[b] > 0.0


def test_in_open_ground_the_robot_stays_where_it_entered() -> None:
    """A region 2 m from every wall: the paper's cost there is 50 / (1 + e^(10 (1.85 - 0.2)))
    < 4e-6 a step, so staying anywhere in it costs under 0.002 over the 300 steps, less
    than one more step (price 1): the robot stays at the entry."""
    spec = load_task(yaml.safe_load(TASK.replace("[4.0, 2.0]", "[6.0, 6.0]")
                                    .replace("- {name: post, shape: box, center: [3.0, 1.0], "
                                             "size: [0.3, 0.2]}", "[]")
                                    .replace("obstacles:\n  []", "obstacles: []")
                                    .replace("center: [3.0, 1.0], size: [0.9, 0.7]",
                                             "center: [3.0, 3.0], size: [1.0, 1.0]")))
    assert not spec.obstacles
    terrain = Terrain.of(spec)
    assert hold_way(terrain, terrain.cell_of(2.55, 3.0), frozenset({"h"}), frozenset({"h"})) == []
