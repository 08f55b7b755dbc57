"""Model export (contact_estimator/models/export.py, `contact-estimator export`): every model kind as
ONNX and TorchScript, run with onnxruntime / libtorch's loader against ContactModel.predict on the
test grid (max abs state difference <= 1e-5), the self-describing metadata, the command line, and
the estimator running an exported file (backend onnx).

Oracles: ContactModel.predict of the same model (numpy and torch backends), onnxruntime itself (an
independent runtime), and the documented graph contract. Latency: contact-estimator bench --only
model_export (docs/bench/bench_model_export.json), never timed here.
"""
import json
import subprocess
import sys

import numpy as np
import pytest

from contact_estimator.models.export import (
    INPUTS,
    OUTPUTS,
    OnnxContactModel,
    export_onnx,
    export_torchscript,
    onnx_runner,
    parity,
    parity_grid,
    parity_ok,
    torchscript_runner,
)
from contact_estimator.training.config import METHODS


@pytest.fixture(scope='module')
def kind_dataset():
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.protocol import build_dataset
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_2', 'material_3', 'material_4')]
    cfg = deep_update(load_config('dataset'), {'time': {'t_end': 1.0}})
    return build_dataset(synthetic_contact_data(mats, cfg, noise_sigma=0.01, seed=1), 'sparse', None,
                         dataset_cfg=cfg)


@pytest.mark.parametrize('method', METHODS)
def test_every_model_kind_exports_with_parity(method, kind_dataset, tmp_path):
    """Each kind the trainer makes (a few epochs: the graph, not the fit, is under test), through
    the trainer's own construction path, so that a new kind is covered unchanged."""
    import onnx
    import torch

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.training.config import training_config
    from contact_estimator.training.trainer import train_model
    torch.manual_seed(0)
    tc = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 3}, 'stage2': {'epochs': 2},
                                                          'stage3': {'max_iter': 2}}})
    model = train_model(kind_dataset, method, tc, seed=0, progress=False)
    ckpt = model.save(tmp_path / f'{method}.pt')
    model = ContactModel.load(ckpt)
    onnx_path = export_onnx(model, tmp_path / f'{method}.onnx', str(ckpt))
    ts_path = export_torchscript(model, tmp_path / f'{method}.ts', str(ckpt))
    grid = parity_grid(model)
    assert len(grid[0]) == 10 and len(grid[1]) == 501          # config/materials.yaml x dataset grid
    for name, run in (('onnx', onnx_runner(onnx_path)), ('torchscript', torchscript_runner(ts_path))):
        result = parity(model, run, grid)
        assert parity_ok(result) and result['state_abs'] <= 1e-5, (method, name, result)
        assert result['force_rel'] <= 1e-5 and result['margin_abs'] <= 1e-5 * 1e4, (method, name, result)
    # The ONNX file describes itself (read with the onnx package, independently of the loader).
    proto = onnx.load(str(onnx_path))
    meta = {p.key: p.value for p in proto.metadata_props}
    assert meta['format'] == 'contact_estimator.onnx' and meta['method'] == method
    assert meta['config_hash'] == model.checkpoint_info['config_hash'] and len(meta['source_sha256']) == 64
    assert [m['name'] for m in json.loads(meta['materials'])] == [m.name for m in model.materials]
    assert [i.name for i in proto.graph.input] == list(INPUTS)
    assert [o.name for o in proto.graph.output] == list(OUTPUTS)
    # Batch size is dynamic: 1 row, 3 rows, and the same numbers as the model.
    exported = OnnxContactModel.load(onnx_path)
    for t in (0.37, np.array([0.0, 0.5, 1.25])):
        got, want = exported.predict('material_3', t), model.predict('material_3', t)
        assert got.f_n.shape == want.f_n.shape and np.array_equal(got.admissible, want.admissible)
        np.testing.assert_allclose(got.state(), want.state(), atol=1e-5)


def test_export_command_line_and_estimator_backend_onnx(tiny_model, tmp_path, rclpy_context):
    """`contact-estimator export M --onnx --torchscript`: rc 0 and OK parity lines; the estimator
    with backend onnx publishes the model's numbers; wrong files are refused with the reason."""
    onnx_path, ts_path = tmp_path / 'tiny.onnx', tmp_path / 'tiny.ts'
    proc = subprocess.run([sys.executable, '-m', 'contact_estimator.cli', 'export', str(tiny_model),
                           '--onnx', str(onnx_path), '--torchscript', str(ts_path)],
                          capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count(': OK (tolerance 1e-05)') == 2 and 'on 10 materials x 501 times' in proc.stdout
    assert onnx_path.is_file() and ts_path.is_file()
    from rclpy.parameter import Parameter

    from contact_estimator.models.contact_model import ContactModel
    from contact_estimator.ros.estimator_node import ContactEstimatorNode
    from contact_estimator.ros.messages import joint_state
    model = ContactModel.load(tiny_model)

    def node(path, backend):
        return ContactEstimatorNode(context=rclpy_context, parameter_overrides=[
            Parameter('mode', value='trajectory'), Parameter('model_path', value=str(path)),
            Parameter('backend', value=backend),
            Parameter('input_topic', value='/export/in'), Parameter('wrench_topic', value='/export/wrench'),
            Parameter('admissibility_topic', value='/export/adm'), Parameter('state_topic', value='/export/state'),
            Parameter('diagnostics_topic', value='/export/diag')])

    est = node(onnx_path, 'onnx')
    try:
        t0 = 1_800_000_000_000_000_000
        for i, t in enumerate((0.0, 0.01, 0.2, 1.5)):
            est.on_state(joint_state(t0 + int(t * 1e9), [0.001, 0.01, 0.0]))
            want = model.predict('material_3', t)
            assert est.stats.estimated == i + 1
            out, adm = est._out_wrench, est._out_adm
            np.testing.assert_allclose([out.wrench.force.z, out.wrench.force.x], [want.f_n, want.f_t],
                                       rtol=1e-5, atol=1e-4)
            assert adm.vector.y == (1.0 if bool(want.admissible) else 0.0)
        vals = est.diagnostics_values()
        assert vals['method'] == 'data' and est.model_error == ''
    finally:
        est.destroy_node()
    for path, backend, reason in ((tiny_model, 'onnx', 'backend onnx needs an .onnx file'),
                                  (onnx_path, 'numpy', 'is an exported ONNX model: set backend:=onnx')):
        bad = node(path, backend)
        try:
            assert reason in bad.model_error and bad.model is None, bad.model_error
        finally:
            bad.destroy_node()


def test_exported_file_checks_and_command_line_errors(tmp_path):
    junk = tmp_path / 'junk.onnx'
    junk.write_bytes(b'not a protobuf')
    with pytest.raises(ValueError, match='not a readable ONNX model'):
        OnnxContactModel.load(junk)
    # A valid ONNX model that is not ours: refused by its metadata.
    import onnx
    from onnx import TensorProto, helper
    graph = helper.make_graph([helper.make_node('Identity', ['t'], ['state'])], 'g',
                              [helper.make_tensor_value_info('t', TensorProto.FLOAT, [None])],
                              [helper.make_tensor_value_info('state', TensorProto.FLOAT, [None])])
    other = tmp_path / 'other.onnx'
    onnx.save(helper.make_model(graph, opset_imports=[helper.make_opsetid('', 18)]), str(other))
    with pytest.raises(ValueError, match='not a contact_estimator export'):
        OnnxContactModel.load(other)
    with pytest.raises(FileNotFoundError):
        OnnxContactModel.load(tmp_path / 'missing.onnx')
    cmd = [sys.executable, '-m', 'contact_estimator.cli', 'export']
    proc = subprocess.run(cmd + [str(tmp_path / 'missing.pt'), '--onnx', str(tmp_path / 'x.onnx')],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1 and 'model checkpoint not found' in proc.stderr and 'Traceback' not in proc.stderr
    proc = subprocess.run(cmd + [str(tmp_path / 'missing.pt')], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and 'give --onnx OUT and/or --torchscript OUT' in proc.stderr
    proc = subprocess.run(cmd + ['--help'], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and proc.stdout.startswith('usage: contact-estimator export')
