"""Top-down rendering: frames from the env, colours where the spec puts things, the CLI."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from PIL import Image

import fspo  # noqa: F401
from cli.main import main
from fspo.arena.render import BG, OBSTACLE, ArenaPainter
from fspo.arena.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
CASE2 = ROOT / "tasks" / "case2.yaml"


def test_env_render_returns_rgb_frames() -> None:
    env = gym.make("fspo/Arena-v0", task=str(CASE2), render_mode="rgb_array", render_size=300)
    env.reset(seed=0)
    a = env.render()
    assert a.dtype == np.uint8 and a.ndim == 3 and a.shape[2] == 3
    env.step(np.array([1.0, 0.0], dtype=np.float32))
    env.step(np.array([1.0, 0.0], dtype=np.float32))
    b = env.render()
    assert a.shape == b.shape and not np.array_equal(a, b)  # the robot moved
    env.close()


def test_render_none_without_mode() -> None:
    env = gym.make("fspo/Arena-v0", task=str(CASE2))
    env.reset(seed=0)
    assert env.render() is None
    env.close()


def test_colours_where_the_spec_puts_them() -> None:
    spec = load_task(CASE2)
    painter = ArenaPainter(spec, size=400)
    img = painter.frame()

    def pixel(x: float, y: float) -> tuple[int, ...]:
        px, py = painter.px(x, y)
        return tuple(int(v) for v in img[int(py), int(px)])

    o1 = next(o for o in spec.obstacles if o.shape == "cylinder")
    assert pixel(o1.cx, o1.cy) == OBSTACLE
    # just outside the obstacle, within d_safe: the halo colour, not the floor
    assert pixel(o1.cx + o1.radius + 0.1, o1.cy) not in (BG, OBSTACLE)
    b = spec.region("b")
    colour = np.array(pixel(b.area.cx + 0.2, b.area.cy))  # off the name label
    blended = 0.41 * np.array(BG) + 0.59 * np.array(b.color)  # alpha 150 / 255 over the floor
    assert np.abs(colour - blended).max() <= 2
    assert pixel(2.2, 1.5) == BG  # free floor


def test_cli_png(tmp_path: Path) -> None:
    out = tmp_path / "arena.png"
    assert main(["render", str(CASE2), "-o", str(out)]) == 0
    assert Image.open(out).size[0] > 100


def test_cli_rollout_gif(tmp_path: Path) -> None:
    out = tmp_path / "roll.gif"
    assert main(["render", str(CASE2), "--rollout", "5", "-o", str(out)]) == 0
    assert Image.open(out).n_frames == 6


def test_cli_planner_rollout(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "plan.gif"
    assert main(["render", str(ROOT / "tasks" / "case1.yaml"), "--rollout", "300",
                 "--policy", "planner", "--size", "120", "-o", str(out)]) == 0
    assert "success True" in capsys.readouterr().out


def test_cli_bad_task_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(CASE2.read_text().replace("radius: 0.15", "radius: -1"))
    assert main(["render", str(bad), "-o", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:" in err and "robot.radius" in err and "Traceback" not in err


def test_cli_rollout_needs_gif(tmp_path: Path) -> None:
    assert main(["render", str(CASE2), "--rollout", "3", "-o", str(tmp_path / "x.png")]) == 2


def test_check_env_with_render() -> None:
    from gymnasium.utils.env_checker import check_env

    from fspo.arena.env import ArenaEnv

    env = ArenaEnv(load_task(CASE2), render_mode="rgb_array", render_size=200)
    check_env(env)  # includes the render check
    env.close()
