"""Random formulas as tasks: formulas nobody wrote, on arenas nobody laid out (issue 9: every LTL
formula trains, measured on formulas no default was chosen on; the specification patterns of
bench/patterns.py are formulas people write, and the defaults of the last stops were chosen
looking at them).

    .venv/bin/python bench/random_tasks.py generate            # (re)write bench/suite-random/
    .venv/bin/python bench/random_tasks.py generate --seed 12000 --out bench/suite-random2
    .venv/bin/python bench/suite.py run --suite bench/suite-random --split all --vector sync \
        --shuffle 0 --shard 0/2 --out runs/rnd/s0      # and 1/2 to runs/rnd/s1, at once
    .venv/bin/python bench/patterns.py table runs/rnd/s0 runs/rnd/s1 --suite bench/suite-random \
        --png docs/random-final-window.png --title "random formulas"

Formula i is drawn by the test suite's generator (`tests/oracle.random_formula`: every
operator, a leaf with probability 1/4, depth `--depth`) over the atoms a..d from
`random.Random(--seed)`, and kept if it is new, names at least two atoms and is neither
valid nor unsatisfiable (`ltl2rm.classify`). Each kept
formula gets the arena of four-region sequence seed `--seed + i` and makes two tasks as a
pattern does (bench/patterns.py, `write_tasks`): `-w` as drawn, `-r` with `& G F a`. A task
the generator rejects (no route, a trivial route, too few accepting visits) is listed in
`rejected.yaml` with the reason, and so is one whose planner's route moves under 0.5 m
(satisfied by staying at the start: `G F(a <-> d)` with the start outside both; the
patterns' `-w` tasks are often such). Drawing stops once `--n` formulas have made at least one
task each.
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path

from patterns import write_manifest, write_tasks

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from oracle import random_formula  # noqa: E402

from ltl2rm.classify import FormulaClass, classify  # noqa: E402
from ltl2rm.parser import parse  # noqa: E402

OUT = ROOT / "bench" / "suite-random"
SEED = 11000  # a seed range no suite, draw or default was tuned on
ATOMS = "abcd"
MIN_MOVED = 0.5  # m: a task whose planner stays at the start is dropped


def nontrivial(text: str) -> str | None:
    """Why the formula is not worth a task (None: it is): under two atoms, valid or
    unsatisfiable (ltl2rm.classify)."""
    formula = parse(text)
    if len(formula.atoms()) < 2:
        return "names under two atoms"
    kind = classify(formula)
    if kind in (FormulaClass.VALID, FormulaClass.UNSATISFIABLE):
        return kind.value
    return None


def generate(out: Path, seed: int, n: int, depth: int, steps: int, tries: int) -> int:
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(seed)
    manifest: list[dict] = []
    rejected: list[dict] = []
    seen: set[str] = set()
    kept = 0
    for i in range(tries):
        if kept == n:
            break
        text = str(random_formula(rng, depth, ATOMS))
        if text in seen:
            continue
        seen.add(text)
        base = f"rnd-{i:03d}"
        why = nontrivial(text)
        if why is not None:
            rejected.append({"name": base, "formula": text, "reason": why})
            print(f"{base}: {text}: {why}", flush=True)
            continue
        made, lost = write_tasks(out, base, "random", text, text, seed + i, steps,
                                 f"random formula {i} of seed {seed}",
                                 "bench/random_tasks.py")
        for m in [m for m in made if m["moved"] < MIN_MOVED]:
            made.remove(m)
            (out / m["file"]).unlink()
            lost.append({"name": m["file"][:-5], "formula": m["formula"],
                         "reason": f"the planner's route moves {m['moved']} m: nothing to "
                         "learn but staying at the start"})
            print(f"{m['file'][:-5]}: dropped: {lost[-1]['reason']}", flush=True)
        manifest += made
        rejected += lost
        kept += bool(made)
    write_manifest(out, manifest, rejected, "bench/random_tasks.py")
    return 0 if kept == n else 1


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="write the random formulas' task files and manifest")
    gen.add_argument("--out", type=Path, default=OUT)
    gen.add_argument("--seed", type=int, default=SEED, help="the formulas' seed; formula i's "
                     f"arena seed is this + i (default {SEED})")
    gen.add_argument("--n", type=int, default=20, help="formulas with a task (default 20)")
    gen.add_argument("--depth", type=int, default=3, help="formula depth (default 3)")
    gen.add_argument("--steps", type=int, default=400, help="episode.max_steps (default 400)")
    gen.add_argument("--tries", type=int, default=2000, help="formulas drawn at most")
    args = ap.parse_args(argv)
    return generate(args.out, args.seed, args.n, args.depth, args.steps, args.tries)


if __name__ == "__main__":
    sys.exit(main())
