"""training.lbfgs: L-BFGS with the inverse-Hessian product in compact form, against
torch.optim.LBFGS (the same iteration in float64) and a float64 two-loop oracle written here."""
import pytest
import torch

from contact_estimator.data.protocol import build_dataset
from contact_estimator.training.config import training_config
from contact_estimator.training.lbfgs import CompactLBFGS, CompactMemory
from contact_estimator.training.stages import lbfgs_class
from contact_estimator.training.trainer import train_model, train_stage1


def _two_loop(g, pairs, gamma):
    """-H g by the two-loop recursion (Nocedal & Wright, Algorithm 7.4), in float64; pairs
    oldest first."""
    q = g.double().clone()
    alphas = []
    for s, y in reversed(pairs):
        rho = 1.0 / float(y.double() @ s.double())
        a = rho * float(s.double() @ q)
        q -= a * y.double()
        alphas.append((rho, a))
    r = gamma * q
    for (s, y), (rho, a) in zip(pairs, reversed(alphas)):
        b = rho * float(y.double() @ r)
        r += (a - b) * s.double()
    return -r


@pytest.mark.parametrize('noise', [0.0, 1e-3])
def test_the_direction_is_the_two_loop_one_through_the_ring_and_rejected_pairs(noise):
    """float32 history, a gradient sequence of an ill-conditioned quadratic (noisy or not) so
    that y = g - g_prev as in a run: more iterations than the history holds (the ring wraps),
    and one pair with s.y <= 1e-10 that L-BFGS must not store. Each direction agrees with the
    float64 oracle to float32 rounding and is a descent direction."""
    gen = torch.Generator().manual_seed(0)
    n, m = 3000, 5
    a = torch.rand(n, generator=gen) ** 3 * 100 + 0.01
    x = torch.randn(n, generator=gen)
    g_prev = a * x
    mem = CompactMemory(n, m, x)
    d, t = -0.01 * g_prev, 1.0
    pairs, gamma, worst = [], 1.0, 0.0
    for k in range(3 * m):
        if k == 7:          # a step along which the gradient does not change: rejected
            g = g_prev.clone()
        else:
            x = x + t * d
            g = a * x + noise * torch.randn(n, generator=gen)
        s, y = d * t, g - g_prev
        if float(y @ s) > 1e-10:
            pairs = (pairs + [(s, y)])[-m:]
            gamma = float(y.double() @ s.double()) / float(y.double() @ y.double())
        d = mem.next_direction(g, g_prev, d, t)
        ref = _two_loop(g, pairs, gamma)
        worst = max(worst, float((d.double() - ref).norm() / ref.norm()))
        assert float(d @ g) < 0
        g_prev = g
    assert len(mem) == m
    assert worst < 1e-4


def _rosenbrock(x):
    return (100 * (x[1:] - x[:-1] ** 2) ** 2 + (1 - x[:-1]) ** 2).sum()


def _run(cls, line_search, max_iter, history=4, steps=1, **kw):
    x = torch.linspace(-1.5, 1.2, 40, dtype=torch.float64).requires_grad_()
    opt = cls([x], lr=1.0, max_iter=max_iter, history_size=history,
              line_search_fn=line_search, **kw)

    def closure():
        opt.zero_grad()
        loss = _rosenbrock(x)
        loss.backward()
        return loss
    for _ in range(steps):      # a later step() goes on from the state (history included)
        opt.step(closure)
    state = opt.state[x]
    return x.detach(), state['n_iter'], state['func_evals'], float(_rosenbrock(x.detach()))


@pytest.mark.parametrize('line_search', ['strong_wolfe', None])
def test_in_float64_it_follows_torch_lbfgs_iterate_for_iterate(line_search):
    """The same iteration as torch.optim.LBFGS (steps, line search, counters): in float64 the
    two agree to rounding over 60 iterations with a history of 4 (wrapped many times)."""
    ours = _run(CompactLBFGS, line_search, 60)
    theirs = _run(torch.optim.LBFGS, line_search, 60)
    assert ours[1:3] == theirs[1:3]
    assert torch.allclose(ours[0], theirs[0], rtol=1e-6, atol=1e-8)
    assert ours[3] < _rosenbrock(torch.linspace(-1.5, 1.2, 40, dtype=torch.float64))


def test_a_second_step_goes_on_from_the_stored_state_as_torch_does():
    ours = _run(CompactLBFGS, 'strong_wolfe', 15, steps=3)
    theirs = _run(torch.optim.LBFGS, 'strong_wolfe', 15, steps=3)
    assert ours[1] == theirs[1] == 45 and ours[2] == theirs[2]
    assert torch.allclose(ours[0], theirs[0], rtol=1e-6, atol=1e-8)


def test_stopping_rules_are_torch_lbfgs_ones():
    """A max_eval stop ends at the same counts as torch's; a gradient-tolerance stop, after
    some 170 iterations of rounding apart, within an iteration or two of torch's, both at the
    minimum."""
    ours = _run(CompactLBFGS, 'strong_wolfe', 2000, max_eval=30)
    theirs = _run(torch.optim.LBFGS, 'strong_wolfe', 2000, max_eval=30)
    assert ours[1:3] == theirs[1:3] and ours[2] <= 30
    ours = _run(CompactLBFGS, 'strong_wolfe', 2000, tolerance_grad=1e-5)
    theirs = _run(torch.optim.LBFGS, 'strong_wolfe', 2000, tolerance_grad=1e-5)
    assert abs(ours[1] - theirs[1]) <= 2 and ours[1] < 2000
    assert ours[3] < 1e-6 and theirs[3] < 1e-6


def test_stage3_direction_selects_the_optimiser_and_refuses_an_unknown_one(small):
    """schedule.stage3.direction: compact trains stage 3 with CompactLBFGS (a lower loss than
    before it, as two_loop); an unknown value is refused with the key named, before stage 1."""
    data, dcfg = small
    ds = build_dataset(data, 'sparse', 0.01, 'interp', seed=0, dataset_cfg=dcfg)

    def stage3(direction):
        cfg = training_config('quick', overrides={'schedule': {
            'stage1': {'epochs': 20}, 'stage2': {'epochs': 5},
            'stage3': {'max_iter': 30, 'direction': direction}}})
        return train_model(ds, 'pinn', cfg, seed=0, progress=False).history['stage3']

    for direction in ('compact', 'two_loop'):
        h = stage3(direction)
        assert h['n_iter'] > 5 and h['loss_after'] < h['loss_before']
        # CompactLBFGS times its directions (a part of the stage outside the objective)
        if direction == 'compact':
            assert 0 < h['direction_s'] < h['seconds'] - h['objective_s']
        else:
            assert 'direction_s' not in h
    with pytest.raises(ValueError, match='schedule.stage3.direction'):
        stage3('three_loop')
    # refused before anything trains: here before the dataset is even read
    bad = training_config('quick', overrides={'schedule': {'stage3': {'direction': 'x'}}})
    with pytest.raises(ValueError, match="schedule.stage3.direction 'x'"):
        train_model(None, 'pinn', bad, seed=0, progress=False)
    with pytest.raises(ValueError, match="schedule.stage3.direction 'x'"):
        train_stage1(None, bad, seed=0, progress=False)


@pytest.mark.parametrize('key, value', [('history_size', 0), ('history_size', -3),
                                        ('history_size', 2.5), ('restarts', -1),
                                        ('restarts', True)])
def test_stage3_history_size_and_restarts_are_checked_before_stage1(key, value):
    """A curvature history below one pair (torch's LBFGS would fail at its first step, hours in)
    or negative restarts are refused with the key named, before any data is read."""
    bad = training_config('quick', overrides={'schedule': {'stage3': {key: value}}})
    with pytest.raises(ValueError, match=f'schedule.stage3.{key} {value!r}: expected an integer'):
        train_model(None, 'pinn', bad, seed=0, progress=False)
    with pytest.raises(ValueError, match=f'schedule.stage3.{key}'):
        train_stage1(None, bad, seed=0, progress=False)
    assert lbfgs_class({key: 1}) is torch.optim.LBFGS
