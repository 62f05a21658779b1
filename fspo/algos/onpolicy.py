"""What the on-policy families share: pi_theta with its critics V^R, V^C, V^D, the rollout of
pi_k, its return scales, the baseline pi_B and the J estimates.

An `OnPolicyAgent` is driven by the collector (`act`, `observe`, one rollout of
`rollout_steps` vector steps), then `update` finishes the rollout (log-likelihoods, values,
the normaliser, D(s)), builds the GAE batch, estimates J^C and J^D from the episodes that
ended, and hands the batch to its family's update function (`improve`).

J estimates (eqs. 12, 17-21): J^D is the mean discounted episode sum of D(s_t) over the
episodes that ended during the rollout, topped up with the phase's most recent earlier ones to
at least `j_episodes` (fspo.stats.EpisodeWindow); J^C their mean undiscounted episode cost
(cost_measure "episode", the unit of a task's cost.limit) or discounted sum ("discounted", the
paper's definition). When no episode ended the previous estimate is kept; before the first
episode ends, the mean sums so far of the episodes in progress: a lower bound, but in the
limit's unit (the critics' mean value used before was a discounted cost-to-go per state,
issue 8).
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import torch

from fspo import losses
from fspo.anchor import AnchorRatchet
from fspo.buffer import Batch, ReturnScale, Rollout
from fspo.collector import Collected, EnvStep
from fspo.config import TrainConfig
from fspo.networks import Critics, Policy, gaussian_entropy, gaussian_kl, gaussian_log_prob
from fspo.runs import CheckpointError
from fspo.stats import EpisodeWindow


# the updates.csv columns of a policy update that a critic warm-up rollout leaves empty (nan)
WARMUP_IDLE = ("nu", "mu", "lambda", "loss_pi", "approx_kl", "proj_d_kl", "proj_c_kl", "D_hat",
               "C_hat", "tr_case", "tr_step", "h_D")


class DiscountedEpisodeSums:
    """Per env, the running sum_t gamma^t x_t of a signal that is known only once a rollout is
    complete (D(s_t) needs pi_k's distributions at all its states), carried across rollouts:
    an episode that spans rollouts keeps every part (issue 8: an episode end used to reset the
    sum before the rollout's D(s_t) was added, so J^D kept only the last part)."""

    def __init__(self, num_envs: int, gamma: float) -> None:
        self.gamma = gamma
        self.running = [0.0] * num_envs

    def add(self, signal: np.ndarray, collected: Collected) -> list[float]:
        """Add a (T, N) signal; the sums of the episodes that ended, in `collected.ended`
        order."""
        discounted = (self.gamma ** collected.episode_step) * signal
        ends = {(end.t, end.env) for end in collected.ended}
        closed: dict[tuple[int, int], float] = {}
        steps, n = discounted.shape
        for t in range(steps):
            for i in range(n):
                self.running[i] += float(discounted[t, i])
                if (t, i) in ends:
                    closed[t, i] = self.running[i]
                    self.running[i] = 0.0
        return [closed[end.t, end.env] for end in collected.ended]


class OnPolicyAgent:
    """Subclasses implement `improve(batch) -> metrics` (their family's update) and
    `multipliers()`; everything else is shared."""

    def __init__(self, cfg: TrainConfig, obs_dim: int, act_dim: int,
                 baseline: Policy | None = None, init_policy: Policy | None = None) -> None:
        self.cfg, self.obs_dim, self.act_dim = cfg, obs_dim, act_dim
        assert cfg.h_c is not None, "resolve_cost_limit first"
        self.h_c = cfg.h_c  # the cost limit h^C, in the unit of cost_measure
        self.rollout_steps = cfg.num_steps
        self.policy = Policy(obs_dim, act_dim, cfg.hidden, cfg.state_dependent_std,
                             cfg.init_log_std)
        if init_policy is not None:  # pi_0 = pi_B (Sec. III-A): same weights, same normaliser
            self.policy.load_state_dict(init_policy.state_dict())
            if cfg.pi0_std is not None:  # a quieter (or noisier) pi_0 than pi_B, same mean
                self.policy.actor.scale_std(cfg.pi0_std)
        self.critics = Critics(obs_dim, cfg.hidden)
        self.actor_opt = torch.optim.Adam(self.policy.actor.parameters(), lr=cfg.lr, eps=1e-5)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=cfg.critic_lr, eps=1e-5)
        self.baseline = baseline
        if baseline is not None:
            baseline.requires_grad_(False)
        # anchor "ratchet": pi_B moves on to pi_k where pi_k is better (fspo.anchor)
        self.ratchet = None
        key = "cost" if cfg.cost_measure == "episode" else "discounted_cost"
        if baseline is not None and cfg.anchor == "ratchet":
            self.ratchet = AnchorRatchet(cfg.anchor_window, cfg.anchor_tolerance, self.h_c, key,
                                         cfg.anchor_guard, cfg.anchor_guard_shrink)
        # keep "best" (TrainConfig.keep): the same rule picks the phase's kept.pt; kept holds
        # that pi_k's policy state (weights and normaliser) as it acted, the window's record
        # and the number of moves (the trainer adds the update and step it was kept at)
        self.keeper = None
        if cfg.keep == "best":
            self.keeper = AnchorRatchet(cfg.anchor_window, cfg.anchor_tolerance, self.h_c, key)
        self.kept: dict[str, Any] | None = None
        self.rollout = Rollout(cfg.num_steps, cfg.num_envs, obs_dim, act_dim)
        self.scalers = [ReturnScale(cfg.num_envs, cfg.gamma) for _ in range(3)]  # R, C, D
        self.div_sums = DiscountedEpisodeSums(cfg.num_envs, cfg.gamma)
        self.j_c: float | None = None
        self.j_d: float | None = None
        self.j_window = EpisodeWindow(cfg.j_episodes)
        self._finals: list[tuple[int, int, np.ndarray]] = []  # (t, env, final obs)
        self._norm: tuple[torch.Tensor, torch.Tensor, float] | None = None
        # rollouts left in which only the critics learn (cfg.critic_warmup): a run from a
        # trained pi_0 (init_policy) only; from a fresh policy there is nothing to keep
        self.warmup_left = cfg.critic_warmup if init_policy is not None else 0

    # -- the collector's side ----------------------------------------------------------------

    def normalise(self, obs: torch.Tensor) -> torch.Tensor:
        mean, inv_std, clip = self._norm or self._freeze_norm()
        return ((obs - mean) * inv_std).clamp_(-clip, clip)

    def _freeze_norm(self) -> tuple[torch.Tensor, torch.Tensor, float]:
        # pi_k's normaliser is fixed for the rollout and updated with it afterwards: every
        # stored step is normalised alike, and acting does only what it needs (speed)
        norm = self.policy.norm
        self._norm = (norm.mean.to(torch.float32), torch.rsqrt(norm.var + 1e-8).to(torch.float32),
                      norm.clip)
        return self._norm

    def act(self, t: int, obs: torch.Tensor) -> torch.Tensor:
        """a ~ pi_k(.|s_t), stored with pi_k's distribution at s_t."""
        if t == 0:
            self._freeze_norm()
            self._finals = []
        rollout, norm_obs = self.rollout, self.normalise(obs)
        mean, log_std = self.policy.actor(norm_obs)
        action = mean + torch.exp(log_std) * torch.randn_like(mean)
        rollout.obs[t], rollout.raw_obs[t], rollout.actions[t] = norm_obs, obs, action
        rollout.mean[t], rollout.log_std[t] = mean, log_std
        return action

    def observe(self, t: int, step: EnvStep) -> None:
        rollout = self.rollout
        rollout.rewards[t] = torch.as_tensor(np.asarray(step.reward, dtype=np.float32))
        rollout.costs[t] = torch.as_tensor(step.cost, dtype=torch.float32)
        rollout.terminated[t] = torch.as_tensor(step.terminated)
        rollout.dones[t] = torch.as_tensor(step.done)
        gamma_b = self.cfg.gamma_accepting
        rollout.discounts[t] = float("nan")  # nan: gamma
        if gamma_b is not None and step.accepting.any():  # Bozkurt et al.: gamma_B on visits
            rollout.discounts[t, torch.as_tensor(step.accepting)] = gamma_b
        for i in np.flatnonzero(step.done):
            self._finals.append((t, int(i), step.next_obs[i]))

    # -- after the rollout -------------------------------------------------------------------

    @torch.no_grad()
    def finish_rollout(self, collected: Collected) -> None:
        """Batched over the rollout: log pi_k(a|s), V(s_t), V(final obs), V(s_T) with pi_k's
        normaliser; then the normaliser update and D(s_t) = KL(pi_k(.|s_t) || pi_B(.|s_t))
        (Sec. II-C) with each ended episode's discounted sum of D."""
        rollout, steps, n = self.rollout, self.cfg.num_steps, self.cfg.num_envs
        rollout.logp.copy_(gaussian_log_prob(rollout.mean, rollout.log_std, rollout.actions))
        values = self.critics(rollout.obs.reshape(-1, self.obs_dim))
        rollout.values.copy_(values.reshape(steps, n, 3))
        rollout.final_values.zero_()
        if self._finals:
            final_obs = torch.as_tensor(np.stack([obs for _, _, obs in self._finals]))
            final_values = self.critics(self.normalise(final_obs))
            for k, (t, i, _) in enumerate(self._finals):
                rollout.final_values[t, i] = final_values[k]
        last = torch.as_tensor(collected.last_obs.reshape(n, -1))
        self.last_values = self.critics(self.normalise(last))
        self._norm = None
        self.policy.norm.update(rollout.raw_obs.reshape(-1, self.obs_dim))
        if self.baseline is not None:
            b_mean, b_log_std = self.baseline.dist_raw(rollout.raw_obs.reshape(-1, self.obs_dim))
            rollout.div.copy_(gaussian_kl(rollout.mean.reshape(-1, self.act_dim),
                                     rollout.log_std.reshape(-1, self.act_dim),
                                     b_mean, b_log_std).reshape(steps, n))
        else:
            rollout.div.zero_()
        sums = self.div_sums.add(rollout.div.double().numpy(), collected)
        for end, div in zip(collected.ended, sums, strict=True):
            end.row["discounted_div"] = div

    def rollout_batch(self) -> Batch:
        """GAE of reward, cost and divergence, each in its critic's unit (ReturnScale)."""
        rollout = self.rollout
        signals = (rollout.rewards, rollout.costs, rollout.div)
        for scaler, signal in zip(self.scalers, signals, strict=True):
            scaler.update(signal, rollout.dones)
        s_r, s_c, s_d = (scaler.scale for scaler in self.scalers)
        return rollout.batch(self.last_values, self.cfg.gamma, self.cfg.gae_lambda, (s_r, s_c, s_d))

    def estimate_j(self, collected: Collected) -> None:
        """J^C and J^D from the episodes that ended (module docstring)."""
        episodes = self.cfg.cost_measure == "episode"
        key = "cost" if episodes else "discounted_cost"
        means = self.j_window.add([(end.row[key], end.row["discounted_div"])
                                   for end in collected.ended])
        if means is not None:
            self.j_c, self.j_d = means
            return
        if self.j_c is None:
            running = collected.running_cost if episodes else collected.running_discounted_cost
            self.j_c = float(np.mean(running))
        if self.j_d is None:
            self.j_d = float(np.mean(self.div_sums.running))

    def update(self, collected: Collected) -> dict[str, float]:
        """Everything after line 4 of Algorithm 1 for one rollout; the update's metrics."""
        # pi_k as it acted (before the normaliser's update) where it is to become pi_B
        rows = [end.row for end in collected.ended]
        snapshot = None
        if self.ratchet is not None and self.ratchet.offer(rows):
            snapshot = copy.deepcopy(self.policy.state_dict())
        if self.keeper is not None and self.keeper.offer(rows):
            assert self.keeper.record is not None  # a move sets it
            self.kept = {"policy": snapshot or copy.deepcopy(self.policy.state_dict()),
                         "completion": self.keeper.record.completion,
                         "cost": self.keeper.record.cost, "moves": self.keeper.moves}
        self.finish_rollout(collected)
        batch = self.rollout_batch()
        self.estimate_j(collected)
        assert self.j_c is not None and self.j_d is not None
        metrics = {"J_C": self.j_c, "J_D": self.j_d, "div_mean": float(self.rollout.div.mean())}
        if self.warmup_left > 0:
            self.warmup_left -= 1
            metrics.update(self.warm_up_critics(batch))
        else:
            metrics.update(self.improve(batch))
        if snapshot is not None:  # this update's D-hat used the old anchor, the next one's
            assert self.baseline is not None
            self.baseline.load_state_dict(snapshot)
        elif self.ratchet is not None and self.ratchet.lost():
            self.roll_back()
        if self.ratchet is not None:
            metrics["anchor_moves"] = float(self.ratchet.moves)
            if self.ratchet.guard is not None:
                metrics["rollbacks"] = float(self.ratchet.rollbacks)
                metrics["trust"] = self.ratchet.trust
        return metrics

    def warm_up_critics(self, batch: Batch) -> dict[str, float]:
        """One rollout of cfg.critic_warmup: the critics' epochs of step 1 on the batch, and
        nothing else (pi_k, its optimiser and the multipliers are left as they are)."""
        idle = dict.fromkeys(WARMUP_IDLE, float("nan"))
        return {**idle, **self.multipliers(), "loss_v": fit_critics(self, batch),
                "entropy": float(gaussian_entropy(batch.log_std).mean())}

    def roll_back(self) -> None:
        """The ratchet's guard (fspo.anchor): pi_k, which has lost the task, becomes the anchor
        again (weights and normaliser), with a fresh optimiser (Adam's moments belong to the
        updates that walked away)."""
        assert self.baseline is not None and self.ratchet is not None
        self.policy.load_state_dict(self.baseline.state_dict())
        self.actor_opt = torch.optim.Adam(self.policy.actor.parameters(), lr=self.cfg.lr,
                                          eps=1e-5)
        self.ratchet.roll_back()

    def cost_step_kl(self) -> float:
        """Step 3's KL bound: proj_target_kl, shrunk by the guard's rollbacks (fspo.anchor)."""
        trust = self.ratchet.trust if self.ratchet is not None else 1.0
        return self.cfg.proj_target_kl * trust

    @property
    def update_columns(self) -> tuple[str, ...]:
        # "rollbacks" only with a guard: the columns of a default run are as they were, so
        # a run begun before the guard existed resumes with the header it has
        if self.ratchet is None:
            return ()
        return ("anchor_moves",) + (("rollbacks", "trust") if self.ratchet.guard is not None
                                    else ())

    def improve(self, batch: Batch) -> dict[str, float]:
        raise NotImplementedError

    def multipliers(self) -> dict[str, float]:
        raise NotImplementedError

    def take_critics(self, state: dict[str, Any], source: str) -> None:
        """pi0_critics "baseline": V^R and V^C and their return scales from pi_B's checkpoint
        `state` (TrainConfig.pi0_critics); V^D and its scale stay new. The scales' running
        returns restart at 0 for this run's envs, as its episodes do. CheckpointError where
        the file has no critics of this run's shape."""
        try:
            for i, name in enumerate(Critics.names):
                if name == "div":
                    continue
                prefix = f"nets.{i}."
                head = {k[len(prefix):]: v for k, v in state["critics"].items()
                        if k.startswith(prefix)}
                self.critics.nets[i].load_state_dict(head)  # strict: a missing key raises
                ret = torch.zeros_like(self.scalers[i].ret)  # this run's envs, not pi_B's
                self.scalers[i].load_state_dict(state["scalers"][i])
                self.scalers[i].ret = ret
        except (KeyError, IndexError, TypeError, RuntimeError) as exc:
            raise CheckpointError(
                f"{source}: no critics of this run's shape to start from ({exc}); train pi_B "
                "with the same hidden sizes, or leave pi0_critics fresh") from None

    # -- checkpoints -------------------------------------------------------------------------

    def state_dict(self) -> dict[str, Any]:
        return {
            "policy": self.policy.state_dict(),
            "critics": self.critics.state_dict(),
            "actor_opt": self.actor_opt.state_dict(),
            "critic_opt": self.critic_opt.state_dict(),
            "scalers": [scaler.state_dict() for scaler in self.scalers],
            "baseline": None if self.baseline is None else self.baseline.state_dict(),
            "j_c": self.j_c,
            "j_d": self.j_d,
            "j_window": self.j_window.state_dict(),
            "div_running": list(self.div_sums.running),
            "anchor": None if self.ratchet is None else self.ratchet.state_dict(),
            "keeper": None if self.keeper is None else self.keeper.state_dict(),
            "kept": self.kept,
            "warmup_left": self.warmup_left,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.policy.load_state_dict(state["policy"])
        self.critics.load_state_dict(state["critics"])
        self.actor_opt.load_state_dict(state["actor_opt"])
        self.critic_opt.load_state_dict(state["critic_opt"])
        for scaler, scaler_state in zip(self.scalers, state["scalers"], strict=True):
            scaler.load_state_dict(scaler_state)
        if state.get("baseline") is not None and self.baseline is not None:
            self.baseline.load_state_dict(state["baseline"])
        self.j_c, self.j_d = state["j_c"], state["j_d"]
        self.j_window.load_state_dict(state.get("j_window"))  # none in a run recorded before
        self.warmup_left = int(state.get("warmup_left", 0))  # none in a run recorded before
        if self.ratchet is not None and state.get("anchor") is not None:
            self.ratchet.load_state_dict(state["anchor"])
        if self.keeper is not None and state.get("keeper") is not None:
            self.keeper.load_state_dict(state["keeper"])
        self.kept = state.get("kept")
        running = state.get("div_running") or state.get("acc", {}).get("disc_div")
        if running is not None:
            self.div_sums.running = [float(v) for v in running]


def fit_critics(agent: OnPolicyAgent, batch: Batch) -> float:
    """V^R, V^C, V^D fitted as in the reward step (update_epochs epochs of num_minibatches Adam
    minibatches on the GAE targets), the policy left alone: the trust-region families' critic
    fit (fspo.algos.trust_region; the CPO reference code fits its value baselines by a
    trust-region regression, the project's fit keeps the families comparable) and the critic
    warm-up. Returns the mean value loss."""
    cfg, size = agent.cfg, batch.obs.shape[0]
    minibatch = size // cfg.num_minibatches
    total, steps = 0.0, 0
    for _ in range(cfg.update_epochs):
        order = torch.randperm(size)
        for start in range(0, size, minibatch):
            total += _critic_step(agent, batch, order[start:start + minibatch])
            steps += 1
    return total / max(steps, 1)


def reward_step(agent: OnPolicyAgent, batch: Batch, advantages: torch.Tensor
                ) -> dict[str, float]:
    """Line 5 of Algorithm 1: eq. 7 (PPO-clip) or eq. 6 (KL-penalised surrogate) on
    `advantages`, minibatch epochs stopped early past target_kl (the trust region of eqs. 6-7,
    enforced as in PPO implementations); the critics are fitted on the same minibatches."""
    cfg = agent.cfg
    size = batch.obs.shape[0]
    minibatch = size // cfg.num_minibatches
    stats = {"loss_pi": 0.0, "loss_v": 0.0, "approx_kl": 0.0, "entropy": 0.0}
    steps = 0
    for _ in range(cfg.update_epochs):
        order = torch.randperm(size)
        for start in range(0, size, minibatch):
            idx = order[start:start + minibatch]
            loss_pi, entropy = _policy_step(agent, batch, advantages, idx)
            loss_v = _critic_step(agent, batch, idx)
            stats["loss_pi"] += loss_pi
            stats["loss_v"] += loss_v
            stats["entropy"] += entropy
            steps += 1
        with torch.no_grad():
            mean, log_std = agent.policy.actor(batch.obs)
            stats["approx_kl"] = float(gaussian_kl(batch.mean, batch.log_std, mean, log_std).mean())
        if cfg.target_kl and stats["approx_kl"] > cfg.target_kl:
            break
    for key in ("loss_pi", "loss_v", "entropy"):
        stats[key] /= max(steps, 1)
    return stats


def _policy_step(agent: OnPolicyAgent, batch: Batch, advantages: torch.Tensor,
                 idx: torch.Tensor) -> tuple[float, float]:
    cfg = agent.cfg
    mean, log_std = agent.policy.actor(batch.obs[idx])
    ratio = torch.exp(gaussian_log_prob(mean, log_std, batch.actions[idx]) - batch.logp[idx])
    adv = advantages[idx]
    adv = losses.standardised(adv)
    if cfg.reward_step == "clip":
        loss_pi = losses.ppo_clip_loss(ratio, adv, cfg.clip_eps)
    else:
        kl_old = gaussian_kl(batch.mean[idx], batch.log_std[idx], mean, log_std)
        loss_pi = losses.kl_penalty_loss(ratio, adv, kl_old, cfg.alpha)
    entropy = gaussian_entropy(log_std).mean()
    agent.actor_opt.zero_grad()
    (loss_pi - cfg.ent_coef * entropy).backward()
    torch.nn.utils.clip_grad_norm_(agent.policy.actor.parameters(), cfg.max_grad_norm)
    agent.actor_opt.step()
    return float(loss_pi.detach()), float(entropy.detach())


def _critic_step(agent: OnPolicyAgent, batch: Batch, idx: torch.Tensor) -> float:
    values = agent.critics(batch.obs[idx])
    returns = torch.stack([batch.ret_r[idx], batch.ret_c[idx], batch.ret_d[idx]], dim=-1)
    loss_v = losses.value_loss(values, returns)
    agent.critic_opt.zero_grad()
    loss_v.backward()
    torch.nn.utils.clip_grad_norm_(agent.critics.parameters(), agent.cfg.max_grad_norm)
    agent.critic_opt.step()
    return float(loss_v.detach())
