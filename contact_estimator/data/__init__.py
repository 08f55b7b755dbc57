"""Contact data: per-material streams, synthetic generation, the study's dataset protocol, and the
contact stream as topics and bags (ROS-free)."""
from contact_estimator.data.contact_bag import read_contact_bag, write_contact_bag
from contact_estimator.data.protocol import DENSITIES, SCOPES, Dataset, Samples, build_dataset
from contact_estimator.data.series import ContactData, MaterialSeries
from contact_estimator.data.synthetic import (
                                              NOISE_MODES,
                                              add_noise,
                                              noise_scale,
                                              synthetic_contact_data,
)
from contact_estimator.data.topics import DEFAULT_ONSET_NS, FRAME_ID, KINDS, parse_topic, topic_name

__all__ = ['DENSITIES', 'DEFAULT_ONSET_NS', 'FRAME_ID', 'KINDS', 'NOISE_MODES', 'SCOPES',
           'ContactData', 'Dataset', 'MaterialSeries', 'Samples', 'add_noise', 'build_dataset',
           'noise_scale', 'parse_topic', 'read_contact_bag', 'synthetic_contact_data', 'topic_name',
           'write_contact_bag']
