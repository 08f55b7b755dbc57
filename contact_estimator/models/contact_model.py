"""A trained contact model: prediction API, self-describing checkpoints, UDE damping recovery.

`ContactModel.predict(material, t)` is the API the study and the estimator node use:
    Prediction(delta, v, z, f_n, f_t, margin, admissible)
numpy float32 (admissible: bool), batched over t; a scalar t gives 0-d arrays. F_n = k delta,
F_t = sigma0 z with the material's k, sigma0; margin = mu |F_n| - |F_t|;
admissible = |F_t| <= mu |F_n| + 0.01 N (a 'pinn_hard' model satisfies |F_t| < mu |F_n| without
the epsilon, at every t and for every descriptor: networks.cone_project). Inference runs on CPU
without autograd: by default through a small numpy float32 path (same weights, same math as the
torch net) with the per-material embedding, scales and first-layer term cached; `backend='torch'`
runs the torch modules under torch.no_grad() instead.

Checkpoints (`save`/`load`) hold weights, the full resolved training config and its hash, the
material table with descriptors, the scalers, method, data provenance (e.g. bag path + sha256),
the training history and the package version. `load` refuses a checkpoint of another format or
package version, a config whose stored hash does not match, or (when `expected_config` is given)
a config that differs, naming the differing fields.
"""
import copy
import datetime
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
import torch

from contact_estimator import __version__
from contact_estimator.config import config_hash
from contact_estimator.models.networks import ContactNet, cone_project
from contact_estimator.models.recovery import ude_recovery
from contact_estimator.physics.lugre import CONE_EPSILON
from contact_estimator.physics.materials import DESCRIPTOR_KEYS, Material, lookup

FORMAT = 'contact_estimator.model'
FORMAT_VERSION = 1


@dataclass
class Prediction:
    delta: np.ndarray
    v: np.ndarray
    z: np.ndarray
    f_n: np.ndarray
    f_t: np.ndarray
    margin: np.ndarray
    admissible: np.ndarray

    def state(self) -> np.ndarray:
        """(..., 3) array of delta, v, z."""
        return np.stack([self.delta, self.v, self.z], axis=-1)


def _silu(x):
    # exp(-x) overflows to inf for x < -88 (float32): the quotient is then the exact limit -0
    with np.errstate(over='ignore'):
        return x / (1.0 + np.exp(-x))


def _softplus(x):
    return np.logaddexp(0.0, x).astype(np.float32)


_NP_ACT = {'SiLU': _silu, 'Tanh': np.tanh, 'Softplus': _softplus, 'Identity': lambda x: x,
           'ReLU': lambda x: np.maximum(x, 0)}


def _numpy_layers(seq: torch.nn.Sequential):
    """[(W^T, b, act)] of an nn.Sequential of Linear + activation modules, as float32 numpy."""
    layers = []
    for mod in seq:
        if isinstance(mod, torch.nn.Linear):
            layers.append([mod.weight.detach().numpy().T.astype(np.float32).copy(),
                           mod.bias.detach().numpy().astype(np.float32).copy(), None])
        else:
            name = type(mod).__name__
            if name not in _NP_ACT:
                raise ValueError(f'no numpy path for activation {name}')
            layers[-1][2] = _NP_ACT[name]
    return layers


def _numpy_state_net(npd: dict, phi, pre, scale):
    """The state net on Fourier features `phi` ((11,) or (N, 11)) with the material's cached
    first-layer term `pre` and output `scale`: the one numpy forward of the net."""
    layers = npd['state']
    h = layers[0][2](phi @ npd['w1_time'] + pre)
    for w, b, act in layers[1:]:
        h = h @ w + b
        if act is not None:
            h = act(h)
    return h * scale


def flatten(d, prefix=''):
    out = {}
    if isinstance(d, Mapping):
        for key, value in d.items():
            out.update(flatten(value, f'{prefix}{key}.'))
    else:
        out[prefix[:-1]] = d
    return out


def config_differences(a: dict, b: dict) -> List[str]:
    fa, fb = flatten(a), flatten(b)
    diffs = []
    for key in sorted(set(fa) | set(fb)):
        if fa.get(key, '<missing>') != fb.get(key, '<missing>'):
            diffs.append(f'{key}: checkpoint {fa.get(key, "<missing>")!r} != expected '
                         f'{fb.get(key, "<missing>")!r}')
    return diffs


def check_identity(ckpt: dict, source, format_version: int, expected_config: Optional[dict] = None) -> dict:
    """The stored config of a self-describing checkpoint (model or dynamics), after the checks
    every checkpoint kind shares: format and package version, the config hash (an altered file),
    and `expected_config` when given (the differences named); ValueError naming the problem."""
    if ckpt.get('format_version') != format_version:
        raise ValueError(f'{source}: checkpoint format_version {ckpt.get("format_version")!r} '
                         f'differs from the supported {format_version}')
    if ckpt.get('package_version') != __version__:
        raise ValueError(f'{source}: checkpoint package_version {ckpt.get("package_version")!r} '
                         f'differs from this contact_estimator {__version__!r}; retrain the model')
    cfg = ckpt.get('config')
    if config_hash(cfg) != ckpt.get('config_hash'):
        raise ValueError(f'{source}: config_hash {ckpt.get("config_hash")!r} does not match the '
                         f'stored config (hash {config_hash(cfg)}): the checkpoint was altered')
    if expected_config is not None and config_hash(expected_config) != ckpt['config_hash']:
        diffs = config_differences(cfg, expected_config)
        raise ValueError(f'{source}: checkpoint config differs from the expected config: '
                         + '; '.join(diffs[:8]) + (f' (+{len(diffs) - 8} more)' if len(diffs) > 8 else ''))
    return cfg


def _descriptor(material) -> np.ndarray:
    if isinstance(material, Material):
        return material.descriptor()
    if isinstance(material, Mapping):
        missing = [k for k in DESCRIPTOR_KEYS if k not in material]
        if missing:
            raise ValueError(f'material descriptor lacks {missing}; need {DESCRIPTOR_KEYS}')
        d = np.array([float(material[k]) for k in DESCRIPTOR_KEYS], dtype=np.float64)
    else:
        d = np.asarray(material, dtype=np.float64).reshape(-1)
        if d.shape != (4,):
            raise ValueError(f'material descriptor must be (k, sigma0, mu, v_s), got shape {d.shape}')
    if not np.all(np.isfinite(d)) or np.any(d <= 0):
        raise ValueError(f'material descriptor {dict(zip(DESCRIPTOR_KEYS, d))} must be finite and > 0')
    return d


class ContactModel:
    def __init__(self, net: ContactNet, method: str, config: dict, materials: List[Material],
                 history: Optional[dict] = None, condition: Optional[dict] = None,
                 extra: Optional[dict] = None):
        self.net = net.eval()
        self.method = method
        self.config = config
        self.materials = list(materials)
        self.history = history or {}
        self.condition = condition or {}
        self.extra = extra or {}
        self.provenance: Dict = {}
        self._cache: Dict[tuple, tuple] = {}
        self._np = None
        self._device = None          # (net copy, device) of backend torch off the CPU (see to())

    # ------------------------------------------------------------------ material handling
    def material(self, name: str) -> Material:
        return lookup(self.materials, name)

    def _resolve(self, material) -> np.ndarray:
        if isinstance(material, str):
            material = self.material(material)
        return _descriptor(material)

    def _terms(self, material):
        """Cached (descriptor, embedding (D,), scale (3,), first-layer pre-activation (H,),
        cone factor (1 - margin) mu k / sigma0)."""
        try:
            hit = self._cache.get(material)
        except TypeError:          # unhashable (a dict descriptor): key by its values
            hit = None
        if hit is not None:
            return hit
        d = self._resolve(material)
        key = tuple(d.tolist())
        hit = self._cache.get(key)
        if hit is None:
            with torch.no_grad():
                desc = torch.tensor(d, dtype=torch.float32).reshape(1, 4)
                e, scale = self.net.material_terms(desc)
                cone = self.net.cone_factor(desc).numpy().astype(np.float32)[0]
            self._prepare_numpy()
            w1, b1, _ = self._np['state'][0]
            e_np = e.numpy()[0].astype(np.float32)
            pre = (e_np @ w1[:len(e_np)] + b1).astype(np.float32)
            hit = (d.astype(np.float32), e_np, scale.numpy()[0].astype(np.float32), pre, cone)
            if len(self._cache) > 1024:
                self._cache.clear()
            self._cache[key] = hit
        if isinstance(material, (str, Material)):
            self._cache[material] = hit
        return hit

    def _prepare_numpy(self):
        if self._np is None:
            layers = _numpy_layers(self.net.state.net)
            emb_dim = self.net.embedding.dim
            self._np = {'state': layers, 'w1_time': layers[0][0][emb_dim:].copy(),
                        'omegas': self.net.time.omegas.numpy().astype(np.float32),
                        't_scale': np.float32(self.net.time.t_scale)}

    # ------------------------------------------------------------------ prediction
    def _state_scalar(self, terms, t: float):
        """Single-sample numpy path (no batching overhead)."""
        if not math.isfinite(t):
            raise ValueError('predict: t holds NaN/Inf')
        npd = self._np
        tt = np.float32(t)
        wt = npd['omegas'] * tt
        phi = np.concatenate(((tt / npd['t_scale'],), np.sin(wt), np.cos(wt)))
        state = _numpy_state_net(npd, phi, terms[3], terms[2]).astype(np.float32, copy=False)
        return self._cone(state, terms[4])

    def _cone(self, state, cone):
        """The hard friction cone of a 'pinn_hard' net on numpy states (..., 3)."""
        if not self.net.hard_cone:
            return state
        state = state.copy()
        state[..., 2] = cone_project(state[..., 0], state[..., 2], cone)
        return state

    def _state(self, terms, t, backend):
        if backend == 'numpy' and isinstance(t, (float, int, np.floating)):
            return self._state_scalar(terms, float(t))
        scalar = np.ndim(t) == 0
        t_arr = np.asarray(t, dtype=np.float32).reshape(-1)
        if not np.all(np.isfinite(t_arr)):
            raise ValueError('predict: t holds NaN/Inf')
        _d, e, scale, pre, cone = terms
        if backend == 'numpy':
            npd = self._np
            wt = t_arr[:, None] * npd['omegas']
            phi = np.concatenate([t_arr[:, None] / npd['t_scale'], np.sin(wt), np.cos(wt)], axis=1)
            state = self._cone(_numpy_state_net(npd, phi, pre, scale).astype(np.float32), cone)
        elif backend == 'torch':
            net, dev = self._torch_net()
            with torch.no_grad():
                tt = torch.from_numpy(t_arr).to(dev)
                e_rows = torch.from_numpy(e).to(dev).expand(len(t_arr), -1)
                s_rows = torch.from_numpy(scale).to(dev).expand(len(t_arr), -1)
                c_rows = torch.full((len(t_arr),), float(cone), device=dev)
                state = net.forward_rows(e_rows, s_rows, tt, c_rows).cpu().numpy()
        else:
            raise ValueError(f"backend must be 'numpy' or 'torch', got {backend!r}")
        state = state.astype(np.float32, copy=False)
        return state[0] if scalar else state

    def to(self, device) -> 'ContactModel':
        """Run backend 'torch' on `device` ('cpu', 'cuda[:N]'; refused with the reason when this
        torch has no such device). The material terms and the numpy backend stay on the CPU."""
        from contact_estimator.models.device import resolve_device
        dev = resolve_device(device)
        self._device = (copy.deepcopy(self.net).to(dev).eval(), dev) if dev.type != 'cpu' else None
        return self

    def _torch_net(self):
        return self._device or (self.net, torch.device('cpu'))

    def predict_state(self, material, t, backend: str = 'numpy') -> np.ndarray:
        """State (N, 3) (or (3,) for scalar t) as float32."""
        return self._state(self._terms(material), t, backend)

    def predict(self, material, t, backend: str = 'numpy') -> Prediction:
        terms = self._terms(material)
        state = self._state(terms, t, backend)
        k, sigma0, mu = terms[0][0], terms[0][1], terms[0][2]
        f_n = k * state[..., 0]
        f_t = sigma0 * state[..., 2]
        abs_fn_mu = mu * np.abs(f_n)
        abs_ft = np.abs(f_t)
        return Prediction(state[..., 0], state[..., 1], state[..., 2], f_n, f_t,
                          abs_fn_mu - abs_ft, abs_ft <= abs_fn_mu + np.float32(CONE_EPSILON))

    # ------------------------------------------------------------------ UDE
    def _require_ude(self):
        if self.net.g is None:
            raise ValueError(f'ude_g: this is a {self.method!r} model, not a UDE model')

    def damping_coefficient(self, material) -> float:
        """s * softplus(h(e)) of the UDE: g(v, e) = v * coefficient."""
        self._require_ude()
        d = self._resolve(material)
        with torch.no_grad():
            e, _ = self.net.material_terms(torch.tensor(d, dtype=torch.float32).reshape(1, 4))
            return float(self.net.g.coefficient(e)[0])

    def ude_g(self, material, v) -> np.ndarray:
        """g_theta(v, e) [N] for velocities v (array or scalar), float32."""
        self._require_ude()
        coeff = np.float32(self.damping_coefficient(material))
        out = (np.asarray(v, dtype=np.float32) * coeff).astype(np.float32)
        return out

    def recover_c_n(self, material, v_min: float = None, v_max: float = None, n: int = None) -> dict:
        """`models.recovery.ude_recovery` of this UDE's g(v) on [v_min, v_max] (default: the
        config's `recovery` range), with the material's name and true c_n when it is known."""
        rec = self.config.get('recovery', {})
        v_min = float(rec.get('v_min', -0.3) if v_min is None else v_min)
        v_max = float(rec.get('v_max', 0.3) if v_max is None else v_max)
        n = int(rec.get('n', 61) if n is None else n)
        v = np.linspace(v_min, v_max, n)
        if isinstance(material, str):
            material = self.material(material)
        known = isinstance(material, Material)
        out = ude_recovery(v, self.ude_g(material, v), material.c_n if known else None)
        out['v_range'] = [v_min, v_max]
        if known:
            out.update(material=material.name, c_n_true=material.c_n)
        return out

    # ------------------------------------------------------------------ checkpoints
    def to_checkpoint(self, provenance: Optional[dict] = None) -> dict:
        sd = {k: v.detach().clone() for k, v in self.net.state_dict().items()}
        return {
            'format': FORMAT, 'format_version': FORMAT_VERSION, 'package_version': __version__,
            'method': self.method, 'config': self.config, 'config_hash': config_hash(self.config),
            'materials': [m.to_dict() for m in self.materials],
            'descriptors': {m.name: m.descriptor().tolist() for m in self.materials},
            'state_dict': sd,
            'scalers': {'data_amplitude': torch.exp(self.net.log_amp).detach().tolist(),
                        'descriptor_log_mean': self.net.embedding.normalizer.mean.tolist(),
                        'descriptor_log_std': self.net.embedding.normalizer.std.tolist(),
                        **self.extra.get('scalers', {})},
            'history': self.history, 'condition': self.condition,
            'provenance': dict(provenance or self.provenance or {}),
            'created_utc': datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds'),
        }

    def save(self, path, provenance: Optional[dict] = None) -> Path:
        path = Path(path)
        if path.parent and not path.parent.exists():
            path.parent.mkdir(parents=True, exist_ok=True)
        if provenance is not None:
            self.provenance = dict(provenance)
        tmp = path.with_name(path.name + '.tmp')
        torch.save(self.to_checkpoint(provenance), tmp)
        os.replace(tmp, path)
        return path

    @classmethod
    def load(cls, path, expected_config: Optional[dict] = None) -> 'ContactModel':
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f'model checkpoint not found: {path}')
        try:
            ckpt = torch.load(path, map_location='cpu', weights_only=True)
        except Exception as exc:  # noqa: BLE001 - report any unpickling problem as bad input
            raise ValueError(f'{path}: not a readable contact_estimator checkpoint ({exc})') from exc
        return cls.from_checkpoint(ckpt, expected_config, source=str(path))

    @classmethod
    def from_checkpoint(cls, ckpt, expected_config=None, source='checkpoint') -> 'ContactModel':
        if not isinstance(ckpt, dict) or ckpt.get('format') != FORMAT:
            raise ValueError(f'{source}: not a contact_estimator model checkpoint '
                             f'(format {ckpt.get("format") if isinstance(ckpt, dict) else type(ckpt)!r})')
        cfg = check_identity(ckpt, source, FORMAT_VERSION, expected_config)
        method = ckpt['method']
        net = ContactNet(cfg['architecture'], ude=(method == 'ude'), hard_cone=(method == 'pinn_hard'))
        try:
            net.load_state_dict(ckpt['state_dict'], strict=True)
        except RuntimeError as exc:
            raise ValueError(f'{source}: weights do not fit the stored architecture: {exc}') from exc
        materials = [Material.from_dict(d) for d in ckpt['materials']]
        model = cls(net, method, cfg, materials, ckpt.get('history'), ckpt.get('condition'))
        model.provenance = ckpt.get('provenance', {})
        model.extra = {'scalers': {k: v for k, v in ckpt.get('scalers', {}).items()
                                   if k not in ('data_amplitude', 'descriptor_log_mean',
                                                'descriptor_log_std')}}
        model.checkpoint_info = {k: ckpt.get(k) for k in ('format_version', 'package_version',
                                                           'config_hash', 'created_utc')}
        return model
