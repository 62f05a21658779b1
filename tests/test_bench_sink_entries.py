"""bench/sink_entries.py: the rolling share by hand, the phases laid end to end on hand-made
episodes.csv files, the figure written, and a folder that is not a run refused."""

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
    assert sinks.phases(run) == [("baseline-ppo", [(100, True), (250, False)]),
                                 ("baseline", [(330, True)]),
                                 ("fspo", [(370, False), (420, True)])]
    out = tmp_path / "f.png"
    assert sinks.main([str(run), "--labels", "x", "-o", str(out)]) == 0
    assert out.stat().st_size > 0
    printed = capsys.readouterr().out.splitlines()
    assert printed[:3] == ["x: baseline-ppo: 2 episodes, 1 violated",
                           "x: baseline: 1 episodes, 1 violated", "x: fspo: 2 episodes, 1 violated"]


def test_a_folder_that_is_not_a_run_is_refused(tmp_path: Path, capsys) -> None:
    with pytest.raises(SystemExit):
        load("sink_entries").main([str(tmp_path)])
    assert "no episodes.csv (not a run directory of fspo train)" in capsys.readouterr().err
