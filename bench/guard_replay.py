"""Would the ratchet's guard (`anchor_guard`, fspo.anchor) have fired in a finished run?

Replays the run's main-phase episodes through `fspo.anchor.AnchorRatchet` itself, one update's
ended episodes at a time (an episode belongs to the update whose rollout it ended in:
ceil(global_step / (num_steps x num_envs))), with the run's window, tolerance, h_C and cost
measure, and reports the first update at which the guard would roll pi_k back. The ratchet's
decisions depend on the episodes alone, so up to that update a guarded run with the same seed
is this run: "never" means the guard leaves the run unchanged, and the update it names is
where the two runs part (README, issue 9).

    .venv/bin/python bench/guard_replay.py runs/i9/reach_avoid-? --guard 0.2
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from fspo.anchor import AnchorRatchet
from fspo.runset import Run, RunSetError, load_run


def first_rollback(run: Run, guard: float) -> tuple[int, int] | None:
    """(update, env step of its last ended episode) at which the guard would first fire, or
    None when it never would. A run without the ratchet raises ValueError."""
    cfg = run.config
    if cfg.get("anchor") != "ratchet" or cfg.get("h_c") is None:
        raise ValueError(f"{run.path}: not a ratchet run (anchor {cfg.get('anchor')!r})")
    key = "cost" if cfg.get("cost_measure", "episode") == "episode" else "discounted_cost"
    ratchet = AnchorRatchet(int(cfg["anchor_window"]), float(cfg["anchor_tolerance"]),
                            float(cfg["h_c"]), key, guard)
    rollout = int(cfg["num_steps"]) * int(cfg["num_envs"])
    updates: dict[int, list[dict]] = {}
    for row in run.main.episodes:
        updates.setdefault(math.ceil(int(row["global_step"]) / rollout), []).append(row)
    for update in sorted(updates):
        if not ratchet.offer(updates[update]) and ratchet.lost():
            return update, int(updates[update][-1]["global_step"])
    return None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="fspo train run directories")
    ap.add_argument("--guard", type=float, default=0.2, help="anchor_guard to replay (0.2)")
    args = ap.parse_args(argv)
    for path in args.runs:
        try:
            fired = first_rollback(load_run(path), args.guard)
        except (RunSetError, ValueError, KeyError) as exc:
            print(f"{path}: skipped ({exc})", file=sys.stderr)
            continue
        verdict = ("never fires: the guarded run is this run" if fired is None else
                   f"fires at update {fired[0]} (env step {fired[1]:,}): the runs part there")
        print(f"{path.name}: {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
