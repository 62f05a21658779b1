"""The projection solver of steps 2 and 3 (eqs. 11/16): a violated constraint is pushed toward
feasibility, a met one leaves the anchor alone, and each projection starts from a fresh
optimiser."""

from __future__ import annotations

import torch

from fspo.algos.fspo import cost_surrogate, reward_surrogate
from fspo.algos.projection import backtrack, keep_step, project
from fspo.buffer import Batch
from fspo.config import TrainConfig
from fspo.networks import GaussianActor, gaussian_log_prob


def setup(j_c: float, h_c: float):
    """A tiny actor and a batch whose cost advantage is the first action itself: C-hat falls
    as pi_theta moves the first action's mean down."""
    torch.manual_seed(0)
    actor = GaussianActor(3, 2, (8,), False, -0.5)
    obs = torch.randn(256, 3)
    with torch.no_grad():
        mean, log_std = actor(obs)
        actions = mean + torch.exp(log_std) * torch.randn_like(mean)
        logp = gaussian_log_prob(mean, log_std, actions)
    zeros = torch.zeros(256)
    adv_c = actions[:, 0] - actions[:, 0].mean()
    batch = Batch(obs, obs, actions, logp, mean, log_std, zeros, adv_c, zeros, zeros, zeros,
                  zeros)
    return actor, batch, cost_surrogate(batch, j_c, 0.0, h_c, 0.9)


def params(actor: GaussianActor) -> torch.Tensor:
    return torch.cat([p.detach().reshape(-1).clone() for p in actor.parameters()])


def cfg(**kw) -> TrainConfig:
    return TrainConfig(**{"proj_iters": 20, "proj_lr": 1e-2, "proj_target_kl": 0.5, **kw})


def test_a_violated_constraint_is_projected_toward_feasibility():
    actor, batch, c_hat = setup(j_c=2.0, h_c=1.0)
    with torch.no_grad():
        before = float(c_hat(*actor(batch.obs)))
    assert before > 0  # violated: J^C = 2 > h = 1 at the anchor
    project(actor, batch, c_hat, multiplier=1.0, cfg=cfg())
    with torch.no_grad():
        after = float(c_hat(*actor(batch.obs)))
        mean_a0 = float(actor(batch.obs)[0][:, 0].mean())
    assert after < before - 0.1
    assert mean_a0 < float(batch.mean[:, 0].mean())  # the costly action was turned down


def test_a_met_constraint_leaves_the_anchor_under_the_hinge():
    actor, batch, c_hat = setup(j_c=0.0, h_c=1.0)
    start = params(actor)
    project(actor, batch, c_hat, multiplier=5.0, cfg=cfg())
    assert torch.equal(params(actor), start)


def test_without_the_hinge_a_met_constraint_is_pushed_further():
    """hinge=False for one call (what cost_active: measured asks where J^C is over its limit
    and C-hat already reads it as met): the anchor moves, C-hat falls further below 0 and the
    costly action is turned down, while the same call under the hinge leaves it alone."""
    actor, batch, c_hat = setup(j_c=0.0, h_c=1.0)
    start = params(actor)
    with torch.no_grad():
        before = float(c_hat(*actor(batch.obs)))
    assert before < 0
    project(actor, batch, c_hat, multiplier=5.0, cfg=cfg(), hinge=True)
    assert torch.equal(params(actor), start)
    project(actor, batch, c_hat, multiplier=5.0, cfg=cfg(), hinge=False)
    with torch.no_grad():
        after = float(c_hat(*actor(batch.obs)))
        mean_a0 = float(actor(batch.obs)[0][:, 0].mean())
    assert after < before - 0.1
    assert mean_a0 < float(batch.mean[:, 0].mean())


def test_a_zero_multiplier_returns_the_anchor():
    """With multiplier 0 the objective is KL(anchor, pi_theta) alone: the anchor is the
    solution, and nothing may move (Adam would turn rounding noise into a full step)."""
    actor, batch, c_hat = setup(j_c=2.0, h_c=1.0)
    start = params(actor)
    project(actor, batch, c_hat, multiplier=0.0, cfg=cfg())
    assert torch.equal(params(actor), start)


def test_each_projection_starts_from_a_fresh_optimiser():
    """A projection's result depends on its anchor and its problem only, not on the
    projections that ran before it (no optimiser moments carried over)."""
    first, batch, c_hat = setup(j_c=2.0, h_c=1.0)
    project(first, batch, c_hat, multiplier=1.0, cfg=cfg())
    second = GaussianActor(3, 2, (8,), False, -0.5)
    second.load_state_dict(first.state_dict())
    for actor in (first, second):
        project(actor, batch, c_hat, multiplier=3.0, cfg=cfg())
    assert torch.equal(params(first), params(second))


def test_keep_step_takes_out_only_a_component_that_lowers_the_kept_objective():
    """Hand-worked: Delta = (-1, 1) against g = (1, 0) has Delta.g = -1 < 0, so the step
    becomes Delta - (-1 / 1) g = (0, 1); Delta = (1, 1) has Delta.g = 1 and is kept as it is."""
    p = [torch.nn.Parameter(torch.tensor([-1.0, 1.0]))]
    assert keep_step(p, [torch.zeros(2)], (torch.tensor([1.0, 0.0]),))
    assert torch.equal(p[0].detach(), torch.tensor([0.0, 1.0]))
    q = [torch.nn.Parameter(torch.tensor([3.0, 3.0]))]
    assert not keep_step(q, [torch.tensor([2.0, 2.0])], (torch.tensor([1.0, 0.0]),))
    assert torch.equal(q[0].detach(), torch.tensor([3.0, 3.0]))


def test_keep_step_spans_several_tensors_as_one_vector():
    """Delta = ((-2), (1, 1)), g = ((1), (1, -1)): Delta.g = -2 - 0 = -2, g.g = 3, so Delta' =
    Delta + (2/3) g = ((-4/3), (5/3, 1/3)), orthogonal to g."""
    p = [torch.nn.Parameter(torch.tensor([-2.0])), torch.nn.Parameter(torch.tensor([1.0, 1.0]))]
    g = (torch.tensor([1.0]), torch.tensor([1.0, -1.0]))
    assert keep_step(p, [torch.zeros(1), torch.zeros(2)], g)
    assert torch.allclose(p[0].detach(), torch.tensor([-4 / 3]))
    assert torch.allclose(p[1].detach(), torch.tensor([5 / 3, 1 / 3]))
    assert abs(float((p[0].detach() * g[0]).sum() + (p[1].detach() * g[1]).sum())) < 1e-6


def with_reward(batch: Batch, adv_r: torch.Tensor) -> Batch:
    return batch._replace(adv_r=adv_r)


def test_step_3_keeping_the_reward_does_not_trade_it_for_cost():
    """Reward and cost both rise with the first action: the plain projection lowers the cost
    by lowering the reward. Keeping the reward at first order (proj_backtracks None), 20
    steps of lr 1e-2 still lose some reward to curvature, less than an eighth of the plain
    projection's loss, and lower the cost far less; with the line search (8 halvings) no
    point of the segment has the reward at least the anchor's and the cost at most the
    anchor's, so the projection ends at the anchor, both unchanged."""
    results = {}
    for keep, backtracks in ((False, None), (True, None), (True, 8)):
        actor, batch, c_hat = setup(j_c=2.0, h_c=1.0)
        batch = with_reward(batch, batch.adv_c.clone())
        r_hat = reward_surrogate(batch)
        start = params(actor)
        with torch.no_grad():
            r0, c0 = float(r_hat(*actor(batch.obs))), float(c_hat(*actor(batch.obs)))
        kl, _ = project(actor, batch, c_hat, 1.0, cfg(proj_backtracks=backtracks),
                        keep=r_hat if keep else None)
        with torch.no_grad():
            results[keep, backtracks] = (float(r_hat(*actor(batch.obs))) - r0,
                                         float(c_hat(*actor(batch.obs))) - c0)
    plain, first_order, searched = results[False, None], results[True, None], results[True, 8]
    assert plain[0] < -0.05 and plain[1] < -0.05
    assert plain[0] / 8 < first_order[0] < 0 and plain[1] / 4 < first_order[1] < 0
    assert searched == (0.0, 0.0)
    assert torch.equal(params(actor), start) and kl == 0.0


class Point(torch.nn.Module):
    """An "actor" of one parameter x whose mean is x at every state."""

    def __init__(self, x: float) -> None:
        super().__init__()
        self.x = torch.nn.Parameter(torch.tensor([x]))

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.x.expand(obs.shape[0], 1), torch.zeros(obs.shape[0], 1)


def test_the_line_search_keeps_the_longest_step_that_loses_neither():
    """Hand-worked on the segment from x = 0 (start) to x = 4 (end), keep = 1 - (x - 1)^2
    (0 at the start): x = 4 gives keep -8 < 0; x = 2 gives keep 0 >= 0. With surrogate -x
    (0 at the start, -2 at x = 2) x = 2 is kept; with surrogate +x every x = 4 / 2^k > 0 raises
    it and the step is undone; with no halvings allowed only x = 4 is tried, and undone."""
    batch = Batch(*([torch.zeros(3, 1)] * 12))

    def keep(mean, log_std):
        return 1 - (mean[0, 0] - 1) ** 2

    for surrogate, tries, x in ((lambda m, s: -m[0, 0], 8, 2.0), (lambda m, s: m[0, 0], 8, 0.0),
                                (lambda m, s: -m[0, 0], 0, 0.0)):
        point = Point(4.0)
        kl, value = backtrack(point, batch, surrogate, keep, [torch.tensor([0.0])], tries,
                              (9.0, 9.0))
        assert float(point.x.detach()) == x
        # KL(N(0, 1) || N(x, 1)) = x^2 / 2
        with torch.no_grad():
            assert kl == x ** 2 / 2 and value == float(surrogate(point(batch.obs)[0], None))


def test_step_3_keeping_the_reward_still_lowers_a_cost_it_does_not_conflict_with():
    """Reward on the second action, cost on the first: lowering the cost costs no reward, so
    keeping the reward still projects toward feasibility."""
    actor, batch, c_hat = setup(j_c=2.0, h_c=1.0)
    batch = with_reward(batch, batch.actions[:, 1] - batch.actions[:, 1].mean())
    r_hat = reward_surrogate(batch)
    with torch.no_grad():
        c0 = float(c_hat(*actor(batch.obs)))
    project(actor, batch, c_hat, 1.0, cfg(), keep=r_hat)
    with torch.no_grad():
        assert float(c_hat(*actor(batch.obs))) < c0 - 0.1


def test_fspo_step_3_is_given_the_reward_surrogate_only_when_asked(tmp_path, monkeypatch):
    """The wiring: with proj_keep_reward, step 3's projection receives step 1's objective on
    the same batch (0 at the rollout's own policy: normalised advantages have mean 0), and
    step 2's never does; without it neither does."""
    from test_trainer import collect_and_update, toy_config

    import fspo.algos.fspo as fspo_module
    from fspo.trainer import Trainer

    calls: list[tuple[float | None, float]] = []
    real = fspo_module.project

    def spy(actor, batch, surrogate, multiplier, cfg, target_kl=None, keep=None, hinge=None):
        value = None
        if keep is not None:
            with torch.no_grad():
                value = float(keep(batch.mean, batch.log_std))
        calls.append((value, multiplier))
        return real(actor, batch, surrogate, multiplier, cfg, target_kl, keep, hinge)

    monkeypatch.setattr(fspo_module, "project", spy)
    for keep in (True, False):
        calls.clear()
        base = Trainer(toy_config(algo="ppo", total_steps=128), tmp_path / f"b{keep}",
                       log=lambda s: None)
        tr = Trainer(toy_config(algo="fspo_m", proj_keep_reward=keep), tmp_path / f"r{keep}",
                     baseline=base.agent.policy, log=lambda s: None)
        collect_and_update(tr)
        assert len(calls) == 2  # step 2, then step 3
        assert calls[0][0] is None
        if keep:
            assert calls[1][0] is not None and abs(calls[1][0]) < 1e-5
        else:
            assert calls[1][0] is None
        tr.envs.close()
        base.envs.close()


def test_cost_active_measured_drops_the_hinge_exactly_where_j_c_is_over_the_limit(tmp_path,
                                                                                 monkeypatch):
    """The wiring of cost_active: with J^C set to 5, step 3's projection gets hinge=False
    only with "measured" and h_C = 1 (over the limit), not at h_C = 1e6; step 2's always
    keeps the configured hinge, and "surrogate" (the default) never drops it."""
    from test_trainer import collect_and_update, toy_config

    import fspo.algos.fspo as fspo_module
    from fspo.trainer import Trainer

    hinges: list[bool | None] = []
    real = fspo_module.project

    def spy(actor, batch, surrogate, multiplier, cfg, target_kl=None, keep=None, hinge=None):
        hinges.append(hinge)
        return real(actor, batch, surrogate, multiplier, cfg, target_kl, keep, hinge)

    def j_of_five(self, collected):
        self.j_c, self.j_d = 5.0, 0.0

    monkeypatch.setattr(fspo_module, "project", spy)
    monkeypatch.setattr(fspo_module.FSPOAgent, "estimate_j", j_of_five)
    base = Trainer(toy_config(algo="ppo", total_steps=128), tmp_path / "b", log=lambda s: None)
    for active, h_c, step_3 in (("measured", 1.0, False), ("measured", 1e6, True),
                                ("surrogate", 1.0, True)):
        hinges.clear()
        tr = Trainer(toy_config(algo="fspo_m", cost_active=active, h_c=h_c),
                     tmp_path / f"{active}{h_c}", baseline=base.agent.policy,
                     log=lambda s: None)
        collect_and_update(tr)
        assert hinges == [None, step_3]
        tr.envs.close()
    base.envs.close()
