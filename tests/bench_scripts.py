"""The scripts of bench/ as modules, for the tests of their pure parts (they are scripts run by
path, not a package)."""

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

BENCH = Path(__file__).resolve().parents[1] / "bench"
if str(BENCH) not in sys.path:  # the scripts import their shared helpers (bench/child.py)
    sys.path.insert(0, str(BENCH))


def load(name: str) -> ModuleType:
    """bench/NAME.py, imported afresh."""
    spec = importlib.util.spec_from_file_location(f"bench_{name}", BENCH / f"{name}.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
