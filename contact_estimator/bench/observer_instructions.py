"""Benchmark: machine instructions per observer update (valgrind's callgrind), for a shared host.

Wall time per update moves with the host (on the project machine the same code has run at 1x to
3x its quiet value from one day to the next, the unchanged UKF included); the number of
instructions the interpreter executes does not. This counts them for the rows of the observer
benchmark's update cost at 1 kHz on material_5 (observer.py: the classical LuGre EKF and the
learned EKF with an effect, noise given, and the same learned EKF with the noise estimated, the
node's default), against the same loop over the raw estimator (baseline in the same run): each as
callgrind's total for n updates minus that for 0 (the interpreter's start and imports), over n.
The wall time of the same loops, outside valgrind, comes beside it (ns per 1000 instructions: the
host's speed in this run). Skipped, with the reason, where valgrind is not installed.
CONTACT_ESTIMATOR_BENCH_BASELINE=<folder holding another contact_estimator package> (e.g. a
`git archive REV contact_estimator | tar -x -C DIR`): the same rows for that code too, in the same
run, and the ratios of this code's instructions to its.
"""
import os
import pickle
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CHILD = r'''
import pickle, sys, time
from contact_estimator.observer.ekf import ContactEKF
case = pickle.load(open(sys.argv[1], 'rb'))
kind, n = sys.argv[2], int(sys.argv[3])
cols, F, std, m = case['cols'], case['F'], case['std'], case['model']


class Raw:
    def reset(self, y):
        pass

    def update(self, dt, f0, f1, y):
        return m.k * y[0]


makers = {'raw_baseline': Raw,
          'ekf_lugre': lambda: ContactEKF(case['lugre'], noise_std=std),
          'ekf_learned_effect': lambda: ContactEKF(m, noise_std=std),
          'ekf_learned_effect_noise_estimated': lambda: ContactEKF(m, noise_std=case['guess'], adaptive_R=True)}
f = makers[kind]()
f.reset(cols[0])
t0 = time.perf_counter()
for i in range(1, n + 1):
    f.update(0.001, F[i - 1], F[i], cols[i])
print('us_per_update', (time.perf_counter() - t0) / max(n, 1) * 1e6)
'''
KINDS = ('raw_baseline', 'ekf_lugre', 'ekf_learned_effect', 'ekf_learned_effect_noise_estimated')


def _case(path: Path) -> None:
    from contact_estimator.bench.observer import _stream, effect_model
    from contact_estimator.observer.process import ProcessModel, initial_noise_guess
    from contact_estimator.physics.materials import load_materials, lookup
    m = lookup(load_materials(), 'material_5')
    effect = effect_model(m)
    _, F, _, meas, std = _stream(m, 0.001, 3.1)
    with open(path, 'wb') as fh:
        pickle.dump({'model': effect, 'lugre': ProcessModel.lugre(m, 1.3 * m.c_n),
                     'std': [float(s) for s in std[:2]], 'guess': initial_noise_guess(effect, ('delta', 'v')),
                     'cols': meas[:, :2].tolist(), 'F': F.tolist()}, fh)


def _child_env(src=None) -> dict:
    """The interpreter's own paths, so that the real binary (valgrind does not follow a venv's
    symlinked python) imports this package and its dependencies; a fixed hash seed and one BLAS
    thread (spinning threads made numpy's import vary by 8M instructions), so that the interpreter's
    start executes the same instructions in every run."""
    import contact_estimator
    paths = [str(src or Path(contact_estimator.__file__).resolve().parents[1])] + [p for p in sys.path if p]
    return dict(os.environ, PYTHONPATH=os.pathsep.join(paths), PYTHONDONTWRITEBYTECODE='1', PYTHONHASHSEED='0',
                OPENBLAS_NUM_THREADS='1', OMP_NUM_THREADS='1', MKL_NUM_THREADS='1')


def _instructions(valgrind: str, script: Path, case: Path, kind: str, n: int, env: dict) -> int:
    exe = os.path.realpath(sys.executable)
    out = subprocess.run([valgrind, '--tool=callgrind', '--callgrind-out-file=/dev/null', exe, str(script),
                          str(case), kind, str(n)], capture_output=True, text=True, env=env, timeout=1800)
    hit = re.search(r'Collected\s*:\s*([0-9]+)', out.stderr)
    if out.returncode != 0 or not hit:
        raise RuntimeError(f'callgrind failed for {kind} (rc {out.returncode}): {out.stderr[-400:]}')
    return int(hit.group(1))


def _rows(valgrind: str, script: Path, case: Path, n: int, env: dict) -> dict:
    rows = {}
    for kind in KINDS:
        ir = (_instructions(valgrind, script, case, kind, n, env)
              - _instructions(valgrind, script, case, kind, 0, env)) / n
        wall = subprocess.run([sys.executable, str(script), str(case), kind, str(n)], capture_output=True,
                              text=True, env=env, timeout=600, check=True).stdout
        us = float(wall.split()[-1])
        rows[kind] = {'instructions_per_update': round(ir), 'us_per_update': round(us, 2),
                      'ns_per_1k_instructions': round(us * 1e6 / ir, 2) if ir > 0 else None}
    base = rows['raw_baseline']['instructions_per_update']
    for row in rows.values():
        row['ratio_vs_raw_loop'] = round(row['instructions_per_update'] / base, 1) if base > 0 else None
    return rows


def run(quick: bool = False) -> dict:
    valgrind = shutil.which('valgrind')
    if valgrind is None:
        return {'status': 'skipped: valgrind is not installed (apt install valgrind)'}
    n = 300 if quick else 3000
    t0 = time.perf_counter()
    baseline = os.environ.get('CONTACT_ESTIMATOR_BENCH_BASELINE')
    with tempfile.TemporaryDirectory() as tmp:
        script, case = Path(tmp) / 'child.py', Path(tmp) / 'case.pkl'
        script.write_text(CHILD)
        _case(case)
        out = {'material_5@1kHz': _rows(valgrind, script, case, n, _child_env())}
        if baseline:
            rows = _rows(valgrind, script, case, n, _child_env(Path(baseline).resolve()))
            out['baseline_code'] = {'src': baseline, 'material_5@1kHz': rows}
            out['ratio_to_baseline_code'] = {
                k: round(out['material_5@1kHz'][k]['instructions_per_update'] / r['instructions_per_update'], 3)
                for k, r in rows.items() if k != 'raw_baseline'}
    out.update(updates=n, wall_s=round(time.perf_counter() - t0, 1))
    return out
