"""`fspo sweep`: the trials of a sweep file as Ray Tune trials (issue 12).

Ray schedules, the run directories remember. Each trial calls `fspo.trainer.train` in its Ray
worker process and writes an ordinary run directory under the sweep's (`fspo eval`, `fspo plot`
and `fspo table` read it as any run), so the sweep's state is its run directories:
- a trial is finished when its `policy.pt` exists and holds the budget's steps; `--resume` keeps
  those and hands every other trial to Ray again, where `train(..., resume=True)` continues it
  from its last checkpoint (bitwise as if never stopped, tests/test_checkpoint.py);
- a trial's error goes to its `error.txt` and the sweep's `summary.csv`; Ray Tune carries on with
  the others (`max_failures=0`: a trial that failed is not retried within the sweep, --resume
  retries it).
Tune's own restore (`Tuner.restore`) is not used: it replays Tune's experiment snapshot, which
is written on a timer (a kill can lose the last trials' ends), keeps the concurrency and the
resources of the first start, and would restart an interrupted function trial from a Tune
checkpoint that we would have to copy out of the run directory; the run directory's own
checkpoint already is the exact state.

Cores: one torch thread per trial; a trial asks Ray for 1 CPU with `vector: sync` (the sweep's
default: every env in the trial's process) and 1 + workers with `vector: async`, so that Ray
never runs more env processes than there are cores. Without `address` Ray starts in this
process on this machine and is shut down at the end (no daemon left behind); with one, the
trials run on that Ray cluster, which must see the same files (`--out` and the task files on a
shared filesystem, fspo installed on every node).
"""

from __future__ import annotations

import csv
import io
import logging
import os
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fspo.runs import BASELINE_DIR, LAG_DIR, POLICY, PPO_DIR, UPDATES_CSV, atomic_write_bytes
from fspo.runset import SETTING_FILE
from fspo.sweepfile import Sweep, Trial, trial_cpus

RAY_MISSING = ("Ray is not installed; install the sweep extra: pip install 'fspo[sweep]' "
               "(or pip install 'ray[tune]')")
ERROR_FILE, LOG_FILE, SUMMARY = "error.txt", "train.log", "summary.csv"
SUMMARY_COLUMNS = ("name", "task", "algo", "setting", "seed", "status", "budget", "steps",
                   "error")


ADDRESS_FIX = ("give the head node's address (HOST:6379, ray://HOST:10001, or auto for the "
               "cluster `ray start` runs on this machine), or leave --address out to run here")


class SweepRunError(ValueError):
    """A sweep that cannot start (no Ray, a directory in the way); the message says the fix."""


@dataclass
class Record:
    """What the driver knows of one trial."""

    trial: Trial
    run_dir: Path
    status: str = "pending"  # pending, kept (finished before), running, done, failed, interrupted
    error: str = ""
    started: float = 0.0


# ---------------------------------------------------------------------------------------------
# The run directories: what is finished, how far a running trial is.


def is_finished(run_dir: Path, total_steps: int) -> bool:
    """The main phase's policy.pt exists and holds its budget of steps."""
    from fspo.runs import CheckpointError, load_checkpoint

    if not (run_dir / POLICY).is_file():
        return False
    try:
        state = load_checkpoint(run_dir / POLICY)
    except CheckpointError:
        return False
    return int(state["counters"]["global_step"]) >= total_steps


def _last_step(updates: Path) -> int:
    """The global_step of the last row of an updates.csv (0 without one)."""
    try:
        with open(updates, newline="") as fh:
            rows = list(csv.DictReader(fh))
    except OSError:
        return 0
    return int(float(rows[-1]["global_step"])) if rows else 0


def steps_done(record: Record) -> int:
    """Env steps a trial has taken so far, its own baseline's included."""
    if record.status in ("kept", "done"):
        return record.trial.budget
    steps = _last_step(record.run_dir / UPDATES_CSV)
    if record.trial.config.uses_baseline:  # auto's PPO-Lagrangian try, staged's stages too
        for sub in (BASELINE_DIR, LAG_DIR, PPO_DIR):
            steps += _last_step(record.run_dir / sub / UPDATES_CSV)
    return min(steps, record.trial.budget)


def error_of(run_dir: Path, fallback: str) -> str:
    """The last line of the trial's error.txt (the exception), else `fallback`."""
    try:
        lines = (run_dir / ERROR_FILE).read_text().strip().splitlines()
    except OSError:
        return fallback
    return lines[-1] if lines else fallback


def write_summary(out: Path, records: list[Record]) -> None:
    rows = [{"name": r.trial.name, "task": r.trial.task, "algo": r.trial.algo,
             "setting": r.trial.setting, "seed": r.trial.seed, "status": r.status,
             "budget": r.trial.budget, "steps": steps_done(r), "error": r.error}
            for r in records]
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_bytes(out / SUMMARY, buf.getvalue().encode())


# ---------------------------------------------------------------------------------------------
# One trial, in its Ray worker.


def run_trial(params: dict[str, Any]) -> dict[str, Any]:
    """The Tune function trainable: train one run into its directory (resuming it when it has
    a checkpoint), its log in train.log, an error's traceback in error.txt."""
    import torch

    from fspo.config import config_from_mapping
    from fspo.trainer import train

    torch.set_num_threads(1)  # one core per trial (the env workers have their own)
    spec = params["trial"]
    run_dir = Path(spec["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / ERROR_FILE).unlink(missing_ok=True)
    if spec["setting"]:
        (run_dir / SETTING_FILE).write_text(spec["setting"] + "\n")
    cfg = config_from_mapping(spec["config"], where=f"trial {spec['name']}")
    with open(run_dir / LOG_FILE, "a") as log_file:

        def log(line: str) -> None:
            log_file.write(line + "\n")
            log_file.flush()

        try:
            # resume=True is safe for a new directory too (it then starts at step 0); the
            # driver refused a sweep directory in use without --resume
            train(cfg, run_dir, resume=True, log=log)
        except BaseException as exc:
            text = traceback.format_exc()
            atomic_write_bytes(run_dir / ERROR_FILE,
                               f"{text}\n{type(exc).__name__}: {exc}\n".encode())
            raise
    return {"finished": 1}


def trial_params(record: Record) -> dict[str, Any]:
    trial = record.trial
    return {"name": trial.name, "run_dir": str(record.run_dir), "setting": trial.setting,
            "config": trial.config.to_dict(), "cpus": trial_cpus(trial.config)}


# ---------------------------------------------------------------------------------------------
# Progress: one line per finished trial, a live count.


@dataclass
class Progress:
    records: list[Record]
    log: Callable[[str], None]
    status: Callable[[str], None]
    every: float = 5.0  # seconds between status lines
    start: float = field(default_factory=time.monotonic)
    start_steps: int = 0
    last_status: float = 0.0

    def __post_init__(self) -> None:
        self.start_steps = sum(steps_done(r) for r in self.records)

    def by_name(self, name: str) -> Record:
        return next(r for r in self.records if r.trial.name == name)

    def started(self, name: str) -> None:
        record = self.by_name(name)
        record.status, record.started = "running", time.monotonic()
        self.tick(force=True)

    def ended(self, name: str, error: str | None) -> None:
        record = self.by_name(name)
        seconds = time.monotonic() - record.started
        if error is None and is_finished(record.run_dir, record.trial.config.total_steps):
            record.status = "done"
            self.log(f"done    {record.trial.name}  {_clock(seconds)}  {_figures(record)}")
        else:
            record.status = "failed"
            record.error = error_of(record.run_dir, error or "ended without its policy.pt")
            self.log(f"FAILED  {record.trial.name}  {_clock(seconds)}  {record.error}")
        self.tick(force=True)

    def counts(self) -> dict[str, int]:
        out = dict.fromkeys(("running", "done", "failed", "pending", "kept"), 0)
        for r in self.records:
            out[r.status] = out.get(r.status, 0) + 1
        return out

    def line(self) -> str:
        counts = self.counts()
        live = [r for r in self.records if r.status != "failed"]
        total = sum(r.trial.budget for r in live)
        done = sum(steps_done(r) for r in live)
        elapsed = time.monotonic() - self.start
        rate = (done - self.start_steps) / elapsed if elapsed > 0 else 0.0
        eta = _clock((total - done) / rate) if rate > 0 else "-"
        kept = f", {counts['kept']} kept" if counts["kept"] else ""
        return (f"sweep: {counts['running']} running, {counts['done']} done, {counts['failed']} "
                f"failed, {counts['pending']} pending{kept} | {done / max(total, 1):.0%} of "
                f"{total:,} env steps | {rate:,.0f} steps/s | ETA {eta}")

    def tick(self, force: bool = False) -> None:
        now = time.monotonic()
        if force or now - self.last_status >= self.every:
            self.last_status = now
            self.status(self.line())


def _clock(seconds: float) -> str:
    whole = round(seconds)
    h, rest = divmod(whole, 3600)
    return f"{h}h{rest // 60:02d}m" if h else f"{rest // 60}m{rest % 60:02d}s"


def _figures(record: Record) -> str:
    """The finished run's final rates (fspo.table's), for its line."""
    from fspo.runset import load_run
    from fspo.table import run_figures

    figures = run_figures(load_run(record.run_dir))
    return (f"{figures.env_steps:,} steps | final: complete {figures.final_completion:.1%} "
            f"safe {figures.final_safety:.1%}")


def _tune_callback(progress: Progress) -> Any:
    from ray import tune

    class ProgressCallback(tune.Callback):  # type: ignore[misc]
        """Tune's trial events into the sweep's progress lines (in the driver process)."""

        def on_trial_start(self, iteration: int, trials: list, trial: Any, **info: Any) -> None:
            progress.started(trial.config["trial"]["name"])

        def on_trial_complete(self, iteration: int, trials: list, trial: Any,
                              **info: Any) -> None:
            progress.ended(trial.config["trial"]["name"], None)

        def on_trial_error(self, iteration: int, trials: list, trial: Any, **info: Any) -> None:
            progress.ended(trial.config["trial"]["name"], "the trial's process ended with an "
                           "error (see the sweep's tune/ directory)")

        def on_step_end(self, iteration: int, trials: list, **info: Any) -> None:
            progress.tick()

    return ProgressCallback()


# ---------------------------------------------------------------------------------------------
# The sweep.


def prepare(sweep: Sweep, out: Path, resume: bool) -> list[Record]:
    """Check the sweep directory and read which trials are finished."""
    held = (out / SUMMARY).exists() or (out / "sweep.yaml").exists()
    if held and not resume:
        raise SweepRunError(f"{out} already holds a sweep; pass --resume to continue it, or "
                            "--out NEW_DIR for a new one")
    if resume and not held:
        raise SweepRunError(f"{out}: no sweep to resume here (no {SUMMARY}); check --out, or "
                            "drop --resume to start one")
    records = [Record(t, (out / t.name).resolve()) for t in sweep.trials]
    for record in records:
        if is_finished(record.run_dir, record.trial.config.total_steps):
            record.status = "kept"
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(out / "sweep.yaml", Path(sweep.source).read_bytes())
    return records


def run_sweep(sweep: Sweep, out: str | Path, address: str | None = None, resume: bool = False,
              max_concurrent: int | None = None, log: Callable[[str], None] = print,
              status: Callable[[str], None] = print, status_every: float = 5.0) -> list[Record]:
    """Run (or with `resume` continue) a sweep into `out`; the trials' records, each done,
    kept, failed or, when the sweep was interrupted, interrupted. Uses the Ray this process
    is already connected to, if any (and leaves it running); else starts one (embedded, or
    connected to `address`) and shuts it down at the end."""
    out = Path(out)
    ray = _import_ray()  # before anything is written: no Ray, no sweep directory
    if address and not ray.is_initialized():
        _check_reachable(address)
    records = prepare(sweep, out, resume)
    todo = [r for r in records if r.status == "pending"]
    kept = len(records) - len(todo)
    log(f"sweep: {len(records)} trials ({kept} finished before, kept), {len(todo)} to run "
        f"-> {out}")
    progress = Progress(records, log, status, status_every)
    try:
        if todo:
            _fit(todo, out, address, max_concurrent, progress)
    except (KeyboardInterrupt, SystemExit):
        # a second Ctrl-C (Tune takes the first: it stops the trials within ~10 s) or a kill
        # (SIGTERM: Ray's handler exits); Ray is shut down by then, the trials are stopped
        log("sweep: interrupted")
    finally:
        for record in todo:  # a trial may end while Tune stops the others
            if record.status in ("pending", "running"):
                finished = is_finished(record.run_dir, record.trial.config.total_steps)
                record.status = "done" if finished else "interrupted"
        write_summary(out, records)
    return records


def _import_ray() -> Any:
    # Tune's table-drawing console output is replaced by our progress lines; read at import
    os.environ.setdefault("RAY_AIR_NEW_OUTPUT", "0")
    try:
        import ray
        from ray import tune  # noqa: F401
    except ImportError:
        raise SweepRunError(RAY_MISSING) from None
    return ray


def _fit(todo: list[Record], out: Path, address: str | None, max_concurrent: int | None,
         progress: Progress) -> None:
    ray = _import_ray()
    from ray import tune

    own = not ray.is_initialized()
    if own:
        _init_ray(ray, address)
    for name in ("ray.tune", "ray.train", "ray.air"):  # trial errors are our FAILED lines
        logging.getLogger(name).setLevel(logging.CRITICAL)
    try:
        runnable = _refuse_infeasible(todo, ray, progress)
        if not runnable:
            return
        tuner = tune.Tuner(
            tune.with_resources(run_trial, lambda params: tune.PlacementGroupFactory(
                [{"CPU": params["trial"]["cpus"]}])),
            param_space={"trial": tune.grid_search([trial_params(r) for r in runnable])},
            tune_config=tune.TuneConfig(
                max_concurrent_trials=max_concurrent,
                # a finished trial's worker process takes the next one (of the same cores):
                # torch, pybullet and the task are imported once per worker, not per trial;
                # a run's state is all in its Trainer (seeded there), as when `fspo train`
                # trains a baseline and then the main phase in one process
                reuse_actors=True,
                trial_name_creator=lambda t: t.config["trial"]["name"],
                trial_dirname_creator=lambda t: t.config["trial"]["name"]),
            run_config=tune.RunConfig(
                name=time.strftime("run-%Y%m%d-%H%M%S"),
                storage_path=str((out / "tune").resolve()), verbose=0,
                failure_config=tune.FailureConfig(max_failures=0),
                callbacks=[_tune_callback(progress)]),
        )
        tuner.fit()
    finally:
        if own:
            ray.shutdown()


def _init_ray(ray: Any, address: str | None) -> None:
    """Connect to the cluster at `address`, or start Ray here: "local" always starts a new
    instance (address None would join a cluster that `ray start` left running on this machine,
    or RAY_ADDRESS's); no dashboard, no trial output on our console (it is in train.log)."""
    try:
        ray.init(address=address or "local", include_dashboard=False if not address else None,
                 log_to_driver=False, logging_level=logging.WARNING)
    except (ConnectionError, ValueError, RuntimeError, SystemExit) as exc:
        raise SweepRunError(f"--address {address}: cannot connect to a Ray cluster there "
                            f"({' '.join(str(exc).split())[:200]}); {ADDRESS_FIX}") from None


def _check_reachable(address: str) -> None:
    """Fail in seconds where nothing listens at HOST:PORT (Ray itself retries for minutes)."""
    import socket

    host, sep, port = address.removeprefix("ray://").rpartition(":")
    if not sep or not port.isdigit():
        return  # "auto" or a name Ray resolves itself
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=5).close()
    except OSError as exc:
        raise SweepRunError(f"--address {address}: nothing answers there ({exc.strerror or exc}); "
                            f"{ADDRESS_FIX}") from None


def _refuse_infeasible(todo: list[Record], ray: Any, progress: Progress) -> list[Record]:
    """The trials that fit on a node of this Ray; the others fail at once with the fix (Ray
    would wait for a node that never comes)."""
    cores = max((node["Resources"].get("CPU", 0) for node in ray.nodes() if node["Alive"]),
                default=0)
    runnable = []
    for record in todo:
        cpus = trial_cpus(record.trial.config)
        if cpus > cores:
            record.status = "failed"
            record.error = (f"needs {cpus} CPUs (1 + {cpus - 1} env workers) but no Ray node "
                            f"has more than {cores:g}; use vector: sync or fewer num_workers")
            progress.log(f"FAILED  {record.trial.name}  {record.error}")
        else:
            runnable.append(record)
    return runnable
