"""`fspo train TASK.yaml`: parse arguments, build the config, call fspo.trainer.train, print.

The flags are TrainConfig's fields: each flag below names the field it sets, and takes its
choices, help and default from the field (issue 8); `--set KEY=VALUE` sets any field.
"""

from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from collections.abc import Callable

    from fspo.arena.model import TaskSpec
    from fspo.config import TrainConfig

# flag -> the TrainConfig field it sets (the short names of the first CLI)
FIELD_FLAGS = {
    "--algo": "algo",
    "--steps": "total_steps",
    "--seed": "seed",
    "--envs": "num_envs",
    "--workers": "num_workers",
    "--shaping": "shaping",
    "--vector": "vector",
    "--aids": "aids",
}


def add_parser(parser: argparse.ArgumentParser) -> None:
    from fspo.config import FIELDS, TrainConfig
    from fspo.validation import choices_of

    parser.add_argument("task", help="task YAML (tasks/*.yaml)")
    for flag, name in FIELD_FLAGS.items():
        field = TrainConfig.model_fields[name]
        help_text = f"{field.description} (config field {name}; default {field.default})"
        choices = choices_of(field.annotation)
        if choices:
            parser.add_argument(flag, dest=name, choices=choices, help=help_text)
        else:  # a number: read as the type of its default
            parser.add_argument(flag, dest=name, metavar=name.upper(), type=type(field.default),
                                help=help_text)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="settings",
                        help="set any config field (VALUE as in a YAML file: --set gamma=0.95 "
                        "--set hidden=[128,128]); repeatable, after --config and the flags above")
    parser.add_argument("--out", help="run directory (default runs/<task>-<algo>-<seed>-<time>)")
    parser.add_argument("--resume", action="store_true",
                        help="continue the run in --out from its last checkpoint")
    parser.add_argument("--baseline", metavar="CKPT",
                        help="baseline policy pi_B (a run dir or .pt); default: train one first")
    parser.add_argument("--config", metavar="YAML", help="training config (TrainConfig fields)")
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = "config fields (--set KEY=VALUE, or in --config YAML):\n" + textwrap.fill(
        ", ".join(FIELDS), 92, initial_indent="  ", subsequent_indent="  ")


def _config(args: argparse.Namespace) -> TrainConfig:
    """The config file, then the flags, then --set (ConfigError naming the flag or the line)."""
    from fspo.config import TrainConfig, load_config, settings_of, with_overrides

    cfg = load_config(args.config) if args.config else TrainConfig()
    changes: dict[str, Any] = {"task": args.task}
    flags = {"task": "TASK"}
    for flag, name in FIELD_FLAGS.items():
        if getattr(args, name) is not None:
            changes[name], flags[name] = getattr(args, name), flag
    settings, setting_flags = settings_of(args.settings)
    return with_overrides(cfg, {**changes, **settings}, {**flags, **setting_flags})


def run(args: argparse.Namespace) -> int:
    from cli.report import print_task_warnings
    from fspo.arena.spec import SpecError, load_task
    from fspo.config import ConfigError
    from fspo.runs import CheckpointError, default_run_dir
    from fspo.trainer import TrainError, train

    def fail(msg: str) -> int:
        print(f"fspo train: error: {msg}", file=sys.stderr)
        return 2

    if not Path(args.task).is_file():
        return fail(f"{args.task}: no such task file; pass a YAML task such as tasks/case2.yaml")
    if args.resume and not args.out:
        return fail("--resume needs --out DIR, the run directory to continue")
    try:
        cfg = _config(args)
        # loaded here once to fail before any training and to print its warnings once: the env
        # workers load it again and print nothing
        spec = load_task(cfg.task)
        print_task_warnings(spec)
    except (ConfigError, SpecError) as exc:
        return fail(str(exc))
    out = Path(args.out) if args.out else default_run_dir(cfg.task, cfg.algo, cfg.seed)
    tty = sys.stdout.isatty()
    print(_start_line(cfg, out))
    _precheck(cfg, spec)
    try:
        policy = train(cfg, out, baseline_ckpt=args.baseline, resume=args.resume,
                       log=_line_printer(tty))
    except (TrainError, CheckpointError, ConfigError) as exc:
        if tty:
            print()
        return fail(str(exc))
    except Exception as exc:  # an env that cannot be built (bad task): its own message
        if isinstance(exc, SpecError) or isinstance(getattr(exc, "__cause__", None), SpecError):
            return fail(str(exc))
        raise
    if tty:
        print()
    print(f"fspo train: done; policy in {policy}")
    for line in (_constraint_line(out, cfg.task), _anchor_line(out)):
        if line:
            print(line)
    print(f"  evaluate: fspo eval {out}    plot: fspo plot {out} -o {out}/curves.png")
    return 0


def _precheck(cfg: TrainConfig, spec: TaskSpec) -> None:
    """`fspo check` before training (issue 10; 0.2-0.7 s on the shipped tasks): one line
    when the run's limit is feasible, a warning when it looks infeasible. Against the run's
    h_C where the config sets one; skipped where J^C is the discounted cost (the check bounds
    the episode's)."""
    from dataclasses import replace

    from fspo.arena.check import check_task

    if cfg.cost_measure != "episode":
        return
    if cfg.h_c is not None:
        spec = replace(spec, cost=replace(spec.cost, limit=cfg.h_c))
    try:
        verdict = check_task(spec)
    except Exception as exc:  # the check is advice: a failure of its own must not stop training
        print(f"warning: fspo check could not run on {cfg.task}: {exc}", file=sys.stderr)
        return
    if verdict.feasible:
        print(f"fspo train: check: {verdict.verdict}")
        return
    print(f"warning: fspo check {cfg.task}: {verdict.verdict}; the constraint looks "
          "infeasible, so the learner may never meet it", file=sys.stderr)


def _constraint_line(out: Path, task: str) -> str | None:
    """The summary's line on the constraint: how often J^C <= h_C held over the updates of
    the run (its FSPO phase, for a run that trained its own baseline), and a plain statement
    when it never did (issue 10)."""
    from fspo.runs import constraint_record

    record = constraint_record(out)
    if record is None:
        return None
    met, updates, h_c, last = record
    if met:
        return (f"  constraint: J^C <= h_C = {h_c:g} in {met} of {updates} updates "
                f"(last J^C {last:.0f})")
    return (f"  constraint never met: J^C stayed above h_C = {h_c:g} in all {updates} updates "
            f"(last {last:.0f}); the limit may be infeasible (see fspo check {task}) or the "
            "run too short")


def _anchor_line(out: Path) -> str | None:
    """With `anchor: ratchet` (fspo.anchor): how often pi_B moved on, and when it last did."""
    from fspo.runs import UPDATES_CSV, read_csv

    path = out / UPDATES_CSV
    columns = read_csv(path) if path.is_file() else {}
    moves = columns.get("anchor_moves", [])
    if not moves:
        return None
    total = int(moves[-1])
    back = int(columns["rollbacks"][-1]) if columns.get("rollbacks") else 0
    guard = (f"; pi_k rolled back to it {back} time{'s' * (back != 1)} after losing the task "
             "(anchor_guard)") if back else ""
    if not total:
        return ("  anchor (ratchet): pi_B never moved on (no better policy than it was found)"
                + guard)
    last = next(i for i, v in enumerate(moves, 1) if int(v) == total)
    return (f"  anchor (ratchet): pi_B moved on {total} times, last at update {last} of "
            f"{len(moves)}" + guard)


def _start_line(cfg: TrainConfig, out: Path) -> str:
    """What is trained, how long, and where the envs run."""
    from fspo.config import resolve_vector

    workers = min(cfg.num_workers, cfg.num_envs) if resolve_vector(cfg) == "async" else 0
    where = f"in {workers} worker processes" if workers > 1 else "in this process"
    return (f"fspo train: {cfg.algo} on {cfg.task}, {cfg.total_steps} steps, seed {cfg.seed}, "
            f"{cfg.num_envs} envs {where} -> {out}")


def _line_printer(tty: bool) -> Callable[[str], None]:
    """The trainer's log: one line per update, refreshed in place on a terminal."""

    def log(line: str) -> None:
        sys.stdout.write("\r\033[K" + line if tty else line + "\n")
        sys.stdout.flush()

    return log
