"""`fspo compile`: an LTL formula (or a task file's formula) to an LDBA, DFA or reward machine.

    fspo compile "((!g) U y) & ((!y) U b) & F b"               # reward machine, text summary
    fspo compile "G F a"                                        # no DFA exists: the LDBA instead
    fspo compile "F a & G !b" --automaton dfa --format hoa -o a.hoa
    fspo compile --task tasks/case2.yaml --svg case2-rm.svg
    fspo compile "(!y U b) & F b" --rewards r0=-1,r1=20,violation=-100 --format json
    fspo compile "F(a & F b) & G !h" --assume '!(a & b) & !(a & h) & !(b & h)'  # regions apart

Imports only `ltl2rm` (and `fspo.arena.spec` when `--task` is given), never torch or pybullet.
With `--task` the loader has classified the formula and checked that the arena can achieve it
(issue 9): a task whose formula is unsatisfiable, or whose goal no behaviour in the arena
reaches, is refused like any broken task file; for an LDBA task, and one that keeps going
after success, a note on stderr says what its episodes do.
The compiler does the work (the formula's kind, reading `--rewards`, the text summary are
`ltl2rm.classify`, `ltl2rm.reward_machine.parse_rewards` and `ltl2rm.io_text`); this module
parses arguments, calls it and prints. User errors (a malformed formula, bad `--rewards`, a
broken task file) print one message to stderr and exit with status 2; a reward machine that
no episode can bring to acceptance (an unsatisfiable formula) is printed with a warning on
stderr.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import ltl2rm
from ltl2rm import DFA, LDBA, Formula, RewardConfig, RewardMachine
from ltl2rm.classify import FormulaClass, class_of
from ltl2rm.boolean import alphabet
from ltl2rm.errors import LTLSyntaxError, RewardSpecError, UnachievableTaskError
from ltl2rm.guards import care_of
from ltl2rm.io_dot import GraphvizMissingError, render, to_dot
from ltl2rm.io_hoa import dfa_to_hoa, ldba_to_hoa
from ltl2rm.io_json import to_json
from ltl2rm.io_text import text_summary
from ltl2rm.parser import parse
from ltl2rm.reward_machine import check_achievable, parse_rewards

AUTOMATA = ("ldba", "dfa", "rm")
FORMATS = ("text", "dot", "hoa", "json")


def add_parser(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "formula", nargs="?", help="LTL formula in Spot syntax (quote it), e.g. '!y U b & F b'"
    )
    parser.add_argument(
        "--automaton",
        choices=AUTOMATA,
        help="what to build (default: rm when the formula has a DFA, else ldba)",
    )
    parser.add_argument("--format", choices=FORMATS, default="text", help="output format")
    parser.add_argument("-o", "--output", metavar="FILE", help="write the output to FILE")
    parser.add_argument(
        "--rewards",
        metavar="SPEC",
        help="reward-machine rewards, e.g. r0=-1,r1=20,r2=20,r3=100,violation=-100",
    )
    draw = parser.add_mutually_exclusive_group()
    draw.add_argument("--svg", metavar="FILE", help="also draw the automaton as SVG (Graphviz)")
    draw.add_argument("--png", metavar="FILE", help="also draw the automaton as PNG (Graphviz)")
    parser.add_argument(
        "--task", metavar="TASK.yaml", help="compile the formula (and rewards) of a task file"
    )
    parser.add_argument(
        "--assume",
        metavar="EXPR",
        help="a Boolean formula every letter satisfies, e.g. '!(a & b)' for regions apart: "
        "the DFA and reward machine are built for those letters only (smaller, simpler guards)",
    )


class _UserError(Exception):
    """A message for stderr and exit status 2."""


Automaton = LDBA | DFA | RewardMachine


def _load_task(path: str) -> tuple[str, RewardConfig, str | None]:
    """The task's formula, rewards, and a note on what its episodes do (or None)."""
    from cli.report import print_task_warnings
    from fspo.arena.automaton import arena_cut, build_automaton
    from fspo.arena.spec import SpecError, load_task  # only here: the arena's light spec loader

    try:
        spec = load_task(path)  # classified, and checked to be achievable in its arena
    except SpecError as exc:
        raise _UserError(str(exc)) from None
    except OSError as exc:
        raise _UserError(f"{path}: cannot read the task file: {exc.strerror or exc}") from None
    print_task_warnings(spec)
    task = spec.task
    note = None
    if task.formula_class == FormulaClass.BEYOND_OBLIGATION:
        note = (f"task: {path} trains on the product of its arena and this LDBA: "
                f"{task.accepting_reward:g} per accepting visit, satisfied after "
                f"{task.satisfied_after} visits without violation (violation reward "
                f"{task.rewards.violation:g})")
        dead = arena_cut(spec, build_automaton(spec).automaton)
        if dead:
            names = ", ".join(f"q{q}" for q in dead)
            note += (f"; in this arena {names} {'is' if len(dead) == 1 else 'are'} the rejecting "
                     "sink (no label set of the arena leads from there to an accepting cycle): "
                     "no epsilon-move into one is offered, entering one ends the episode "
                     "(dead_states_sink)")
    elif spec.episode.after_success == "continue":
        note = (f"task: {path} keeps going once achieved (episode.after_success: continue): "
                "a later violation revokes the success")
    return task.formula, task.rewards, note


def _build(
    args: argparse.Namespace, formula: Formula, rewards: RewardConfig
) -> tuple[Automaton, str, str | None]:
    """(automaton, kind, note): the automaton asked for, or rm -> ldba when there is no DFA."""
    wanted = args.automaton or "rm"
    dfa = None
    assume = _assumption(args.assume, formula)
    try:
        dfa = ltl2rm.to_dfa(formula, assume)
    except ltl2rm.NotObligationError as exc:
        if args.automaton in ("dfa", "rm"):
            raise _UserError(
                f"no {'reward machine' if wanted == 'rm' else 'DFA'} for `{formula}`: {exc}\n"
                "hint: use --automaton ldba (any LTL formula has an LDBA)"
            ) from None
        wanted = "ldba"
    kind = (class_of(dfa) if dfa is not None else FormulaClass.BEYOND_OBLIGATION).description
    note = None
    if args.automaton is None and wanted == "ldba":
        note = (
            f"note: `{formula}` is not decided by finite prefixes, so it has no DFA or "
            "reward machine: showing its LDBA"
        )
    if wanted == "ldba":
        if assume is not None:
            note = "\n".join(filter(None, [note, "note: the LDBA ignores --assume"]))
        return ltl2rm.to_ldba(formula), kind, note
    if dfa is not None and wanted == "dfa":
        return dfa, kind, note
    rm = ltl2rm.to_reward_machine(formula, rewards, assume=assume)
    try:
        check_achievable(rm)
    except UnachievableTaskError as exc:  # still shown: the machine says why (issue 9)
        note = f"warning: {exc}"
    return rm, kind, note


def _assumption(text: str | None, formula: Formula) -> Formula | None:
    """--assume as a Boolean formula, or a user error naming the fault."""
    if text is None:
        return None
    atoms = tuple(sorted(formula.atoms()))
    try:
        assume = parse(text)
        care_of(assume, atoms, alphabet(len(atoms)))  # a Boolean formula leaving a letter
    except LTLSyntaxError as exc:
        raise _UserError(f"--assume: syntax error, {exc}") from None
    except ValueError as exc:
        raise _UserError(f"--assume `{text}`: {exc}") from None
    return assume


def _render_output(obj: Automaton, fmt: str, kind: str) -> str:
    if fmt == "text":
        return text_summary(obj, kind)
    if fmt == "dot":
        return to_dot(obj)
    if fmt == "json":
        return to_json(obj) + "\n"
    if isinstance(obj, LDBA):
        return ldba_to_hoa(obj)
    if isinstance(obj, DFA):
        return dfa_to_hoa(obj)
    raise _UserError(
        "HOA has no rewards: use --automaton dfa for the same states as HOA, "
        "or --format json / dot for the reward machine"
    )


def _compile(args: argparse.Namespace) -> tuple[Automaton, str, str | None]:
    """(automaton, output text, note) of the formula or task the arguments name."""
    if args.task and args.formula:
        raise _UserError("give either a FORMULA or --task TASK.yaml, not both")
    task_note = None
    if args.task:
        text, rewards, task_note = _load_task(args.task)
    elif args.formula is not None:
        text, rewards = args.formula, RewardConfig()
    else:
        raise _UserError("no formula: give one, e.g. fspo compile 'F goal', or --task FILE")
    if args.rewards is not None:
        try:
            rewards = parse_rewards(args.rewards, rewards)
        except RewardSpecError as exc:
            raise _UserError(f"--rewards: {exc}") from None
    try:
        formula = parse(text)
    except LTLSyntaxError as exc:
        where = f"{args.task}: task.formula: " if args.task else ""
        raise _UserError(f"{where}syntax error, {exc}") from None
    obj, kind, note = _build(args, formula, rewards)
    note = "\n".join(n for n in (note, task_note) if n) or None
    return obj, _render_output(obj, args.format, kind), note


def run(args: argparse.Namespace) -> int:
    try:
        obj, out, note = _compile(args)
    except _UserError as exc:
        print(f"fspo compile: {exc}", file=sys.stderr)
        return 2
    if note:
        print(note, file=sys.stderr)
    if args.output:
        try:
            Path(args.output).write_text(out, encoding="utf-8")
        except OSError as exc:
            print(f"fspo compile: cannot write {args.output}: {exc.strerror}", file=sys.stderr)
            return 2
        print(f"wrote {args.output}", file=sys.stderr)
    else:
        sys.stdout.write(out)
    picture = args.svg or args.png
    if picture:
        try:
            render(obj, picture, "svg" if args.svg else "png")
        except GraphvizMissingError as exc:
            print(f"fspo compile: {exc}", file=sys.stderr)
            return 1
        except OSError as exc:
            print(f"fspo compile: cannot write {picture}: {exc.strerror}", file=sys.stderr)
            return 2
        print(f"wrote {picture}", file=sys.stderr)
    return 0
