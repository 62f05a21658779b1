"""bench/sink_entries.py: the rolling share by hand, the phases laid end to end on hand-made
episodes.csv files, the figure written, and a folder that is not a run refused."""

import os
from pathlib import Path

import pytest
from bench_scripts import load

HEADER = "episode,global_step,violation\n"


def write(path: Path, rows: list[tuple[int, int]]) -> None:
    path.mkdir(parents=True, exist_ok=True)
    lines = [f"{i},{step},{v}\n" for i, (step, v) in enumerate(rows, 1)]
    (path / "episodes.csv").write_text(HEADER + "".join(lines), encoding="utf-8")


def test_rolling_share_by_hand() -> None:
    share = load("sink_entries").rolling_share
    # window 2: [1/1, 1/2, 0/2, 1/2, 2/2]
    assert share([True, False, False, True, True], 2) == [1.0, 0.5, 0.0, 0.5, 1.0]
    assert share([], 3) == []


def test_phases_are_laid_end_to_end_and_drawn(tmp_path: Path, capsys) -> None:
    sinks = load("sink_entries")
    run = tmp_path / "run"
    write(run / "baseline-ppo", [(100, 1), (250, 0)])
    write(run / "baseline", [(80, 1)])
    write(run, [(40, 0), (90, 1)])
    os.utime(run / "baseline-ppo" / "episodes.csv", (1000, 1000))  # written first
    os.utime(run / "baseline" / "episodes.csv", (2000, 2000))
    assert sinks.phases(run) == [("baseline-ppo", [(100, True), (250, False)]),
                                 ("baseline", [(330, True)]),
                                 ("fspo", [(370, False), (420, True)])]
    out = tmp_path / "f.png"
    assert sinks.main([str(run), "--labels", "x", "-o", str(out)]) == 0
    assert out.stat().st_size > 0
    printed = capsys.readouterr().out.splitlines()
    assert printed[:3] == ["x: baseline-ppo: 2 episodes, 1 violated",
                           "x: baseline: 1 episodes, 1 violated", "x: fspo: 2 episodes, 1 violated"]
    # staged whose Lagrangian stage was not kept: baseline/ is the reward-only stage, first
    os.rename(run / "baseline-ppo", run / "baseline-ppo_lag")
    os.utime(run / "baseline-ppo_lag" / "episodes.csv", (3000, 3000))
    assert [name for name, _ in sinks.phases(run)] == ["baseline", "baseline-ppo_lag", "fspo"]
    assert sinks.phases(run)[1][1] == [(180, True), (330, False)]


def test_a_folder_that_is_not_a_run_is_refused(tmp_path: Path, capsys) -> None:
    with pytest.raises(SystemExit):
        load("sink_entries").main([str(tmp_path)])
    assert "no episodes.csv (not a run directory of fspo train)" in capsys.readouterr().err
