"""The reward-machine layer over the arena, with optional potential-based shaping.

`RewardMachineWrapper` reads the arena's `info["labels"]` after every step (the labelling
L(s, a, s') of Definition 3.1 is the set of regions containing the robot in s'), advances the
reward machine, pays its reward, appends the one-hot RM state to the observation, and ends the
episode on acceptance or violation. The RM state is reset on reset (STYLE.md principle 4).

Shaping (Ng, Harada, Russell 1999) adds F = gamma * Phi(s') - Phi(s), which leaves the optimal
policies unchanged. Phi(s) = 0 at terminal states, so along any episode of T steps the
discounted sum of F telescopes to gamma^T Phi(s_T) - Phi(s_0).
  "rm":          Phi(s) = V*(q), the optimal value of the reward machine alone with discount
                 gamma, by value iteration over the letters the arena can produce (the RM
                 shaping of Icarte et al., JAIR 2022, Sec. 5; Camacho et al., IJCAI 2019).
  "rm+distance": Phi(s) = V*(q) - k * dist(robot, nearest region on a progress edge out of q)
                 / arena diagonal, with k = `distance_weight`. `distance="geodesic"` (default)
                 measures dist along the shortest path around the obstacles, its steps
                 weighted up near them (`fspo.arena.geometry.DistanceField`), and to the end
                 of the task: the way to the next region plus the way from there through the
                 regions of the later stages (each from the middle of the region before), so
                 Phi does not drop when a stage is reached and the next region turns out to be
                 far. "euclidean" is the straight-line distance to the next region only, which
                 leads into obstacles that stand between two regions, and falls at each stage
                 by k x the distance to the next region (with a large k, reaching a region
                 then nets a negative reward and PPO stalled before the last one).

`guide=True` appends three numbers to the observation: the direction in which the geodesic
distance to go falls fastest, in the robot frame (a unit vector: forward, left), and that
distance over the arena diagonal. The one-hot RM state alone left PPO to tell apart "g ends
the task" (after y) from "g violates it" (before y) by one input bit: in some case2 seeds the
policy drove to within ~0.6 m of g after y and dithered there for the rest of training.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np

from fspo.arena.geometry import DistanceField, distance_to_area
from ltl2rm.automata import RewardMachine, Status, labels_of, letter_of

SHAPINGS = ("none", "rm", "rm+distance")
DISTANCES = ("geodesic", "euclidean")
GUIDE_MAX = 4.0  # bound of the guide's distance-to-go entry (in arena diagonals)
GUIDE_STEP = 0.05  # m, central differences of the distance-to-go field


def rm_values(
    rm: RewardMachine, gamma: float, letters: list[int] | None = None, tol: float = 1e-10
) -> tuple[float, ...]:
    """V*(q) = max_letter [R(q, l) + gamma * V*(delta(q, l))], with V* = 0 at terminal states.

    `letters` restricts the maximum to the letters the environment can produce (all by default).
    """
    if not 0.0 <= gamma < 1.0:
        raise ValueError(f"gamma must be in [0, 1), got {gamma}")
    n = rm.num_states
    ls = list(range(1 << len(rm.atoms))) if letters is None else letters
    terminal = [s is not Status.OPEN for s in rm.status]
    v = [0.0] * n
    for _ in range(100_000):
        new = [
            0.0 if terminal[q] else max(rm.reward[q][a] + gamma * v[rm.delta[q][a]] for a in ls)
            for q in range(n)
        ]
        delta = max((abs(a - b) for a, b in zip(new, v, strict=True)), default=0.0)
        v = new
        if delta < tol:
            break
    return tuple(v)


def progress_targets(rm: RewardMachine, letters: list[int]) -> tuple[tuple[frozenset[str], ...],
                                                                          ...]:
    """For each RM state, the label sets (realisable letters) that move it closer to acceptance."""
    out = []
    for q in range(rm.num_states):
        here = rm.distance[q]
        targets = []
        if rm.status[q] is Status.OPEN:
            for a in letters:
                t = rm.delta[q][a]
                dt = rm.distance[t]
                if t != q and rm.status[t] is not Status.VIOLATED and dt is not None and (
                    here is None or dt < here
                ):
                    targets.append(labels_of(rm.atoms, a))
        out.append(tuple(targets))
    return tuple(out)


class RewardMachineWrapper(gym.Wrapper):
    """Reward from the reward machine, RM state one-hot in the observation, shaping optional."""

    def __init__(
        self,
        env: gym.Env,
        rm: RewardMachine,
        *,
        shaping: str = "none",
        gamma: float = 0.99,
        distance_weight: float = 10.0,
        rm_potential: str = "value",
        stage_weight: float = 20.0,
        distance: str = "geodesic",
        guide: bool = False,
        halo_weight: float = 4.0,
    ) -> None:
        super().__init__(env)
        if distance not in DISTANCES:
            raise ValueError(f"distance must be one of {DISTANCES}, got {distance!r}")
        if shaping not in SHAPINGS:
            raise ValueError(f"shaping must be one of {SHAPINGS}, got {shaping!r}")
        if rm_potential not in ("value", "stages"):
            raise ValueError(f"rm_potential must be 'value' or 'stages', got {rm_potential!r}")
        self.rm = rm
        self.shaping = shaping
        self.gamma = gamma
        self.distance_weight = distance_weight
        base = env.observation_space
        assert isinstance(base, gym.spaces.Box)
        n = rm.num_states
        arena = env.unwrapped
        task = getattr(arena, "task", None)
        if guide and task is None:
            raise ValueError("guide=True needs an arena env (its task's map and regions)")
        self.guide = guide
        g_low, g_high = np.array([-1, -1, 0], np.float32), np.array([1, 1, GUIDE_MAX], np.float32)
        self.observation_space = gym.spaces.Box(
            np.concatenate((base.low, np.zeros(n, dtype=np.float32), g_low[:3 * guide])),
            np.concatenate((base.high, np.ones(n, dtype=np.float32), g_high[:3 * guide])),
            dtype=np.float32,
        )
        self._eye = np.eye(n, dtype=np.float32)
        if task is not None:
            realisable = arena.geometry.realisable_letters()
            letters = sorted({letter_of(rm.atoms, ls) for ls in realisable})
            self._areas = {r.name: r.area for r in task.regions}
            self._diag = float(np.hypot(task.arena.width, task.arena.height))
        else:  # a foreign env with labels only: any letter may occur
            letters = list(range(1 << len(rm.atoms)))
            self._areas, self._diag = {}, 1.0
        self.letters = letters
        self.values = rm_values(rm, gamma, letters) if shaping != "none" else (0.0,) * n
        if shaping != "none" and rm_potential == "stages":
            # (added by the learner, issue 4) Phi(q) = -stage_weight * stages left: V*(q) of the
            # RM alone assumes progress is instant, so it pre-pays every RM reward in q and a
            # completed stage nets ~0 (with the distance term, < 0): PPO then never learned
            # stage 2 of delivery / case2. Stages left keep every completed stage positive.
            self.values = tuple(0.0 if d is None else -stage_weight * d for d in rm.distance)
        self._targets = progress_targets(rm, letters)
        # one geodesic field per region that some progress edge asks for, and per RM state the
        # plan of to_go: (the fields of each progress target, the way on from that target)
        self._fields: dict[str, DistanceField] = {}
        self._plan: list[list[tuple[tuple[DistanceField, ...], float]]] = [
            [] for _ in self._targets]
        self._last_to_go: tuple[int, float, float, float] | None = None
        if guide or (shaping == "rm+distance" and distance == "geodesic" and task is not None):
            for name in sorted({a for ts in self._targets for ls in ts for a in ls}):
                self._fields[name] = DistanceField(arena.geometry, self._areas[name], task.cost,
                                                   halo_weight=halo_weight)
            self._plan_ways(arena.geometry)
        self._q = rm.initial
        self._phi = 0.0
        # labels -> (rm.step(q, labels) for each q): the arena yields few distinct label sets
        self._steps: dict[frozenset[str], tuple[tuple[int, float, bool, bool], ...]] = {}

    def _plan_ways(self, geometry: Any) -> None:
        """Fill `_plan`: for each progress target of q, the way on from its middle to the end
        of the task, the to_go of the state it leads to. A progress edge lowers rm.distance, so
        states planned in order of rising distance find their successors' plans done."""
        order = sorted(range(len(self._targets)),
                       key=lambda q: (self.rm.distance[q] is None, self.rm.distance[q] or 0))
        for q in order:
            for ls in self._targets[q]:
                nxt = self.rm.step(q, ls)[0]
                rest = self.to_go(nxt, *middle(geometry, [self._areas[a] for a in ls]))
                self._plan[q].append((tuple(self._fields[a] for a in sorted(ls)), rest))
        self._last_to_go = None

    def to_go(self, q: int, x: float, y: float) -> float:
        """Geodesic distance to the end of the task from (x, y) in RM state q (0 if terminal):
        the nearest progress target's (the farthest of its regions, for a target that needs
        several at once) plus the way on from it. The last answer is kept: a step asks for the
        same point twice, for the potential and for the guide."""
        last = self._last_to_go
        if last is not None and last[0] == q and last[1] == x and last[2] == y:
            return last[3]
        best = 0.0
        for k, (fields, rest) in enumerate(self._plan[q]):
            d = fields[0](x, y) if fields else 0.0  # () = the letter with no region
            for f in fields[1:]:
                d = max(d, f(x, y))
            if k == 0 or d + rest < best:
                best = d + rest
        self._last_to_go = (q, x, y, best)
        return best

    def guidance(self, q: int, position: tuple[float, ...] | None) -> np.ndarray:
        """The `guide` observation: the direction in which the distance to go falls fastest, in
        the robot frame (forward, left; a unit vector, 0 where flat or terminal), and the
        distance to go over the arena diagonal (clipped at GUIDE_MAX)."""
        out = np.zeros(3, dtype=np.float32)
        if position is None or not self._targets[q]:
            return out
        x, y, h = position[0], position[1], position[2]
        e = GUIDE_STEP
        value = self.to_go(q, x, y)
        gx = self.to_go(q, x + e, y) - self.to_go(q, x - e, y)
        gy = self.to_go(q, x, y + e) - self.to_go(q, x, y - e)
        norm = math.hypot(gx, gy)
        if norm > 1e-9:
            dx, dy = -gx / norm, -gy / norm
            c, s = math.cos(h), math.sin(h)
            out[0], out[1] = dx * c + dy * s, -dx * s + dy * c
        out[2] = min(value / self._diag, GUIDE_MAX)
        return out

    def _obs(self, obs: np.ndarray, q: int, info: dict[str, Any]) -> np.ndarray:
        parts = [obs, self._eye[q]]
        if self.guide:
            parts.append(self.guidance(q, info.get("position")))
        return np.concatenate(parts)

    def potential(self, q: int, position: tuple[float, ...] | None, terminal: bool) -> float:
        if self.shaping == "none" or terminal:
            return 0.0
        phi = self.values[q]
        if self.shaping == "rm+distance" and position is not None and self._targets[q]:
            x, y = position[0], position[1]
            if self._fields:
                d = self.to_go(q, x, y)
            else:
                d = min(
                    max((distance_to_area(self._areas[a], x, y) for a in ls), default=0.0)
                    for ls in self._targets[q]
                )
            phi -= self.distance_weight * d / self._diag
        return phi

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self._q = self.rm.initial
        self._phi = self.potential(self._q, info.get("position"), terminal=False)
        info = {**info, "rm_state": self._q, "rm_reward": 0.0, "is_success": False,
                "violation": False, "shaping": 0.0}
        return self._obs(obs, self._q, info), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        obs, _, terminated, truncated, info = self.env.step(action)
        labels = info["labels"]
        row = self._steps.get(labels)
        if row is None:  # first time these labels occur: rm.step for every state, cached
            row = self._steps[labels] = tuple(
                self.rm.step(q, labels) for q in range(self.rm.num_states))
        q, r, done, violated = row[self._q]
        self._q = q
        terminated = bool(terminated or done or violated)
        phi = self.potential(q, info.get("position"), terminal=terminated)
        shaping = self.gamma * phi - self._phi if self.shaping != "none" else 0.0
        self._phi = phi
        info["rm_state"] = q
        info["rm_reward"] = float(r)
        info["is_success"] = bool(done)
        info["violation"] = bool(violated)
        info["shaping"] = float(shaping)
        return self._obs(obs, q, info), float(r) + shaping, terminated, truncated, info


def middle(geometry: Any, areas: list[Any], resolution: float = 0.02) -> tuple[float, float]:
    """A point deep inside all of `areas` (the mean of the free grid points they share), the
    first area's centre when they share none, the arena's centre for no areas at all (a
    progress letter that holds outside every region)."""
    from fspo.arena.geometry import inside_np

    if not areas:
        return geometry.width / 2, geometry.height / 2
    a0 = areas[0]
    half = a0.r if hasattr(a0, "r") else max(a0.w, a0.h) / 2
    xs = np.arange(a0.cx - half, a0.cx + half + 1e-9, resolution)
    ys = np.arange(a0.cy - half, a0.cy + half + 1e-9, resolution)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    keep = geometry.center_clearance(np.stack((gx, gy), -1)) > geometry.radius
    for a in areas:
        keep &= inside_np(a, gx, gy)
    if not keep.any():
        return float(a0.cx), float(a0.cy)
    return float(gx[keep].mean()), float(gy[keep].mean())


def make_arena(
    task: Any,
    *,
    render_mode: str | None = None,
    rm: RewardMachine | None = None,
    render_size: int = 400,
    **options: Any,
) -> gym.Env:
    """Entry point of `fspo/Arena-v0`: the arena of `task` (path or TaskSpec) with its RM.

    `options` are RewardMachineWrapper's keywords (shaping, gamma, distance_weight,
    rm_potential, stage_weight, distance, guide, halo_weight), with its defaults.
    """
    from fspo.arena.env import ArenaEnv

    env = ArenaEnv(task, render_mode=render_mode, render_size=render_size)
    if rm is None:
        from ltl2rm import to_reward_machine

        rm = to_reward_machine(env.task.task.formula, env.task.task.rewards)
    missing = set(rm.atoms) - {r.name for r in env.task.regions}
    if missing:
        raise ValueError(f"reward machine atoms {sorted(missing)} name no region of the task")
    try:
        return RewardMachineWrapper(env, rm, **options)
    except TypeError as exc:  # an unknown keyword: say which ones there are
        env.close()
        raise TypeError(f"fspo/Arena-v0: {exc}; options: shaping, gamma, distance_weight, "
                        "rm_potential, stage_weight, distance, guide, halo_weight") from None
