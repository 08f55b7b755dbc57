"""ament_python package definition for contact_estimator."""
import os
from glob import glob

from setuptools import find_packages, setup

PACKAGE = 'contact_estimator'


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
    entry_points={
        'console_scripts': [
            'replay = contact_estimator.ros.replay_node:main',
            'estimator = contact_estimator.ros.estimator_node:main',
            'recorder = contact_estimator.ros.recorder_node:main',
            'trainer = contact_estimator.training.cli:main',
            'contact-estimator = contact_estimator.cli:main',
        ],
    },
)
