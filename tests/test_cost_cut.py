"""proj_cost_cut (issue 9): step 3's C-hat aims at J_C - f (J_C - h_C) while J_C exceeds h_C,
and at h_C itself otherwise or without the option; the multiplier's rule still sees h_C."""

from __future__ import annotations

import pytest
from test_centred_surrogates import calls_of
from test_estimates import COSTLY_ID
from test_trainer import collect_and_update, toy_config

import fspo.algos.fspo as fspo_algo
from fspo.config import ConfigError, TrainConfig
from fspo.trainer import Trainer


@pytest.mark.parametrize(("j_c", "h_c", "cut", "expected"), [
    (1140.0, 150.0, 0.25, 892.5),  # 1140 - 990 / 4: a quarter of the excess
    (1140.0, 150.0, 1.0, 150.0),  # all of it: eq. 17's own limit
    (100.0, 150.0, 0.25, 150.0),  # a met limit is the limit
    (1140.0, 150.0, None, 150.0),  # the default
])
def test_step_limit_by_hand(j_c, h_c, cut, expected):
    assert fspo_algo.step_limit(j_c, h_c, cut) == pytest.approx(expected)


@pytest.mark.parametrize(("j_c", "h_c", "floor", "expected"), [
    (1010.0, 970.0, 0.05, 970.0),  # excess 40 under 0.05 x 970 = 48.5: all of it
    (1010.0, 970.0, 0.01, 1000.0),  # 9.7 is under the cut's 10: the cut's share
    (1140.0, 150.0, 0.05, 892.5),  # far over: the cut's 247.5 against the floor's 7.5
    (160.0, 150.0, 0.05, 152.5),  # 7.5 against the cut's 2.5
    (140.0, 150.0, 0.05, 150.0),  # a met limit is the limit
])
def test_step_limit_with_a_floor_by_hand(j_c, h_c, floor, expected):
    assert fspo_algo.step_limit(j_c, h_c, 0.25, floor) == pytest.approx(expected)


def test_the_cut_at_a_steady_drift_settles_over_the_limit_and_the_floor_reaches_it():
    """Step 1 adds 8 to J_C each update and step 3 meets its aim: J_C settles at
    h_C + 8 / 0.25 = h_C + 32 under the cut alone, at h_C + 8 with a floor over 8 / h_C."""
    for floor, settled in ((None, 132.0), (0.1, 108.0)):
        j_c = 300.0
        for _ in range(200):
            j_c = fspo_algo.step_limit(j_c + 8.0, 100.0, 0.25, floor)
        assert j_c + 8.0 == pytest.approx(settled)


def test_a_floor_without_a_cut_is_refused():
    with pytest.raises(ConfigError, match=r"proj_cost_floor .* set proj_cost_cut"):
        TrainConfig(proj_cost_cut=None, proj_cost_floor=0.05)
    assert TrainConfig(proj_cost_floor=0.05).proj_cost_floor == 0.05


@pytest.mark.parametrize(("cut", "floor", "share_of_j"),
                         [(0.25, None, 13 / 16), (None, None, 4 / 16), (0.25, 1.0, 12 / 16)])
def test_step_3_aims_at_the_step_limit(tmp_path, monkeypatch, cut, floor, share_of_j):
    """Cost 1 at each of 16 steps: J_C = 16 against h_C = 4, so a quarter of the excess is
    16 - 3 = 13, and with a floor of the whole h_C 16 - 4 = 12. C-hat gets J_C and its limit
    in the critic's unit; their ratio is the scale's free figure."""
    seen = calls_of(monkeypatch, "cost_surrogate")
    cfg = toy_config(algo="spo_m", env_id=COSTLY_ID, num_steps=16, num_minibatches=2, h_c=4.0,
                     proj_cost_cut=cut, proj_cost_floor=floor)
    tr = Trainer(cfg, tmp_path, log=lambda s: None)
    collect_and_update(tr)
    tr.envs.close()
    assert tr.agent.j_c == pytest.approx(16.0)
    (_, j_c, _, h_c, *_), = seen  # (batch, J_C, eta, h, gamma, centre) in the critic's unit
    assert h_c / j_c == pytest.approx(share_of_j)
    assert tr.agent.h_c == 4.0  # the run's limit is unchanged


@pytest.mark.parametrize("bad", [0.0, -0.5, 1.5])
def test_a_cut_outside_0_1_is_refused(bad):
    with pytest.raises(ConfigError, match="proj_cost_cut"):
        TrainConfig(proj_cost_cut=bad)
