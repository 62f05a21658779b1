"""Benchmark the compiler at many regions (issue 13): the sequence `F(p0 & F(p1 & ... F pn-1))`
through `fspo compile`, and an n-region task from its YAML file to a stepping env.

    .venv/bin/python bench/regions.py                     # both tables
    .venv/bin/python bench/regions.py --atoms 8 20 30     # the sequence at these sizes
    .venv/bin/python bench/regions.py --regions 20        # the task at this many regions

`fspo compile` rows are the wall time of one `fspo compile FORMULA` process each (start-up and
imports included, the output written to /dev/null), its CPU time (user + system, from the
child's rusage: the figure to read on a shared machine, where the wall time also counts the
waits for a core), the compile alone in another process (parse, reward machine, text
report), and the same with `--assume` saying that no two atoms hold at once (regions apart:
the arena's knowledge, issue 13). The task is written to a temporary YAML file:
n circular regions r00.. on a grid in an open arena and a hazard region, with the formula
`F(r00 & F(r01 & ...)) & (!r01 U r00) & (!r05 U r04) & ... & G !hazard`; the env row is
`gym.make("fspo/Arena-v0", task=...)` (the learner's env: task loader, PyBullet world, reward
machine, shaping, guide) plus `reset` and one `step`, in a fresh process, imports excluded
and shown apart, as wall and CPU time; a second row with `distance="euclidean", guide=False`
leaves out the geodesic distance fields (one per target region, keeping out of the regions
forbidden on the way to it, fspo.arena.geometry.DistanceField: the arena's share, not the
compiler's).

A third table times `fspo compile` of the patrol formula `G F p0 & ... & G F pn-1` (no DFA: its
LDBA), where an edge per set of marks still makes the size 2^n (`--patrol 6 8 10 12`).

Targets (issue 13): the sequence at 20 atoms < 1 s and at 30 atoms < 5 s in one
`fspo compile` process; the 20-region task from YAML to a stepping env < 2 s. The issue's
reference (Spot 2.12, `ltl2tgba -D`, measured there; Spot is not installed here): 0.010 s at
8 atoms, 0.016 s at 10, 0.039 s at 12, 0.144 s at 14; fspo compile before issue 13: 0.27 s,
1.24 s, 12.0 s, 151 s.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def sequence(n: int, prefix: str = "p") -> str:
    names = [f"{prefix}{i}" for i in range(n)]
    return "".join(f"F({p} & " for p in names[:-1]) + f"F {names[-1]}" + ")" * (n - 1)


def task_formula(n: int) -> str:
    names = [f"r{i:02}" for i in range(n)]
    chain = "".join(f"F({p} & " for p in names[:-1]) + f"F {names[-1]}" + ")" * (n - 1)
    orders = " & ".join(f"(!{names[i + 1]} U {names[i]})" for i in range(0, n - 1, 4))
    return f"{chain} & {orders} & G !hazard"


def task_yaml(n: int) -> str:
    """An open arena with n regions on a grid (1.2 m apart) and a hazard in the middle."""
    cols = 5
    rows = -(-n // cols)
    width, height = 1.2 * cols + 1.0, 1.2 * rows + 2.2
    lines = [
        f"name: regions{n}",
        "seed: 0",
        f"arena: {{size: [{width:.1f}, {height:.1f}]}}",
        "robot: {start: {position: [0.5, 0.5], heading: 0.0}}",
        "regions:",
    ]
    for i in range(n):
        x, y = 1.0 + 1.2 * (i % cols), 1.6 + 1.2 * (i // cols)
        lines.append(f"  r{i:02}: {{shape: circle, center: [{x:.2f}, {y:.2f}], radius: 0.3}}")
    lines.append(f"  hazard: {{shape: circle, center: [{width - 0.5:.2f}, 0.5], radius: 0.3}}")
    lines += [f'task: {{formula: "{task_formula(n)}"}}', "episode: {max_steps: 500}"]
    return "\n".join(lines) + "\n"


def apart(n: int, prefix: str = "p") -> str:
    """No two of the n atoms at once, as a Boolean formula."""
    names = [f"{prefix}{i}" for i in range(n)]
    return " & ".join(f"!({a} & {b})" for i, a in enumerate(names) for b in names[i + 1:])


def compile_row(n: int) -> dict[str, float]:
    formula = sequence(n)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    fspo = Path(sys.executable).with_name("fspo")
    before = _children_cpu()
    t0 = time.perf_counter()
    subprocess.run([str(fspo), "compile", formula], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    cpu = _children_cpu() - before
    code = (
        "import time, ltl2rm; from ltl2rm.io_text import text_summary\n"
        "from ltl2rm.classify import formula_kind\n"
        f"t = time.perf_counter(); rm = ltl2rm.to_reward_machine({formula!r})\n"
        "text_summary(rm, formula_kind(ltl2rm.to_dfa(rm.formula)))\n"
        "print(time.perf_counter() - t, rm.num_states)"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, env=env,
                         capture_output=True, text=True).stdout.split()
    before = _children_cpu()
    t0 = time.perf_counter()
    subprocess.run([str(fspo), "compile", formula, "--assume", apart(n)], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    assumed = time.perf_counter() - t0
    assumed_cpu = _children_cpu() - before
    return {"wall": wall, "cpu": cpu, "compile": float(out[0]), "states": int(out[1]),
            "assumed": assumed, "assumed_cpu": assumed_cpu}


def patrol(n: int, prefix: str = "p") -> str:
    """Visit each of n regions again and again: `G F p0 & ... & G F p(n-1)`."""
    return " & ".join(f"G F {prefix}{i}" for i in range(n))


def patrol_row(n: int) -> dict[str, float]:
    """`fspo compile` of the patrol formula (its LDBA: no finite prefix decides it)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    fspo = Path(sys.executable).with_name("fspo")
    before = _children_cpu()
    t0 = time.perf_counter()
    subprocess.run([str(fspo), "compile", patrol(n)], check=True, env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return {"wall": time.perf_counter() - t0, "cpu": _children_cpu() - before}


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


_ENV_CODE = """
import json, sys, time
t0 = time.perf_counter()
import gymnasium as gym
import fspo
t1, c1 = time.perf_counter(), time.process_time()
env = gym.make("fspo/Arena-v0", task=sys.argv[1], **json.loads(sys.argv[2]))
env.reset(seed=0)
obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
t2, c2 = time.perf_counter(), time.process_time()
rm = env.get_wrapper_attr("rm")
print(json.dumps({"imports": t1 - t0, "env": t2 - t1, "cpu": c2 - c1, "states": rm.num_states,
                  "atoms": len(rm.atoms), "rm_state": info["rm_state"]}))
"""


def env_row(n: int, options: dict[str, object]) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"regions{n}.yaml"
        path.write_text(task_yaml(n))
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        out = subprocess.run([sys.executable, "-c", _ENV_CODE, str(path), json.dumps(options)],
                             check=True, env=env, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--atoms", type=int, nargs="*", default=[8, 10, 12, 14, 20, 30])
    ap.add_argument("--regions", type=int, nargs="*", default=[20])
    ap.add_argument("--patrol", type=int, nargs="*", default=[6, 8, 10, 12])
    args = ap.parse_args()
    if args.atoms:
        print(f"{'atoms':>5} {'RM states':>9} {'fspo compile':>13} {'(its CPU)':>10} "
              f"{'compile only':>13} {'--assume apart':>15} {'(its CPU)':>10}")
        for n in args.atoms:
            row = compile_row(n)
            print(f"{n:5} {row['states']:9} {row['wall']:12.2f}s {row['cpu']:9.2f}s "
                  f"{row['compile']:12.3f}s {row['assumed']:14.2f}s {row['assumed_cpu']:9.2f}s")
    if args.regions:
        print(f"\n{'regions':>7} {'atoms':>5} {'RM states':>9} {'YAML -> stepping env':>21} "
              f"{'(its CPU)':>10} {'(imports)':>10}  options")
        for n in args.regions:
            for options in ({}, {"distance": "euclidean", "guide": False}):
                row = env_row(n, options)
                print(f"{n:7} {row['atoms']:5} {row['states']:9} {row['env']:20.2f}s "
                      f"{row['cpu']:9.2f}s {row['imports']:9.2f}s  {options or 'defaults'}")
    if args.patrol:
        print(f"\n{'patrol':>6} {'fspo compile':>13} {'(its CPU)':>10}  (G F p0 & ... & G F pn-1)")
        for n in args.patrol:
            row = patrol_row(n)
            print(f"{n:6} {row['wall']:12.2f}s {row['cpu']:9.2f}s")
    load = os.getloadavg()[0]
    print(f"\n(load average {load:.1f} on {os.cpu_count()} cores while measuring)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
