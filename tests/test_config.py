"""The training config: algorithm variants decided once, the vector rule, arena options, and
its validation (every error of a file at once, with its line; overrides naming their flag)."""

from __future__ import annotations

import pytest

from fspo.arena.options import OPTION_NAMES, ArenaOptions
from fspo.config import (
    ALGOS,
    FIELDS,
    VARIANTS,
    ConfigError,
    TrainConfig,
    config_from_mapping,
    load_config,
    resolve_vector,
    settings_of,
    with_overrides,
)


@pytest.mark.parametrize(
    ("algo", "baseline", "divergence", "cost", "rule", "lagrangian"),
    [
        ("fspo_m", True, True, True, "manual", False),
        ("fspo_n", True, True, True, "learned", False),
        ("spo_m", False, False, True, "manual", False),
        ("spo_n", False, False, True, "learned", False),
        ("ppo_lag", False, False, False, "manual", True),
        ("ppo", False, False, False, "manual", False),
    ],
)
def test_variant_flags_follow_the_paper(algo, baseline, divergence, cost, rule, lagrangian):
    # Sec. IV-A.2: SPO = FSPO without the divergence projection; _M / _N the multiplier rule
    v = TrainConfig(algo=algo).variant
    assert (v.uses_baseline, v.projects_divergence, v.projects_cost, v.multiplier_rule,
            v.lagrangian) == (baseline, divergence, cost, rule, lagrangian)


def test_every_algorithm_choice_has_its_variant():
    # the choices of `algo` (a Literal, spelled out for mypy) and VARIANTS are written apart
    assert sorted(ALGOS) == sorted(VARIANTS)


@pytest.mark.parametrize(
    ("vector", "workers", "envs", "cores", "expected"),
    [
        ("auto", 2, 8, 2, "sync"),  # 2 workers + the trainer on 2 cores: sync measured faster
        ("auto", 2, 8, 3, "async"),
        ("auto", 2, 1, 16, "sync"),  # one env: nothing to spread
        ("auto", 1, 8, 16, "sync"),
        ("async", 2, 8, 2, "async"),  # asked for explicitly
        ("sync", 2, 8, 16, "sync"),
    ],
)
def test_vector_rule(vector, workers, envs, cores, expected):
    cfg = TrainConfig(vector=vector, num_workers=workers, num_envs=envs, num_minibatches=1)
    assert resolve_vector(cfg, cores=cores) == expected


def test_arena_options_have_one_set_of_defaults():
    cfg, opts = TrainConfig(), ArenaOptions()
    assert cfg.arena_options() == opts
    assert all(getattr(cfg, name) == getattr(opts, name) for name in OPTION_NAMES)


def test_shaping_gamma_none_means_the_learners_gamma():
    assert TrainConfig(shaping_gamma=None, gamma=0.97).arena_options().shaping_gamma == 0.97


def test_failure_potential_reaches_the_arena_options_and_refuses_other_words():
    assert TrainConfig().arena_options().failure_potential == "auto"
    changes, flags = settings_of(["failure_potential=zero"])
    cfg = with_overrides(TrainConfig(), changes, flags)
    assert cfg.arena_options().failure_potential == "zero"
    refused = "--set failure_potential: 'none' is not one of auto, kept, zero"
    with pytest.raises(ConfigError, match=refused):
        with_overrides(TrainConfig(), {"failure_potential": "none"},
                       {"failure_potential": "--set failure_potential"})
    with pytest.raises(ValueError, match="failure_potential 'none' is not one of auto, kept, zero"):
        ArenaOptions(failure_potential="none")  # type: ignore[arg-type]


# -- validation: every error of a file at once, naming its line -------------------------------


def write(tmp_path, text: str):
    p = tmp_path / "cfg.yaml"
    p.write_text(text)
    return p


def test_config_file_reports_every_error_with_its_line(tmp_path):
    p = write(tmp_path, "num_steps: 64\ngamma: 1.5\nalgo: fspo\nclip_epsilon: 0.1\n")
    with pytest.raises(ConfigError) as exc:
        load_config(p)
    assert str(exc.value).splitlines() == [
        f"{p}: 3 errors",
        f"{p}:2: gamma: must be in (0, 1), got 1.5",
        f"{p}:3: algo: 'fspo' is not one of fspo_m, fspo_n, spo_m, spo_n, ppo_lag, ppo, cpo, "
        "pcpo, space, sac_lag, rcrl; "
        "did you mean 'fspo_n'?",
        f"{p}:4: clip_epsilon: unknown key; did you mean 'clip_eps'?",
    ]


def test_config_types_are_not_coerced(tmp_path):
    p = write(tmp_path, "seed: '3'\nguide: 1\nhidden: [64, -1]\nh_c: .inf\n")
    with pytest.raises(ConfigError) as exc:
        load_config(p)
    assert str(exc.value).splitlines()[1:] == [
        f"{p}:1: seed: expected a whole number, got str '3'",
        f"{p}:2: guide: expected true or false, got int 1",
        f"{p}:3: hidden[1]: must be > 0, got -1",
        f"{p}:4: h_c: must be a finite number, got inf",
    ]


def test_cross_field_error_names_the_key(tmp_path):
    p = write(tmp_path, "num_envs: 3\nnum_steps: 5\nnum_minibatches: 2\n")
    with pytest.raises(ConfigError, match=rf"^{p}:3: num_minibatches: num_steps \* num_envs = 15 "
                       "is not divisible by num_minibatches = 2$"):
        load_config(p)


def test_config_file_values_and_empty_file(tmp_path):
    cfg = load_config(write(tmp_path, "hidden: [32]\ntotal_steps: 2.0e+3\nh_c: null\n"))
    assert (cfg.hidden, cfg.total_steps, cfg.h_c) == ((32,), 2000, None)
    assert load_config(write(tmp_path, "# nothing\n")) == TrainConfig()


def test_broken_yaml_config_names_the_line(tmp_path):
    p = write(tmp_path, "gamma: 0.9\nlr: [1\n")
    with pytest.raises(ConfigError, match=rf"^{p}:\d+: broken YAML"):
        load_config(p)


def test_keyword_construction_and_replace_are_validated():
    with pytest.raises(ConfigError) as exc:
        TrainConfig(num_envs=0, lr="fast")
    assert str(exc.value).splitlines() == [
        "TrainConfig: 2 errors", "TrainConfig: num_envs: must be >= 1, got 0",
        "TrainConfig: lr: expected a number, got str 'fast'"]
    with pytest.raises(ConfigError, match="gae_lambda: must be in \\[0, 1\\], got 2"):
        TrainConfig().replace(gae_lambda=2.0)
    cfg = TrainConfig().replace(algo="ppo", hidden=[8])
    assert (cfg.algo, cfg.hidden, cfg.uses_baseline) == ("ppo", (8,), False)


def test_to_dict_round_trips_through_yaml():
    import yaml

    cfg = TrainConfig(hidden=(16, 8), h_c=30.0, algo="spo_n")
    data = cfg.to_dict()
    assert data["hidden"] == [16, 8] and list(data) == list(FIELDS)
    assert config_from_mapping(yaml.safe_load(yaml.safe_dump(data))) == cfg


def test_overrides_name_their_flag():
    changes, flags = settings_of(["gamma=0.9", "hidden=[128, 128]", "h_c=null", "lr=fast"])
    assert changes == {"gamma": 0.9, "hidden": [128, 128], "h_c": None, "lr": "fast"}
    with pytest.raises(ConfigError) as exc:
        with_overrides(TrainConfig(), {**changes, "num_envs": 0},
                       {**flags, "num_envs": "--envs"})
    assert str(exc.value).splitlines() == [
        "command line: 2 errors", "--envs: must be >= 1, got 0",
        "--set lr: expected a number, got str 'fast'"]
    with pytest.raises(ConfigError, match="--set gamma: expected KEY=VALUE"):
        settings_of(["gamma"])


def test_every_task_shapes_with_the_configs_discount_an_ldba_one_too(tmp_path):
    """No rule of the task's kind: patrol (an LDBA) and case2 (a reward machine) both shape
    with shaping_gamma's 0.999 unless the config says otherwise; h_c is the task's limit."""
    from pathlib import Path

    from fspo.config import resolve_cost_limit

    tasks = Path(__file__).resolve().parents[1] / "tasks"
    patrol = resolve_cost_limit(TrainConfig(task=str(tasks / "patrol.yaml")))
    assert patrol.shaping_gamma == 0.999 and patrol.arena_options().shaping_gamma == 0.999
    assert patrol.h_c == 2200.0
    told = resolve_cost_limit(TrainConfig(task=str(tasks / "patrol.yaml"), shaping_gamma=None))
    assert told.arena_options().shaping_gamma == 0.99  # null: the learner's gamma
    case2 = resolve_cost_limit(TrainConfig(task=str(tasks / "case2.yaml")))
    assert case2.shaping_gamma == 0.999 and case2.h_c == 500.0
    assert resolve_cost_limit(TrainConfig(h_c=7.0, task=str(tasks / "case2.yaml"))).h_c == 7.0


def test_aids_none_takes_out_the_map_knowledge():
    """Issue 14's unaided protocol: no guide, the straight-line distance, no halo; the rest of
    the arena options as configured."""
    unaided = TrainConfig(aids="none", distance_weight=30.0, region_halo=True).arena_options()
    assert (unaided.guide, unaided.distance, unaided.halo_weight) == (False, "euclidean", 0.0)
    assert not unaided.region_halo
    assert TrainConfig(region_halo=True).arena_options().region_halo
    assert unaided.shaping == "rm+distance" and unaided.distance_weight == 30.0
    assert TrainConfig().arena_options() == ArenaOptions()  # "map", the default


@pytest.mark.parametrize(("algo", "refused"), [("sac_lag", True), ("rcrl", True),
                                               ("ppo_lag", False), ("fspo_m", False)])
def test_keep_best_is_for_the_on_policy_algorithms(algo, refused):
    if refused:
        with pytest.raises(ConfigError, match=f"keep: best is for the on-policy algorithms, "
                                              f"not {algo}"):
            TrainConfig(algo=algo, keep="best")
    else:
        assert TrainConfig(algo=algo, keep="best").keep == "best"


@pytest.mark.parametrize(("algo", "refused"), [("sac_lag", "lambda"), ("rcrl", "lambda"),
                                               ("ppo_lag", None), ("fspo_m", "none"),
                                               ("ppo", "none"), ("cpo", "none")])
def test_lambda_anneal_and_hold_are_for_the_runs_own_ppo_lagrangian(algo, refused):
    # the pi_B phases read baseline_lambda_anneal / baseline_lambda_hold, whatever the algorithm
    assert TrainConfig(algo=algo, baseline_lambda_anneal=0.5).baseline_lambda_anneal == 0.5
    assert TrainConfig(algo=algo, baseline_lambda_hold=True).baseline_lambda_hold
    if refused == "lambda":
        with pytest.raises(ConfigError, match=f"lambda_anneal anneals PPO-Lagrangian's lambda; "
                                              f"{algo}'s lambda does not read it"):
            TrainConfig(algo=algo, lambda_anneal=0.5)
        with pytest.raises(ConfigError, match=f"lambda_hold holds PPO-Lagrangian's lambda; "
                                              f"{algo}'s lambda does not read it"):
            TrainConfig(algo=algo, lambda_hold=True)
    elif refused == "none":  # a silent no-op would be a trap: say where the pi_B's setting is
        with pytest.raises(ConfigError, match=f"lambda_anneal anneals the lambda of the run's "
                                              f"own ppo_lag; {algo} has none: leave it null, or "
                                              "set baseline_lambda_anneal"):
            TrainConfig(algo=algo, lambda_anneal=0.5)
        with pytest.raises(ConfigError, match=f"lambda_hold holds the lambda of the run's own "
                                              f"ppo_lag; {algo} has none: leave it false, or "
                                              "set baseline_lambda_hold"):
            TrainConfig(algo=algo, lambda_hold=True)
    else:
        assert TrainConfig(algo=algo, lambda_anneal=0.5).lambda_anneal == 0.5
        assert TrainConfig(algo=algo, lambda_hold=True).lambda_hold
    with pytest.raises(ConfigError, match="lambda_anneal"):
        TrainConfig(algo=algo, lambda_anneal=1.5)  # a share of the phase


def test_the_command_lines_config_carries_what_was_given_and_leaves_the_rest(tmp_path):
    """`fspo train TASK` builds its config through with_overrides (the task is a change): a
    config file's keys and --set reach the run, the rest stay defaults and are not marked as
    given (until this stop every field was, and a rule on what the user had not set never ran
    from the command line)."""
    import argparse
    from pathlib import Path

    from cli.train import FIELD_FLAGS, _config
    from fspo.config import resolve_cost_limit

    patrol = str(Path(__file__).resolve().parents[1] / "tasks" / "patrol.yaml")

    def config(*settings: str, config: str | None = None) -> TrainConfig:
        args = argparse.Namespace(task=patrol, config=config, settings=list(settings),
                                  **{name: None for name in FIELD_FLAGS.values()})
        return resolve_cost_limit(_config(args))

    assert config().model_fields_set == {"task", "h_c"}
    assert config().arena_options().shaping_gamma == 0.999
    assert config("shaping_gamma=null", "gamma=0.95").arena_options().shaping_gamma == 0.95
    told = tmp_path / "told.yaml"
    told.write_text("shaping_gamma: 0.9\nlr: 0.001\n")
    got = config("seed=3", config=str(told))
    assert got.model_fields_set == {"task", "h_c", "shaping_gamma", "lr", "seed"}
    assert (got.shaping_gamma, got.lr, got.seed) == (0.9, 0.001, 3)


def test_replace_and_overrides_keep_which_fields_were_given():
    base = TrainConfig(lr=1e-3)
    assert base.model_fields_set == {"lr"}
    assert base.replace(gamma=0.9).model_fields_set == {"lr", "gamma"}
    over = with_overrides(base, {"seed": 3}, {"seed": "--seed"})
    assert over.model_fields_set == {"lr", "seed"} and over.lr == 1e-3 and over.seed == 3
    assert over.replace(seed=4) == TrainConfig(lr=1e-3, seed=4)  # same values as built anew
