"""bench/during.py counts safety during training as the paper's third column does: every
training episode, the baseline's included, its env steps before the main phase's. Checked on
hand-made run directories against shares worked out by hand."""

from pathlib import Path

import pytest
from bench_scripts import load

HEADER = "episode,env,global_step,length,return,cost,success,safe\n"


def _write(folder: Path, rows: list[tuple[int, int, int]], final_window: int = 2000) -> None:
    """A phase as `fspo train` writes one: its config, its episodes, its last update's step."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "config.yaml").write_text(
        f"task: t.yaml\nalgo: fspo_m\nfinal_window: {final_window}\n")
    lines = [f"{i + 1},0,{step},100,0,0,{success},{safe}\n"
             for i, (step, success, safe) in enumerate(rows)]
    (folder / "episodes.csv").write_text(HEADER + "".join(lines))
    (folder / "updates.csv").write_text(f"update,global_step,time\n1,{rows[-1][0]},1.0\n")


def test_baseline_episodes_count_before_the_main_phase(tmp_path):
    during = load("during")
    run = tmp_path / "run"
    # baseline: 4 episodes, 1 safe, ending at env step 400
    _write(run / "baseline", [(100, 0, 0), (200, 1, 0), (300, 1, 1), (400, 1, 0)])
    # main phase: its own step count from 0; 4 episodes, all safe
    _write(run, [(100, 1, 1), (200, 1, 1), (300, 0, 1), (400, 1, 1)])
    loaded = during.load_run(run)
    steps, share, nb = during.running(loaded)
    assert nb == 4
    assert steps.tolist() == [100, 200, 300, 400, 500, 600, 700, 800]
    # safe so far: 0/1, 0/2, 1/3, 1/4, 2/5, 3/6, 4/7, 5/8
    assert share.tolist() == pytest.approx([0, 0, 1 / 3, 1 / 4, 2 / 5, 3 / 6, 4 / 7, 5 / 8])
    text = during.summary(loaded, [500, 1000])
    assert "up to 0.0005M: 40.0% of all episodes safe (5)" in text
    assert "up to 0.001M" not in text  # 1,000 env steps is past the run's end
    assert "at the end: 62.5% of all episodes safe; main phase alone 100.0%" in text
    assert "final window: 75.0% complete, 100.0% safe" in text


def test_a_run_without_a_baseline(tmp_path):
    during = load("during")
    run = tmp_path / "run"
    _write(run, [(50, 1, 0), (90, 1, 1)])
    steps, share, nb = during.running(during.load_run(run))
    assert nb == 0
    assert steps.tolist() == [50, 90]
    assert share.tolist() == [0.0, 0.5]


def test_the_final_window_is_the_runs_own(tmp_path):
    during = load("during")
    run = tmp_path / "run"
    _write(run, [(100, 1, 0), (200, 1, 1), (300, 0, 1), (400, 1, 1)], final_window=3)
    # the last 3 episodes: complete 1, 0, 1; safe 1, 1, 1
    assert "final window: 66.7% complete, 100.0% safe" in during.summary(during.load_run(run), [])
