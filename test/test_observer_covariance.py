"""observer.covariance: the EKF's unrolled scalar measurement update equals the loop it replaced
bit for bit, and both equal the Joseph-form covariance of the partial gain diag(1, 1, 1, e, ...) K
computed in numpy (the oracle), on random covariances, channels and shares. (The time update
against the matrix product: test_observer_ekf.test_unrolled_covariance_equals_the_matrix_product.)"""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from contact_estimator.observer.covariance import downdate_loop, for_states

THETA_MAX = float(np.log(20.0))


def _spd(rng, n):
    a = rng.standard_normal((n, n)) * np.logspace(-3, 0, n)
    return (a @ a.T + 1e-6 * np.eye(n)).tolist()


@settings(max_examples=200, deadline=None, database=None)
@given(n=st.sampled_from([4, 5]), i=st.integers(0, 2), e=st.floats(0.0, 1.0), seed=st.integers(0, 2 ** 31),
       r=st.floats(1e-8, 1.0))
def test_unrolled_equals_the_loop_and_the_joseph_form(n, i, e, seed, r):
    rng = np.random.default_rng(seed)
    P = _spd(rng, n)
    x = rng.standard_normal(n).tolist()
    x[3] *= 0.1
    nu, s, w_th = float(rng.standard_normal()), P[i][i] + r, e * (2.0 - e)
    x_loop, x_fast = list(x), list(x)
    P_loop = downdate_loop(x_loop, [row[:] for row in P], i, nu, s, e, w_th, THETA_MAX)
    P_fast = for_states(n)[1](x_fast, [row[:] for row in P], i, nu, s, e, w_th, THETA_MAX)
    assert P_fast == P_loop and x_fast == x_loop          # bit for bit
    assert all(P_fast[a][c] == P_fast[c][a] for a in range(n) for c in range(n))
    # the oracle: Joseph form with G = diag(1, 1, 1, e, ...) K, K = P H^T / s
    Pn = np.array(P)
    H = np.zeros((1, n))
    H[0, i] = 1.0
    G = np.diag([1.0, 1.0, 1.0] + [e] * (n - 3)) @ (Pn @ H.T / s)
    A = np.eye(n) - G @ H
    joseph = A @ Pn @ A.T + G * r @ G.T
    np.testing.assert_allclose(np.array(P_fast), joseph, rtol=1e-9, atol=1e-12 * np.abs(Pn).max())
    x_ref = np.array(x) + (G * nu).ravel()
    x_ref[3:] = np.clip(x_ref[3:], -THETA_MAX, THETA_MAX)
    np.testing.assert_allclose(x_fast, x_ref, rtol=1e-12, atol=1e-15)


def test_theta_is_clamped_and_the_rest_is_not():
    P = np.eye(5).tolist()
    x = [0.0, 0.0, 0.0, 2.9, -2.9]
    P[3][0] = P[0][3] = 0.9
    P[4][0] = P[0][4] = -0.9
    for_states(5)[1](x, P, 0, 100.0, 1.0, 1.0, 1.0, THETA_MAX)
    assert x[0] == 100.0 and x[3] == THETA_MAX and x[4] == -THETA_MAX


def test_other_state_sizes_are_refused():
    with pytest.raises(ValueError, match='4 or 5 states'):
        for_states(6)
