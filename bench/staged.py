"""What `baseline_algo: staged` gives for a run trained with `baseline_algo: auto` (README, "A
staged baseline"): the default code path (`fspo.trainer.train_baseline`) into a new directory.

    python bench/staged.py RUN OUT [--set KEY=VALUE ...]

Where RUN's pi_B is reward-only (auto's fallback, its try in RUN/baseline-ppo_lag/), that pi_B
is copied to OUT/baseline-ppo/ as the reward-only stage (it was trained by the same config,
only `baseline_algo` differs) and the Lagrangian stage trains from it; where RUN's pi_B is
auto's kept PPO-Lagrangian try, the reward-only stage trains anew (with the run's seed, as
staged would). Then the last 100 episodes of RUN's pi_B and of OUT's stages, and which one
staged keeps. Train the FSPO phase from OUT/baseline/policy.pt with `fspo train TASK
--baseline` (or `bench/suite.py run ... --extra --baseline`).
"""

from __future__ import annotations

import argparse
import csv
import shutil
import sys
from pathlib import Path

import torch
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def last_window(episodes: Path, n: int = 100) -> str:
    with open(episodes, newline="") as fh:
        rows = list(csv.DictReader(fh))[-n:]
    if not rows:
        return "no episodes"
    share = {k: sum(float(r[k]) for r in rows) / len(rows) for k in ("success", "safe", "cost")}
    return (f"last {len(rows)}: complete {share['success']:.0%}, safe {share['safe']:.0%}, "
            f"mean cost {share['cost']:,.0f}, at {int(rows[-1]['global_step']):,} steps")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path, help="a finished fspo train run with baseline_algo auto")
    ap.add_argument("out", type=Path, help="a new directory for the staged baseline")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="settings",
                    help="set a config field, as `fspo train --set` does, for the stages "
                    "trained here (a reward-only stage copied from RUN stays as it was)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    import fspo.runs as runs
    from fspo.config import (BASELINE_LAGRANGIAN, TrainConfig, config_from_record,
                             resolve_cost_limit, settings_of, with_overrides)
    from fspo.trainer import train_baseline

    record = yaml.safe_load((args.run / "config.yaml").read_text())
    # staged as today's default runs it, whatever RUN recorded (a run recorded before these
    # fields reads them back as it trained: RECORDED_BEFORE)
    today = {k: TrainConfig.model_fields[k].default
             for k in ("baseline_keep", *BASELINE_LAGRANGIAN)}
    cfg = resolve_cost_limit(config_from_record(record).replace(baseline_algo="staged",
                                                                **today))
    settings, flags = settings_of(args.settings)
    cfg = with_overrides(cfg, settings, flags)
    before = yaml.safe_load((args.run / "baseline" / "config.yaml").read_text())
    if args.out.exists():
        sys.exit(f"{args.out} exists: name a new directory")
    if before["algo"] == "ppo":  # auto's fallback: the same reward-only stage
        shutil.copytree(args.run / runs.BASELINE_DIR, args.out / runs.PPO_DIR)
    # the copied stage was recorded with baseline_algo auto, perhaps before today's baseline
    # fields, and without the --set fields, which are for the stages trained here
    runs.FREE_ON_RESUME = (*runs.FREE_ON_RESUME, "baseline_algo", *today, *settings)
    train_baseline(cfg, args.out, resume=True, log=lambda s: print(s, flush=True))
    pi_b = last_window(args.run / "baseline" / "episodes.csv")
    print(f"{args.run} pi_B ({before['algo']}): {pi_b}")
    for sub in (runs.PPO_DIR, runs.LAG_DIR, runs.BASELINE_DIR):
        if (args.out / sub).exists():
            algo = yaml.safe_load((args.out / sub / "config.yaml").read_text())["algo"]
            print(f"{args.out / sub} ({algo}): {last_window(args.out / sub / 'episodes.csv')}")


if __name__ == "__main__":
    main()
