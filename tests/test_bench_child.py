"""bench/child.py: a bench script's training does not outlive the script. A SIGTERM to the
script stops its child too (before, the child trained on and a second run started into the
same directory wrote it twice over); a child that ends by itself gives its exit status."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from bench_scripts import BENCH

# the "bench script": starts a child that sleeps, writes the child's pid, then waits on it
SCRIPT = """
import sys, time
sys.path.insert(0, {bench!r})
from child import child_process
with open({log!r}, "w") as log, child_process([sys.executable, "-c", {child!r}], log,
                                              grace=5) as proc:
    open({pid!r}, "w").write(str(proc.pid))
    proc.wait()
print("exit", proc.returncode)
"""


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie (dead, not yet reaped by its parent) is not a running child
    stat = Path(f"/proc/{pid}/stat")
    return not stat.exists() or stat.read_text().split(") ")[-1][0] != "Z"


def start(tmp_path: Path, child: str) -> tuple[subprocess.Popen[str], Path]:
    pid = tmp_path / "pid"
    code = SCRIPT.format(bench=str(BENCH), log=str(tmp_path / "log"), pid=str(pid), child=child)
    return subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True), pid


def wait_for(path: Path, timeout: float = 30.0) -> int:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if path.exists() and path.read_text():
            return int(path.read_text())
        time.sleep(0.05)
    raise AssertionError(f"{path} never written")


def test_a_sigterm_to_the_script_stops_its_child(tmp_path: Path) -> None:
    script, pid_file = start(tmp_path, "import time; time.sleep(120)")
    child = wait_for(pid_file)
    assert alive(child)
    script.send_signal(signal.SIGTERM)
    assert script.wait(timeout=30) == 128 + signal.SIGTERM
    end = time.monotonic() + 10
    while alive(child) and time.monotonic() < end:
        time.sleep(0.05)
    assert not alive(child)


def test_a_child_that_ends_by_itself_gives_its_exit_status(tmp_path: Path) -> None:
    script, _ = start(tmp_path, "import sys; sys.exit(3)")
    out = script.communicate(timeout=30)[0]
    assert script.returncode == 0 and out.strip() == "exit 3"
