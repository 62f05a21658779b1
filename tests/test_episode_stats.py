"""EpisodeStats' checkpoint round trip, and checkpoints from before issue 9, which kept
(success, safe) per recent episode only: they load with 0 accepting visits and length 1."""

from __future__ import annotations

from fspo.stats import EpisodeStats


def rows() -> list[dict]:
    return [{"success": 1, "safe": 0, "accepting_visits": 2, "length": 50},
            {"success": 0, "safe": 1, "accepting_visits": 0, "length": 30},
            {"success": 1, "safe": 1, "accepting_visits": 1, "length": 20}]


def test_state_round_trip_gives_the_same_rates():
    a = EpisodeStats(window=2)
    a.add(rows())
    b = EpisodeStats(window=2)
    b.load_state_dict(a.state_dict())
    assert b.final_rates() == a.final_rates()
    # the last two episodes: 1 of 2 complete, 2 of 2 safe, 1 visit over 50 steps
    assert a.final_rates() == {"completion_rate": 0.5, "safety_rate": 1.0, "episodes": 2,
                               "visits_per_episode": 0.5, "visits_per_100_steps": 2.0}
    assert b.training_rates() == {"completion_rate": 2 / 3, "safety_rate": 2 / 3, "episodes": 3}


def test_a_pre_issue_9_state_loads_with_no_visits():
    s = EpisodeStats(window=5)
    s.load_state_dict({"recent": [[True, False], [False, True]], "episodes": 7,
                       "all_success": 4, "all_safe": 3})
    assert list(s.recent) == [(True, False, 0, 1), (False, True, 0, 1)]
    assert s.final_rates()["visits_per_episode"] == 0.0
    assert s.training_rates() == {"completion_rate": 4 / 7, "safety_rate": 3 / 7, "episodes": 7}
