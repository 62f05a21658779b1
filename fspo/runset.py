"""Sets of run directories (issue 12): find the runs under a sweep (or any) directory, read
each with its own baseline, and group them by task, algorithm and setting over seeds.

What `fspo table` and `fspo plot` on a sweep read. A run is a directory written by `fspo train`
or by a sweep's trial (the same thing): `config.yaml` and `episodes.csv`, `updates.csv`, and
`baseline/` when it trained its own pi_B. Light: yaml and the csv module, no torch.
"""

from __future__ import annotations

import csv
import functools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from fspo.runs import EPISODES_CSV, UPDATES_CSV

SETTING_FILE = "setting.txt"  # a sweep trial's setting (variant and grid point), one line
# config fields that say nothing about what was trained: the run's identity (task, algo,
# seed), its length (total_steps: FSPO's main phase is shorter by its baseline's steps under
# Table I's protocol) and how it ran (the same results either way, tests/test_vector.py)
NOT_A_SETTING = ("task", "algo", "seed", "total_steps", "vector", "num_workers",
                 "checkpoint_every")


class RunSetError(ValueError):
    """A path that holds no run; the message names it and says what was expected."""


@dataclass(frozen=True)
class Phase:
    """One phase's records: its episodes.csv rows, its last update's step and time."""

    episodes: list[dict[str, str]]
    steps: int  # env steps taken (the last update's global_step)
    seconds: float  # training time (the last update's `time`)


@dataclass(frozen=True)
class Run:
    path: Path
    config: dict[str, Any]
    main: Phase
    baseline: Phase | None  # its own pi_B's phase (RUN/baseline/), else None
    setting: str = ""  # the sweep's name of its setting, "" outside a sweep

    @property
    def task(self) -> str:
        return Path(str(self.config.get("task", ""))).stem or str(self.config.get("env_id"))

    @property
    def algo(self) -> str:
        return str(self.config.get("algo", ""))

    @property
    def seed(self) -> int:
        return int(self.config.get("seed", 0))

    @property
    def final_window(self) -> int:
        return int(self.config.get("final_window", 2000))

    def whole_run(self) -> list[dict[str, Any]]:
        """Every training episode, the baseline's first, global_step counted from the
        baseline's first step (as bench/train.py and fspo plot count)."""
        if self.baseline is None:
            return list(self.main.episodes)
        shift = self.baseline.steps
        return self.baseline.episodes + [
            {**row, "global_step": str(float(row["global_step"]) + shift)}
            for row in self.main.episodes]

    @property
    def env_steps(self) -> int:
        return self.main.steps + (self.baseline.steps if self.baseline else 0)

    @property
    def seconds(self) -> float:
        return self.main.seconds + (self.baseline.seconds if self.baseline else 0.0)


def is_run(path: Path) -> bool:
    return (path / "config.yaml").is_file() and (path / EPISODES_CSV).is_file()


def find_runs(paths: Iterable[str | Path]) -> list[Path]:
    """The run directories named or under each path (a run's own baseline/ is part of it,
    not a run of its own), sorted within each path; RunSetError for a path with none."""
    out: list[Path] = []
    for given in paths:
        path = Path(given)
        if is_run(path):
            out.append(path)
            continue
        if not path.is_dir():
            raise RunSetError(f"{path}: no such directory; pass run directories (fspo train "
                              "--out) or sweep directories (fspo sweep --out)")
        found = sorted(_runs_under(path))
        if not found:
            raise RunSetError(f"{path}: holds no run (no config.yaml with an episodes.csv in "
                              "it or below); pass run or sweep directories")
        out += found
    return list(dict.fromkeys(out))


def _runs_under(path: Path) -> Iterable[Path]:
    for child in path.iterdir():
        if not child.is_dir():
            continue
        if is_run(child):
            yield child
        else:
            yield from _runs_under(child)


def read_rows(path: Path) -> list[dict[str, str]]:
    if not path.is_file():
        return []
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _phase(path: Path) -> Phase:
    updates = read_rows(path / UPDATES_CSV)
    last = updates[-1] if updates else {}
    return Phase(read_rows(path / EPISODES_CSV), int(float(last.get("global_step", 0))),
                 float(last.get("time", 0.0)))


def load_run(path: str | Path) -> Run:
    path = Path(path)
    try:
        config = yaml.safe_load((path / "config.yaml").read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise RunSetError(f"{path / 'config.yaml'}: cannot be read ({exc}); pass run "
                          "directories written by fspo train or fspo sweep") from None
    if not isinstance(config, dict):
        raise RunSetError(f"{path / 'config.yaml'}: not a run's config (a mapping of fields)")
    base = path / "baseline"
    baseline = _phase(base) if is_run(base) else None
    setting = (path / SETTING_FILE).read_text().strip() if (path / SETTING_FILE).is_file() else ""
    return Run(path, config, _phase(path), baseline, setting)


@dataclass
class Group:
    """The runs of one task, algorithm and setting (seeds apart)."""

    task: str
    algo: str
    setting: str
    runs: list[Run] = field(default_factory=list)

    @property
    def seeds(self) -> list[int]:
        return sorted(r.seed for r in self.runs)


def _settings_key(config: dict[str, Any]) -> tuple[tuple[str, str], ...]:
    config = _completed(config)
    return tuple(sorted((k, repr(v)) for k, v in config.items() if k not in NOT_A_SETTING))


# fields whose default changed after they were added: a run written before the field existed
# ran as this value, not as today's default (`baseline_algo` was reward-only PPO before "auto",
# step 2's anchor fixed before the ratchet, the reward-only baseline ran its full budget)
ABSENT_MEANS: dict[str, Any] = {"baseline_algo": "ppo", "anchor": "fixed",
                                 "baseline_stop": None}


def _completed(config: dict[str, Any]) -> dict[str, Any]:
    """The config with the fields it lacks at the value such a run ran with: today's default
    where adding the field kept the earlier behaviour at its default (`aids: map`,
    `extend_factor: 1`, `pi0: baseline`, the trust-region knobs of algorithms that came
    later), ABSENT_MEANS where the default changed since; so it pools with today's runs of
    the same setting."""
    return {**_defaults(), **ABSENT_MEANS, **config}


@functools.cache
def _defaults() -> dict[str, Any]:
    from fspo.config import TrainConfig

    out: dict[str, Any] = {}
    for name, info in TrainConfig.model_fields.items():
        if not info.is_required():
            value = info.get_default(call_default_factory=True)
            out[name] = list(value) if isinstance(value, tuple) else value
    return out


def group_runs(runs: Sequence[Run]) -> list[Group]:
    """Runs of the same task and algorithm pooled over seeds when their configs agree but for
    NOT_A_SETTING; runs that differ otherwise are separate groups, named by the sweep's setting
    or else by the fields in which the configs of that task and algorithm differ. In order of
    first appearance."""
    groups: dict[tuple[Any, ...], Group] = {}
    for run in runs:
        key = (run.task, run.algo, _settings_key(run.config))
        groups.setdefault(key, Group(run.task, run.algo, ""))
        groups[key].runs.append(run)
    for group in groups.values():
        names = sorted({r.setting for r in group.runs if r.setting})
        siblings = [r.config for r in runs if (r.task, r.algo) == (group.task, group.algo)]
        group.setting = "/".join(names) or _label(group.runs[0].config, siblings)
    return list(groups.values())


def _label(config: dict[str, Any], siblings: Sequence[dict[str, Any]], most: int = 3) -> str:
    """`k=v` of the fields in which `siblings` differ (the first `most` of them)."""
    config, siblings = _completed(config), [_completed(c) for c in siblings]
    keys = sorted({k for c in siblings for k in c if k not in NOT_A_SETTING})
    differing = [k for k in keys if len({repr(c.get(k)) for c in siblings}) > 1]
    shown = ", ".join(f"{k}={config.get(k)}" for k in differing[:most])
    return shown + (f" (+{len(differing) - most} more)" if len(differing) > most else "")
