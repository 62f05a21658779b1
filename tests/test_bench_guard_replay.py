"""bench/guard_replay.py replays a finished run's episodes through the ratchet, one update's
ended episodes at a time, and names the update at which the guard would first fire: checked on
hand-made run directories whose verdicts are worked out by hand."""

from pathlib import Path

import pytest
from bench_scripts import load

HEADER = "episode,env,global_step,length,return,cost,success,safe\n"


def _run(folder: Path, rows: list[tuple[int, int, float]], anchor: str = "ratchet") -> Path:
    """A ratchet run: window 2, tolerance 0.05, h_C 10, rollouts of 4 env steps."""
    folder.mkdir(parents=True)
    (folder / "config.yaml").write_text(
        f"task: t.yaml\nalgo: fspo_m\nanchor: {anchor}\nanchor_window: 2\n"
        "anchor_tolerance: 0.05\nh_c: 10.0\ncost_measure: episode\nnum_steps: 4\nnum_envs: 1\n")
    lines = [f"{i + 1},0,{step},4,0,{cost},{success},1\n"
             for i, (step, success, cost) in enumerate(rows)]
    (folder / "episodes.csv").write_text(HEADER + "".join(lines))
    return folder


# update 1 (steps 1-4, the one ending at step 4 included): c 1, e 20, pi_B's record;
# update 2: c 1, e 10, a move; update 3: window (1, 20), (0, 5): c 0.5; update 4: c 0
ROWS = [(2, 1, 30), (4, 1, 30), (6, 1, 20), (8, 1, 20), (10, 0, 5), (14, 0, 5)]


def test_the_first_update_whose_window_falls_more_than_g_below_the_best(tmp_path):
    replay = load("guard_replay")
    run = replay.load_run(_run(tmp_path / "run", ROWS))
    assert replay.first_rollback(run, 0.2) == (3, 10)  # 0.5 < 1 - 0.2
    assert replay.first_rollback(run, 0.6) == (4, 14)  # 0.5 >= 0.4, then 0 < 0.4
    assert replay.first_rollback(run, 1.0) is None  # c 0 is not below 1 - 1


def test_a_fixed_anchor_run_is_skipped_with_the_reason(tmp_path, capsys):
    replay = load("guard_replay")
    fixed = _run(tmp_path / "fixed", ROWS, anchor="fixed")
    with pytest.raises(ValueError, match="not a ratchet run"):
        replay.first_rollback(replay.load_run(fixed), 0.2)
    guarded = _run(tmp_path / "ratchet", ROWS)
    assert replay.main([str(fixed), str(guarded), str(tmp_path / "nothing")]) == 0
    out, err = capsys.readouterr()
    assert "ratchet: fires at update 3 (env step 10)" in out
    assert "fixed: skipped" in err and "nothing" in err
