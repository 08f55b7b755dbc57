"""Neural networks of the contact models (ROS-free, torch).

- `MaterialEmbedding`: normalized descriptor (k, sigma0, mu, v_s) -> 32-d embedding
  (64-64-32, swish, swish, tanh). c_n is deliberately not an input. Descriptors are normalized on a
  log scale: x_i = (log p_i - mean_i) / std_i with mean/std over the training materials (a fixed
  buffer, computed once from the material table before training).
- `ScalingNet`: embedding -> 32-16-2 (swish, swish, softplus): per-material output scales of delta, v.
- `FourierTime`: 11 features [t/t_scale, sin(w_1 t), cos(w_1 t), ..., sin(w_5 t), cos(w_5 t)].
- `StateNet`: [embedding, phi(t)] -> 256-256-96-64-32 swish -> linear(3) -> tanh -> u in (-1, 1)^3.
- `ContactNet`: the whole predictor. Physical state:
      delta = a_delta * s_delta(e) * u_delta,  v = a_v * s_v(e) * u_v,  z = z_factor * v_s * u_z
  a = the data scaler (per channel, initialised to amplitude_factor * max |y| of the training
  targets, trainable in stage 1, frozen afterwards); s(e) = scaling net; z is scaled by
  z_factor * v_s of the material (a descriptor); with output.stiffness_power p > 0 the delta and v
  scales are also multiplied by (k_ref / k)^p (quasi-static response delta ~ F_ext / k; k_ref the
  geometric mean stiffness of the training materials), so the scaling net learns a factor ~1
  instead of the 15x spread of amplitudes over the material table, because |z| <= v_s holds for the reduced LuGre
  model started at z = 0 (z_factor 1.2 keeps the tanh out of saturation in the sliding regime).
- `UDEDamping`: g_theta(v, e) = v * s * softplus(h_theta(e)), s = exp(log_s0) learnable,
  h: 32-16-1 (swish, swish, linear). Linear in v by construction.
- Hard friction cone (method 'pinn_hard', `ContactNet.hard_cone`): the bristle state is mapped onto
  the cone by construction, z = c tanh(z_raw / c) with c = (1 - cone_margin) mu k |delta| / sigma0
  (`cone_project`), so |F_t| = sigma0 |z| < (1 - cone_margin) mu |F_n| <= mu |F_n| at every t and
  for every descriptor; z ~ z_raw well inside the cone (|z_raw| << c), so a trained unconstrained
  net keeps its fit there. cone_margin (architecture.output.cone_margin) is a relative safety
  margin far above float32 rounding (~1e-7), so the float32 forces satisfy the cone exactly.
  Whether training sees the projection is training's choice (architecture.output.cone_training).
"""
import math
from typing import Sequence

import numpy as np
import torch
from torch import nn

DESCRIPTOR_DIM = 4


def mlp(sizes: Sequence[int], activations: Sequence[str]) -> nn.Sequential:
    """Linear layers sizes[0]->sizes[1]->... each followed by the named activation ('' = none)."""
    if len(activations) != len(sizes) - 1:
        raise ValueError(f'mlp: {len(sizes) - 1} layers need as many activations, got {activations}')
    layers = []
    for i, act in enumerate(activations):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if act:
            layers.append(activation(act))
    return nn.Sequential(*layers)


def activation(name: str) -> nn.Module:
    table = {'swish': nn.SiLU, 'silu': nn.SiLU, 'tanh': nn.Tanh, 'softplus': nn.Softplus,
             'relu': nn.ReLU, 'linear': nn.Identity}
    if name not in table:
        raise ValueError(f'unknown activation {name!r}; known: {sorted(table)}')
    return table[name]()


class DescriptorNormalizer(nn.Module):
    """log-scale standardisation of (k, sigma0, mu, v_s) with fixed statistics."""

    def __init__(self, mean=None, std=None):
        super().__init__()
        self.register_buffer('mean', torch.zeros(DESCRIPTOR_DIM) if mean is None
                             else torch.as_tensor(mean, dtype=torch.float32))
        self.register_buffer('std', torch.ones(DESCRIPTOR_DIM) if std is None
                             else torch.as_tensor(std, dtype=torch.float32))

    @staticmethod
    def statistics(descriptors):
        logd = torch.log(torch.as_tensor(descriptors, dtype=torch.float64))
        std = logd.std(dim=0, unbiased=False) if len(logd) > 1 else torch.ones(logd.shape[1])
        return logd.mean(dim=0).float(), torch.clamp(std, min=1e-3).float()

    def forward(self, descriptors):
        return (torch.log(descriptors) - self.mean) / self.std


class MaterialEmbedding(nn.Module):
    def __init__(self, hidden=(64, 64), dim=32, activations=('swish', 'swish', 'tanh')):
        super().__init__()
        self.normalizer = DescriptorNormalizer()
        self.net = mlp([DESCRIPTOR_DIM, *hidden, dim], list(activations))
        self.dim = dim

    def forward(self, descriptors):
        return self.net(self.normalizer(descriptors))


class ScalingNet(nn.Module):
    def __init__(self, dim=32, hidden=(32, 16), activations=('swish', 'swish', 'softplus')):
        super().__init__()
        self.net = mlp([dim, *hidden, 2], list(activations))

    def forward(self, e):
        return self.net(e)


class FourierTime(nn.Module):
    def __init__(self, omegas: Sequence[float], t_scale: float = 1.0):
        super().__init__()
        self.register_buffer('omegas', torch.tensor([float(w) for w in omegas], dtype=torch.float32))
        self.t_scale = float(t_scale)

    @property
    def dim(self) -> int:
        return 1 + 2 * len(self.omegas)

    def forward(self, t):
        t = t.reshape(-1, 1)
        wt = t * self.omegas
        return torch.cat([t / self.t_scale, torch.sin(wt), torch.cos(wt)], dim=1)


def parse_omegas(spec) -> list:
    """Frequencies from config: numbers, or strings like 'pi', '2pi', '8*pi'."""
    out = []
    for item in spec:
        if isinstance(item, str):
            s = item.replace('*', '').replace(' ', '').lower()
            if not s.endswith('pi'):
                raise ValueError(f'fourier frequency {item!r}: expected a number or "<n>pi"')
            factor = s[:-2]
            out.append((float(factor) if factor else 1.0) * math.pi)
        else:
            out.append(float(item))
    return out


class StateNet(nn.Module):
    def __init__(self, emb_dim=32, time_dim=11, hidden=(256, 256, 96, 64, 32), act='swish'):
        super().__init__()
        self.net = mlp([emb_dim + time_dim, *hidden, 3], [act] * len(hidden) + ['tanh'])

    def forward(self, e, phi):
        return self.net(torch.cat([e, phi], dim=1))


class UDEDamping(nn.Module):
    def __init__(self, emb_dim=32, hidden=(32, 16), log_s0=math.log(100.0)):
        super().__init__()
        self.h = mlp([emb_dim, *hidden, 1], ['swish'] * len(hidden) + ['linear'])
        self.log_s = nn.Parameter(torch.tensor(float(log_s0)))

    def coefficient(self, e):
        """Per-row damping coefficient s * softplus(h(e)) (N s/m), shape (N,)."""
        return torch.exp(self.log_s) * nn.functional.softplus(self.h(e)).squeeze(-1)

    def forward(self, v, e):
        return v * self.coefficient(e)


CONE_TINY = 1e-30          # cone bound c below this (|delta| ~ 0): z = 0 exactly (no 0/0)


def cone_project(delta, z_raw, cone_rows, bound_gradient: bool = True):
    """z = c tanh(z_raw / c), c = cone_rows * |delta| (cone_rows = (1 - margin) mu k / sigma0):
    |z| < c, so |sigma0 z| < mu |k delta|. Works on torch tensors and numpy arrays. With
    bound_gradient False the bound c passes no gradient to delta (only matters when training
    through the cone, architecture.output.cone_training 'through')."""
    if isinstance(delta, torch.Tensor):
        c = cone_rows * (delta if bound_gradient else delta.detach()).abs()
        ok = c > CONE_TINY
        safe = torch.where(ok, c, torch.ones_like(c))
        return torch.where(ok, c * torch.tanh(z_raw / safe), torch.zeros_like(c))
    c = (cone_rows * np.abs(delta)).astype(np.float32)
    ok = c > CONE_TINY
    safe = np.where(ok, c, np.float32(1.0))
    return np.where(ok, c * np.tanh(z_raw / safe), np.float32(0.0)).astype(np.float32)


class ContactNet(nn.Module):
    """Embedding + scaling + time encoding + state net (+ UDE g for method 'ude', + the hard
    friction cone for method 'pinn_hard')."""

    def __init__(self, arch: dict, ude: bool = False, hard_cone: bool = False):
        super().__init__()
        self._arch = arch
        emb = arch.get('embedding', {})
        sc = arch.get('scaling', {})
        st = arch.get('state', {})
        ft = arch.get('fourier', {})
        self.embedding = MaterialEmbedding(tuple(emb.get('hidden', (64, 64))), int(emb.get('dim', 32)),
                                           tuple(emb.get('activations', ('swish', 'swish', 'tanh'))))
        dim = self.embedding.dim
        self.scaling = ScalingNet(dim, tuple(sc.get('hidden', (32, 16))),
                                  tuple(sc.get('activations', ('swish', 'swish', 'softplus'))))
        self.time = FourierTime(parse_omegas(ft.get('omegas', ['pi', '2pi', '3pi', '4pi', '8pi'])),
                                float(ft.get('t_scale', 1.0)))
        self.state = StateNet(dim, self.time.dim, tuple(st.get('hidden', (256, 256, 96, 64, 32))),
                              st.get('activation', 'swish'))
        # data scaler: log of the per-channel amplitude of delta and v (trainable in stage 1 only)
        self.log_amp = nn.Parameter(torch.zeros(2))
        out = arch.get('output', {})
        # headroom so that the tanh is not driven into saturation at the extremes of the data
        self.amplitude_factor = float(out.get('amplitude_factor', 2.0))
        self.z_factor = float(out.get('z_factor', 1.2))
        # stiffness prior: delta and v scales times (k_ref / k)^p (quasi-static delta ~ F / k);
        # k_ref = geometric mean k of the training materials (set before training)
        self.stiffness_power = float(out.get('stiffness_power', 0.0))
        self.register_buffer('k_ref', torch.tensor(1.0))
        self.cone_margin = float(out.get('cone_margin', 1e-3))
        if not 0.0 < self.cone_margin < 1.0:
            raise ValueError(f'architecture.output.cone_margin must be in (0, 1), got {self.cone_margin}')
        self.hard_cone = bool(hard_cone)
        self.cone_bound_gradient = bool(out.get('cone_bound_gradient', True))
        self.g = None
        if ude:
            self.attach_ude()

    def attach_ude(self) -> 'ContactNet':
        """Add the UDE damping g_theta (initialised from the torch RNG as it stands)."""
        u = self._arch.get('ude', {})
        self.g = UDEDamping(self.embedding.dim, tuple(u.get('hidden', (32, 16))),
                            math.log(float(u.get('s0', 100.0))))
        return self

    def cone_factor(self, descriptors):
        """(1 - cone_margin) mu k / sigma0 per material (M,) of descriptors (M, 4)."""
        d = descriptors
        return (1.0 - self.cone_margin) * d[:, 2] * d[:, 0] / d[:, 1]

    def material_terms(self, descriptors):
        """Per-material embedding (M, D) and physical output scales (M, 3) for descriptors (M, 4)."""
        e = self.embedding(descriptors)
        s = self.scaling(e) * torch.exp(self.log_amp)
        if self.stiffness_power:
            s = s * (self.k_ref / descriptors[:, 0:1]) ** self.stiffness_power
        scale = torch.cat([s, self.z_factor * descriptors[:, 3:4]], dim=1)   # z scaled by v_s
        return e, scale

    def forward_rows(self, e_rows, scale_rows, t, cone_rows=None):
        """State (N, 3) at times t (N,) for rows with embeddings e_rows (N, D), scales (N, 3);
        a hard-cone net needs cone_rows (N,) = cone_factor of each row's material."""
        y = self.state(e_rows, self.time(t)) * scale_rows
        if not self.hard_cone:
            return y
        if cone_rows is None:
            raise ValueError('forward_rows: a hard-cone net needs cone_rows (cone_factor per row)')
        z = cone_project(y[:, 0], y[:, 2], cone_rows, self.cone_bound_gradient)
        return torch.cat([y[:, :2], z[:, None]], dim=1)
