"""ament_python package definition for contact_estimator."""
import os
from glob import glob

from setuptools import find_packages, setup

PACKAGE = 'contact_estimator'
# The subcommands of contact_estimator/cli.py (test/test_cli.py checks that the two lists agree).
SUBCOMMANDS = ('generate', 'trainer', 'study', 'replay', 'estimator', 'estimator_lifecycle', 'recorder', 'demo',
               'bag', 'bench', 'export', 'observer')


def tree(folder):
    """data_files entries that install `folder` under share/<pkg>/, keeping sub-folders."""
    entries = {}
    for path in glob(os.path.join(folder, '**', '*'), recursive=True):
        if os.path.isfile(path):
            dest = os.path.join('share', PACKAGE, os.path.dirname(path))
            entries.setdefault(dest, []).append(path)
    return sorted(entries.items())


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
    ] + tree('config') + tree('msg_bags'),
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='contact_estimator developers',
    maintainer_email='dev@contact-estimator.invalid',
    description='Physics-guided soft-contact force estimation on ROS 2 (PINN/UDE, MCAP bags).',
    license='Apache-2.0',
    tests_require=['pytest'],
    # One executable per subcommand, same name (`ros2 run contact_estimator SUB` is
    # `contact-estimator SUB`); setup.cfg installs them under lib/contact_estimator/ for ros2 run.
    entry_points={
        'console_scripts': [f'{sub} = contact_estimator.cli:{sub}_main' for sub in SUBCOMMANDS]
        + ['contact-estimator = contact_estimator.cli:main'],
    },
)
