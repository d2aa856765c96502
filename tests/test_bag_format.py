"""Our bags are laid out as rosbag2 Jazzy writes them (MCAP storage, metadata version 9).

Two references: the layout of rosbag2 Jazzy's own encoders (``rosbag2_storage/yaml.hpp``
``convert<BagMetadata>``, ``convert<TopicMetadata>``, ``qos.cpp`` ``convert<rclcpp::QoS>`` at
version 9, and ``rosbag2_storage_mcap/src/mcap_storage.cpp`` for the channel metadata and the
``rosbag2`` metadata record), transcribed below; and the bag ``rosbags``' own
``Writer(version=9)`` writes for the same topic and QoS.
"""

import pytest
import yaml
from mcap.reader import make_reader
from rclpy.duration import Duration
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.rosbag2 import StoragePlugin, Writer

from arc_tvc_msgs.msg import SteeringCommand
from arc_tvc_ros.convert import header
from arc_tvc_ros.qos import reliable
from arc_tvc_sim.bag import BagWriter, qos_dict
from arc_tvc_sim.recorder import message_definitions, type_hash

pytestmark = pytest.mark.ros

TOPIC = '/control/steering'
TYPE = 'arc_tvc_msgs/msg/SteeringCommand'

# rosbag2 Jazzy, convert<BagMetadata>::encode, in its order.
BAG_KEYS = ['version', 'storage_identifier', 'duration', 'starting_time', 'message_count',
            'topics_with_message_count', 'compression_format', 'compression_mode',
            'relative_file_paths', 'files', 'custom_data', 'ros_distro']
# convert<TopicMetadata>::encode (version 9: the profiles as a YAML sequence, not a string).
TOPIC_KEYS = ['name', 'type', 'serialization_format', 'offered_qos_profiles',
              'type_description_hash']
# convert<rclcpp::QoS>::encode at version 9: policies by name (rmw_qos_*_to_str).
QOS_KEYS = ['history', 'depth', 'reliability', 'durability', 'deadline', 'lifespan',
            'liveliness', 'liveliness_lease_duration', 'avoid_ros_namespace_conventions']
# convert<rosbag2_storage::FileInformation>::encode.
FILE_KEYS = ['path', 'starting_time', 'duration', 'message_count']
# MCAPStorage::create_topic: the channel's metadata.
CHANNEL_KEYS = {'offered_qos_profiles', 'topic_type_hash'}

QOS = reliable(1000, deadline_s=0.04)


def payload(t_ns: int) -> bytes:
    from rclpy.serialization import serialize_message
    return serialize_message(SteeringCommand(header=header(t_ns, 'base_link'), delta_f=0.01))


def ours(tmp_path):
    bag = tmp_path / 'ours'
    writer = BagWriter(bag, 1024, {'scenario': 'dlc_60_wet'})
    cid = writer.add_topic(TOPIC, TYPE, message_definitions([TYPE])[TYPE], [qos_dict(QOS)],
                           type_hash(TYPE))
    for k in range(3):
        writer.write(cid, k * 20_000_000, payload(k * 20_000_000))
    writer.close()
    return bag


def theirs(tmp_path):
    def t(d: Duration) -> QosTime:
        return QosTime(d.nanoseconds // 1_000_000_000, d.nanoseconds % 1_000_000_000)
    qos = Qos(QosHistory.KEEP_LAST, QOS.depth, QosReliability.RELIABLE, QosDurability.VOLATILE,
              t(QOS.deadline), t(QOS.lifespan), QosLiveliness.SYSTEM_DEFAULT,
              t(QOS.liveliness_lease_duration), False)
    bag = tmp_path / 'theirs'
    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection(TOPIC, TYPE, msgdef=message_definitions([TYPE])[TYPE],
                                     rihs01=type_hash(TYPE), offered_qos_profiles=[qos])
        for k in range(3):
            writer.write(conn, k * 20_000_000, payload(k * 20_000_000))
    return bag


def info(bag):
    return yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']


def mcap_records(bag):
    with open(next(bag.glob('*.mcap')), 'rb') as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        metadata = {m.name: m for m in reader.iter_metadata()}
        return list(summary.channels.values()), list(summary.schemas.values()), metadata


def test_metadata_has_the_keys_of_rosbag2_jazzy_version_9_in_its_order(tmp_path):
    meta = info(ours(tmp_path))
    assert list(meta) == BAG_KEYS
    assert meta['version'] == 9 and meta['storage_identifier'] == 'mcap'
    assert meta['ros_distro'] == 'jazzy'
    topic = meta['topics_with_message_count'][0]
    assert list(topic) == ['topic_metadata', 'message_count']
    assert list(topic['topic_metadata']) == TOPIC_KEYS
    assert [list(f) for f in meta['files']] == [FILE_KEYS]
    profile = topic['topic_metadata']['offered_qos_profiles'][0]
    assert list(profile) == QOS_KEYS
    assert (profile['history'], profile['reliability'], profile['durability']) == (
        'keep_last', 'reliable', 'volatile')
    assert profile['deadline'] == {'sec': 0, 'nsec': 40_000_000}
    assert topic['topic_metadata']['type_description_hash'].startswith('RIHS01_')


def test_metadata_equals_what_rosbags_writes_at_version_9_for_the_same_topic(tmp_path):
    a, b = info(ours(tmp_path)), info(theirs(tmp_path))
    assert set(a) == set(b)
    for key in ('version', 'storage_identifier', 'duration', 'starting_time', 'message_count',
                'compression_format', 'compression_mode'):
        assert a[key] == b[key], key
    ta, tb = a['topics_with_message_count'][0], b['topics_with_message_count'][0]
    assert ta['message_count'] == tb['message_count'] == 3
    for key in TOPIC_KEYS:
        assert ta['topic_metadata'][key] == tb['topic_metadata'][key], key
    assert set(a['files'][0]) == set(b['files'][0])


def test_mcap_channels_schemas_and_metadata_record_equal_rosbags_at_version_9(tmp_path):
    (ca,), (sa,), ma = mcap_records(ours(tmp_path))
    (cb,), (sb,), mb = mcap_records(theirs(tmp_path))
    assert (ca.topic, ca.message_encoding) == (cb.topic, cb.message_encoding)
    # rosbag2 Jazzy stores the type hash in the channel too; rosbags (0.11) does not.
    assert set(ca.metadata) == CHANNEL_KEYS
    assert set(cb.metadata) <= CHANNEL_KEYS
    assert ca.metadata['topic_type_hash'] == type_hash(TYPE)
    assert yaml.safe_load(ca.metadata['offered_qos_profiles']) == yaml.safe_load(
        cb.metadata['offered_qos_profiles'])
    assert (sa.name, sa.encoding, sa.data) == (sb.name, sb.encoding, sb.data)
    assert set(ma) == set(mb) == {'rosbag2'}
    assert set(ma['rosbag2'].metadata) == set(mb['rosbag2'].metadata)
    serialized = [yaml.safe_load(m['rosbag2'].metadata['serialized_metadata']) for m in (ma, mb)]
    assert set(serialized[0]) == set(serialized[1])
    assert serialized[0]['version'] == serialized[1]['version'] == 9
