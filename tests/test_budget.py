"""fspo.budget: a constrained run trains past total_steps while its recent J^C (over its last
extend_episodes episodes) is above h_C, up to extend_factor x total_steps; decisions by hand."""

from __future__ import annotations

import math

import pytest

from fspo.budget import Budget
from fspo.config import ConfigError, TrainConfig


def budget(algo: str = "fspo_m", h_c: float | None = 10.0, **kw) -> Budget:
    cfg = TrainConfig(**{"algo": algo, "total_steps": 100, "extend_factor": 3.0,
                         "extend_episodes": 4, **kw})
    return Budget(cfg, h_c)


class Rows:
    """updates.csv rows as the trainer makes them: J^C and the cumulative episode count."""

    def __init__(self, b: Budget) -> None:
        self.b, self.total = b, 0

    def __call__(self, j_c: float, ended: int) -> None:
        self.total += ended
        self.b.observe({"J_C": j_c, "episodes": self.total})


def test_before_total_steps_always_goes_on() -> None:
    b = budget()
    Rows(b)(1e9, 5)
    assert b.goes_on(0) and b.goes_on(99)


def test_the_window_is_weighted_by_episodes_and_holds_at_least_extend_episodes() -> None:
    b = budget()
    row = Rows(b)
    row(20.0, 1)
    row(14.0, 2)  # 3 episodes: (20 + 2 x 14) / 3 = 16 > 10
    assert math.isclose(b.mean(), 16.0) and b.goes_on(100) and b.goes_on(299)
    assert not b.goes_on(300)  # the cap: 3 x 100
    row(4.0, 3)  # the newest two hold 5 >= 4 episodes: (2 x 14 + 3 x 4) / 5 = 8
    assert len(b.recent) == 2 and math.isclose(b.mean(), 8.0) and not b.goes_on(150)
    row(30.0, 4)  # 4 episodes alone are enough: 30 > 10
    assert list(b.recent) == [(30.0, 4)] and b.goes_on(150)


def test_an_update_in_which_no_episode_ended_adds_nothing() -> None:
    """The learner repeats its last J^C when no episode ended; counting the repeat would
    weigh those episodes twice."""
    b = budget()
    row = Rows(b)
    row(50.0, 1)
    row(50.0, 0)  # repeated value, no episode
    row(math.nan, 2)
    b.observe({"episodes": row.total})
    row(2.0, 3)  # (50 + 3 x 2) / 4 = 14
    assert list(b.recent) == [(50.0, 1), (2.0, 3)] and math.isclose(b.mean(), 14.0)


def test_the_limit_itself_is_met() -> None:
    b = budget()
    Rows(b)(10.0, 4)
    assert not b.goes_on(100)  # J^C <= h_C holds at equality


def test_unconstrained_runs_and_factor_one_never_extend() -> None:
    for b in (budget(algo="ppo"), budget(h_c=None), budget(extend_factor=1.0)):
        Rows(b)(1e6, 4)
        assert b.goes_on(99) and not b.goes_on(100)


def test_constrained_families_extend() -> None:
    for algo in ("fspo_m", "spo_n", "ppo_lag", "cpo", "pcpo", "space", "sac_lag", "rcrl"):
        b = budget(algo=algo)
        Rows(b)(11.0, 4)
        assert b.goes_on(100), algo


def test_notes_once_and_what_ended_it() -> None:
    b = budget()
    row = Rows(b)
    assert b.extension_note(50) is None and b.end_note(100) is None  # not extended
    row(30.0, 2)
    row(20.0, 2)
    note = b.extension_note(100)
    assert note is not None and "mean J^C 25.0 > h_C 10 over the last 4 episodes" in note
    assert "at most to 300" in note
    assert b.extension_note(102) is None  # once
    assert "at the cap, 300 steps" in (b.end_note(300) or "")
    row(1.0, 4)
    assert b.end_note(180) == "constraint met after 180 steps; stopping"


def test_state_round_trip() -> None:
    b = budget()
    row = Rows(b)
    row(30.0, 1)
    row(20.0, 2)
    b.extension_note(100)
    c = budget()
    c.load_state_dict(b.state_dict())
    assert list(c.recent) == [(30.0, 1), (20.0, 2)] and c.announced and c.goes_on(100)
    c.observe({"J_C": 0.0, "episodes": 3 + 4})  # 4 new episodes, counted from the saved 3
    assert list(c.recent) == [(0.0, 4)]
    d = budget()
    d.load_state_dict({})  # a checkpoint from before fspo.budget
    assert list(d.recent) == [] and not d.announced and not d.goes_on(100)


def successes(*flags: int) -> list[dict[str, float]]:
    return [{"success": f} for f in flags]


def test_stop_completion_ends_a_phase_once_its_last_100_episodes_hold_it() -> None:
    b = budget(algo="ppo", stop_completion=0.9, total_steps=10_000)
    b.observe_episodes(successes(*[1] * 99))  # 99 episodes: no verdict yet
    assert b.goes_on(5_000)
    b.observe_episodes(successes(0))  # 100: 99 of them complete
    assert not b.goes_on(5_000)
    assert b.end_note(5_120) == ("stopped at 5,120 of 10,000 steps: the last 100 episodes "
                                 "completed 99% (>= 90%, stop_completion)")


def test_stop_completion_counts_only_the_last_100() -> None:
    b = budget(algo="ppo", stop_completion=0.9, total_steps=10_000)
    b.observe_episodes(successes(*[0] * 11, *[1] * 89))  # 89 of 100
    assert b.goes_on(5_000)
    b.observe_episodes(successes(1))  # the oldest failure drops out: 90 of the last 100
    assert not b.goes_on(5_000)


@pytest.mark.parametrize(("algo", "flag"), [("ppo", 1), ("ppo_lag", 0)])
def test_without_stop_completion_or_give_up_a_phase_runs_its_budget(algo, flag) -> None:
    """Neither all successes nor all failures end a phase early without its criterion."""
    b = budget(algo=algo, total_steps=10_000)
    b.observe_episodes(successes(*[flag] * 200))
    assert b.goes_on(9_999) and not b.goes_on(10_000) and b.end_note(10_000) is None


def test_stop_completion_window_round_trip() -> None:
    a = budget(algo="ppo", stop_completion=0.5, total_steps=10_000)
    a.observe_episodes(successes(*[1, 0] * 49, 0))
    b = budget(algo="ppo", stop_completion=0.5, total_steps=10_000)
    b.load_state_dict(a.state_dict())
    assert b.goes_on(1) and a.goes_on(1)  # 49 of 99: no verdict
    for x in (b, a):
        x.observe_episodes(successes(1))  # 50 of 100
    assert not a.goes_on(1) and not b.goes_on(1)


@pytest.mark.parametrize("algo", ["ppo", "ppo_lag"])
def test_baseline_stop_is_the_reward_only_baselines_stop_completion_only(tmp_path, algo) -> None:
    """The reward-only baseline stops once competent; PPO-Lagrangian (whose later episodes buy
    safety) and the main phase do not."""
    import yaml
    from test_trainer import toy_config

    from fspo.trainer import train

    cfg = toy_config(algo="fspo_m", baseline_algo=algo, baseline_stop=0.8)
    train(cfg, tmp_path, log=lambda s: None)
    base = yaml.safe_load((tmp_path / "baseline" / "config.yaml").read_text())
    main = yaml.safe_load((tmp_path / "config.yaml").read_text())
    assert base["algo"] == algo
    assert base["stop_completion"] == (0.8 if algo == "ppo" else None)
    assert main["stop_completion"] is None and main["baseline_stop"] == 0.8


def test_give_up_stops_at_its_share_once_none_of_the_last_100_completed() -> None:
    b = budget(algo="ppo_lag", give_up=0.5, total_steps=10_000)
    b.observe_episodes(successes(*[0] * 150))
    assert b.goes_on(4_999)  # before half the budget: no verdict
    assert not b.goes_on(5_000)
    assert b.end_note(5_120) == ("gave up at 5,120 of 10,000 steps: none of the last 100 "
                                 "episodes completed the task (give_up)")


def test_give_up_one_completion_in_the_last_100_keeps_a_phase_going() -> None:
    b = budget(algo="ppo_lag", give_up=0.5, total_steps=10_000)
    b.observe_episodes(successes(1, *[0] * 99))  # the success is the oldest of the 100
    assert b.goes_on(5_000) and b.goes_on(9_999) and not b.goes_on(10_000)
    assert b.end_note(10_000) is None  # it ran to total_steps
    b.observe_episodes(successes(0))  # now out of the window
    assert not b.goes_on(9_999)


def test_give_up_with_no_episode_ended_counts_as_none_completed() -> None:
    b = budget(algo="ppo_lag", give_up=0.25, total_steps=1_000)
    assert b.goes_on(249) and not b.goes_on(250)
    assert "none of the last 0 episodes" in b.end_note(250)


def test_give_up_window_round_trip() -> None:
    a = budget(algo="ppo_lag", give_up=0.5, total_steps=10_000)
    a.observe_episodes(successes(*[0] * 99, 1))
    b = budget(algo="ppo_lag", give_up=0.5, total_steps=10_000)
    b.load_state_dict(a.state_dict())
    assert a.goes_on(6_000) and b.goes_on(6_000)
    for x in (a, b):
        x.observe_episodes(successes(*[0] * 99))  # the success is still the oldest of 100
    assert a.goes_on(6_000) and b.goes_on(6_000)
    for x in (a, b):
        x.observe_episodes(successes(0))
    assert not a.goes_on(6_000) and not b.goes_on(6_000)


@pytest.mark.parametrize("field", ["give_up", "baseline_give_up"])
@pytest.mark.parametrize("bad", [0.0, -0.5, 1.5])
def test_give_up_outside_0_1_is_refused(field, bad) -> None:
    with pytest.raises(ConfigError, match=field):
        TrainConfig(**{field: bad})
