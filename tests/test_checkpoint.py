"""Save, load, resume: a resumed run continues exactly as an uninterrupted one; unusable files
give one clear CheckpointError naming the file."""

from __future__ import annotations

import pickle

import pytest
import torch
from test_trainer import toy_config

from fspo.networks import Policy
from fspo.runs import CHECKPOINT, POLICY, CheckpointError, load_checkpoint, save_checkpoint
from fspo.trainer import TrainError, Trainer, train


def quiet(_: str) -> None:
    pass


def dies_at_update(tr: Trainer, n: int) -> Trainer:
    """The trainer, made to stop as if killed (KeyboardInterrupt) in its n-th update."""
    real_update, calls = tr.agent.update, {"n": 0}

    def dying_update(collected):
        calls["n"] += 1
        if calls["n"] == n:
            raise KeyboardInterrupt
        return real_update(collected)

    tr.agent.update = dying_update
    return tr


def params(path) -> torch.Tensor:
    st = load_checkpoint(path)
    return torch.cat([v.reshape(-1).float() for v in st["policy"].values()])


def full_and_resumed(cfg, tmp_path, part_steps: int, weights=params):
    """`cfg` run whole into tmp_path/full, and stopped at `part_steps` into tmp_path/part then
    resumed to the end: both checkpoints, after asserting that the stopped run's `weights`
    differ from the whole run's and the resumed run's equal them."""
    full = train(cfg, tmp_path / "full", log=quiet)
    part = train(cfg.replace(total_steps=part_steps), tmp_path / "part", log=quiet)
    assert not torch.equal(weights(full), weights(part))
    resumed = train(cfg, tmp_path / "part", resume=True, log=quiet)
    assert torch.equal(weights(full), weights(resumed))
    return full, resumed


@pytest.mark.parametrize("algo", ["fspo_n", "ppo_lag"])
def test_resumed_run_equals_uninterrupted(tmp_path, algo):
    # 128 env steps per update, a 60-step horizon: every checkpoint is mid-episode, so the
    # env state must be rebuilt (reseed + replay) for the next update to be the same.
    cfg = toy_config(algo=algo, total_steps=3 * 128, checkpoint_every=1)
    full, resumed = full_and_resumed(cfg, tmp_path, 2 * 128)
    a, b = load_checkpoint(full), load_checkpoint(resumed)
    if algo == "fspo_n":
        assert a["nu"]["value"] == b["nu"]["value"] and a["mu"]["value"] == b["mu"]["value"]
    else:
        assert a["lam"] == b["lam"]
    assert torch.equal(a["policy"]["norm.mean"], b["policy"]["norm.mean"])
    for name in ("episodes.csv", "updates.csv"):
        rows_a = (tmp_path / "full" / name).read_text().splitlines()
        rows_b = (tmp_path / "part" / name).read_text().splitlines()
        assert len(rows_a) == len(rows_b)
        if name == "episodes.csv":  # wall-clock columns only in updates.csv
            assert rows_a == rows_b


def test_a_resumed_keep_best_run_keeps_the_same_pi_k(tmp_path):
    """keep best: the kept pi_k and the rule's window travel in the checkpoint, so a resumed
    run's kept.pt is the uninterrupted run's, kept at the same update."""
    from test_estimates import VARIED_ID  # cost |a| a step: every window's cost differs

    # h_C 0: every window's cost is its excess, so a cheaper window is a move
    cfg = toy_config(algo="ppo_lag", env_id=VARIED_ID, total_steps=6 * 128, checkpoint_every=1,
                     keep="best", anchor_window=2, h_c=0.0)
    train(cfg, tmp_path / "full", log=quiet)
    train(cfg.replace(total_steps=5 * 128), tmp_path / "part", log=quiet)
    train(cfg, tmp_path / "part", resume=True, log=quiet)
    a, b = (load_checkpoint(tmp_path / run / "kept.pt") for run in ("full", "part"))
    # kept before the stop (update 5 of 6, the third move): the resumed run must restore it
    assert a["kept"] is not None and a["kept"]["update"] <= 5 and a["kept"]["moves"] >= 2
    assert a["kept"] == b["kept"]
    assert all(torch.equal(a["policy"][k], b["policy"][k]) for k in a["policy"])


def test_resume_after_crash_drops_rows_past_the_checkpoint(tmp_path):
    cfg = toy_config(algo="ppo", total_steps=3 * 128, checkpoint_every=2)
    train(cfg, tmp_path / "full", log=quiet)
    # a run that died after update 3 with its last checkpoint at update 2
    tr = dies_at_update(Trainer(cfg, tmp_path / "crash", log=quiet), 3)
    with pytest.raises(KeyboardInterrupt):
        tr.run()
    assert (tmp_path / "crash" / CHECKPOINT).exists()  # earlier results survive the failure
    resumed = train(cfg, tmp_path / "crash", resume=True, log=quiet)
    assert torch.equal(params(tmp_path / "full" / POLICY), params(resumed))
    assert ((tmp_path / "full" / "episodes.csv").read_text()
            == (tmp_path / "crash" / "episodes.csv").read_text())


def test_resume_with_other_config_is_refused(tmp_path):
    cfg = toy_config(algo="ppo")
    train(cfg, tmp_path, log=quiet)
    with pytest.raises(TrainError, match="lr"):
        train(cfg.replace(lr=1e-2), tmp_path, resume=True, log=quiet)
    with pytest.raises(TrainError, match="--resume"):
        train(cfg, tmp_path, log=quiet)


def test_checkpoint_round_trip_weights_only(tmp_path):
    st = {"config": {"a": 1}, "policy": {"w": torch.ones(2)}, "obs_dim": 1, "act_dim": 1,
          "rng": torch.get_rng_state(), "big": 2**100}
    save_checkpoint(tmp_path / "c.pt", st)
    back = load_checkpoint(tmp_path / "c.pt")
    assert back["big"] == 2**100 and torch.equal(back["rng"], st["rng"])
    assert not list(tmp_path.glob(".*tmp*"))  # the temporary file was renamed away


def test_truncated_checkpoint(tmp_path):
    cfg = toy_config(algo="ppo")
    out = train(cfg, tmp_path / "run", log=quiet)
    data = out.read_bytes()
    bad = tmp_path / "trunc.pt"
    bad.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match=r"trunc\.pt.*truncated"):
        load_checkpoint(bad)


def test_foreign_files(tmp_path):
    torch.save({"state_dict": torch.ones(1)}, tmp_path / "other.pt")
    with pytest.raises(CheckpointError, match=r"other\.pt.*not an fspo checkpoint"):
        load_checkpoint(tmp_path / "other.pt")
    (tmp_path / "junk.pt").write_bytes(b"\x00not a checkpoint" * 10)
    with pytest.raises(CheckpointError, match=r"junk\.pt"):
        load_checkpoint(tmp_path / "junk.pt")
    with open(tmp_path / "evil.pt", "wb") as fh:  # arbitrary pickled code is never run
        pickle.dump(Policy(1, 1), fh)
    with pytest.raises(CheckpointError, match=r"evil\.pt"):
        load_checkpoint(tmp_path / "evil.pt")
    with pytest.raises(CheckpointError, match="no such checkpoint"):
        load_checkpoint(tmp_path / "missing.pt")
    with pytest.raises(CheckpointError, match=r"no policy\.pt"):
        load_checkpoint(tmp_path)


def test_mismatched_baseline_names_both_shapes(tmp_path):
    bad = Policy(7, 3)
    with pytest.raises(TrainError, match=r"\(7,\).*\(3,\).*\(5,\).*\(2,\)"):
        Trainer(toy_config(algo="fspo_m"), tmp_path, baseline=bad, init_policy=bad, log=quiet)


def test_a_recorded_config_without_new_fields_reads_back_as_trained() -> None:
    """Runs recorded before `distance` and `guide` existed trained with Euclidean shaping and
    no guide in the observation; reading their config must not switch them to today's
    defaults (the policy would see a longer observation than it was trained on)."""
    from fspo.config import TrainConfig, config_from_record

    old = TrainConfig().to_dict()
    del old["distance"], old["guide"]
    cfg = config_from_record(old)
    assert cfg.distance == "euclidean" and cfg.guide is False
    assert TrainConfig().guide is True and TrainConfig().distance == "geodesic"
    assert config_from_record(TrainConfig().to_dict()) == TrainConfig()
    # a run from before step 3 kept the reward (issue 9) resumes without it
    old = TrainConfig().to_dict()
    del old["proj_keep_reward"]
    assert config_from_record(old).proj_keep_reward is False and TrainConfig().proj_keep_reward
    # and one from before step 3 aimed at part of the excess aims at h_C itself
    old = TrainConfig().to_dict()
    del old["proj_cost_cut"]
    assert config_from_record(old).proj_cost_cut is None and TrainConfig().proj_cost_cut == 0.25
    # and one from before staged kept the Lagrangian stage's best pi_k hands over its last
    old = TrainConfig().to_dict()
    del old["baseline_keep"], old["keep"]
    assert (config_from_record(old).baseline_keep, config_from_record(old).keep) == ("last", "last")
    assert TrainConfig().baseline_keep == "last" and TrainConfig().keep == "last"
    # and one from before the Lagrangian limit was annealed measures lambda against h_C
    old = TrainConfig().to_dict()
    del old["baseline_lambda_anneal"], old["lambda_anneal"]
    cfg = config_from_record(old)
    assert (cfg.baseline_lambda_anneal, cfg.lambda_anneal) == (None, None)
    assert TrainConfig().baseline_lambda_anneal is None and TrainConfig().lambda_anneal is None
    # and one from before lambda held reads it back off, in both phases
    old = TrainConfig().to_dict()
    del old["baseline_lambda_hold"], old["lambda_hold"]
    cfg = config_from_record(old)
    assert (cfg.baseline_lambda_hold, cfg.lambda_hold) == (False, False)
    # and one from before the LDBA was cut to the arena kept its dead states (the same action
    # shape where every epsilon-move of a state led into one)
    old = TrainConfig().to_dict()
    del old["dead_states_sink"]
    assert config_from_record(old).dead_states_sink is False and TrainConfig().dead_states_sink
    # and one from before the epsilon entries had an encoding chose by shares, one entry
    # (its action shape), and took every guess
    old = TrainConfig().to_dict()
    del old["epsilon_encoding"], old["epsilon_lookahead"]
    cfg = config_from_record(old)
    assert (cfg.epsilon_encoding, cfg.epsilon_lookahead) == ("share", False)
    # and one from before the epsilon prior started its entries at mean 0
    old = TrainConfig().to_dict()
    del old["epsilon_move_rate"]
    assert config_from_record(old).epsilon_move_rate is None
    assert TrainConfig().epsilon_move_rate == 0.01
    # and one from before failure_potential gave every end Phi = 0
    old = TrainConfig().to_dict()
    del old["failure_potential"]
    assert config_from_record(old).failure_potential == "zero"
    assert TrainConfig().failure_potential == "auto"
    # and one from before baseline_lambda_hold whose algorithm has no lambda held its pi_B's
    old = {**TrainConfig().to_dict(), "lambda_hold": True}
    del old["baseline_lambda_hold"]
    cfg = config_from_record(old)
    assert (cfg.algo, cfg.baseline_lambda_hold, cfg.lambda_hold) == ("fspo_m", True, False)
    # where the run's own algorithm is ppo_lag, lambda_hold was its own and stays so
    old = {**TrainConfig(algo="ppo_lag").to_dict(), "lambda_hold": True}
    del old["baseline_lambda_hold"]
    cfg = config_from_record(old)
    assert (cfg.baseline_lambda_hold, cfg.lambda_hold) == (False, True)


def test_a_field_removed_since_reads_back_off_and_is_refused_on() -> None:
    """stop 37's runs recorded proj_cost_floor (removed in ee63745): null (off, the default)
    trained as today's code does and reads back without it; 0.05 trained with code that is
    gone and is refused by name, with the commit to read it with."""
    from fspo.config import ConfigError, TrainConfig, config_from_record

    assert config_from_record({**TrainConfig().to_dict(), "proj_cost_floor": None}) == \
        TrainConfig()
    with pytest.raises(ConfigError, match=r"run\.yaml: proj_cost_floor: 0\.05: the run "
                       r"trained with an option removed since \(stop 37, commit ee63745\)"):
        config_from_record({**TrainConfig().to_dict(), "proj_cost_floor": 0.05}, "run.yaml")


def test_a_run_recorded_before_the_hold_was_split_resumes_under_its_new_name(tmp_path):
    """A checkpoint of fspo_m with lambda_hold true and no baseline_lambda_hold (the split's
    stop) is resumed by the config that names baseline_lambda_hold, and only by it."""
    from fspo.config import TrainConfig
    from fspo.runs import open_run

    old = {**TrainConfig().to_dict(), "lambda_hold": True}
    del old["baseline_lambda_hold"]
    counters = {"global_step": 64, "episodes": 0, "update": 1}
    save_checkpoint(tmp_path / CHECKPOINT, {"config": old, "policy": {}, "obs_dim": 1,
                                            "act_dim": 1, "counters": counters})
    now = TrainConfig(baseline_lambda_hold=True).to_dict()
    state = open_run(tmp_path, now, resume=True, phase="test", log=lambda s: None)
    assert state is not None and state["counters"] == counters and not state["finished"]
    with pytest.raises(TrainError, match=r"another configuration \(baseline_lambda_hold differ"):
        open_run(tmp_path, TrainConfig().to_dict(), resume=True, phase="test",
                 log=lambda s: None)


def test_resume_of_a_run_killed_before_its_first_checkpoint_starts_clean(tmp_path):
    """Issue 8: such a resume used to restart from scratch and append to the old CSVs (29
    update rows instead of 20). Now it starts again from step 0, says so, and ends equal to an
    uninterrupted run; without --resume the directory is refused (its logs are not lost)."""
    cfg = toy_config(algo="ppo", total_steps=3 * 128, checkpoint_every=100)
    train(cfg, tmp_path / "full", log=quiet)
    tr = dies_at_update(Trainer(cfg, tmp_path / "crash", log=quiet), 3)
    with pytest.raises(KeyboardInterrupt):
        tr.run()
    assert not (tmp_path / "crash" / CHECKPOINT).exists()
    assert len((tmp_path / "crash" / "updates.csv").read_text().splitlines()) == 3
    with pytest.raises(TrainError, match=r"before its first checkpoint.*--resume"):
        train(cfg, tmp_path / "crash", log=quiet)
    said: list[str] = []
    resumed = train(cfg, tmp_path / "crash", resume=True, log=said.append)
    assert any("starting again from step 0" in line for line in said)
    assert torch.equal(params(tmp_path / "full" / POLICY), params(resumed))
    for name in ("episodes.csv", "updates.csv"):
        full = (tmp_path / "full" / name).read_text().splitlines()
        again = (tmp_path / "crash" / name).read_text().splitlines()
        assert len(full) == len(again)
    assert ((tmp_path / "full" / "episodes.csv").read_text()
            == (tmp_path / "crash" / "episodes.csv").read_text())



def test_cutting_a_metrics_csv_back_keeps_its_line_endings(tmp_path):
    """A resumed run's CSV is cut back to the checkpoint's rows, then appended to by the csv
    module (\\r\\n): the rows kept keep their own \\r\\n, so the file is one run's bytes."""
    from fspo.runs import MetricsCSV

    path = tmp_path / "episodes.csv"
    path.write_bytes(b"a,b\r\n1,2\r\n3,4\r\n5,6\r\n")
    MetricsCSV.truncate(path, 2)
    assert path.read_bytes() == b"a,b\r\n1,2\r\n3,4\r\n"


def test_an_agent_key_that_the_trainer_would_overwrite_is_an_error(tmp_path, monkeypatch):
    """The checkpoint holds the trainer's keys and the agent's in one mapping: an agent key
    "recent" (the trainer's episode window) would be lost on save and misread on resume."""
    tr = Trainer(toy_config(algo="ppo"), tmp_path, log=lambda s: None)
    assert "recent" in tr.state(done=False)  # the trainer's own key
    plain = type(tr.agent).state_dict
    monkeypatch.setattr(type(tr.agent), "state_dict",
                        lambda self: {**plain(self), "recent": [1.0]})
    with pytest.raises(AssertionError, match=r"keys \['recent'\] are the trainer's own"):
        tr.state(done=False)
    tr.envs.close()
