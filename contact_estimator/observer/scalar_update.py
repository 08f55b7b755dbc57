"""The EKF's scalar measurement update (observer.ekf.ContactEKF.correct), unrolled for its two
state sizes: 4 (delta, v, z, theta1) and 5 (..., theta2). python floats, the hot path.

One measured channel i with innovation nu and innovation variance s (possibly inflated by the
gate): the gain K = P[i] / s; x += K nu on (delta, v, z), x += e K nu on theta (clamped to
+-theta_max); P -= K P[i]^T, with the theta-theta block downdated by w_th = e (2 - e) only (the
partial update of the module docstring of observer.ekf: the Joseph form of the gain
diag(1, 1, 1, e, ...) K). The upper triangle is computed, the lower mirrored, so P stays exactly
symmetric. The loop form this replaces (`downdate_loop`, kept as the reference the tests compare
against) took 34k machine instructions per channel for 5 states, this one 11k (callgrind,
CPython 3.11): with two channels per sample that was a sixth of the learned observer's update.
"""

__all__ = ['downdate', 'downdate_loop']


def downdate_loop(x, P, i, nu, s, e, w_th, theta_max):
    """The reference: any state size with theta from index 3 on; P updated in place."""
    n = len(x)
    Pi = P[i][:]
    K = [p / s for p in Pi]
    for a in range(n):
        x[a] += (K[a] if a < 3 else e * K[a]) * nu
        Ka = K[a] if a < 3 else w_th * K[a]
        for c in range(a, n):
            P[a][c] = P[c][a] = P[a][c] - Ka * Pi[c]
    for a in range(3, n):
        x[a] = max(-theta_max, min(theta_max, x[a]))
    return P


def _downdate4(x, P, i, nu, s, e, w_th, theta_max):
    P0, P1, P2, P3 = P
    p0, p1, p2, p3 = P[i]
    k0, k1, k2, k3 = p0 / s, p1 / s, p2 / s, p3 / s
    x[0] += k0 * nu
    x[1] += k1 * nu
    x[2] += k2 * nu
    x[3] = max(-theta_max, min(theta_max, x[3] + e * k3 * nu))
    a00, a01, a02, a03 = P0[0] - k0 * p0, P0[1] - k0 * p1, P0[2] - k0 * p2, P0[3] - k0 * p3
    a11, a12, a13 = P1[1] - k1 * p1, P1[2] - k1 * p2, P1[3] - k1 * p3
    a22, a23 = P2[2] - k2 * p2, P2[3] - k2 * p3
    a33 = P3[3] - w_th * k3 * p3
    return [[a00, a01, a02, a03], [a01, a11, a12, a13], [a02, a12, a22, a23], [a03, a13, a23, a33]]


def _downdate5(x, P, i, nu, s, e, w_th, theta_max):
    P0, P1, P2, P3, P4 = P
    p0, p1, p2, p3, p4 = P[i]
    k0, k1, k2, k3, k4 = p0 / s, p1 / s, p2 / s, p3 / s, p4 / s
    x[0] += k0 * nu
    x[1] += k1 * nu
    x[2] += k2 * nu
    x[3] = max(-theta_max, min(theta_max, x[3] + e * k3 * nu))
    x[4] = max(-theta_max, min(theta_max, x[4] + e * k4 * nu))
    a00, a01, a02 = P0[0] - k0 * p0, P0[1] - k0 * p1, P0[2] - k0 * p2
    a03, a04 = P0[3] - k0 * p3, P0[4] - k0 * p4
    a11, a12, a13, a14 = P1[1] - k1 * p1, P1[2] - k1 * p2, P1[3] - k1 * p3, P1[4] - k1 * p4
    a22, a23, a24 = P2[2] - k2 * p2, P2[3] - k2 * p3, P2[4] - k2 * p4
    w3, w4 = w_th * k3, w_th * k4
    a33, a34, a44 = P3[3] - w3 * p3, P3[4] - w3 * p4, P4[4] - w4 * p4
    return [[a00, a01, a02, a03, a04], [a01, a11, a12, a13, a14], [a02, a12, a22, a23, a24],
            [a03, a13, a23, a33, a34], [a04, a14, a24, a34, a44]]


def downdate(n: int):
    """The update for n states (4 or 5): f(x, P, i, nu, s, e, w_th, theta_max) -> the new P, x
    updated in place."""
    if n not in (4, 5):
        raise ValueError(f'scalar_update: 4 or 5 states, got {n}')
    return _downdate4 if n == 4 else _downdate5
