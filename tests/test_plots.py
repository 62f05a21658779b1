"""`fspo plot` data handling: a run drawn after its own baseline, x shifted by the baseline's
steps; multipliers only for the algorithms that use them."""

from __future__ import annotations

from pathlib import Path

from fspo.plots import plot_runs, run_algo, with_baseline

EP = "global_step,return,cost,safe,success,discounted_div\n"
UP = "global_step,mu,nu,lambda\n"


def write(d: Path, ep_rows: list[str], up_rows: list[str], algo: str | None = None) -> None:
    d.mkdir(parents=True, exist_ok=True)
    (d / "episodes.csv").write_text(EP + "".join(r + "\n" for r in ep_rows))
    (d / "updates.csv").write_text(UP + "".join(r + "\n" for r in up_rows))
    if algo:
        (d / "config.yaml").write_text(f"algo: {algo}\n")


def test_main_phase_follows_its_baseline(tmp_path: Path) -> None:
    run = tmp_path / "run"
    write(run / "baseline", ["10,-5,9,0,0,0", "20,-4,8,0,1,0"], ["12,1,1,0", "24,1,1,0"], "ppo")
    write(run, ["5,-3,2,1,1,0.5", "10,-2,1,1,1,0.4"], ["6,0.9,0.5,0", "12,0.8,0.4,0"], "fspo_m")
    ep, up, switch = with_baseline(run)
    assert switch == 24.0  # the baseline's last update
    assert ep["global_step"] == [10, 20, 29, 34]
    assert ep["return"] == [-5, -4, -3, -2]
    assert up["global_step"] == [12, 24, 30, 36] and up["mu"] == [1, 1, 0.9, 0.8]
    assert run_algo(run) == "fspo_m" and run_algo(tmp_path) == ""
    # a run without a baseline directory is drawn as it is
    solo = tmp_path / "solo"
    write(solo, ["5,-3,2,1,1,0"], ["6,1,1,0.3"], "ppo_lag")
    ep, up, switch = with_baseline(solo)
    assert switch is None and ep["global_step"] == [5]
    out = plot_runs([run, solo], tmp_path / "f.png")
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_a_baseline_without_episodes_yet(tmp_path: Path) -> None:
    """A short run's baseline may have ended no episode: its CSV has a header only."""
    run = tmp_path / "run"
    write(run / "baseline", [], ["12,1,1,0"], "ppo")
    write(run, ["5,-3,2,1,1,0.5"], ["6,0.9,0.5,0"], "fspo_m")
    ep, _, switch = with_baseline(run)
    assert switch == 12.0 and ep["global_step"] == [17] and ep["return"] == [-3]
    assert plot_runs([run], tmp_path / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_a_panel_whose_curves_spread_over_orders_of_magnitude_goes_symlog() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fspo.plots import SPREAD, scale_for_spread

    fig, (spread, close, alone) = plt.subplots(1, 3)
    for peak in (2.0, 3.0, 2.5 * SPREAD * 2.0):  # the third peaks far above the median (3)
        spread.plot([0, 1, 2], [0, peak, 1])
    spread.axvline(1.0)  # a phase marker: not a curve
    for peak in (2.0, 3.0, 4.0):
        close.plot([0, 1], [0, peak])
    alone.plot([0, 1], [0, 1000.0])
    assert scale_for_spread(spread) == "symlog" and spread.get_yscale() == "symlog"
    assert scale_for_spread(close) == "linear" and close.get_yscale() == "linear"
    assert scale_for_spread(alone) == "linear"  # one curve: nothing to compare
    plt.close(fig)
    # peaks 2, 3, 80: 80 < 30 x 3, linear; counted as a curve of peak 1, the marker would make
    # the median 2.5 and 80 > 30 x 2.5 symlog
    fig, marked = plt.subplots()
    for peak in (2.0, 3.0, 80.0):
        marked.plot([0, 1], [0, peak])
    marked.axvline(0.5)
    assert scale_for_spread(marked) == "linear"
    plt.close(fig)


def _stage(d: Path, steps: tuple[int, int], algo: str, baseline_algo: str) -> None:
    write(d, [f"{steps[0]},-5,9,0,0,0"], [f"{steps[1]},nan,nan,0.5"])
    (d / "config.yaml").write_text(f"algo: {algo}\nbaseline_algo: {baseline_algo}\n")


def test_a_staged_baseline_is_drawn_stage_by_stage(tmp_path: Path) -> None:
    """`baseline_algo: staged`: the reward-only stage (12 steps), then the Lagrangian stage (24),
    then the main phase, each shifted by the steps before it: whichever stage is pi_B. Auto's
    discarded try (baseline-ppo_lag beside a reward-only baseline/) is not drawn."""
    kept_lag = tmp_path / "kept_lag"
    _stage(kept_lag / "baseline-ppo", (10, 12), "ppo", "staged")
    _stage(kept_lag / "baseline", (20, 24), "ppo_lag", "staged")
    kept_ppo = tmp_path / "kept_ppo"
    _stage(kept_ppo / "baseline", (10, 12), "ppo", "staged")
    _stage(kept_ppo / "baseline-ppo_lag", (20, 24), "ppo_lag", "staged")
    for run in (kept_lag, kept_ppo):
        write(run, ["5,-3,2,1,1,0.5"], ["6,0.9,0.5,0"], "fspo_m")
        ep, up, switch = with_baseline(run)
        assert switch == 12 + 24
        assert ep["global_step"] == [10, 12 + 20, 36 + 5]
        assert up["global_step"] == [12, 36, 42] and up["mu"][2] == 0.9
    auto = tmp_path / "auto"
    _stage(auto / "baseline-ppo_lag", (20, 24), "ppo_lag", "auto")
    _stage(auto / "baseline", (10, 12), "ppo", "auto")
    write(auto, ["5,-3,2,1,1,0.5"], ["6,0.9,0.5,0"], "fspo_m")
    ep, _, switch = with_baseline(auto)
    assert switch == 12 and ep["global_step"] == [10, 17]
