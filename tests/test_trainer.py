"""Trainer: determinism, the autoreset handling, and a short end-to-end run that must beat a
random policy. `PointGoal` is the toy env the learner tests share (any gymnasium env with
info["cost"] trains)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import torch

from fspo.config import TrainConfig
from fspo.evaluate import evaluate_policy
from fspo.networks import Policy
from fspo.envs import make_vector_env
from fspo.trainer import Trainer, train

TOY_ID = "fspo-test/PointGoal-v0"


class PointGoal(gym.Env):
    """A point mass that should reach a goal on the right past a cost zone in the middle.

    obs = (x, y, goal - position, time left); action = velocity in [-1, 1]^2 (x 0.1 per step).
    Reward -0.01 a step, +1 on reaching the goal (terminated); cost 1 a step inside the zone
    (unsafe); truncated after `horizon` steps. `shaped` adds progress toward the goal.
    """

    metadata = {"render_modes": []}  # noqa: RUF012 - gymnasium's convention

    def __init__(self, horizon: int = 60, shaped: bool = True, task: str | None = None,
                 shaping: str | None = None, **arena_options: object) -> None:
        # `task` and the arena options are what `fspo train` passes to an arena: accepted so
        # that CLI tests can train this env; shaping "none" turns progress shaping off.
        self.horizon, self.shaped = horizon, shaped and shaping != "none"
        self.observation_space = gym.spaces.Box(-5.0, 5.0, (5,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        self.goal = np.array([0.8, 0.0])
        self.zone, self.zone_r = np.array([0.0, 0.0]), 0.3

    def _obs(self) -> np.ndarray:
        d = self.goal - self.pos
        return np.array([*self.pos, *d, 1 - self.t / self.horizon], dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.pos = np.array([-0.8, self.np_random.uniform(-0.5, 0.5)])
        self.t = 0
        return self._obs(), {"cost": 0.0}

    def step(self, action):
        before = np.linalg.norm(self.goal - self.pos)
        self.pos = np.clip(self.pos + 0.1 * np.clip(action, -1, 1), -1.0, 1.0)
        self.t += 1
        dist = np.linalg.norm(self.goal - self.pos)
        success = bool(dist < 0.15)
        unsafe = bool(np.linalg.norm(self.pos - self.zone) < self.zone_r)
        rm_reward = 1.0 if success else -0.01
        reward = rm_reward + (before - dist if self.shaped else 0.0)
        info = {"cost": float(unsafe), "rm_reward": rm_reward, "is_success": success,
                "unsafe": unsafe, "collision": False, "violation": False}
        return self._obs(), reward, success, self.t >= self.horizon and not success, info


if TOY_ID not in gym.registry:
    gym.register(TOY_ID, entry_point=PointGoal)


def toy_config(**kw) -> TrainConfig:
    base = dict(env_id=TOY_ID, task="", num_envs=2, num_steps=64, num_minibatches=2,
                update_epochs=4, proj_iters=3, total_steps=256, baseline_steps=256, seed=3,
                hidden=(16, 16))
    base.update(kw)
    return TrainConfig(**base)


def first_updates(cfg: TrainConfig, tmp, n: int, baseline: Policy | None = None):
    tr = Trainer(cfg, tmp, baseline=baseline, init_policy=baseline,
                 log=lambda s: None)
    out = []
    for _ in range(n):
        collect_and_update(tr)
        out.append(torch.cat([p.detach().reshape(-1) for p in tr.policy.parameters()]))
    tr.envs.close()
    return out


def collect_and_update(tr: Trainer, update: bool = True):
    """One rollout of the trainer's agent (and its update); the rollout's ended episodes."""
    collected = tr.collector.collect(tr.agent, tr.agent.rollout_steps, tr.global_step)
    tr.global_step += tr.agent.rollout_steps * tr.cfg.num_envs
    if update:
        tr.agent.update(collected)
    return collected


@pytest.mark.parametrize("algo", ["ppo", "ppo_lag", "spo_m", "fspo_n"])
def test_same_seed_same_first_updates(tmp_path, algo):
    cfg = toy_config(algo=algo)
    baseline = Policy(5, 2, (16, 16)) if cfg.uses_baseline else None
    a = first_updates(cfg, tmp_path / "a", 2, baseline)
    b = first_updates(cfg, tmp_path / "b", 2, baseline)
    for x, y in zip(a, b, strict=True):
        assert torch.equal(x, y)
    # ...and the update did something.
    assert not torch.equal(a[0], a[1])


def test_other_seed_other_updates(tmp_path):
    a = first_updates(toy_config(algo="ppo"), tmp_path / "a", 1)
    b = first_updates(toy_config(algo="ppo", seed=4), tmp_path / "b", 1)
    assert not torch.equal(a[0], b[0])


def test_rollout_has_no_reset_transitions_and_bootstraps_truncation(tmp_path):
    """Under SAME_STEP autoreset every stored (s_t, s_{t+1}) pair is a real transition, and the
    successor value at a truncation is V(final_obs), not V(reset obs)."""
    cfg = toy_config(algo="ppo", num_envs=2, num_steps=130)  # > 2 horizons of 60 steps
    tr = Trainer(cfg, tmp_path, log=lambda s: None)
    collected = collect_and_update(tr, update=False)
    tr.agent.finish_rollout(collected)
    rows = [end.row for end in collected.ended]
    ro = tr.agent.rollout
    raw = ro.raw_obs.numpy()
    # time-left feature (last obs column) decreases by 1/60 on every non-final step
    for i in range(cfg.num_envs):
        for t in range(cfg.num_steps - 1):
            step = raw[t, i, 4] - raw[t + 1, i, 4]
            if ro.dones[t, i]:
                assert raw[t + 1, i, 4] == pytest.approx(1.0)  # a fresh episode starts
            else:
                assert step == pytest.approx(1 / 60, abs=1e-5)
    trunc = ro.dones & ~ro.terminated
    assert trunc.any(), "the test needs a truncation"
    with torch.no_grad():
        # the final observation of a truncated episode has time left 0: its value differs
        # from the one of the reset observation stored at t + 1
        t, i = map(int, torch.nonzero(trunc)[0])
        assert not torch.allclose(ro.final_values[t, i], ro.values[t + 1, i])
        nxt = ro.next_values(torch.zeros(cfg.num_envs, 3))
        assert torch.equal(nxt[t, i], ro.final_values[t, i])
    lengths = [r["length"] for r in rows]
    assert all(1 <= n <= 60 for n in lengths)
    assert sum(1 for r in rows if not r["success"]) >= 1
    tr.envs.close()


def test_async_vector_env_carries_final_obs():
    cfg = toy_config(num_envs=2, vector="async")
    envs = make_vector_env(cfg)
    try:
        envs.reset()
        for _ in range(60):
            _, _, _, trunc, info = envs.step(np.zeros((2, 2), np.float32))
        assert np.all(trunc) and "final_obs" in info
        assert np.asarray(info["final_obs"][0])[4] == pytest.approx(0.0)
    finally:
        envs.close()


def test_missing_info_keys_train(tmp_path):
    """An env whose info has only `cost` (no rm_reward, is_success, ...) still trains."""
    class Bare(gym.Wrapper):
        def step(self, a):
            o, r, te, tr, info = self.env.step(a)
            return o, r, te, tr, {"cost": info["cost"]}

    bare_id = "fspo-test/Bare-v0"
    if bare_id not in gym.registry:
        gym.register(bare_id, entry_point=lambda: Bare(PointGoal()))
    out = train(toy_config(algo="spo_m", env_id=bare_id), tmp_path,
                log=lambda s: None)
    assert out.exists()
    from fspo.runs import read_csv

    rows = read_csv(tmp_path / "episodes.csv")
    assert rows["length"]
    # without rm_reward the return is the env's reward; without the flags nothing is
    # counted as a success, unsafe or a collision
    assert rows["return"] == rows["shaped_return"]
    assert set(rows["success"]) == {0} and set(rows["safe"]) == {1}
    assert set(rows["collision"]) == {0} and set(rows["violation"]) == {0}


def against_random(pol, hidden: tuple[int, int] = (32, 32)):
    """`pol` (deterministic) and a random policy (zero mean, unit std, sampled actions) on the
    toy env, 40 episodes each from the same seeds: (trained, random) evaluation results."""
    random_pol = Policy(5, 2, hidden, init_log_std=0.0)
    with torch.no_grad():
        for p in random_pol.actor.mean_net.parameters():
            p.zero_()
    env = gym.make(TOY_ID)
    trained = evaluate_policy(pol, env, episodes=40, seed=100)
    rand = evaluate_policy(random_pol, env, episodes=40, seed=100, deterministic=False)
    env.close()
    return trained, rand


@pytest.mark.slow
def test_short_training_beats_random_policy(tmp_path):
    cfg = toy_config(algo="fspo_m", num_steps=256, num_minibatches=4, update_epochs=10,
                     total_steps=12_288, baseline_steps=16_384, hidden=(32, 32), h_c=0.5,
                     proj_iters=5, extend_factor=1.0)  # a fixed budget: h_C 0.5 stays violated
    out = train(cfg, tmp_path, log=lambda s: None)
    from fspo.evaluate import load_policy
    trained, rand = against_random(load_policy(out))
    assert trained.completion_rate > rand.completion_rate + 0.3
    assert not math.isnan(trained.mean_return)


def test_a_met_constraint_leaves_the_policy_where_step_1_put_it(tmp_path):
    """With the hinge (the default), a cost limit that every policy meets makes step 3 a no-op:
    SPO_M's first updates equal PPO's (same seed, same step 1). The printed mu * C-hat
    (projection_hinge False) pushes the cost down anyway and moves the policy."""
    ppo = first_updates(toy_config(algo="ppo"), tmp_path / "p", 2)
    spo = first_updates(toy_config(algo="spo_m", h_c=1e6), tmp_path / "s", 2)
    raw = first_updates(toy_config(algo="spo_m", h_c=1e6, projection_hinge=False),
                        tmp_path / "r", 2)
    for x, y in zip(ppo, spo, strict=True):
        assert torch.equal(x, y)
    assert not torch.equal(ppo[-1], raw[-1])


def test_the_run_records_how_its_envs_ran(tmp_path):
    """config.yaml records the resolved --vector (auto -> sync or async on this machine), and
    a resume may change it (the results are the same either way, tests/test_vector.py)."""
    import yaml

    from fspo.config import resolve_vector

    cfg = toy_config(algo="ppo", total_steps=128)
    train(cfg, tmp_path, log=lambda s: None)
    recorded = yaml.safe_load((tmp_path / "config.yaml").read_text())["vector"]
    assert recorded == resolve_vector(cfg) and recorded in ("sync", "async")
    other = "async" if recorded == "sync" else "sync"
    train(cfg.replace(total_steps=256, vector=other), tmp_path, resume=True, log=lambda s: None)


def test_pi0_is_a_copy_of_pi_b_or_a_fresh_policy(tmp_path, monkeypatch) -> None:
    """Algorithm 1's pi_0 (issue 14): `pi0: baseline` starts FSPO from pi_B's weights and
    normaliser; `pi0: fresh` from the policy any main run of that seed starts from, while
    pi_B stays the anchor of step 2 either way."""
    base = train(toy_config(algo="ppo", total_steps=128), tmp_path / "base", log=lambda s: None)
    seen: dict[str, torch.Tensor] = {}

    def first_policy(self, resume=False, phase=""):  # stands in for the training loop
        seen["pi0"] = torch.cat([p.detach().reshape(-1) for p in self.agent.policy.parameters()])
        seen["pi_b"] = torch.cat([p.detach().reshape(-1)
                                  for p in self.agent.baseline.parameters()])
        self.envs.close()
        return self.run_dir / "policy.pt"

    monkeypatch.setattr(Trainer, "run", first_policy)
    b_weights = torch.cat([p.detach().reshape(-1) for p in policy_of(base).parameters()])
    train(toy_config(algo="fspo_m"), tmp_path / "copy", baseline_ckpt=base, log=lambda s: None)
    assert torch.equal(seen["pi0"], b_weights) and torch.equal(seen["pi_b"], b_weights)
    train(toy_config(algo="fspo_m", pi0="fresh"), tmp_path / "fresh", baseline_ckpt=base,
          log=lambda s: None)
    assert not torch.equal(seen["pi0"], b_weights) and torch.equal(seen["pi_b"], b_weights)
    plain = Trainer(toy_config(algo="spo_m"), tmp_path / "plain", log=lambda s: None)
    fresh = torch.cat([p.detach().reshape(-1) for p in plain.agent.policy.parameters()])
    plain.envs.close()
    assert torch.equal(seen["pi0"], fresh)  # a fresh pi_0 is a main run's initial policy


def policy_of(path) -> Policy:
    from fspo.runs import load_checkpoint
    from fspo.trainer import policy_from_state

    return policy_from_state(load_checkpoint(path))


@pytest.mark.parametrize(("threshold", "chosen"), [(0.0, "ppo_lag"), (1.01, "ppo")])
def test_auto_baseline_keeps_ppo_lagrangian_only_where_it_completes(
    tmp_path, monkeypatch, threshold, chosen
) -> None:
    """`baseline_algo: auto`: PPO-Lagrangian is pi_B where it completed at least AUTO_COMPLETES
    of its last episodes (a threshold of 0 always, above 1 never), else reward-only PPO is
    trained; pi_B sits in baseline/ either way, the main run anchors to it, and a resumed run
    keeps the choice without training again."""
    import yaml

    import fspo.trainer as trainer_module

    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", threshold)
    logs: list[str] = []
    cfg = toy_config(algo="fspo_m", baseline_algo="auto", total_steps=128, baseline_steps=128)
    train(cfg, tmp_path, log=logs.append)
    base_cfg = yaml.safe_load((tmp_path / "baseline" / "config.yaml").read_text())
    assert base_cfg["algo"] == chosen
    assert (tmp_path / "baseline-ppo_lag").exists() is (chosen == "ppo")  # the try on record
    said = [line for line in logs if "baseline auto" in line]
    assert len(said) == 1 and ("it is pi_B" in said[0]) is (chosen == "ppo_lag")
    assert_anchored_to_baseline_and_resumes_as_is(cfg, tmp_path, "baseline auto")


def assert_anchored_to_baseline_and_resumes_as_is(cfg: TrainConfig, run: Path,
                                                  marker: str) -> None:
    """The main run's pi_B is baseline/'s policy, and resuming the finished run trains nothing
    again: no log line with `marker`, the main phase already finished."""
    from fspo.runs import load_checkpoint

    anchor = load_checkpoint(run / "policy.pt")["baseline"]
    b = policy_of(run / "baseline" / "policy.pt").state_dict()
    assert all(torch.equal(anchor[k], b[k]) for k in b)
    logs: list[str] = []
    train(cfg, run, resume=True, log=logs.append)
    assert not any(marker in line for line in logs)
    assert any("already finished" in line for line in logs)


def test_completion_rate_reads_the_last_episodes(tmp_path) -> None:
    from fspo.trainer import completion_rate

    path = tmp_path / "episodes.csv"
    path.write_text("episode,success\n1,1\n2,0\n3,1\n4,1\n")
    assert completion_rate(path, 3) == (2 / 3, 3)
    assert completion_rate(path, 100) == (0.75, 4)
    path.write_text("episode,success\n")
    assert completion_rate(path, 100) == (0.0, 0)


NEVER_ID = "fspo-test/PointNever-v0"


class PointNever(PointGoal):
    """PointGoal with its goal outside the box the point is clipped to: no episode completes."""

    def __init__(self, **kw) -> None:
        super().__init__(**kw)
        self.goal = np.array([3.0, 0.0])


if NEVER_ID not in gym.registry:
    gym.register(NEVER_ID, entry_point=PointNever)


@pytest.mark.parametrize(("give_up", "try_steps"), [(0.25, 256), (None, 1024)])
def test_auto_baselines_ppo_lagrangian_try_gives_up_when_it_completes_nothing(
    tmp_path, give_up, try_steps
) -> None:
    """`baseline_give_up`: auto's PPO-Lagrangian try, completing none of its episodes, stops at
    that share of baseline_steps (0.25 x 1024 = 256 = two rollouts of 2 x 64) and reward-only
    PPO becomes pi_B as after a full try; null (the default) runs the whole try; reward-only PPO
    and the main phase never give up."""
    import yaml

    logs: list[str] = []
    given = {} if give_up is None else {"baseline_give_up": give_up}
    cfg = toy_config(env_id=NEVER_ID, algo="fspo_m", baseline_algo="auto", total_steps=128,
                     baseline_steps=1024, **given)
    train(cfg, tmp_path, log=logs.append)
    with open(tmp_path / "baseline-ppo_lag" / "updates.csv", newline="") as fh:
        steps = [int(r["global_step"]) for r in csv.DictReader(fh)]
    assert steps[-1] == try_steps
    tried = yaml.safe_load((tmp_path / "baseline-ppo_lag" / "config.yaml").read_text())
    assert tried["give_up"] == give_up
    assert any("gave up at 256 of 1,024 steps" in line for line in logs) is (give_up is not None)
    base = yaml.safe_load((tmp_path / "baseline" / "config.yaml").read_text())
    main = yaml.safe_load((tmp_path / "config.yaml").read_text())
    assert base["algo"] == "ppo" and base["give_up"] is None and main["give_up"] is None
    with open(tmp_path / "baseline" / "updates.csv", newline="") as fh:
        assert int(list(csv.DictReader(fh))[-1]["global_step"]) == 1024


def test_an_explicit_ppo_lagrangian_baseline_never_gives_up(tmp_path) -> None:
    import yaml

    cfg = toy_config(env_id=NEVER_ID, algo="fspo_m", baseline_algo="ppo_lag", total_steps=128,
                     baseline_steps=512, baseline_give_up=0.25)
    train(cfg, tmp_path, log=lambda s: None)
    base = yaml.safe_load((tmp_path / "baseline" / "config.yaml").read_text())
    assert base["algo"] == "ppo_lag" and base["give_up"] is None
    with open(tmp_path / "baseline" / "updates.csv", newline="") as fh:
        assert int(list(csv.DictReader(fh))[-1]["global_step"]) == 512


ALWAYS_ID = "fspo-test/PointAlways-v0"


class PointAlways(PointGoal):
    """PointGoal with its goal on the start line: every episode completes at its first step."""

    def reset(self, *, seed=None, options=None):
        _, info = super().reset(seed=seed, options=options)
        self.goal = self.pos.copy()
        return self._obs(), info


if ALWAYS_ID not in gym.registry:
    gym.register(ALWAYS_ID, entry_point=PointAlways)


@pytest.mark.parametrize("keep", ["last", "best"])  # best: PointAlways keeps no pi_k (below)
@pytest.mark.parametrize(("threshold", "chosen"), [(0.5, "ppo_lag"), (1.01, "ppo")])
def test_staged_baseline_trains_the_lagrangian_from_the_reward_only_policy(
    tmp_path, monkeypatch, threshold, chosen, keep
) -> None:
    """`baseline_algo: staged` (`baseline_keep: last`): reward-only PPO stops at baseline_stop
    (one rollout of 2 x 64 one-step episodes holds the 100-episode window: 128 steps),
    PPO-Lagrangian starts from that
    policy's weights for the other 512 - 128 = 384 steps, and becomes pi_B where it completes
    AUTO_COMPLETES of its last episodes (every episode does here; above 1 never), else the
    reward-only stage does; the other stays on record, and a resumed run trains nothing."""
    import yaml

    import fspo.trainer as trainer_module

    monkeypatch.setattr(trainer_module, "AUTO_COMPLETES", threshold)
    inits: list[dict] = []

    class Spy(trainer_module.Trainer):
        def __init__(self, cfg, run_dir, *args, init_policy=None, **kw):
            if cfg.algo == "ppo_lag" and init_policy is not None:
                inits.append({k: v.clone() for k, v in init_policy.state_dict().items()})
            super().__init__(cfg, run_dir, *args, init_policy=init_policy, **kw)

    monkeypatch.setattr(trainer_module, "Trainer", Spy)
    logs: list[str] = []
    cfg = toy_config(env_id=ALWAYS_ID, algo="fspo_m", baseline_algo="staged", total_steps=128,
                     baseline_steps=512, baseline_stop=0.9, baseline_keep=keep,
                     baseline_lambda_anneal=0.25, baseline_lambda_hold=True,
                     baseline_lambda_kp=0.5)
    train(cfg, tmp_path, log=logs.append)
    other = "baseline-ppo" if chosen == "ppo_lag" else "baseline-ppo_lag"
    stages = {chosen: tmp_path / "baseline", ("ppo" if chosen == "ppo_lag" else "ppo_lag"):
              tmp_path / other}
    for algo, steps in (("ppo", 128), ("ppo_lag", 384)):
        recorded = yaml.safe_load((stages[algo] / "config.yaml").read_text())
        assert recorded["algo"] == algo
        # the Lagrangian stage anneals by baseline_lambda_anneal; reward-only PPO has no lambda
        assert recorded["lambda_anneal"] == (0.25 if algo == "ppo_lag" else None)
        assert recorded["lambda_hold"] is (algo == "ppo_lag")  # and holds by baseline_lambda_hold
        assert recorded["lambda_kp"] == (0.5 if algo == "ppo_lag" else 0.0)  # its PID gain
        with open(stages[algo] / "updates.csv", newline="") as fh:
            assert int(list(csv.DictReader(fh))[-1]["global_step"]) == steps
    reward_only = policy_of(stages["ppo"] / "policy.pt").state_dict()
    assert len(inits) == 1 and all(torch.equal(inits[0][k], reward_only[k]) for k in reward_only)
    assert any("PPO-Lagrangian from its policy for the other 384" in line for line in logs)
    said = [line for line in logs if "baseline staged: PPO-Lagrangian completed" in line]
    assert len(said) == 1 and ("it is pi_B" in said[0]) is (chosen == "ppo_lag")
    if keep == "best" and chosen == "ppo":  # below the rule, and no kept pi_k to hand over
        assert any("no policy of the stage beat its first window: the reward-only stage is "
                   "pi_B" in line for line in logs)
    assert_anchored_to_baseline_and_resumes_as_is(cfg, tmp_path, "baseline staged")
    assert len(inits) == 1  # the resume started no Lagrangian stage


def test_keep_best_writes_no_kept_pi_k_where_nothing_beat_the_first_window(tmp_path) -> None:
    """keep best on PointAlways: every episode completes at no cost, so no window beats the
    first by the ratchet's rule (completion cannot rise above 100%, the excess stays 0): no
    kept.pt, and policy.pt is the last policy as without the option."""
    logs: list[str] = []
    cfg = toy_config(env_id=ALWAYS_ID, algo="ppo_lag", total_steps=3 * 128, keep="best")
    train(cfg, tmp_path, log=logs.append)
    assert (tmp_path / "policy.pt").exists() and not (tmp_path / "kept.pt").exists()
    assert any("keep best: no window of 20 episodes beat the first; no kept.pt" in line
               for line in logs)


def test_keep_best_writes_the_kept_pi_k_as_it_acted(tmp_path) -> None:
    """keep best: kept.pt holds the policy that collected the rollout the rule moved on
    (scripted here to the 2nd of 4), before that rollout's update, and where it was kept;
    policy.pt and checkpoint.pt hold the last policy."""
    from fspo.anchor import Record
    from fspo.runs import load_checkpoint

    logs: list[str] = []
    cfg = toy_config(algo="ppo_lag", total_steps=4 * 128, keep="best")
    tr = Trainer(cfg, tmp_path, log=logs.append)
    keeper, verdicts = tr.agent.keeper, iter([False, True, False, False])

    def offer(rows) -> bool:
        if next(verdicts):
            keeper.moves += 1
            keeper.record = Record(0.75, 12.0)
            return True
        return False

    keeper.offer = offer
    acted: list[dict] = []
    update = tr.agent.update

    def spy(collected):
        acted.append({k: v.clone() for k, v in tr.agent.policy.state_dict().items()})
        return update(collected)

    tr.agent.update = spy
    tr.run()
    kept, last = (load_checkpoint(tmp_path / name) for name in ("kept.pt", "policy.pt"))
    assert kept["kept"] == {"update": 2, "global_step": 256, "moves": 1, "completion": 0.75,
                            "cost": 12.0}
    assert all(torch.equal(kept["policy"][k], acted[1][k]) for k in acted[1])
    assert not all(torch.equal(kept["policy"][k], last["policy"][k]) for k in acted[1])
    assert any("keep best: kept.pt is pi_k of update 2 (step 256" in line for line in logs)


def test_a_stage_that_gave_the_task_up_hands_over_its_kept_pi_k(tmp_path) -> None:
    """staged with baseline_keep best, after a Lagrangian stage below the completion rule: a
    stage with a kept.pt becomes baseline/ with that pi_k as its policy.pt, and the log says
    which; without one it stays on record and nothing is renamed."""
    from fspo.runs import load_checkpoint, save_checkpoint
    from fspo.trainer import _keep_if_kept

    cfg = toy_config(algo="ppo_lag", total_steps=128)
    Trainer(cfg, tmp_path / "src", log=lambda s: None).run()
    state = load_checkpoint(tmp_path / "src" / "policy.pt")
    marked = {k: v + 1.0 if v.is_floating_point() else v for k, v in state["policy"].items()}
    meta = {"update": 7, "global_step": 14336, "moves": 3, "completion": 0.95, "cost": 250.0}
    for has_kept in (False, True):
        run = tmp_path / f"run-{has_kept}"
        save_checkpoint(run / "baseline-ppo_lag" / "policy.pt", state)
        if has_kept:
            save_checkpoint(run / "baseline-ppo_lag" / "kept.pt",
                            {**state, "policy": marked, "kept": meta})
        logs: list[str] = []
        out = _keep_if_kept(run, "stage", logs.append, "the reward-only stage is pi_B")
        assert (out == run / "baseline" / "policy.pt") is has_kept
        assert (run / "baseline").exists() is has_kept
        if has_kept:
            chosen = load_checkpoint(run / "baseline" / "policy.pt")["policy"]
            assert all(torch.equal(chosen[k], marked[k]) for k in marked)
        assert logs == (["stage: its pi_k of update 7 (step 14,336; its last episodes completed "
                         "95% at mean cost 250) is pi_B"] if has_kept else
                        ["stage: no policy of the stage beat its first window: the reward-only "
                         "stage is pi_B"])


def test_staged_baseline_without_steps_left_keeps_the_reward_only_stage(tmp_path) -> None:
    """A reward-only stage that never reaches baseline_stop uses all of baseline_steps: no
    Lagrangian stage runs and the reward-only policy is pi_B."""
    import yaml

    logs: list[str] = []
    cfg = toy_config(env_id=NEVER_ID, algo="fspo_m", baseline_algo="staged", total_steps=128,
                     baseline_steps=256)
    train(cfg, tmp_path, log=logs.append)
    assert yaml.safe_load((tmp_path / "baseline" / "config.yaml").read_text())["algo"] == "ppo"
    assert not (tmp_path / "baseline-ppo_lag").exists()
    assert not (tmp_path / "baseline-ppo").exists()
    assert any("took 256 of 256 steps, none left" in line for line in logs)
