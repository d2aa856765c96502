"""Bag readers skip undecodable messages, count them per topic and keep the recorded order.

The bag is written by hand, with garbage among the messages as another node's lands in one.
"""

from collections import Counter

import pytest
from rclpy.serialization import serialize_message

from arc_tvc_msgs.msg import SteeringCommand
from arc_tvc_ros import topics as tp
from arc_tvc_ros.convert import header
from arc_tvc_ros.qos import diagnostics_qos, reliable
from arc_tvc_sim.bag import (
    BagWriter,
    bag_faults,
    payloads,
    qos_dict,
    raw_messages,
    read_bag,
    read_messages,
)
from arc_tvc_sim.recorder import message_definitions, type_hash

pytestmark = pytest.mark.ros

STEER = 'arc_tvc_msgs/msg/SteeringCommand'
DIAG = 'diagnostic_msgs/msg/DiagnosticArray'


def steering(delta_f: float, t_ns: int) -> bytes:
    return serialize_message(SteeringCommand(header=header(t_ns, 'base_link'), delta_f=delta_f))


@pytest.fixture
def bag(tmp_path):
    """Steering commands in several chunks, with garbage among them."""
    out = tmp_path / 'bag'
    writer = BagWriter(out, 1024, {})
    defs = message_definitions([STEER, DIAG])
    steer = writer.add_topic('/control/steering', STEER, defs[STEER], [qos_dict(reliable(10))],
                             type_hash(STEER))
    diag = writer.add_topic('/diagnostics', DIAG, defs[DIAG], [qos_dict(diagnostics_qos())],
                            type_hash(DIAG))
    good = steering(0.1, 0)
    # Truncated (the header's frame_id cut), empty, too long, a string without its end.
    garbage = [good[:24], b'', good + b'\0' * 8, b'\x00\x01\x00\x00' + b'\xff' * 40]
    for k in range(60):
        t = k * 20_000_000
        # Two of one stamp (another node's after the graph's): the reader keeps their order.
        writer.write(steer, t, steering(0.001 * k, t))
        writer.write(steer, t, steering(-0.001 * k, t))
        if k < len(garbage):
            writer.write(steer, t, garbage[k])
    writer.write(diag, 0, b'\x00\x01\x00\x00garbage')
    writer.close()
    return out


def test_read_messages_skips_and_counts_undecodable_ones_and_keeps_the_recorded_order(bag):
    undecodable = Counter()
    msgs = [(t, m.delta_f) for topic, t, m in read_messages(bag, undecodable=undecodable)]
    assert undecodable == {'/control/steering': 4, '/diagnostics': 1}
    assert msgs == [(k * 20_000_000, s * 0.001 * k) for k in range(60) for s in (1, -1)]


def test_every_reader_survives_them(bag):
    counts = Counter()
    assert len(payloads(bag, undecodable=counts)['control/steering']) == 120
    assert counts == {'/control/steering': 4, '/diagnostics': 1}
    counts = Counter()
    assert len(raw_messages(bag, ['/control/steering'], counts)) == 120
    assert counts == {'/control/steering': 4}
    assert bag_faults(bag) == {'rejected_inputs': {}, 'fallbacks': {}}
    rec = read_bag(bag)
    assert rec.undecodable == {tp.STEERING: 4, tp.DIAGNOSTICS: 1}
    assert len(rec.stamps[tp.STEERING]) == 120
