"""`make_arena`, the entry point of `fspo/Arena-v0`: the arena of a task with its wrappers.

The stack, innermost first, each wrapper one job:
    ArenaEnv -> RewardMachineWrapper (labels -> RM state, reward, end; one-hot RM state)
                or LDBAProductWrapper (the task's formula is beyond obligation, issue 9:
                                       labels -> LDBA state, accepting visits; one-hot LDBA
                                       state; an epsilon-move entry in the action)
             -> PotentialShaping     (if shaping != "none": F = g Phi(s') - Phi(s))
             -> TimeAware            (if time_aware: the share of the episode left; the
                                       time limit a terminal state)
             -> GuideObservation     (if guide: a planner's direction; map knowledge)
so the observation is the arena's, then the automaton's one-hot, then the clock (with
time_aware), then the 3 guide entries.
The formula's class picks the automaton (`ltl2rm.classify.task_automaton`): its reward machine
up to obligation, its LDBA beyond. An LDBA is cut to the arena first (`dead_states_sink`): its
states from which no label set of the arena reaches an accepting cycle become the rejecting
sink (`LDBA.without`), so the product offers no epsilon-move into one, ends the episode on a
letter-move into one, and its shaping and the planner read the same cut automaton. Its options
are `fspo.arena.options.ArenaOptions`, with the learner's defaults: `gym.make("fspo/Arena-v0",
task=...)` is the env `fspo train` learns on unless the caller asks otherwise.
"""

from __future__ import annotations

import difflib
from typing import Any

import gymnasium as gym
import numpy as np

from fspo.arena.automaton import build_automaton, progress_of
from fspo.arena.distance_to_go import DistanceToGo, EuclideanToGo, GeodesicToGo, arena_letters
from fspo.arena.guide import GuideObservation
from fspo.arena.ldba_wrapper import LDBAProductWrapper
from fspo.arena.options import OPTION_NAMES, ArenaOptions
from fspo.arena.progress import Progress, dead_states
from fspo.arena.rm_wrapper import RewardMachineWrapper
from fspo.arena.time_limit import TimeAware
from fspo.arena.shaping import Potential, PotentialShaping, ldba_stages, rm_values, stages_left
from ltl2rm.automata import LDBA, RewardMachine


def arena_options(options: dict[str, Any]) -> ArenaOptions:
    """ArenaOptions from make_arena's keywords; an unknown name is one error naming them all
    (a ValueError, like a bad value: gymnasium.make rewrites the message of a TypeError).
    """
    unknown = [k for k in options if k not in OPTION_NAMES]
    if unknown:
        hints = "".join(
            f" (did you mean {near[0]!r} for {k!r}?)"
            for k in unknown for near in [difflib.get_close_matches(k, OPTION_NAMES, n=1)] if near
        )
        raise ValueError(f"fspo/Arena-v0: unknown option {', '.join(map(repr, unknown))}{hints}; "
                        f"the options are {', '.join(OPTION_NAMES)} "
                        "(fspo.arena.options.ArenaOptions)")
    try:
        return ArenaOptions(**options)
    except ValueError as exc:
        raise ValueError(f"fspo/Arena-v0: {exc}") from None


def make_arena(
    task: Any,
    *,
    render_mode: str | None = None,
    automaton: RewardMachine | LDBA | None = None,
    render_size: int = 400,
    **options: Any,
) -> gym.Env:
    """The arena of `task` (a path or a TaskSpec) with its automaton (`automaton`, or the one
    the task's formula class asks for: `ltl2rm.classify.task_automaton`) and the wrappers that
    `options` (ArenaOptions' fields) ask for."""
    from fspo.arena.env import ArenaEnv

    opts = arena_options(options)  # before PyBullet starts: a typo costs nothing
    env = ArenaEnv(task, render_mode=render_mode, render_size=render_size)
    try:
        if automaton is None:
            automaton = build_automaton(env.task).automaton
        missing = set(automaton.atoms) - {r.name for r in env.task.regions}
        if missing:
            raise ValueError(f"automaton atoms {sorted(missing)} name no region of the task")
        return wrap_arena(env, automaton, opts)
    except BaseException:
        env.close()  # the PyBullet client of an env nobody will get back
        raise


def wrap_arena(env: Any, automaton: RewardMachine | LDBA, opts: ArenaOptions) -> gym.Env:
    """The wrapper stack over an `ArenaEnv` (see the module docstring). One geodesic distance
    to go serves the shaping and the guide."""
    task = env.task
    names = [r.name for r in task.regions]
    progress = progress_of(automaton, env.geometry, names)
    if isinstance(automaton, LDBA) and opts.dead_states_sink:
        dead = dead_states(progress)
        if dead:  # the product, its shaping and the planner all read the cut automaton
            automaton = automaton.without(dead)
            progress = progress_of(automaton, env.geometry, names)
    areas = {r.name: r.area for r in task.regions}
    diag = float(np.hypot(task.arena.width, task.arena.height))
    geodesic: GeodesicToGo | None = None
    if opts.guide or (opts.shaping == "rm+distance" and opts.distance == "geodesic"):
        geodesic = GeodesicToGo(progress, env.geometry, areas, task.cost, opts.halo_weight,
                                opts.region_halo)
    out: gym.Env
    if isinstance(automaton, LDBA):
        out, state_key = _ldba_product(env, automaton, opts), "ldba_state"
    else:
        out = RewardMachineWrapper(env, automaton,
                                   keep_going=task.episode.after_success == "continue")
        state_key = "rm_state"
    if opts.shaping != "none":
        to_go: DistanceToGo | None = None
        if opts.shaping == "rm+distance":
            to_go = (geodesic if opts.distance == "geodesic"
                     else EuclideanToGo(progress.targets, areas))
        potential = _potential(automaton, progress, to_go, opts, diag, env.geometry)
        ldba = isinstance(automaton, LDBA)
        # "auto": kept on an LDBA, zero on a reward machine (ArenaOptions' comment says why)
        cashes_in = opts.failure_potential == "zero" or (
            opts.failure_potential == "auto" and not ldba)
        out = PotentialShaping(out, potential, opts.shaping_gamma, state_key,
                               goal_ends=not ldba, failure_cashes_in=cashes_in)
    if opts.time_aware:  # over the shaping: a time-out keeps its potential (time_limit's doc)
        out = TimeAware(out, task.episode.max_steps)
    if opts.guide:
        assert geodesic is not None
        out = GuideObservation(out, geodesic, diag, state_key)
    return out


def _ldba_product(env: Any, ldba: LDBA, opts: ArenaOptions) -> gym.Env:
    task = env.task.task
    return LDBAProductWrapper(env, ldba, accepting_reward=task.accepting_reward,
                              violation_reward=task.rewards.violation,
                              satisfied_after=task.satisfied_after,
                              lookahead=opts.epsilon_lookahead, encoding=opts.epsilon_encoding)


def _potential(automaton: RewardMachine | LDBA, progress: Progress, to_go: DistanceToGo | None,
               opts: ArenaOptions, diag: float, geometry: Any) -> Potential:
    """Phi of the shaping: the automaton's part (`rm_potential`) and the distance term."""
    if isinstance(automaton, LDBA):
        if opts.rm_potential != "stages":
            raise ValueError(f"rm_potential {opts.rm_potential!r} is for reward-machine tasks; "
                             f"`{automaton.formula}` runs on its LDBA, shaped by its stages: "
                             "use rm_potential='stages'")
        return Potential(ldba_stages(progress, opts.stage_weight), to_go, opts.distance_weight,
                         diag, zero_at=progress.accepting)
    rm_part = (stages_left(automaton, opts.stage_weight) if opts.rm_potential == "stages"
               else rm_values(automaton, opts.shaping_gamma, arena_letters(geometry, automaton)))
    return Potential(rm_part, to_go, opts.distance_weight, diag)
