"""rosbag2-compatible MCAP bags without rosbag2: reader, writer, metadata, schemas, CDR (ROS-free).

Independent of the contact data: any bag rosbag2 (Jazzy, metadata v4-v9) writes or reads.
"""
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
from contact_estimator.bags.schemas import MessageSchema, SchemaNotFoundError, schema_for
from contact_estimator.bags.writer import BagWriteError, BagWriter

__all__ = ['BagFormatError', 'BagMetadata', 'BagReader', 'BagWriteError', 'BagWriter',
           'MessageSchema', 'MetadataError', 'RawMessage', 'SchemaNotFoundError', 'TopicInfo',
           'default_qos_profiles', 'dump_qos_profiles', 'latched_qos_profiles',
           'parse_qos_profiles', 'qos_profile', 'schema_for']
