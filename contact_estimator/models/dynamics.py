"""Dynamics-form contact models: learn s_dot = f(s, F_ext, descriptor) with the LuGre structure kept
(torch), and their self-describing checkpoints.

    d delta/dt = v
    m dv/dt    = -g_theta(v, e) - k delta + F_ext + r_theta(delta, v, e)
    dz/dt      = v - |v| z / v_s
e = DescriptorEncoder(k, sigma0, mu, v_s): log-standardised descriptor -> small MLP -> tanh (c_n is
never an input). Dimensionless variables of a material: x = delta / d_ref, d_ref = F_REF / k (the
deflection of a 100 N load); for the damping terms y = v / v_ref, v_ref = F_REF OMEGA_REF / k (the
velocity of a 100 N, 1 Hz quasi-static push); for the residual y_r = v / v_res, v_res =
F_REF / sqrt(k m) (a kinetic scale); forces in units of F_REF.

- damping 'linear' (the paper's UDE): g = v c_hat(e), c_hat = s softplus(h(e)), s = exp(log_s).
- damping 'monotone': g = v c_hat(e) + F_REF (a2(e) y|y| + a3(e) y^3), a2, a3 = a_max sigmoid(.) in
  (0, a_max): odd and strictly increasing in v (dissipative, no spurious equilibria); the cap
  bounds the stiffness the terms can add.
- damping_scale 'critical' (default): c_hat, a2 and a3 above are multiplied by sqrt(k / k_ref)
  (a2, a3 divided: v_ref ~ 1/k), i.e. every damping term is in units of the critical damping
  2 sqrt(k m), relative to k_ref = the training set's geometric-mean k; the heads learn damping
  ratios. 'fixed': as written above (checkpoints written before the key load as 'fixed').
- residual_v_scale 'reference' (default): the residual's y_r = v / v_res with one v_res =
  F_REF / sqrt(k_ref m) for every material, so that a force elastic x velocity (Hunt-Crossley's
  lambda = 1.5 alpha k) is a weight alpha that does not vary with k; 'material': v_res of each
  material's k, as below (checkpoints written before the key load as 'material').
- residual: r = F_REF sum_j w_j(e) phi_j(x, y_r) over the dictionary BASIS_NAMES (products up to
  order 3 not already in g: x y and |x| y hold a Hunt-Crossley term); w_j = w_max tanh(head_j(e)) /
  s_j with s_j the rms of phi_j over the training data (`basis_scale`), the head's last layer
  zero-initialised, so r = 0 at the start; the trainer penalises the mean of (w_j s_j)^2.
Masks (`a_mask`, `w_mask`) switch terms off after pruning (training.dynamics.prune).

Everything material-specific is a handful of coefficients, so the online observer gets the learned
model as closed-form numpy (`process_coefficients`: a plain dict, which
observer.process.ProcessModel takes) at no per-sample network cost. The numpy twin of the
dictionary is observer.process.residual_basis (the tests check both against each other).

Checkpoints (`save_dynamics`/`load_dynamics`): format, format version, package version, the resolved
training config and its hash, the model's own architecture block, weights and masks, the material
table, history and provenance (bag path + sha256). `load_dynamics` refuses, naming the reason, a
file of another format or version, an altered config, weights that do not fit, or (with
`expected_config`) a config that differs.
"""
import datetime
import math
import os
from pathlib import Path
from typing import Optional, Sequence

import numpy as np
import torch
from torch import nn

from contact_estimator import __version__
from contact_estimator.config import config_hash
from contact_estimator.models.contact_model import check_identity
from contact_estimator.physics.lugre import F_REF, OMEGA_REF
from contact_estimator.physics.materials import DESCRIPTOR_KEYS, Material

FORMAT = 'contact_estimator.dynamics'
FORMAT_VERSION = 1
DAMPINGS = ('linear', 'monotone')
BASIS_NAMES = ('x*y', '|x|*y', 'x^2', 'x|x|', 'x^3', 'x^2*y')
N_BASIS = len(BASIS_NAMES)
ARCHITECTURE_DEFAULTS = {'damping': 'monotone', 'residual': True, 'dim': 16,
                         'encoder_hidden': [32, 32], 'head_hidden': [16], 's0': 100.0,
                         'a_max': 0.5, 'w_max': 1.0, 'mass': 1.0, 'damping_scale': 'critical',
                         'residual_v_scale': 'reference'}
DAMPING_SCALES = ('critical', 'fixed')
RESIDUAL_V_SCALES = ('reference', 'material')
# checkpoints written before the keys existed were trained with the earlier scales
LEGACY_ARCHITECTURE = {'damping_scale': 'fixed', 'residual_v_scale': 'material'}


def _mlp(sizes, final=None):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2:
            layers.append(nn.SiLU())
    if final is not None:
        layers.append(final)
    return nn.Sequential(*layers)


class DescriptorEncoder(nn.Module):
    """(k, sigma0, mu, v_s) -> e: log, standardise with fixed training statistics, MLP, tanh."""

    def __init__(self, dim: int = 16, hidden: Sequence[int] = (32, 32)):
        super().__init__()
        self.register_buffer('mean', torch.zeros(len(DESCRIPTOR_KEYS), dtype=torch.float64))
        self.register_buffer('std', torch.ones(len(DESCRIPTOR_KEYS), dtype=torch.float64))
        self.net = _mlp([len(DESCRIPTOR_KEYS), *hidden, dim], nn.Tanh())

    def fit_statistics(self, descriptors):
        logd = torch.log(torch.as_tensor(np.asarray(descriptors), dtype=torch.float64))
        self.mean.copy_(logd.mean(0))
        self.std.copy_(torch.clamp(logd.std(0, unbiased=False), min=1e-3))

    def forward(self, desc):
        return self.net((torch.log(desc) - self.mean) / self.std)


class Damping(nn.Module):
    """g(v) = v c_hat(e) + F_REF (a2 y|y| + a3 y^3); 'linear' has a2 = a3 = 0."""

    def __init__(self, kind: str, dim: int, hidden, s0: float, a_max: float):
        super().__init__()
        if kind not in DAMPINGS:
            raise ValueError(f'damping must be one of {DAMPINGS}, got {kind!r}')
        self.kind = kind
        self.h = _mlp([dim, *hidden, 1])
        self.log_s = nn.Parameter(torch.tensor(math.log(s0), dtype=torch.float64))
        self.a_max = float(a_max)
        self.h_nl = None
        if kind == 'monotone':
            self.h_nl = _mlp([dim, *hidden, 2])
            with torch.no_grad():   # a2 starts small with live gradients, a3 (stiffest) tiny
                self.h_nl[-1].weight.zero_()
                self.h_nl[-1].bias.copy_(torch.tensor([-3.0, -7.0]))

    def coefficient(self, e):
        return torch.exp(self.log_s) * nn.functional.softplus(self.h(e)).squeeze(-1)

    def nonlinear(self, e):
        """(a2, a3): in (0, a_max) (monotone), zeros (linear)."""
        if self.h_nl is None:
            z = torch.zeros(e.shape[0], dtype=e.dtype)
            return z, z
        a = self.a_max * torch.sigmoid(self.h_nl(e))
        return a[:, 0], a[:, 1]

    @staticmethod
    def force(v, c_hat, a2, a3, v_ref):
        y = v / v_ref
        return v * c_hat + F_REF * (a2 * y * torch.abs(y) + a3 * y * y * y)


def basis_torch(x, y):
    """The residual dictionary BASIS_NAMES at x, y (torch), stacked on the last axis."""
    ax = torch.abs(x)
    return torch.stack([x * y, ax * y, x * x, x * ax, x * x * x, x * x * y], dim=-1)


class DynamicsModel(nn.Module):
    """The dynamics-form contact model (see the module docstring); `arch` as ARCHITECTURE_DEFAULTS."""

    def __init__(self, arch: Optional[dict] = None):
        super().__init__()
        unknown = set(arch or {}) - set(ARCHITECTURE_DEFAULTS)
        if unknown:
            raise ValueError(f'unknown dynamics architecture keys {sorted(unknown)}')
        self.arch = {**ARCHITECTURE_DEFAULTS, **(arch or {})}
        a = self.arch
        for key, allowed in (('damping_scale', DAMPING_SCALES),
                             ('residual_v_scale', RESIDUAL_V_SCALES)):
            if a[key] not in allowed:
                raise ValueError(f'{key} must be one of {allowed}, got {a[key]!r}')
        self.mass = float(a['mass'])
        self.encoder = DescriptorEncoder(int(a['dim']), a['encoder_hidden'])
        self.damping = Damping(a['damping'], int(a['dim']), a['head_hidden'], float(a['s0']),
                               float(a['a_max']))
        self.residual = None
        if a['residual']:
            self.residual = _mlp([int(a['dim']), *a['head_hidden'], N_BASIS])
            with torch.no_grad():
                self.residual[-1].weight.zero_()
                self.residual[-1].bias.zero_()
        self.w_max = float(a['w_max'])
        self.register_buffer('a_mask', torch.ones(2, dtype=torch.float64))
        self.register_buffer('w_mask', torch.ones(N_BASIS, dtype=torch.float64))
        # rms of each dictionary function over the training data (fit_basis_scale): the weights
        # act on unit-rms features, so that one optimiser step moves every term by a similar force
        self.register_buffer('basis_scale', torch.ones(N_BASIS, dtype=torch.float64))
        self.double()

    def fit_basis_scale(self, delta, v, k):
        """Set basis_scale to the rms of each dictionary function over samples (delta, v) of
        materials with stiffness k (arrays of one shape)."""
        k = torch.as_tensor(k, dtype=torch.float64)
        x = torch.as_tensor(delta, dtype=torch.float64) * k / F_REF
        k_res = self._residual_k(k)
        y = torch.as_tensor(v, dtype=torch.float64) * torch.sqrt(k_res * self.mass) / F_REF
        rms = torch.sqrt((basis_torch(x.reshape(-1), y.reshape(-1)) ** 2).mean(0))
        self.basis_scale.copy_(torch.clamp(rms, min=1e-6))

    def coefficients(self, desc) -> dict:
        """desc (M, 4) -> dict of (M,) tensors (and w (M, N_BASIS))."""
        desc = torch.as_tensor(np.asarray(desc, dtype=np.float64) if not torch.is_tensor(desc)
                               else desc, dtype=torch.float64)
        e = self.encoder(desc)
        k, v_s = desc[:, 0], desc[:, 3]
        a2, a3 = self.damping.nonlinear(e)
        c_hat = self.damping.coefficient(e)
        if self.arch['damping_scale'] == 'critical':
            # every damping term in units of the critical damping 2 sqrt(k m), relative to the
            # training set's reference stiffness k_ref (the geometric mean of its k, so that s0
            # keeps its meaning there): the heads learn damping ratios, whose extrapolation beyond
            # the table's k follows sqrt(k) instead of levelling off at its edge
            r = torch.sqrt(k / self.k_ref())
            c_hat, a2, a3 = c_hat * r, a2 / r, a3 / r
        if self.residual is not None:
            w = self.w_max * torch.tanh(self.residual(e)) * self.w_mask / self.basis_scale
        else:
            w = torch.zeros(desc.shape[0], N_BASIS, dtype=torch.float64)
        return {'k': k, 'v_s': v_s, 'c_hat': c_hat,
                'a2': a2 * self.a_mask[0], 'a3': a3 * self.a_mask[1], 'w': w,
                'd_ref': F_REF / k, 'v_ref': F_REF * OMEGA_REF / k,
                'v_res': F_REF / torch.sqrt(self._residual_k(k) * self.mass)}

    def k_ref(self):
        """The reference stiffness of `damping_scale: critical`: exp of the encoder's mean log k."""
        return torch.exp(self.encoder.mean[0])

    def _residual_k(self, k):
        """The stiffness of the residual's velocity scale v_res = F_REF / sqrt(k m): k_ref for
        every material ('reference': a term elastic force x velocity, Hunt-Crossley's lambda =
        1.5 alpha k, is a weight alpha that does not vary with k) or each material's own k
        ('material')."""
        return self.k_ref().expand_as(k) if self.arch['residual_v_scale'] == 'reference' else k

    def c_hat(self, desc):
        return self.coefficients(desc)['c_hat']

    def rhs_coeff(self, s, f_ext, co: dict):
        """ds/dt for s (B, 2 or 3) with co's tensors of shape (B,) (rows of `coefficients`)."""
        delta, v = s[..., 0], s[..., 1]
        acc = -self.damping.force(v, co['c_hat'], co['a2'], co['a3'], co['v_ref'])
        acc = acc - co['k'] * delta + f_ext
        if self.residual is not None:
            phi = basis_torch(delta / co['d_ref'], v / co['v_res'])
            acc = acc + F_REF * (phi * co['w']).sum(-1)
        acc = acc / self.mass
        if s.shape[-1] == 2:
            return torch.stack([v, acc], -1)
        z = s[..., 2]
        return torch.stack([v, acc, v - torch.abs(v) * z / co['v_s']], -1)

    def rhs(self, s, f_ext, desc):
        """s_dot = f(s, F_ext, descriptor) for s (B, 3), f_ext (B,), desc (B, 4)."""
        return self.rhs_coeff(s, f_ext, self.coefficients(desc))

    @torch.no_grad()
    def process_coefficients(self, material) -> dict:
        """The learned per-material process model in physical units, as plain floats (the keyword
        arguments of observer.process.ProcessModel): c_prior = c_hat(e), b2 = F_REF a2 / v_ref^2,
        b3 = F_REF a3 / v_ref^3, the residual's weights and scales."""
        d = material.descriptor() if isinstance(material, Material) else np.asarray(material, float)
        co = self.coefficients(d.reshape(1, 4))
        v_ref = float(co['v_ref'][0])
        use_res = self.residual is not None and float(self.w_mask.sum()) > 0
        return {'k': float(d[0]), 'sigma0': float(d[1]), 'mu': float(d[2]), 'v_s': float(d[3]),
                'c_prior': float(co['c_hat'][0]), 'mass': self.mass,
                'b2': F_REF * float(co['a2'][0]) / v_ref ** 2,
                'b3': F_REF * float(co['a3'][0]) / v_ref ** 3,
                'res_w': tuple(float(x) for x in co['w'][0]) if use_res else (),
                'd_ref': float(co['d_ref'][0]), 'v_ref': float(co['v_res'][0]), 'f_ref': F_REF,
                'name': f'learned/{getattr(material, "name", "descriptor")}'}

    def terms_in_use(self) -> dict:
        res = [n for n, w in zip(BASIS_NAMES, self.w_mask.tolist()) if w > 0] \
            if self.residual is not None else []
        return {'a2': bool(self.a_mask[0] > 0) and self.damping.h_nl is not None,
                'a3': bool(self.a_mask[1] > 0) and self.damping.h_nl is not None,
                'residual': res}


def save_dynamics(path, model: DynamicsModel, config: dict, materials: Sequence[Material],
                  history: Optional[dict] = None, provenance: Optional[dict] = None) -> Path:
    """Write a self-describing checkpoint (atomically)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    blob = {'format': FORMAT, 'format_version': FORMAT_VERSION, 'package_version': __version__,
            'method': 'dynamics', 'config': config, 'config_hash': config_hash(config),
            'architecture': dict(model.arch),
            'state_dict': {k: v.detach().clone() for k, v in model.state_dict().items()},
            'materials': [m.to_dict() for m in materials], 'terms': model.terms_in_use(),
            'history': history or {}, 'provenance': dict(provenance or {}),
            'created_utc': datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds')}
    tmp = path.with_name(path.name + '.tmp')
    torch.save(blob, tmp)
    os.replace(tmp, path)
    return path


def load_dynamics(path, expected_config: Optional[dict] = None) -> DynamicsModel:
    """The model of a checkpoint written by `save_dynamics`, with `.checkpoint` (the metadata:
    config, materials, history, provenance, terms). Refuses what does not fit, naming why."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f'dynamics checkpoint not found: {path}')
    try:
        ckpt = torch.load(path, map_location='cpu', weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any unpickling problem is bad input
        raise ValueError(f'{path}: not a readable contact_estimator checkpoint ({exc})') from exc
    fmt = ckpt.get('format') if isinstance(ckpt, dict) else type(ckpt).__name__
    if fmt != FORMAT:
        hint = ' (a time-indexed ContactModel: load it with ContactModel.load)' \
            if fmt == 'contact_estimator.model' else ''
        raise ValueError(f'{path}: not a dynamics-model checkpoint (format {fmt!r}){hint}')
    check_identity(ckpt, path, FORMAT_VERSION, expected_config)
    try:
        model = DynamicsModel({**LEGACY_ARCHITECTURE, **ckpt['architecture']})
        model.load_state_dict(ckpt['state_dict'], strict=True)
    except (RuntimeError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(f'{path}: weights do not fit the stored architecture: {exc}') from exc
    model.eval()
    model.checkpoint = {k: ckpt.get(k) for k in ('config', 'config_hash', 'materials', 'terms',
                                                 'history', 'provenance', 'created_utc',
                                                 'package_version', 'format_version')}
    model.checkpoint['path'] = str(path)
    return model


def lugre_coefficients(materials: Sequence[Material], mass: float = 1.0) -> dict:
    """Coefficient rows of the exact LuGre model (g = c_n v, r = 0) in the layout of
    DynamicsModel.coefficients (tests and integrator benchmarks)."""
    k = torch.tensor([m.k for m in materials], dtype=torch.float64)
    zero = torch.zeros(len(materials), dtype=torch.float64)
    return {'k': k, 'v_s': torch.tensor([m.v_s for m in materials], dtype=torch.float64),
            'c_hat': torch.tensor([m.c_n for m in materials], dtype=torch.float64),
            'a2': zero, 'a3': zero, 'w': torch.zeros(len(materials), N_BASIS, dtype=torch.float64),
            'd_ref': F_REF / k, 'v_ref': F_REF * OMEGA_REF / k, 'v_res': F_REF / torch.sqrt(k * mass)}
