"""A generated arena with another formula: tasks nobody tuned, for formulas the suite's templates
do not draw (`F G a`, a choice of guesses: the LDBA's epsilon-moves, issue 9).

    .venv/bin/python bench/swap_formula.py bench/suite/holdout-17-reach_avoid.yaml \
        --formula "F G a & G !h" --steps 400 --out runs/eps/tasks

Each task file keeps its arena, start and the regions the new formula names (its atoms must
name regions of the file); its formula becomes `--formula`, `episode.max_steps` `--steps`,
and `cost.limit` is set as the generator sets it (`fspo.arena.generate.settle`, the suite's
rule: 1.5 times the cheapest episode the planner found, at least 50 more), so the limit is
feasible by the planner's check. It writes NAME-SUFFIX.yaml under `--out` and prints the
check's verdict; a file the generator would reject is reported and not written (exit status:
their number).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from fspo.arena.generate import Rejected, settle
from ltl2rm.parser import parse


def swap(path: Path, formula: str, steps: int, suffix: str) -> tuple[str, str] | Rejected:
    """The task file at `path` with `formula` and `steps`, settled: (name, YAML text)."""
    return swap_task(yaml.safe_load(path.read_text("utf-8")), formula, steps, suffix,
                     f"{path.name} with the formula {formula!r} (bench/swap_formula.py)")


def swap_task(task: dict, formula: str, steps: int, suffix: str, note: str
              ) -> tuple[str, str] | Rejected:
    """A task file's mapping with `formula` and `steps`, settled: (name, YAML text headed by
    `note` and the check's verdict)."""
    task = dict(task)
    task["name"] = f"{task['name']}-{suffix}"
    task["task"] = {**task["task"], "formula": formula}
    task["episode"] = {**task.get("episode", {}), "max_steps": steps}
    # the regions the formula names (an unused one warns, and the generator rejects that);
    # the limit open again, as in a fresh draw, for `settle` to set
    used = parse(formula).atoms()
    task["regions"] = {n: r for n, r in task["regions"].items() if n in used}
    task["cost"] = {**task["cost"], "limit": 1e9}
    # the generator's patrol rule: an LDBA task's episode keeps its length (no 2 x route)
    outcome = settle(task, "patrol")
    if isinstance(outcome, Rejected):
        return outcome
    text, check = outcome
    header = f"# {note}\n# fspo check: {check.verdict}\n"
    return task["name"], header + text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tasks", nargs="+", type=Path, help="generated task files")
    ap.add_argument("--formula", required=True, help="the new formula (Spot syntax)")
    ap.add_argument("--steps", type=int, default=400, help="episode.max_steps (default 400)")
    ap.add_argument("--suffix", default="swap", help="appended to each task's name")
    ap.add_argument("--out", type=Path, required=True, help="folder for the new task files")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    rejected = 0
    for path in args.tasks:
        outcome = swap(path, args.formula, args.steps, args.suffix)
        if isinstance(outcome, Rejected):
            print(f"{path}: rejected: {outcome.reason}")
            rejected += 1
            continue
        name, text = outcome
        target = args.out / f"{name}.yaml"
        target.write_text(text, "utf-8")
        print(f"{target}: {text.splitlines()[1][2:]}")
    return rejected


if __name__ == "__main__":
    sys.exit(main())
