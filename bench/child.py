"""A run in a child process that does not outlive the bench script that started it.

`python bench/train.py ...` and `python bench/suite.py run ...` run each training as a child
`fspo train`. Ctrl-C reaches the whole process group, but a SIGTERM (`kill PID`, a batch
system's time limit, `pkill -f bench/train.py`) reached only the script, which died and left
its child training on: a second run started into the same directory then wrote it twice over.
`child_process` turns SIGTERM into SystemExit while the child runs and, however the block
ends, stops a child still running (SIGTERM, then SIGKILL after `grace` seconds). The run
keeps its last checkpoint, from which `fspo train --resume` continues it.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Any

ROOT = Path(__file__).resolve().parents[1]


def _exit_on_term(signum: int, frame: Any) -> None:
    sys.exit(128 + signum)


@contextmanager
def child_process(cmd: list[str], log: IO[str], grace: float = 30.0
                  ) -> Iterator[subprocess.Popen[bytes]]:
    """`cmd` started from the repository root, its output to `log`; stopped on leaving."""
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _exit_on_term) if main else None
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    try:
        yield proc
    finally:
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(timeout=grace)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        if main:
            signal.signal(signal.SIGTERM, previous)
