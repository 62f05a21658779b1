"""Task files: YAML -> validated, frozen `TaskSpec` (issue 3).

A task file describes the arena (size, walls), a differential-drive robot, static obstacles
(cylinders and boxes), named regions (each name is an atomic proposition, true while the
robot's centre is inside the region), the LTL task with its rewards (Sec. III-C / IV-A of the
paper), the cost (Sec. IV-A), the episode length and the physics rates.

Every mistake is reported as one `SpecError` naming file, line and key, with a fix; risky but
legal choices (a region the formula never uses, a gap the robot cannot pass) are warnings,
issued through `warnings.warn(SpecWarning)` and kept in `TaskSpec.warnings`.

This module must stay light: no pybullet, no torch, no gymnasium (`fspo compile --task` loads
tasks through it). The LTL parser is imported only to check the formula.
"""

from __future__ import annotations

import difflib
import math
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ltl2rm.automata import RewardConfig


class SpecError(ValueError):
    """A task file that cannot be used; the message names file, line, key and the fix."""


class SpecWarning(UserWarning):
    """A legal task file with a likely mistake (unused region, a gap too narrow to pass)."""


# ---------------------------------------------------------------------------------------------
# The frozen data model. Units: metres, seconds, radians; the arena spans [0, w] x [0, h].


@dataclass(frozen=True)
class Arena:
    width: float
    height: float
    walls: bool = True
    wall_thickness: float = 0.05
    wall_height: float = 0.3


@dataclass(frozen=True)
class Pose:
    x: float
    y: float
    heading: float = 0.0


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle given by its centre and full size."""

    cx: float
    cy: float
    w: float
    h: float


@dataclass(frozen=True)
class Circle:
    cx: float
    cy: float
    r: float


@dataclass(frozen=True)
class Robot:
    """A differential-drive robot like the paper's turtlebot (Kobuki base: r ~ 0.18 m)."""

    radius: float = 0.15
    wheel_base: float = 0.23
    wheel_radius: float = 0.035
    max_linear_speed: float = 0.5  # m/s
    max_angular_speed: float = 2.5  # rad/s
    start: Pose | None = None
    start_region: Circle | Rect | None = None
    num_rays: int = 16
    ray_range: float = 2.0
    gap_margin: float = 0.1  # a gap narrower than 2 * radius + gap_margin is a wedge (warning)


@dataclass(frozen=True)
class Obstacle:
    """A static cylinder (`radius`) or box (`size` = full x/y extents, `yaw` in radians)."""

    name: str
    shape: str  # "cylinder" | "box"
    cx: float
    cy: float
    radius: float = 0.0
    size: tuple[float, float] = (0.0, 0.0)
    yaw: float = 0.0
    height: float = 0.3


@dataclass(frozen=True)
class Region:
    name: str
    area: Circle | Rect
    color: tuple[int, int, int]


@dataclass(frozen=True)
class Task:
    formula: str
    rewards: RewardConfig


@dataclass(frozen=True)
class Cost:
    """Sec. IV-A: c = 50 / (1 + exp(10 (d - d_safe))) for d > d_safe, else 50."""

    d_safe: float = 0.2
    limit: float = 100.0  # h_C: bound on the undiscounted episode cost
    scale: float = 50.0
    sharpness: float = 10.0


@dataclass(frozen=True)
class Episode:
    max_steps: int = 300
    terminate_on_collision: bool = False


@dataclass(frozen=True)
class Physics:
    control_hz: float = 10.0
    substeps: int = 4
    solver_iterations: int = 10


@dataclass(frozen=True)
class TaskSpec:
    arena: Arena
    robot: Robot
    obstacles: tuple[Obstacle, ...]
    regions: tuple[Region, ...]
    task: Task
    cost: Cost
    episode: Episode
    physics: Physics
    seed: int = 0
    name: str = ""
    source: str = "<mapping>"
    warnings: tuple[str, ...] = field(default=(), compare=False)

    def region(self, name: str) -> Region:
        for r in self.regions:
            if r.name == name:
                return r
        raise KeyError(name)


COLORS: dict[str, tuple[int, int, int]] = {
    "blue": (50, 110, 230),
    "yellow": (240, 200, 40),
    "green": (60, 180, 75),
    "red": (220, 50, 50),
    "orange": (245, 130, 48),
    "purple": (145, 30, 180),
    "cyan": (70, 200, 220),
    "magenta": (240, 50, 230),
    "grey": (128, 128, 128),
    "brown": (150, 100, 50),
    "pink": (250, 160, 190),
}


# ---------------------------------------------------------------------------------------------
# YAML with line numbers: every mapping remembers the line of each of its keys.


class _Map(dict):
    line: int = 0
    key_lines: dict[str, int]


class _List(list):
    line: int = 0


class _LineLoader(yaml.SafeLoader):
    """SafeLoader that records the (1-based) line of every mapping, sequence and key."""


def _construct_map(loader: _LineLoader, node: yaml.MappingNode) -> _Map:
    m = _Map()
    m.line = node.start_mark.line + 1
    m.key_lines = {}
    loader.flatten_mapping(node)
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        m[key] = loader.construct_object(value_node, deep=True)
        m.key_lines[key] = key_node.start_mark.line + 1
    return m


def _construct_seq(loader: _LineLoader, node: yaml.SequenceNode) -> _List:
    s = _List(loader.construct_object(n, deep=True) for n in node.value)
    s.line = node.start_mark.line + 1
    return s


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_map)
_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_seq)


class _Ctx:
    """Where we are: the file name, to prefix every message."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.warnings: list[str] = []

    def fail(self, line: int, key: str, msg: str) -> SpecError:
        return SpecError(f"{self.source}:{line}: {key}: {msg}")

    def warn(self, line: int, key: str, msg: str) -> None:
        text = f"{self.source}:{line}: {key}: {msg}"
        self.warnings.append(text)
        warnings.warn(text, SpecWarning, stacklevel=4)


def _line(m: Any, key: str | None = None) -> int:
    if key is not None and isinstance(m, _Map):
        return m.key_lines.get(key, m.line)
    return getattr(m, "line", 0)


class _Section:
    """Typed access to one mapping of the file; `done()` rejects keys nobody asked for."""

    def __init__(self, ctx: _Ctx, data: Any, path: str, parent_line: int = 0) -> None:
        self.ctx, self.path = ctx, path
        if data is None:
            data = _Map()
            data.line, data.key_lines = parent_line, {}
        if not isinstance(data, dict):
            raise ctx.fail(_line(data) or parent_line, path or "top level",
                           f"expected a mapping of keys, got {_kind(data)}")
        if not isinstance(data, _Map):  # a plain mapping given in Python
            m = _Map(data)
            m.line, m.key_lines = parent_line, {}
            data = m
        self.data: _Map = data
        self.known: list[str] = []

    def key(self, k: str) -> str:
        return f"{self.path}.{k}" if self.path else k

    def line(self, k: str | None = None) -> int:
        return _line(self.data, k)

    def has(self, k: str) -> bool:
        self.known.append(k)
        return k in self.data and self.data[k] is not None

    def raw(self, k: str, default: Any = None) -> Any:
        self.known.append(k)
        return self.data.get(k, default)

    def fail(self, k: str, msg: str) -> SpecError:
        return self.ctx.fail(self.line(k), self.key(k), msg)

    def number(
        self,
        k: str,
        default: float | None = None,
        *,
        lo: float | None = None,
        hi: float | None = None,
        lo_open: bool = False,
        integer: bool = False,
    ) -> float:
        self.known.append(k)
        if k not in self.data or self.data[k] is None:
            if default is None:
                raise self.ctx.fail(self.line(), self.key(k), "missing (required)")
            return default
        v = self.data[k]
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise self.fail(k, f"expected a number, got {_kind(v)} {v!r}")
        if integer and (not isinstance(v, int) and not float(v).is_integer()):
            raise self.fail(k, f"expected a whole number, got {v!r}")
        if not math.isfinite(v):
            raise self.fail(k, f"must be finite, got {v!r}")
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise self.fail(k, f"must be {'>' if lo_open else '>='} {lo}, got {v!r}")
        if hi is not None and v > hi:
            raise self.fail(k, f"must be <= {hi}, got {v!r}")
        return int(v) if integer else float(v)

    def boolean(self, k: str, default: bool) -> bool:
        self.known.append(k)
        v = self.data.get(k, default)
        if not isinstance(v, bool):
            raise self.fail(k, f"expected true or false, got {v!r}")
        return v

    def string(self, k: str, default: str | None = None) -> str:
        self.known.append(k)
        v = self.data.get(k, default)
        if v is None:
            raise self.ctx.fail(self.line(), self.key(k), "missing (required)")
        if not isinstance(v, str):
            raise self.fail(k, f"expected a string, got {_kind(v)} {v!r}")
        return v

    def pair(self, k: str, *, positive: bool = False, default: Any = None) -> tuple[float, float]:
        self.known.append(k)
        v = self.data.get(k, default)
        if v is None:
            raise self.ctx.fail(self.line(), self.key(k), "missing (required): give [x, y]")
        ok = (
            isinstance(v, list | tuple)
            and len(v) == 2
            and all(isinstance(x, int | float) and not isinstance(x, bool) for x in v)
            and all(math.isfinite(x) for x in v)
        )
        if not ok:
            raise self.fail(k, f"expected a pair of numbers [x, y], got {v!r}")
        if positive and min(v) <= 0:
            raise self.fail(k, f"both entries must be > 0, got {list(v)!r}")
        return float(v[0]), float(v[1])

    def sub(self, k: str) -> _Section:
        self.known.append(k)
        return _Section(self.ctx, self.data.get(k), self.key(k), self.line(k))

    def done(self) -> None:
        """Unknown keys are errors, with the closest known key as a suggestion."""
        for k in self.data:
            if k not in self.known:
                if not isinstance(k, str):
                    raise self.ctx.fail(self.line(), self.path or "<top>", f"non-string key {k!r}")
                close = difflib.get_close_matches(k, self.known, n=1, cutoff=0.6)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                allowed = ", ".join(sorted(set(self.known)))
                raise self.fail(k, f"unknown key{hint} (allowed here: {allowed})")


def _kind(v: Any) -> str:
    return {dict: "a mapping", _Map: "a mapping", list: "a list", _List: "a list"}.get(
        type(v), type(v).__name__
    )


# ---------------------------------------------------------------------------------------------
# Parsing sections.


def _arena(s: _Section) -> Arena:
    w, h = s.pair("size", positive=True)
    a = Arena(
        width=w,
        height=h,
        walls=s.boolean("walls", True),
        wall_thickness=s.number("wall_thickness", 0.05, lo=0.0, lo_open=True),
        wall_height=s.number("wall_height", 0.3, lo=0.0, lo_open=True),
    )
    s.done()
    return a


def _area(s: _Section) -> Circle | Rect:
    shape = s.string("shape", "circle")
    cx, cy = s.pair("center")
    if shape == "circle":
        return Circle(cx, cy, s.number("radius", lo=0.0, lo_open=True))
    if shape in ("rect", "rectangle", "box"):
        w, h = s.pair("size", positive=True)
        return Rect(cx, cy, w, h)
    raise s.fail("shape", f"unknown shape {shape!r}: use 'circle' or 'rect'")


def _robot(s: _Section) -> tuple[Robot, int, int]:
    start = None
    start_region = None
    start_line = region_line = s.line()
    if s.has("start"):
        st = s.sub("start")
        x, y = st.pair("position")
        start = Pose(x, y, st.number("heading", 0.0))
        st.done()
        start_line = s.line("start")
    if s.has("start_region"):
        sr = s.sub("start_region")
        start_region = _area(sr)
        sr.done()
        region_line = s.line("start_region")
    if start is None and start_region is None:
        raise s.ctx.fail(s.line(), s.path, "give a start pose `start` or a `start_region`")
    if start is not None and start_region is not None:
        raise s.fail("start_region", "give either `start` or `start_region`, not both")
    radius = s.number("radius", 0.15, lo=0.0, lo_open=True)
    wheel_base = s.number("wheel_base", 0.23, lo=0.0, lo_open=True)
    if wheel_base >= 2 * radius:
        raise s.fail("wheel_base", f"{wheel_base} must be smaller than the diameter {2 * radius}")
    r = Robot(
        radius=radius,
        wheel_base=wheel_base,
        wheel_radius=s.number("wheel_radius", 0.035, lo=0.005, hi=radius),
        max_linear_speed=s.number("max_linear_speed", 0.5, lo=0.0, lo_open=True),
        max_angular_speed=s.number("max_angular_speed", 2.5, lo=0.0, lo_open=True),
        start=start,
        start_region=start_region,
        num_rays=int(s.number("num_rays", 16, lo=1, hi=360, integer=True)),
        ray_range=s.number("ray_range", 2.0, lo=0.0, lo_open=True),
        gap_margin=s.number("gap_margin", 0.1, lo=0.0),
    )
    s.done()
    return r, start_line, region_line


def _obstacles(ctx: _Ctx, data: Any, line: int) -> tuple[list[Obstacle], list[int]]:
    if data is None:
        return [], []
    if not isinstance(data, list):
        raise ctx.fail(_line(data) or line, "obstacles", f"expected a list, got {_kind(data)}")
    out, lines = [], []
    for i, item in enumerate(data):
        s = _Section(ctx, item, f"obstacles[{i}]", _line(data))
        shape = s.string("shape")
        name = s.string("name", f"obstacle{i}")
        cx, cy = s.pair("center")
        height = s.number("height", 0.3, lo=0.0, lo_open=True)
        if shape == "cylinder":
            ob = Obstacle(name, shape, cx, cy, radius=s.number("radius", lo=0.0, lo_open=True),
                          height=height)
        elif shape == "box":
            ob = Obstacle(name, shape, cx, cy, size=s.pair("size", positive=True),
                          yaw=s.number("yaw", 0.0), height=height)
        else:
            raise s.fail("shape", f"unknown shape {shape!r}: use 'cylinder' or 'box'")
        s.done()
        out.append(ob)
        lines.append(s.line())
    return out, lines


def _color(s: _Section) -> tuple[int, int, int]:
    v = s.raw("color", "grey")
    if isinstance(v, str):
        if v in COLORS:
            return COLORS[v]
        close = difflib.get_close_matches(v, COLORS, n=1)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        raise s.fail("color", f"unknown colour {v!r}{hint} (or give [r, g, b] in 0..255)")
    if (
        isinstance(v, list)
        and len(v) == 3
        and all(isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255 for c in v)
    ):
        return (v[0], v[1], v[2])
    raise s.fail("color", f"expected a colour name or [r, g, b] in 0..255, got {v!r}")


def _regions(ctx: _Ctx, data: Any, line: int) -> tuple[list[Region], dict[str, int]]:
    if not isinstance(data, dict) or not data:
        raise ctx.fail(_line(data) or line, "regions",
                       "expected a non-empty mapping from region name to its shape")
    out, lines = [], {}
    for name, item in data.items():
        key_line = _line(data, name)
        if not isinstance(name, str) or not name.isidentifier() or name in ("true", "false"):
            raise ctx.fail(key_line, f"regions.{name}",
                           "a region name must be an identifier (letters, digits, _), "
                           "as it is used as an atomic proposition in the formula")
        s = _Section(ctx, item, f"regions.{name}", key_line)
        out.append(Region(name, _area(s), _color(s)))
        s.done()
        lines[name] = key_line
    return out, lines


def _rewards(s: _Section, max_steps: int) -> RewardConfig:
    """r0..r4 of Sec. IV-A (r0 = -1, r1 = r2 = 20, r3 = r4 = 100) and the violation reward.

    The violation reward defaults to r0 * max_steps: with r0 = -1 a step, a violation reward of
    -20 taught agents to end episodes on purpose (issue 3). Any violation reward <=
    min(r0, r0 * T) makes violating at any step no better than surviving to the time limit
    (for every discount: the discounted survival return is >= r0 * T when r0 < 0).
    """
    r0 = s.number("r0", -1.0)
    prog = tuple(s.number(f"r{k}", d) for k, d in zip(range(1, 5), (20.0, 20.0, 100.0, 100.0),
                                                        strict=True))
    bound = min(r0, r0 * max_steps)
    default_violation = bound if bound < 0 else -100.0
    violation = s.number("violation", default_violation)
    if violation > bound:
        raise s.fail(
            "violation",
            f"{violation} is better than surviving to the time limit "
            f"(r0 * max_steps = {r0 * max_steps:g}): agents learn to violate on purpose; "
            f"set it <= {bound:g} or leave it out (default r0 * max_steps)",
        )
    s.done()
    return RewardConfig(r0=r0, progress=prog, violation=violation)


# ---------------------------------------------------------------------------------------------
# Geometry used by validation (pure Python; the env has its numpy twin in `geometry.py`).


def _box_corners(o: Obstacle) -> list[tuple[float, float]]:
    c, s_ = math.cos(o.yaw), math.sin(o.yaw)
    hx, hy = o.size[0] / 2, o.size[1] / 2
    return [(o.cx + c * dx - s_ * dy, o.cy + s_ * dx + c * dy)
            for dx, dy in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]


def point_obstacle_distance(x: float, y: float, o: Obstacle) -> float:
    """Signed distance from a point to an obstacle's surface (negative inside)."""
    if o.shape == "cylinder":
        return math.hypot(x - o.cx, y - o.cy) - o.radius
    c, s_ = math.cos(o.yaw), math.sin(o.yaw)
    dx, dy = x - o.cx, y - o.cy
    lx, ly = c * dx + s_ * dy, -s_ * dx + c * dy
    qx, qy = abs(lx) - o.size[0] / 2, abs(ly) - o.size[1] / 2
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    return outside + min(max(qx, qy), 0.0)


def _segment_point(px: float, py: float, a: tuple[float, float], b: tuple[float, float]) -> float:
    ax, ay = a
    bx, by = b
    vx, vy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy)))
    return math.hypot(px - ax - t * vx, py - ay - t * vy)


def obstacle_gap(a: Obstacle, b: Obstacle) -> float:
    """Surface-to-surface distance of two obstacles (<= 0 when they touch or overlap)."""
    if a.shape == "cylinder" and b.shape == "cylinder":
        return math.hypot(a.cx - b.cx, a.cy - b.cy) - a.radius - b.radius
    if a.shape == "cylinder":
        a, b = b, a
    if b.shape == "cylinder":  # a is a box
        return point_obstacle_distance(b.cx, b.cy, a) - b.radius
    # two boxes: if disjoint, the closest pair involves a corner of one and an edge of the other
    ca, cb = _box_corners(a), _box_corners(b)
    if any(point_obstacle_distance(x, y, b) <= 0 for x, y in ca) or any(
        point_obstacle_distance(x, y, a) <= 0 for x, y in cb
    ):
        return 0.0
    best = math.inf
    for p, other in ((ca, cb), (cb, ca)):
        edges = list(zip(other, other[1:] + other[:1], strict=True))
        for px, py in p:
            for e0, e1 in edges:
                best = min(best, _segment_point(px, py, e0, e1))
    return best


def obstacle_extent(o: Obstacle) -> tuple[float, float, float, float]:
    """Axis-aligned bounding box (xmin, ymin, xmax, ymax)."""
    if o.shape == "cylinder":
        return o.cx - o.radius, o.cy - o.radius, o.cx + o.radius, o.cy + o.radius
    xs, ys = zip(*_box_corners(o), strict=True)
    return min(xs), min(ys), max(xs), max(ys)


def clearance(spec_obstacles: tuple[Obstacle, ...], arena: Arena, x: float, y: float) -> float:
    """Distance from a point to the nearest obstacle surface or wall."""
    d = min(x, y, arena.width - x, arena.height - y) if arena.walls else math.inf
    for o in spec_obstacles:
        d = min(d, point_obstacle_distance(x, y, o))
    return d


def _area_points(area: Circle | Rect, n: int = 21) -> list[tuple[float, float]]:
    pts = []
    if isinstance(area, Circle):
        for i in range(n):
            for j in range(n):
                x = area.cx + area.r * (2 * i / (n - 1) - 1)
                y = area.cy + area.r * (2 * j / (n - 1) - 1)
                if (x - area.cx) ** 2 + (y - area.cy) ** 2 <= area.r**2:
                    pts.append((x, y))
    else:
        for i in range(n):
            for j in range(n):
                pts.append((area.cx + area.w * (i / (n - 1) - 0.5),
                            area.cy + area.h * (j / (n - 1) - 0.5)))
    return pts


def area_extent(area: Circle | Rect) -> tuple[float, float, float, float]:
    if isinstance(area, Circle):
        return area.cx - area.r, area.cy - area.r, area.cx + area.r, area.cy + area.r
    return area.cx - area.w / 2, area.cy - area.h / 2, area.cx + area.w / 2, area.cy + area.h / 2


# ---------------------------------------------------------------------------------------------
# Checks across sections.


def _check_formula(ctx: _Ctx, formula: str, line: int, regions: dict[str, int]) -> None:
    from ltl2rm.errors import LTLSyntaxError
    from ltl2rm.parser import parse

    try:
        f = parse(formula)
    except LTLSyntaxError as exc:
        raise ctx.fail(line, "task.formula", f"syntax error in the formula:\n{exc}") from None
    atoms = f.atoms()
    missing = sorted(atoms - set(regions))
    if missing:
        raise ctx.fail(
            line, "task.formula",
            f"atom(s) {', '.join(missing)} name no region (regions: {', '.join(sorted(regions))}); "
            "add a region of that name under `regions` or fix the formula",
        )
    for name in sorted(set(regions) - atoms):
        ctx.warn(regions[name], f"regions.{name}", "the formula never uses this region")


def _inside_arena(ext: tuple[float, float, float, float], arena: Arena) -> bool:
    x0, y0, x1, y1 = ext
    eps = 1e-9
    return x0 >= -eps and y0 >= -eps and x1 <= arena.width + eps and y1 <= arena.height + eps


def _check_layout(
    ctx: _Ctx,
    arena: Arena,
    robot: Robot,
    obstacles: list[Obstacle],
    obstacle_lines: list[int],
    regions: list[Region],
    region_lines: dict[str, int],
    start_line: int,
    region_line: int,
) -> None:
    for o, ln in zip(obstacles, obstacle_lines, strict=True):
        if not _inside_arena(obstacle_extent(o), arena):
            raise ctx.fail(ln, f"obstacle '{o.name}'",
                           f"lies (partly) outside the arena [0, {arena.width}] x "
                           f"[0, {arena.height}]; move it inside")
    for r in regions:
        if not _inside_arena(area_extent(r.area), arena):
            raise ctx.fail(region_lines[r.name], f"regions.{r.name}",
                           f"lies (partly) outside the arena [0, {arena.width}] x "
                           f"[0, {arena.height}]; move it inside")
    obs = tuple(obstacles)
    for r in regions:
        if not any(clearance(obs, arena, *pt) >= robot.radius for pt in _area_points(r.area)):
            ctx.warn(region_lines[r.name], f"regions.{r.name}",
                     "the robot's centre cannot enter this region without overlapping an "
                     "obstacle or wall, so its atom never holds; move or enlarge it")
    if robot.start is not None:
        p = robot.start
        d = clearance(obs, arena, p.x, p.y)
        if d < robot.radius:
            raise ctx.fail(start_line, "robot.start",
                           f"the robot (radius {robot.radius}) at ({p.x}, {p.y}) overlaps an "
                           f"obstacle or wall (clearance {d:.3f} m); move the start")
    else:
        assert robot.start_region is not None
        if not _inside_arena(area_extent(robot.start_region), arena):
            raise ctx.fail(region_line, "robot.start_region", "lies (partly) outside the arena")
        free = [pt for pt in _area_points(robot.start_region)
                if clearance(obs, arena, *pt) >= robot.radius]
        if not free:
            raise ctx.fail(region_line, "robot.start_region",
                           f"has no free space: everywhere in it the robot (radius "
                           f"{robot.radius}) overlaps an obstacle or wall; move or enlarge it")
    # Wedges: a gap the robot cannot pass traps it (seen in every run on a numpy model of case2).
    need = 2 * robot.radius + robot.gap_margin
    for i, a in enumerate(obstacles):
        for b, ln in zip(obstacles[i + 1:], obstacle_lines[i + 1:], strict=True):
            g = obstacle_gap(a, b)
            if 0 < g < need:
                ctx.warn(ln, f"obstacle '{b.name}'",
                         f"the gap to '{a.name}' is {g:.3f} m, narrower than the robot can pass "
                         f"(2 * radius + gap_margin = {need:.3f} m); close it or widen it")
        if arena.walls:
            x0, y0, x1, y1 = obstacle_extent(a)
            g = min(x0, y0, arena.width - x1, arena.height - y1)
            if 0 < g < need:
                ctx.warn(obstacle_lines[i], f"obstacle '{a.name}'",
                         f"the gap to the wall is {g:.3f} m, narrower than the robot can pass "
                         f"({need:.3f} m); move it against the wall or away from it")


# ---------------------------------------------------------------------------------------------


TOP_KEYS = ("name", "arena", "robot", "obstacles", "regions", "task", "cost", "episode",
            "physics", "seed")


def load_task(source: str | os.PathLike[str] | Mapping[str, Any] | TaskSpec) -> TaskSpec:
    """Load and validate a task from a YAML file path or an already-parsed mapping."""
    if isinstance(source, TaskSpec):
        return source
    if isinstance(source, Mapping):
        ctx = _Ctx("<mapping>")
        data: Any = source
        name = str(source.get("name", ""))
    else:
        path = Path(source)
        ctx = _Ctx(str(path))
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise SpecError(f"{path}: cannot read the task file: {exc.strerror}") from None
        try:
            data = yaml.load(text, Loader=_LineLoader)  # a SafeLoader subclass
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            where = f"{path}:{mark.line + 1}" if mark is not None else str(path)
            problem = getattr(exc, "problem", None) or str(exc)
            raise SpecError(f"{where}: broken YAML: {problem}") from None
        name = path.stem
    top = _Section(ctx, data, "", 1)
    episode_s = top.sub("episode")
    episode = Episode(
        max_steps=int(episode_s.number("max_steps", 300, lo=1, integer=True)),
        terminate_on_collision=episode_s.boolean("terminate_on_collision", False),
    )
    episode_s.done()
    arena = _arena(top.sub("arena"))
    robot, start_line, region_line = _robot(top.sub("robot"))
    obstacles, obstacle_lines = _obstacles(ctx, top.raw("obstacles"), top.line("obstacles"))
    if not top.has("regions"):
        raise ctx.fail(1, "regions", "missing (required): name the regions of the formula")
    regions, region_lines = _regions(ctx, top.raw("regions"), top.line("regions"))
    task_s = top.sub("task")
    formula = task_s.string("formula")
    rewards = _rewards(task_s.sub("rewards"), episode.max_steps)
    task_s.done()
    cost_s = top.sub("cost")
    cost = Cost(
        d_safe=cost_s.number("d_safe", 0.2, lo=0.0),
        limit=cost_s.number("limit", 100.0, lo=0.0),
        scale=cost_s.number("scale", 50.0, lo=0.0, lo_open=True),
        sharpness=cost_s.number("sharpness", 10.0, lo=0.0, lo_open=True),
    )
    cost_s.done()
    phys_s = top.sub("physics")
    physics = Physics(
        control_hz=phys_s.number("control_hz", 10.0, lo=1.0, hi=1000.0),
        substeps=int(phys_s.number("substeps", 4, lo=1, hi=100, integer=True)),
        solver_iterations=int(phys_s.number("solver_iterations", 10, lo=1, hi=500, integer=True)),
    )
    phys_s.done()
    seed = int(top.number("seed", 0, lo=0, integer=True))
    top.raw("name")
    top.done()
    _check_formula(ctx, formula, task_s.line("formula"), region_lines)
    _check_layout(ctx, arena, robot, obstacles, obstacle_lines, regions, region_lines,
                  start_line, region_line)
    return TaskSpec(
        arena=arena,
        robot=robot,
        obstacles=tuple(obstacles),
        regions=tuple(regions),
        task=Task(formula=formula, rewards=rewards),
        cost=cost,
        episode=episode,
        physics=physics,
        seed=seed,
        name=name,
        source=ctx.source,
        warnings=tuple(ctx.warnings),
    )


def cost_of_distance(d: float, c: Cost) -> float:
    """The paper's cost (Sec. IV-A) at body-surface distance d to the nearest obstacle."""
    if d <= c.d_safe:
        return c.scale
    z = c.sharpness * (d - c.d_safe)
    return c.scale / (1.0 + math.exp(z)) if z < 700 else 0.0
