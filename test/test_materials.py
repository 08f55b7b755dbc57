"""physics.materials: the material table (the paper's Table 4) and lookups by name."""
import pytest

from contact_estimator.physics.materials import (
    TRAIN,
    ZERO_SHOT,
    Material,
    index_of,
    load_materials,
    lookup,
)

MATERIALS = load_materials()


def test_material_table_is_the_issue_table():
    table = {m.id: (m.k, m.c_n, m.sigma0, m.mu, m.v_s, m.split) for m in MATERIALS}
    assert table == {
        1: (1000, 40, 80, 0.30, 0.0150, TRAIN), 2: (3000, 70, 200, 0.40, 0.0100, TRAIN),
        3: (6000, 110, 350, 0.50, 0.0070, ZERO_SHOT), 4: (10000, 150, 500, 0.60, 0.0040, TRAIN),
        5: (15000, 200, 700, 0.80, 0.0020, TRAIN), 6: (2000, 55, 140, 0.35, 0.0125, ZERO_SHOT),
        7: (4500, 90, 275, 0.45, 0.0085, TRAIN), 8: (8000, 130, 425, 0.55, 0.0055, TRAIN),
        9: (12000, 175, 600, 0.70, 0.0030, ZERO_SHOT), 10: (5000, 100, 300, 0.48, 0.0080, TRAIN)}


def test_lookup_by_name_names_the_known_materials():
    assert lookup(MATERIALS, 'material_6').k == 2000.0
    assert index_of(MATERIALS, 'material_10') == 9
    with pytest.raises(KeyError, match=r"unknown material 'material_99'.*material_1"):
        lookup(MATERIALS, 'material_99')


def test_bad_entries_are_refused_with_the_reason():
    good = MATERIALS[0].to_dict()
    with pytest.raises(ValueError, match='lacks'):
        Material.from_dict({k: v for k, v in good.items() if k != 'sigma0'})
    with pytest.raises(ValueError, match='c_n must be finite and > 0'):
        Material.from_dict(dict(good, c_n=-1.0))
    with pytest.raises(ValueError, match='split'):
        Material.from_dict(dict(good, split='holdout'))
