"""The EKF's covariance algebra (observer.ekf.ContactEKF), unrolled for its two state sizes: 4
(delta, v, z, theta1) and 5 (..., theta2); python floats, the hot path.

Time update: P <- Phi P Phi^T + Q, Phi the exact Jacobian of the discrete step on the (delta, v, z)
rows (phi: those three rows; its (delta, z) and (v, z) entries are 0) and the identity on theta; Q:
the continuous white-noise densities qa (on dv/dt, integrated over dt into the (delta, v) block),
qz (z) and qth (theta's random walk, already scaled by the excitation). test_observer_ekf checks it
against the matrix product in numpy.

Measurement update of one channel i with innovation nu and innovation variance s (possibly
inflated by the gate): the gain K = P[i] / s; x += K nu on (delta, v, z), x += e K nu on theta
(clamped to +-theta_max); P -= K P[i]^T, with the theta-theta block downdated by w_th = e (2 - e)
only (the partial update of the module docstring of observer.ekf: the Joseph form of the gain
diag(1, 1, 1, e, ...) K). The upper triangle is computed, the lower mirrored, so P stays exactly
symmetric. The loop form this replaces (`downdate_loop`, kept as the reference the tests compare
against) took 34k machine instructions per channel for 5 states, this one 11k (callgrind,
CPython 3.11): with two channels per sample that was a sixth of the learned observer's update.
"""

__all__ = ['downdate_loop', 'for_states']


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


def _propagate4(phi, P, qa, qz, qth, dt):
    """P <- Phi P Phi^T + Q, 4 states (Phi: the rows of delta, v, z; identity on theta)."""
    (f00, f01, _, f03), (f10, f11, _, f13), (f20, f21, f22, f23) = phi
    (a0, a1, a2, a3), (b0, b1, b2, b3), (c0, c1, c2, c3), T3 = P
    d0, d1, d2, d3 = T3
    T0 = (f00 * a0 + f01 * b0 + f03 * d0, f00 * a1 + f01 * b1 + f03 * d1,
          f00 * a2 + f01 * b2 + f03 * d2, f00 * a3 + f01 * b3 + f03 * d3)
    T1 = (f10 * a0 + f11 * b0 + f13 * d0, f10 * a1 + f11 * b1 + f13 * d1,
          f10 * a2 + f11 * b2 + f13 * d2, f10 * a3 + f11 * b3 + f13 * d3)
    T2 = (f20 * a0 + f21 * b0 + f22 * c0 + f23 * d0, f20 * a1 + f21 * b1 + f22 * c1 + f23 * d1,
          f20 * a2 + f21 * b2 + f22 * c2 + f23 * d2, f20 * a3 + f21 * b3 + f22 * c3 + f23 * d3)
    p00 = T0[0] * f00 + T0[1] * f01 + T0[3] * f03 + qa * dt ** 3 / 3.0
    p01 = T0[0] * f10 + T0[1] * f11 + T0[3] * f13 + qa * dt * dt / 2.0
    p02 = T0[0] * f20 + T0[1] * f21 + T0[2] * f22 + T0[3] * f23
    p11 = T1[0] * f10 + T1[1] * f11 + T1[3] * f13 + qa * dt
    p12 = T1[0] * f20 + T1[1] * f21 + T1[2] * f22 + T1[3] * f23
    p22 = T2[0] * f20 + T2[1] * f21 + T2[2] * f22 + T2[3] * f23 + qz * dt
    p03, p13, p23, p33 = T0[3], T1[3], T2[3], T3[3] + qth * dt
    return [[p00, p01, p02, p03], [p01, p11, p12, p13], [p02, p12, p22, p23], [p03, p13, p23, p33]]


def _propagate5(phi, P, qa, qz, qth, dt):
    """P <- Phi P Phi^T + Q, 5 states."""
    (f00, f01, _, f03, f04), (f10, f11, _, f13, f14), (f20, f21, f22, f23, f24) = phi
    (a0, a1, a2, a3, a4), (b0, b1, b2, b3, b4), (c0, c1, c2, c3, c4), P3, P4 = P
    d0, d1, d2, d3, d4 = P3
    e0, e1, e2, e3, e4 = P4
    T0 = (f00 * a0 + f01 * b0 + f03 * d0 + f04 * e0, f00 * a1 + f01 * b1 + f03 * d1 + f04 * e1,
          f00 * a2 + f01 * b2 + f03 * d2 + f04 * e2, f00 * a3 + f01 * b3 + f03 * d3 + f04 * e3,
          f00 * a4 + f01 * b4 + f03 * d4 + f04 * e4)
    T1 = (f10 * a0 + f11 * b0 + f13 * d0 + f14 * e0, f10 * a1 + f11 * b1 + f13 * d1 + f14 * e1,
          f10 * a2 + f11 * b2 + f13 * d2 + f14 * e2, f10 * a3 + f11 * b3 + f13 * d3 + f14 * e3,
          f10 * a4 + f11 * b4 + f13 * d4 + f14 * e4)
    T2 = (f20 * a0 + f21 * b0 + f22 * c0 + f23 * d0 + f24 * e0,
          f20 * a1 + f21 * b1 + f22 * c1 + f23 * d1 + f24 * e1,
          f20 * a2 + f21 * b2 + f22 * c2 + f23 * d2 + f24 * e2,
          f20 * a3 + f21 * b3 + f22 * c3 + f23 * d3 + f24 * e3,
          f20 * a4 + f21 * b4 + f22 * c4 + f23 * d4 + f24 * e4)
    p00 = T0[0] * f00 + T0[1] * f01 + T0[3] * f03 + T0[4] * f04 + qa * dt ** 3 / 3.0
    p01 = T0[0] * f10 + T0[1] * f11 + T0[3] * f13 + T0[4] * f14 + qa * dt * dt / 2.0
    p02 = T0[0] * f20 + T0[1] * f21 + T0[2] * f22 + T0[3] * f23 + T0[4] * f24
    p11 = T1[0] * f10 + T1[1] * f11 + T1[3] * f13 + T1[4] * f14 + qa * dt
    p12 = T1[0] * f20 + T1[1] * f21 + T1[2] * f22 + T1[3] * f23 + T1[4] * f24
    p22 = T2[0] * f20 + T2[1] * f21 + T2[2] * f22 + T2[3] * f23 + T2[4] * f24 + qz * dt
    q = qth * dt
    return [[p00, p01, p02, T0[3], T0[4]], [p01, p11, p12, T1[3], T1[4]],
            [p02, p12, p22, T2[3], T2[4]], [T0[3], T1[3], T2[3], P3[3] + q, P3[4]],
            [T0[4], T1[4], T2[4], P4[3], P4[4] + q]]


def for_states(n: int):
    """(propagate, downdate) for n states (4 or 5): propagate(phi, P, qa, qz, qth, dt) -> the new
    P; downdate(x, P, i, nu, s, e, w_th, theta_max) -> the new P, x updated in place."""
    if n not in (4, 5):
        raise ValueError(f'observer.covariance: 4 or 5 states, got {n}')
    return (_propagate4, _downdate4) if n == 4 else (_propagate5, _downdate5)
