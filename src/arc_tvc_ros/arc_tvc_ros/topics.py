"""Topic names of the graph and the lines its processes print (docs/interfaces.md).

Relative names follow the node namespace (``--ros-args -r __ns:=/car1`` moves the whole graph).
"""

from __future__ import annotations

CLOCK = '/clock'
TF = '/tf'
STATE = 'vehicle/state'
TRUTH = 'vehicle/truth'
ODOM = 'vehicle/odom'
STEERING = 'control/steering'
ACKERMANN = 'control/ackermann'
CAMBER = 'control/camber'
YAW_MOMENT = 'control/yaw_moment'
WHEEL_COMMAND = 'control/wheel_command'
MPC_STATUS = 'control/mpc_status'
PATH = 'planning/path'
TRAJECTORY = 'planning/trajectory'
TIMING = 'timing'
ENVIRONMENT = 'environment'
DIAGNOSTICS = '/diagnostics'

TYPES: dict[str, str] = {
    CLOCK: 'rosgraph_msgs/msg/Clock',
    TF: 'tf2_msgs/msg/TFMessage',
    STATE: 'arc_tvc_msgs/msg/VehicleState',
    TRUTH: 'arc_tvc_msgs/msg/PlantTruth',
    ODOM: 'nav_msgs/msg/Odometry',
    STEERING: 'arc_tvc_msgs/msg/SteeringCommand',
    ACKERMANN: 'ackermann_msgs/msg/AckermannDriveStamped',
    CAMBER: 'arc_tvc_msgs/msg/CamberCommand',
    YAW_MOMENT: 'arc_tvc_msgs/msg/YawMomentDemand',
    WHEEL_COMMAND: 'arc_tvc_msgs/msg/WheelCommand',
    MPC_STATUS: 'arc_tvc_msgs/msg/MpcStatus',
    PATH: 'nav_msgs/msg/Path',
    TRAJECTORY: 'arc_tvc_msgs/msg/Trajectory',
    TIMING: 'arc_tvc_msgs/msg/StepTiming',
    ENVIRONMENT: 'arc_tvc_msgs/msg/Environment',
    DIAGNOSTICS: 'diagnostic_msgs/msg/DiagnosticArray',
}
"""Every topic of the graph (the recorder writes them all) -> its message type."""

RECORDED = 'recorder/progress'

FLOW_TYPES: dict[str, str] = {RECORDED: 'builtin_interfaces/msg/Time'}
"""The graph's flow control -> its message type. Not recorded. ``recorder/progress``
(lockstep, latched): the stamp of the newest wheel command the recorder has written; the plant
runs at most ``record_lead`` ticks ahead of it."""

VIZ_SCENE = 'viz/scene'
VIZ_COURSE = 'viz/course'

VIEWER_TYPES: dict[str, str] = {
    VIZ_SCENE: 'visualization_msgs/msg/MarkerArray',
    VIZ_COURSE: 'visualization_msgs/msg/MarkerArray',
}
"""The live view's topics for rviz (``arc_tvc_sim.live``) -> their message type. Not recorded:
they are drawn from the recorded topics, and ``scripts/scene`` draws the same from a bag."""

CHANNELS = {'steering': STEERING, 'camber': CAMBER, 'yaw_moment': YAW_MOMENT,
            'wheel_command': WHEEL_COMMAND}
"""The schedule's command channels (arc_tvc_core.schedule) -> their topics."""

MODES = ('lockstep', 'realtime')

READY_LINE = 'arc_tvc: ready'
"""Printed on stdout by a node once its start gate is satisfied (graph.py waits on it)."""
WAITING_LINE = 'waiting for:'
"""Logged by a node's start gate every 5 s until it is ready, with what is missing (graph.py
names it when the node is not ready in time)."""
PROGRESS_LINE = 'arc_tvc: progress'
"""Printed on stdout by the plant with the completed fraction, about every 10 % of a run."""
DONE_LINE = 'arc_tvc: done'
"""Printed on stdout by the plant (or replay) when the run is over (or failed: then the
reason follows on the same line)."""
DISCOVERY_WAIT_S = 3.2
"""How long [s] after its nodes joined the domain a run starts at the earliest (the default of
``arc_tvc_sim.graph.Graph(discovery_wait=...)`` and ``run_sil --discovery-wait``).

Participants created at the same moment (a run's nodes) learn of an older one only when that
one announces itself again, which Fast DDS does every 3 s by default (ours every 0.25 s,
arc_tvc_ros/data/fastdds.xml): without the wait an outside listener started before the run was
matched only after the start in 9 of 45 runs, and a check of the domain for outside nodes by
the graph's own client, created with the nodes, missed them as well (docs/sil.md, "Start-up")."""
LIVE_LINE = 'arc_tvc: live'
"""Printed on stdout by the live view with its WebSocket address once it serves."""


def absolute(topic: str, namespace: str = '/') -> str:
    """Topic name resolved in ``namespace`` (relative names only)."""
    if topic.startswith('/'):
        return topic
    return namespace.rstrip('/') + '/' + topic
