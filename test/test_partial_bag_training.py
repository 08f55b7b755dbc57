"""`contact-estimator train` on a bag cut in half: refused unless --allow-partial, and then the
checkpoint's provenance records what was recovered."""
from contact_estimator.data import contact_bag
from contact_estimator.data.series import ContactData
from contact_estimator.models.contact_model import ContactModel
from contact_estimator.training.cli import main as trainer_main

from bag_helpers import chunk_layout


def test_cut_bag_is_refused_unless_allow_partial(contact_data, tmp_path, capsys):
    two = ContactData([contact_data.get('material_1'), contact_data.get('material_3')],
                      contact_data.source)
    full = tmp_path / 'full'
    contact_bag.write_contact_bag(full, two, chunk_size=8192)
    layout = chunk_layout(full / 'full_0.mcap')
    blob = (full / 'full_0.mcap').read_bytes()
    mid = layout[len(layout) // 2]
    cut_at = (mid[0] + mid[1]) // 2                        # about half the file, inside a chunk
    cut = tmp_path / 'cut'
    cut.mkdir()
    (cut / 'cut_0.mcap').write_bytes(blob[:cut_at])        # killed mid-recording, no metadata
    n_kept = sum(n for _, end, n in layout if end <= cut_at)
    out = tmp_path / 'model.pt'
    argv = ['--bag', str(cut), '--preset', 'quick', '--method', 'data', '--out', str(out),
            '--no-progress', '--set', 'schedule.stage1.epochs=3', '--set', 'schedule.stage2.epochs=2',
            '--set', 'schedule.stage3.max_iter=1']
    assert trainer_main(argv) == 2
    err = capsys.readouterr().err
    assert 'is partial: recovered from a cut or killed recording' in err, err
    assert f'cut_0.mcap: {n_kept} messages from' in err and f'of {cut_at} bytes' in err
    assert '--allow-partial' in err and 'bag reindex' in err
    assert not out.exists()
    # the whole bag trains without the flag (nothing partial about it)
    assert 'partial' not in str(contact_bag.partial_bag(contact_bag.read_contact_bag(full).source))
    assert trainer_main(argv + ['--allow-partial']) == 0
    prov = ContactModel.load(out).provenance
    assert prov['recovered'] is True
    rec = prov['recovery']
    assert rec['messages'] == n_kept == rec['bag_messages']
    assert [f['name'] for f in rec['files']] == ['cut_0.mcap']
    assert rec['files'][0]['size'] == cut_at and rec['files'][0]['bytes_read'] <= cut_at
    assert any('no valid footer' in n for n in rec['notes'])
    assert any('cut off' in n for n in rec['notes'])
