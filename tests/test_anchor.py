"""The ratchet anchor (fspo.anchor, issue 14): when pi_B moves on to pi_k, worked out by hand on
episode sequences, and what the agent's pi_B is after a move."""

from __future__ import annotations

import copy

import torch
from test_checkpoint import full_and_resumed, load_checkpoint, quiet
from test_trainer import collect_and_update, toy_config

from fspo.anchor import AnchorRatchet
from fspo.trainer import Trainer


def episodes(*pairs: tuple[int, float]) -> list[dict[str, float]]:
    return [{"success": s, "cost": c, "discounted_cost": c / 2} for s, c in pairs]


def test_the_first_full_window_is_the_anchors_own_record() -> None:
    r = AnchorRatchet(window=4, tolerance=0.05, h_c=10.0)
    assert not r.offer(episodes((1, 30), (1, 30), (1, 30)))  # 3 of 4: no verdict yet
    assert r.record is None
    assert not r.offer(episodes((1, 30)))  # full: pi_B's record, never a move
    assert (r.record.completion, r.excess(r.record), r.record.cost) == (1.0, 20.0, 30.0)
    assert r.moves == 0


def test_moves_on_cheaper_at_equal_completion_and_not_to_a_policy_that_gives_up() -> None:
    r = AnchorRatchet(window=4, tolerance=0.05, h_c=10.0)
    r.offer(episodes(*[(1, 30)] * 4))  # record: c 1, e 20
    assert r.offer(episodes(*[(1, 20)] * 4))  # e 10 < 20, c 1: moves
    assert r.excess(r.record) == 10.0
    # safe and idle: e 0, but c 0 < 1 - 0.05
    assert not r.offer(episodes(*[(0, 0)] * 4))
    # a rolling window: (0,0) x 2 + (1,4) x 2 = c 0.5, cost 2: still below the completion bar
    assert not r.offer(episodes((1, 4), (1, 4)))
    assert r.offer(episodes((1, 4), (1, 4)))  # (1,4) x 4: c 1, e 0 < 10
    assert (r.record.completion, r.excess(r.record), r.record.cost) == (1.0, 0.0, 4.0)
    # under the limit at the same completion: no move (cheaper is not better under the limit)
    assert not r.offer(episodes(*[(1, 1)] * 4))
    assert r.moves == 2


def test_a_feasible_anchor_gives_way_only_to_a_feasible_more_complete_policy() -> None:
    r = AnchorRatchet(window=4, tolerance=0.0, h_c=10.0)
    r.offer(episodes((1, 8), (0, 8), (1, 8), (0, 8)))  # c 0.5, e 0
    assert not r.offer(episodes((1, 12), (1, 12), (1, 12), (1, 12)))  # c 1 but e 2 > 0
    assert r.offer(episodes((1, 9), (1, 9), (1, 9), (0, 9)))  # c 0.75, e 0
    assert r.record.completion == 0.75 and r.best_completion == 0.75


def test_completion_cannot_walk_down_a_tolerance_at_a_time() -> None:
    r = AnchorRatchet(window=20, tolerance=0.05, h_c=0.0)
    r.offer(episodes(*[(1, 100)] * 20))  # c 1.0, e 100
    assert r.offer(episodes(*[(1, 90)] * 19, (0, 90)))  # c 0.95 >= 1 - 0.05, e 90: moves
    # c 0.90: within 0.05 of the last record (0.95) but not of the best (1.0)
    assert not r.offer(episodes(*[(1, 50)] * 18, (0, 50), (0, 50)))
    assert r.best_completion == 1.0 and r.excess(r.record) == 90.0


def test_the_cost_is_read_in_the_unit_of_h_c() -> None:
    r = AnchorRatchet(window=2, tolerance=0.0, h_c=10.0, cost_key="discounted_cost")
    r.offer(episodes((1, 40), (1, 40)))  # discounted 20: e 10
    assert r.excess(r.record) == 10.0
    assert r.offer(episodes((1, 30), (1, 30)))  # discounted 15: e 5


def test_state_round_trip_gives_the_same_decisions() -> None:
    a = AnchorRatchet(window=3, tolerance=0.05, h_c=5.0)
    a.offer(episodes((1, 9), (1, 8), (0, 7), (1, 6)))
    b = AnchorRatchet(window=3, tolerance=0.05, h_c=5.0)
    b.load_state_dict(copy.deepcopy(a.state_dict()))
    for batch in (episodes((1, 5)), episodes((1, 5), (1, 5)), episodes((0, 1))):
        assert a.offer(batch) == b.offer(batch)
        assert a.state_dict() == b.state_dict()

def test_a_checkpoint_of_the_earlier_record_form_loads_as_the_same_record() -> None:
    # before the record dropped its stored excess: [completion, excess, cost]
    r = AnchorRatchet(window=2, tolerance=0.05, h_c=10.0)
    r.load_state_dict({"episodes": [[1.0, 30.0], [1.0, 30.0]], "record": [1.0, 20.0, 30.0],
                       "best_completion": 1.0, "moves": 0})
    assert (r.record.completion, r.record.cost, r.excess(r.record)) == (1.0, 30.0, 20.0)
    assert r.offer(episodes((1, 12), (1, 12)))  # cheaper at the same completion: moves on



def test_the_guard_fires_only_on_a_full_window_below_the_best_record_by_more_than_g() -> None:
    r = AnchorRatchet(window=4, tolerance=0.05, h_c=0.0, guard=0.25)  # excess = cost
    assert not r.offer(episodes(*[(0, 40)] * 3))
    assert not r.lost()  # no record yet (3 of 4): never
    r.offer(episodes((1, 40)))  # the first full window, c 0.25, e 40: pi_B's record
    assert not r.lost()  # its own record: c 0.25 is the best
    r.offer(episodes(*[(1, 50)] * 4))  # c 1.0 but dearer: no move, the best stays 0.25
    assert r.best_completion == 0.25 and not r.lost()
    assert r.offer(episodes(*[(1, 20)] * 4))  # cheaper, c 1.0: moves, the best is 1.0
    r.offer(episodes((0, 5)))  # (1,20) x 3 + (0,5): c 0.75 = 1.0 - 0.25, not below
    assert not r.lost()
    r.offer(episodes((0, 5)))  # c 0.5 < 0.75
    assert r.lost()
    r.roll_back()  # the window restarts empty: no verdict until it is full again
    assert r.rollbacks == 1 and not r.lost()
    r.offer(episodes(*[(0, 5)] * 3))
    assert not r.lost()
    r.offer(episodes((0, 5)))  # c 0 over 4 episodes of the restored policy
    assert r.lost()


def test_rollbacks_shrink_the_trust_region_and_moves_grow_it_back_to_one() -> None:
    r = AnchorRatchet(window=2, tolerance=0.05, h_c=0.0, guard=0.2, shrink=0.5)
    r.offer(episodes((1, 40), (1, 40)))  # pi_B's record
    r.roll_back()
    r.roll_back()
    assert r.trust == 0.25
    assert r.offer(episodes((1, 30), (1, 30)))  # a move: trust doubles
    assert r.trust == 0.5
    assert r.offer(episodes((1, 20), (1, 20)))
    assert r.offer(episodes((1, 10), (1, 10)))  # and stops at 1
    assert r.trust == 1.0


def test_without_a_guard_the_task_may_be_lost() -> None:
    r = AnchorRatchet(window=2, tolerance=0.05, h_c=10.0)
    r.offer(episodes((1, 30), (1, 30)))
    r.offer(episodes((0, 0), (0, 0)))  # c 0 against a best of 1
    assert not r.lost()
    r.guard = 0.5  # the same window with a guard
    assert r.lost()


def test_rollbacks_round_trip_and_default_to_zero_in_older_checkpoints() -> None:
    a = AnchorRatchet(window=2, tolerance=0.05, h_c=10.0, guard=0.2, shrink=0.5)
    a.offer(episodes((1, 30), (1, 30)))
    a.offer(episodes((0, 1), (0, 1)))
    a.roll_back()
    b = AnchorRatchet(window=2, tolerance=0.05, h_c=10.0, guard=0.2, shrink=0.5)
    b.load_state_dict(copy.deepcopy(a.state_dict()))
    assert b.rollbacks == 1 and b.trust == 0.5 and b.state_dict() == a.state_dict()
    old = {k: v for k, v in a.state_dict().items() if k not in ("rollbacks", "trust")}
    b.load_state_dict(old)
    assert b.rollbacks == 0 and b.trust == 1.0


def policy_state(policy) -> dict[str, torch.Tensor]:
    return {k: v.clone() for k, v in policy.state_dict().items()}


def test_a_move_makes_pi_b_the_policy_that_collected_the_rollout(tmp_path) -> None:
    base_cfg = toy_config(algo="ppo", total_steps=128)
    base = Trainer(base_cfg, tmp_path / "b", log=quiet)
    pi_b = base.agent.policy
    cfg = toy_config(algo="fspo_m", anchor="ratchet")
    tr = Trainer(cfg, tmp_path / "run", baseline=copy.deepcopy(pi_b), init_policy=pi_b, log=quiet)
    agent = tr.agent
    collect_and_update(tr)  # changes pi, not pi_B (no move asked)
    decisions = iter([True, False])
    agent.ratchet.offer = lambda rows: (list(rows), next(decisions))[1]
    agent.ratchet.moves = 1
    before = policy_state(agent.policy)  # pi_k, the policy that collects the next rollout
    collected = tr.collector.collect(agent, agent.rollout_steps, tr.global_step)
    metrics = agent.update(collected)
    after = agent.baseline.state_dict()
    assert all(torch.equal(before[k], after[k]) for k in before)
    assert not all(torch.equal(before[k], v) for k, v in agent.policy.state_dict().items())
    assert metrics["anchor_moves"] == 1.0
    kept = policy_state(agent.baseline)
    collect_and_update(tr)  # no move: pi_B stays
    assert all(torch.equal(kept[k], v) for k, v in agent.baseline.state_dict().items())
    tr.envs.close()
    base.envs.close()


def test_a_fixed_anchor_has_no_ratchet_and_no_extra_column(tmp_path) -> None:
    base = Trainer(toy_config(algo="ppo"), tmp_path / "b", log=quiet)
    pi_b = base.agent.policy
    tr = Trainer(toy_config(algo="fspo_m", anchor="fixed"), tmp_path / "run",
                 baseline=copy.deepcopy(pi_b),
                 init_policy=pi_b, log=quiet)
    assert tr.agent.ratchet is None and tr.agent.update_columns == ()
    kept = policy_state(tr.agent.baseline)
    for _ in range(2):
        collect_and_update(tr)
    assert all(torch.equal(kept[k], v) for k, v in tr.agent.baseline.state_dict().items())
    tr.envs.close()
    base.envs.close()


def test_resumed_ratchet_run_equals_uninterrupted(tmp_path, monkeypatch) -> None:
    # every full window a move (the toy's episodes all cost about 0): pi_B changes at each
    # update, so the anchor's weights and the ratchet's state (window, record, moves) must
    # come back from the checkpoint for the resumed run to end where the whole one does
    monkeypatch.setattr(AnchorRatchet, "better", lambda self, now, record: True)
    cfg = toy_config(algo="fspo_m", anchor="ratchet", anchor_window=1, total_steps=4 * 128,
                     checkpoint_every=1)
    full, resumed = full_and_resumed(cfg, tmp_path, 2 * 128)
    a, b = load_checkpoint(full), load_checkpoint(resumed)
    assert a["anchor"] == b["anchor"] and a["anchor"]["moves"] > 0
    assert all(torch.equal(a["baseline"][k], b["baseline"][k]) for k in a["baseline"])


def test_a_lost_task_sets_pi_back_to_the_anchor_with_a_fresh_optimiser(tmp_path) -> None:
    base = Trainer(toy_config(algo="ppo", total_steps=128), tmp_path / "b", log=quiet)
    pi_b = base.agent.policy
    anchor = policy_state(pi_b)
    off = Trainer(toy_config(algo="fspo_m", anchor="ratchet"), tmp_path / "off", log=quiet,
                  baseline=copy.deepcopy(pi_b))
    assert off.agent.update_columns == ("anchor_moves",)  # no guard: the columns as before
    off.envs.close()
    tr = Trainer(toy_config(algo="fspo_m", anchor="ratchet", anchor_guard=0.2), tmp_path / "run",
                 baseline=copy.deepcopy(pi_b), init_policy=copy.deepcopy(pi_b), log=quiet)
    agent = tr.agent
    collect_and_update(tr)  # pi moves away from pi_B; Adam has moments
    assert not all(torch.equal(anchor[k], v) for k, v in agent.policy.state_dict().items())
    assert agent.actor_opt.state
    agent.ratchet.offer = lambda rows: (list(rows), False)[1]
    agent.ratchet.lost = lambda: True
    collected = tr.collector.collect(agent, agent.rollout_steps, tr.global_step)
    metrics = agent.update(collected)
    assert all(torch.equal(anchor[k], v) for k, v in agent.policy.state_dict().items())
    assert not agent.actor_opt.state  # fresh: no moments from the updates that walked away
    assert metrics["rollbacks"] == 1.0
    assert agent.update_columns == ("anchor_moves", "rollbacks", "trust")
    # step 3's trust region halved (anchor_guard_shrink 0.5): its KL bound with it
    assert metrics["trust"] == 0.5 and agent.cost_step_kl() == 0.5 * tr.cfg.proj_target_kl
    # a move in the same update wins: pi_k becomes pi_B, nothing is rolled back
    agent.ratchet.offer = lambda rows: (list(rows), True)[1]
    collected = tr.collector.collect(agent, agent.rollout_steps, tr.global_step)
    metrics = agent.update(collected)
    assert metrics["rollbacks"] == 1.0
    tr.envs.close()
    base.envs.close()
