"""`fspo plot`: the paper's curves with several runs overlaid (matplotlib, Agg backend).

Fig. 4: return and cost per episode; Fig. 5: mu / nu with return and cost; Fig. 6: the
divergence cost (discounted D per episode) and nu. Episode curves are smoothed with a moving
average over `window` episodes; x is env steps. A run that trained its own baseline
(`RUN/baseline/`) is drawn from the baseline's first step, its FSPO phase shifted by the
baseline's steps (a dotted line marks the switch), so that runs compare at equal env steps;
a staged baseline is drawn stage by stage, its reward-only stage first (`baseline_phases`).
Multipliers are drawn only for the algorithms that use them (PPO-Lagrangian's lambda on the mu
panel).

A sweep directory (or any directory of runs, `fspo sweep --out`) is drawn as one curve per task,
algorithm and setting (fspo.runset's groups): the mean over its seeds with a band from their
minimum to their maximum (issue 12), each seed's smoothed curve taken on a common grid of env
steps up to the shortest seed's end.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fspo.config import VARIANTS
from fspo.runs import LAG_DIR, PPO_DIR, read_csv
from fspo.runset import Group, RunSetError, find_runs, group_runs, is_run
from fspo.runset import load_run as load_run_record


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


def run_algo(run_dir: Path) -> str:
    """The run's algorithm from its config.yaml ("" when unknown)."""
    try:
        cfg = yaml.safe_load((run_dir / "config.yaml").read_text())
    except (OSError, yaml.YAMLError):
        return ""
    return str(cfg.get("algo", "")) if isinstance(cfg, dict) else ""


def baseline_phases(run_dir: Path) -> list[Path]:
    """The run's own pi_B phases in the order they trained: baseline/ alone, or for
    `baseline_algo: staged` its reward-only stage and then its Lagrangian stage (whichever of
    the two is baseline/, the other on record beside it); auto's discarded try is not drawn."""
    base = run_dir / "baseline"
    if not (base / "episodes.csv").exists() or not (base / "updates.csv").exists():
        return []
    try:
        recorded = yaml.safe_load((base / "config.yaml").read_text())
    except (OSError, yaml.YAMLError):
        recorded = None
    if not isinstance(recorded, dict) or recorded.get("baseline_algo") != "staged":
        return [base]
    before, after = run_dir / PPO_DIR, run_dir / LAG_DIR
    phases = [before, base] if recorded.get("algo") == "ppo_lag" else [base, after]
    return [d for d in phases if (d / "episodes.csv").exists() and (d / "updates.csv").exists()]


def with_baseline(run_dir: Path) -> tuple[dict, dict, float | None]:
    """Episodes and updates of a run, preceded by its own baseline's phases (x shifted by the
    steps before each), and the step at which the main phase starts (None without a
    baseline)."""
    phases = baseline_phases(run_dir)
    if not phases:
        ep, up = load_run(run_dir)
        return ep, up, None
    ep_keys = ("return", "cost", "safe", "success", "discounted_div")
    ep_all: dict[str, list[float]] = {}
    up_all: dict[str, list[float]] = {}
    shift = 0.0
    for phase in [*phases, run_dir]:
        ep, up = load_run(phase)
        _append(ep_all, ep, ep_keys, shift)
        _append(up_all, up, ("mu", "nu", "lambda"), shift)
        if phase != run_dir:
            shift += float(up["global_step"][-1]) if up.get("global_step") else 0.0
    return ep_all, up_all, shift


def _append(into: dict[str, list[float]], rows: dict, keys: tuple[str, ...],
            shift: float) -> None:
    # either side may have no rows yet (a short run in which no episode ended); a column one
    # phase lacks is nan there
    before = len(into.get("global_step", []))
    n = len(rows.get("global_step", []))
    for k in keys:
        if k in rows or k in into:
            into.setdefault(k, [np.nan] * before).extend(rows.get(k, [np.nan] * n))
    into.setdefault("global_step", []).extend(x + shift for x in rows.get("global_step", []))


PANELS = (
    "return (raw RM reward)  [Fig. 4]",
    "cost per episode  [Fig. 4]",
    "safety / completion rate (moving)",
    "mu (constraint multiplier; PPO-Lag: lambda)  [Fig. 5]",
    "nu (divergence multiplier)  [Fig. 5, 6b]",
    "divergence cost J^D per episode  [Fig. 6a]",
)


# a panel whose highest curve peaks more than SPREAD times above the median curve's peak is
# drawn on a symmetric log scale, linear up to that median: SPACE's multipliers, solved per
# update, reach the hundreds where FSPO's climb to ~10, and a linear scale flattened the others
SPREAD = 30.0


def scale_for_spread(ax: Any) -> str:
    """Set and return the y scale of a panel: "symlog" where its curves' peaks spread over more
    than SPREAD x their median, else "linear" (vertical marker lines are not curves)."""
    peaks = []
    for line in ax.get_lines():
        x, y = np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)
        if len(y) == 0 or (len(x) == 2 and x[0] == x[1]) or not np.isfinite(y).any():
            continue
        peaks.append(float(np.nanmax(np.abs(y))))
    if len(peaks) >= 2:
        median = float(np.median(peaks))
        if median > 0 and max(peaks) > SPREAD * median:
            ax.set_yscale("symlog", linthresh=median)
            return "symlog"
    return "linear"


def plot_runs(run_dirs: list[Path], out: Path, window: int = 50) -> Path:
    """Runs as lines, sweep directories (any directory that is not a run) as bands."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = [Path(p) for p in run_dirs if is_run(Path(p))]
    try:
        groups = group_runs([load_run_record(p) for p in
                             find_runs([p for p in run_dirs if not is_run(Path(p))])])
    except RunSetError as exc:
        raise PlotError(str(exc)) from None
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    for ax, title in zip(axes.flat, PANELS, strict=True):
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("env steps")
        ax.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
        ax.grid(alpha=0.3)
    for k, run_dir in enumerate(runs):
        draw_run(axes, run_dir, f"C{k % 10}", window)
    for k, group in enumerate(groups, start=len(runs)):
        draw_band(axes, group, f"C{k % 10}", window)
    axes[0, 2].text(0.01, 0.02, "solid: safety, dashed: completion", transform=axes[0, 2].transAxes,
                    fontsize=8)
    for ax in (axes[0, 1], axes[1, 0], axes[1, 1], axes[1, 2]):  # costs and multipliers
        scale_for_spread(ax)
    for ax in (axes[0, 0], axes[1, 0]):
        if ax.get_legend_handles_labels()[1]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def draw_run(axes: np.ndarray, run_dir: Path, color: str, window: int) -> None:
    """One run's curves (its own baseline first, a dotted line at the switch)."""
    ep, up, switch = with_baseline(Path(run_dir))
    variant = VARIANTS.get(run_algo(Path(run_dir)))  # None: unknown, draw everything
    label = run_label(Path(run_dir))
    if switch is not None:
        for ax in axes.flat:
            ax.axvline(switch, color=color, ls=":", lw=1)
    x = np.asarray(ep.get("global_step", []))
    if len(x):
        axes[0, 0].plot(x, smooth(np.asarray(ep["return"]), window), color=color, label=label)
        axes[0, 1].plot(x, smooth(np.asarray(ep["cost"]), window), color=color, label=label)
        axes[0, 2].plot(x, smooth(np.asarray(ep["safe"]), window), color=color, label=label)
        axes[0, 2].plot(x, smooth(np.asarray(ep["success"]), window), color=color, ls="--")
        if variant is None or variant.uses_baseline:  # D(s) exists only against pi_B
            axes[1, 2].plot(x, smooth(np.asarray(ep["discounted_div"]), window),
                            color=color, label=label)
    ux = np.asarray(up.get("global_step", []))
    if len(ux):
        # the multipliers an algorithm uses; before the switch (the baseline) none
        lo = 0 if switch is None else int(np.searchsorted(ux, switch, side="right"))
        if variant is not None and variant.lagrangian and "lambda" in up:
            axes[1, 0].plot(ux[lo:], up["lambda"][lo:], color=color, ls="-.",
                            label=label + " (lambda)")
        elif variant is None or variant.projects_cost:
            axes[1, 0].plot(ux[lo:], up["mu"][lo:], color=color, label=label)
        if variant is None or variant.projects_divergence:
            axes[1, 1].plot(ux[lo:], up["nu"][lo:], color=color, label=label)


def seed_band(curves: list[tuple[np.ndarray, np.ndarray]], start: float = 0.0,
              points: int = 200) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """x, mean, min, max of (x, y) curves taken on a common grid from `start` to the end of the
    shortest one (linear interpolation); empty arrays when a curve is empty."""
    if not curves or any(len(x) == 0 for x, _ in curves):
        empty = np.zeros(0)
        return empty, empty, empty, empty
    end = min(float(x[-1]) for x, _ in curves)
    lo = max(start, max(float(x[0]) for x, _ in curves))
    grid = np.linspace(lo, max(end, lo), points)
    ys = np.stack([np.interp(grid, x, y) for x, y in curves])
    return grid, ys.mean(axis=0), ys.min(axis=0), ys.max(axis=0)


def draw_band(axes: np.ndarray, group: Group, color: str, window: int) -> None:
    """A group's mean over seeds and its [min, max] band, on each panel its algorithm uses."""
    records = [with_baseline(run.path) for run in group.runs]
    variant = VARIANTS.get(group.algo)
    label = " ".join(p for p in (group.task, group.algo, group.setting) if p)
    label += f" ({len(group.runs)} seeds)"

    def band(ax: object, x: np.ndarray, mean: np.ndarray, low: np.ndarray, high: np.ndarray,
             **style: object) -> None:
        if len(x):
            ax.plot(x, mean, color=color, **style)  # type: ignore[attr-defined]
            ax.fill_between(x, low, high, color=color, alpha=0.2, lw=0)  # type: ignore[attr-defined]

    def episodes(key: str) -> tuple[np.ndarray, ...]:
        return seed_band([(np.asarray(ep["global_step"]), smooth(np.asarray(ep[key]), window))
                          for ep, _, _ in records])

    band(axes[0, 0], *episodes("return"), label=label)
    band(axes[0, 1], *episodes("cost"), label=label)
    band(axes[0, 2], *episodes("safe"), label=label)
    band(axes[0, 2], *episodes("success"), ls="--")
    if variant is None or variant.uses_baseline:
        band(axes[1, 2], *episodes("discounted_div"), label=label)
    switch = max((s for _, _, s in records if s is not None), default=0.0)

    def updates(key: str) -> tuple[np.ndarray, ...]:
        return seed_band([(np.asarray(up["global_step"]), np.asarray(up[key]))
                          for _, up, _ in records], start=switch)

    if variant is not None and variant.lagrangian:
        band(axes[1, 0], *updates("lambda"), ls="-.", label=label + " (lambda)")
    elif variant is None or variant.projects_cost:
        band(axes[1, 0], *updates("mu"), label=label)
    if variant is None or variant.projects_divergence:
        band(axes[1, 1], *updates("nu"), label=label)
