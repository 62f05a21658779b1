"""How often training episodes end in a failure (a violation: the rejecting sink of an LDBA, a
reward machine's violated state), over a run's env steps, for runs drawn side by side.

    .venv/bin/python bench/sink_entries.py OLD_RUN NEW_RUN --labels zero kept \
        --title "rnd-041-r" -o docs/failure-potential-sinks.png

Each run directory's phases are read in the order they trained (pi_B's stages, `baseline/`,
`baseline-ppo/`, `baseline-ppo_lag/`, by when their episodes.csv was last written: which stage
became `baseline/` depends on `baseline_algo` and on the Lagrangian stage's outcome; then the
run's own `episodes.csv`), their env steps laid end to end, and the share of the last
`--window` episodes that ended by violation is drawn against them; a dotted line marks where
each later phase starts. It prints, per run and phase, the episodes and how many violated.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

STAGES = ("baseline", "baseline-ppo", "baseline-ppo_lag")  # fspo.runs' names of pi_B's stages
Phases = list[tuple[str, list[tuple[int, bool]]]]  # (phase, [(env step, violated)])


def phases(run: Path) -> Phases:
    """(phase name, [(env step from the run's start, violated)]) for each phase the run has."""
    stages = sorted((p for p in (run / s / "episodes.csv" for s in STAGES) if p.exists()),
                    key=lambda p: p.stat().st_mtime)
    out: Phases = []
    offset = 0
    for path in [*stages, run / "episodes.csv"]:
        with path.open(newline="", encoding="utf-8") as f:
            rows = [(int(r["global_step"]), r["violation"] == "1") for r in csv.DictReader(f)]
        name = path.parent.name if path.parent != run else "fspo"
        out.append((name, [(offset + s, v) for s, v in rows]))
        offset += max((s for s, _ in rows), default=0)
    return out


def rolling_share(flags: list[bool], window: int) -> list[float]:
    """The share of True among the last `window` flags (all, while fewer), at each flag."""
    out, total = [], 0
    for i, flag in enumerate(flags):
        total += flag
        if i >= window:
            total -= flags[i - window]
        out.append(total / min(i + 1, window))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", type=Path, nargs="+", help="run directories of `fspo train`")
    ap.add_argument("--labels", nargs="+", help="one legend label per run (default: its name)")
    ap.add_argument("--window", type=int, default=50, help="episodes per share (default 50)")
    ap.add_argument("--title", default="", help="the figure's title")
    ap.add_argument("-o", "--out", type=Path, help="write the figure here (PNG)")
    args = ap.parse_args(argv)
    labels = args.labels or [r.name for r in args.runs]
    if len(labels) != len(args.runs):
        ap.error(f"{len(labels)} labels for {len(args.runs)} runs")
    read = []
    for run, label in zip(args.runs, labels, strict=True):
        if not (run / "episodes.csv").exists():
            ap.error(f"{run}: no episodes.csv (not a run directory of fspo train)")
        ph = phases(run)
        for name, rows in ph:
            print(f"{label}: {name}: {len(rows)} episodes, {sum(v for _, v in rows)} violated")
        read.append((label, ph))
    if args.out:
        draw(read, args.window, args.title, args.out)
        print(f"wrote {args.out}")
    return 0


def draw(read: list[tuple[str, Phases]], window: int, title: str, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 3.6))
    for i, (label, ph) in enumerate(read):
        rows = [r for _, rs in ph for r in rs]
        ax.plot([s for s, _ in rows], rolling_share([v for _, v in rows], window),
                label=label, color=f"C{i}")
        for _, rs in ph[1:]:
            if rs:
                ax.axvline(rs[0][0], color=f"C{i}", linestyle=":", linewidth=1)
    ax.set_xlabel("env steps (pi_B's stages, then FSPO after the dotted line)")
    ax.set_ylabel(f"share ending in violation\n(last {window} episodes)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
