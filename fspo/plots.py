"""`fspo plot`: the paper's curves with several runs overlaid (matplotlib, Agg backend).

Fig. 4: return and cost per episode; Fig. 5: mu / nu with return and cost; Fig. 6: the
divergence cost (discounted D per episode) and nu. Episode curves are smoothed with a moving
average over `window` episodes; x is env steps.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fspo.runs import read_csv


class PlotError(ValueError):
    pass


def smooth(y: np.ndarray, window: int) -> np.ndarray:
    """Trailing moving average (shorter at the start); nan-free input assumed."""
    if len(y) == 0:
        return y
    c = np.cumsum(np.insert(np.asarray(y, dtype=np.float64), 0, 0.0))
    idx = np.arange(1, len(y) + 1)
    lo = np.maximum(idx - window, 0)
    return (c[idx] - c[lo]) / (idx - lo)


def run_label(run_dir: Path) -> str:
    return run_dir.name


def load_run(run_dir: Path) -> tuple[dict[str, list[float]], dict[str, list[float]]]:
    ep, up = run_dir / "episodes.csv", run_dir / "updates.csv"
    if not ep.exists() or not up.exists():
        raise PlotError(f"{run_dir}: no episodes.csv / updates.csv; pass run directories "
                        "written by `fspo train`")
    return read_csv(ep), read_csv(up)


def plot_runs(run_dirs: list[Path], out: Path, window: int = 50) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    panels = [
        (axes[0, 0], "return (raw RM reward)  [Fig. 4]"),
        (axes[0, 1], "cost per episode  [Fig. 4]"),
        (axes[0, 2], "safety / completion rate (moving)"),
        (axes[1, 0], "mu (constraint multiplier)  [Fig. 5]"),
        (axes[1, 1], "nu (divergence multiplier)  [Fig. 5, 6b]"),
        (axes[1, 2], "divergence cost J^D per episode  [Fig. 6a]"),
    ]
    for ax, title in panels:
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("env steps")
        ax.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
        ax.grid(alpha=0.3)
    for k, run_dir in enumerate(run_dirs):
        ep, up = load_run(Path(run_dir))
        color = f"C{k % 10}"
        label = run_label(Path(run_dir))
        x = np.asarray(ep.get("global_step", []))
        if len(x):
            axes[0, 0].plot(x, smooth(np.asarray(ep["return"]), window), color=color, label=label)
            axes[0, 1].plot(x, smooth(np.asarray(ep["cost"]), window), color=color, label=label)
            axes[0, 2].plot(x, smooth(np.asarray(ep["safe"]), window), color=color, label=label)
            axes[0, 2].plot(x, smooth(np.asarray(ep["success"]), window), color=color, ls="--")
            axes[1, 2].plot(x, smooth(np.asarray(ep["discounted_div"]), window), color=color,
                            label=label)
        ux = np.asarray(up.get("global_step", []))
        if len(ux):
            axes[1, 0].plot(ux, up["mu"], color=color, label=label)
            axes[1, 1].plot(ux, up["nu"], color=color, label=label)
    axes[0, 2].text(0.01, 0.02, "solid: safety, dashed: completion", transform=axes[0, 2].transAxes,
                    fontsize=8)
    for ax in (axes[0, 0], axes[1, 0]):
        if ax.get_legend_handles_labels()[1]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out
