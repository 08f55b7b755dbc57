"""`contact-estimator export`: a trained model as ONNX (onnxruntime, C++ / ros2_control) or TorchScript
(libtorch), checked against the model itself.

    contact-estimator export model.pt --onnx model.onnx [--torchscript model.ts]

The exported graph is the same for every model kind (it calls only ContactNet.material_terms,
ContactNet.forward_rows and, for the hard cone, ContactNet.cone_factor: the path ContactModel.predict
takes):
  inputs   t           float32 [N]     time since contact onset [s]
           descriptor  float32 [N, 4]  material (k, sigma0, mu, v_s) of each row: an input, not baked
                                       in, so one file serves every material (zero-shot ones and a
                                       descriptor set at run time included)
  outputs  state       float32 [N, 3]  delta [m], v [m/s], z [m]
           f_n, f_t    float32 [N]     F_n = k delta, F_t = sigma0 z [N]
           margin      float32 [N]     mu |F_n| - |F_t| [N]; admissible: |F_t| <= mu |F_n| + 0.01 N
ONNX: torch.onnx's default (dynamo) exporter, one file, opset 18, metadata_props with the model's
identity (format contact_estimator.onnx, method, config_hash, source checkpoint sha256, package
version, the material table as JSON, cone epsilon). TorchScript: torch.jit.trace, the same metadata
as the extra file contact_estimator.json. The UDE's damping term g is not exported (it is not part
of the state prediction).
After writing, the export is run on the test grid (the dataset config's time grid x every material
of the model's table and config/materials.yaml) against ContactModel.predict (numpy and torch
backends): the state may differ by at most --tolerance (1e-5) absolute, forces by --tolerance
relative to their largest magnitude; otherwise rc 1. Latency: `contact-estimator bench --only
model_export` (docs/bench/bench_model_export.json).
`OnnxContactModel` runs an exported file with onnxruntime behind ContactModel's predict API (the
estimator's backend:=onnx).
"""
import argparse
import json
import logging
import math
import sys
import time
import warnings
from pathlib import Path
from typing import Callable, Dict, List, Optional

import numpy as np
import torch
from torch import nn

from contact_estimator import __version__
from contact_estimator.config import file_sha256, load_config
from contact_estimator.models.contact_model import ContactModel, Prediction, _descriptor
from contact_estimator.physics.lugre import CONE_EPSILON
from contact_estimator.physics.materials import Material, load_materials, lookup

FORMAT = 'contact_estimator.onnx'
FORMAT_VERSION = 1
INPUTS = ('t', 'descriptor')
OUTPUTS = ('state', 'f_n', 'f_t', 'margin')
OPSET = 18
TOLERANCE = 1e-5
TS_EXTRA = 'contact_estimator.json'


class ExportedContactNet(nn.Module):
    """(t [N], descriptor [N, 4]) -> (state [N, 3], f_n [N], f_t [N], margin [N]) of a ContactNet."""

    def __init__(self, net: nn.Module):
        super().__init__()
        self.net = net.eval()

    def forward(self, t, descriptor):
        e, scale = self.net.material_terms(descriptor)
        cone = self.net.cone_factor(descriptor) if self.net.hard_cone else None   # pinn_hard
        state = self.net.forward_rows(e, scale, t, cone)
        f_n = descriptor[:, 0] * state[:, 0]
        f_t = descriptor[:, 1] * state[:, 2]
        margin = descriptor[:, 2] * torch.abs(f_n) - torch.abs(f_t)
        return state, f_n, f_t, margin


def metadata(model: ContactModel, source: str = '') -> Dict[str, str]:
    """The exported file's identity (string values: ONNX metadata_props)."""
    info = getattr(model, 'checkpoint_info', {}) or {}
    return {'format': FORMAT, 'format_version': str(FORMAT_VERSION), 'method': model.method,
            'package_version': __version__, 'config_hash': str(info.get('config_hash', '')),
            'source_checkpoint': str(source), 'source_sha256': file_sha256(source) if source else '',
            'materials': json.dumps([m.to_dict() for m in model.materials]),
            'cone_epsilon': repr(CONE_EPSILON), 'inputs': 't [N] s; descriptor [N,4] k, sigma0, mu, v_s',
            'outputs': 'state [N,3] delta, v, z; f_n [N]; f_t [N]; margin [N] = mu|f_n| - |f_t|'}


def _example(model: ContactModel, n: int = 7):
    d = torch.tensor(np.stack([m.descriptor() for m in model.materials[:1]] * n), dtype=torch.float32)
    return torch.linspace(0.0, 1.0, n), d


def export_onnx(model: ContactModel, path, source: str = '', opset: int = OPSET) -> Path:
    """Write `model` as one .onnx file (torch.onnx dynamo exporter; batch size N dynamic)."""
    import onnx
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    n = torch.export.Dim('N')
    with warnings.catch_warnings(), _quiet_exporter():
        warnings.simplefilter('ignore')
        program = torch.onnx.export(ExportedContactNet(model.net), _example(model), None, dynamo=True,
                                    input_names=list(INPUTS), output_names=list(OUTPUTS),
                                    dynamic_shapes=({0: n}, {0: n}), opset_version=opset, verbose=False)
    proto = program.model_proto
    for key, value in metadata(model, source).items():
        entry = proto.metadata_props.add()
        entry.key, entry.value = key, value
    onnx.checker.check_model(proto)
    onnx.save(proto, str(path))
    return path


class _quiet_exporter:
    """The exporter logs its steps and 'torchvision is not installed' at WARNING: not ours to show."""

    def __enter__(self):
        self.logger = logging.getLogger('torch.onnx')
        self.level = self.logger.level
        self.logger.setLevel(logging.ERROR)

    def __exit__(self, *exc):
        self.logger.setLevel(self.level)


def export_torchscript(model: ContactModel, path, source: str = '') -> Path:
    """Write `model` as a traced TorchScript module (metadata as extra file contact_estimator.json)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter('ignore')
        traced = torch.jit.trace(ExportedContactNet(model.net), _example(model), check_trace=False)
        torch.jit.save(traced, str(path), _extra_files={TS_EXTRA: json.dumps(metadata(model, source))})
    return path


class OnnxContactModel:
    """An exported .onnx model run with onnxruntime (1 thread), with ContactModel's predict API."""

    def __init__(self, session, meta: Dict[str, str], source: str):
        self.session, self.meta, self.source = session, meta, source
        self.method = meta['method']
        self.materials = [Material.from_dict(d) for d in json.loads(meta['materials'])]
        self.checkpoint_info = {'config_hash': meta.get('config_hash', ''),
                                'source_sha256': meta.get('source_sha256', '')}
        self._rows: Dict[tuple, np.ndarray] = {}

    @classmethod
    def load(cls, path) -> 'OnnxContactModel':
        import onnxruntime as ort
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f'exported model not found: {path}')
        options = ort.SessionOptions()
        options.intra_op_num_threads = options.inter_op_num_threads = 1
        try:
            session = ort.InferenceSession(str(path), options, providers=['CPUExecutionProvider'])
        except Exception as exc:  # noqa: BLE001 - any load problem is bad input
            raise ValueError(f'{path}: not a readable ONNX model ({exc})') from None
        meta = dict(session.get_modelmeta().custom_metadata_map)
        if meta.get('format') != FORMAT or meta.get('format_version') != str(FORMAT_VERSION):
            raise ValueError(f'{path}: not a contact_estimator export (metadata format '
                             f'{meta.get("format")!r} version {meta.get("format_version")!r})')
        names = ([i.name for i in session.get_inputs()], [o.name for o in session.get_outputs()])
        if names != (list(INPUTS), list(OUTPUTS)):
            raise ValueError(f'{path}: inputs/outputs {names} are not {INPUTS} -> {OUTPUTS}')
        return cls(session, meta, str(path))

    def material(self, name: str) -> Material:
        return lookup(self.materials, name)

    def _descriptor_row(self, material) -> np.ndarray:
        key = material if isinstance(material, (str, Material)) else None
        row = self._rows.get(key) if key is not None else None
        if row is None:
            d = _descriptor(self.material(material) if isinstance(material, str) else material)
            row = d.astype(np.float32).reshape(1, 4)
            if key is not None:
                self._rows[key] = row
        return row

    def predict(self, material, t, backend: str = 'onnx') -> Prediction:
        row = self._descriptor_row(material)
        scalar = isinstance(t, (float, int)) or np.ndim(t) == 0
        if isinstance(t, (float, int)):         # the estimator's single-sample path: no numpy overhead
            if not math.isfinite(t):
                raise ValueError('predict: t holds NaN/Inf')
            t_arr = np.array((t,), dtype=np.float32)
        else:
            t_arr = np.asarray(t, dtype=np.float32).reshape(-1)
            if not np.all(np.isfinite(t_arr)):
                raise ValueError('predict: t holds NaN/Inf')
        desc = row if len(t_arr) == 1 else np.repeat(row, len(t_arr), axis=0)
        state, f_n, f_t, margin = self.session.run(None, {'t': t_arr, 'descriptor': desc})
        admissible = np.abs(f_t) <= row[0, 2] * np.abs(f_n) + np.float32(CONE_EPSILON)
        if scalar:
            state, f_n, f_t, margin, admissible = state[0], f_n[0], f_t[0], margin[0], admissible[0]
        return Prediction(state[..., 0], state[..., 1], state[..., 2], f_n, f_t, margin, admissible)


def torchscript_runner(path) -> Callable:
    """predict(material descriptor (4,), t array) -> Prediction-like tuple, of a TorchScript export."""
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')           # torch 2.13: torch.jit is deprecated (libtorch still loads it)
        module = torch.jit.load(str(path), map_location='cpu')

    def run(descriptor, t):
        t_arr = torch.as_tensor(np.asarray(t, dtype=np.float32).reshape(-1))
        d = torch.as_tensor(np.asarray(descriptor, dtype=np.float32).reshape(1, 4)).expand(len(t_arr), 4)
        with torch.no_grad():
            return tuple(x.numpy() for x in module(t_arr, d.contiguous()))
    return run


def parity_grid(model) -> tuple:
    """(materials, t): every material of the model's table and config/materials.yaml, and the time
    grid of config/dataset.yaml (t_start..t_end step dt)."""
    materials = {m.name: m for m in load_materials()}
    materials.update({m.name: m for m in model.materials})
    tc = load_config('dataset')['time']
    t = np.arange(float(tc['t_start']), float(tc['t_end']) + 0.5 * float(tc['dt']), float(tc['dt']))
    return list(materials.values()), t.astype(np.float32)


def parity(model: ContactModel, run: Callable, grid=None) -> Dict[str, float]:
    """Largest differences between `run(descriptor, t) -> (state, f_n, f_t, margin)` and
    ContactModel.predict (numpy and torch backends) on the test grid."""
    materials, t = parity_grid(model) if grid is None else grid
    worst = {'state_abs': 0.0, 'force_abs': 0.0, 'force_rel': 0.0, 'margin_abs': 0.0}
    for m in materials:
        got = run(m.descriptor(), t)
        for backend in ('numpy', 'torch'):
            ref = model.predict(m, t, backend=backend)
            scale = max(float(np.max(np.abs(ref.f_n))), float(np.max(np.abs(ref.f_t))), 1e-12)
            force = max(float(np.max(np.abs(got[1] - ref.f_n))), float(np.max(np.abs(got[2] - ref.f_t))))
            worst['state_abs'] = max(worst['state_abs'], float(np.max(np.abs(got[0] - ref.state()))))
            worst['force_abs'] = max(worst['force_abs'], force)
            worst['force_rel'] = max(worst['force_rel'], force / scale)
            worst['margin_abs'] = max(worst['margin_abs'], float(np.max(np.abs(got[3] - ref.margin))))
    worst['grid'] = f'{len(materials)} materials x {len(t)} times'
    return worst


def parity_ok(result: Dict[str, float], tolerance: float = TOLERANCE) -> bool:
    return result['state_abs'] <= tolerance and result['force_rel'] <= tolerance


def onnx_runner(path) -> Callable:
    exported = OnnxContactModel.load(path)

    def run(descriptor, t):
        p = exported.predict(np.asarray(descriptor, dtype=np.float64), t)
        return p.state(), p.f_n, p.f_t, p.margin
    return run


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].split(': ', 1)[-1],
                                epilog='The graph, its metadata and the check: see the module docstring '
                                       '(contact_estimator/models/export.py) and the README.')
    p.add_argument('checkpoint', help='trainer checkpoint (.pt, ContactModel.save)')
    p.add_argument('--onnx', metavar='OUT', help='write an ONNX model here (.onnx)')
    p.add_argument('--torchscript', metavar='OUT', help='write a TorchScript module here (e.g. .ts)')
    p.add_argument('--opset', type=int, default=OPSET, help='ONNX opset (default %(default)s)')
    p.add_argument('--tolerance', type=float, default=TOLERANCE,
                   help='largest accepted difference to the model on the test grid (default %(default)g)')
    p.add_argument('--no-check', action='store_true', help='skip the parity check on the test grid')
    return p


def _export_one(kind: str, model, out: str, args) -> Optional[dict]:
    t0 = time.perf_counter()
    print(f'[export] {kind} -> {out} ...', flush=True)
    if kind == 'onnx':
        export_onnx(model, out, args.checkpoint, args.opset)
    else:
        export_torchscript(model, out, args.checkpoint)
    size = Path(out).stat().st_size
    print(f'[export] {kind}: {size / 1024:.0f} KiB in {time.perf_counter() - t0:.1f} s', flush=True)
    if args.no_check:
        return None
    result = parity(model, onnx_runner(out) if kind == 'onnx' else torchscript_runner(out))
    ok = parity_ok(result, args.tolerance)
    print(f'[export] {kind} vs ContactModel.predict on {result["grid"]}: state max abs diff '
          f'{result["state_abs"]:.2e}, forces {result["force_abs"]:.2e} N ({result["force_rel"]:.2e} of the '
          f'largest), margin {result["margin_abs"]:.2e} N: {"OK" if ok else "FAILED"} (tolerance '
          f'{args.tolerance:g})', flush=True)
    return dict(result, ok=ok)


def main(argv: Optional[List[str]] = None) -> int:
    args = build_parser().parse_args(argv)
    if not (args.onnx or args.torchscript):
        print('export: nothing to do: give --onnx OUT and/or --torchscript OUT', file=sys.stderr)
        return 2
    torch.set_num_threads(1)
    try:
        model = ContactModel.load(args.checkpoint)
    except (FileNotFoundError, ValueError) as exc:
        print(f'export: {exc}', file=sys.stderr)
        return 1
    print(f'[export] {args.checkpoint}: method {model.method}, {len(model.materials)} materials', flush=True)
    try:
        results = [_export_one(kind, model, out, args) for kind, out in (('onnx', args.onnx),
                                                                         ('torchscript', args.torchscript)) if out]
    except ImportError as exc:
        print(f'export: {exc}: the ONNX export needs onnx and onnxscript, the check onnxruntime '
              f'(pinned in requirements/python.txt)', file=sys.stderr)
        return 1
    return 1 if any(r is not None and not r['ok'] for r in results) else 0


if __name__ == '__main__':
    sys.exit(main())
