"""Shared fixtures: an isolated DDS domain for the whole test session, the real bags, a tiny model,
the quick study, the synthetic contact data and the bag written from it."""
from pathlib import Path

import pytest

from contact_estimator.ros.ros_env import reserved_domain

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope='session', autouse=True)
def ros_env():
    """Loopback-only DDS in a domain reserved via domain_coordinator, for this process and children.

    Child processes get the returned dict as `env=`; rclpy.init() in-process uses os.environ.
    """
    with reserved_domain(apply_to_os_environ=True) as env:
        yield dict(env)


@pytest.fixture(scope='session')
def real_bags_dir():
    """test/data/real_bags: bags recorded by real rosbag2 (Apache-2.0, see its README and LICENSE)."""
    path = REPO / 'test' / 'data' / 'real_bags'
    assert (path / 'talker.mcap').is_file(), f'{path} lacks the real rosbag2 test bags'
    return path


@pytest.fixture
def rclpy_context(ros_env):
    """An initialised rclpy context on the isolated domain, shut down afterwards."""
    import rclpy
    from rclpy.context import Context
    ctx = Context()
    rclpy.init(context=ctx)
    try:
        yield ctx
    finally:
        ctx.try_shutdown()


@pytest.fixture(scope='session')
def tiny_model(tmp_path_factory):
    """A small data-only model trained here (seconds): 3 training materials + material_3 held out."""
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.protocol import build_dataset
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    from contact_estimator.training.config import training_config
    from contact_estimator.training.trainer import train_model
    mats = [m for m in load_materials() if m.name in ('material_1', 'material_2', 'material_3', 'material_4')]
    cfg = deep_update(load_config('dataset'), {'time': {'t_end': 2.0}})
    data = synthetic_contact_data(mats, cfg, noise_sigma=0.01, seed=1)
    ds = build_dataset(data, 'sparse', None, dataset_cfg=cfg)
    tc = training_config('quick', overrides={'schedule': {'stage1': {'epochs': 30}, 'stage2': {'epochs': 10},
                                                          'stage3': {'max_iter': 3}}})
    model = train_model(ds, 'data', tc, seed=0, progress=False)
    path = tmp_path_factory.mktemp('model') / 'tiny.pt'
    model.save(path, {'note': 'node tests tiny model'})
    return path


@pytest.fixture(scope='session')
def quick_study(tmp_path_factory):
    """The `--quick` study, trained for real on an embedded Ray instance (2 CPUs): its folder."""
    from contact_estimator import study
    from study_support import QUICK_ARGS
    out = tmp_path_factory.mktemp('study') / 'quick'
    assert study.main(QUICK_ARGS + ['--out', str(out)]) == 0
    return out


@pytest.fixture(scope='session')
def contact_data():
    """Synthetic contact data of all 10 materials (default dataset config, noise 0.01 relative)."""
    from contact_estimator.config import load_config
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    return synthetic_contact_data(load_materials(), load_config('dataset'), noise_sigma=0.01,
                                  noise_mode='relative', seed=0)


@pytest.fixture(scope='session')
def contact_bag_dir(contact_data, tmp_path_factory):
    """`contact_data` written by write_contact_bag: <tmp>/contact (metadata.yaml, contact_0.mcap)."""
    from contact_estimator.data.contact_bag import write_contact_bag
    path = tmp_path_factory.mktemp('bags') / 'contact'
    write_contact_bag(path, contact_data)
    return path


TRAINING_MATERIALS = ('material_1', 'material_4', 'material_7', 'material_3')


@pytest.fixture(scope='session')
def small():
    """Small training data for the training tests: 3 training materials + 1 held-out
    (material_3), 2 s of contact; (ContactData, dataset config)."""
    from contact_estimator.config import deep_update, load_config
    from contact_estimator.data.synthetic import synthetic_contact_data
    from contact_estimator.physics.materials import load_materials
    mats = [m for m in load_materials() if m.name in TRAINING_MATERIALS]
    dcfg = deep_update(load_config('dataset'), {'time': {'t_end': 2.0}})
    return synthetic_contact_data(mats, dcfg), dcfg
