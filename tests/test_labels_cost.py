"""Labels (regions containing the robot's centre) and the cost of Sec. IV-A, by hand."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from fspo.arena.spec import Cost, cost_of_distance, load_task

TASK = """\
arena: {size: [4.0, 4.0]}
robot: {radius: 0.15, start: {position: [0.5, 2.0]}}
obstacles:
  - {name: c1, shape: cylinder, center: [2.0, 2.0], radius: 0.3}
  - {name: k1, shape: box, center: [3.0, 1.0], size: [0.4, 0.4]}
  - {name: k2, shape: box, center: [1.0, 1.0], size: [0.4, 0.2], yaw: 0.7853981633974483}
regions:
  b: {shape: circle, center: [3.0, 3.0], radius: 0.25, color: blue}
  y: {shape: rect, center: [1.0, 3.0], size: [0.5, 0.5], color: yellow}
  o: {shape: rect, center: [1.5, 3.0], size: [0.5, 0.5], color: orange}
task: {formula: "F b & F y & F o"}
cost: {d_safe: 0.2}
"""


@pytest.fixture(scope="module")
def env(tmp_path_factory: pytest.TempPathFactory):
    from fspo.arena.env import ArenaEnv

    p = Path(tmp_path_factory.mktemp("t")) / "t.yaml"
    p.write_text(TASK)
    e = ArenaEnv(load_task(p))
    yield e
    e.close()


def at(env, x: float, y: float, h: float = 0.0) -> dict:
    _, info = env.reset(options={"pose": (x, y, h)})
    return info


@pytest.mark.parametrize(
    ("x", "y", "expected"),
    [
        (3.0, 3.0, {"b"}),  # circle: centre
        (3.25, 3.0, {"b"}),  # circle: exactly on the edge (closed region)
        (3.0, 2.75, {"b"}),
        (3.26, 3.0, set()),  # just outside
        (3.18, 3.18, set()),  # outside on the diagonal: 0.2546 > 0.25
        (0.9, 3.1, {"y"}),  # rect: inside
        (0.75, 3.0, {"y"}),  # rect: on the left edge
        (1.0, 3.25, {"y"}),  # rect: on the top edge
        (0.74, 3.0, set()),  # rect: outside
        (1.25, 3.0, {"y", "o"}),  # on the shared edge of two rects: both hold
        (1.5, 3.0, {"o"}),
        (2.5, 3.5, set()),
    ],
)
def test_labels(env, x: float, y: float, expected: set[str]) -> None:
    info = at(env, x, y)
    assert set(info["labels"]) == expected
    assert isinstance(info["labels"], frozenset)


def test_min_obstacle_distance_by_hand(env) -> None:
    # cylinder c1: centre 1.0 away, minus its radius 0.3 and the robot's 0.15
    assert at(env, 1.0, 2.0)["min_obstacle_distance"] == pytest.approx(0.55)
    # box k1: top face at y = 1.2
    assert at(env, 3.0, 1.6)["min_obstacle_distance"] == pytest.approx(0.25)
    # box k1: its corner (3.2, 1.2) is nearest
    assert at(env, 3.5, 1.5)["min_obstacle_distance"] == pytest.approx(math.hypot(0.3, 0.3) - 0.15)
    # the wall at x = 0
    assert at(env, 0.5, 2.6)["min_obstacle_distance"] == pytest.approx(0.35)
    # rotated box k2 (45 deg, half sizes 0.2 x 0.1): along its long axis the end face is 0.2 away
    d = 0.5
    p = (1.0 + d * math.cos(math.pi / 4), 1.0 + d * math.sin(math.pi / 4))
    assert at(env, *p)["min_obstacle_distance"] == pytest.approx(d - 0.2 - 0.15)


def test_cost_values_by_hand() -> None:
    c = Cost(d_safe=0.2)
    assert cost_of_distance(0.1, c) == 50.0  # below d_safe
    assert cost_of_distance(0.2, c) == 50.0  # at d_safe (the paper's "d <= d_safe")
    assert cost_of_distance(-0.05, c) == 50.0  # in contact
    assert cost_of_distance(0.25, c) == pytest.approx(18.877033439907272)  # 50 / (1 + e^0.5)
    assert cost_of_distance(0.3, c) == pytest.approx(13.447071068499758)  # 50 / (1 + e)
    assert cost_of_distance(0.5, c) == pytest.approx(2.371293658878339)  # 50 / (1 + e^3)
    assert cost_of_distance(100.0, c) == pytest.approx(0.0)


def test_env_cost_and_unsafe(env) -> None:
    far = at(env, 1.0, 2.0)  # d = 0.55
    assert far["cost"] == pytest.approx(1.4656115375678154)  # 50 / (1 + e^3.5)
    assert far["unsafe"] is False and far["collision"] is False
    near = at(env, 3.0, 1.5)  # d = 0.15 < d_safe: unsafe, full cost
    assert near["min_obstacle_distance"] == pytest.approx(0.15)
    assert near["cost"] == 50.0 and near["unsafe"] is True
    mid = at(env, 3.0, 1.6)  # d = 0.25
    assert mid["cost"] == pytest.approx(18.877033439907272) and mid["unsafe"] is False
