"""`fspo table` on hand-made run directories: Table I's rates, the spread over seeds, steps to
90% completion with the baseline's steps counted, grouping by task, algorithm and setting,
and the three output formats, against figures worked out by hand below."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest
import yaml

from cli.main import main
from fspo.runset import find_runs, group_runs, load_run
from fspo.table import build_table, steps_to_rate, to_csv, to_latex, to_markdown

EP = "episode,global_step,success,safe,cost\n"
UP = "update,global_step,time\n"


def phase(d: Path, episodes: list[tuple[int, int, int]], last_step: int, seconds: float,
          config: dict | None = None) -> None:
    """A phase directory: episodes as (global_step, success, safe), one update row."""
    d.mkdir(parents=True, exist_ok=True)
    rows = "".join(f"{i + 1},{s},{ok},{safe},1.0\n" for i, (s, ok, safe) in enumerate(episodes))
    (d / "episodes.csv").write_text(EP + rows)
    (d / "updates.csv").write_text(UP + f"1,{last_step},{seconds}\n")
    (d / "config.yaml").write_text(yaml.safe_dump(config or {"algo": "ppo"}))


def cfg(algo: str, seed: int, **more) -> dict:
    return {"task": "/somewhere/tasks/case2.yaml", "algo": algo, "seed": seed,
            "final_window": 4, "total_steps": 30, "vector": "sync", "guide": True, **more}


@pytest.fixture
def sweep(tmp_path: Path) -> Path:
    root = tmp_path / "sweep"
    # FSPO_M seed 0 with its own baseline (4 episodes, 40 steps, 60 s), then 6 main episodes
    a = root / "case2-fspo_m-0"
    phase(a / "baseline", [(10, 0, 0), (20, 0, 1), (30, 1, 0), (40, 1, 1)], 40, 60.0)
    phase(a, [(5, 1, 1), (10, 1, 0), (15, 0, 1), (20, 1, 1), (25, 1, 1), (30, 1, 1)], 30, 120.0,
          cfg("fspo_m", 0))
    # seed 1: every baseline episode unsafe and incomplete, the main phase never twice in a row
    b = root / "case2-fspo_m-1"
    phase(b / "baseline", [(10, 0, 0), (20, 0, 0)], 20, 30.0)
    phase(b, [(5, 1, 1), (10, 0, 1), (15, 1, 1), (20, 0, 0), (25, 1, 1)], 30, 90.0,
          cfg("fspo_m", 1))
    # PPO-Lagrangian, no baseline: 3 episodes (fewer than the final window of 4)
    phase(root / "case2-ppo_lag-0", [(8, 1, 1), (16, 1, 1), (24, 0, 1)], 24, 30.0,
          cfg("ppo_lag", 0))
    # the same algorithm without the guide: another setting, its own row
    phase(root / "case2-ppo_lag-noguide-0", [(8, 0, 0), (16, 1, 1)], 16, 60.0,
          cfg("ppo_lag", 0, guide=False))
    return root


def test_steps_to_rate_is_the_first_full_window_at_the_rate() -> None:
    rows = [{"global_step": s, "success": ok} for s, ok in [(1, 1), (2, 0), (3, 1), (4, 1)]]
    assert steps_to_rate(rows, "success", 0.9, 2) == 4  # windows (1,0) (0,1) (1,1)
    assert steps_to_rate(rows, "success", 0.5, 2) == 2  # the first window already reaches 0.5
    assert steps_to_rate(rows, "success", 0.9, 5) is None  # fewer episodes than the window
    assert steps_to_rate(rows, "success", 0.75, 4) == 4


def test_runs_are_found_under_a_sweep_and_grouped_by_setting(sweep: Path) -> None:
    runs = [load_run(p) for p in find_runs([sweep])]
    # a run's baseline/ is part of it, not a run
    assert [r.path.name for r in runs] == ["case2-fspo_m-0", "case2-fspo_m-1", "case2-ppo_lag-0",
                                           "case2-ppo_lag-noguide-0"]
    groups = group_runs(runs)
    assert [(g.task, g.algo, g.setting, g.seeds) for g in groups] == [
        ("case2", "fspo_m", "", [0, 1]),  # no other setting of fspo_m: nothing to name
        ("case2", "ppo_lag", "guide=True", [0]),
        ("case2", "ppo_lag", "guide=False", [0]),
    ]


def test_a_run_from_before_a_field_existed_pools_at_its_default(tmp_path: Path) -> None:
    """A config without `aids` (written before the field) is the default's run (aids: map):
    it pools with today's seed that says `aids: map`, and not with one that says `none`."""
    new = {**cfg("sac_lag", 1), "aids": "map"}
    old = cfg("sac_lag", 0)
    assert "aids" not in old
    none = {**cfg("sac_lag", 2), "aids": "none"}
    for name, c in (("old-0", old), ("new-1", new), ("none-2", none)):
        phase(tmp_path / name, [(8, 1, 1)], 8, 10.0, c)
    groups = group_runs([load_run(tmp_path / n) for n in ("old-0", "new-1", "none-2")])
    assert [(g.setting, g.seeds) for g in groups] == [("aids=map", [0, 1]), ("aids=none", [2])]


def test_a_field_whose_default_changed_reads_as_it_ran_before_it_existed(tmp_path: Path) -> None:
    """A config without `anchor` or `baseline_algo` ran with a fixed anchor and a reward-only
    PPO pi_B (the behaviour before either field), whatever their defaults are today."""
    old = cfg("fspo_m", 0)
    fixed = {**cfg("fspo_m", 1), "anchor": "fixed", "baseline_algo": "ppo"}
    ratchet = {**cfg("fspo_m", 2), "anchor": "ratchet", "baseline_algo": "ppo"}
    for name, c in (("old-0", old), ("fixed-1", fixed), ("ratchet-2", ratchet)):
        phase(tmp_path / name, [(8, 1, 1)], 8, 10.0, c)
    groups = group_runs([load_run(tmp_path / n) for n in ("old-0", "fixed-1", "ratchet-2")])
    assert sorted(g.seeds for g in groups) == [[0, 1], [2]]


def test_rates_against_hand_computed_figures(sweep: Path) -> None:
    table = build_table([load_run(p) for p in find_runs([sweep])], window=2)
    rows = {(r.algo, r.setting): r for r in table.rows}
    fspo = rows[("fspo_m", "")]
    assert fspo.seeds == 2
    # final window = the main phase's last 4 episodes: seed 0 success 0,1,1,1 and safe 1,1,1,1;
    # seed 1 success 0,1,0,1 and safe 1,1,0,1
    assert fspo.final_completion.mean == pytest.approx((0.75 + 0.5) / 2)
    assert (fspo.final_completion.low, fspo.final_completion.high) == (0.5, 0.75)
    assert fspo.final_safety.mean == pytest.approx((1.0 + 0.75) / 2)
    # during training, baseline included: seed 0 (2 + 5) / 10, seed 1 (0 + 4) / 7
    assert fspo.training_safety.mean == pytest.approx((0.7 + 4 / 7) / 2)
    assert fspo.training_safety.low == pytest.approx(4 / 7)
    # window 2: seed 0's whole run succeeds at its 3rd and 4th episodes, the baseline's at
    # steps 30 and 40, so 40; seed 1 never twice in a row
    assert (fspo.steps_to_90.mean, fspo.steps_to_90.count) == (40, 1)
    # env steps: baseline + main; minutes: (60 + 120) / 60 and (30 + 90) / 60
    assert (fspo.env_steps.low, fspo.env_steps.high) == (50, 70)
    assert fspo.minutes.mean == pytest.approx(2.5)
    ppo = rows[("ppo_lag", "guide=True")]
    # fewer episodes than the window: all of them; no baseline
    assert ppo.final_completion.mean == pytest.approx(2 / 3) and ppo.final_safety.mean == 1.0
    assert ppo.training_safety.mean == 1.0 and ppo.steps_to_90.mean == 16
    assert rows[("ppo_lag", "guide=False")].training_safety.mean == 0.5
    assert "baseline pi_B included" in table.caption and "last 4 training" in table.caption


def test_three_formats(sweep: Path) -> None:
    table = build_table([load_run(p) for p in find_runs([sweep])], window=2)
    md = to_markdown(table)
    assert md.splitlines()[0].startswith("| task | algorithm | setting | seeds | final safety")
    assert "| case2 | fspo_m |  | 2 | 87.5% [75.0, 100.0] | 62.5% [50.0, 75.0] |" in md
    assert "| 40 (1/2) | 60 | 2.5 min [2.0, 3.0] |" in md
    rows = list(csv.DictReader(io.StringIO(to_csv(table))))
    assert rows[0]["final_completion_mean"] == "0.625" and rows[0]["steps_to_90_seeds"] == "1"
    assert rows[2]["setting"] == "guide=False" and rows[2]["seeds"] == "1"
    tex = to_latex(table)
    for part in (r"\toprule", r"\midrule", r"\bottomrule", r"fspo\_m", r"87.5\% [75.0, 100.0]",
                 r"\caption{Safety"):
        assert part in tex, part


def test_cli_writes_by_suffix_and_refuses_the_rest(sweep: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "t.csv"
    assert main(["table", str(sweep), "-o", str(out), "--window", "2"]) == 0
    assert out.read_text().startswith("task,algo,setting,seeds,final_safety_mean")
    assert main(["table", str(sweep / "case2-ppo_lag-0")]) == 0
    text = capsys.readouterr().out
    assert "| case2 | ppo_lag | 1 | 100.0% | 66.7% | 100.0% |" in text  # one run: no setting
    assert main(["table", str(sweep), "-o", str(tmp_path / "t.txt")]) == 2
    err = capsys.readouterr().err
    assert "t.txt" in err and "table.md" in err and "Traceback" not in err
    assert main(["table", str(tmp_path / "nothing")]) == 2
    assert "no such directory" in capsys.readouterr().err
