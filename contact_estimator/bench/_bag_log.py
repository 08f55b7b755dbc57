"""Bag reading at recording size (part of the physics_bags benchmark): a 1 kHz contact log.

The log is written the way the recorder node writes one (BagWriter.write_raw of wire CDR, zstd
chunks of 256 KiB closed by flush() every second of log, split into <name>_N.mcap every 100 MB of
CDR): one material, measured_state (JointState, 3 positions) and applied_force (WrenchStamped) at
1 kHz plus one descriptor; log time = stamp + 50..400 us, non-decreasing. Full: 1 h (7,200,001
messages, 7 files); quick: 1 min (120,001 messages, split every 2 MB: 6 files).

Each case runs in a fresh process (`python -m contact_estimator.bench._bag_log CASE PATH`), so its
peak RSS (VmHWM) is its own; CPU seconds (user + sys) are the main figure on a shared machine.
Cases: own_raw (BagReader.messages), lib_raw_stream (mcap StreamReader.records: the library's
cheapest path, no bag layer), lib_raw_reader (mcap make_reader().iter_messages(), log-time order),
own_contact (read_contact_bag -> ContactData), lib_contact (StreamReader messages into the same
numpy decoders), own_recover / lib_recover (the bag with its last file cut at 60 %, no
metadata.yaml: open + every recovered message).
"""
import importlib
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

RATE = 1000
ONSET_NS = 1_700_000_000 * 10**9


def _block(rng, i0: int, n: int):
    """Stamps, measured (delta, v, z) rows and applied wrench rows of samples i0 .. i0+n-1."""
    t = (i0 + np.arange(n)) / RATE
    delta = 1e-3 * (1 + np.sin(np.pi * t)) + 1e-5 * rng.standard_normal(n)
    v = 1e-3 * np.pi * np.cos(np.pi * t) + 1e-4 * rng.standard_normal(n)
    z = 1e-5 * np.tanh(v / 0.01) + 1e-6 * rng.standard_normal(n)
    zeros = np.zeros(n)
    f = 2000.0 * delta + 0.1 * rng.standard_normal(n)
    stamps = ONSET_NS + (i0 + np.arange(n, dtype=np.int64)) * 10**6
    return (stamps.tolist(), np.stack([delta, v, z], axis=1).tolist(),
            np.stack([zeros, zeros, f, zeros, zeros, zeros], axis=1).tolist())


def write_log(out: Path, seconds: float, split_bytes: int) -> dict:
    """Write the 1 kHz log (see module docstring), one second of samples at a time;
    {messages, files, mb, write_s}."""
    from contact_estimator.bags.writer import BagWriter
    from contact_estimator.data.contact_bag import joint_state_encoder, wrench_encoder
    from contact_estimator.data.topics import KINDS, descriptor_msg, qos_for, topic_name
    from contact_estimator.physics.materials import Material
    n = int(round(seconds * RATE))
    mat = Material('material_1', k=2000.0, c_n=5.0, sigma0=1e4, mu=0.4, v_s=0.01)
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    with BagWriter(out, chunk_size=262144, split_bytes=split_bytes, overwrite=True) as bag:
        names = {k: topic_name(mat.name, k) for k in ('measured_state', 'applied_force',
                                                       'descriptor')}
        for kind, topic in names.items():
            bag.add_topic(topic, KINDS[kind], qos_for(kind))
        bag.write(names['descriptor'], descriptor_msg(mat), ONSET_NS)
        enc_js = joint_state_encoder(bag.encoder(names['measured_state']))
        enc_w = wrench_encoder(bag.encoder(names['applied_force']))
        write, ms, af = bag.write_raw, names['measured_state'], names['applied_force']
        last = ONSET_NS
        for i0 in range(0, n, RATE):                 # one second of log, then flush()
            stamps, meas, applied = _block(rng, i0, min(RATE, n - i0))
            lat = rng.integers(50_000, 400_000, 2 * len(stamps)).tolist()
            for i, s in enumerate(stamps):           # receive time: stamp + latency, monotonic
                last = max(last, s + lat[2 * i])
                write(ms, enc_js(s, meas[i]), last, s)
                last = max(last, s + lat[2 * i + 1])
                write(af, enc_w(s, applied[i]), last, s)
            bag.flush()
    files = sorted(out.glob('*.mcap'))
    return {'messages': 2 * n + 1, 'files': len(files),
            'mb': round(sum(p.stat().st_size for p in files) / 1e6, 1),
            'write_s': round(time.perf_counter() - t0, 1)}


def cut_bag(src: Path, dst: Path, fraction: float = 0.6) -> dict:
    """dst: the files of src before its middle one, plus the middle one cut at `fraction` of
    its size, no metadata.yaml (a recorder killed mid-file; hard links where possible)."""
    files = sorted(src.glob('*.mcap'), key=lambda p: int(p.stem.rpartition('_')[2]))
    mid = len(files) // 2
    dst.mkdir(parents=True, exist_ok=True)
    for p in files[:mid]:
        try:
            os.link(p, dst / p.name)
        except OSError:
            (dst / p.name).write_bytes(p.read_bytes())
    blob = files[mid].read_bytes()
    cut = int(len(blob) * fraction)
    (dst / files[mid].name).write_bytes(blob[:cut])
    return {'files': mid + 1, 'cut_file': files[mid].name, 'cut_at_byte': cut,
            'cut_file_bytes': len(blob)}


def _mcap_files(path: Path):
    return sorted(Path(path).glob('*.mcap'), key=lambda p: int(p.stem.rpartition('_')[2]))


def _lib_stream_messages(path: Path):
    """Every Message record of the bag's files via mcap's StreamReader, up to a cut."""
    from mcap.records import Channel, Message
    from mcap.stream_reader import StreamReader

    from contact_estimator.bags.mcap_file import CUT_ERRORS
    for f in _mcap_files(path):
        with open(f, 'rb') as fh:
            topics = {}
            try:
                for rec in StreamReader(fh).records:
                    if isinstance(rec, Message):
                        yield topics.get(rec.channel_id), rec
                    elif isinstance(rec, Channel):
                        topics[rec.id] = rec.topic
            except CUT_ERRORS:
                pass


def _case(case: str, path: Path) -> dict:
    if case in ('own_raw', 'own_recover'):
        from contact_estimator.bags.reader import BagReader
        bag = BagReader(path)
        n = nbytes = 0
        for m in bag.messages():
            n += 1
            nbytes += len(m.data)
        return {'messages': n, 'bytes': nbytes, 'recovered': bag.recovered}
    if case in ('lib_raw_stream', 'lib_recover'):
        n = nbytes = 0
        for _topic, m in _lib_stream_messages(path):
            n += 1
            nbytes += len(m.data)
        return {'messages': n, 'bytes': nbytes}
    if case == 'lib_raw_reader':
        from mcap.reader import make_reader
        n = nbytes = 0
        for f in _mcap_files(path):
            with open(f, 'rb') as fh:
                for _s, _c, m in make_reader(fh).iter_messages(log_time_order=True):
                    n += 1
                    nbytes += len(m.data)
        return {'messages': n, 'bytes': nbytes}
    if case == 'own_contact':
        from contact_estimator.data.contact_bag import read_contact_bag
        (s,) = read_contact_bag(path).series
        return {'samples': len(s.t), 'messages': 2 * len(s.t) + 1,
                'checksum': float(np.sum(s.measured) + np.sum(s.f_ext))}
    if case == 'lib_contact':
        from contact_estimator.data.contact_samples import TopicStream
        streams = {}
        for topic, m in _lib_stream_messages(path):
            kind = topic.rpartition('/')[2]
            if topic not in streams:
                streams[topic] = TopicStream(topic, kind)
            streams[topic].add(m.data)
        arrays = {t.rpartition('/')[2]: s.arrays() for t, s in streams.items()
                  if not t.endswith('descriptor')}
        return {'samples': len(arrays['measured_state'][0]), 'messages': sum(map(len, streams.values())),
                'checksum': float(np.sum(arrays['measured_state'][1])
                                  + np.sum(arrays['applied_force'][1]))}
    raise ValueError(f'unknown case {case!r}')


def measure(case: str, path: Path) -> dict:
    """One case in this process: its result plus cpu_s, wall_s and peak_rss_mb."""
    for module in ('mcap.reader', 'mcap.stream_reader', 'contact_estimator.bags.reader',
                   'contact_estimator.data.contact_bag'):
        importlib.import_module(module)      # imports are not part of the measured time
    w0, c0 = time.perf_counter(), time.process_time()
    out = _case(case, Path(path))
    out.update(cpu_s=round(time.process_time() - c0, 3), wall_s=round(time.perf_counter() - w0, 3),
               peak_rss_mb=peak_rss_mb())
    return out


def peak_rss_mb() -> float:
    """This process's peak RSS: VmHWM (ru_maxrss survives exec on Linux: a child started by a big
    parent would report the parent's peak)."""
    try:
        for line in Path('/proc/self/status').read_text().splitlines():
            if line.startswith('VmHWM:'):
                return round(int(line.split()[1]) / 1024, 1)
    except OSError:
        pass
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def _in_fresh_process(case: str, path: Path) -> dict:
    env = dict(os.environ, OMP_NUM_THREADS='1', OPENBLAS_NUM_THREADS='1', MKL_NUM_THREADS='1')
    proc = subprocess.run([sys.executable, '-m', 'contact_estimator.bench._bag_log', case,
                           str(path)], capture_output=True, text=True, env=env, timeout=3600)
    if proc.returncode != 0:
        raise RuntimeError(f'bag log case {case} failed: {proc.stderr[-2000:]}')
    return json.loads(proc.stdout.strip().splitlines()[-1])


def bench_log(quick: bool, tmp: Path) -> dict:
    """Write the log, run every case in a fresh process, report rates and ratios."""
    seconds, split = (60, 2_000_000) if quick else (3600, 100_000_000)
    log, cut = tmp / 'log', tmp / 'log_cut'
    out = {'log_seconds': seconds, 'rate_hz': RATE, 'write': write_log(log, seconds, split)}
    out['cut'] = cut_bag(log, cut)
    cases = {c: (cut if c.endswith('recover') else log) for c in
             ('own_raw', 'lib_raw_stream', 'lib_raw_reader', 'own_contact', 'lib_contact',
              'own_recover', 'lib_recover')}
    res = {c: _in_fresh_process(c, p) for c, p in cases.items()}
    for r in res.values():
        r['msg_s_cpu'] = round(r['messages'] / r['cpu_s']) if r['cpu_s'] > 0 else None
    out['cases'] = res
    assert res['own_raw']['messages'] == res['lib_raw_stream']['messages'] == \
        res['lib_raw_reader']['messages'] == out['write']['messages'], res
    assert np.isclose(res['own_contact']['checksum'], res['lib_contact']['checksum'],
                      rtol=1e-12, atol=0), res
    assert res['own_recover']['messages'] == res['lib_recover']['messages'], res

    def ratio(lib, own):
        return round(res[lib]['cpu_s'] / res[own]['cpu_s'], 2)
    out['library_cpu_over_own'] = {
        'raw_vs_stream_reader': ratio('lib_raw_stream', 'own_raw'),
        'raw_vs_make_reader': ratio('lib_raw_reader', 'own_raw'),
        'contact_vs_stream_reader_same_decoders': ratio('lib_contact', 'own_contact'),
        'recover_vs_stream_reader': ratio('lib_recover', 'own_recover')}
    out['extra_cpu_s_per_hour_of_log_with_library'] = {
        'raw': round((res['lib_raw_stream']['cpu_s'] - res['own_raw']['cpu_s']) * 3600 / seconds, 1),
        'contact': round((res['lib_contact']['cpu_s'] - res['own_contact']['cpu_s'])
                         * 3600 / seconds, 1)}
    return out


if __name__ == '__main__':  # pragma: no cover - one case per process, see measure()
    print(json.dumps(measure(sys.argv[1], Path(sys.argv[2]))))
