"""Benchmark of the exported model: single-sample estimate latency per backend, in one run.

One model with the paper architecture (untrained weights: the cost depends on the architecture
only), exported with contact_estimator.models.export to ONNX and TorchScript. Measured, one thread
each (torch.set_num_threads(1), onnxruntime intra/inter-op 1), interleaved in `rounds` rounds of
`n` calls so that machine noise hits every backend alike:
  numpy        ContactModel.predict(material, t)                    (the estimator's default)
  torch        ContactModel.predict(material, t, backend='torch')
  onnx         OnnxContactModel.predict(material, t)                (the estimator's backend onnx)
  onnx_session the bare onnxruntime InferenceSession.run on 1 row   (what a consumer's call costs)
  torchscript  the traced module on 1 row under torch.no_grad()
Reported: median and p99 per call [us], ratios against numpy, export times, file sizes and the
parity on the test grid (models.export.parity).
"""
import tempfile
import time
from pathlib import Path

import numpy as np

BACKENDS = ('numpy', 'torch', 'onnx', 'onnx_session', 'torchscript')


def _callers(model, onnx_model, ts_module):
    import torch
    mat = model.material('material_3')
    row = mat.descriptor().astype(np.float32).reshape(1, 4)
    ts_row = torch.from_numpy(row)
    session = onnx_model.session

    def ts_call(t):
        with torch.no_grad():
            return ts_module(torch.tensor([t], dtype=torch.float32), ts_row)

    return {'numpy': lambda t: model.predict(mat, t),
            'torch': lambda t: model.predict(mat, t, backend='torch'),
            'onnx': lambda t: onnx_model.predict(mat, t),
            'onnx_session': lambda t: session.run(None, {'t': np.array([t], np.float32), 'descriptor': row}),
            'torchscript': ts_call}


def _latency(callers, n: int, rounds: int) -> dict:
    times = {name: [] for name in callers}
    for name, call in callers.items():          # warm-up
        for i in range(200):
            call((i % 500) * 0.01)
    for _ in range(rounds):
        for name, call in callers.items():
            samples = np.empty(n)
            for i in range(n):
                t = (i % 500) * 0.01
                t0 = time.perf_counter_ns()
                call(t)
                samples[i] = (time.perf_counter_ns() - t0) * 1e-3
            times[name].append(samples)
    out = {}
    for name, parts in times.items():
        arr = np.concatenate(parts)
        out[name] = {'median_us': round(float(np.median(arr)), 2), 'p99_us': round(float(np.percentile(arr, 99)), 2),
                     'calls': int(arr.size)}
    return out


def run(quick: bool = False) -> dict:
    import torch
    import warnings

    from contact_estimator.bench.estimator_latency import _paper_checkpoint
    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.models.export import OnnxContactModel, export_onnx, export_torchscript, onnx_runner, \
        parity, torchscript_runner
    torch.set_num_threads(1)
    n, rounds = (300, 2) if quick else (3000, 5)
    with tempfile.TemporaryDirectory(prefix='bench_export_') as tmp:
        ckpt = _paper_checkpoint(Path(tmp))
        model = ContactModel.load(ckpt)
        t0 = time.perf_counter()
        onnx_path = export_onnx(model, Path(tmp) / 'paper.onnx', str(ckpt))
        onnx_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        ts_path = export_torchscript(model, Path(tmp) / 'paper.ts', str(ckpt))
        ts_s = time.perf_counter() - t0
        with warnings.catch_warnings():
            warnings.simplefilter('ignore')
            ts_module = torch.jit.load(str(ts_path))
        checks = {'onnx': parity(model, onnx_runner(onnx_path)), 'torchscript': parity(model, torchscript_runner(ts_path))}
        latency = _latency(_callers(model, OnnxContactModel.load(onnx_path), ts_module), n, rounds)
        sizes = {'onnx_bytes': onnx_path.stat().st_size, 'torchscript_bytes': ts_path.stat().st_size}
    base = latency['numpy']['median_us']
    return {
        'model': 'paper architecture (config/training.yaml), untrained weights, method pinn',
        'threads': 1, 'calls_per_backend': n * rounds, 'rounds': rounds,
        'single_sample_latency_us': latency,
        'median_ratio_vs_numpy': {k: round(v['median_us'] / base, 3) for k, v in latency.items()},
        'export_s': {'onnx': round(onnx_s, 2), 'torchscript': round(ts_s, 2)}, 'sizes': sizes,
        'parity_on_test_grid': checks,
        'goal': 'parity: state max abs diff <= 1e-5 on the test grid (both formats)',
        'goal_met': all(c['state_abs'] <= 1e-5 and c['force_rel'] <= 1e-5 for c in checks.values()),
    }
