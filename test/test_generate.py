"""`contact-estimator generate`: simulate and write the dataset bag."""

import numpy as np
import pytest

from contact_estimator.data import contact_bag



def test_generate_cli(tmp_path, capsys):
    from contact_estimator.data import generate
    out = tmp_path / 'gen'
    args = ['--out', str(out), '--materials', 'material_1,3', '--noise', '0.02',
            '--noise-mode', 'absolute', '--seed', '5']
    assert generate.main(args) == 0
    printed = capsys.readouterr().out
    assert str(out) in printed and 'material_3[zero_shot]' in printed and 'sigma=0.02' in printed
    data = contact_bag.read_contact_bag(out)
    assert [s.material.name for s in data.series] == ['material_1', 'material_3']
    assert data.source['noise'] == {'sigma': 0.02, 'mode': 'absolute', 'seed': 5}
    resid = np.concatenate([s.measured - s.true_state for s in data.series])
    assert abs(np.std(resid) - 0.02) < 0.002
    first = (out / 'gen_0.mcap').read_bytes()
    assert generate.main(args) == 2                          # exists
    assert 'already holds a bag' in capsys.readouterr().err
    assert generate.main(args + ['--force']) == 0
    assert (out / 'gen_0.mcap').read_bytes() == first         # deterministic
    assert generate.main(['--out', str(tmp_path / 'x'), '--materials', 'unobtainium']) == 2
    assert generate.main(['--out', str(tmp_path / 'y'), '--materials', 'train', '--no-truth',
                          '--noise', '0']) == 0
    train = contact_bag.read_contact_bag(tmp_path / 'y')
    assert len(train.series) == 7 and all(s.true_state is None for s in train.series)
    with pytest.raises(SystemExit):
        generate.main(['--help'])
