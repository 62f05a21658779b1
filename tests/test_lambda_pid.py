"""PPO-Lagrangian's PID lambda (`lambda_kp`, `lambda_kd`; fspo.algos.ppo.PIDLambda, Stooke et
al. 2020): the integral is RCPO's projected ascent, the proportional and derivative terms are
worked by hand below; both gains 0 is today's rule exactly."""

from __future__ import annotations

import pytest
from test_lambda_anneal import lagrangian, lambdas

import fspo.algos.ppo as ppo
from fspo.config import ConfigError, TrainConfig


def test_with_both_gains_zero_lambda_is_the_projected_ascent():
    pid = ppo.PIDLambda(0.0, 0.05, 0.0, 0.0, delay=2, ema=0.5)
    got = [pid.step(v, 9.9) for v in (1.0, 1.0, -0.5, -1.0, -1.0)]
    assert got == pytest.approx([0.05, 0.10, 0.075, 0.025, 0.0])  # max(0, lam + 0.05 v)
    assert (pid.p, pid.level, list(pid.levels)) == (0.0, 0.0, [0.0])  # the other terms idle


def test_the_pid_terms_by_hand():
    # lr 0.05, kp 0.5, kd 0.2, a derivative over 2 updates, EMA weight 0.5; (violation, level):
    # 1: I 0.05, P 0.5, L 1.0, rise 1.0 - 0 = 1.0:     0.05 + 0.25 + 0.2        = 0.5
    # 2: I 0.10, P 0.75, L 1.5, rise 1.5 - 0 = 1.5:    0.10 + 0.375 + 0.3       = 0.775
    # 3: I 0.075, P 0.125, L 1.0, rise 1.0 - 1.0 = 0:  0.075 + 0.0625           = 0.1375
    # 4: I 0.025, P -0.4375, L 0.5, falls: 0:          max(0, 0.025 - 0.21875)  = 0
    pid = ppo.PIDLambda(0.0, 0.05, 0.5, 0.2, delay=2, ema=0.5)
    got = [pid.step(v, lvl) for v, lvl in ((1.0, 2.0), (1.0, 2.0), (-0.5, 0.5), (-1.0, 0.0))]
    assert got == pytest.approx([0.5, 0.775, 0.1375, 0.0])
    assert pid.integral == pytest.approx(0.025)  # the integral alone would still price cost


def test_the_agent_steps_it_on_j_c_and_a_restored_one_goes_on(monkeypatch):
    # h_C 150, clip 1: J^C 450 -> violation 1, level 3; 75 -> -0.5, 0.5
    agent = lagrangian(monkeypatch, lambda_kp=0.5, lambda_kd=0.2, lambda_d_delay=2,
                       lambda_pid_ema=0.5)
    first = [lam for lam, _ in lambdas(agent, [450.0, 450.0])]
    # 1: I 0.05, P 0.5, L 1.5, rise 1.5: 0.05 + 0.25 + 0.3 = 0.6
    # 2: I 0.10, P 0.75, L 2.25, rise 2.25: 0.10 + 0.375 + 0.45 = 0.925
    assert first == pytest.approx([0.6, 0.925])
    restored = lagrangian(monkeypatch, lambda_kp=0.5, lambda_kd=0.2, lambda_d_delay=2,
                          lambda_pid_ema=0.5)
    restored.load_state_dict(agent.state_dict())
    # 3 on both: I 0.075, P 0.125, L 1.375, rise 1.375 - 1.5 < 0: 0.075 + 0.0625 = 0.1375;
    # a lost state would start P, L and the delay line at 0 again: 0.075 - 0.125 + 0.05 = 0
    assert [lam for lam, _ in lambdas(restored, [75.0])] == pytest.approx([0.1375])
    assert [lam for lam, _ in lambdas(agent, [75.0])] == pytest.approx([0.1375])


def test_a_checkpoint_from_before_the_pid_continues_its_integral(monkeypatch):
    old = lagrangian(monkeypatch)
    lambdas(old, [450.0, 450.0])  # lambda 0.10
    state = old.state_dict()
    del state["pid"]
    restored = lagrangian(monkeypatch)
    restored.load_state_dict(state)
    assert [lam for lam, _ in lambdas(restored, [450.0])] == pytest.approx([0.15])


def test_the_hold_keeps_the_p_and_d_terms_from_raising_lambda(monkeypatch):
    agent = lagrangian(monkeypatch, lambda_hold=True, anchor_window=4, anchor_tolerance=0.05,
                       lambda_kp=0.5, lambda_kd=0.2, lambda_d_delay=2, lambda_pid_ema=0.5)
    agent.note_episodes([{"success": 1}] * 4 + [{"success": 0}] * 2)
    assert agent.losing_task()
    # unheld it would be 0.6 (above); held, the integral gets min(1, 0) = 0 and lambda stays 0
    assert [lam for lam, _ in lambdas(agent, [450.0])] == pytest.approx([0.0])


@pytest.mark.parametrize("algo", ["fspo_m", "ppo", "sac_lag"])
def test_the_gains_are_for_the_runs_own_ppo_lagrangian(algo):
    with pytest.raises(ConfigError, match="lambda_kp is a gain of"):
        TrainConfig(algo=algo, lambda_kp=0.5)
    with pytest.raises(ConfigError, match="lambda_kd is a gain of"):
        TrainConfig(algo=algo, lambda_kd=0.5)
    cfg = TrainConfig(algo=algo, baseline_lambda_kp=0.5, baseline_lambda_kd=0.05)
    assert (cfg.baseline_lambda_kp, cfg.baseline_lambda_kd) == (0.5, 0.05)
    assert TrainConfig(algo="ppo_lag", lambda_kp=0.5).lambda_kp == 0.5


def test_the_updates_csv_has_the_integral_only_with_the_pid(tmp_path):
    import csv

    from test_estimates import COSTLY_ID
    from test_trainer import toy_config

    from fspo.trainer import Trainer

    for kp, sub in ((0.5, "pid"), (0.0, "printed")):
        cfg = toy_config(algo="ppo_lag", env_id=COSTLY_ID, h_c=5.0, lambda_kp=kp)
        tr = Trainer(cfg, tmp_path / sub, log=lambda s: None)
        tr.run()
        with open(tmp_path / sub / "updates.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        assert ("lambda_i" in rows[0]) == (kp > 0)
        if kp > 0:  # the proportional term is on top of the integral, here above the limit
            assert all(float(r["lambda"]) >= float(r["lambda_i"]) for r in rows)
            assert float(rows[-1]["lambda"]) > float(rows[-1]["lambda_i"])
        tr.envs.close()
