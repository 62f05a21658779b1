"""The generated benchmark suite (issue 10): tasks nobody tuned, and the default `fspo train`.

    python bench/suite.py generate                  # (re)write bench/suite/ from the seeds
    python bench/suite.py run --split holdout --limit 4 --vector sync
    python bench/suite.py run --suite bench/suite-patterns --split all --shuffle 0 --shard 0/2
    python bench/suite.py table runs/a/suite.json runs/b/suite.json --suite bench/suite-fresh \
        bench/suite-fresh2 --png tasks.png     # several runs' tasks in one table and figure

`generate` draws each entry of `fspo.arena.generate.suite()` (24 tasks, half "tune", half
"holdout", in the file names and in `manifest.yaml`), keeps the first draw of its seed that
passes `fspo check` with d_safe, max_steps and cost.limit set from the check's cheapest route,
and writes the draws it rejected under `rejected/` (with the verdict that rejected them, so
`fspo check` reruns each). `run` trains the default `fspo train` on each selected task, one at
a time, evaluates the policy (`fspo eval`, deterministic), and writes the issue's table
(Markdown and JSON): per task completion and safety over the final training window (the last
2000 episodes of the main phase, as the paper) and in evaluation, safety during training (all
main-phase episodes), wall time, whether the limit was met, and the summary line.
"""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import time
from pathlib import Path

import yaml
from child import child_process

ROOT = Path(__file__).resolve().parents[1]
SUITE_DIR = ROOT / "bench" / "suite"
TARGET = 0.95  # completion and safety in evaluation (issue 10)
TRAIN_SAFETY = 0.85  # safety over the final training window
BUDGET_S = 15 * 60  # per task


def generate(out: Path, seed: int | None = None, split: str | None = None,
             factor: float | None = None, slack: float | None = None) -> int:
    """`factor` / `slack` of the limit rule: None, fspo.arena.generate.LIMIT_RULE's."""
    from fspo.arena.generate import LIMIT_RULE, SUITE_SEED, generate_entry, suite

    limit = (LIMIT_RULE[0] if factor is None else factor, LIMIT_RULE[1] if slack is None else slack)
    out.mkdir(parents=True, exist_ok=True)
    (out / "rejected").mkdir(exist_ok=True)
    manifest = []
    for entry in suite(SUITE_SEED if seed is None else seed, split):
        t0 = time.perf_counter()
        g = generate_entry(entry, limit)
        (out / f"{entry.name}.yaml").write_text(g.text)
        r = g.check.rollout
        spec = g.check.spec
        manifest.append({
            "file": f"{entry.name}.yaml", "split": entry.split, "template": entry.template,
            "seed": entry.seed, "attempt": g.attempt, "formula": spec.task.formula,
            "d_safe": spec.cost.d_safe, "limit": spec.cost.limit,
            **({} if limit == LIMIT_RULE
               else {"limit_rule": {"factor": limit[0], "slack": limit[1]}}),
            "max_steps": spec.episode.max_steps, "planner_steps": r.steps,
            "planner_cost": round(r.cost, 1), "planner_visits": r.visits,
            "rejected": [{"attempt": x.attempt, "reason": x.reason, "proven": x.proven}
                         for x in g.rejected]})
        for x in g.rejected:
            _write_rejected(out / "rejected", entry.name, x)
        print(f"{entry.name}: attempt {g.attempt}, {len(g.rejected)} rejected, "
              f"{g.check.verdict} ({time.perf_counter() - t0:.1f} s)", flush=True)
    (out / "manifest.yaml").write_text(
        "# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws\n"
        + yaml.safe_dump(manifest, sort_keys=False, width=100))
    return 0


def _write_rejected(folder: Path, name: str, x) -> None:
    """A rejected draw as a task file anyone can `fspo check` (invalid draws are not kept)."""
    if x.reason.startswith(("invalid", "warns")):
        return
    from fspo.arena.generate import dump

    header = (f"# rejected draw of {name} (seed {x.seed}, attempt {x.attempt}): {x.reason}\n"
              f"# proven infeasible on the grid: {x.proven}\n")
    (folder / f"{name}-attempt{x.attempt}.yaml").write_text(header + dump(x.task))


def read_rows(path: Path) -> list[dict[str, str]]:
    if not path.exists():
        return []
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def mean_of(rows: list[dict[str, str]], key: str) -> float | None:
    return sum(float(r[key]) for r in rows) / len(rows) if rows else None


def train_one(task: Path, out: Path, vector: str, budget_s: float, extra: list[str]) -> dict:
    """The default `fspo train` on one task in a subprocess (killed at `budget_s`), then
    `fspo eval` of its policy; the row of the table."""
    from fspo.runs import constraint_record

    cmd = [sys.executable, "-m", "cli.main", "train", str(task), "--out", str(out),
           "--vector", vector, *extra]
    out.parent.mkdir(parents=True, exist_ok=True)
    log = out.with_suffix(".log")
    t0 = time.perf_counter()
    with open(log, "w") as fh, child_process(cmd, fh) as proc:
        try:
            proc.wait(timeout=budget_s)
            timed_out = False
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            timed_out = True
    wall = time.perf_counter() - t0
    row: dict = {"task": task.stem, "wall_s": round(wall, 1), "timed_out": timed_out,
                 "exit": proc.returncode}
    text = log.read_text()
    row["check_warning"] = "warning: fspo check" in text
    main = read_rows(out / "episodes.csv")
    last = main[-2000:]
    row.update({"final_completion": mean_of(last, "success"), "final_safety": mean_of(last, "safe"),
                "final_cost": mean_of(last, "cost"), "training_safety": mean_of(main, "safe"),
                "episodes": len(main)})
    record = constraint_record(out)
    if record is not None:
        met, updates, h_c, last_j = record
        row.update({"h_c": h_c, "updates_met": met, "updates": updates, "last_J_C": last_j})
    row.update(_evaluate(out))
    return row


def _evaluate(out: Path, episodes: int = 50) -> dict:
    from fspo.evaluate import evaluate_run

    target = out / "policy.pt" if (out / "policy.pt").exists() else out / "checkpoint.pt"
    if not target.exists():
        return {"eval_completion": None, "eval_safety": None, "eval_cost": None}
    try:
        res = evaluate_run(target, episodes, 0)
    except Exception as exc:  # one task's failed evaluation is its row's, not the suite's end
        error = f"{type(exc).__name__}: {exc}"
        print(f"{out.name}: fspo eval failed: {error}", file=sys.stderr, flush=True)
        return {"eval_completion": None, "eval_safety": None, "eval_cost": None,
                "eval_error": error}
    return {"eval_completion": res.completion_rate, "eval_safety": res.safety_rate,
            "eval_cost": res.mean_cost, "eval_episodes": res.episodes,
            "evaluated": target.name}


def table(rows: list[dict], manifest: dict[str, dict]) -> str:
    """The issue's table and its summary lines (Markdown)."""
    def pct(v: float | None) -> str:
        return "-" if v is None else f"{100 * v:.0f} %"

    lines = ["| task | final: complete | safe | eval: complete | safe | safe in training "
             "| h_C | final / eval mean cost | limit met | J^C <= h_C (updates) | wall |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        m = manifest.get(r["task"], {})
        limit = m.get("limit")
        met = (f"{r['updates_met']} / {r['updates']}" if "updates" in r else "-")
        wall = f"{r['wall_s'] / 60:.1f} min" + (" (killed)" if r["timed_out"] else "")
        # the limit met: the mean episode cost of the final window (what h_C bounds) under it
        kept = ("-" if limit is None or r["final_cost"] is None
                else "yes" if r["final_cost"] <= limit else "no")
        lines.append(
            f"| {r['task']} | {pct(r['final_completion'])} | {pct(r['final_safety'])} | "
            f"{pct(r['eval_completion'])} | {pct(r['eval_safety'])} | "
            f"{pct(r['training_safety'])} | {limit if limit is not None else '-'} | "
            f"{_num(r['final_cost'])} / {_num(r['eval_cost'])} | {kept} | {met} | {wall} |")
    n = len(rows)
    good = [r for r in rows if meets_eval(r)]
    target = [r for r in rows if meets(r)]
    kept = [r for r in rows if r["final_cost"] is not None
            and r["final_cost"] <= manifest.get(r["task"], {}).get("limit", -1)]
    lines += ["", f"{len(good)} of {n} tasks ({100 * len(good) / max(n, 1):.0f} %) reach >= 95 % "
              "completion and >= 95 % safety in evaluation; "
              f"{len(target)} of {n} ({100 * len(target) / max(n, 1):.0f} %) also >= 85 % safety "
              "over the final training window within 15 minutes (the issue's target: 90 %); "
              f"the limit held (final-window mean cost <= h_C) on {len(kept)} of {n}."]
    return "\n".join(lines) + "\n"


def meets_eval(r: dict) -> bool:
    """>= 95% completion and >= 95% safety in evaluation."""
    return (r["eval_completion"] or 0) >= TARGET and (r["eval_safety"] or 0) >= TARGET


def meets(r: dict) -> bool:
    """The issue's criteria: meets_eval, >= 85% safe over the final window, within budget."""
    return (meets_eval(r) and (r["final_safety"] or 0) >= TRAIN_SAFETY
            and r["wall_s"] <= BUDGET_S and not r["timed_out"])


def plot(rows: list[dict], out: Path) -> None:
    """One bar a task: its final window's safety, green where it meets the issue's criteria,
    red where not; a dot at its final completion, the 85% bar dashed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(max(6.0, 0.26 * len(rows) + 4.0), 3.6))
    x = list(range(len(rows)))
    safety = [100 * (r["final_safety"] or 0) for r in rows]
    ax.bar(x, safety, color=["tab:green" if meets(r) else "tab:red" for r in rows],
           label="final window: safe (green: meets the criteria)")
    ax.plot(x, [100 * (r["final_completion"] or 0) for r in rows], "k.",
            label="final window: complete")
    ax.axhline(100 * TRAIN_SAFETY, color="k", ls="--", lw=0.8, label="85% safe")
    ax.set_xticks(x, [r["task"] for r in rows], rotation=90, fontsize=7)
    ax.set_ylim(0, 105)
    ax.set_ylabel("% of episodes")
    ax.set_title(f"{sum(meets(r) for r in rows)} of {len(rows)} tasks meet the criteria")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.005, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def _num(v: float | None) -> str:
    return "-" if v is None else f"{v:.0f}"


def _manifest(folder: Path = SUITE_DIR) -> dict[str, dict]:
    return {Path(m["file"]).stem: m for m in
            yaml.safe_load((folder / "manifest.yaml").read_text())}


def selected(manifest: dict[str, dict], split: str, tasks: list[str], limit: int,
             shuffle: int | None = None, shard: str = "0/1") -> list[str]:
    """The tasks `run` trains, in its order: those of `split` ("all": every one) whose name
    has one of `tasks` (none: any), in the manifest's order or, with `shuffle`, in a random
    order drawn from that seed (so a run cut short has trained a random sample); the shard
    "I/N" keeps every N-th from the I-th (two runs at once: 0/2 and 1/2); at most `limit`."""
    import random

    names = [n for n in manifest if (split in ("all", manifest[n]["split"]))]
    if tasks:
        names = [n for n in names if any(t in n for t in tasks)]
    if shuffle is not None:
        random.Random(shuffle).shuffle(names)
    i, n = (int(v) for v in shard.split("/"))
    names = names[i::n]
    return names[:limit] if limit else names


def run(args: argparse.Namespace) -> int:
    manifest = _manifest(args.suite)
    names = selected(manifest, args.split, args.tasks, args.limit, args.shuffle, args.shard)
    out = Path(args.out)
    rows = []
    if args.resume and (out / "suite.json").exists():  # the rows of the tasks already trained
        rows = json.loads((out / "suite.json").read_text())
        done = {r["task"] for r in rows}
        print(f"resume: {len(done & set(names))} of {len(names)} tasks already in "
              f"{out / 'suite.json'}", flush=True)
        names = [n for n in names if n not in done]
    for name in names:
        stamp = time.strftime("%Y%m%d-%H%M%S")
        row = train_one(args.suite / f"{name}.yaml", out / f"{name}-{stamp}", args.vector,
                        args.budget, args.extra)
        rows.append(row)
        print(json.dumps(row), flush=True)
        (out / "suite.json").write_text(json.dumps(rows, indent=2))
        (out / "suite.md").write_text(table(rows, manifest))
    print(table(rows, manifest))
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="(re)write bench/suite/ from the seeds")
    gen.add_argument("--out", type=Path, default=SUITE_DIR)
    gen.add_argument("--seed", type=int, default=None, help="first seed of the draws (default "
                     "the suite's, fspo.arena.generate.SUITE_SEED): another seed is a fresh draw")
    gen.add_argument("--split", default=None, help="one split name for every task of the draw "
                     "(default: tune / holdout alternately)")
    gen.add_argument("--limit-factor", type=float, help="cost.limit = max(F x the cheapest "
                     "route's cost, that + slack) (default the issue's 1.5: LIMIT_RULE)")
    gen.add_argument("--limit-slack", type=float, help="see --limit-factor (default 50)")
    tr = sub.add_parser("run", help="train the default fspo train on the suite's tasks")
    tr.add_argument("--suite", type=Path, default=SUITE_DIR, help="the suite's folder (its "
                    "manifest.yaml), default bench/suite")
    tr.add_argument("--split", default="holdout", help="tune, holdout, all, or a fresh "
                    "draw's split name")
    tr.add_argument("--tasks", nargs="*", default=[], help="only tasks whose name has one of these")
    tr.add_argument("--limit", type=int, default=0, help="at most this many tasks (0: all)")
    tr.add_argument("--shuffle", type=int, default=None, metavar="SEED", help="train the tasks "
                    "in a random order drawn from SEED (default: the manifest's order)")
    tr.add_argument("--shard", default="0/1", metavar="I/N", help="every N-th task from the "
                    "I-th of that order (two runs at once: 0/2 and 1/2)")
    tr.add_argument("--vector", choices=["auto", "async", "sync"], default="auto")
    tr.add_argument("--budget", type=float, default=BUDGET_S,
                    help="seconds per training before it is killed (the issue's 15 minutes)")
    tr.add_argument("--out", default="runs/suite")
    tr.add_argument("--resume", action="store_true", help="keep the rows of OUT/suite.json and "
                    "train only the tasks it lacks (a suite run that was stopped)")
    tr.add_argument("--extra", nargs=argparse.REMAINDER, default=[],
                    help="more `fspo train` arguments for every run (last on the line)")
    tb = sub.add_parser("table", help="write the table again from a run's suite.json")
    tb.add_argument("json", type=Path, nargs="+", help="suite.json files of `run` (several: "
                    "one table of all their tasks, e.g. a suite run in two halves at once)")
    tb.add_argument("--suite", type=Path, nargs="+", default=[SUITE_DIR],
                    help="the suites' folders (their manifests, for the limits)")
    tb.add_argument("--png", type=Path, help="also draw the tasks' final-window figures here")
    args = ap.parse_args(argv)
    if args.command == "table":
        rows = sorted((row for path in args.json for row in json.loads(path.read_text())),
                      key=lambda r: r["task"])
        manifest: dict[str, dict] = {}
        for path in args.suite:
            manifest.update(_manifest(path))
        print(table(rows, manifest))
        if args.png:
            plot(rows, args.png)
        return 0
    if args.command == "generate":
        return generate(args.out, args.seed, args.split, args.limit_factor, args.limit_slack)
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
