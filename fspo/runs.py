"""Run directories: resolved config, metrics CSV, atomic checkpoints with clear load errors."""

from __future__ import annotations

import csv
import io
import os
import pickle
import re
import time
import zipfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import torch
import yaml

try:
    import fcntl
except ImportError:  # not POSIX: runs are not locked
    fcntl = None  # type: ignore[assignment]

from fspo.config import renamed_in_record

FORMAT = "fspo-checkpoint"
VERSION = 1
CHECKPOINT = "checkpoint.pt"  # latest state, what --resume reads
POLICY = "policy.pt"  # the finished run's checkpoint, what eval / --baseline read
KEPT = "kept.pt"  # keep "best": the kept pi_k's checkpoint (TrainConfig.keep)


class CheckpointError(ValueError):
    """A checkpoint that cannot be used; the message names the file, the problem and the fix."""


class TrainError(ValueError):
    """A user-facing training problem (bad baseline, bad env, a run directory in the way); the
    message says the fix."""


EPISODES_CSV, UPDATES_CSV = "episodes.csv", "updates.csv"
# a run's own pi_B (fspo.trainer.train_baseline): baseline/ is pi_B; auto's PPO-Lagrangian try
# and staged's Lagrangian stage train in LAG_DIR, staged's reward-only stage in PPO_DIR, and the
# one not kept stays there on record
BASELINE_DIR, PPO_DIR, LAG_DIR = "baseline", "baseline-ppo", "baseline-ppo_lag"
# config fields a resumed run may change: the budget, and how envs are spread over processes
# (the same results either way, tests/test_vector.py)
FREE_ON_RESUME = ("total_steps", "vector", "num_workers")


def default_run_dir(task: str, algo: str, seed: int, root: str | Path = "runs") -> Path:
    stem = Path(task).stem if task else "env"
    stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", stem)
    return Path(root) / f"{stem}-{algo}-{seed}-{time.strftime('%Y%m%d-%H%M%S')}"


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write tmp, fsync, rename: a crash leaves the old file or the new one, never half of one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    try:  # make the rename itself durable
        dfd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass


def save_checkpoint(path: Path, state: dict[str, Any]) -> None:
    buf = io.BytesIO()
    torch.save({"format": FORMAT, "version": VERSION, **state}, buf)
    atomic_write_bytes(Path(path), buf.getvalue())


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    """Load with `weights_only=True`; every failure is a CheckpointError naming path and fix."""
    path = Path(path)
    if path.is_dir():
        for name in (POLICY, CHECKPOINT):
            if (path / name).is_file():
                path = path / name
                break
        else:
            raise CheckpointError(
                f"{path}: no {POLICY} or {CHECKPOINT} in this directory; pass a run directory "
                "written by `fspo train` or a .pt file inside one"
            )
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file; check the path")
    fix = "it is truncated or not a checkpoint written by `fspo train`; re-run or pick another file"
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except (pickle.UnpicklingError, zipfile.BadZipFile, EOFError, OSError, ValueError) as exc:
        raise CheckpointError(f"{path}: cannot be read ({type(exc).__name__}): {fix}") from None
    except RuntimeError as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise CheckpointError(f"{path}: cannot be read ({first}): {fix}") from None
    if not isinstance(state, dict) or state.get("format") != FORMAT:
        raise CheckpointError(f"{path}: this is a torch file but not an fspo checkpoint: {fix}")
    if state.get("version") != VERSION:
        raise CheckpointError(
            f"{path}: checkpoint version {state.get('version')!r}, this fspo reads {VERSION}; "
            "re-train with this version"
        )
    missing = [k for k in ("config", "policy", "obs_dim", "act_dim") if k not in state]
    if missing:
        raise CheckpointError(f"{path}: checkpoint lacks {', '.join(missing)}: {fix}")
    return state


LOCK = ".lock"  # held (flock) by the fspo train writing the directory; holds its pid


@contextmanager
def run_lock(run_dir: Path) -> Iterator[None]:
    """The directory's lock for as long as the block runs, or a TrainError naming the pid of
    the process that holds it: two `fspo train` into one directory (a resume started while the
    first still runs, a second sweep on the same --out) would otherwise both append to its
    metrics and overwrite each other's checkpoints. An flock, so it goes with the process that
    holds it, however that ends (a SIGKILL too): a lock file left behind locks nothing."""
    if fcntl is None:
        yield
        return
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(run_dir / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.read(fd, 64).decode(errors="replace").strip() or "unknown"
            raise TrainError(f"{run_dir} is being written by another fspo train (pid "
                             f"{holder}); wait for it to end or stop it (then --resume "
                             "continues from its last checkpoint), or pass --out NEW_DIR"
                             ) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        yield
    finally:
        os.close(fd)  # releases the lock


def open_run(run_dir: Path, config: dict[str, Any], resume: bool,
             log: Any = print, phase: str = "run") -> dict[str, Any] | None:
    """Check `run_dir` before a phase starts; the checkpoint state to resume from, or None to
    start from step 0 (metrics files then start empty). The state has "finished": True when the
    run already reached its budget.

    A directory whose checkpoint exists is resumed only with `resume` and the same config (but
    FREE_ON_RESUME); its CSVs are cut back to the checkpoint's rows. A directory with metrics
    but no checkpoint is a run killed before its first checkpoint: `resume` starts it again
    from step 0 and says so (its partial logs are replaced, as resuming them cannot be exact);
    without `resume` it is refused, so that no earlier result is lost by accident.
    """
    run_dir = Path(run_dir)
    ck = run_dir / CHECKPOINT
    logs = [run_dir / name for name in (EPISODES_CSV, UPDATES_CSV) if (run_dir / name).exists()]
    if not ck.exists():
        if logs and not resume:
            raise TrainError(f"{run_dir} holds the logs of a run stopped before its first "
                             "checkpoint; pass --resume to start it again from step 0 (its "
                             "logs are replaced), or --out NEW_DIR for a new run")
        if logs:
            rows = sum(max(0, len(p.read_text().splitlines()) - 1) for p in logs)
            log(f"{phase}: no checkpoint in {run_dir} (stopped before the first one): "
                f"starting again from step 0; the {rows} metric rows written before are "
                "replaced")
            for p in logs:
                p.unlink()
        return None
    if not resume:
        raise TrainError(f"{run_dir} already holds a run; pass --resume to continue it or "
                         "--out NEW_DIR for a new one")
    state = load_checkpoint(ck)
    recorded = renamed_in_record(state["config"])
    # a field newer than the checkpoint (absent from its config) takes its value of today
    diff = sorted(k for k in set(config) | set(recorded)
                  if k not in FREE_ON_RESUME and k in recorded
                  and recorded.get(k) != config.get(k))
    if diff:
        raise TrainError(f"{ck}: was written with another configuration ({', '.join(diff)} "
                         "differ); resume with the same arguments, or start a new run with "
                         "--out NEW_DIR")
    finished = (state["counters"]["global_step"] >= config["total_steps"]
                and (run_dir / POLICY).exists())
    if not finished:
        counters = state["counters"]
        MetricsCSV.truncate(run_dir / EPISODES_CSV, counters["episodes"])
        MetricsCSV.truncate(run_dir / UPDATES_CSV, counters["update"])
    return {**state, "finished": finished}


def write_yaml(path: Path, data: dict[str, Any]) -> None:
    atomic_write_bytes(path, yaml.safe_dump(data, sort_keys=False).encode())


class MetricsCSV:
    """Append-only CSV with a fixed header; `truncate` drops rows written after a checkpoint."""

    def __init__(self, path: Path, columns: Iterable[str]) -> None:
        self.path = Path(path)
        self.columns = list(columns)
        new = not self.path.exists() or self.path.stat().st_size == 0
        self.fh = open(self.path, "a", newline="")  # held open for the run
        self.writer = csv.DictWriter(self.fh, fieldnames=self.columns, extrasaction="ignore")
        if new:
            self.writer.writeheader()
            self.fh.flush()

    def write(self, row: dict[str, Any]) -> None:
        self.writer.writerow(
            {k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()}
        )

    def flush(self) -> None:
        self.fh.flush()

    def close(self) -> None:
        self.fh.close()

    @staticmethod
    def truncate(path: Path, keep_rows: int) -> None:
        """Keep the header and the first `keep_rows` rows (rewritten atomically)."""
        path = Path(path)
        if not path.exists():
            return
        with open(path, newline="") as fh:  # the csv module's \r\n kept, as appended later
            lines = fh.read().splitlines(keepends=True)
        atomic_write_bytes(path, "".join(lines[: 1 + keep_rows]).encode())


def read_csv(path: Path) -> dict[str, list[float]]:
    """Columns of a metrics CSV as float lists (non-numeric cells become nan)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    out: dict[str, list[float]] = {}
    for row in rows:
        for k, v in row.items():
            try:
                out.setdefault(k, []).append(float(v))
            except (TypeError, ValueError):
                out.setdefault(k, []).append(float("nan"))
    return out


def constraint_record(run_dir: Path) -> tuple[int, int, float, float] | None:
    """How often a run's constraint held (issue 10): (updates with J^C <= h_C, updates, h_C,
    the last J^C) from its `updates.csv` and `config.yaml`; None without either."""
    updates, config = Path(run_dir) / UPDATES_CSV, Path(run_dir) / "config.yaml"
    if not updates.is_file() or not config.is_file():
        return None
    h_c = (yaml.safe_load(config.read_text()) or {}).get("h_c")
    j_c = [v for v in read_csv(updates).get("J_C", []) if v == v]  # nan: not estimated
    if h_c is None or not j_c:
        return None
    return sum(v <= h_c for v in j_c), len(j_c), float(h_c), j_c[-1]


def write_reward_machine(run_dir: Path, task: str) -> list[Path]:
    """The task's compiled automaton (its reward machine, or its LDBA for a formula beyond
    obligation, issue 9) as JSON (ltl2rm.io_json) and DOT (ltl2rm.io_dot) in the run
    directory, each when its writer module exists. Returns the files written."""
    import importlib

    from fspo.arena.automaton import build_automaton
    from fspo.arena.spec import load_task

    spec = load_task(task)
    rm = build_automaton(spec).automaton
    out = []
    for module, name in (("ltl2rm.io_json", "reward_machine.json"),
                         ("ltl2rm.io_dot", "reward_machine.dot")):
        try:
            writer = importlib.import_module(module)
        except ModuleNotFoundError:
            continue
        text = writer.to_json(rm) if name.endswith(".json") else writer.to_dot(rm)
        atomic_write_bytes(Path(run_dir) / name, text.encode())
        out.append(Path(run_dir) / name)
    return out
