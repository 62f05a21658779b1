"""One fspo train per run directory (fspo.runs.run_lock): a second train into a directory that
a live process is writing is refused with one error naming that process, and the lock goes
with the process that held it, however it ends (SIGKILL too)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from test_trainer import toy_config

from fspo.runs import LOCK, TrainError, run_lock
from fspo.trainer import train

HOLDER = """
import sys, time
from fspo.runs import run_lock
with run_lock(sys.argv[1]):
    print("held", flush=True)
    time.sleep(120)
"""


def hold_in_another_process(run_dir: Path) -> subprocess.Popen[str]:
    proc = subprocess.Popen([sys.executable, "-c", HOLDER, str(run_dir)],
                            stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
    return proc


def test_a_second_train_into_a_locked_directory_is_refused_and_writes_nothing(tmp_path):
    run_dir = tmp_path / "run"
    holder = hold_in_another_process(run_dir)
    try:
        with pytest.raises(TrainError) as err:
            train(toy_config(algo="ppo", total_steps=128), run_dir, log=lambda s: None)
        assert f"pid {holder.pid}" in str(err.value) and str(run_dir) in str(err.value)
        assert "--resume" in str(err.value) and "--out NEW_DIR" in str(err.value)
        assert sorted(p.name for p in run_dir.iterdir()) == [LOCK]  # nothing else written
    finally:
        holder.kill()
        holder.wait()


def test_the_lock_goes_with_a_killed_process_and_the_run_then_trains(tmp_path):
    run_dir = tmp_path / "run"
    holder = hold_in_another_process(run_dir)
    os.kill(holder.pid, signal.SIGKILL)
    holder.wait()
    assert (run_dir / LOCK).exists()  # left behind, and it locks nothing
    policy = train(toy_config(algo="ppo", total_steps=128), run_dir, log=lambda s: None)
    assert policy.exists()
    assert (run_dir / LOCK).read_text().strip() == str(os.getpid())  # the last writer's pid


def test_the_lock_is_free_again_when_the_block_ends_even_by_an_error(tmp_path):
    with pytest.raises(RuntimeError), run_lock(tmp_path):
        with pytest.raises(TrainError, match=f"pid {os.getpid()}"), run_lock(tmp_path):
            pass  # a second open of the same file conflicts, even in one process
        raise RuntimeError("the training failed")
    with run_lock(tmp_path):  # free again (taken or refused at once: it never waits)
        pass
