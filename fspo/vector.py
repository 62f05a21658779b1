"""Vector environments whose worker processes each step several environments per message.

Gymnasium's `AsyncVectorEnv` runs one environment per process, so every env step costs one
pipe round trip (pickle, send, wake the worker, pickle back). An arena step takes ~0.16 ms and
the round trip about as long, which capped two async workers at ~1,300 env steps/s end to end
on the 2-core machine, below one process stepping both envs itself (issue 4). `WorkerVectorEnv`
gives each of `num_workers` processes a `SyncVectorEnv` of `envs_per_worker` environments: one
round trip steps all of them, and the workers step in parallel while the learner waits.

Semantics are those of a `SyncVectorEnv` over all `num_workers * envs_per_worker` envs in
order, autoreset mode SAME_STEP: observations, rewards and flags are concatenated, info dicts
merged key by key with their `_key` masks (nested dicts such as `final_info` alike), and
`get_attr` / `set_attr` address the envs in the same global order.
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import traceback
from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector.utils import batch_space


def _worker(conn, env_fns: Sequence[Callable[[], gym.Env]]) -> None:
    envs = None
    try:
        envs = gym.vector.SyncVectorEnv(
            list(env_fns), autoreset_mode=gym.vector.AutoresetMode.SAME_STEP
        )
        conn.send(
            ("ok", (envs.single_observation_space, envs.single_action_space, dict(envs.metadata)))
        )
        while True:
            cmd, arg = conn.recv()
            if cmd == "step":
                out: Any = envs.step(arg)
            elif cmd == "reset":
                out = envs.reset(**arg)
            elif cmd == "get_attr":
                try:
                    out = envs.get_attr(arg)
                except AttributeError as e:  # the parent raises it; the worker goes on
                    conn.send(("missing", str(e)))
                    continue
            elif cmd == "set_attr":
                envs.set_attr(*arg)
                out = None
            elif cmd == "close":
                break
            else:
                raise ValueError(f"unknown command {cmd!r}")
            conn.send(("ok", out))
    except KeyboardInterrupt:
        pass
    except BaseException:  # reported to the parent, which raises it there
        try:
            conn.send(("error", traceback.format_exc()))
        except (BrokenPipeError, OSError):
            pass
    finally:
        if envs is not None:
            envs.close()
        conn.close()


def merge_infos(parts: Sequence[dict[str, Any]], sizes: Sequence[int]) -> dict[str, Any]:
    """One vector info dict for envs laid end to end from per-worker vector info dicts.

    A key missing in a part reads as absent for its envs (mask False, value zero or None).
    """
    n = sum(sizes)
    offsets = np.concatenate(([0], np.cumsum(sizes)))
    keys: list[str] = []
    for p in parts:
        keys += [k for k in p if not k.startswith("_") and k not in keys]
    out: dict[str, Any] = {}
    for key in keys:
        vals = [p.get(key) for p in parts]
        if any(isinstance(v, dict) for v in vals):
            out[key] = merge_infos([v if isinstance(v, dict) else {} for v in vals], sizes)
        else:
            first = next(np.asarray(v) for v in vals if v is not None)
            if first.dtype == object:
                arr = np.full((n, *first.shape[1:]), None, dtype=object)
            else:
                arr = np.zeros((n, *first.shape[1:]), dtype=first.dtype)
            for v, a, b in zip(vals, offsets[:-1], offsets[1:], strict=True):
                if v is not None:
                    arr[a:b] = v
            out[key] = arr
        mask = np.zeros(n, dtype=bool)
        for p, a, b in zip(parts, offsets[:-1], offsets[1:], strict=True):
            if key in p:
                mask[a:b] = p.get("_" + key, True)
        out["_" + key] = mask
    return out


class WorkerVectorEnv(gym.vector.VectorEnv):
    """`num_workers` processes, each stepping `envs_per_worker` of the `env_fns` in one message."""

    def __init__(
        self, env_fns: Sequence[Callable[[], gym.Env]], num_workers: int, context: str = "fork"
    ) -> None:
        super().__init__()
        if not 1 <= num_workers <= len(env_fns):
            raise ValueError(f"num_workers must be in [1, {len(env_fns)}], got {num_workers}")
        self.num_envs = len(env_fns)
        bounds = np.linspace(0, self.num_envs, num_workers + 1).round().astype(int)
        self.sizes = [int(b - a) for a, b in itertools.pairwise(bounds)]
        ctx: Any = mp.get_context(context)
        self.conns, self.procs = [], []
        for a, b in itertools.pairwise(bounds):
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_worker, args=(child, list(env_fns[a:b])), daemon=True)
            proc.start()
            child.close()
            self.conns.append(parent)
            self.procs.append(proc)
        self.closed = False
        first = self._gather()[0]
        self.single_observation_space, self.single_action_space, self.metadata = first
        self.metadata["autoreset_mode"] = gym.vector.AutoresetMode.SAME_STEP
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)

    def _gather(self) -> list[Any]:
        out, errors, missing = [], [], []
        for i, conn in enumerate(self.conns):
            try:
                status, value = conn.recv()
            except EOFError:
                status, value = "error", f"worker {i} exited (exit code {self.procs[i].exitcode})"
            if status == "error":
                errors.append(f"env worker {i}:\n{value}")
            elif status == "missing":  # get_attr of an attribute the envs lack
                missing.append(value)
            out.append(value)
        if errors:
            self.close(terminate=True)
            raise RuntimeError("\n".join(errors))
        if missing:  # every worker answered and is alive: the env is still usable
            raise AttributeError(missing[0])
        return out

    def _broadcast(self, cmd: str, args: Sequence[Any]) -> list[Any]:
        for conn, arg in zip(self.conns, args, strict=True):
            conn.send((cmd, arg))
        return self._gather()

    def _split(self, values: Any) -> list[Any]:
        bounds = np.concatenate(([0], np.cumsum(self.sizes)))
        return [values[a:b] for a, b in itertools.pairwise(bounds)]

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        if seed is None or isinstance(seed, int):
            seeds: list[Any] = (
                [None] * self.num_envs if seed is None else [seed + i for i in range(self.num_envs)]
            )
        else:
            seeds = list(seed)
        parts = self._broadcast(
            "reset", [{"seed": s, "options": options} for s in self._split(seeds)]
        )
        obs = np.concatenate([p[0] for p in parts])
        return obs, merge_infos([p[1] for p in parts], self.sizes)

    def step(self, actions):
        parts = self._broadcast("step", self._split(np.asarray(actions)))
        obs = np.concatenate([p[0] for p in parts])
        rew, term, trunc = (np.concatenate([p[k] for p in parts]) for k in (1, 2, 3))
        return obs, rew, term, trunc, merge_infos([p[4] for p in parts], self.sizes)

    def get_attr(self, name: str) -> tuple[Any, ...]:
        return tuple(
            v for part in self._broadcast("get_attr", [name] * len(self.conns)) for v in part
        )

    def set_attr(self, name: str, values: Any) -> None:
        if not isinstance(values, list | tuple):
            values = [values] * self.num_envs
        self._broadcast("set_attr", [(name, list(v)) for v in self._split(list(values))])

    def close_extras(self, terminate: bool = False, **kwargs: Any) -> None:
        for conn in self.conns:
            if not terminate:
                try:
                    conn.send(("close", None))
                except (BrokenPipeError, OSError):
                    pass
        for proc in self.procs:
            proc.join(timeout=5 if not terminate else 0.1)
            if proc.is_alive():
                proc.terminate()
        for conn in self.conns:
            conn.close()

    def close(self, **kwargs: Any) -> None:
        if getattr(self, "closed", True):
            return
        self.close_extras(**kwargs)
        self.closed = True
