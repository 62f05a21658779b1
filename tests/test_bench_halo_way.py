"""bench/halo_way.py: the way down reach_avoid's distance to go, stage by stage. Its passages
run between an obstacle (or a wall) and the hazard h, at least 0.9 m wide (the task file's
comment), so the way that keeps the d_safe halo from both runs with the body more than
d_safe = 0.2 m from h; the way that reads the halo around obstacles alone runs along h's
grown edge, the body within a grid cell or two of h."""

from __future__ import annotations

from pathlib import Path

from bench_scripts import load
from fspo.arena.spec import load_task

REACH_AVOID = Path(__file__).resolve().parents[1] / "tasks" / "reach_avoid.yaml"


def test_reach_avoids_way_grazes_h_without_the_region_halo_and_keeps_off_it_with() -> None:
    halo_way = load("halo_way")
    spec = load_task(REACH_AVOID)
    for region_halo in (False, True):
        stages = halo_way.ways(spec, region_halo)
        assert [s["target"] for s in stages] == [["a"], ["b"], ["c"]]
        assert all(s["reached"] and s["avoid"] == ["h"] for s in stages)
        for s in stages:
            if region_halo:
                assert s["body_to_avoid"] > 0.2 and s["body_to_obstacles"] > 0.2
            else:
                assert 0.0 < s["body_to_avoid"] < 0.1
