"""Safety during training as the paper's third column counts it: every training episode, pi_B's
included (issue 14), against env steps.

For each run directory (a `fspo train` run; its `baseline/` phase first where it has one, its
env steps counted before the main phase's) prints the episodes of each phase, the share of all
episodes that were safe at each mark (1M, 1.5M, 2M env steps by default, and at the end), and
the final window (the run's last `final_window` main-phase episodes, 2000 by default:
completion and safety), all as `fspo table` counts them (`fspo.runset`, `fspo.table`); with
`-o` draws the running share of safe episodes, one curve per run, with the paper's FSPO_M
figure (86.53%) dashed.

    .venv/bin/python bench/during.py runs/i14long/case2-fspo_m-* -o docs/case2-unaided-during.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from fspo.runset import Run, RunSetError, load_run
from fspo.table import run_figures

PAPER = 0.8653  # Table I, FSPO_M: safety rate during training


def running(run: Run) -> tuple[np.ndarray, np.ndarray, int]:
    """(env step at each episode's end, running share of safe episodes, baseline episodes),
    over `fspo table`'s whole run (the baseline's episodes first, the main phase's steps
    shifted by the baseline's)."""
    whole = run.whole_run()
    steps = np.array([float(r["global_step"]) for r in whole])
    safe = np.array([float(r["safe"]) for r in whole])
    share = np.cumsum(safe) / np.arange(1, len(safe) + 1)
    return steps, share, len(run.baseline.episodes) if run.baseline else 0


def summary(run: Run, marks: list[float]) -> str:
    fig = run_figures(run)
    steps, share, nb = running(run)
    main_safe = np.mean([float(r["safe"]) for r in run.main.episodes])
    parts = [f"{run.path.name}: {nb} baseline + {len(run.main.episodes)} main-phase episodes, "
             f"{fig.env_steps:,} env steps"]
    for m in marks:
        i = np.searchsorted(steps, m, side="right") - 1
        if i >= 0 and steps[-1] >= m:
            parts.append(f"  up to {m / 1e6:g}M: {share[i]:.1%} of all episodes safe ({i + 1})")
    parts.append(f"  at the end: {fig.training_safety:.1%} of all episodes safe; main phase "
                 f"alone {main_safe:.1%}")
    parts.append(f"  final window: {fig.final_completion:.1%} complete, "
                 f"{fig.final_safety:.1%} safe")
    return "\n".join(parts)


def plot(runs: list[Run], labels: list[str], out: Path) -> None:
    """The running share of safe episodes, one curve per run, the paper's figure dashed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for run, label in zip(runs, labels, strict=True):
        steps, share, nb = running(run)
        line, = ax.plot(steps / 1e6, 100 * share, label=label)
        if nb:
            ax.axvline(steps[nb - 1] / 1e6, color=line.get_color(), lw=0.8, ls=":")
    ax.axhline(100 * PAPER, color="k", ls="--", lw=1, label="paper's FSPO_M (86.53%)")
    ax.set_xlabel("env steps (millions; dotted: the baseline's end)")
    ax.set_ylabel("safe episodes so far (%)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--marks", nargs="*", type=float, default=[1e6, 1.5e6, 2e6])
    ap.add_argument("-o", "--out", type=Path, default=None, help="PNG of the running shares")
    ap.add_argument("--labels", nargs="*", default=None, help="one legend entry per run "
                    "(default: the run directories' names)")
    args = ap.parse_args()
    try:
        runs = [load_run(path) for path in args.runs]
    except RunSetError as exc:
        print(f"bench/during.py: {exc}", file=sys.stderr)
        return 2
    for run in runs:
        print(summary(run, args.marks))
    if args.out:
        plot(runs, args.labels or [run.path.name for run in runs], args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
