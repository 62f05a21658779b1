"""The specification patterns as tasks: every formula of Dwyer et al.'s patterns and the BEEM
patterns (tests/data/*.ltl, Spot's syntax) on a generated arena nobody laid out (issue 9:
every LTL formula trains, measured on formulas and arenas no default was tuned on).

    .venv/bin/python bench/patterns.py generate                 # (re)write bench/suite-patterns/
    .venv/bin/python bench/patterns.py generate --only dac-25   # some patterns (names contain)
    .venv/bin/python bench/suite.py run --suite bench/suite-patterns --split all --vector sync

Pattern i (of its file) gets the arena of a four-region sequence task drawn from seed
`--seed + i` (`fspo.arena.generate`: regions a, b, c, d in the draw's order); its atoms
p0..p3 become a..d (a pattern over p4 or p5 has no such arena: reported, not written). Each
pattern makes two tasks, through bench/swap_formula.py's rule (the regions the formula
names, `--steps`, the generator's limit from the planner's check):

- `-w`, the pattern as written. Patterns are properties for verification, and most are
  satisfied by a robot that never enters the region opening their scope (`G(a -> F b)`: stay
  out of a). `moved` in the manifest says how far the planner's rollout went from the start.
- `-r`, the pattern `& G F a`: p0 opens or closes the scope of every pattern of Dwyer et
  al. (Q of "after Q", R of "before R"), so its recurring makes the scope happen again and
  again, and the property must be met, not avoided.

A task the generator would reject (unsatisfiable, no route, a trivial route of under 60 steps
for a reward machine) is listed in the manifest's `rejected` with the reason, and not
written. `manifest.yaml` is bench/suite.py's, with `split` the pattern file's name, so
`suite.py run --split dac` trains one file's tasks.
"""

from __future__ import annotations

import argparse
import itertools
import math
import re
import sys
import time
from pathlib import Path

import yaml
from swap_formula import swap_task

from fspo.arena.check import check_task
from fspo.arena.generate import Rejected, generate_task
from fspo.arena.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data"
OUT = ROOT / "bench" / "suite-patterns"
FILES = {"dac": DATA / "dac_patterns.ltl", "beem": DATA / "p_patterns.ltl"}
SEED = 9000  # a seed range no suite, draw or default was tuned on
REGIONS = "abcd"
ATOM = re.compile(r"(?<![a-z0-9_])p(\d+)\b")
VARIANTS = {"w": "{}", "r": "({}) & G F a"}


def read_patterns(path: Path) -> list[str]:
    return [ln.strip() for ln in path.read_text("utf-8").splitlines()
            if ln.strip() and not ln.startswith("#")]


def renamed(pattern: str) -> str | None:
    """The pattern over the arena's regions (p0 -> a, ...), or None where it needs more."""
    if any(int(m.group(1)) >= len(REGIONS) for m in ATOM.finditer(pattern)):
        return None
    return ATOM.sub(lambda m: REGIONS[int(m.group(1))], pattern)


def moved(trail: list[tuple[float, float]]) -> float:
    """The length of a rollout's trail, m."""
    return sum(math.dist(p, q) for p, q in itertools.pairwise(trail))


def generate(out: Path, seed: int, steps: int, only: list[str]) -> int:
    out.mkdir(parents=True, exist_ok=True)
    manifest: list[dict] = []
    rejected: list[dict] = []
    for split, path in FILES.items():
        for i, pattern in enumerate(read_patterns(path)):
            base = f"{split}-{i:02d}"
            if only and not any(o in base for o in only):
                continue
            formula = renamed(pattern)
            if formula is None:
                rejected.append({"name": base, "pattern": pattern,
                                 "reason": f"more atoms than the arena's {len(REGIONS)} regions"})
                continue
            t0 = time.perf_counter()
            arena = generate_task(seed + i, "sequence", len(REGIONS), name=base)
            doc = yaml.safe_load(arena.text)
            for suffix, form in VARIANTS.items():
                f = form.format(formula)
                note = (f"{split} pattern {i}: {pattern!r} on the arena of sequence seed "
                        f"{seed + i}, attempt {arena.attempt} (bench/patterns.py)")
                outcome = swap_task(doc, f, steps, suffix, note)
                name = f"{base}-{suffix}"
                if isinstance(outcome, Rejected):
                    rejected.append({"name": name, "pattern": pattern, "formula": f,
                                     "reason": outcome.reason})
                    print(f"{name}: {f}: rejected: {outcome.reason}", flush=True)
                    continue
                name, text = outcome
                (out / f"{name}.yaml").write_text(text, "utf-8")
                check = check_task(load_task(out / f"{name}.yaml"))
                r = check.rollout
                manifest.append({
                    "file": f"{name}.yaml", "split": split, "template": "pattern",
                    "pattern": pattern, "variant": suffix, "seed": seed + i,
                    "attempt": arena.attempt, "formula": f,
                    "automaton": check.automaton, "class": check.spec.task.formula_class,
                    "d_safe": check.spec.cost.d_safe, "limit": check.spec.cost.limit,
                    "max_steps": check.spec.episode.max_steps, "planner_steps": r.steps,
                    "planner_cost": round(r.cost, 1), "planner_visits": r.visits,
                    "moved": round(moved(r.trail), 2), "rejected": []})
                print(f"{name}: {f}: {check.automaton}, moved {moved(r.trail):.1f} m, "
                      f"{check.verdict} ({time.perf_counter() - t0:.0f} s)", flush=True)
    (out / "manifest.yaml").write_text(
        "# bench/patterns.py generate: the patterns' tasks and the planner's figures\n"
        + yaml.safe_dump(manifest, sort_keys=False), "utf-8")
    (out / "rejected.yaml").write_text(
        "# bench/patterns.py generate: patterns with no task, and why\n"
        + yaml.safe_dump(rejected, sort_keys=False), "utf-8")
    print(f"{len(manifest)} tasks written, {len(rejected)} rejected")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="write the patterns' task files and manifest")
    gen.add_argument("--out", type=Path, default=OUT)
    gen.add_argument("--seed", type=int, default=SEED, help=f"pattern i's arena seed is this "
                     f"+ i (default {SEED})")
    gen.add_argument("--steps", type=int, default=400, help="episode.max_steps (default 400)")
    gen.add_argument("--only", nargs="*", default=[], help="only patterns whose name (dac-07, "
                     "beem-12) contains one of these")
    args = ap.parse_args(argv)
    return generate(args.out, args.seed, args.steps, args.only)


if __name__ == "__main__":
    sys.exit(main())
