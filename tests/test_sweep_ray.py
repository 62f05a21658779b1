"""`fspo sweep` on local Ray (issue 12): a sweep killed after its first finished trial and
resumed gives the same table as an uninterrupted one; a failing trial is recorded and does not
stop the others; no Ray process outlives an embedded sweep.

Ray starts twice in this module: once here (2 CPUs, no dashboard) for the sweeps run in this
process and for `fspo sweep --address` (a cluster), and once inside the `fspo sweep`
subprocess that is killed (the embedded default, whose processes must all be gone after it)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

from cli.main import main  # noqa: E402
from fspo.runset import find_runs, load_run  # noqa: E402
from fspo.sweep import run_sweep  # noqa: E402
from fspo.sweepfile import load_sweep  # noqa: E402
from fspo.table import build_table  # noqa: E402

# alone: Ray gets the machine's 2 CPUs and the kill is timed against a trial's checkpoints;
# beside another worker's training (pytest-xdist) the kill once came after every Ray process
# of the sweep had gone, so `make test` runs this module after the rest
pytestmark = [pytest.mark.slow, pytest.mark.alone]
ROOT = Path(__file__).resolve().parents[1]
# extend_factor 1: these tiny runs violate case1's limit, and past --steps they would train on
# to 3x (fspo.budget, whose resume is tested in test_train_check); the subject here is the sweep
TINY = ("config: {num_steps: 64, num_envs: 2, num_minibatches: 2, update_epochs: 2, "
        "proj_iters: 2, checkpoint_every: 2, final_window: 10, extend_factor: 1}\n")
# 40 updates a trial: the one killed past a checkpoint must be far from its end, or on a loaded
# machine it finished while Tune stopped it and nothing was left to resume
STEPS, UPDATES = 5120, 40
SWEEP = (f"tasks: [{ROOT / 'tasks' / 'case1.yaml'}]\nalgos: [ppo_lag, spo_m]\nseeds: [0, 1]\n"
         f"steps: {STEPS}\n" + TINY)


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()
    deadline = time.monotonic() + 10
    while ray_processes(os.getpid()) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not ray_processes(os.getpid())  # shutdown leaves no Ray process of ours behind


def ray_processes(pid: int) -> list[str]:
    out = []
    for child in descendants(pid):
        try:
            out.append(Path(f"/proc/{child}/cmdline").read_bytes().decode(errors="replace"))
        except OSError:
            continue
    return [cmd for cmd in out if "ray" in cmd]


def quiet(_: str) -> None:
    pass


def table_without_time(sweep_dir: Path) -> list[tuple]:
    """Every figure of the table but wall time (which no two runs share)."""
    table = build_table([load_run(p) for p in find_runs([sweep_dir])], window=5)
    return [(r.task, r.algo, r.setting, r.seeds, r.final_safety, r.final_completion,
             r.training_safety, r.steps_to_90, r.env_steps) for r in table.rows]


def descendants(pid: int) -> set[int]:
    children: dict[int, list[int]] = {}
    for proc in Path("/proc").iterdir():
        if proc.name.isdigit():
            try:
                ppid = int((proc / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            children.setdefault(ppid, []).append(int(proc.name))
    out, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            out.add(child)
            todo.append(child)
    return out


def updates_logged(run: Path) -> int:
    try:
        return max(0, len((run / "updates.csv").read_text().splitlines()) - 1)
    except OSError:
        return 0


def kill_after_first_trial(sweep_file: Path, out: Path) -> tuple[int, str, set[int]]:
    """`fspo sweep` in a subprocess, killed (SIGTERM) once a trial is done and another one is
    past a checkpoint and at most half way; its exit status, output, and the processes it had
    started. (Ctrl-C lets the running trials go on for up to 10 s while Tune stops them:
    longer than these.)"""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    with subprocess.Popen([sys.executable, "-m", "cli.main", "sweep", str(sweep_file), "--out",
                           str(out), "--max-concurrent", "2"], cwd=ROOT, env=env, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT) as proc:
        assert proc.stdout is not None
        lines = []
        for line in proc.stdout:
            lines.append(line)
            if line.startswith("done"):
                break
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:  # a trial between checkpoints, to be resumed
            if any((d / "checkpoint.pt").exists() and not (d / "policy.pt").exists()
                   and updates_logged(d) <= UPDATES // 2 for d in out.iterdir() if d.is_dir()):
                break
            time.sleep(0.2)
        started = descendants(proc.pid)
        proc.send_signal(signal.SIGTERM)
        lines += proc.stdout.readlines()
        return proc.wait(timeout=120), "".join(lines), started


def test_a_killed_sweep_resumed_gives_the_table_of_an_uninterrupted_one(tmp_path, local_ray):
    sweep_file = tmp_path / "sweep.yaml"
    sweep_file.write_text(SWEEP)
    whole = tmp_path / "whole"
    records = run_sweep(load_sweep(sweep_file), whole, log=quiet, status=quiet)
    assert [r.status for r in records] == ["done"] * 4

    killed = tmp_path / "killed"
    rc, output, started = kill_after_first_trial(sweep_file, killed)
    # A kill is a kill: 130 from the sweep's own handler, or the process ends by a signal when
    # Ray's C++ handler gets it on one of its threads (-15, or -6 when Ray aborts in its
    # shutdown: seen on a loaded machine). The point is what --resume makes of it.
    assert rc != 0, output
    assert "interrupted" in output and "--resume" in output
    assert started and not [p for p in started if Path(f"/proc/{p}").exists()]  # no daemon left
    summary = (killed / "summary.csv").read_text()
    assert ",done," in summary and ",interrupted," in summary

    records = run_sweep(load_sweep(sweep_file), killed, resume=True, log=quiet, status=quiet)
    statuses = [r.status for r in records]
    assert "kept" in statuses and set(statuses) <= {"kept", "done"}
    # the trial stopped between checkpoints went on from one (not from step 0)
    logs = [(killed / r.trial.name / "train.log").read_text() for r in records]
    assert any("resumed at step" in text for text in logs)
    assert table_without_time(killed) == table_without_time(whole)

    # each trial is an ordinary run directory
    trial = killed / records[0].trial.name
    assert main(["eval", str(trial), "--episodes", "1"]) == 0
    assert main(["plot", str(killed), str(trial), "-o", str(tmp_path / "c.png")]) == 0
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"


def test_a_failing_trial_is_recorded_and_the_others_finish(tmp_path, local_ray):
    """On an existing cluster (--address: this module's Ray), which the sweep leaves running."""
    sweep_file = tmp_path / "sweep.yaml"
    sweep_file.write_text(
        f"tasks: [{ROOT / 'tasks' / 'case1.yaml'}]\nalgos: [ppo]\nseeds: [0]\nsteps: 256\n"
        + TINY + "variants:\n  - {name: fine}\n  - {name: broken, env_id: fspo/Missing-v0}\n")
    port = ray.get_runtime_context().gcs_address.rsplit(":", 1)[1]
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "cli.main", "sweep", str(sweep_file), "--out",
                           str(out), "--address", f"127.0.0.1:{port}"], cwd=ROOT, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True,
                          timeout=300)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "done    case1-ppo-fine-0" in done.stdout
    assert "FAILED  case1-ppo-broken-0" in done.stdout
    assert "failed: case1-ppo-broken-0: " in done.stdout and "Missing" in done.stdout
    assert "Missing" in (out / "case1-ppo-broken-0" / "error.txt").read_text()
    summary = (out / "summary.csv").read_text().splitlines()
    assert summary[1].startswith("case1-ppo-fine-0,") and ",done," in summary[1]
    assert summary[2].startswith("case1-ppo-broken-0,") and ",failed," in summary[2]
    assert ray.is_initialized() and ray.cluster_resources()["CPU"] == 2  # still up
