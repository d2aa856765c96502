"""The only conversions between messages and the core types (nodes, recorder, bag reader, replay).

Every function takes or returns the core types of ``arc_tvc_core`` and the controllers' result
types; the messages' fields carry the same names (docs/interfaces.md). The readers accept any
object with the message's attributes, so a message decoded from a bag (rosbags) converts like
one received from DDS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage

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
    MpcStatus,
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
    return header.stamp.sec * _NS + header.stamp.nanosec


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


def mpc_status_message(result, config: str, ns: int, path: Path) -> MpcStatus:
    """``MpcStatus`` of an MPC step (``MpcResult``).

    ``path`` is a ``nav_msgs/Path`` the caller keeps and that is refilled in place (building
    its poses anew each step cost about 0.5 ms).
    """
    head = header(ns, STATE_FRAME)
    if len(path.poses) != len(result.predicted_xy):
        path.poses = [PoseStamped() for _ in result.predicted_xy]
        for pose in path.poses:
            pose.pose.orientation.w = 1.0
    path.header = head
    for pose, (x, y) in zip(path.poses, result.predicted_xy.tolist()):
        pose.header = head
        pose.pose.position.x = x
        pose.pose.position.y = y
    return MpcStatus(header=head, config=config, solver_status=result.status,
                     solved=result.solved, fallback=result.fallback,
                     iterations=result.iterations, solve_time=result.solve_time,
                     slack=result.slack, beta_bound=result.beta_bound, e_y=result.e_y,
                     e_psi=result.e_psi, predicted_path=path,
                     predicted_beta=result.predicted[:, 2].tolist(),
                     predicted_r=result.predicted[:, 3].tolist())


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
