"""Where the shaping leads: the way down the geodesic distance to go of a task, with and
without the halo around the regions it keeps out of (`region_halo`, issue 9), drawn over the
arena and measured.

    .venv/bin/python bench/halo_way.py tasks/reach_avoid.yaml
    .venv/bin/python bench/halo_way.py bench/suite/holdout-17-reach_avoid.yaml -o way.png

For each automaton state in the order a run goes through them (from the start, then from the
middle of each stage's region), it follows the steepest descent of the distance to go
(`fspo.arena.distance_to_go.GeodesicToGo`, the potential of the shaping and the guide's
direction) in 5 cm steps over 16 headings, until the stage's region is reached, and prints
the body's least distance to the regions that state keeps out of and to the obstacles and
walls along it. The picture: the arena, the way without the region halo in red, with it in
blue.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from PIL import ImageDraw

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from fspo.arena.automaton import progress_of  # noqa: E402
from fspo.arena.distance_to_go import GeodesicToGo, middle  # noqa: E402
from fspo.arena.geometry import Geometry, distance_to_area, inside  # noqa: E402
from fspo.arena.make import make_arena  # noqa: E402
from fspo.arena.options import ArenaOptions  # noqa: E402
from fspo.arena.render import ArenaPainter  # noqa: E402
from fspo.arena.spec import load_task  # noqa: E402

STEP = 0.05  # m per descent step
HEADINGS = 16


def stage_way(to_go: GeodesicToGo, q: int, start: tuple[float, float], goal: list,
              limit: int = 600) -> list[tuple[float, float]]:
    """Steepest descent of to_go(q, .) from `start` until a point inside every area of
    `goal` (or `limit` steps: a way that gets stuck)."""
    x, y = start
    way = [(x, y)]
    for _ in range(limit):
        if all(inside(a, x, y) for a in goal):
            break
        x, y = min(((x + STEP * math.cos(k * 2 * math.pi / HEADINGS),
                     y + STEP * math.sin(k * 2 * math.pi / HEADINGS)) for k in range(HEADINGS)),
                   key=lambda p: to_go(q, *p))
        way.append((x, y))
    return way


def ways(spec, region_halo: bool) -> list[dict]:
    """Per stage of the run the planner's order gives: state, target, the way, and the body's
    least distances to the state's forbidden regions and to the obstacles."""
    env = make_arena(spec)  # the automaton the task trains on, as `fspo train` builds it
    automaton = env.get_wrapper_attr("automaton")
    env.close()
    geometry = Geometry(spec)
    names = [r.name for r in spec.regions]
    areas = {r.name: r.area for r in spec.regions}
    progress = progress_of(automaton, geometry, names)
    to_go = GeodesicToGo(progress, geometry, areas, spec.cost, ArenaOptions().halo_weight,
                         region_halo)  # the learner's default halo weight
    start = spec.robot.start
    q, here, out = automaton.initial, (start.x, start.y), []
    for _ in range(len(progress.targets)):
        if not progress.targets[q]:
            break
        # the target the potential leads to from here: the nearest of the state's targets
        options = list(zip(progress.targets[q], progress.after[q], strict=True))
        target, after = min(options, key=lambda t: min(
            distance_to_area(areas[a], *here) for a in t[0]) if t[0] else 0.0)
        goal = [areas[a] for a in sorted(target)]
        way = stage_way(to_go, q, tuple(here), goal)
        radius = spec.robot.radius
        avoid = sorted(progress.avoid[q])
        body_to_avoid = min((distance_to_area(areas[a], x, y) - radius
                             for a in avoid for x, y in way), default=math.inf)
        body_to_obstacles = float(geometry.center_clearance(np.array(way)).min()) - radius
        out.append({"state": q, "target": sorted(target), "avoid": avoid, "way": way,
                    "reached": all(inside(a, *way[-1]) for a in goal),
                    "body_to_avoid": body_to_avoid, "body_to_obstacles": body_to_obstacles})
        if after is None:
            break
        q, here = after, middle(geometry, goal)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("task")
    ap.add_argument("-o", "--out", default=None, help="the picture (PNG); none by default")
    args = ap.parse_args()
    spec = load_task(args.task)
    painter = ArenaPainter(spec, 600)
    img = painter.image()
    draw = ImageDraw.Draw(img)
    d_safe = spec.cost.d_safe
    print(f"{spec.name}: d_safe {d_safe} m; the body's least distance along each stage's way")
    for region_halo, colour in ((False, (200, 60, 60)), (True, (40, 90, 220))):
        for stage in ways(spec, region_halo):
            draw.line([painter.px(x, y) for x, y in stage["way"]], fill=colour, width=3)
            avoid = ", ".join(stage["avoid"]) or "-"
            to_avoid = ("-" if math.isinf(stage["body_to_avoid"])
                        else f"{stage['body_to_avoid']:.3f} m")
            print(f"  region_halo {str(region_halo).lower():5}  q{stage['state']} -> "
                  f"{'&'.join(stage['target']) or '(no region)'}: {len(stage['way']) - 1:3d} "
                  f"steps{'' if stage['reached'] else ' (not reached)'}, to {avoid} "
                  f"{to_avoid}, to obstacles and walls {stage['body_to_obstacles']:.3f} m")
    if args.out:
        img.save(args.out)
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
