"""Benchmark of the learner (issue 4): FSPO_M and PPO-Lagrangian on tasks/case2.yaml.

For each algorithm and seed it runs `fspo train` as a subprocess and reports: env steps/s end to
end (all env steps, baseline included, over wall time), wall time, env steps until the moving
completion rate (over `--window` episodes) first reaches 90%, final safety and completion rates
(last 2000 training episodes, as the paper), and peak memory (RSS of the process tree, sampled).

Targets on the 2-core machine: >= 1,500 env steps/s with 2 env workers; FSPO_M final safety
>= 95% and completion >= 95% in each of 3 seeds within 1M env steps and 30 minutes per seed
(baseline included); peak memory < 3 GB. The full protocol takes hours:

    .venv/bin/python bench/train.py                       # 2 algos x 3 seeds, 1M steps each
    .venv/bin/python bench/train.py --algos fspo_m --seeds 0 --steps 300000 --baseline-steps 300000
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import time
from pathlib import Path

from child import child_process

from fspo.config import VARIANTS

ROOT = Path(__file__).resolve().parents[1]


def tree_rss(pid: int) -> int:
    """Resident memory in bytes of `pid` and all its descendants (from /proc)."""
    children: dict[int, list[int]] = {}
    rss: dict[int, int] = {}
    page = os.sysconf("SC_PAGE_SIZE")
    for proc_dir in Path("/proc").iterdir():
        if not proc_dir.name.isdigit():
            continue
        try:
            stat = (proc_dir / "stat").read_text()
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            pages = int((proc_dir / "statm").read_text().split()[1])
        except (OSError, ValueError, IndexError):
            continue
        children.setdefault(ppid, []).append(int(proc_dir.name))
        rss[int(proc_dir.name)] = pages * page
    total, todo = 0, [pid]
    while todo:
        next_pid = todo.pop()
        total += rss.get(next_pid, 0)
        todo.extend(children.get(next_pid, []))
    return total


def read_rows(path: Path) -> list[dict[str, str]]:
    if not path.exists():
        return []
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def steps_to_rate(episodes: list[dict[str, str]], key: str, rate: float, window: int,
                  offset: int) -> int | None:
    vals = [float(row[key]) for row in episodes]
    for i in range(window, len(vals) + 1):
        if sum(vals[i - window:i]) / window >= rate:
            return offset + int(float(episodes[i - 1]["global_step"]))
    return None


def mean_of(rows: list[dict[str, str]], key: str) -> float:
    """The mean of a column (0 without rows)."""
    return sum(float(row[key]) for row in rows) / max(len(rows), 1)


def run_one(task: str, algo: str, seed: int, steps: int, baseline_steps: int, envs: int | None,
            out: Path, window: int, baseline: Path | None = None, vector: str = "auto",
            extra: str = "") -> dict:
    """One `fspo train` run in a subprocess, and its figures (or the error) as one row."""
    config_path = out.with_suffix(".yaml")
    config_path.parent.mkdir(parents=True, exist_ok=True)
    # Table I's protocol is a fixed budget: no extension past it (fspo.budget) unless asked,
    # and a reward-only PPO pi_B (the runs measured before baseline_algo "auto") unless asked
    fixed = "" if "extend_factor" in extra else "extend_factor: 1\n"
    fixed += "" if "baseline_algo" in extra else "baseline_algo: ppo\n"
    config_path.write_text(f"baseline_steps: {baseline_steps}\n{fixed}{extra}")
    # a finished baseline run to reuse (FSPO only: the others train without one)
    reused = baseline if VARIANTS[algo].uses_baseline else None
    cmd = [sys.executable, "-m", "cli.main", "train", task, "--algo", algo, "--seed", str(seed),
           "--steps", str(steps), "--out", str(out), "--config", str(config_path),
           "--vector", vector]
    if envs is not None:
        cmd += ["--envs", str(envs)]
    if reused is not None:
        cmd += ["--baseline", str(reused / "policy.pt")]
    log_path = out.with_suffix(".log")
    returncode, wall, peak = run_watched(cmd, log_path)
    if returncode != 0:
        return {"algo": algo, "seed": seed, "error": f"exit {returncode}, see {log_path}"}
    base_dir = out / "baseline"
    if reused is not None:
        # a reused baseline run: its steps and training time count toward this run's budget
        base_dir = reused
        wall += float(read_rows(reused / "updates.csv")[-1]["time"])
    return {"algo": algo, "seed": seed, **figures(out, base_dir, steps, wall, peak, window)}


def run_watched(cmd: list[str], log_path: Path) -> tuple[int, float, int]:
    """Run `cmd` from the repository root, its output to `log_path`: exit status, wall time in
    seconds, peak memory of its process tree in bytes (sampled every 0.5 s)."""
    t0 = time.perf_counter()
    with open(log_path, "w") as log, child_process(cmd, log) as proc:
        peak = 0
        while proc.poll() is None:
            peak = max(peak, tree_rss(proc.pid))
            time.sleep(0.5)
        wall = time.perf_counter() - t0
    return proc.returncode, wall, peak


def figures(out: Path, base_dir: Path, steps: int, wall: float, peak: int,
            window: int) -> dict:
    """The benchmark's figures of a finished run in `out` with its baseline in `base_dir`."""
    base = read_rows(base_dir / "episodes.csv")
    main = read_rows(out / "episodes.csv")
    base_updates = read_rows(base_dir / "updates.csv")
    base_steps = int(float(base_updates[-1]["global_step"])) if base_updates else 0
    total_steps = base_steps + steps
    last = main[-2000:]
    updates = read_rows(out / "updates.csv")
    main_time = float(updates[-1]["time"]) if updates else float("nan")
    # over the whole run: baseline episodes first, then the main phase's (shifted)
    whole_run = base + [{**row, "global_step": str(float(row["global_step"]) + base_steps)}
                        for row in main]
    return {
        "env_steps": total_steps, "wall_s": round(wall, 1),
        "sps_end_to_end": round(total_steps / wall, 1),
        "sps_main_phase": round(steps / main_time, 1) if updates else None,
        "steps_to_90pct_completion": steps_to_rate(whole_run, "success", 0.9, window, 0),
        "final_safety_rate": mean_of(last, "safe"),
        "final_completion_rate": mean_of(last, "success"),
        "training_safety_rate": mean_of(main, "safe"),
        "baseline_completion_rate_last": mean_of(base[-500:], "success") if base else None,
        "baseline_safety_rate_last": mean_of(base[-500:], "safe") if base else None,
        "final_mean_cost": mean_of(last, "cost"),
        "peak_rss_mb": round(peak / 2**20, 1),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", default="tasks/case2.yaml")
    ap.add_argument("--algos", nargs="+", default=["fspo_m", "ppo_lag"])
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    ap.add_argument("--steps", type=int, default=700_000, help="main-phase env steps")
    ap.add_argument("--baseline-steps", type=int, default=300_000,
                    help="baseline env steps (FSPO only; counted in the 1M budget)")
    ap.add_argument("--envs", type=int, default=None, help="envs (default: the config's)")
    ap.add_argument("--vector", choices=["auto", "async", "sync"], default="auto",
                    help="sync: all envs in the trainer process (one core; to run two seeds "
                         "side by side on two cores)")
    ap.add_argument("--window", type=int, default=100, help="episodes of the moving rates")
    ap.add_argument("--out", default="runs/bench")
    ap.add_argument("--json", default=None, help="write the results here as JSON")
    ap.add_argument("--config", type=Path, default=None,
                    help="more TrainConfig fields (YAML) for every run")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="reuse this finished baseline run dir for FSPO (its steps and time count)")
    args = ap.parse_args()
    results = []
    for algo in args.algos:
        for seed in args.seeds:
            out = Path(args.out) / f"{Path(args.task).stem}-{algo}-{seed}-{time.strftime('%H%M%S')}"
            steps = args.steps if VARIANTS[algo].uses_baseline else args.steps + args.baseline_steps
            row = run_one(args.task, algo, seed, steps, args.baseline_steps, args.envs, out,
                          args.window, args.baseline, args.vector,
                          args.config.read_text() if args.config else "")
            results.append(row)
            print(json.dumps(row), flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
