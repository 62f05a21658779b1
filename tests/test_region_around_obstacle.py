"""A region laid around an obstacle (found by bench/fuzz.py: a generated reach_avoid arena
whose hazard h covers obstacle o2, with the formula G F h). The mean of the region's free
points then lies inside the obstacle: the planner, sent there to stay and keep visiting,
pushed against it for the rest of the episode (218 collisions here) and `fspo check` said
"stuck"."""

from __future__ import annotations

import numpy as np
import yaml

from fspo.arena.check import check_task
from fspo.arena.distance_to_go import middle
from fspo.arena.geometry import Geometry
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
