"""Random tasks nobody wrote: random formulas over the regions of generated arenas, through the
task loader, an env step and `fspo check` (issue 9, part 3: no traceback for any formula).

    .venv/bin/python bench/fuzz.py                    # 100 tasks from seed 0
    .venv/bin/python bench/fuzz.py --n 300 --seed 7   # another draw
    .venv/bin/python bench/fuzz.py --no-check         # loader and env steps only (fast)
    .venv/bin/python bench/fuzz.py --show "not follow"  # each such case's formula and verdict

Each case draws an arena of `fspo.arena.generate` (a template's obstacles, regions and start:
an arena no one laid out) and replaces its formula with one of the test suite's random
formulas over its regions (`tests/strategies.py`; a third under G F, so that LDBA tasks come
up), with `cost.limit` 500 and 400 steps. The case loads (`load_task`), steps the env 5 times
with random actions, then runs the planner's check in the PyBullet world. It counts the
outcomes (SpecError, reward machine / LDBA, each check verdict's kind) and prints every
exception that is not a SpecError with its formula and traceback: the exit status is the
number of those (0: nothing but clear errors). Hypothesis draws the cases, so `--seed`
repeats a run exactly. tests/test_task_fuzz.py runs the loader part on 80 formulas in CI; this
is the larger, slower run, by hand.
"""

from __future__ import annotations

import argparse
import collections
import sys
import traceback
from pathlib import Path

import gymnasium as gym
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from strategies import formulas  # noqa: E402

import fspo  # noqa: E402, F401 - registers fspo/Arena-v0
from fspo.arena.check import check_task  # noqa: E402
from fspo.arena.generate import TEMPLATES, draw  # noqa: E402
from fspo.arena.spec import SpecError, load_task  # noqa: E402
from ltl2rm import ast  # noqa: E402


def verdict_kind(verdict: str) -> str:
    """A check verdict's kind: its words before the first figure, colon or parenthesis."""
    head = verdict.split(":")[0].split("(")[0]
    return " ".join(w for w in head.split() if not any(ch.isdigit() for ch in w))


def run_case(doc: dict, check: bool, show: str | None = None) -> str:
    """One case's outcome; raises whatever the project raised other than SpecError. `show`:
    print the formula and whole verdict of a check whose verdict contains it."""
    try:
        spec = load_task(doc)
    except SpecError:
        return "SpecError at load"
    env = gym.make("fspo/Arena-v0", task=spec)
    try:
        env.action_space.seed(0)
        obs, info = env.reset(seed=0)
        for _ in range(5):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert np.isfinite(reward) and env.observation_space.contains(obs)
            if terminated or truncated:
                break
    finally:
        env.close()
    kind = "LDBA" if "ldba_state" in info else "reward machine"
    if not check:
        return kind
    try:
        c = check_task(spec)
    except SpecError:
        return f"{kind}, SpecError at check"
    if show is not None and show in c.verdict:
        print(f"  {doc['task']['formula']} ({doc['name']}): {c.verdict}", flush=True)
    return f"{kind}, check: " + ("feasible" if c.feasible else verdict_kind(c.verdict))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100, help="cases")
    ap.add_argument("--seed", type=int, default=0, help="hypothesis seed")
    ap.add_argument("--no-check", dest="check", action="store_false",
                    help="skip fspo check (loader and env steps only)")
    ap.add_argument("--show", default=None, metavar="TEXT",
                    help="print each case whose check verdict contains TEXT")
    args = ap.parse_args()
    counts: collections.Counter[str] = collections.Counter()
    failures: list[tuple[str, str]] = []

    @seed(args.seed)
    @settings(max_examples=args.n, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(st.integers(0, 10**6), st.sampled_from(TEMPLATES), st.data())
    def case(arena_seed: int, template: str, data: st.DataObject) -> None:
        doc = draw(arena_seed, 0, template, None, f"fuzz-{arena_seed}")
        names = tuple(doc["regions"])
        any_formula = formulas(names, max_leaves=6)
        formula = data.draw(st.one_of(any_formula, any_formula.map(
            lambda f: ast.Globally(ast.Finally(f)))))
        doc["task"]["formula"] = str(formula)
        doc["cost"]["limit"] = 500.0
        doc["episode"]["max_steps"] = 400
        try:
            outcome = run_case(doc, args.check, args.show)
        except Exception:  # what the fuzz is for: anything but a SpecError
            failures.append((f"{formula} (arena: {template}, seed {arena_seed})",
                             traceback.format_exc()))
            outcome = "EXCEPTION"
        counts[outcome] += 1
        done = sum(counts.values())
        if done % 10 == 0:
            print(f"  {done} of {args.n} cases, {len(failures)} exceptions", flush=True)

    case()
    print(f"{sum(counts.values())} cases (hypothesis seed {args.seed}):")
    for outcome, k in counts.most_common():
        print(f"  {k:5d}  {outcome}")
    for what, tb in failures:
        print(f"\nnot a SpecError: {what}\n{tb}")
    return len(failures)


if __name__ == "__main__":
    sys.exit(main())
