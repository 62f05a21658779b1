"""bench/staged.py: what `baseline_algo: staged` gives for a run trained with `auto`, through the
default code path. Where auto fell back to reward-only PPO, that pi_B is the reward-only stage
(copied, not trained again) and the Lagrangian stage trains from it for the rest of
baseline_steps."""

import csv
import sys

import yaml
from bench_scripts import load
from test_trainer import ALWAYS_ID, toy_config

import fspo.runs as runs
import fspo.trainer as trainer_module


def _last_step(path) -> int:
    with open(path, newline="") as fh:
        return int(float(list(csv.DictReader(fh))[-1]["global_step"]))


def _auto_run(run, monkeypatch) -> None:
    """auto, its try refused (no share of 100% is >= 1.01): reward-only PPO is pi_B, stopped
    once its one-step episodes fill the window (one rollout: 2 x 64 = 128 steps)."""
    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", 1.01)
    cfg = toy_config(env_id=ALWAYS_ID, algo="fspo_m", baseline_algo="auto", total_steps=128,
                     baseline_steps=512, baseline_stop=0.9)
    trainer_module.train(cfg, run, log=lambda s: None)
    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", 0.5)
    monkeypatch.setattr(runs, "FREE_ON_RESUME", runs.FREE_ON_RESUME)  # the script widens it


def test_staged_trains_its_stages_with_the_settings_given(tmp_path, monkeypatch) -> None:
    run, out = tmp_path / "run", tmp_path / "out"
    _auto_run(run, monkeypatch)
    monkeypatch.setattr(sys, "argv", ["staged.py", str(run), str(out),
                                      "--set", "baseline_lambda_anneal=0.25",
                                      "--set", "baseline_lambda_hold=true"])
    load("staged").main()
    stage = yaml.safe_load((out / "baseline" / "config.yaml").read_text())
    assert (stage["algo"], stage["lambda_anneal"], stage["lambda_hold"]) == ("ppo_lag", 0.25, True)
    with open(out / "baseline" / "updates.csv", newline="") as fh:
        assert "lambda_limit" in next(csv.reader(fh))  # the annealed stage's column


def test_staged_reuses_autos_reward_only_pi_b_and_trains_the_rest(tmp_path, monkeypatch,
                                                                  capsys) -> None:
    run, out = tmp_path / "run", tmp_path / "out"
    # auto, its try refused (no share of 100% is >= 1.01): reward-only PPO is pi_B, stopped
    # once its one-step episodes fill the window (one rollout: 2 x 64 = 128 steps)
    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", 1.01)
    cfg = toy_config(env_id=ALWAYS_ID, algo="fspo_m", baseline_algo="auto", total_steps=128,
                     baseline_steps=512, baseline_stop=0.9)
    trainer_module.train(cfg, run, log=lambda s: None)
    assert yaml.safe_load((run / "baseline" / "config.yaml").read_text())["algo"] == "ppo"
    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", 0.5)
    monkeypatch.setattr(runs, "FREE_ON_RESUME", runs.FREE_ON_RESUME)  # the script widens it
    monkeypatch.setattr(sys, "argv", ["staged.py", str(run), str(out)])
    load("staged").main()
    said = capsys.readouterr().out
    # the copy, not trained again: resumed at its stop, which holds there at once
    assert "baseline ppo: resumed at step 128" in said and "stopped at 128 of 512" in said
    copied = (out / "baseline-ppo" / "episodes.csv").read_bytes()
    assert copied == (run / "baseline" / "episodes.csv").read_bytes()
    assert yaml.safe_load((out / "baseline" / "config.yaml").read_text())["algo"] == "ppo_lag"
    assert _last_step(out / "baseline" / "updates.csv") == 512 - 128
    assert "PPO-Lagrangian from its policy for the other 384" in said
    assert f"{out / 'baseline'} (ppo_lag): last 100: complete 100%" in said
