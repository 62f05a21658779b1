"""The specification patterns as tasks: every formula of Dwyer et al.'s patterns and the BEEM
patterns (tests/data/*.ltl, Spot's syntax) on a generated arena nobody laid out (issue 9:
every LTL formula trains, measured on formulas and arenas no default was tuned on).

    .venv/bin/python bench/patterns.py generate                 # (re)write bench/suite-patterns/
    .venv/bin/python bench/patterns.py generate --only dac-25   # some patterns (names contain)
    .venv/bin/python bench/suite.py run --suite bench/suite-patterns --split all --vector sync \
        --shuffle 0 --shard 0/2 --out runs/pat/s0      # and 1/2 to runs/pat/s1, at once
    .venv/bin/python bench/patterns.py table runs/pat/s0 runs/pat/s1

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
WINDOW = 2000  # the final window of bench/suite.py (the paper's last 2000 episodes)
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


def write_tasks(out: Path, base: str, split: str, pattern: str, formula: str, seed: int,
                steps: int, what: str, by: str = "bench/patterns.py",
                variants: dict[str, str] = VARIANTS) -> tuple[list[dict], list[dict]]:
    """The tasks of one formula over a..d (one a variant) on the arena of four-region sequence
    seed `seed`, written under `out` (each file headed by `what` and `by`): their manifest
    entries, and the variants rejected, with why."""
    manifest: list[dict] = []
    rejected: list[dict] = []
    t0 = time.perf_counter()
    arena = generate_task(seed, "sequence", len(REGIONS), name=base)
    doc = yaml.safe_load(arena.text)
    for suffix, form in variants.items():
        f = form.format(formula)
        note = (f"{what}: {pattern!r} on the arena of sequence seed {seed}, attempt "
                f"{arena.attempt} ({by})")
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
            "pattern": pattern, "variant": suffix, "seed": seed,
            "attempt": arena.attempt, "formula": f,
            "automaton": check.automaton, "class": check.spec.task.formula_class,
            "d_safe": check.spec.cost.d_safe, "limit": check.spec.cost.limit,
            "max_steps": check.spec.episode.max_steps, "planner_steps": r.steps,
            "planner_cost": round(r.cost, 1), "planner_visits": r.visits,
            "moved": round(moved(r.trail), 2), "rejected": []})
        print(f"{name}: {f}: {check.automaton}, moved {moved(r.trail):.1f} m, "
              f"{check.verdict} ({time.perf_counter() - t0:.0f} s)", flush=True)
    return manifest, rejected


def write_manifest(out: Path, manifest: list[dict], rejected: list[dict], by: str) -> None:
    """`manifest.yaml` (bench/suite.py's) and `rejected.yaml` under `out`."""
    (out / "manifest.yaml").write_text(
        f"# {by} generate: the tasks and the planner's figures\n"
        + yaml.safe_dump(manifest, sort_keys=False), "utf-8")
    (out / "rejected.yaml").write_text(
        f"# {by} generate: formulas with no task, and why\n"
        + yaml.safe_dump(rejected, sort_keys=False), "utf-8")
    print(f"{len(manifest)} tasks written, {len(rejected)} rejected")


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
            made, lost = write_tasks(out, base, split, pattern, formula, seed + i, steps,
                                     f"{split} pattern {i}")
            manifest += made
            rejected += lost
    write_manifest(out, manifest, rejected, "bench/patterns.py")
    return 0


def window_figures(run: Path, window: int = WINDOW) -> dict:
    """From a run directory's `episodes.csv` (the main phase): the violations (reward machine:
    its violation state; LDBA: its rejecting sink) over all episodes, and the mean accepting
    visits per episode over the final window (None where the column is empty: a reward machine
    task, or a run that wrote no episode)."""
    from suite import read_rows

    rows = read_rows(run / "episodes.csv")
    last = [float(r["accepting_visits"]) for r in rows[-window:]
            if r.get("accepting_visits") not in (None, "")]
    return {"episodes": len(rows),
            "violations": sum(int(float(r["violation"])) for r in rows),
            "visits": sum(last) / len(last) if last else None}


def trained(dirs: list[Path], suite: Path = OUT) -> list[tuple[dict, dict, dict]]:
    """The tasks that bench/suite.py run trained into `dirs`, by name: per task its row of
    suite.json, its manifest entry and its run directory's `window_figures`."""
    import json

    from suite import _manifest

    manifest = _manifest(suite)
    rows = sorted((r for d in dirs for r in json.loads((d / "suite.json").read_text("utf-8"))),
                  key=lambda r: r["task"])
    out = []
    for r in rows:
        runs = [p for d in dirs for p in d.glob(f"{r['task']}-*") if p.is_dir()]
        if len(runs) != 1:
            raise SystemExit(f"{r['task']}: {len(runs)} run directories under "
                             f"{', '.join(map(str, dirs))}; keep one")
        out.append((r, manifest[r["task"]], window_figures(runs[0])))
    return out


def table(dirs: list[Path], suite: Path = OUT) -> str:
    """The patterns' table (Markdown) from the output folders of bench/suite.py run: per task
    the planner's figures (manifest), the final window's satisfied and safe shares and mean
    cost (suite.json), its accepting visits per episode against the planner's (episodes.csv),
    the violations over the phase, the deterministic evaluation, and the wall time."""
    tasks = trained(dirs, suite)
    pct = lambda v: "-" if v is None else f"{100 * v:.0f}"  # noqa: E731
    lines = ["| task | formula | automaton | planner: visits, cost (limit) | final window: "
             "satisfied / safe % | visits per episode (% of the planner's) | final mean cost "
             "| violations (episodes) | eval: satisfied / safe % | wall |", "|---" * 10 + "|"]
    met_window = met_eval = held = ldba = kept_visits = 0
    for r, m, f in tasks:
        pv = m["planner_visits"]
        visits = ("-" if f["visits"] is None or pv is None else f"{f['visits']:.1f}"
                  + (f" ({100 * f['visits'] / pv:.0f} %)" if pv else ""))
        if pv:  # an LDBA task: issue 9's bar for patrol, >= 80 % of the planner's visits
            ldba += 1
            kept_visits += f["visits"] is not None and f["visits"] >= 0.8 * pv
        plan = f"{'-' if pv is None else pv}, {m['planner_cost']:g} ({m['limit']:g})"
        kept = r["final_cost"] is not None and r["final_cost"] <= m["limit"]
        met_window += (r["final_completion"] or 0) >= 0.95 and (r["final_safety"] or 0) >= 0.95
        met_eval += (r["eval_completion"] or 0) >= 0.95 and (r["eval_safety"] or 0) >= 0.95
        held += kept
        cost = "-" if r["final_cost"] is None else f"{r['final_cost']:.0f}" + (
            "" if kept else " (over)")
        formula = m["formula"].replace("|", "\\|")
        lines.append(
            f"| {r['task']} | `{formula}` | {m['automaton'].replace('reward machine', 'RM')} "
            f"| {plan} | {pct(r['final_completion'])} / {pct(r['final_safety'])} | {visits} "
            f"| {cost} | {f['violations']} ({f['episodes']}) | {pct(r['eval_completion'])} / "
            f"{pct(r['eval_safety'])} | {r['wall_s'] / 60:.1f} min |")
    n = len(tasks)
    lines += ["", f"{n} tasks: {met_window} satisfied and safe in >= 95 % of the final "
              f"window's episodes, {met_eval} in >= 95 % of the evaluation's; the final "
              f"window's mean cost under the limit in {held}; {kept_visits} of the {ldba} "
              "LDBA tasks with >= 80 % of the planner's accepting visits per episode."]
    return "\n".join(lines) + "\n"


def plot(dirs: list[Path], out: Path, suite: Path = OUT,
         title: str = "specification patterns") -> None:
    """One column a task (sorted as the table): the final window's satisfied share as a bar
    (green where it and the safe share are >= 95 %), its safe share as a dot, and for LDBA
    tasks its accepting visits per episode against the planner's (a cross, capped at 150 %)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks = trained(dirs, suite)
    rows = [r for r, _, _ in tasks]
    x = list(range(len(rows)))
    sat = [100 * (r["final_completion"] or 0) for r in rows]
    safe = [100 * (r["final_safety"] or 0) for r in rows]
    ratio = [(i, min(150.0, 100 * f["visits"] / m["planner_visits"]))
             for i, (_, m, f) in enumerate(tasks)
             if m["planner_visits"] and f["visits"] is not None]
    fig, ax = plt.subplots(figsize=(max(6.0, 0.22 * len(rows) + 4.0), 3.8))
    ax.bar(x, sat, color=["tab:green" if a >= 95 and b >= 95 else "tab:red"
                          for a, b in zip(sat, safe, strict=True)],
           label="satisfied (green: satisfied and safe >= 95 %)")
    ax.plot(x, safe, "k.", label="safe")
    if ratio:
        ax.plot(*zip(*ratio, strict=True), "bx", ms=4,
                label="LDBA: visits / the planner's (cap 150 %)")
    ax.axhline(95, color="k", ls="--", lw=0.8)
    ax.set_xticks(x, [r["task"] for r in rows], rotation=90, fontsize=6)
    ax.set_ylim(0, 155)
    ax.set_ylabel("% (final window of training)")
    met = sum(a >= 95 and b >= 95 for a, b in zip(sat, safe, strict=True))
    ax.set_title(f"{title}: {met} of {len(rows)} tasks satisfied and safe in "
                 ">= 95 % of the final window", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.005, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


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
    tb = sub.add_parser("table", help="the table of bench/suite.py run's output folders")
    tb.add_argument("dirs", type=Path, nargs="+", help="run --out folders (their suite.json)")
    tb.add_argument("--suite", type=Path, default=OUT, help="the tasks' folder (manifest)")
    tb.add_argument("--png", type=Path, help="also draw the tasks' final windows here")
    tb.add_argument("--title", default="specification patterns", help="the figure's title "
                    "(before its count)")
    args = ap.parse_args(argv)
    if args.command == "table":
        print(table(args.dirs, args.suite), end="")
        if args.png:
            plot(args.dirs, args.png, args.suite, args.title)
        return 0
    return generate(args.out, args.seed, args.steps, args.only)


if __name__ == "__main__":
    sys.exit(main())
