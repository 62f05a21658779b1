"""Safety during training as the paper's third column counts it: every training episode, pi_B's
included (issue 14), against env steps.

For each run directory (a `fspo train` run; its `baseline/` phase first where it has one, its
env steps counted before the main phase's) prints the episodes of each phase, the share of all
episodes that were safe at each mark (1M, 1.5M, 2M env steps by default, and at the end), and
the final window (the last 2000 main-phase episodes: completion and safety); with `-o` draws
the running share of safe episodes, one curve per run, with the paper's FSPO_M figure (86.53%)
dashed.

    .venv/bin/python bench/during.py runs/i14long/case2-fspo_m-* -o docs/case2-unaided-during.png
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from fspo.runs import read_csv

PAPER = 0.8653  # Table I, FSPO_M: safety rate during training
FINAL_WINDOW = 2000


def phases(run: Path) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """(baseline, main) episode columns; the baseline's empty where the run has none."""
    main = {k: np.asarray(v, dtype=float) for k, v in read_csv(run / "episodes.csv").items()}
    base_csv = run / "baseline" / "episodes.csv"
    base = ({k: np.asarray(v, dtype=float) for k, v in read_csv(base_csv).items()}
            if base_csv.exists() else {k: np.zeros(0) for k in main})
    return base, main


def running(run: Path) -> tuple[np.ndarray, np.ndarray, int]:
    """(env step at each episode's end, running share of safe episodes, baseline episodes)."""
    base, main = phases(run)
    offset = base["global_step"][-1] if len(base["global_step"]) else 0.0
    steps = np.concatenate([base["global_step"], main["global_step"] + offset])
    safe = np.concatenate([base["safe"], main["safe"]])
    return steps, np.cumsum(safe) / np.arange(1, len(safe) + 1), len(base["safe"])


def summary(run: Path, marks: list[float]) -> str:
    _, main = phases(run)
    steps, share, nb = running(run)
    w = slice(-FINAL_WINDOW, None)
    parts = [f"{run.name}: {nb} baseline + {len(main['safe'])} main-phase episodes, "
             f"{steps[-1]:,.0f} env steps"]
    for m in marks:
        i = np.searchsorted(steps, m, side="right") - 1
        if i >= 0 and steps[-1] >= m:
            parts.append(f"  up to {m / 1e6:g}M: {share[i]:.1%} of all episodes safe ({i + 1})")
    parts.append(f"  at the end: {share[-1]:.1%} of all episodes safe; main phase alone "
                 f"{main['safe'].mean():.1%}")
    parts.append(f"  final window: {main['success'][w].mean():.1%} complete, "
                 f"{main['safe'][w].mean():.1%} safe")
    return "\n".join(parts)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--marks", nargs="*", type=float, default=[1e6, 1.5e6, 2e6])
    ap.add_argument("-o", "--out", type=Path, default=None, help="PNG of the running shares")
    ap.add_argument("--labels", nargs="*", default=None, help="one legend entry per run "
                    "(default: the run directories' names)")
    args = ap.parse_args()
    runs = [r for r in args.runs if (r / "episodes.csv").exists()]
    if not runs:
        print("bench/during.py: no run directory with an episodes.csv among the arguments",
              file=sys.stderr)
        return 2
    for run in runs:
        print(summary(run, args.marks))
    if args.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 4))
        labels = args.labels if args.labels else [run.name for run in runs]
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
        fig.savefig(args.out, dpi=110)
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
