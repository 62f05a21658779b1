"""PPO-Lagrangian's annealed limit (`lambda_anneal`, fspo.algos.ppo): lambda's rule measures
J^C against a limit falling from the phase's first J^C to h_C over a share of its updates, in
the unit of h_C; null is RCPO as printed."""

from __future__ import annotations

import csv
from types import SimpleNamespace

import pytest
import torch
from test_estimates import COSTLY_ID
from test_trainer import ALWAYS_ID, collect_and_update, toy_config

import fspo.algos.ppo as ppo
from fspo.algos import make_agent
from fspo.trainer import Trainer

H_C = 150.0
# a policy whose cost falls part of the way the schedule asks, then below it
J_C = [1150.0, 1000.0, 700.0, 300.0]


def test_the_limit_falls_linearly_to_h_c_and_stays():
    # from 1,150 to 150 over 4 updates: 250 a step
    limits = [ppo.annealed_limit(H_C, 1150.0, k, 4) for k in range(7)]
    assert limits == [1150.0, 900.0, 650.0, 400.0, 150.0, 150.0, 150.0]
    # a start under the limit: nothing to anneal
    assert ppo.annealed_limit(H_C, 100.0, 0, 4) == H_C


def lagrangian(monkeypatch, **kw):
    """A PPO-Lagrangian agent whose policy step does nothing, so only lambda's rule runs;
    4 updates of 128 steps in its 1,024-step phase are half of it."""
    monkeypatch.setattr(ppo, "reward_step", lambda agent, batch, adv: {})
    cfg = toy_config(algo="ppo_lag", h_c=H_C, total_steps=1024, lambda_lr=0.05,
                     violation_clip=1.0, **kw)
    return make_agent(cfg, 5, 2)


def lambdas(agent, costs):
    out = []
    for j in costs:
        agent.j_c = j
        metrics = ppo.ppo_update(agent, SimpleNamespace(adv_r=torch.zeros(4), adv_c=torch.zeros(4)))
        out.append((agent.lam, metrics.get("lambda_limit")))
    return out


def test_lambda_steps_against_the_moving_limit_in_the_unit_of_h_c(monkeypatch):
    # limits 1,150, 900, 650, 400; violations 0, 100, 50, -100 over 150: lambda
    # 0, 0.05 x 2/3, + 0.05 x 1/3, - 0.05 x 2/3
    got = lambdas(lagrangian(monkeypatch, lambda_anneal=0.5), J_C)
    assert [lam for lam, _ in got] == pytest.approx([0.0, 0.1 / 3, 0.05, 0.05 / 3])
    assert [limit for _, limit in got] == pytest.approx([1150.0, 900.0, 650.0, 400.0])


def test_without_an_anneal_lambda_is_rcpo_as_printed(monkeypatch):
    # every violation is over h_C: (J - 150) / 150 clipped at 1, so 0.05 an update
    got = lambdas(lagrangian(monkeypatch), J_C)
    assert [lam for lam, _ in got] == pytest.approx([0.05, 0.10, 0.15, 0.20])
    assert all(limit is None for _, limit in got)  # no lambda_limit metric


def test_a_restored_agent_goes_on_with_the_same_schedule(monkeypatch):
    first = lagrangian(monkeypatch, lambda_anneal=0.5)
    lambdas(first, J_C[:2])
    resumed = lagrangian(monkeypatch, lambda_anneal=0.5)
    resumed.load_state_dict(first.state_dict())
    # the third and fourth updates of the uninterrupted schedule (the first test's values)
    got = [value for pair in lambdas(resumed, J_C[2:]) for value in pair]
    assert got == pytest.approx([0.05, 650.0, 0.05 / 3, 400.0])
    # what a lost start and count would give: a schedule begun again at 700
    again = lagrangian(monkeypatch, lambda_anneal=0.5)
    assert [limit for _, limit in lambdas(again, J_C[2:])] == pytest.approx([700.0, 562.5])


def test_the_updates_csv_has_the_limit_only_with_an_anneal(tmp_path):
    for anneal, sub in ((0.5, "annealed"), (None, "printed")):
        cfg = toy_config(algo="ppo_lag", env_id=COSTLY_ID, h_c=5.0, lambda_anneal=anneal)
        tr = Trainer(cfg, tmp_path / sub, log=lambda s: None)
        tr.run()
        with open(tmp_path / sub / "updates.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        assert ("lambda_limit" in rows[0]) == (anneal is not None)
        if anneal is not None:
            # 256 steps of 128 per update: 2 updates, the anneal over ceil(0.5 x 2) = 1;
            # the first limit is the first J^C (cost 1 a step), the second h_C
            assert float(rows[0]["lambda_limit"]) == pytest.approx(float(rows[0]["J_C"]))
            assert float(rows[1]["lambda_limit"]) == 5.0
        tr.envs.close()


def test_lambda_holds_while_the_task_is_being_lost(monkeypatch):
    # windows of 4 episodes, tolerance 0.05: a full window of 4 successes is the best (1.0)
    agent = lagrangian(monkeypatch, lambda_hold=True, anchor_window=4, anchor_tolerance=0.05)
    agent.note_episodes([{"success": 1}] * 4)
    assert not agent.losing_task()
    assert lambdas(agent, [300.0])[0][0] == pytest.approx(0.05)  # (300 - 150) / 150, clipped
    agent.note_episodes([{"success": 0}] * 2)  # the window 1, 1, 0, 0: 0.5 < 1.0 - 0.05
    assert agent.losing_task()
    assert lambdas(agent, [300.0])[0][0] == pytest.approx(0.05)  # over the limit: held
    assert lambdas(agent, [75.0])[0][0] == pytest.approx(0.05 - 0.05 * 0.5)  # under: falls
    agent.note_episodes([{"success": 1}] * 2)  # 0, 0, 1, 1 then 0, 1, 1 ... back to 1.0
    agent.note_episodes([{"success": 1}] * 2)
    assert not agent.losing_task()
    assert lambdas(agent, [300.0])[0][0] == pytest.approx(0.075)
    restored = lagrangian(monkeypatch, lambda_hold=True, anchor_window=4, anchor_tolerance=0.05)
    restored.load_state_dict(agent.state_dict())
    restored.note_episodes([{"success": 0}] * 2)  # from the restored window: 1, 1, 0, 0
    assert restored.losing_task() and restored.best_window == 1.0


def test_without_the_hold_lambda_rises_while_the_task_is_lost(monkeypatch):
    agent = lagrangian(monkeypatch, anchor_window=4, anchor_tolerance=0.05)
    agent.note_episodes([{"success": 1}] * 4 + [{"success": 0}] * 2)
    assert agent.losing_task()  # the same window as above, but lambda_hold is off
    assert lambdas(agent, [300.0, 300.0])[-1][0] == pytest.approx(0.10)


def test_the_hold_reads_the_episodes_of_its_rollouts(tmp_path):
    # PointAlways: every one-step episode completes, so a rollout fills the 20-episode window
    # at 100%; without the hold the window is not kept at all
    for hold in (True, False):
        cfg = toy_config(algo="ppo_lag", env_id=ALWAYS_ID, h_c=5.0, lambda_hold=hold)
        tr = Trainer(cfg, tmp_path / str(hold), log=lambda s: None)
        collect_and_update(tr)
        assert (len(tr.agent.recent), tr.agent.best_window) == ((20, 1.0) if hold else (0, 0.0))
        assert not tr.agent.losing_task()
        tr.envs.close()
