"""A task's automaton, and whether its arena can achieve the task (issue 9, parts 2 and 3).

`build_automaton(spec)` is `ltl2rm.classify.task_automaton` on the task's formula: the reward
machine (with the task's rewards) up to obligation, the LDBA beyond. `progress_of(automaton,
geometry, names)` is its `fspo.arena.progress.Progress` in the arena. `automaton_problems` is
the task loader's last check, once the file, the formula and the layout are valid: an
unsatisfiable formula, a goal that no behaviour in the arena reaches (the label sets it needs
together hold at no point: `F(a & b)` with a and b apart), and `after_success: end` on a task
achieved before its first step are errors naming `task.formula` (or `episode.after_success`).

Light: ltl2rm, numpy (the arena's label sets, `fspo.arena.geometry`), no pybullet.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from fspo.arena.model import TaskSpec
from fspo.arena.progress import (
    LabelSet,
    Progress,
    arena_label_sets,
    dead_states,
    ldba_progress,
    rm_progress,
)
from fspo.validation import Problem
from ltl2rm.automata import LDBA, RewardMachine, Status
from ltl2rm.classify import TaskAutomaton, task_automaton
from ltl2rm.errors import UnachievableTaskError
from ltl2rm.reward_machine import check_achievable

Automaton = RewardMachine | LDBA


def build_automaton(spec: TaskSpec) -> TaskAutomaton:
    """The task's formula class and the automaton its episodes run on."""
    return task_automaton(spec.task.formula, spec.task.rewards)


def progress_of(automaton: Automaton, geometry: Any, names: Sequence[str]) -> Progress:
    """The automaton's progress over the label sets the arena's points produce; `names` are
    the regions in task order (the planner's no-go lists keep that order)."""
    label_sets = arena_label_sets(geometry, automaton.atoms)
    regions = [n for n in names if n in automaton.atoms]
    if isinstance(automaton, LDBA):
        return ldba_progress(automaton, label_sets, regions)
    # the reward machine's progress edges read letters (bitmasks) as before issue 9, so that
    # its envs stay bitwise equal: the same label sets
    from fspo.arena.distance_to_go import arena_letters

    return rm_progress(automaton, arena_letters(geometry, automaton), label_sets, regions)


def arena_cut(spec: TaskSpec, automaton: Automaton) -> tuple[int, ...]:
    """The LDBA states that the task's arena cuts off (`dead_states`, what `wrap_arena` does
    with `dead_states_sink`), in order; none for a reward machine."""
    if not isinstance(automaton, LDBA):
        return ()
    from fspo.arena.geometry import Geometry

    progress = progress_of(automaton, Geometry(spec), [r.name for r in spec.regions])
    return tuple(sorted(dead_states(progress)))


def automaton_problems(spec: TaskSpec, *, end_asked: bool) -> list[Problem]:
    """The errors of a valid task's automaton in its arena (module docstring); `end_asked`:
    the file says `episode.after_success: end` itself."""
    from fspo.arena.geometry import Geometry

    automaton = build_automaton(spec).automaton
    formula = spec.task.formula
    where = ("task", "formula")
    if isinstance(automaton, RewardMachine):
        try:
            check_achievable(automaton)
        except UnachievableTaskError as exc:
            return [Problem(where, str(exc))]
    geometry = Geometry(spec)
    progress = progress_of(automaton, geometry, [r.name for r in spec.regions])
    if not progress.achievable:
        sets = ", ".join(_show(ls) for ls in arena_label_sets(geometry, automaton.atoms))
        goal = ("visits an accepting state of its LDBA again and again"
                if isinstance(automaton, LDBA) else "reaches its goal")
        return [Problem(where, (
            f"no behaviour in this arena satisfies `{formula}`: no run over the label sets "
            f"that the arena's points make true ({sets}) {goal}; move or resize the regions "
            "so that those the formula needs at once overlap, or change the formula"))]
    if (end_asked and isinstance(automaton, RewardMachine)
            and automaton.status[automaton.initial] is Status.ACCEPTED):
        return [Problem(("episode", "after_success"), (
            f"`end` would end every episode at its first step: `{formula}` is achieved before "
            "anything happens (only a violation can still happen); use `continue` (the "
            "default for safety formulas) or leave it out"))]
    return []


def _show(labels: LabelSet) -> str:
    return "{" + ", ".join(sorted(labels)) + "}"
