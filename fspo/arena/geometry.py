"""Analytic 2-D geometry of an arena: obstacle distances, range readings, labels.

PyBullet does the dynamics and the contacts; distances and rays are closed-form here because
obstacles are static cylinders and boxes, and one vectorised numpy pass is many times cheaper
than `getClosestPoints` / `rayTestBatch` round trips per step (issue 3: >= 3,000 steps/s).
The plain-Python functions at the end (corners, distances, gaps, extents, clearance, area
samples) are what the task file's layout checks use (`fspo.arena.layout`); `Geometry` is their
vectorised twin for the env.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from fspo.arena.model import Arena, Circle, Cost, Obstacle, Rect, TaskSpec

_BIG = 1e9


class Geometry:
    """The static obstacles and walls of one task, laid out for vectorised queries."""

    def __init__(self, spec: TaskSpec) -> None:
        cyl = [o for o in spec.obstacles if o.shape == "cylinder"]
        box = [o for o in spec.obstacles if o.shape == "box"]
        self.walls = spec.arena.walls
        self.width, self.height = spec.arena.width, spec.arena.height
        self.c_xy = np.array([[o.cx, o.cy] for o in cyl], dtype=np.float64).reshape(-1, 2)
        self.c_r = np.array([o.radius for o in cyl], dtype=np.float64)
        self.c_r2 = self.c_r**2
        self.b_xy = np.array([[o.cx, o.cy] for o in box], dtype=np.float64).reshape(-1, 2)
        self.b_half = np.array([[o.size[0] / 2, o.size[1] / 2] for o in box]).reshape(-1, 2)
        self.b_cos = np.array([math.cos(o.yaw) for o in box], dtype=np.float64)
        self.b_sin = np.array([math.sin(o.yaw) for o in box], dtype=np.float64)
        self.radius = spec.robot.radius
        self.ray_range = spec.robot.ray_range
        n = spec.robot.num_rays
        self.ray_angles = np.arange(n) * (2 * math.pi / n)
        self._ca, self._sa = np.cos(self.ray_angles), np.sin(self.ray_angles)
        self._cyl = [(o.cx, o.cy, o.radius) for o in cyl]
        self._box = [(o.cx, o.cy, math.cos(o.yaw), math.sin(o.yaw), o.size[0] / 2, o.size[1] / 2)
                     for o in box]
        # segments for ray casting: the walls' inner faces and every box side
        segs: list[tuple[tuple[float, float], tuple[float, float]]] = []
        w, h = self.width, self.height
        if self.walls:
            segs += [((0, 0), (w, 0)), ((w, 0), (w, h)), ((w, h), (0, h)), ((0, h), (0, 0))]
        for o in box:
            corners = box_corners(o)
            segs += list(zip(corners, corners[1:] + corners[:1], strict=True))
        start = np.array([a for a, _ in segs], dtype=np.float64).reshape(-1, 2)
        end = np.array([b for _, b in segs], dtype=np.float64).reshape(-1, 2)
        sx, sy = start[:, 0], start[:, 1]
        self._ex, self._ey = end[:, 0] - sx, end[:, 1] - sy
        self._n_seg = len(segs)
        self._eperp = np.stack((self._ey, -self._ex))  # (2, S): u @ eperp = u x e
        self._c0 = sx * self._ey - sy * self._ex  # p x e, so that q x e = c0 - o x e
        self._q0 = np.stack((-sy, sx))  # u @ (q0 + (y, -x)) = q x u
        self._fan = np.stack((self._ca, self._sa), 1)
        self._far = np.full(n, _BIG)
        self._n_cyl = len(cyl)
        self._cxy = self.c_xy.T.copy()
        # region tables: circles and rects, in spec order
        self.region_names = tuple(r.name for r in spec.regions)
        self.region_xy = np.array([[r.area.cx, r.area.cy] for r in spec.regions], dtype=np.float64)
        self._regions = tuple(r.area for r in spec.regions)

    # -- distances --------------------------------------------------------------------------

    def center_clearance(self, xy: np.ndarray) -> np.ndarray:
        """Distance from points `xy` (..., 2) to the nearest obstacle surface or wall."""
        xy = np.asarray(xy, dtype=np.float64)
        d = np.full(xy.shape[:-1], np.inf)
        if self.walls:
            x, y = xy[..., 0], xy[..., 1]
            d = np.minimum(np.minimum(x, self.width - x), np.minimum(y, self.height - y))
        if len(self.c_r):
            diff = xy[..., None, :] - self.c_xy
            dc = np.sqrt((diff**2).sum(-1)) - self.c_r
            d = np.minimum(d, dc.min(-1))
        if len(self.b_cos):
            diff = xy[..., None, :] - self.b_xy
            lx = np.abs(self.b_cos * diff[..., 0] + self.b_sin * diff[..., 1]) - self.b_half[:, 0]
            ly = np.abs(-self.b_sin * diff[..., 0] + self.b_cos * diff[..., 1]) - self.b_half[:, 1]
            out = np.sqrt(np.maximum(lx, 0.0) ** 2 + np.maximum(ly, 0.0) ** 2)
            db = out + np.minimum(np.maximum(lx, ly), 0.0)
            d = np.minimum(d, db.min(-1))
        return d

    def surface_distance(self, x: float, y: float) -> float:
        """Distance from the robot's body surface to the nearest obstacle or wall surface.

        Plain Python: with a handful of obstacles it is ~8x faster than the numpy version.
        """
        d = min(x, y, self.width - x, self.height - y) if self.walls else math.inf
        hyp = math.hypot
        for a, b, r in self._cyl:
            v = hyp(x - a, y - b) - r
            if v < d:
                d = v
        for a, b, c, s, hx, hy in self._box:
            dx, dy = x - a, y - b
            lx = abs(c * dx + s * dy) - hx
            ly = abs(-s * dx + c * dy) - hy
            v = hyp(lx if lx > 0 else 0.0, ly if ly > 0 else 0.0) + min(max(lx, ly), 0.0)
            if v < d:
                d = v
        return d - self.radius

    # -- range readings ---------------------------------------------------------------------

    def rays(self, x: float, y: float, heading: float) -> np.ndarray:
        """Ranges (from the body surface, clipped to [0, ray_range]) along evenly spaced rays.

        Walls and box sides are segments, cylinders circles; the dot and cross products are
        small matrix products, so a step costs ~25 numpy calls whatever the obstacle count.
        """
        ch, sh = math.cos(heading), math.sin(heading)
        u = self._fan @ np.array(((ch, sh), (-sh, ch)))  # (N, 2) ray directions
        minimum = np.minimum.reduce
        t = self._far.copy()
        if self._n_seg:
            # o + t u = p + s e  =>  t = (q x e) / (u x e), s = (q x u) / (u x e), q = p - o
            den = u @ self._eperp
            with np.errstate(divide="ignore", invalid="ignore"):  # rays parallel to a side
                ts = (self._c0 - x * self._ey + y * self._ex) / den
                ss = (u @ (self._q0 + np.array(((y,), (-x,))))) / den
            t = minimum(ts, axis=1, where=(ts > 0) & (np.abs(ss - 0.5) <= 0.5), initial=_BIG)
        if self._n_cyl:
            o = self._cxy - np.array(((x,), (y,)))  # (2, M) centres relative to the robot
            b = u @ o
            disc = b * b - ((o * o).sum(0) - self.c_r2)
            tc = minimum(b - np.sqrt(np.abs(disc)), axis=1, where=(disc >= 0) & (b > 0),
                         initial=_BIG)
            np.minimum(t, tc, out=t)
        t -= self.radius
        np.maximum(t, 0.0, out=t)
        np.minimum(t, self.ray_range, out=t)
        return t

    # -- labels -----------------------------------------------------------------------------

    def labels(self, x: float, y: float) -> frozenset[str]:
        """The regions whose closed area contains the point (the robot's centre)."""
        return frozenset(
            n for n, a in zip(self.region_names, self._regions, strict=True) if inside(a, x, y)
        )

    def realisable_letters(self, resolution: float = 0.02) -> frozenset[frozenset[str]]:
        """Every label set that some point of the arena has (sampled on a grid)."""
        xs = np.arange(0.0, self.width + 1e-9, resolution)
        ys = np.arange(0.0, self.height + 1e-9, resolution)
        gx, gy = np.meshgrid(xs, ys)
        masks = [inside_np(a, gx, gy) for a in self._regions]
        # also the exact centres, so tiny regions are never missed
        code = np.zeros(gx.shape, dtype=np.int64)
        for i, m in enumerate(masks):
            code |= m.astype(np.int64) << i
        out = {frozenset(n for i, n in enumerate(self.region_names) if c >> i & 1)
               for c in np.unique(code).tolist()}
        for a in self._regions:
            out.add(self.labels(a.cx, a.cy))
        return frozenset(out)


def inside(area: Circle | Rect, x: float, y: float) -> bool:
    """Closed membership: a point on the edge is inside."""
    if isinstance(area, Circle):
        return (x - area.cx) ** 2 + (y - area.cy) ** 2 <= area.r**2
    return abs(x - area.cx) <= area.w / 2 and abs(y - area.cy) <= area.h / 2


def grown(area: Circle | Rect, margin: float) -> Circle | Rect:
    """The area grown by `margin` on every side (a rectangle keeps its square corners)."""
    if isinstance(area, Circle):
        return Circle(area.cx, area.cy, area.r + margin)
    return Rect(area.cx, area.cy, area.w + 2 * margin, area.h + 2 * margin)


def inside_np(area: Circle | Rect, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    if isinstance(area, Circle):
        return (x - area.cx) ** 2 + (y - area.cy) ** 2 <= area.r**2
    return (np.abs(x - area.cx) <= area.w / 2) & (np.abs(y - area.cy) <= area.h / 2)


def distance_to_area(area: Circle | Rect, x: float, y: float) -> float:
    """Distance from a point to a region (0 inside)."""
    if isinstance(area, Circle):
        return max(0.0, math.hypot(x - area.cx, y - area.cy) - area.r)
    qx, qy = abs(x - area.cx) - area.w / 2, abs(y - area.cy) - area.h / 2
    return math.hypot(max(qx, 0.0), max(qy, 0.0))


def distance_to_area_np(area: Circle | Rect, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """`distance_to_area` at arrays of points."""
    if isinstance(area, Circle):
        return np.maximum(0.0, np.hypot(x - area.cx, y - area.cy) - area.r)
    qx, qy = np.abs(x - area.cx) - area.w / 2, np.abs(y - area.cy) - area.h / 2
    return np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0))


class DistanceField:
    """Geodesic distance to a region around the obstacles, on a grid, interpolated bilinearly.

    The Euclidean distance to a target region ignores what lies between: in case2 it pointed
    the robot from b straight into the wall-mounted box between b and y, a local minimum where
    reward-only PPO sat for the rest of each episode. Here the distance is the length of the
    shortest grid path (8-neighbour moves) from each cell to a cell inside `area`, through
    cells the robot's body can occupy (surface distance d > -`resolution`), each step's length
    weighted by 1 + `halo_weight` * c(d) / c_max with the task's cost c: paths keep their
    distance from obstacles where they can, so the potential's gradient leads around obstacles
    and away from their d_safe halos. Cells with no path (enclosed pockets) take the largest
    finite value. Computed by vectorised relaxation sweeps (a Bellman-Ford fixed point): ~0.1 s
    for a 5 m arena at 5 cm.

    `blocked` areas (the regions the task forbids in the automaton state the field serves:
    `G !h`'s hazard) are walls for the paths, grown by the robot's radius so that the way keeps
    its body out: without them the way to the next region ran straight through reach_avoid's
    hazard, the guide and the shaping pointed into it, and PPO learned to stand still (0 of
    ~670 baseline episodes complete; issue 9). With `blocked_halo` the halo weighting reads
    the body's distance to them too: without it the way grazes them, and where a passage runs
    between an obstacle and a blocked region (reach_avoid's legs between o1-o3 and h) it keeps
    d_safe from the obstacle by running along the region's edge, where a small slip enters it.
    """

    def __init__(
        self,
        geometry: Geometry,
        area: Circle | Rect,
        cost: Cost,
        resolution: float = 0.05,
        halo_weight: float = 4.0,
        blocked: Sequence[Circle | Rect] = (),
        blocked_halo: bool = False,
    ) -> None:
        self.resolution = res = resolution
        nx = max(2, round(geometry.width / res))
        ny = max(2, round(geometry.height / res))
        xs = (np.arange(nx) + 0.5) * (geometry.width / nx)
        ys = (np.arange(ny) + 0.5) * (geometry.height / ny)
        self._sx, self._sy = nx / geometry.width, ny / geometry.height
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        d = geometry.center_clearance(np.stack((gx, gy), -1)) - geometry.radius
        open_ = d > -res
        near = d  # the body's distance to what its halo is read from
        if blocked_halo:
            for region in blocked:
                near = np.minimum(near, distance_to_area_np(region, gx, gy) - geometry.radius)
        z = np.clip(cost.sharpness * (near - cost.d_safe), -700.0, 700.0)
        c = np.where(near <= cost.d_safe, 1.0, 1.0 / (1.0 + np.exp(z)))  # c(d) / c_max
        target = inside_np(area, gx, gy)
        for region in blocked:
            open_ &= target | ~inside_np(grown(region, geometry.radius), gx, gy)
        w = np.where(open_, 1.0 + halo_weight * c, np.inf)
        f = np.where(open_ & target, 0.0, np.inf)
        if not np.isfinite(f).any():  # the region has no reachable cell: fall back to its centre
            i = min(nx - 1, max(0, int(area.cx * self._sx)))
            j = min(ny - 1, max(0, int(area.cy * self._sy)))
            f[i, j] = 0.0
        hx, hy = geometry.width / nx, geometry.height / ny
        moves = [
            (di, dj, math.hypot(di * hx, dj * hy))
            for di in (-1, 0, 1)
            for dj in (-1, 0, 1)
            if di or dj
        ]
        pad_w = np.pad(w, 1, constant_values=np.inf)
        for _ in range(4 * (nx + ny) * 4):
            pad_f = np.pad(f, 1, constant_values=np.inf)
            best = f
            for di, dj, step in moves:
                nf = pad_f[1 + di : 1 + di + nx, 1 + dj : 1 + dj + ny]
                nw = pad_w[1 + di : 1 + di + nx, 1 + dj : 1 + dj + ny]
                best = np.minimum(best, nf + step * 0.5 * (w + nw))
            if np.array_equal(best, f):
                break
            f = best
        finite = np.isfinite(f)
        f[~finite] = f[finite].max()
        self.values = f
        self._rows: list[list[float]] = f.tolist()
        self._nx, self._ny = nx, ny

    def __call__(self, x: float, y: float) -> float:
        """Bilinear interpolation of the field at (x, y); clamped to the grid's cell centres.
        Plain Python on a list copy of the grid: numpy scalar indexing would cost more than
        the arithmetic, once per env step."""
        u = min(max(x * self._sx - 0.5, 0.0), self._nx - 1.0)
        v = min(max(y * self._sy - 0.5, 0.0), self._ny - 1.0)
        i, j = min(int(u), self._nx - 2), min(int(v), self._ny - 2)
        a, b = u - i, v - j
        r0, r1 = self._rows[i], self._rows[i + 1]
        return (1 - a) * ((1 - b) * r0[j] + b * r0[j + 1]) + a * ((1 - b) * r1[j] + b * r1[j + 1])


# ---------------------------------------------------------------------------------------------
# Plain Python, one point or one pair at a time: the layout checks of a task file, and drawing.


def box_corners(o: Obstacle) -> list[tuple[float, float]]:
    """The four corners of a box obstacle, counter-clockwise from (+x, +y) of its own frame."""
    c, s = math.cos(o.yaw), math.sin(o.yaw)
    hx, hy = o.size[0] / 2, o.size[1] / 2
    return [(o.cx + c * dx - s * dy, o.cy + s * dx + c * dy)
            for dx, dy in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy))]


def point_obstacle_distance(x: float, y: float, o: Obstacle) -> float:
    """Signed distance from a point to an obstacle's surface (negative inside)."""
    if o.shape == "cylinder":
        return math.hypot(x - o.cx, y - o.cy) - o.radius
    c, s = math.cos(o.yaw), math.sin(o.yaw)
    dx, dy = x - o.cx, y - o.cy
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    qx, qy = abs(lx) - o.size[0] / 2, abs(ly) - o.size[1] / 2
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    return outside + min(max(qx, qy), 0.0)


def segment_point_distance(px: float, py: float, a: tuple[float, float],
                           b: tuple[float, float]) -> float:
    """Distance from a point to the segment a-b."""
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
    ca, cb = box_corners(a), box_corners(b)
    if any(point_obstacle_distance(x, y, b) <= 0 for x, y in ca) or any(
        point_obstacle_distance(x, y, a) <= 0 for x, y in cb
    ):
        return 0.0
    best = math.inf
    for points, other in ((ca, cb), (cb, ca)):
        edges = list(zip(other, other[1:] + other[:1], strict=True))
        for px, py in points:
            for e0, e1 in edges:
                best = min(best, segment_point_distance(px, py, e0, e1))
    return best


def obstacle_extent(o: Obstacle) -> tuple[float, float, float, float]:
    """Axis-aligned bounding box (xmin, ymin, xmax, ymax)."""
    if o.shape == "cylinder":
        return o.cx - o.radius, o.cy - o.radius, o.cx + o.radius, o.cy + o.radius
    xs, ys = zip(*box_corners(o), strict=True)
    return min(xs), min(ys), max(xs), max(ys)


def area_extent(area: Circle | Rect) -> tuple[float, float, float, float]:
    """Axis-aligned bounding box (xmin, ymin, xmax, ymax) of a region."""
    if isinstance(area, Circle):
        return area.cx - area.r, area.cy - area.r, area.cx + area.r, area.cy + area.r
    return area.cx - area.w / 2, area.cy - area.h / 2, area.cx + area.w / 2, area.cy + area.h / 2


def clearance(obstacles: tuple[Obstacle, ...], arena: Arena, x: float, y: float) -> float:
    """Distance from a point to the nearest obstacle surface or wall."""
    d = min(x, y, arena.width - x, arena.height - y) if arena.walls else math.inf
    for o in obstacles:
        d = min(d, point_obstacle_distance(x, y, o))
    return d


def area_points(area: Circle | Rect, n: int = 21) -> list[tuple[float, float]]:
    """Points of a region on an n x n grid over its bounding box (edges included)."""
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
