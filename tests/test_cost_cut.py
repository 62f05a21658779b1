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


@pytest.mark.parametrize(("cut", "share_of_j"), [(0.25, 13 / 16), (None, 4 / 16)])
def test_step_3_aims_at_the_step_limit(tmp_path, monkeypatch, cut, share_of_j):
    """Cost 1 at each of 16 steps: J_C = 16 against h_C = 4, so a quarter of the excess is
    16 - 3 = 13. C-hat gets J_C and its limit in the critic's unit; their ratio is the scale's
    free figure."""
    seen = calls_of(monkeypatch, "cost_surrogate")
    cfg = toy_config(algo="spo_m", env_id=COSTLY_ID, num_steps=16, num_minibatches=2, h_c=4.0,
                     proj_cost_cut=cut)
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
