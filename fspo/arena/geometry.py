"""Analytic 2-D geometry of an arena in numpy: obstacle distances, range readings, labels.

PyBullet does the dynamics and the contacts; distances and rays are closed-form here because
obstacles are static cylinders and boxes, and one vectorised numpy pass is many times cheaper
than `getClosestPoints` / `rayTestBatch` round trips per step (issue 3: >= 3,000 steps/s).
"""

from __future__ import annotations

import math

import numpy as np

from fspo.arena.spec import Circle, Rect, TaskSpec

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
        """Distance from the robot's body surface to the nearest obstacle or wall surface."""
        return float(self.center_clearance(np.array([x, y]))) - self.radius

    # -- range readings ---------------------------------------------------------------------

    def rays(self, x: float, y: float, heading: float) -> np.ndarray:
        """Ranges (from the body surface, clipped to [0, ray_range]) along evenly spaced rays."""
        ang = self.ray_angles + heading
        ux, uy = np.cos(ang), np.sin(ang)
        t = np.full(ang.shape, _BIG)
        if self.walls:
            with np.errstate(divide="ignore"):
                tx = np.where(ux > 0, (self.width - x) / ux, np.where(ux < 0, -x / ux, _BIG))
                ty = np.where(uy > 0, (self.height - y) / uy, np.where(uy < 0, -y / uy, _BIG))
            t = np.minimum(tx, ty)
        if len(self.c_r):
            ox, oy = self.c_xy[:, 0] - x, self.c_xy[:, 1] - y  # (M,)
            b = ux[:, None] * ox + uy[:, None] * oy  # (N, M)
            disc = b * b - (ox * ox + oy * oy - self.c_r2)
            hit = (disc >= 0) & (b > 0)
            tc = np.where(hit, b - np.sqrt(np.maximum(disc, 0.0)), _BIG)
            t = np.minimum(t, np.maximum(tc, 0.0).min(1))
        if len(self.b_cos):
            dx, dy = x - self.b_xy[:, 0], y - self.b_xy[:, 1]
            c, s = self.b_cos, self.b_sin
            px, py = c * dx + s * dy, -s * dx + c * dy  # origin in box frames (K,)
            vx = ux[:, None] * c + uy[:, None] * s  # directions in box frames (N, K)
            vy = -ux[:, None] * s + uy[:, None] * c
            vx = np.where(np.abs(vx) < 1e-12, 1e-12, vx)
            vy = np.where(np.abs(vy) < 1e-12, 1e-12, vy)
            hx, hy = self.b_half[:, 0], self.b_half[:, 1]
            t1, t2 = (-hx - px) / vx, (hx - px) / vx
            t3, t4 = (-hy - py) / vy, (hy - py) / vy
            tmin = np.maximum(np.minimum(t1, t2), np.minimum(t3, t4))
            tmax = np.minimum(np.maximum(t1, t2), np.maximum(t3, t4))
            tb = np.where((tmax >= tmin) & (tmax > 0), np.maximum(tmin, 0.0), _BIG)
            t = np.minimum(t, tb.min(1))
        return np.clip(t - self.radius, 0.0, self.ray_range)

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
