"""The observer's held-out evaluation set, from a resolved config/observer_eval.yaml (numpy).

Seeded and deterministic; nothing in it is used for training or tuning:
- forcing shift: random multi-sines (offset, 2-5 terms, log-uniform frequencies up to 3 Hz,
  random phases, summed amplitude a fraction of the offset), staircases (random levels and
  dwells, short rises) and piecewise-linear ramps; step and ramp knots on the sample grid
  (commands are issued on a control tick);
- long horizons (30 s at 100 Hz); contact starting mid-stream: F = 0 and the zero state for
  0.5-3 s, then the push faded in over 0.2 s; `late` cases start the filters 10 s into a stream
  from an unknown state (the first measurement, z = 0);
- materials: each profile runs on one held-out material (zero-shot 3/6/9 or outside_1..4, in
  rotation) and one training material (in rotation); every (profile, material) at each noise level
  (independent draws) and in each data world (LuGre, and each unmodelled effect).
"""
from dataclasses import dataclass
from typing import Dict, List

import numpy as np

from contact_estimator.config import load_config
from contact_estimator.data.series import MaterialSeries
from contact_estimator.data.synthetic import noise_scale
from contact_estimator.physics.forcing import Forcing
from contact_estimator.physics.lugre import PhysicsConfig, Unmodelled
from contact_estimator.physics.materials import ZERO_SHOT, Material, load_materials, lookup
from contact_estimator.physics.pushes import Onset, PiecewiseLinear, simulate_rows


@dataclass
class Profile:
    name: str
    kind: str               # multisine | step | ramp
    forcing: object         # F_ext(t) (an Onset)
    t_contact: float


@dataclass
class Case:
    name: str
    profile: Profile
    material: Material
    group: str              # train | zero_shot | outside
    sigma: float
    world: str              # none | quadratic | hunt_crossley
    effect: Unmodelled
    seed: list
    start: int = 0          # filter start index (late start > 0)
    c0_factor: float = 1.3  # classical EKF's initial damping guess / c_n

    @property
    def late(self) -> bool:
        return self.start > 0


@dataclass
class EvalStream:
    """One case's stream: what the topics carry (MaterialSeries: t, measured, f_ext) + the truth."""
    case: Case
    series: MaterialSeries
    noise_std: np.ndarray   # (3,) per-channel noise std used


def eval_config(quick: bool = False, path=None) -> dict:
    return load_config('observer_eval', 'observer_eval.quick' if quick else None, path)


def eval_materials(cfg: dict) -> Dict[str, tuple]:
    """{name: (Material, group)} of the table plus the config's outside materials."""
    table = {m.name: (m, m.split) for m in load_materials()}
    for d in cfg['materials']['outside']:
        m = Material.from_dict({**d, 'split': ZERO_SHOT})
        table[m.name] = (m, 'outside')
    return table


def _grid(t: float, dt: float) -> float:
    return float(np.round(t / dt) * dt)


def random_multisine(rng, p: dict) -> Forcing:
    offset = rng.uniform(*p['offset'])
    n = int(rng.integers(p['n_terms'][0], p['n_terms'][1] + 1))
    freqs = np.exp(rng.uniform(np.log(p['frequency'][0]), np.log(p['frequency'][1]), n))
    w = rng.dirichlet(np.ones(n))
    total = rng.uniform(*p['amplitude']) * offset
    phases = rng.uniform(0.0, 2.0 * np.pi, n)
    return Forcing(float(offset), tuple((float(total * wi), float(f), float(ph))
                                        for wi, f, ph in zip(w, freqs, phases)))


def random_steps(rng, p: dict, t_end: float, dt: float) -> PiecewiseLinear:
    times, values, t = [0.0], [float(rng.uniform(*p['level']))], 0.0
    while t < t_end:
        t = _grid(t + rng.uniform(*p['dwell']), dt)
        times += [t, t + float(p['rise'])]
        values += [values[-1], float(rng.uniform(*p['level']))]
    return PiecewiseLinear(tuple(times), tuple(values))


def random_ramps(rng, p: dict, t_end: float, dt: float) -> PiecewiseLinear:
    times, values, t = [0.0], [float(rng.uniform(*p['first']))], 0.0
    while t < t_end:
        t = _grid(t + rng.uniform(*p['segment']), dt)
        times.append(t)
        values.append(float(rng.uniform(*p['level'])))
    return PiecewiseLinear(tuple(times), tuple(values))


def build_profiles(cfg: dict) -> List[Profile]:
    rng = np.random.default_rng([int(cfg['seed']), 1])
    t_end, dt = float(cfg['time']['t_end']), float(cfg['time']['dt'])
    makers = {'multisine': lambda p: random_multisine(rng, p),
              'step': lambda p: random_steps(rng, p, t_end, dt),
              'ramp': lambda p: random_ramps(rng, p, t_end, dt)}
    out = []
    for kind in ('multisine', 'step', 'ramp'):
        p = cfg['profiles'][kind]
        for i in range(int(p['count'])):
            prof = makers[kind](p)
            t_c = _grid(rng.uniform(*cfg['contact']['t_contact']), dt)
            out.append(Profile(f'{kind}{i:02d}', kind,
                               Onset(prof, t_c, float(cfg['contact']['rise'])), t_c))
    return out


def build_cases(cfg: dict) -> List[Case]:
    mats = eval_materials(cfg)
    held, train = cfg['materials']['held_out'], cfg['materials']['training']
    worlds = {w: PhysicsConfig.from_config(load_config('dataset', src)).unmodelled
              for w, src in cfg['worlds'].items() if src}    # null: the world is left out
    dt, c0s = float(cfg['time']['dt']), cfg['initial_damping']
    n_late, late_at = int(cfg['late_start']['count']), float(cfg['late_start']['at'])
    cases = []
    for ip, prof in enumerate(build_profiles(cfg)):
        for im, name in enumerate((held[ip % len(held)], train[ip % len(train)])):
            mat, group = lookup([m for m, _ in mats.values()], name), mats[name][1]
            for world, effect in worlds.items():
                for isg, sg in enumerate(cfg['noise']['sigmas']):
                    c0 = float(c0s[(ip + im + isg) % len(c0s)])
                    tag = f'{prof.name}/{mat.name}/s{sg:g}/{world}'
                    seed = [int(cfg['seed']), ip, im, isg]
                    cases.append(Case(tag, prof, mat, group, float(sg), world, effect, seed, 0, c0))
                    if prof.kind == 'multisine' and ip < n_late and isg == 0 and world == 'none':
                        cases.append(Case(tag + '/late', prof, mat, group, float(sg), world, effect,
                                          seed, int(round(late_at / dt)), c0))
    return cases


def simulate_cases(cases: List[Case], cfg: dict, mass: float = 1.0) -> Dict[str, EvalStream]:
    """Ground truth of every distinct (profile, material, world) in one batched RK4 run, then each
    case's noise draw (the relative noise of the project: sigma x channel std)."""
    t = float(cfg['time']['dt']) * np.arange(int(round(cfg['time']['t_end'] / cfg['time']['dt'])) + 1)
    keys, rows = [], []
    for c in cases:
        key = (c.profile.name, c.material.name, c.world)
        if key not in keys:
            keys.append(key)
            rows.append((c.material, c.profile.forcing, c.effect))
    truth = simulate_rows(rows, t, mass, int(cfg['truth_substeps']))
    by_key = {k: truth[i] for i, k in enumerate(keys)}
    streams = {}
    for c in cases:
        tr = by_key[(c.profile.name, c.material.name, c.world)]
        std = noise_scale(tr, c.sigma, 'relative')
        meas = tr + np.random.default_rng(c.seed).standard_normal(tr.shape) * std
        f = np.asarray(c.profile.forcing(t), dtype=float)
        streams[c.name] = EvalStream(c, MaterialSeries(c.material, t.copy(), meas, f, tr), std)
    return streams
