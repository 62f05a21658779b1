"""The training configuration: one frozen pydantic model, loaded from YAML with every error of a
file reported at once, each naming the file, the key and its line (STYLE.md principle 3,
issue 8).

`TrainConfig`'s fields are the one list of training options: their types give the choices
(`Literal`), their bounds the checks, their descriptions the help of `fspo train`'s flags, and
any of them can be set on the command line (`fspo train --set KEY=VALUE`).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator

from fspo.arena.options import (ArenaOptions, Distance, EpsilonEncoding, FailurePotential,
                                RmPotential, Shaping)
from fspo.validation import (
    Document,
    FileError,
    Problem,
    TupleOf,
    Whole,
    problems_from,
    read_yaml,
)

_ARENA = ArenaOptions()


@dataclass(frozen=True)
class Variant:
    """What an algorithm does, decided once from its name (the update reads these flags)."""

    family: str  # the update function: "fspo" (FSPO and SPO, Algorithm 1), "ppo", ...
    uses_baseline: bool  # needs pi_B (trained first when no --baseline is given)
    projects_divergence: bool  # step 2 (eqs. 10-12) and the nu update (eqs. 18/20)
    projects_cost: bool  # step 3 (eqs. 15-17) and the mu update (eqs. 19/21)
    multiplier_rule: str  # "manual" (eqs. 18-19) or "learned" (eqs. 20-21)
    lagrangian: bool  # PPO-Lagrangian: reward step on (A^R - lambda A^C) / (1 + lambda)


# The algorithms, spelled out (mypy reads only literal values in a Literal); VARIANTS gives each
# its Variant (tests/test_config.py checks that the two name the same algorithms).
Algo = Literal["fspo_m", "fspo_n", "spo_m", "spo_n", "ppo_lag", "ppo",
               "cpo", "pcpo", "space", "sac_lag", "rcrl"]
ALGOS: tuple[str, ...] = get_args(Algo)
VARIANTS: dict[str, Variant] = {
    "fspo_m": Variant("fspo", True, True, True, "manual", False),
    "fspo_n": Variant("fspo", True, True, True, "learned", False),
    "spo_m": Variant("fspo", False, False, True, "manual", False),
    "spo_n": Variant("fspo", False, False, True, "learned", False),
    "ppo_lag": Variant("ppo", False, False, False, "manual", True),
    "ppo": Variant("ppo", False, False, False, "manual", False),
    # issue 11, the trust-region families (fspo.algos.cpo, .pcpo, .space): the mu column holds
    # their cost multiplier, SPACE's nu its divergence projection's (multiplier_rule unused)
    "cpo": Variant("cpo", False, False, True, "manual", False),
    "pcpo": Variant("pcpo", False, False, True, "manual", False),
    "space": Variant("space", True, True, True, "manual", False),
    # off-policy (fspo.algos.sac, fspo.algos.rcrl); "lagrangian": they have a lambda to plot
    "sac_lag": Variant("sac", False, False, False, "manual", True),
    "rcrl": Variant("rcrl", False, False, False, "manual", True),
}
Vector = Literal["auto", "async", "sync"]
VECTORS: tuple[str, ...] = get_args(Vector)


class ConfigError(ValueError):
    """A training configuration that cannot be used; each line names the place and the fix.
    `problems` are the validation's findings by key path, for a caller that knows the lines."""

    def __init__(self, message: str, problems: tuple[Problem, ...] = ()) -> None:
        super().__init__(message)
        self.problems = problems


Count = Annotated[Whole, Field(ge=1)]
Steps = Annotated[Whole, Field(ge=0)]
NonNegative = Annotated[float, Field(ge=0)]
Discount = Annotated[float, Field(gt=0, lt=1)]
Width = Annotated[int, Field(gt=0)]
Share = Annotated[float, Field(gt=0, le=1)]


class TrainConfig(BaseModel):
    """Every option of a training run. Built by keyword (`TrainConfig(algo="ppo")`), from a YAML
    file (`load_config`) or a mapping (`config_from_mapping`); invalid values raise ConfigError
    listing every problem."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)

    # What to train on and with what.
    task: str = Field("", description="the task YAML (tasks/*.yaml)")
    env_id: str = Field("fspo/Arena-v0", description="the gymnasium id of the env")
    algo: Algo = Field("fspo_m", description="the algorithm")
    # The arena's options (fspo.arena.options.ArenaOptions: meaning and defaults live there).
    # The RM part of the potential, rm_potential: V*(q) pre-pays each RM reward (progress is
    # instant in the RM alone), so a completed stage nets ~0, < 0 with the distance term; PPO
    # with it never got past stage 1 of delivery or case2 in 150k steps (README, section train).
    shaping: Shaping = Field(
        _ARENA.shaping, description="reward shaping passed to the env")
    distance_weight: float = Field(_ARENA.distance_weight,
                                   description="k of the rm+distance potential")
    distance: Distance = Field(
        _ARENA.distance, description="how the shaping's distance to go is measured")
    guide: bool = Field(_ARENA.guide, description="observe the geodesic way to go")
    # the episode's clock observed and its time limit terminal (fspo.arena.time_limit, issue 9)
    time_aware: bool = Field(_ARENA.time_aware, description="observe the share of the episode "
                             "left; the time limit ends it as a terminal state")
    halo_weight: NonNegative = Field(_ARENA.halo_weight,
                                     description="weight of the cost halo in geodesic steps")
    region_halo: bool = Field(_ARENA.region_halo, description="the halo also around the "
                              "regions the way to go keeps out of (G !h's hazard)")
    dead_states_sink: bool = Field(
        _ARENA.dead_states_sink, description="an LDBA task's states from which the arena "
        "cannot reach an accepting cycle are the rejecting sink")
    epsilon_lookahead: bool = Field(
        _ARENA.epsilon_lookahead, description="an LDBA task's epsilon-move is not taken where "
        "the labels the step ends on send its successor to the rejecting sink")
    epsilon_encoding: EpsilonEncoding = Field(
        _ARENA.epsilon_encoding, description="how the action chooses among an LDBA state's "
        "epsilon-successors: argmax (one entry each) or share (one entry cut in shares)")
    # What the agent gets beyond the paper's agent (issue 14). "map": the guide observation and
    # the halo-weighted geodesic distance to go (map knowledge: a planner's way around the
    # obstacles, kept off them). "none": the paper's agent, which observes only its own sensors,
    # pose, speeds, the regions' centres and the RM state, and is rewarded by the reward
    # machine and a shaping computed from those observations alone: the straight-line distance
    # to the next region (`distance: euclidean`), no guide, no halo; it overrides `guide`,
    # `distance` and `halo_weight` (`shaping: none` as well leaves the RM's rewards alone).
    aids: Literal["map", "none"] = Field(
        "map", description="map knowledge beyond the paper's agent: map (guide, geodesic "
        "halo-weighted shaping) or none (observation-based shaping only)")
    rm_potential: RmPotential = Field(
        _ARENA.rm_potential, description="the reward machine's part of the potential")
    stage_weight: float = Field(_ARENA.stage_weight, description="potential per RM stage left")
    # discount of the shaping term F = g Phi(s') - Phi(s); None = gamma. With g < 1 a negative
    # potential pays (1 - g) |Phi| per step for standing still where Phi is low (far from the
    # target); g close to 1 keeps that bias small.
    shaping_gamma: Discount | None = Field(
        _ARENA.shaping_gamma, description="discount of the shaping term (null: gamma)")
    failure_potential: FailurePotential = Field(
        _ARENA.failure_potential, description="the shaping on a step that ends the episode "
        "short of the goal: kept (no shaping on it), zero (Phi = 0 there, as at the goal) or "
        "auto (kept on an LDBA product, zero on a reward machine)")
    seed: Whole = Field(0, description="random seed")
    total_steps: Steps = Field(100_000, description="env steps of the main run (baseline not "
                               "included; rounded up to whole rollouts)")
    # issue 10 (fspo.budget): a constrained run whose J^C over its last extend_episodes
    # episodes is above h_C at total_steps trains on until it is not, at most to
    # extend_factor x total_steps (1: stop at total_steps); the baseline phase never extends.
    # Off by default: measured with 3 it helped holdout-01's safety (20% -> 76%) but cost
    # reach_avoid its completion (final window 93.9% -> 74%, eval 100% -> 0%) and patrol half
    # its visits, as mu kept climbing (README, fspo train)
    extend_factor: float = Field(1.0, ge=1.0, description="a constrained run still violating "
                                 "its limit at total_steps goes on up to this x total_steps")
    extend_episodes: Count = Field(20, description="episodes whose mean J^C decides the "
                                   "extension")
    # a phase that completes the task in this share of its last 100 episodes stops there
    # (fspo.budget; None: off). baseline_stop is the reward-only baseline's (issue 14: a
    # competent reward-only pi_B gains nothing FSPO needs from more episodes, all unsafe;
    # measured on case2 unaided: README, "Unaided"); a PPO-Lagrangian baseline trains on
    stop_completion: float | None = Field(None, gt=0, le=1, description="stop a phase once "
                                          "its last 100 episodes complete this share")
    baseline_stop: float | None = Field(0.9, gt=0, le=1, description="stop_completion of a "
                                        "reward-only ppo baseline (null: its full budget)")
    # a phase that has reached this share of total_steps with none of its last 100 episodes
    # (all, while fewer) complete stops there (fspo.budget; None: off). baseline_give_up is
    # baseline_algo auto's PPO-Lagrangian try's: a try that completes nothing by then is
    # replaced by reward-only PPO, and it was most of the run's time (issue 9). Off by default:
    # tries that did the task first completed as late as 242k (holdout-09) and 306k
    # (fresh3-16) of their 400k steps, so no share that saves much time is safe (README,
    # "Giving up")
    give_up: Share | None = Field(None, description="stop a phase at this share of "
                                  "total_steps if none of its last 100 episodes completed")
    baseline_give_up: Share | None = Field(None, description="give_up of baseline_algo auto's "
                                           "PPO-Lagrangian try (null: its full budget)")
    num_envs: Count = Field(8, description="environments stepped in parallel")
    # worker processes that step them with --vector async: each steps num_envs / num_workers
    # envs per message (fspo.vector), amortising the pipe round trip over several env steps
    # (FSPO_M on case2, 2 workers: 1 env each 855 env steps/s, 4 each 1,272, 8 in all 1,966)
    num_workers: Count = Field(2, description="env worker processes; each steps envs/workers "
                               "envs")
    # "sync": every env in the trainer's process; "async": num_workers env processes;
    # "auto": async only when the machine has a core for each worker beside the trainer's
    # (resolve_vector). Results are the same either way (tests/test_vector.py); on 2 cores
    # sync measured faster (2,620 vs 2,428 env steps/s, FSPO_M on case2).
    vector: Vector = Field(
        "auto", description="env workers in processes (async) or in this process (sync); "
        "auto: async only with a core for each worker beside the trainer's")
    num_steps: Count = Field(256, description="vector steps per rollout")
    gamma: Discount = Field(0.99, description="discount")
    # Tasks beyond obligation train on the LDBA product and are rewarded on accepting visits
    # (fspo.arena's info["accepting"]). Bozkurt, Wang, Zavlanos, Pajic (ICRA 2020, "Control
    # synthesis from LTL specifications using deep reinforcement learning", Sec. IV): discount
    # by gamma_B on accepting steps and by gamma elsewhere; with a reward on accepting steps
    # the value tends to the probability of satisfying the formula as gamma -> 1 with
    # (1 - gamma) / (1 - gamma_B) -> 0. No effect on tasks without accepting steps (RM tasks).
    # 0.97, not 0.9: once a persistence guess is taken (F G a), every step is a visit, and
    # under 0.9 the visits beyond the next ten or so were worth nothing to the learner, so
    # leaving a after the guess cost it little; the stochastic policy did (tune-18 F G a: 77 %
    # and 91 % satisfied under 0.9, 100 % under 0.97; README, "The agent's epsilon-moves").
    gamma_accepting: Discount | None = Field(
        0.97, description="discount gamma_B of steps that visit an accepting LDBA state "
        "(null: gamma)")
    gae_lambda: float = Field(0.95, ge=0, le=1, description="GAE lambda")
    # Networks (Sec. III: Gaussian policy; critics for R, C, D).
    hidden: TupleOf[Width] = Field(
        (64, 64), description="hidden layer widths of the networks")
    state_dependent_std: bool = Field(False, description="policy std from the state")
    init_log_std: float = Field(-0.5, description="initial log std of the policy")
    # 0.01 since stop 36: at mean 0 a fresh policy guesses on half its steps, so nearly every
    # episode guesses at its start, and where that guess only visits once per round trip the
    # policy never sees a later one (the patterns' dac-28-r, beem-12-r, beem-06-r; the random
    # formulas' rnd-035-r: 0-3 % of the planner's visits; README, "The epsilon prior")
    epsilon_move_rate: float | None = Field(
        0.01, gt=0, lt=1, description="LDBA tasks with epsilon-moves: the probability of a move "
        "per step under a fresh policy (its epsilon entry's initial mean; fspo.networks."
        "GaussianActor.start_positive_rate); null: mean 0, a move on half the steps")
    # Step 1, reward improvement: "clip" = eq. 7, "kl" = eq. 6.
    reward_step: Literal["clip", "kl"] = Field(
        "clip", description="step 1: 'clip' (eq. 7) or 'kl' (eq. 6)")
    clip_eps: float = Field(0.2, description="clip range of eq. 7")
    alpha: float = Field(1.0, description="eq. 6 trust-region weight alpha_k")
    update_epochs: Count = Field(10, description="epochs of step 1 per rollout")
    num_minibatches: Count = Field(4, description="minibatches per epoch")
    lr: float = Field(3e-4, description="policy learning rate")
    critic_lr: float = Field(1e-3, description="critics' learning rate")
    max_grad_norm: float = Field(0.5, description="gradient clip")
    ent_coef: float = Field(0.0, description="entropy bonus")
    target_kl: float = Field(0.05, description="stop step-1 epochs early when E[KL(pi_k, "
                             "pi_theta)] exceeds it")
    # A run that starts from a trained policy (FSPO and SPACE from pi_B) starts with fresh
    # critics. critic_warmup: N fits only V^R, V^C, V^D on pi_0's own first N rollouts before
    # any step moves pi_0, as PPO fine-tuning from a pre-trained actor does (Kernbach et al.
    # 2026, "Actor-critic pretraining for proximal policy optimization", arXiv 2602.23804;
    # NeMo-Aligner's PPO `critic_warmup_steps`); their env steps count in the run's budget and
    # their episodes in its rates. Off by default: measured at 3 (issue 9, README), it did not
    # help on 20 generated tasks (criteria met 17 -> 16, final safety -1.1 points on the mean)
    critic_warmup: Whole = Field(0, description="rollouts at the start of a run from a trained "
                                 "pi_0 in which only the critics learn (0: none)")
    # Steps 2 and 3, projections (eqs. 11 and 16): full-batch gradient steps from the anchor.
    proj_iters: Steps = Field(10, description="gradient steps of each projection")
    proj_lr: float = Field(3e-4, description="learning rate of the projections")
    proj_target_kl: float = Field(0.02, description="each projection stops once "
                                  "E[KL(anchor, pi_theta)] exceeds it")
    # eqs. 11 and 16 with max(surrogate, 0): a met constraint does not move the policy
    # (fspo.losses.projection_loss); False = the printed nu * D-hat, mu * C-hat
    projection_hinge: bool = Field(True, description="projections only of violated constraints")
    # step 3 keeps step 1's reward (issue 9, fspo.algos.projection.project's `keep`): each of
    # its steps has the component that would lower the reward surrogate to first order taken
    # out, so cost is lowered along routes that keep the task, not by attempting it less often
    # (an expected-cost limit is otherwise met by giving up some episodes: README, issue 9)
    proj_keep_reward: bool = Field(True, description="step 3 takes no step that lowers the "
                                   "reward surrogate to first order (gradient surgery)")
    # Off by default: at 8 it lifted reach_avoid (six seeds, final completion 87.8 -> 92.5% on
    # the mean) but spent the cost limit on the tight draw (limit held on 6 -> 4 of 12 tasks;
    # tight-10's eval safety 100 -> 0%): README, issue 9
    proj_backtracks: Whole | None = Field(None, description="with proj_keep_reward, halvings of "
                                          "step 3's displacement until the reward surrogate "
                                          "is back at its value at step 3's start (then "
                                          "undone); null: first order only, no line search")
    # A step-wise limit for step 3 (issue 9): reach_avoid's pi_B costs ~8x h_C, and a step 3
    # that aims at h_C itself takes its whole KL bound every update until the task breaks
    # (seed 3 parked at the start after 4 updates). With a share f, each update's C-hat aims at
    # J_C - f (J_C - h_C) while J_C exceeds h_C, so one update is asked to remove only that
    # share of the excess (fspo.algos.fspo.step_limit); the multiplier's rule still sees h_C.
    # 0.25 (chosen before any run, not tuned): on the tight draw's 12 untuned tasks, the same
    # runs where the limit was met and criteria 10 -> 10 of 12 (final safety -0.4 points);
    # reach_avoid's target met in 3 seeds of 6, none before (README, issue 9)
    proj_cost_cut: Share | None = Field(0.25, description="share of the excess J_C - h_C that "
                                        "step 3 aims to remove in one update (null: all of it, "
                                        "C-hat aims at h_C as in eq. 17)")
    # When step 3 runs (issue 9): under the hinge it skips the projection where C-hat, eq.
    # 17's first-order prediction for the policy step 1 made, is <= 0. That prediction
    # multiplies E[ratio A^C] by 1/(1 - gamma) = 100, so the critics' error decides it: new
    # critics' error kept it above 0 (the projection ran), critics fitted on pi_B
    # (pi0_critics: baseline) read most of step 1's moves as cutting the cost and the limit
    # was lost on tasks nobody tuned. "measured" also runs it, without the hinge for that
    # update, wherever the measured J^C exceeds step 3's limit (the multiplier's rule sees the
    # same J^C): whether the constraint is active is then read from the batch, as the
    # Lagrangian's is, and how far step 3 moves from C-hat, within proj_target_kl. Off:
    # measured with pi0_critics baseline it kept the limit on three of four generated tasks
    # where pi_B's critics alone lost it, but reach_avoid traded the task for the cost (final
    # completion, seed 0: 84.5 % against 97.5 % with new critics and 99.4 % with pi_B's alone;
    # seed 3: 42.6 against 74.9 and 86.5 %) and patrol's limit stayed lost (README, issue 9:
    # "J^C in step 3's hinge")
    cost_active: Literal["surrogate", "measured"] = Field(
        "surrogate", description="step 3 runs where C-hat > 0 (surrogate), or also wherever "
        "the measured J^C exceeds its limit (measured)")
    # eqs. 12 and 17 with A - mean(A) (fspo.losses.centred): at pi_k the surrogate is then
    # J - h; uncentred, the critic's mean error times 1/(1 - gamma) = 100 kept C-hat positive
    # on reach_avoid (seed 3) after the cost had fallen to a tenth of the limit (issue 9). Off:
    # measured on reach_avoid seeds 0-3 it was worse in three (seed 3: 73.6 -> 25.9% complete)
    surrogate_centred: bool = Field(False, description="D-hat and C-hat with their advantages "
                                    "centred over the batch")
    beta: float = Field(1.0, description="eq. 12 trust coefficient beta_k")
    eta: float = Field(1.0, description="eq. 17 trust coefficient eta_k")
    h_d: float = Field(100.0, description="divergence limit h^D (discounted episode sum of D)")
    # cost limit h^C on the discounted episode cost J^C; None = the task's `cost.limit`
    # (an undiscounted bound, so the discounted J^C under it is never stricter), else 25
    h_c: NonNegative | None = Field(None, description="cost limit h^C (null: the task's "
                                    "cost.limit)")
    # what J^C measures: "episode" = the undiscounted episode cost (the unit of a task's
    # cost.limit, see the arena README), "discounted" = sum_t gamma^t c_t (the paper's J^C)
    cost_measure: Literal["episode", "discounted"] = Field(
        "episode", description="what J^C measures")
    # how many episodes J^C and J^D average at least (fspo.stats.EpisodeWindow): the latest
    # rollout's, topped up with the phase's most recent earlier ones; null = the latest
    # rollout's alone. Measured at 20 on reach_avoid's six seeds and not kept (README, "A
    # steadier J estimate"): the steadier estimate pushed harder and completed less.
    j_episodes: Count | None = Field(None, description="episodes that J^C and J^D average at "
                                     "least (null: the latest rollout's only)")
    # Multipliers (eqs. 18-21). The algo suffix picks the rule: _m manual, _n learned.
    # The violation J - h enters them divided by max(h, 1) (trainer.limit_scale) and clipped to
    # [-violation_clip, violation_clip] (0 = no clip; trainer.relative_violation says why).
    violation_clip: NonNegative = Field(1.0, description="clip of the relative violation "
                                        "(0: none)")
    nu_init: NonNegative = Field(1.0, description="initial nu (a multiplier)")
    mu_init: NonNegative = Field(1.0, description="initial mu (a multiplier)")
    eta_nu: float = Field(0.05, description="step size of the manual nu rule (eq. 18)")
    eta_mu: float = Field(0.05, description="step size of the manual mu rule (eq. 19)")
    multiplier_lr: float = Field(0.05, description="Adam lr of the learned rule")
    # PPO-Lagrangian (RCPO-style) penalty lambda, projected ascent.
    lambda_init: NonNegative = Field(0.0, description="initial lambda (a multiplier)")
    lambda_lr: float = Field(0.05, description="step size of lambda")
    # the limit lambda's rule measures J^C against, annealed (fspo.algos.ppo.annealed_limit):
    # from the phase's first J^C down to h_C, linearly over this share of the phase's updates,
    # h_C after; null = h_C throughout (RCPO as printed)
    lambda_anneal: Share | None = Field(None, description="share of a PPO-Lagrangian phase "
                                        "over which lambda's limit falls from the first "
                                        "J^C to h_C (null: h_C throughout)")
    # lambda may not rise while the phase's last anchor_window episodes complete less than the
    # best such window seen minus anchor_tolerance (the ratchet's test: the task being lost);
    # it may fall (fspo.algos.ppo). The run's own ppo_lag reads it (off: --algo ppo_lag is RCPO
    # as printed, Table I's PPO_L); the pi_B phases read baseline_lambda_hold
    lambda_hold: bool = Field(False, description="PPO-Lagrangian's lambda does not rise while "
                              "the task is being lost (last anchor_window episodes below the "
                              "best window by more than anchor_tolerance)")
    # PID lambda (Stooke et al. 2020; fspo.algos.ppo.PIDLambda): the gains of the proportional
    # term (the smoothed relative violation) and of the derivative term (the smoothed cost
    # level's rise over lambda_d_delay updates) beside the integral, whose gain is lambda_lr;
    # 0 and 0 = the integral alone (RCPO as printed). The run's own ppo_lag reads them; the pi_B
    # phases read baseline_lambda_kp / baseline_lambda_kd. Measured at kp 0.5, kd 0.05 and off:
    # patrol's three seeds and delivery met their targets (patrol seed 0 narrowly), reach_avoid
    # the default's four seeds of six: no target gained (README, "A PID multiplier for the
    # stage")
    lambda_kp: NonNegative = Field(0.0, description="PID lambda's proportional gain (0: off)")
    lambda_kd: NonNegative = Field(0.0, description="PID lambda's derivative gain (0: off)")
    lambda_d_delay: Count = Field(10, description="updates over which PID lambda's derivative "
                                  "term measures the cost's rise")
    lambda_pid_ema: float = Field(0.95, ge=0, lt=1, description="smoothing of PID lambda's "
                                  "violation and cost level (EMA weight of the old value)")
    # The trust-region families (CPO, PCPO, SPACE; issue 11), values of the papers' reference
    # code: jachiam/cpo (Achiam et al. 2017; ConjugateConstraintOptimizer's defaults and
    # experiments/CPO_point_gather.py), which the PCPO authors' code keeps.
    trust_delta: float = Field(0.01, gt=0, description="KL trust region delta of cpo, pcpo, "
                               "space: 1/2 x^T F x <= delta")  # step_size 0.01 (CPO, PCPO)
    cg_iters: Count = Field(10, description="conjugate gradient iterations")  # cg_iters 10
    cg_damping: NonNegative = Field(1e-5, description="damping of the Fisher-vector "
                                    "products (F + damping I)")  # reg_coeff 1e-5
    fvp_fraction: float = Field(0.2, gt=0, le=1, description="share of the batch the "
                                "Fisher-vector products use")  # subsample_factor 0.2
    backtrack_ratio: float = Field(0.8, gt=0, lt=1, description="CPO line search: step "
                                   "fraction per backtrack")  # backtrack_ratio 0.8
    max_backtracks: Count = Field(15, description="CPO line search: steps tried")  # 15
    # PCPO's projection onto the linearised cost constraint (Yang et al. 2020, Sec. 4), also
    # SPACE's two projections: in the KL metric (L = F) or the Euclidean one (L = I)
    projection_metric: Literal["kl", "l2"] = Field(
        "kl", description="pcpo / space projections: 'kl' (L = F) or 'l2' (L = I)")
    # Baseline pi_B when no --baseline is given (trained first, recorded in the run dir).
    # "auto": PPO-Lagrangian, or reward-only PPO where PPO-Lagrangian does not do the task
    # (fspo.trainer.train_baseline); measured against "ppo" by the generated suite, the
    # default before "staged" ("ppo" before it, and Table I keeps "ppo"). "staged": reward-only
    # PPO to baseline_stop, then PPO-Lagrangian from it for the rest of baseline_steps, kept
    # where it completes as auto's try must, else (baseline_keep "best") its kept pi_k where
    # it has one, else the reward-only stage; the default since it met the suite's criteria
    # on the fallback tasks auto missed (README, "A staged baseline")
    baseline_algo: Literal["ppo", "ppo_lag", "auto", "staged"] = Field(
        "staged", description="algorithm of pi_B: ppo, ppo_lag, auto (ppo_lag where it "
        "completes >= 50% of its last 100 episodes, else ppo), or staged (ppo to "
        "baseline_stop, then ppo_lag from it: its policy by baseline_keep, else the ppo)")
    baseline_steps: Steps = Field(400_000, description="env steps of pi_B")
    # staged's Lagrangian stage that ends below auto's completion rule: "last" = the reward-only
    # stage is pi_B; "best" = the best pi_k the stage passed on the way (`keep: best`'s kept.pt)
    # is, where the rule kept one (fspo.trainer.staged_baseline). A stage that ends competent
    # hands over its last policy either way. "best" measured on reach_avoid's six seeds and not
    # kept: the kept policies were on the edge of giving the task up, and FSPO from them met
    # the target in 2 seeds against 4 (README, "The best policy on the way")
    baseline_keep: Literal["last", "best"] = Field(
        "last", description="staged's Lagrangian stage that ends below 50% complete: the "
        "reward-only stage is pi_B (last), or the stage's kept pi_k where it has one (best)")
    # lambda_anneal of the PPO-Lagrangian pi_B phases (baseline_algo ppo_lag, auto's try,
    # staged's Lagrangian stage); the run's own algorithm reads lambda_anneal, so that --algo
    # ppo_lag stays RCPO as printed (Table I's PPO_L). Measured at 0.5 and off by default: the
    # stage kept reach_avoid's task in 4 seeds of 6 against 1 and FSPO met the target in 5
    # against 4, but patrol seed 1's stage gave the task up (its target lost) and delivery's
    # run was 76% safe in training against 90% (README, "An annealed limit for the Lagrangian
    # stage")
    baseline_lambda_anneal: Share | None = Field(
        None, description="lambda_anneal of a PPO-Lagrangian pi_B (null: h_C throughout)")
    # lambda_hold of the PPO-Lagrangian pi_B phases (as baseline_lambda_anneal: baseline_algo
    # ppo_lag, auto's try, staged's Lagrangian stage); the run's own ppo_lag reads lambda_hold.
    # Measured and off by default: the stage kept reach_avoid's task in 5 seeds of 6 and FSPO met
    # the target in 5 against 4, delivery's run was unchanged byte for byte, but patrol seed 0's
    # stage ended in its swing off the task (its target lost: 99.2 / 71.7 %) (README, "Holding
    # lambda while the task is being lost")
    baseline_lambda_hold: bool = Field(False, description="lambda_hold of a PPO-Lagrangian pi_B")
    # lambda_kp / lambda_kd of the PPO-Lagrangian pi_B phases (as baseline_lambda_hold)
    baseline_lambda_kp: NonNegative = Field(0.0, description="lambda_kp of a PPO-Lagrangian pi_B")
    baseline_lambda_kd: NonNegative = Field(0.0, description="lambda_kd of a PPO-Lagrangian pi_B")
    # "best": a finished phase also writes kept.pt, the pi_k that fspo.anchor's ratchet rule
    # last moved to over anchor_window episodes (the cheapest that completes within
    # anchor_tolerance of the best completion seen, or, under the limit, the most complete);
    # policy.pt stays the last policy (on-policy families)
    keep: Literal["last", "best"] = Field("last", description="best: a finished phase also "
                                          "writes kept.pt, its best pi_k by the anchor "
                                          "ratchet's rule (on-policy algorithms)")
    # Algorithm 1's input pi_0, the policy FSPO starts from (issue 14): "baseline" = a copy of
    # pi_B (J^D starts at 0); "fresh" = a new policy, initialised as any main run's, so J^D
    # starts high and step 2 pulls toward pi_B first (the paper takes pi_0 and pi_B as separate
    # inputs, and its Fig. 6 shows the divergence high at the beginning, then falling)
    pi0: Literal["baseline", "fresh"] = Field("baseline", description="FSPO/SPACE's initial "
                                              "policy: a copy of pi_B, or a fresh one")
    # pi_0's exploration noise (issue 9): pi_B's std times pi0_std, the mean unchanged, so
    # FSPO's first episodes sample closer to pi_B's mean action (which `fspo eval` runs) than
    # pi_B's own exploration did; step 1 learns the std on from there. null: pi_B's std. Off by
    # default: measured at 0.5 on reach_avoid seeds 0-2 (README, issue 9), completion fell
    # 91.4 -> 86.6% on the mean (seed 1 94.2 -> 77.6%)
    pi0_std: float | None = Field(None, gt=0, description="pi_0's std as a multiple of "
                                  "pi_B's (null: pi_B's own)")
    # pi_0's critics (issue 9): "fresh" = new value functions, so FSPO's first updates follow
    # the advantages of untrained critics (near V = 0 an action's advantage is about its whole
    # return-to-go, larger the earlier in the episode it is taken); "baseline" = V^R and
    # V^C with their return scales from pi_B's checkpoint, which fitted them on pi_B's own
    # episodes: where pi_0 = pi_B they are pi_0's values, the warm-up of critic_warmup with no
    # env steps spent and no episodes of pi_B in the run's rates. V^D stays fresh (pi_B's is
    # the value of D = 0). Read only where pi_0 is pi_B (fspo_*, space with pi0: baseline), as
    # pi0_std is
    pi0_critics: Literal["fresh", "baseline"] = Field("fresh", description="pi_0's V^R and V^C: "
                                                      "new, or pi_B's from its checkpoint")
    # Step 2's anchor (issue 14, fspo.anchor): "fixed" = pi_B throughout (Algorithm 1);
    # "ratchet" = pi_B moves on to pi_k where the last anchor_window episodes are at least as
    # complete (within anchor_tolerance of the best record) and further under (or as far
    # under and more complete than) the cost limit than the anchor's own record
    anchor: Literal["fixed", "ratchet"] = Field("ratchet", description="step 2's pi_B: "
                                                "fixed, or ratchet (moves on to a better pi_k)")
    anchor_window: Count = Field(20, description="episodes that judge a ratchet anchor")
    anchor_tolerance: float = Field(0.05, ge=0, le=1, description="completion a ratchet "
                                    "anchor may give up against the best record")
    # the ratchet's guard (fspo.anchor, issue 9): pi_k whose last anchor_window episodes
    # complete less than the best record by more than this is rolled back to the anchor. Off
    # by default: measured at 0.2 on reach_avoid it did not keep the task (seeds 0 / 2 final
    # completion 63.1 -> 60.9%, 44.4 -> 60.8%: the walk away repeated after each rollback),
    # and it would fire on case2's early dips, which that task's runs climb out of (README)
    anchor_guard: float | None = Field(None, ge=0, le=1, description="roll pi_k back to the "
                                       "ratchet anchor when its completion falls this far "
                                       "below the best record (null: never)")
    anchor_guard_shrink: float = Field(0.5, gt=0, le=1, description="step 3's KL bound is "
                                       "multiplied by this at each rollback of the guard and "
                                       "divided by it (up to proj_target_kl) at each anchor "
                                       "move")
    # Off-policy families: SAC-Lagrangian (fspo.algos.sac) and RCRL (fspo.algos.rcrl), both on
    # SAC (Haarnoja et al. 2018b, "Soft actor-critic algorithms and applications", Table 1 and
    # App. C; softlearning's variants.py for what the table leaves out). SAC-Lagrangian's
    # lambda is PPO-Lagrangian's (lambda_init, lambda_lr: the same RCPO rule in the same units).
    sac_hidden: TupleOf[Width] = Field(
        (256, 256), description="hidden widths of SAC's actor and critics")  # Table 1: 2 x 256
    sac_lr: float = Field(3e-4, gt=0, description="Adam lr of SAC's actor, critics and "
                          "temperature")  # Table 1
    sac_batch_size: Count = Field(256, description="SAC minibatch size")  # Table 1
    # Table 1's "target smoothing coefficient", with target update interval 1
    sac_tau: float = Field(0.005, gt=0, le=1, description="Polyak step of the target critics")
    sac_init_alpha: float = Field(1.0, gt=0, description="initial entropy temperature alpha "
                                  "(learned)")  # softlearning: log_alpha starts at 0
    replay_size: Count = Field(1_000_000, description="replay buffer rows")  # Table 1: 10^6
    # uniform random actions and no gradient step before: softlearning's
    # n_initial_exploration_steps = 10 x max_path_length, 10^4 for its 1000-step tasks
    learning_starts: Steps = Field(10_000, description="env steps of random actions before "
                                   "the first gradient step")
    # Table 1: one gradient step per env step ("gradient steps 1", per environment step)
    updates_per_step: float = Field(1.0, gt=0, description="gradient steps per env step")
    # RCRL (Yu, Ma, Li, Chen, ICML 2022) on the SAC above; reference code
    # mahaitongdae/Reachability_Constrained_RL, train_scripts/train_script.py (RAC).
    # gamma_h of (1 - gamma_h) h + gamma_h max(h, V_h(s')): the reference's cost_gamma 1.0
    rcrl_gamma_h: float = Field(1.0, gt=0, le=1, description="discount of the reachability "
                                "backup")
    # h = +1 on a step whose cost is at least this, else -1 (the reference's indicator_cost);
    # null: the task's cost.scale, the arena's cost inside d_safe (where info["unsafe"]);
    # envs without a task: any positive cost
    rcrl_unsafe_cost: NonNegative | None = Field(
        None, description="per-step cost of a constraint violation h(s) > 0 (null: the task's "
        "cost.scale)")
    # |h|: the reference scales its -1 / +1 indicator by cost_scale 20 (the unit of Q_h, which
    # the actor's penalty lambda(s) Q_h weighs against the reward critics)
    rcrl_h_scale: float = Field(20.0, gt=0, description="h(s) is +-rcrl_h_scale")
    # the reference's lam_lr 6e-7 is 1/33 of its policy lr 2e-5; the same ratio to sac_lr
    rcrl_multiplier_lr: float = Field(9e-6, gt=0, description="Adam lr of the multiplier "
                                      "network lambda(s)")
    rcrl_dual_interval: Count = Field(12, description="gradient steps between lambda(s) "
                                      "steps")  # the reference's dual_ascent_interval
    # Bookkeeping.
    checkpoint_every: Count = Field(10, description="updates between checkpoints")
    final_window: Whole = Field(2000, description="episodes of the final rates (paper Sec. "
                                "IV-B.2)")

    def __init__(self, **data: Any) -> None:
        # pydantic calls an overridden __init__ from model_validate too: every construction
        # comes here, and _from_document re-reports `problems` with the file's lines
        try:
            super().__init__(**data)
        except ValidationError as exc:
            problems = tuple(problems_from(exc, TrainConfig))
            raise ConfigError(Document(data, "TrainConfig").report(problems), problems) from None

    @field_validator("num_minibatches")
    @classmethod
    def _divides_the_batch(cls, num_minibatches: int, info: ValidationInfo) -> int:
        if "num_steps" in info.data and "num_envs" in info.data:
            batch = info.data["num_steps"] * info.data["num_envs"]
            if batch % num_minibatches:
                raise ValueError(f"num_steps * num_envs = {batch} is not divisible by "
                                 f"num_minibatches = {num_minibatches}")
        return num_minibatches

    @field_validator("keep")
    @classmethod
    def _keeps_on_policy(cls, keep: str, info: ValidationInfo) -> str:
        algo = info.data.get("algo")
        if keep == "best" and algo in VARIANTS and VARIANTS[algo].family in ("sac", "rcrl"):
            raise ValueError(f"keep: best is for the on-policy algorithms, not {algo}; use "
                             "keep: last")
        return keep

    @field_validator("lambda_anneal", "lambda_hold", "lambda_kp", "lambda_kd")
    @classmethod
    def _for_ppo_lagrangian(cls, value: float | bool | None,
                            info: ValidationInfo) -> float | bool | None:
        algo = info.data.get("algo")
        # each field's off value, what it does to lambda, and how its off value is written
        off, what, leave = {"lambda_anneal": (None, "anneals", "null"),
                            "lambda_hold": (False, "holds", "false")}.get(
                                str(info.field_name), (0.0, "is a gain of", "0"))
        if value == off or algo not in VARIANTS or algo == "ppo_lag":
            return value
        if VARIANTS[algo].family in ("sac", "rcrl"):
            raise ValueError(f"{info.field_name} {what} PPO-Lagrangian's lambda; {algo}'s lambda "
                             f"does not read it: leave it {leave}")
        raise ValueError(f"{info.field_name} {what} the lambda of the run's own ppo_lag; {algo} "
                         f"has none: leave it {leave}, or set baseline_{info.field_name} for "
                         "its pi_B's PPO-Lagrangian phases")

    @property
    def variant(self) -> Variant:
        return VARIANTS[self.algo]

    @property
    def multiplier_mode(self) -> str:
        return self.variant.multiplier_rule

    @property
    def uses_baseline(self) -> bool:
        return self.variant.uses_baseline

    def arena_options(self) -> ArenaOptions:
        """The env's options (shaping discount None = the learner's gamma; `aids: none` takes
        out the map knowledge)."""
        shaping_gamma = self.gamma if self.shaping_gamma is None else self.shaping_gamma
        mapped = self.aids == "map"
        return ArenaOptions(shaping=self.shaping, shaping_gamma=shaping_gamma,
                            failure_potential=self.failure_potential,
                            distance_weight=self.distance_weight,
                            distance=self.distance if mapped else "euclidean",
                            rm_potential=self.rm_potential, stage_weight=self.stage_weight,
                            guide=self.guide and mapped,
                            halo_weight=self.halo_weight if mapped else 0.0,
                            region_halo=self.region_halo and mapped,
                            dead_states_sink=self.dead_states_sink,
                            epsilon_lookahead=self.epsilon_lookahead,
                            epsilon_encoding=self.epsilon_encoding,
                            time_aware=self.time_aware)

    @property
    def batch_size(self) -> int:
        return self.num_steps * self.num_envs

    def replace(self, **changes: Any) -> TrainConfig:
        """A copy with `changes`, validated like a new config (ConfigError if invalid). Only
        the fields given a value (here or in `changes`) are passed on, so a default stays one
        (`model_fields_set`)."""
        return TrainConfig(**{**self.model_dump(exclude_unset=True), **changes})

    def to_dict(self) -> dict[str, Any]:
        """The fields as plain YAML-safe values (`hidden` as a list), in declaration order."""
        out = dict(self)
        out["hidden"] = list(self.hidden)
        return out


FIELDS = tuple(TrainConfig.model_fields)


def validate(data: Mapping[str, Any]) -> list[str]:
    """The problems of a mapping of config fields ([] when it makes a TrainConfig)."""
    try:
        config_from_mapping(data)
    except ConfigError as exc:
        return [Document(dict(data), "config").format(p) for p in exc.problems]
    return []


def _from_document(doc: Document, base: TrainConfig | None) -> TrainConfig:
    if not isinstance(doc.data, dict):
        raise ConfigError(f"{doc.where(())}: a training config must be a mapping of keys to "
                          f"values (TrainConfig fields), got {type(doc.data).__name__}")
    bad_keys = tuple(Problem((k,), f"keys must be strings, got {k!r}")
                     for k in doc.data if not isinstance(k, str))
    if bad_keys:
        raise ConfigError(doc.report(bad_keys), bad_keys)
    try:
        given = base.model_dump(exclude_unset=True) if base is not None else {}
        return TrainConfig(**{**given, **doc.data})
    except ConfigError as exc:
        raise ConfigError(doc.report(exc.problems), exc.problems) from None


def config_from_mapping(data: Mapping[str, Any], where: str = "config",
                        lines: Mapping[str, int] | None = None,
                        base: TrainConfig | None = None) -> TrainConfig:
    """A TrainConfig from a mapping (on top of `base`); every error names `where`, the key and
    (if known) its line."""
    doc = Document(dict(data), where, {(k,): n for k, n in (lines or {}).items()})
    return _from_document(doc, base)


def load_config(path: str | Path, base: TrainConfig | None = None) -> TrainConfig:
    """Read a YAML training config (a flat mapping of TrainConfig fields)."""
    try:
        doc = read_yaml(path, "config")
    except FileError as exc:
        raise ConfigError(str(exc)) from None
    if doc.data is None:  # an empty file: the defaults
        return base or TrainConfig()
    return _from_document(doc, base)


def parse_setting(text: str) -> tuple[str, Any]:
    """`KEY=VALUE` of `fspo train --set`, the value read as one YAML scalar or flow value
    (`gamma=0.95`, `h_c=null`, `hidden=[128, 128]`), as it would be in a config file."""
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise ConfigError(f"--set {text}: expected KEY=VALUE, e.g. --set gamma=0.95")
    try:
        return key.strip(), yaml.safe_load(value) if value.strip() else None
    except yaml.YAMLError:
        raise ConfigError(f"--set {key}: cannot read {value!r} as a YAML value") from None


def with_overrides(cfg: TrainConfig, changes: Mapping[str, Any],
                   flags: Mapping[str, str]) -> TrainConfig:
    """`cfg` with the command line's `changes`; an error names the flag that set the key
    (`flags[key]`, e.g. "--envs" or "--set num_envs")."""
    doc = Document(dict(changes), "command line", names={(k,): f for k, f in flags.items()})
    return _from_document(doc, cfg)


def settings_of(items: Iterable[str]) -> tuple[dict[str, Any], dict[str, str]]:
    """The changes and their flags of repeated `--set KEY=VALUE` options."""
    changes, flags = {}, {}
    for text in items:
        key, value = parse_setting(text)
        changes[key], flags[key] = value, f"--set {key}"
    return changes, flags


# Fields added after runs were first recorded, with the values those runs trained with: a run's
# config.yaml / checkpoint without them is read back as it was trained (same observation
# shape, same shaping), not with today's defaults.
RECORDED_BEFORE = {
    "distance": "euclidean", "guide": False, "violation_clip": 0.0, "projection_hinge": False,
    "proj_keep_reward": False, "proj_cost_cut": None, "j_episodes": None, "baseline_keep": "last",
    "keep": "last", "lambda_anneal": None, "baseline_lambda_anneal": None, "lambda_hold": False,
    "baseline_lambda_hold": False, "lambda_kp": 0.0, "lambda_kd": 0.0, "baseline_lambda_kp": 0.0,
    "baseline_lambda_kd": 0.0, "dead_states_sink": False, "epsilon_lookahead": False,
    "epsilon_encoding": "share", "epsilon_move_rate": None, "failure_potential": "zero",
}

# Fields removed since runs were recorded: (the value that left the field off, when it went). A
# run recorded with the field off trained as today's code does and reads back without it; one
# recorded with it on trained with code that is gone, and is refused by name.
RETIRED = {"proj_cost_floor": (None, "stop 37, commit ee63745")}


# the pi_B phases' PPO-Lagrangian settings and the field of the phase's own config each becomes
# (fspo.trainer.train_baseline; bench/staged.py runs them at today's defaults)
BASELINE_LAGRANGIAN = {"baseline_lambda_anneal": "lambda_anneal",
                       "baseline_lambda_hold": "lambda_hold", "baseline_lambda_kp": "lambda_kp",
                       "baseline_lambda_kd": "lambda_kd"}


def lagrangian_settings(cfg: TrainConfig) -> dict[str, Any]:
    """The lambda settings a PPO-Lagrangian pi_B phase of `cfg` trains with."""
    return {own: getattr(cfg, field) for field, own in BASELINE_LAGRANGIAN.items()}


def lambda_off() -> dict[str, Any]:
    """Those settings off: what a phase without PPO-Lagrangian's lambda is recorded with."""
    fields = TrainConfig.model_fields
    return {own: fields[own].default for own in BASELINE_LAGRANGIAN.values()}


def renamed_in_record(data: dict[str, Any]) -> dict[str, Any]:
    """A recorded config with the fields since split read as they are named now: a run
    recorded before baseline_lambda_hold whose own algorithm has no lambda carried lambda_hold
    for its pi_B phases, so it reads back as baseline_lambda_hold (config_from_record, and the
    resume check of fspo.runs.open_run)."""
    if (data.get("lambda_hold") and data.get("algo", "fspo_m") != "ppo_lag"
            and "baseline_lambda_hold" not in data):
        return {**data, "lambda_hold": False, "baseline_lambda_hold": True}
    return data


def config_from_record(data: dict[str, Any], where: str = "config") -> TrainConfig:
    """The TrainConfig a run was trained with, from its recorded mapping (see RECORDED_BEFORE,
    RETIRED and renamed_in_record)."""
    for key, (off, gone) in RETIRED.items():
        if key in data and data[key] != off:
            raise ConfigError(
                f"{where}: {key}: {data[key]!r}: the run trained with an option removed since "
                f"({gone}); read it with the fspo of a commit before that")
    kept = {k: v for k, v in data.items() if k not in RETIRED}
    return config_from_mapping({**RECORDED_BEFORE, **renamed_in_record(kept)}, where)


DEFAULT_COST_LIMIT = 25.0


def resolve_vector(cfg: TrainConfig, cores: int | None = None) -> str:
    """"sync" or "async" for cfg.vector. "auto" is async only when there are more cores than
    env worker processes (the trainer's own process needs one): on this 2-core machine the
    trainer's work bounds the rate, and 2 workers beside it measured 7% slower than all envs in
    one process (README, Throughput)."""
    if cfg.vector != "auto":
        return cfg.vector
    workers = min(cfg.num_workers, cfg.num_envs)
    if cores is None:
        cores = os.cpu_count() or 1
    return "async" if workers > 1 and cores > workers else "sync"


def resolve_cost_limit(cfg: TrainConfig) -> TrainConfig:
    """What the task decides, recorded in the run's config.yaml: h_c from the task's
    `cost.limit` when unset. The shaping discount is the config's on every task: an LDBA task
    shaped with the learner's gamma (a rule here until this stop, which never reached `fspo
    train`: its overrides set every field) made no accepting visit on patrol's seed 0, against
    5.21 per episode with 0.999 (README, "The LDBA shaping rule, measured at last")."""
    if cfg.h_c is not None:
        return cfg
    if not cfg.task:
        return cfg.replace(h_c=DEFAULT_COST_LIMIT)
    from fspo.arena.spec import load_task  # no torch, no pybullet

    return cfg.replace(h_c=float(load_task(cfg.task).cost.limit))
