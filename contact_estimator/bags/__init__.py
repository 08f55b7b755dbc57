"""rosbag2-compatible MCAP bags without rosbag2: reader, writer, metadata, schemas, CDR, and the
`bag` tools (info, CSV export, reindex of a killed recording); ROS-free.

Independent of the contact data: any bag rosbag2 (Jazzy, metadata v4-v9) writes or reads.
"""
from contact_estimator.bags.export import export_csv
from contact_estimator.bags.info import bag_info
from contact_estimator.bags.mcap_file import BagFormatError, RawMessage
from contact_estimator.bags.metadata import (
                                             BagMetadata,
                                             MetadataError,
                                             default_qos_profiles,
                                             dump_qos_profiles,
                                             latched_qos_profiles,
                                             parse_qos_profiles,
                                             qos_profile,
)
from contact_estimator.bags.reader import BagReader, TopicInfo
from contact_estimator.bags.reindex import ReindexReport, reindex
from contact_estimator.bags.schemas import MessageSchema, SchemaNotFoundError, schema_for
from contact_estimator.bags.writer import BagWriteError, BagWriter

__all__ = ['BagFormatError', 'BagMetadata', 'BagReader', 'BagWriteError', 'BagWriter',
           'MessageSchema', 'MetadataError', 'RawMessage', 'ReindexReport', 'SchemaNotFoundError',
           'TopicInfo', 'bag_info', 'default_qos_profiles', 'dump_qos_profiles', 'export_csv',
           'latched_qos_profiles', 'parse_qos_profiles', 'qos_profile', 'reindex', 'schema_for']
