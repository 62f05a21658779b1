"""`fspo train`: one training phase (a baseline or the main run) writing into a run directory.

The trainer wires the rooms together and owns nothing else:
    envs (fspo.envs) -> collector (fspo.collector, line 4 of Algorithm 1)
    -> agent.update (fspo.algos: one module per family; FSPO's lines 5-9 in fspo.algos.fspo)
    -> episode statistics (fspo.stats) -> run logger (fspo.runlog) -> checkpoints (fspo.runs)
"""

from __future__ import annotations

import csv
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
import yaml

from fspo.algos import make_agent
from fspo.budget import STOP_WINDOW, Budget
from fspo.collector import Collector
from fspo.config import (TrainConfig, lagrangian_settings, lambda_off, resolve_cost_limit,
                         resolve_vector)
from fspo.envs import make_vector_env
from fspo.networks import Policy
from fspo.runlog import RunLogger
from fspo.runs import (
    BASELINE_DIR,
    CHECKPOINT,
    EPISODES_CSV,
    KEPT,
    LAG_DIR,
    PPO_DIR,
    POLICY,
    CheckpointError,
    TrainError,
    load_checkpoint,
    open_run,
    run_lock,
    save_checkpoint,
    write_reward_machine,
    write_yaml,
)
from fspo.stats import EpisodeStats

__all__ = ["TrainError", "Trainer", "policy_from_state", "train"]


class Trainer:
    """One training phase writing into `run_dir`."""

    def __init__(
        self,
        cfg: TrainConfig,
        run_dir: Path,
        baseline: Policy | None = None,
        init_policy: Policy | None = None,
        log: Callable[[str], None] = print,
        baseline_source: str = "",
    ) -> None:
        torch.set_num_threads(1)
        cfg = resolve_cost_limit(cfg)
        cfg = cfg.replace(vector=resolve_vector(cfg))  # recorded as it ran
        self.cfg, self.run_dir, self.log = cfg, Path(run_dir), log
        self.baseline_source = baseline_source
        torch.manual_seed(cfg.seed)
        self.envs = make_vector_env(cfg)
        try:
            self.obs_dim, self.act_dim = self._check_spaces(baseline, init_policy)
        except TrainError:
            self.envs.close()
            raise
        self.agent = make_agent(cfg, self.obs_dim, self.act_dim, baseline, init_policy)
        if cfg.epsilon_move_rate is not None and init_policy is None:
            self._epsilon_prior(cfg.epsilon_move_rate)
        self.collector = Collector(self.envs, cfg.gamma)
        self.stats = EpisodeStats(cfg.final_window)
        self.budget = Budget(cfg, getattr(self.agent, "h_c", cfg.h_c))
        self.global_step = 0
        self.update_idx = 0
        self.elapsed = 0.0

    def _epsilon_prior(self, rate: float) -> None:
        """A fresh policy over an LDBA product with epsilon-moves takes a move (an epsilon
        entry of the action > 0) with probability `rate` per step, not half the steps: a guess taken
        early can doom an episode long before its end (under `G((a & !b & F b) -> (c U b))
        & G F a` a guess at the start makes every later entry into a a violation), so at a
        move on half the steps no episode ever reaches the place where the guess pays."""
        from fspo.networks import GaussianActor

        try:
            width = int(self.envs.get_attr("width")[0])
        except AttributeError:  # not an LDBA product: no epsilon entry
            width = 0
        actor = getattr(self.agent.policy, "actor", None)
        if not width:  # no epsilon entry in this task (every reward machine): nothing to set
            return
        if not isinstance(actor, GaussianActor):
            self.log("epsilon_move_rate: not a Gaussian policy: ignored")
            return
        # one entry per successor (epsilon_encoding argmax): each > 0 at the rate that makes
        # some entry > 0, a move, at `rate` where a state has all `width` successors
        each = 1.0 - (1.0 - rate) ** (1.0 / width)
        for dim in range(self.act_dim - width, self.act_dim):
            mean = actor.start_positive_rate(dim, each)
        what = "entry's mean starts" if width == 1 else f"{width} entries' means start"
        self.log(f"epsilon_move_rate {rate:g}: the epsilon {what} at {mean:.3f}")

    def _check_spaces(self, baseline: Policy | None, init: Policy | None) -> tuple[int, int]:
        cfg = self.cfg
        obs_space, act_space = self.envs.single_observation_space, self.envs.single_action_space
        if not isinstance(act_space, gym.spaces.Box) or not isinstance(obs_space, gym.spaces.Box):
            raise TrainError(f"{cfg.env_id}: needs Box observations and actions, got "
                             f"{obs_space} and {act_space}")
        dims = int(np.prod(obs_space.shape)), int(np.prod(act_space.shape))
        if cfg.uses_baseline and baseline is None:
            raise TrainError(f"algo {cfg.algo} needs a baseline policy pi_B")
        for policy in (baseline, init):
            if policy is not None:
                check_spaces(policy, *dims, self.baseline_source, cfg)
        return dims

    @property
    def policy(self) -> Policy:
        return self.agent.policy

    # -- checkpoints ---------------------------------------------------------------------------

    def state(self, done: bool) -> dict[str, Any]:
        """The checkpoint: the trainer's own keys and the agent's state_dict in one mapping (an
        agent key that one of the trainer's would overwrite is an error, not a lost state)."""
        stats = self.stats.state_dict()
        agent = self.agent.state_dict()
        own = {
            "kind": "train",
            "done": done,
            "config": self.cfg.to_dict(),
            "obs_dim": self.obs_dim,
            "act_dim": self.act_dim,
            "act_low": self.collector.act_low.tolist(),
            "act_high": self.collector.act_high.tolist(),
            "baseline_source": self.baseline_source,
            "rng_torch": torch.get_rng_state(),
            "env_episode": [int(e) for e in self.envs.get_attr("episode")],
            "env_actions": [list(a) for a in self.envs.get_attr("actions")],
            "counters": {"global_step": self.global_step, "update": self.update_idx,
                         "elapsed": self.elapsed, "episodes": stats["episodes"],
                         "all_success": stats["all_success"], "all_safe": stats["all_safe"],
                         **self.budget.state_dict()},
            "acc": self.collector.state_dict(),
            "recent": stats["recent"],
        }
        clash = sorted(own.keys() & agent.keys())
        if clash:
            raise AssertionError(f"{type(self.agent).__name__}.state_dict() keys {clash} are the "
                                 "trainer's own checkpoint keys: rename them")
        return {**own, **agent}

    def load_state(self, state: dict[str, Any]) -> None:
        self.agent.load_state_dict(state)
        torch.set_rng_state(state["rng_torch"])
        counters = state["counters"]
        self.global_step, self.update_idx = counters["global_step"], counters["update"]
        self.elapsed = counters["elapsed"]
        self.stats.load_state_dict({"recent": state["recent"], **counters})
        self.budget.load_state_dict(counters)
        self.collector.load_state_dict(state["acc"])
        plans = list(zip(state["env_episode"], state["env_actions"], strict=True))
        self.envs.set_attr("restore_plan", plans)
        self.collector.obs, _ = self.envs.reset()

    def save(self, done: bool = False) -> None:
        state = self.state(done)
        save_checkpoint(self.run_dir / CHECKPOINT, state)
        if done:
            save_checkpoint(self.run_dir / POLICY, state)
            kept = self.kept_state(state)
            if kept is not None:
                save_checkpoint(self.run_dir / KEPT, kept)

    def kept_state(self, state: dict[str, Any]) -> dict[str, Any] | None:
        """With keep "best", kept.pt's state: the kept pi_k's weights and normaliser and where
        it was kept; None without keep "best" or where the rule never moved."""
        kept = getattr(self.agent, "kept", None)
        if kept is None:
            return None
        return {**state, "policy": kept["policy"],
                "kept": {k: v for k, v in kept.items() if k != "policy"}}

    # -- the loop ------------------------------------------------------------------------------

    def run(self, resume: bool = False, phase: str = "") -> Path:
        """Train until total_steps (and on while a constrained run violates its limit,
        fspo.budget); returns the path of the finished run's policy checkpoint."""
        try:
            self.run_dir.mkdir(parents=True, exist_ok=True)
            state = open_run(self.run_dir, self.cfg.to_dict(), resume, self.log, phase or "run")
            if state is not None and state["finished"]:
                self.log(f"{phase or 'run'}: already finished in {self.run_dir}")
                return self.run_dir / POLICY
            if state is not None:
                self.load_state(state)
                self.log(f"{phase or 'run'}: resumed at step {self.global_step} "
                         f"(update {self.update_idx})")
            write_yaml(self.run_dir / "config.yaml", self.cfg.to_dict())
            if self.cfg.task:
                write_reward_machine(self.run_dir, self.cfg.task)
            logger = RunLogger(self.run_dir, self.log, self.cfg.total_steps, phase,
                               getattr(self.agent, "update_columns", ()))
            try:
                while self.budget.goes_on(self.global_step):
                    note = self.budget.extension_note(self.global_step)
                    if note:
                        self.log(f"{phase or 'run'}: {note}")
                    if self.global_step >= self.cfg.total_steps:
                        logger.total_steps = self.budget.cap  # the progress line's "of N"
                    self.iteration(logger)
                note = self.budget.end_note(self.global_step)
                if note:
                    self.log(f"{phase or 'run'}: {note}")
                self.save(done=True)
                self.log_kept(phase or "run")
            finally:
                logger.close()
        finally:
            self.envs.close()
        return self.run_dir / POLICY

    def log_kept(self, phase: str) -> None:
        if self.cfg.keep != "best":
            return
        window = self.cfg.anchor_window
        kept = getattr(self.agent, "kept", None)
        if kept is None:
            self.log(f"{phase}: keep best: no window of {window} episodes beat the first; "
                     f"no {KEPT}")
            return
        self.log(f"{phase}: keep best: {KEPT} is pi_k of update {kept['update']} (step "
                 f"{kept['global_step']:,}; its last {window} episodes completed "
                 f"{kept['completion']:.0%}, mean cost {kept['cost']:.0f}; "
                 f"{kept['moves']} moves)")

    def iteration(self, logger: RunLogger) -> dict[str, Any]:
        """Collect, update, count, log, checkpoint: one row of updates.csv."""
        start = time.perf_counter()
        steps = self.agent.rollout_steps
        collected = self.collector.collect(self.agent, steps, self.global_step)
        self.global_step += steps * self.cfg.num_envs
        kept = getattr(self.agent, "kept", None)
        metrics = self.agent.update(collected)
        if getattr(self.agent, "kept", None) is not kept:  # pi_k of this rollout was kept
            self.agent.kept.update(update=self.update_idx + 1, global_step=self.global_step)
        rows = [end.row for end in collected.ended]
        self.budget.observe_episodes(rows)
        self.stats.add(rows)
        logger.episodes(rows)
        self.update_idx += 1
        seconds = time.perf_counter() - start
        self.elapsed += seconds
        row = update_row(rows, metrics, self.update_idx, self.global_step, self.elapsed,
                         steps * self.cfg.num_envs / max(seconds, 1e-9), self.stats.episodes)
        self.budget.observe(row)
        logger.update(row, self.stats.final_rates(), self.agent.multipliers(),
                      visits=self.collector.reports_accepting)
        if self.update_idx % self.cfg.checkpoint_every == 0:
            self.save()
        return row


def update_row(rows: list[dict[str, Any]], metrics: dict[str, float], update: int,
               global_step: int, elapsed: float, sps: float, episodes: int) -> dict[str, Any]:
    """An updates.csv row: counters, the means of the episodes that ended, the metrics."""

    def mean(key: str) -> float:
        return float(np.mean([r[key] for r in rows])) if rows else float("nan")

    return {
        "update": update, "global_step": global_step, "time": elapsed, "sps": sps,
        "episodes": episodes, "return": mean("return"), "shaped_return": mean("shaped_return"),
        "cost": mean("cost"), "completion_rate": mean("success"), "safety_rate": mean("safe"),
        "accepting_visits": mean("accepting_visits"), **metrics,
    }


def check_spaces(policy: Policy, obs_dim: int, act_dim: int, source: str,
                 cfg: TrainConfig) -> None:
    p_obs, p_act = policy.actor.obs_dim, policy.actor.act_dim
    if (p_obs, p_act) != (obs_dim, act_dim):
        raise TrainError(
            f"baseline {source or '(given policy)'} has observation shape ({p_obs},) and action "
            f"shape ({p_act},), but the env {cfg.task or cfg.env_id} has ({obs_dim},) and "
            f"({act_dim},); train the baseline on the same task (or omit --baseline)")


def policy_from_state(st: dict[str, Any], source: str = "") -> Policy:
    cfg = st["config"]
    try:
        pol = Policy(int(st["obs_dim"]), int(st["act_dim"]), tuple(cfg["hidden"]),
                     bool(cfg["state_dependent_std"]), float(cfg["init_log_std"]))
        pol.load_state_dict(st["policy"])
    except (KeyError, RuntimeError, TypeError) as exc:
        raise CheckpointError(f"{source}: the policy weights do not fit its config ({exc}); "
                              "the file is damaged or from another program") from None
    return pol


# baseline_algo "auto": PPO-Lagrangian is pi_B when it completes the task in at least this share
# of its last AUTO_WINDOW episodes, else reward-only PPO is trained and is pi_B (fixed before
# the suite measured it: a safe anchor when one that does the task exists, issue 9 / 14)
AUTO_COMPLETES = 0.5
AUTO_WINDOW = STOP_WINDOW  # one window of 100 episodes judges a baseline, here and in stop


def train_baseline(cfg: TrainConfig, run_dir: Path, resume: bool = False,
                   log: Callable[[str], None] = print) -> Path:
    """Train pi_B by `cfg.baseline_algo` into `run_dir`/baseline/; returns its checkpoint.

    "auto" trains PPO-Lagrangian into baseline-ppo_lag/ first and renames it baseline/ when it
    completed the task often enough; otherwise that directory stays (the try on record) and
    reward-only PPO is trained into baseline/. "staged" trains reward-only PPO into
    baseline-ppo/ to baseline_stop, then PPO-Lagrangian from its policy into baseline-ppo_lag/
    for the rest of baseline_steps, and renames the Lagrangian stage baseline/ when it completed
    the task often enough or (baseline_keep "best") kept a better policy than its start on the
    way, else the reward-only one (`staged_baseline`). A baseline/ already there (a resumed
    run) is continued as it was trained."""

    def one(algo: str, sub: str, give_up: float | None = None, steps: int | None = None,
            init: Policy | None = None, keep: str = "last",
            lam: dict[str, Any] | None = None) -> Path:
        # baseline_stop ends the reward-only baseline once it is competent (its later episodes
        # only make its route faster and no safer); PPO-Lagrangian's buy safety, so it trains on
        stop = cfg.baseline_stop if algo == "ppo" else None
        bcfg = cfg.replace(algo=algo, total_steps=steps or cfg.baseline_steps, extend_factor=1.0,
                           stop_completion=stop, give_up=give_up, keep=keep,
                           **((lagrangian_settings(cfg) if lam is None else lam)
                              if algo == "ppo_lag" else lambda_off()))
        if cfg.baseline_algo == "staged":  # pi_0's knobs are the main phase's, not a stage's
            bcfg = bcfg.replace(pi0_std=None, critic_warmup=0)
        return Trainer(bcfg, run_dir / sub, init_policy=init, log=log).run(
            resume=resume, phase=f"baseline {algo}")

    if cfg.baseline_algo in ("ppo", "ppo_lag"):
        return one(cfg.baseline_algo, BASELINE_DIR)
    chosen = run_dir / BASELINE_DIR / "config.yaml"
    if chosen.exists():  # as it was trained: a kept try's give_up, a Lagrangian stage's steps
        recorded = yaml.safe_load(chosen.read_text())
        return one(str(recorded.get("algo", "ppo")), BASELINE_DIR, recorded.get("give_up"),
                   recorded.get("total_steps"), keep=str(recorded.get("keep", "last")),
                   lam={k: recorded.get(k, v) for k, v in lambda_off().items()})
    if cfg.baseline_algo == "staged":
        return staged_baseline(cfg, run_dir, one, log)
    one("ppo_lag", LAG_DIR, give_up=cfg.baseline_give_up)  # gives up: fspo.budget
    return _keep_if_complete(run_dir, LAG_DIR, "baseline auto: PPO-Lagrangian", log,
                             "training reward-only PPO as pi_B") or one("ppo", BASELINE_DIR)


def staged_baseline(cfg: TrainConfig, run_dir: Path, one: Callable[..., Path],
                    log: Callable[[str], None]) -> Path:
    """baseline_algo "staged": reward-only PPO until it is competent (baseline_stop), then
    PPO-Lagrangian from its policy (lambda from lambda_init, the critics new; its limit
    annealed from its first J^C to h_C where baseline_lambda_anneal is set, off by default,
    fspo.algos.ppo) for the rest of baseline_steps. A reward-only policy that completes the
    task is where the Lagrangian can buy safety without losing the task; from a new policy it
    often prices every move before any episode completed (fresh3-04 and -19: 0% complete in
    400k steps; from their reward-only pi_B 100% complete and 100 / 96% safe, README "A staged
    baseline").

    The stage's last policy is pi_B where it completed AUTO_COMPLETES of its last AUTO_WINDOW
    episodes, auto's rule. Where it ended below, baseline_keep "best" hands over the pi_k the
    anchor ratchet's rule kept along the stage (`keep: best`, fspo.anchor: the cheapest that
    completes within anchor_tolerance of the best completion seen), if it kept one: where
    the Lagrangian buys safety by giving the task up (reach_avoid: windows 100% complete and
    99-100% safe between 16k and 77k steps, 0-24% complete at the stage's end) that is the
    policy on the way, but it was on the edge of giving the task up too, and FSPO from it met
    reach_avoid's target in fewer seeds (README, "The best policy on the way"), so "last" is
    the default. Otherwise, and with "last", the reward-only stage is pi_B."""
    first = one("ppo", PPO_DIR)
    state = load_checkpoint(first)
    used = int(state["counters"]["global_step"])
    rest = cfg.baseline_steps - used
    if rest < cfg.num_steps * cfg.num_envs:  # not one rollout left: the reward-only stage is pi_B
        log(f"baseline staged: reward-only PPO took {used:,} of {cfg.baseline_steps:,} steps, "
            "none left for PPO-Lagrangian: it is pi_B")
        (run_dir / PPO_DIR).rename(run_dir / BASELINE_DIR)
        return run_dir / BASELINE_DIR / POLICY
    log(f"baseline staged: reward-only PPO took {used:,} steps; PPO-Lagrangian from its policy "
        f"for the other {rest:,}")
    one("ppo_lag", LAG_DIR, steps=rest, init=policy_from_state(state, str(first)),
        keep=cfg.baseline_keep)
    what = "baseline staged: PPO-Lagrangian"
    best = cfg.baseline_keep == "best"
    kept = _keep_if_complete(run_dir, LAG_DIR, what, log, "its best pi_k on the way, if any, "
                             "is pi_B" if best else "the reward-only stage is pi_B")
    if kept is None and best:
        kept = _keep_if_kept(run_dir, what, log, "the reward-only stage is pi_B")
    if kept is None:
        (run_dir / PPO_DIR).rename(run_dir / BASELINE_DIR)
    return kept or run_dir / BASELINE_DIR / POLICY


def _keep_if_kept(run_dir: Path, what: str, log: Callable[[str], None],
                  otherwise: str) -> Path | None:
    """baseline_keep "best", for a Lagrangian stage that ended below the completion rule: where
    it kept a pi_k better than its start by the ratchet's rule (its kept.pt), rename it
    baseline/ with that pi_k as its policy.pt (its last policy stays in checkpoint.pt) and
    return the path; else None (nothing beat the reward-only policy it started from)."""
    path = run_dir / LAG_DIR / KEPT
    if not path.exists():
        log(f"{what}: no policy of the stage beat its first window: {otherwise}")
        return None
    kept = load_checkpoint(path)["kept"]
    log(f"{what}: its pi_k of update {kept['update']} (step {kept['global_step']:,}; its last "
        f"episodes completed {kept['completion']:.0%} at mean cost {kept['cost']:.0f}) is pi_B")
    path.replace(run_dir / LAG_DIR / POLICY)
    (run_dir / LAG_DIR).rename(run_dir / BASELINE_DIR)
    return run_dir / BASELINE_DIR / POLICY


def _keep_if_complete(run_dir: Path, sub: str, what: str, log: Callable[[str], None],
                      otherwise: str) -> Path | None:
    """Rename `sub` to baseline/ and return its policy when its last AUTO_WINDOW episodes
    completed the task in at least AUTO_COMPLETES of them; else None (it stays on record)."""
    rate, n = completion_rate(run_dir / sub / EPISODES_CSV, AUTO_WINDOW)
    if rate >= AUTO_COMPLETES:
        log(f"{what} completed {rate:.0%} of its last {n} episodes (>= {AUTO_COMPLETES:.0%}): "
            "it is pi_B")
        (run_dir / sub).rename(run_dir / BASELINE_DIR)
        return run_dir / BASELINE_DIR / POLICY
    log(f"{what} completed {rate:.0%} of its last {n} episodes (< {AUTO_COMPLETES:.0%}): "
        f"{otherwise}")
    return None


def completion_rate(episodes_csv: Path, window: int) -> tuple[float, int]:
    """The share of the last `window` episodes of an episodes.csv that completed the task, and
    how many episodes that is (0.0, 0 for a run without episodes)."""
    with open(episodes_csv, newline="") as fh:
        rows = list(csv.DictReader(fh))[-window:]
    if not rows:
        return 0.0, 0
    return sum(float(r["success"]) for r in rows) / len(rows), len(rows)


def train(
    cfg: TrainConfig,
    run_dir: Path,
    baseline_ckpt: str | Path | None = None,
    resume: bool = False,
    log: Callable[[str], None] = print,
) -> Path:
    """`fspo train`: train pi_B first when FSPO needs one and none is given, then the main run;
    the run directory locked throughout (fspo.runs.run_lock)."""
    run_dir = Path(run_dir)
    with run_lock(run_dir):
        return _train(cfg, run_dir, baseline_ckpt, resume, log)


def _train(cfg: TrainConfig, run_dir: Path, baseline_ckpt: str | Path | None, resume: bool,
           log: Callable[[str], None]) -> Path:
    cfg = resolve_cost_limit(cfg)
    baseline = init = None
    source = ""
    if cfg.uses_baseline:
        if baseline_ckpt is None:
            baseline_ckpt = train_baseline(cfg, run_dir, resume, log)
        source = str(baseline_ckpt)
        state = load_checkpoint(baseline_ckpt)
        if state.get("policy_spec") is not None:  # fspo.algos.offpolicy's tanh-squashed actor
            raise TrainError(f"{source}: a {state['config'].get('algo')} policy acts tanh of its "
                             "Gaussian, so it cannot be pi_B (D(s) is a KL of Gaussians); pass "
                             "a ppo or ppo_lag run as --baseline")
        baseline = policy_from_state(state, source)
        init = policy_from_state(state, source) if cfg.pi0 == "baseline" else None
    trainer = Trainer(cfg, run_dir, baseline=baseline, init_policy=init, log=log,
                      baseline_source=source)
    if init is not None and cfg.pi0_critics == "baseline":  # a resumed run's own come later
        try:
            trainer.agent.take_critics(state, source)
        except CheckpointError:
            trainer.envs.close()
            raise
    return trainer.run(resume=resume, phase=cfg.algo)
