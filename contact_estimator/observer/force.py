"""Pieces of the observer's discretisation: the causal reconstruction of F_ext between two force
samples and the exact z step, also across a sign change of v (python floats)."""
import math


def z_step(z0: float, v: float, h: float, v_s: float):
    """Exact z after h for constant v: z0 e^-x + v h (1 - e^-x) / x, x = |v| h / v_s.
    Returns (z1, dz1/dz0, dz1/dv); unconditionally stable for any v / v_s."""
    x = abs(v) * h / v_s
    if x < 1e-8:
        e, phi = 1.0 - x, 1.0 - 0.5 * x
    else:
        e, phi = math.exp(-x), -math.expm1(-x) / x
    sv = 1.0 if v > 0 else (-1.0 if v < 0 else 0.0)
    return z0 * e + v * h * phi, e, h * e * (1.0 - z0 * sv / v_s)


def z_split(z: float, v0: float, v1: float, vbar: float, h: float, v_s: float) -> float:
    """z over a substep in which v changes sign: v(u) = v0 + B u + C u^2 (u = s/h) through v0, v1
    with the substep's RK4 mean vbar; the exact z step on each side of the crossing."""
    C = 3.0 * (v0 + v1) - 6.0 * vbar
    B = v1 - v0 - C
    if abs(C) < 1e-12 * (abs(B) + abs(v0)):
        u = -v0 / B
    else:
        disc = max(B * B - 4.0 * C * v0, 0.0)
        q = -0.5 * (B + math.copysign(math.sqrt(disc), B))
        roots = [r for r in ((q / C) if C else 2.0, (v0 / q) if q else 2.0) if 0.0 < r < 1.0]
        u = min(roots) if roots else -v0 / (v1 - v0)
    tau = u * h
    d1 = h * u * (v0 + u * (0.5 * B + u * C / 3.0))
    z1 = z_step(z, d1 / tau, tau, v_s)[0] if tau > 0 else z
    return z_step(z1, (vbar * h - d1) / (h - tau), h - tau, v_s)[0] if tau < h else z1


FORCE_INTERP = ('cubic', 'quadratic', 'linear')


class ForceInterpolator:
    """F_ext at the midpoint of the interval between the last two force samples (None: linear),
    from the current and past samples only.

    'cubic' (default): the cubic through the last four samples (uniform dt; the parabola through
    three otherwise), midpoint error ~0.04 dt^4 |F''''|; 'quadratic': the parabola through three
    (~0.06 dt^3 |F'''|: at 3 Hz and 100 N a force error of ~0.04 N, of the order of the velocity
    noise on stiff materials, which biased c by 1-2 % in the prototype); 'linear' (dt^2/8 |F''|).
    With 'cubic' and 'quadratic' a kink detector falls back to linear where the stencil crosses a
    corner of a piecewise-linear command (a step or ramp corner on the sample grid, where a
    polynomial would overshoot; linear is exact there): one of the last two second differences
    is below 5 % of the larger, or a sign flip follows a straight segment (0, B, -B: the two corners
    of a two-sample rise), unless the last three or four second differences lie on a line (each
    third difference at most half the largest): a smooth force whose F'' crosses zero (an
    inflection). The earlier rule (one of the last two below 5 % of the other) fell back at
    inflections (e.g. -0.06 N instead of +0.001 N at the inflection of a 0.2 s onset to 90 N) and
    kept the cubic on the second corner of a two-sample rise (1/16 of the rise off: 24 N on a
    step of 258 N). A force transient faster than the force topic cannot be reconstructed by any
    causal rule (record applied_force faster, or band-limit onsets)."""

    def __init__(self, mode: str = 'cubic'):
        if mode not in FORCE_INTERP:
            raise ValueError(f'force_interp must be one of {FORCE_INTERP}, got {mode!r}')
        self.mode = mode
        self.reset()

    def reset(self):
        self.f, self.dts, self.d_hist = [], [], []

    @staticmethod
    def _corner(ds) -> bool:
        """Does the polynomial stencil cross a corner? ds: the last second differences, newest
        first (up to four)."""
        if len(ds) < 2:
            return False
        d, dp = ds[0], ds[1]
        dpp = ds[2] if len(ds) > 2 else None
        big = max(abs(x) for x in ds[:3])
        if big <= 0.0:
            return False
        small = 0.05 * big
        if not (min(abs(d), abs(dp)) < small or (dpp is not None and abs(dpp) < small and d * dp < 0.0)):
            return False
        # second differences on a line: a smooth force whose F'' crosses zero, not a corner
        line = [abs(ds[i] - 2.0 * ds[i + 1] + ds[i + 2]) <= 0.5 * big for i in range(len(ds) - 2)]
        return not (line and all(line))

    def mid(self, dt: float, f_prev: float, f_now: float):
        if self.mode == 'linear':
            return None
        fm = None
        if self.f:
            dtp, fpp = self.dts[-1], self.f[-1]
            d = 2.0 * ((f_now - f_prev) / dt - (f_prev - fpp) / dtp) / (dt + dtp)
            self.d_hist = [d] + self.d_hist[:3]
            if not self._corner(self.d_hist):
                if (self.mode == 'cubic' and len(self.f) >= 2 and abs(dtp - dt) < 1e-9 * dt
                        and abs(self.dts[-2] - dt) < 1e-9 * dt):
                    fm = 0.0625 * self.f[-2] - 0.3125 * fpp + 0.9375 * f_prev + 0.3125 * f_now
                else:
                    fm = 0.5 * (f_prev + f_now) - d * dt * dt / 8.0
        self.f = (self.f + [f_prev])[-2:]
        self.dts = (self.dts + [dt])[-2:]
        return fm
