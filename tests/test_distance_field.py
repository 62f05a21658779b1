"""The geodesic distance field of the rm+distance shaping (`fspo.arena.geometry.DistanceField`)
and the distance to go built on it (`fspo.arena.distance_to_go`) against distances worked out
by hand: straight lines in an empty arena, the two-segment path around a wall's end, the halo
weighting that makes paths near obstacles longer, the way through the later stages."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import pytest

import fspo  # noqa: F401
from fspo.arena.geometry import DistanceField, Geometry
from fspo.arena.spec import load_task
from small_arenas import OPEN, WALL

# 8-neighbour grid paths overestimate a straight line by at most 1 / cos(22.5 deg) - 1 = 8.2 %
GRID = 1.0 / math.cos(math.pi / 8)


def field(tmp_path: Path, text: str, **kw) -> tuple[DistanceField, object]:
    p = tmp_path / "t.yaml"
    p.write_text(text)
    spec = load_task(p)
    region = spec.region("a")
    return DistanceField(Geometry(spec), region.area, spec.cost, **kw), region.area


def test_zero_inside_the_region_and_straight_lines_in_the_open(tmp_path: Path) -> None:
    f, a = field(tmp_path, OPEN, halo_weight=0.0)
    assert f(0.5, 1.0) == pytest.approx(0.0, abs=1e-9)
    for x, y in [(3.5, 1.0), (2.0, 1.0), (1.5, 1.6), (3.0, 0.5)]:
        euclid = math.hypot(x - a.cx, y - a.cy) - a.r
        # between the exact distance and the grid's 8 % overestimate, a cell either way
        assert euclid - 0.05 <= f(x, y) <= GRID * euclid + 0.07


def test_the_way_round_a_wall(tmp_path: Path) -> None:
    """From (3.5, 0.5) to the circle at (0.5, 1.0): the body (radius 0.15) must clear the
    wall's top corners (1.9, 1.5) and (2.1, 1.5), so the shortest path runs via (2.1, 1.65)
    and (1.9, 1.65): two segments and 0.2 m along the top."""
    f, a = field(tmp_path, WALL, halo_weight=0.0)
    x, y = 3.5, 0.5
    by_hand = math.hypot(x - 2.1, y - 1.65) + 0.2 + math.hypot(1.9 - a.cx, 1.65 - a.cy) - a.r
    euclid = math.hypot(x - a.cx, y - a.cy) - a.r
    assert by_hand > euclid + 0.5  # the wall matters
    assert by_hand - 0.1 <= f(x, y) <= GRID * by_hand + 0.1


def test_the_halo_weighting_lengthens_paths_near_obstacles(tmp_path: Path) -> None:
    f0, _ = field(tmp_path, WALL, halo_weight=0.0)
    f4, _ = field(tmp_path, WALL, halo_weight=4.0)
    # in the open, far from every surface, the weighting changes almost nothing
    assert f4(1.0, 2.3) == pytest.approx(f0(1.0, 2.3), rel=0.1)
    # around the wall, every path passes within d_safe + ~0.1 m of its end: clearly longer
    assert f4(3.5, 0.5) > f0(3.5, 0.5) + 0.3
    # and never shorter anywhere
    assert (f4.values >= f0.values - 1e-9).all()


@pytest.mark.parametrize("guide", [False, True])
def test_shaping_pays_for_going_round_not_into_the_wall(tmp_path: Path, guide: bool) -> None:
    """With the geodesic potential, stepping toward the wall (the straight line to the
    target) earns less shaping than stepping up toward its end; Euclidean says the opposite,
    with the (geodesic) guide on too (before issue 8 the guide's fields made it geodesic)."""
    p = tmp_path / "t.yaml"
    p.write_text(WALL)
    out = {}
    for distance in ("geodesic", "euclidean"):
        env = gym.make("fspo/Arena-v0", task=str(p), shaping="rm+distance", distance=distance,
                       guide=guide)
        env.reset(seed=0)
        phi = env.get_wrapper_attr("potential")
        q = env.get_wrapper_attr("rm").initial
        here = phi(q, (2.6, 0.5))
        toward_wall = phi(q, (2.4, 0.5)) - here  # straight at the target, into the wall
        up = phi(q, (2.6, 0.7)) - here  # toward the wall's end
        out[distance] = (toward_wall, up)
        env.close()
    assert out["geodesic"][1] > out["geodesic"][0]
    assert out["euclidean"][0] > out["euclidean"][1]


def test_case2_potential_is_the_way_to_the_end_and_does_not_drop_at_a_stage() -> None:
    """Phi(q, x) = -stage_weight * stages left - k * (way to the next region + the way on from
    its middle through the later regions) / diagonal, so reaching a region changes Phi by
    +stage_weight only (up to the grid's interpolation), not by -k x the next leg."""
    root = Path(__file__).resolve().parents[1]
    k, sw = 100.0, 20.0
    env = gym.make("fspo/Arena-v0", task=str(root / "tasks" / "case2.yaml"),
                   shaping="rm+distance", distance_weight=k, rm_potential="stages",
                   stage_weight=sw)
    env.reset(seed=0)
    spec = env.unwrapped.task
    geo = env.unwrapped.geometry
    rm = env.get_wrapper_attr("rm")
    phi = env.get_wrapper_attr("potential")
    fields = {r.name: DistanceField(geo, r.area, spec.cost) for r in spec.regions}
    diag = math.hypot(5.0, 5.0)
    q0 = rm.initial
    q1 = rm.step(q0, {"b"})[0]
    q2 = rm.step(q1, {"y"})[0]
    b, y = spec.region("b").area, spec.region("y").area
    # by hand: from (2.0, 1.6) to b, then b's middle to y, then y's middle to g
    way = fields["b"](2.0, 1.6) + fields["y"](b.cx, b.cy) + fields["g"](y.cx, y.cy)
    assert phi(q0, (2.0, 1.6)) == pytest.approx(-3 * sw - k * way / diag, rel=1e-3)
    # stepping into y at its middle: the q2 potential there vs the q1 potential one step before
    before = phi(q1, (y.cx, y.cy - y.r - 0.02))
    after = phi(q2, (y.cx, y.cy))
    step = k * 0.05 / diag  # one 5 cm step's worth of distance
    assert after - before == pytest.approx(sw, abs=3 * step)
    env.close()


def test_a_progress_letter_outside_every_region(tmp_path: Path) -> None:
    """`F !a`: the empty letter (outside a) completes the task, so one progress target needs
    no region: distance 0 for it, wherever the robot is, and no guide direction."""
    p = tmp_path / "t.yaml"
    p.write_text(OPEN.replace('formula: "F a"', 'formula: "(F !a) & F a"'))
    env = gym.make("fspo/Arena-v0", task=str(p), shaping="rm+distance", guide=True,
                   distance_weight=10.0)
    env.reset(seed=0)
    rm = env.get_wrapper_attr("rm")
    to_go = env.get_wrapper_attr("to_go")
    q0 = rm.initial
    in_a = rm.step(q0, {"a"})[0]  # a seen, !a still to come: the empty letter is the target
    assert to_go(in_a, 3.5, 1.0) == 0.0 and to_go(in_a, 1.0, 1.5) == 0.0
    # in q0 two targets: {} (then a, from the arena's centre (2, 1), the stand-in middle of a
    # letter with no region) and {a} (then !a, nothing more): the shorter of the two
    f = DistanceField(env.unwrapped.geometry, env.unwrapped.task.region("a").area,
                      env.unwrapped.task.cost)
    for x, y in [(3.5, 1.0), (0.9, 1.0)]:
        assert to_go(q0, x, y) == pytest.approx(min(f(2.0, 1.0), f(x, y)), rel=1e-9)
    env.close()


def test_the_way_on_from_a_two_region_target_does_not_depend_on_the_hash_seed() -> None:
    """Delivery's first target is {water, food}: the way on starts from the middle of both,
    which must not depend on a frozenset's iteration order (it did: Python's string hashing
    changes it per process, so two worker processes shaped delivery differently)."""
    import os
    import subprocess
    import sys

    code = (
        "from fspo.arena.env import ArenaEnv\n"
        "from fspo.arena.automaton import progress_of\n"
        "from fspo.arena.distance_to_go import GeodesicToGo\n"
        "from ltl2rm import to_reward_machine\n"
        "env = ArenaEnv('tasks/delivery.yaml'); t = env.task\n"
        "rm = to_reward_machine(t.task.formula, t.task.rewards)\n"
        "progress = progress_of(rm, env.geometry, [r.name for r in t.regions])\n"
        "areas = {r.name: r.area for r in t.regions}\n"
        "to_go = GeodesicToGo(progress, env.geometry, areas, t.cost)\n"
        "print(repr(to_go(rm.initial, 0.7, 0.7)))\n"
    )
    root = Path(__file__).resolve().parents[1]
    out = set()
    for seed in ("0", "1"):  # these two iterate {water, food} in opposite orders
        env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(root)}
        run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             check=True, cwd=root, env=env)
        out.add(run.stdout.strip().splitlines()[-1])
    assert len(out) == 1


def descent(f: DistanceField, x: float, y: float, step: float = 0.05) -> list[tuple[float, float]]:
    """Greedy steepest descent of the field from (x, y) over 16 headings, until it reaches 0."""
    path = [(x, y)]
    for _ in range(400):
        if f(x, y) <= 1e-9:
            break
        x, y = min(((x + step * math.cos(k * math.pi / 8), y + step * math.sin(k * math.pi / 8))
                    for k in range(16)), key=lambda p: f(*p))
        path.append((x, y))
    return path


def test_a_forbidden_region_is_a_wall_for_the_way(tmp_path: Path) -> None:
    """A hazard square across the straight line from the robot to a (issue 9: the way used to
    run through reach_avoid's hazard): with it blocked, the way goes around it, keeping the
    robot's body (radius 0.15) out, and is longer by the detour."""
    from fspo.arena.model import Rect

    hazard = Rect(2.0, 1.0, 0.4, 1.0)  # y in [0.5, 1.5] of a 2 m high arena
    free, _ = field(tmp_path, OPEN, halo_weight=0.0)
    around, _ = field(tmp_path, OPEN, halo_weight=0.0, blocked=[hazard])
    assert free(3.5, 1.0) == pytest.approx(math.hypot(3.0, 0.0) - 0.2, abs=0.1)
    # over the grown square (x 1.65..2.35, y up to 1.65): to its corner (2.35, 1.65) 1.32 m,
    # along its top 0.70 m, on to a's edge 1.32 - 0.2 m: 3.14 m (the 8-neighbour grid's
    # paths are up to ~8% longer than straight ones)
    assert around(3.5, 1.0) == pytest.approx(3.14, rel=0.08)
    assert around(3.5, 1.0) > free(3.5, 1.0) + 0.3
    path = descent(around, 3.5, 1.0)
    assert around(*path[-1]) <= 1e-9  # it arrives
    for x, y in path:
        assert not (abs(x - 2.0) < 0.2 + 0.15 - 0.06 and abs(y - 1.0) < 0.5 + 0.15 - 0.06)


def test_with_the_region_halo_the_way_keeps_d_safe_from_a_forbidden_region(
        tmp_path: Path) -> None:
    """A hazard square y in [0.8, 1.2] across the way, in the 2 m high open arena: the way goes
    over it, where the robot's centre may lie in y in [1.35, 1.85] (its body, radius 0.15, out
    of the square and the top wall). Without the region halo it grazes the square's grown edge
    (y ~ 1.35, the body ~0 from the square); with it (`blocked_halo`), the halo weighting
    reads the square as it reads obstacles, and the middle of the gap, y = 1.6, keeps the body
    0.25 m from the square and from the wall, both outside d_safe = 0.2: the way runs there."""
    from fspo.arena.geometry import distance_to_area
    from fspo.arena.model import Rect

    hazard = Rect(2.0, 1.0, 0.4, 0.4)

    def closest(f: DistanceField) -> tuple[float, float]:
        """The body's least distance to the square and to the top wall, over the path's
        points above the square."""
        over = [(x, y) for x, y in descent(f, 3.5, 1.0) if abs(x - 2.0) <= 0.2]
        assert over and (all(y > 1.2 for _, y in over) or all(y < 0.8 for _, y in over))
        return (min(distance_to_area(hazard, x, y) for x, y in over) - 0.15,
                min(2.0 - abs(y - 1.0) - 1.0 for _, y in over) - 0.15)

    grazing, _ = field(tmp_path, OPEN, blocked=[hazard])
    kept, _ = field(tmp_path, OPEN, blocked=[hazard], blocked_halo=True)
    to_hazard, _ = closest(grazing)
    assert to_hazard < 0.1
    to_hazard, to_wall = closest(kept)
    assert to_hazard > 0.2 - 0.05 and to_wall > 0.2 - 0.05  # a grid cell either way of 0.25
    assert kept(3.5, 1.0) > grazing(3.5, 1.0)  # the halo lengthens the way, never shortens it
