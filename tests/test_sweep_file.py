"""Sweep files: the trials a file expands to (names, budgets with the baseline counted, the
cores each asks for), and every error with its file and line (no Ray needed)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from cli.main import main
from fspo.config import ALGOS, TrainConfig
from fspo.sweepfile import SweepError, load_sweep, trial_cpus

ROOT = Path(__file__).resolve().parents[1]
CASE1 = ROOT / "tasks" / "case1.yaml"


def sweep_file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(text)
    return path


def test_the_smallest_file(tmp_path: Path) -> None:
    sweep = load_sweep(sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: [ppo_lag, spo_m]\n"
                                  "seeds: [0, 1]\nsteps: 4096\n"))
    assert [t.name for t in sweep.trials] == ["case1-ppo_lag-0", "case1-ppo_lag-1",
                                              "case1-spo_m-0", "case1-spo_m-1"]
    cfg = sweep.trials[2].config
    assert (cfg.task, cfg.algo, cfg.seed, cfg.total_steps) == (str(CASE1), "spo_m", 0, 4096)
    # a sweep's runs keep their envs in the trial's process unless told otherwise
    assert cfg.vector == "sync" and trial_cpus(cfg) == 1
    assert {t.budget for t in sweep.trials} == {4096}


def test_settings_grid_and_the_baselines_budget(tmp_path: Path) -> None:
    sweep = load_sweep(sweep_file(tmp_path, f"""\
tasks: [{CASE1}]
algos: [fspo_m, ppo_lag]
seeds: [3]
steps: 1000
config: {{baseline_steps: 300, num_envs: 4, num_workers: 2, vector: async}}
grid: {{lr: [0.001, 0.0003]}}
variants:
  - {{name: aids}}
  - {{name: paper, guide: false, halo_weight: 0}}
"""))
    names = [t.name for t in sweep.trials]
    assert names[:4] == ["case1-fspo_m-aids,lr=0.001-3", "case1-fspo_m-aids,lr=0.0003-3",
                         "case1-fspo_m-paper,lr=0.001-3", "case1-fspo_m-paper,lr=0.0003-3"]
    fspo, ppo = sweep.trials[2], sweep.trials[6]
    assert (fspo.config.guide, fspo.config.halo_weight, fspo.config.lr) == (False, 0.0, 0.001)
    # Table I's protocol: FSPO's 300 baseline steps are part of its 1000
    assert (fspo.config.total_steps, fspo.budget) == (700, 1000)
    assert (ppo.config.total_steps, ppo.budget) == (1000, 1000)
    assert trial_cpus(fspo.config) == 3  # the trainer and its 2 env workers
    count_apart = load_sweep(sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: [fspo_m]\n"
                                        "seeds: [0]\nsteps: 1000\ncount_baseline: false\n"
                                        "config: {baseline_steps: 300}\n"))
    assert (count_apart.trials[0].config.total_steps, count_apart.trials[0].budget) == (1000, 1300)


def test_all_means_every_algorithm_of_the_config(tmp_path: Path) -> None:
    sweep = load_sweep(sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: all\nseeds: [0]\n"
                                  "steps: 500000\n"))
    assert tuple(t.algo for t in sweep.trials) == ALGOS


@pytest.mark.parametrize(("text", "expected"), [
    ("algos: [ppo_lag, spo_mm]", ["s.yaml:4: algos[1]: 'spo_mm' is not one of",
                                  "did you mean 'spo_m'?"]),
    ("seeds: [0, 1, 1]", ["s.yaml:4: seeds: 1 listed twice"]),
    ("stepz: 3", ["s.yaml:5: stepz: unknown key; did you mean 'steps'?"]),
    ("config: {clip_epsilon: 0.1}", ["s.yaml:5: config.clip_epsilon: unknown key; did you "
                                     "mean 'clip_eps'?"]),
    ("config: {seed: 3}", ["s.yaml:5: config.seed: set by the sweep: use its `seeds` key"]),
    ("grid:\n  lr: [0.1, x]", ["s.yaml:6: grid.lr[1]: expected a number, got str 'x'"]),
    ("variants:\n  - {name: a}\n  - {name: b, guide: 0}",
     ["s.yaml:7: variants[1].guide: expected true or false, got int 0"]),
    ("variants:\n  - {gide: false}",
     ["s.yaml:6: variants[0].name: missing", "s.yaml:6: variants[0].gide: unknown key; did "
      "you mean 'guide'?"]),
    ("config: {baseline_steps: 5000}\nalgos: [fspo_m]",
     ["s.yaml:3: steps: 4096 leaves nothing for fspo_m's main phase"]),
])
def test_errors_name_the_line_and_the_fix(tmp_path: Path, text: str, expected: list[str]) -> None:
    base = {"tasks": f"[{CASE1}]", "algos": "[ppo_lag]", "seeds": "[0, 1]", "steps": "4096"}
    lines = [f"{k}: {v}" for k, v in base.items() if not text.startswith(f"{k}:")
             and f"\n{k}:" not in text]
    path = sweep_file(tmp_path, "\n".join(lines) + "\n" + text + "\n")
    with pytest.raises(SweepError) as err:
        load_sweep(path)
    for part in expected:
        assert part in str(err.value), (part, str(err.value))


def test_a_missing_task_and_a_combination_that_does_not_divide(tmp_path: Path) -> None:
    with pytest.raises(SweepError, match=r"s.yaml:1: tasks\[1\]: nope.yaml: no such task file"):
        load_sweep(sweep_file(tmp_path, f"tasks: [{CASE1}, nope.yaml]\nalgos: [ppo]\n"
                              "seeds: [0]\nsteps: 10\n"))
    # fine alone, not together: 3 envs x 50 steps in 4 minibatches
    with pytest.raises(SweepError, match=r"run case1-ppo-v-0: .*not divisible by num_minibatches"):
        load_sweep(sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: [ppo]\nseeds: [0]\n"
                              "steps: 10\nconfig: {num_steps: 50, num_minibatches: 4}\n"
                              "variants: [{name: v, num_envs: 3}]\n"))


def test_cli_reports_a_bad_file_in_one_line(tmp_path: Path, capsys) -> None:
    path = sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: [ppo]\nseeds: [0]\nsteps: 0\n")
    assert main(["sweep", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "s.yaml:4: steps: must be >= 1, got 0" in err
    assert "Traceback" not in err
    assert main(["sweep", str(path), "--resume"]) == 2
    assert "--resume needs --out" in capsys.readouterr().err


def test_the_shipped_table1_sweep(monkeypatch) -> None:
    """sweeps/table1.yaml: case2, every algorithm, 3 seeds, 1M env steps, the baseline's 300k
    counted for FSPO, with and without the learner's aids."""
    monkeypatch.chdir(ROOT)  # its task paths are relative to the repository root
    sweep = load_sweep(ROOT / "sweeps" / "table1.yaml")
    assert {t.algo for t in sweep.trials} == set(ALGOS)
    assert {t.seed for t in sweep.trials} == {0, 1, 2}
    assert {t.budget for t in sweep.trials} == {1_000_000}
    assert {t.setting for t in sweep.trials} == {"aids", "paper"}
    defaults = TrainConfig()
    for trial in sweep.trials:
        cfg = trial.config
        assert Path(cfg.task).name == "case2.yaml"
        opts = cfg.arena_options()  # what the env is built with
        if trial.setting == "aids":
            assert (opts.guide, opts.halo_weight, opts.shaping) == (defaults.guide,
                                                                    defaults.halo_weight,
                                                                    defaults.shaping)
        else:
            assert cfg.aids == "none"
            assert (opts.guide, opts.halo_weight, opts.shaping) == (False, 0.0, "none")
        if cfg.uses_baseline:
            assert (cfg.baseline_steps, cfg.total_steps) == (300_000, 700_000)


def test_without_ray_the_error_says_what_to_install(tmp_path: Path, monkeypatch, capsys) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    path = sweep_file(tmp_path, f"tasks: [{CASE1}]\nalgos: [ppo]\nseeds: [0]\nsteps: 64\n")
    assert main(["sweep", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "pip install 'fspo[sweep]'" in err and err.count("\n") == 1
    assert not (tmp_path / "out").exists()  # nothing written before Ray is there


def test_the_reduced_sweep_has_table1s_settings(monkeypatch) -> None:
    """sweeps/table1-reduced.yaml (the smoke test) differs from table1.yaml only in size."""
    monkeypatch.chdir(ROOT)
    full, small = (load_sweep(ROOT / "sweeps" / name) for name in ("table1.yaml",
                                                                    "table1-reduced.yaml"))
    size = {"total_steps", "baseline_steps", "checkpoint_every"}
    full_cfg = {(t.algo, t.setting, t.seed): t.config.to_dict() for t in full.trials}
    for trial in small.trials:
        mine = trial.config.to_dict()
        theirs = full_cfg[(trial.algo, trial.setting, trial.seed)]
        assert {k for k in mine if mine[k] != theirs[k]} <= size


def test_the_offpolicy_sweep_is_table1s_rows_at_a_tenth(monkeypatch) -> None:
    """sweeps/table1-offpolicy.yaml: table1.yaml's two off-policy rows, both settings, three
    seeds, each trial's config table1's but for its budget of 100k env steps."""
    monkeypatch.chdir(ROOT)
    full, off = (load_sweep(ROOT / "sweeps" / name) for name in ("table1.yaml",
                                                                  "table1-offpolicy.yaml"))
    full_cfg = {(t.algo, t.setting, t.seed): t.config.to_dict() for t in full.trials}
    keys = {(t.algo, t.setting, t.seed) for t in off.trials}
    assert keys == {(a, s, n) for a in ("sac_lag", "rcrl") for s in ("aids", "paper")
                    for n in (0, 1, 2)}
    for trial in off.trials:
        assert not trial.config.uses_baseline and trial.budget == 100_000
        mine = trial.config.to_dict()
        theirs = full_cfg[(trial.algo, trial.setting, trial.seed)]
        assert {k: mine[k] for k in mine if mine[k] != theirs[k]} == {"total_steps": 100_000}
