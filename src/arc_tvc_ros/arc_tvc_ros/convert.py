"""The only conversions between messages and the core types (nodes, recorder, bag reader, replay).

Every function takes or returns the core types of ``arc_tvc_core``, the controllers' result
types and the scene's entities (``arc_tvc_sim.core.scene``); the messages' fields carry the
same names (docs/interfaces.md). The readers accept any object with the message's attributes,
so a message decoded from a bag (rosbags) converts like one received from DDS.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, PoseStamped, TransformStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import ColorRGBA, Header
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from arc_tvc_core.measurement import Measurement, PlantTruth
from arc_tvc_core.path import ReferencePath
from arc_tvc_core.validate import (
    COMMAND_FRAME,
    PATH_FRAME,
    STATE_FRAME,
    Reason,
    frame_reason,
    path_reason,
    speed_profile_reason,
)
from arc_tvc_msgs.msg import (
    CamberCommand,
    SteeringCommand,
    Trajectory,
    TrajectoryPoint,
    VehicleState,
    WheelCommand,
    YawMomentDemand,
)
from arc_tvc_msgs.msg import PlantTruth as PlantTruthMsg

_NS = 1_000_000_000


def stamp_ns(header) -> int:
    """A header's stamp as integer nanoseconds."""
    return time_ns(header.stamp)


def time_ns(t: Time) -> int:
    """``builtin_interfaces/Time`` as integer nanoseconds."""
    return t.sec * _NS + t.nanosec


def to_stamp(ns: int) -> Time:
    """``builtin_interfaces/Time`` of integer nanoseconds (>= 0)."""
    return Time(sec=ns // _NS, nanosec=ns % _NS)


def header(ns: int, frame_id: str) -> Header:
    return Header(stamp=to_stamp(ns), frame_id=frame_id)


# --- vehicle state and truth --------------------------------------------------------------------

def state_message(m: Measurement, ns: int) -> VehicleState:
    """``VehicleState`` of a measurement stamped ``ns`` [ns]."""
    return VehicleState(header=header(ns, STATE_FRAME), x=m.x, y=m.y, psi=m.psi, vx=m.vx,
                        vy=m.vy, r=m.r, beta=m.beta, ax=m.ax, ay=m.ay, omega=m.omega.tolist(),
                        delta_f=m.delta_f, gamma_r=m.gamma_r, mu_estimate=m.mu_estimate)


def measurement(msg) -> Measurement:
    """The :class:`Measurement` of a ``VehicleState`` (``t`` from the stamp)."""
    return Measurement(t=stamp_ns(msg.header) * 1e-9, x=msg.x, y=msg.y, psi=msg.psi, vx=msg.vx,
                       vy=msg.vy, r=msg.r, ax=msg.ax, ay=msg.ay,
                       omega=np.array(msg.omega, dtype=float), delta_f=msg.delta_f,
                       gamma_r=msg.gamma_r, mu_estimate=msg.mu_estimate)


def truth_message(t: PlantTruth, ns: int) -> PlantTruthMsg:
    """``PlantTruth`` message of the plant's truth stamped ``ns`` [ns]."""
    return PlantTruthMsg(header=header(ns, COMMAND_FRAME), fx=t.fx.tolist(), fy=t.fy.tolist(),
                         mz=t.mz.tolist(), fz=t.fz.tolist(), slip_angle=t.alpha.tolist(),
                         slip_ratio=t.kappa.tolist(), camber=t.camber.tolist(), roll=t.roll,
                         roll_rate=t.roll_rate, motor_torque=t.torque.tolist(),
                         motor_torque_limit=t.torque_limit.tolist(), delta_cmd=t.delta_cmd,
                         gamma_cmd=t.gamma_cmd, torque_cmd=t.torque_cmd.tolist())


def truth(msg) -> PlantTruth:
    """The core :class:`PlantTruth` of a ``PlantTruth`` message."""
    def a(values) -> np.ndarray:
        return np.array(values, dtype=float)
    return PlantTruth(fx=a(msg.fx), fy=a(msg.fy), mz=a(msg.mz), fz=a(msg.fz),
                      alpha=a(msg.slip_angle),
                      kappa=a(msg.slip_ratio), camber=a(msg.camber), roll=msg.roll,
                      roll_rate=msg.roll_rate, torque=a(msg.motor_torque),
                      torque_limit=a(msg.motor_torque_limit), delta_cmd=msg.delta_cmd,
                      gamma_cmd=msg.gamma_cmd, torque_cmd=a(msg.torque_cmd))


def odometry_message(m: Measurement, ns: int) -> Odometry:
    """``nav_msgs/Odometry`` of a measurement: pose in ``map``, twist in ``base_link``."""
    odom = Odometry(header=header(ns, STATE_FRAME), child_frame_id=COMMAND_FRAME)
    odom.pose.pose.position.x = m.x
    odom.pose.pose.position.y = m.y
    odom.pose.pose.orientation.z = math.sin(0.5 * m.psi)
    odom.pose.pose.orientation.w = math.cos(0.5 * m.psi)
    odom.twist.twist.linear.x = m.vx
    odom.twist.twist.linear.y = m.vy
    odom.twist.twist.angular.z = m.r
    return odom


def tf_message(m: Measurement, ns: int) -> TFMessage:
    """``/tf`` of a measurement: ``map`` -> ``base_link`` (the CG, heading only)."""
    t = TransformStamped(header=header(ns, STATE_FRAME), child_frame_id=COMMAND_FRAME)
    t.transform.translation.x = m.x
    t.transform.translation.y = m.y
    t.transform.rotation.z = math.sin(0.5 * m.psi)
    t.transform.rotation.w = math.cos(0.5 * m.psi)
    return TFMessage(transforms=[t])


# --- commands ---------------------------------------------------------------------------------

def steering_message(delta_f: float, ns: int) -> SteeringCommand:
    return SteeringCommand(header=header(ns, COMMAND_FRAME), delta_f=delta_f)


def camber_message(gamma_r: float, ns: int) -> CamberCommand:
    return CamberCommand(header=header(ns, COMMAND_FRAME), gamma_r=gamma_r)


def yaw_moment_message(delta_mz: float, fx_demand: float, ns: int) -> YawMomentDemand:
    return YawMomentDemand(header=header(ns, COMMAND_FRAME), delta_mz=delta_mz,
                           fx_demand=fx_demand)


def wheel_message(result, delta_mz: float, fx_demand: float, failed: np.ndarray,
                  ns: int) -> WheelCommand:
    """``WheelCommand`` of an allocation (``AllocationResult``) for the demand it served."""
    return WheelCommand(header=header(ns, COMMAND_FRAME), torque=result.torque.tolist(),
                        fx=result.fx.tolist(), mode=result.mode,
                        stability_index=result.stability_index, delta_mz=delta_mz,
                        mz_achieved=result.mz_achieved, fx_demand=fx_demand,
                        fx_achieved=result.fx_achieved,
                        saturated=[bool(s) for s in result.saturated],
                        failed=[bool(f) for f in failed],
                        equality_relaxed=bool(result.equality_relaxed),
                        fallback=bool(result.fallback), solver_status=result.status)


def environment_fields(msg) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                      np.ndarray]:
    """``arc_tvc_msgs/Environment`` as (grade_x, grade, bank_x, bank, wind), wind shape (3,).

    The plant's ``environment_update`` makes the environment of them (or says why not).
    """
    return (np.asarray(msg.grade_x, dtype=float), np.asarray(msg.grade, dtype=float),
            np.asarray(msg.bank_x, dtype=float), np.asarray(msg.bank, dtype=float),
            np.array([msg.wind.x, msg.wind.y, msg.wind.z]))


def steering_value(msg) -> float:
    return msg.delta_f


def ackermann_value(msg) -> float:
    """The road-wheel angle [rad] of an ``ackermann_msgs/AckermannDriveStamped``.

    The steering channel's alternative input; its speed, acceleration and jerk are not used.
    """
    return float(msg.drive.steering_angle)


def camber_value(msg) -> float:
    return msg.gamma_r


def torque_value(msg) -> np.ndarray:
    return np.array(msg.torque, dtype=float)


def mpc_status_cdr(result, config: str, ns: int) -> bytes:
    """The serialized ``MpcStatus`` of an MPC step (``MpcResult``), as rclpy would write it.

    Little-endian XCDR1 in the layout of ``rclpy.serialization.serialize_message`` of the same
    message, with zeros for padding (tests/test_mpc_status_cdr.py). Publishing a message object
    makes rclpy convert its predicted path, five Python objects per pose, to C: 0.75 ms a step
    for 100 poses (building and publishing) against 0.06 ms for writing these bytes.
    """
    w = _CdrWriter()
    w.header(ns, STATE_FRAME)
    w.string(config)
    w.string(result.status)
    w.pack('??', bool(result.solved), bool(result.fallback), align=1)
    w.pack('i', int(result.iterations), align=4)
    w.pack('5d', result.solve_time, result.slack, result.beta_bound, result.e_y, result.e_psi,
           align=8)
    xy = np.asarray(result.predicted_xy, dtype=float).reshape(-1, 2)
    w.header(ns, STATE_FRAME)                            # predicted_path.header
    w.poses(ns, STATE_FRAME, xy)
    w.doubles(result.predicted[:, 2])
    w.doubles(result.predicted[:, 3])
    return w.payload()


class _CdrWriter:
    """Little-endian XCDR1 as Fast DDS writes it.

    Alignment is counted from the end of the 4-byte encapsulation header; the payload is padded
    to 4 bytes, the padding counted in the header's options.
    """

    def __init__(self) -> None:
        self.buf = bytearray(b'\x00\x01\x00\x00')

    def align(self, size: int) -> None:
        self.buf += bytes(-(len(self.buf) - 4) % size)

    def pack(self, fmt: str, *values, align: int) -> None:
        self.align(align)
        self.buf += struct.pack(f'<{fmt}', *values)

    def string(self, text: str) -> None:
        data = text.encode()
        self.pack('I', len(data) + 1, align=4)
        self.buf += data + b'\x00'

    def header(self, ns: int, frame: str) -> None:
        sec, nanosec = divmod(ns, _NS)
        self.pack('iI', sec, nanosec, align=4)
        self.string(frame)

    def doubles(self, values: np.ndarray) -> None:
        self.pack('I', len(values), align=4)
        self.align(8)               # Fast CDR aligns an empty sequence's elements too
        self.buf += np.ascontiguousarray(values, dtype='<f8').tobytes()

    def poses(self, ns: int, frame: str, xy: np.ndarray) -> None:
        """A sequence of PoseStamped at ``xy`` (n, 2) [m], stamped alike, orientation identity.

        After the first pose every pose starts at the same offset modulo 8, so poses 1..n-1
        are one block of a fixed stride, written as a structured array.
        """
        self.pack('I', len(xy), align=4)
        if not len(xy):
            return
        start = len(self.buf)
        self.header(ns, frame)
        prefix = bytes(self.buf[start:])
        self.pack('7d', xy[0, 0], xy[0, 1], 0.0, 0.0, 0.0, 0.0, 1.0, align=8)
        if len(xy) == 1:
            return
        pad = -len(prefix) % 8
        rows = np.zeros(len(xy) - 1, np.dtype({
            'names': ['prefix', 'pose'], 'formats': [f'V{len(prefix)}', ('<f8', 7)],
            'offsets': [0, len(prefix) + pad], 'itemsize': len(prefix) + pad + 56}))
        rows['prefix'] = prefix
        rows['pose'][:, :2] = xy[1:]
        rows['pose'][:, 6] = 1.0
        self.buf += rows.tobytes()

    def payload(self) -> bytes:
        pad = -len(self.buf) % 4
        self.buf[3] = pad
        return bytes(self.buf + bytes(pad))


def _aligned(offset: int, size: int) -> int:
    return offset + (-offset) % size


def _cdr_string(data: memoryview, offset: int, byteorder: str = 'little') -> tuple[int, str]:
    """(the offset after it, the string) of the CDR string at ``offset`` (aligned to 4)."""
    offset = _aligned(offset, 4)
    n = int.from_bytes(data[offset:offset + 4], byteorder)
    if n < 1 or offset + 4 + n > len(data):
        raise ValueError('bad string length')
    return offset + 4 + n, bytes(data[offset + 4:offset + 3 + n]).decode()


_CDR_PRIMITIVES = {'double': 'd', 'float': 'f', 'int8': 'b', 'uint8': 'B', 'int16': 'h',
                   'uint16': 'H', 'int32': 'i', 'uint32': 'I', 'int64': 'q', 'uint64': 'Q',
                   'boolean': '?', 'octet': 'B', 'char': 'B', 'byte': 'B'}


class CdrReader:
    """Serialized messages of one type into namespaces of the same fields, read from the CDR.

    For types whose fields are a ``std_msgs/Header``, then primitives, fixed arrays of
    primitives and strings (the state, the truth, the commands), and for readers that only
    look (the live view): ``rclpy.serialization.deserialize_message`` runs the message class's
    Python field setters, several times the cost of one ``struct`` call per run of fixed-size
    fields. The CDR is read as Fast DDS writes it (little endian, alignment from the end of the
    4-byte encapsulation header); arrays come as tuples. Raises ValueError for a type it cannot
    read, and for a payload that is not little-endian CDR or is too short.
    """

    def __init__(self, cls: type) -> None:
        fields = list(cls.get_fields_and_field_types().items())
        if not fields or fields[0][1] != 'std_msgs/Header':
            raise ValueError(f'{cls.__name__}: its first field is not a std_msgs/Header')
        self._runs: list = []   # a string field's name, or a run of fixed-size fields
        for name, kind in fields[1:]:
            base, _, count = kind.partition('[')
            if kind == 'string':
                self._runs.append(name)
                continue
            if base not in _CDR_PRIMITIVES or (count and not count[:-1].isdigit()):
                raise ValueError(f'{cls.__name__}.{name}: {kind} is not read')
            field = (name, _CDR_PRIMITIVES[base], int(count[:-1]) if count else 0)
            if not self._runs or isinstance(self._runs[-1], str):
                self._runs.append([])
            self._runs[-1].append(field)
        self._formats: dict[tuple[int, int], tuple[struct.Struct, int]] = {}

    def _format(self, run: int, residue: int) -> tuple[struct.Struct, int]:
        """The struct of run ``run`` starting at ``residue`` mod 8, and its size [bytes]."""
        key = (run, residue)
        if key not in self._formats:
            position, parts = residue, ['<']
            for _, code, count in self._runs[run]:
                size = struct.calcsize(code)
                pad = (-position) % size
                parts.append(f'{pad}x{max(count, 1)}{code}')
                position += pad + size * max(count, 1)
            self._formats[key] = (struct.Struct(''.join(parts)), position - residue)
        return self._formats[key]

    def __call__(self, raw: bytes) -> SimpleNamespace:
        if len(raw) < 12 or raw[1] != 1:
            raise ValueError('not a little-endian CDR payload')
        data = memoryview(raw)[4:]
        try:
            sec, nanosec = struct.unpack_from('<iI', data, 0)
            offset, frame_id = _cdr_string(data, 8)
            out = SimpleNamespace(header=SimpleNamespace(
                stamp=SimpleNamespace(sec=sec, nanosec=nanosec), frame_id=frame_id))
            for i, run in enumerate(self._runs):
                if isinstance(run, str):
                    offset, value = _cdr_string(data, offset)
                    setattr(out, run, value)
                    continue
                fmt, size = self._format(i, offset % 8)
                values = fmt.unpack_from(data, offset)
                offset += size
                j = 0
                for name, _, count in run:
                    setattr(out, name, tuple(values[j:j + count]) if count else values[j])
                    j += max(count, 1)
        except (struct.error, ValueError) as exc:
            raise ValueError(f'truncated payload ({exc})') from exc
        return out


def prediction_of_cdr(raw: bytes) -> tuple[int, np.ndarray]:
    """Stamp [ns] and predicted positions (n, 2) [m] of a serialized ``MpcStatus``.

    Read from the CDR as Fast DDS writes it (little endian, alignment from the end of the
    4-byte encapsulation header), field by field of MpcStatus.msg up to the predicted path,
    whose poses are read at one stride as a path's (:func:`path_reference_of_cdr`); the rest is
    skipped. ``rclpy.serialization.deserialize_message`` builds five objects per predicted pose
    (about 0.4 ms a message), which the live view cannot afford at the MPC's rate. Raises
    ValueError for a payload that is not little-endian CDR or is too short.
    """
    if len(raw) < 12 or raw[1] != 1:
        raise ValueError('MpcStatus: not a little-endian CDR payload')
    data = memoryview(raw)[4:]

    def skip_string(offset: int) -> int:
        return _cdr_string(data, offset)[0]

    try:
        sec, nanosec = struct.unpack_from('<iI', data, 0)
        offset = skip_string(8)                         # header.frame_id
        offset = skip_string(skip_string(offset))       # config, solver_status
        offset = _aligned(offset + 2, 4) + 4            # solved, fallback; iterations
        offset = _aligned(offset, 8) + 5 * 8            # solve_time ... e_psi
        _, x, y, _ = _path_cdr(raw, False, _aligned(offset, 4))   # predicted_path
    except (struct.error, ValueError, UnicodeDecodeError) as exc:
        raise ValueError(f'MpcStatus: truncated payload ({exc})') from exc
    xy = np.column_stack([x, y])
    return sec * _NS + nanosec, xy


# --- paths ------------------------------------------------------------------------------------

def path_message(path: ReferencePath, ns: int = 0) -> Path:
    """``nav_msgs/Path`` of a reference path's points (``map``), heading as orientation."""
    prev = path.preview(path.s)
    head = header(ns, STATE_FRAME)
    msg = Path(header=head)
    for x, y, psi in zip(prev.x, prev.y, prev.psi):
        pose = PoseStamped(header=head)
        pose.pose.position.x = float(x)
        pose.pose.position.y = float(y)
        pose.pose.orientation.z = math.sin(0.5 * psi)
        pose.pose.orientation.w = math.cos(0.5 * psi)
        msg.poses.append(pose)
    return msg


def path_points(msg) -> tuple[np.ndarray, np.ndarray]:
    """Positions (x, y) [m] of the poses of a ``nav_msgs/Path``, shape (n,) each."""
    x = np.array([pose.pose.position.x for pose in msg.poses], dtype=float)
    y = np.array([pose.pose.position.y for pose in msg.poses], dtype=float)
    return x, y


def trajectory_message(path: ReferencePath, ns: int = 0) -> Trajectory:
    """``arc_tvc_msgs/Trajectory`` of a reference path with its speed profile (``map``)."""
    prev = path.preview(path.s)
    msg = Trajectory(header=header(ns, STATE_FRAME))
    for x, y, psi, v in zip(prev.x, prev.y, prev.psi, prev.speed):
        point = TrajectoryPoint(longitudinal_velocity_mps=float(v))
        point.pose.position.x = float(x)
        point.pose.position.y = float(y)
        point.pose.orientation.z = math.sin(0.5 * psi)
        point.pose.orientation.w = math.cos(0.5 * psi)
        msg.points.append(point)
    return msg


def trajectory_points(msg) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions (x, y) [m] and reference speeds [m/s] of a Trajectory, shape (n,) each."""
    x = np.array([p.pose.position.x for p in msg.points], dtype=float)
    y = np.array([p.pose.position.y for p in msg.points], dtype=float)
    v = np.array([p.longitudinal_velocity_mps for p in msg.points], dtype=float)
    return x, y, v


def path_reference(msg, speed: float) -> tuple[Reason | None, ReferencePath | None]:
    """The reference path of a ``nav_msgs/Path`` or ``arc_tvc_msgs/Trajectory`` message.

    A Path's poses get the constant ``speed`` [m/s], a Trajectory's points their own
    ``longitudinal_velocity_mps``. Returns (the reason it is rejected, None) or (None, the path):
    the MPC follows what this accepts, and the KPIs of a run on an outside path are computed
    against it.
    """
    if hasattr(msg, 'points'):
        x, y, v = trajectory_points(msg)
        reason = path_reason(x, y, 'points') or speed_profile_reason(v)
    else:
        x, y = path_points(msg)
        v = np.full(len(x), float(speed))
        reason = path_reason(x, y)
    reason = reason or frame_reason(msg.header.frame_id, PATH_FRAME)
    return (reason, None) if reason else (None, ReferencePath(x, y, v))


def path_reference_of_cdr(raw: bytes, trajectory: bool, speed: float
                          ) -> tuple[Reason | None, ReferencePath | None]:
    """:func:`path_reference` of a serialized ``nav_msgs/Path`` (or ``Trajectory``) payload.

    Reads the positions (and speeds) straight from the CDR bytes: rclpy's deserializer builds a
    Python object per pose, about 1 s of the interpreter for 10,000 poses, which would hold the
    MPC's step thread off for as long. A payload that does not decode is rejected
    (``undecodable``), never raised.
    """
    field = 'points' if trajectory else 'poses'
    try:
        frame, x, y, v = _path_cdr(raw, trajectory)
    except (struct.error, ValueError, UnicodeDecodeError) as err:
        return Reason(field, 'undecodable', f'payload does not decode ({err})'), None
    if trajectory:
        reason = path_reason(x, y, field) or speed_profile_reason(v)
    else:
        v = np.full(len(x), float(speed))
        reason = path_reason(x, y)
    reason = reason or frame_reason(frame, PATH_FRAME)
    return (reason, None) if reason else (None, ReferencePath(x, y, v))


def _path_cdr(raw: bytes, trajectory: bool, start: int = 0
              ) -> tuple[str, np.ndarray, np.ndarray, np.ndarray | None]:
    """(frame_id, x, y, speeds or None) of a Path or Trajectory payload (XCDR1, either endian).

    The message, or a Path field of one at ``start`` (an offset aligned to 4 in the data after
    the encapsulation header, where its header's stamp begins). Offsets align to the
    primitive's size counted from the end of the 4-byte encapsulation header. A Trajectory's
    points have a fixed size (88 bytes from the first pose on); a Path's poses carry a frame_id
    string each, so their offsets are found one by one.
    """
    if len(raw) < 4 or raw[0] != 0 or raw[1] not in (0, 1):
        raise ValueError('not a CDR payload')
    end = '<' if raw[1] == 1 else '>'
    u32 = struct.Struct(f'{end}I')
    body = memoryview(raw)[4:]
    size = len(body)

    byteorder = 'little' if end == '<' else 'big'

    def string_end(at: int) -> int:
        return _cdr_string(body, at, byteorder)[0]

    at, frame = _cdr_string(body, start + 8, byteorder)   # after header.stamp (8 bytes)
    at = _aligned(at, 4)
    (count,) = u32.unpack_from(body, at)
    at += 4
    if count * (88 if trajectory else 64) > size - at:
        raise ValueError(f'{count} elements cannot fit in {size} bytes')
    if trajectory:
        pose = _aligned(at + 8, 8)            # after time_from_start, aligned to 8
        if count and pose + 88 * (count - 1) + 80 > size:
            raise ValueError(f'{count} points run past the end')

        def column(offset: int, dtype: str) -> np.ndarray:
            return np.ndarray((count,), f'{end}{dtype}', body, pose + offset, (88,)).copy()
        return frame, column(0, 'f8'), column(8, 'f8'), column(56, 'f4').astype(float)
    xy = struct.Struct(f'{end}dd')
    x = np.empty(count)
    y = np.empty(count)
    i = 0
    while i < count:
        at = _aligned(string_end(at + 8), 8)    # header, then the pose aligned to 8
        x[i], y[i] = xy.unpack_from(body, at)
        at += 56
        i += 1
        if i == 1 and count > 1 and at + 12 <= size:
            # From the second pose on each starts aligned to 8: if every frame_id has the
            # second one's length (the rule), the poses lie at one stride: read them at once.
            (length,) = u32.unpack_from(body, at + 8)
            offset = _aligned(12 + length, 8)     # of the pose in its PoseStamped
            stride = offset + 56
            n = count - 1
            if length and at + stride * n <= size and np.all(
                    np.ndarray((n,), f'{end}u4', body, at + 8, (stride,)) == length):
                x[1:] = np.ndarray((n,), f'{end}f8', body, at + offset, (stride,))
                y[1:] = np.ndarray((n,), f'{end}f8', body, at + offset + 8, (stride,))
                at += stride * n
                break
    if at > size:
        raise ValueError(f'{count} poses run past the end')
    return frame, x, y, None


# --- the run log of recorded messages ---------------------------------------------------------

@dataclass(frozen=True)
class UpperLevel:
    """The MPC's step as the log records it, from its messages (the fields of ``MpcResult``).

    Steer and camber are not among them: the log takes the commands the plant applied from
    its truth.
    """

    delta_mz: float
    fx_demand: float
    e_y: float
    e_psi: float
    slack: float
    fallback: bool
    solve_time: float


@dataclass(frozen=True)
class LowerLevel:
    """The allocator's step as the log records it (the fields of ``AllocationResult``).

    The torques are not among them: the log takes those the plant applied from its truth.
    """

    fx: np.ndarray
    mode: int
    stability_index: float
    mz_achieved: float
    saturated: np.ndarray
    fallback: bool
    equality_relaxed: bool
    solve_time: float


def upper_level(yaw_moment, status) -> UpperLevel:
    """The MPC's step of one period from its demand and its status of that period."""
    return UpperLevel(delta_mz=yaw_moment.delta_mz, fx_demand=yaw_moment.fx_demand,
                      e_y=status.e_y, e_psi=status.e_psi, slack=status.slack,
                      fallback=status.fallback, solve_time=status.solve_time)


def lower_level(wheel, compute_time: float) -> LowerLevel:
    """The allocator's step from its ``WheelCommand`` and the compute time of its timing."""
    return LowerLevel(fx=np.array(wheel.fx, dtype=float), mode=int(wheel.mode),
                      stability_index=wheel.stability_index, mz_achieved=wheel.mz_achieved,
                      saturated=np.array(wheel.saturated, dtype=bool), fallback=wheel.fallback,
                      equality_relaxed=wheel.equality_relaxed, solve_time=compute_time)


# --- the scene (rviz) -------------------------------------------------------------------------

MARKER_TYPES = {'box': Marker.CUBE, 'cylinder': Marker.CYLINDER, 'cone': Marker.CYLINDER}
"""Marker type of each scene shape: rviz has no cone, a cone is drawn as its cylinder."""


def _color(rgba) -> ColorRGBA:
    r, g, b, a = (float(c) for c in rgba)
    return ColorRGBA(r=r, g=g, b=b, a=a)


def marker_array(entities) -> MarkerArray:
    """``visualization_msgs/MarkerArray`` of scene entities (``arc_tvc_sim.core.scene.Entity``).

    One marker per primitive, in ``map``, namespace the entity's id, ids counted in the entity's
    order (solids, then lines), so that each new entity replaces the markers of the last one.
    """
    out = MarkerArray()
    for entity in entities:
        head = header(entity.stamp_ns, STATE_FRAME)
        k = 0
        for solids in entity.solids:
            kind, color = MARKER_TYPES[solids.shape], _color(solids.color)
            for p, q, s in zip(solids.position.tolist(), solids.orientation.tolist(),
                               solids.size.tolist()):
                marker = Marker(header=head, ns=entity.id, id=k, type=kind, action=Marker.ADD,
                                color=color)
                pose = marker.pose
                pose.position.x, pose.position.y, pose.position.z = p
                o = pose.orientation
                o.x, o.y, o.z, o.w = q
                marker.scale.x, marker.scale.y, marker.scale.z = s
                out.markers.append(marker)
                k += 1
        for line in entity.lines:
            marker = Marker(header=head, ns=entity.id, id=k, type=Marker.LINE_STRIP,
                            action=Marker.ADD, color=_color(line.color))
            marker.pose.orientation.w = 1.0
            marker.scale.x = float(line.width)
            marker.points = [Point(x=x, y=y, z=z) for x, y, z in line.points.tolist()]
            out.markers.append(marker)
            k += 1
    return out
