"""Validation of the inputs the nodes receive (docs/sil.md, "Bad input"). No rclpy here.

Each ``*_reason`` function returns ``None`` for a valid input, else a :class:`Reason`: a
one-line rejection text that starts with the field (``'delta_f: not finite'``, ``'torque[2]:
900 N*m beyond the 650 N*m motor limit'``) and carries the field and the kind of fault
(:data:`KINDS`), by which the nodes count. A rejected message is never applied: clamping is
not validation (a NaN passes every clamp). Values are checked first, then the frame, then the
stamp.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from arc_tvc_core.limits import MU_RANGE, POSITION_MAX, STATE_RANGES
from arc_tvc_core.measurement import Measurement
from arc_tvc_core.vehicle import VehicleParams

LIMIT_TOLERANCE = 0.01
"""Relative excess over an actuator limit still accepted (1 %): the MPC meets its limits to
OSQP's tolerance before it clips, a replayed or hand-written command may carry round-off; the
plant's actuators clamp anyway. Beyond it the sender is wrong, not imprecise."""

COMMAND_FRAME = 'base_link'
STATE_FRAME = 'map'
PATH_FRAME = 'map'

MIN_SEGMENT = 1.0e-3
"""Shortest path segment [m]: shorter ones give no heading to project on."""


KINDS = ('nonfinite', 'out_of_range', 'wrong_size', 'wrong_frame', 'wrong_clock', 'stamp_future',
         'stamp_old', 'expired', 'off_schedule', 'short_segment', 'turns_back')
"""Kinds of rejection: NaN or inf; beyond a limit or a plausible range; an array or a path of
the wrong length; a frame other than the topic's; a stamp on another clock than the node's
(e.g. wall time against simulation time); a stamp ahead of the node's clock or older than the
last accepted; in realtime, a stamp older than the message's maximum age; in lockstep, a command
stamped between the ticks of its channel; a path segment too short to give a heading, or
turning back."""


class Reason(str):
    """A rejection reason: the text ``'<field>: <detail>'``, with ``field`` and ``kind``.

    A ``str``, so it reads, logs and compares as its text; ``kind`` is one of :data:`KINDS`.
    """

    field: str
    kind: str

    def __new__(cls, field: str, kind: str, detail: str) -> Reason:
        if kind not in KINDS:
            raise ValueError(f'unknown rejection kind {kind!r}')
        self = super().__new__(cls, f'{field}: {detail}')
        self.field = field
        self.kind = kind
        return self


def _num(value: float) -> str:
    return f'{value:.4g}'


def finite_reason(name: str, value: float) -> Reason | None:
    """``'<name>: not finite'`` for NaN or inf, else None."""
    return None if math.isfinite(value) else Reason(name, 'nonfinite', 'not finite')


def bound_reason(name: str, value: float, bound: float, unit: str,
                 what: str) -> Reason | None:
    """Finite and ``|value| <= bound * (1 + LIMIT_TOLERANCE)``, else the reason naming ``what``."""
    reason = finite_reason(name, value)
    if reason is None and abs(value) > bound * (1.0 + LIMIT_TOLERANCE):
        reason = Reason(name, 'out_of_range',
                        f'{_num(value)} {unit} beyond the {_num(bound)} {unit} {what}')
    return reason


def array_reason(name: str, values: Sequence[float], size: int, bound: float, unit: str,
                 what: str) -> Reason | None:
    """``values`` has ``size`` entries, each one passes :func:`bound_reason` (``name[i]``)."""
    if len(values) != size:
        return Reason(name, 'wrong_size', f'{len(values)} values, expected {size}')
    for i, v in enumerate(values):
        reason = bound_reason(f'{name}[{i}]', float(v), bound, unit, what)
        if reason:
            return reason
    return None


def frame_reason(frame_id: str, expected: str) -> Reason | None:
    """``'header.frame_id: expected base_link, got map'`` when the frame is not ``expected``."""
    if frame_id == expected:
        return None
    return Reason('header.frame_id', 'wrong_frame',
                  f'expected {expected}, got {frame_id or "(empty)"}')


def steering_reason(delta_f: float, vehicle: VehicleParams) -> Reason | None:
    """SteeringCommand.delta_f [rad] within the steer limit ``vehicle.delta_max``."""
    return bound_reason('delta_f', delta_f, vehicle.delta_max, 'rad', 'actuator limit')


def camber_reason(gamma_r: float, vehicle: VehicleParams) -> Reason | None:
    """CamberCommand.gamma_r [rad] within the camber limit ``vehicle.gamma_max``."""
    return bound_reason('gamma_r', gamma_r, vehicle.gamma_max, 'rad', 'actuator limit')


def torque_reason(torque: Sequence[float], vehicle: VehicleParams) -> Reason | None:
    """WheelCommand.torque, shape (4,) [N*m]: each within the motor's peak ``vehicle.T_max``.

    The bound is the top of the motor envelope; the speed-dependent envelope is the motor
    model's clamp in the plant, since the command was computed at a slightly older speed.
    """
    return array_reason('torque', torque, 4, vehicle.T_max, 'N*m', 'motor limit')


def yaw_moment_reason(delta_mz: float, fx_demand: float,
                      vehicle: VehicleParams) -> Reason | None:
    """YawMomentDemand within what the four motors can do.

    ``delta_mz`` within ``vehicle.mz_max`` [N*m], ``fx_demand`` within ``4 T_max / r_w`` [N].
    """
    return (bound_reason('delta_mz', delta_mz, vehicle.mz_max, 'N*m', 'yaw moment limit')
            or bound_reason('fx_demand', fx_demand, 4.0 * vehicle.T_max / vehicle.r_w, 'N',
                            'drive force limit'))


def measurement_reason(m: Measurement, delta_max: float, gamma_max: float) -> Reason | None:
    """A measurement the controllers can step on (fields named as in VehicleState).

    Each quantity of :data:`~arc_tvc_core.limits.STATE_RANGES` finite and plausible (``omega``
    shape (4,)), the actual actuator angles ``delta_f`` and ``gamma_r`` within ``delta_max``
    and ``gamma_max`` [rad], ``mu_estimate`` within :data:`~arc_tvc_core.limits.MU_RANGE`.
    """
    for name, (bound, unit) in STATE_RANGES.items():
        value = getattr(m, name)
        reason = (array_reason(name, value, 4, bound, unit, 'plausible range')
                  if name == 'omega' else
                  bound_reason(name, float(value), bound, unit, 'plausible range'))
        if reason:
            return reason
    reason = (bound_reason('delta_f', m.delta_f, delta_max, 'rad', 'actuator limit')
              or bound_reason('gamma_r', m.gamma_r, gamma_max, 'rad', 'actuator limit')
              or finite_reason('mu_estimate', m.mu_estimate))
    if reason:
        return reason
    mu = m.mu_estimate
    if not MU_RANGE[0] <= mu <= MU_RANGE[1]:
        return Reason('mu_estimate', 'out_of_range',
                      f'{_num(mu)} outside [{MU_RANGE[0]:g}, {MU_RANGE[1]:g}]')
    return None


def path_reason(x: Sequence[float], y: Sequence[float], field: str = 'poses') -> Reason | None:
    """A reference polyline, shape (n,) each [m], that can be projected on.

    At least 2 finite points within :data:`~arc_tvc_core.limits.POSITION_MAX` of the origin
    (as states are), every segment at least :data:`MIN_SEGMENT` long, and no segment turning
    back (90 deg or more from the one before), where the projection of a point would jump
    along the path. ``field`` names the message's array of poses (``poses`` of a
    ``nav_msgs/Path``, ``points`` of a Trajectory).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.size < 2:
        return Reason(field, 'wrong_size', f'{x.size} points, need at least 2')
    bad = np.flatnonzero(~(np.isfinite(x) & np.isfinite(y)))
    if bad.size:
        return Reason(f'{field}[{bad[0]}].pose.position', 'nonfinite', 'not finite')
    far = np.flatnonzero((np.abs(x) > POSITION_MAX) | (np.abs(y) > POSITION_MAX))
    if far.size:
        return Reason(f'{field}[{far[0]}].pose.position', 'out_of_range',
                      f'beyond the {POSITION_MAX:g} m plausible range')
    dx, dy = np.diff(x), np.diff(y)
    short = np.flatnonzero(np.hypot(dx, dy) < MIN_SEGMENT)
    if short.size:
        return Reason(f'{field}[{short[0] + 1}].pose.position', 'short_segment',
                      f'within {MIN_SEGMENT:g} m of the point before')
    back = np.flatnonzero(dx[1:] * dx[:-1] + dy[1:] * dy[:-1] <= 0.0)
    if back.size:
        return Reason(f'{field}[{back[0] + 2}].pose.position', 'turns_back',
                      'the path turns back (>= 90 deg)')
    return None


def speed_profile_reason(v: Sequence[float], field: str = 'points') -> Reason | None:
    """Reference speeds of a trajectory [m/s]: finite, >= 0 and plausible (|vx| bound)."""
    bound, unit = STATE_RANGES['vx']
    for i, value in enumerate(np.asarray(v, dtype=float)):
        name = f'{field}[{i}].longitudinal_velocity_mps'
        reason = bound_reason(name, float(value), bound, unit, 'plausible range')
        if reason is None and value < 0.0:
            reason = Reason(name, 'out_of_range', f'{_num(value)} {unit}: must not be negative')
        if reason:
            return reason
    return None


CLOCK_MISMATCH_NS = 60_000_000_000
"""A stamp this far [ns] from the node's clock is on another clock: every node of a run is on
the simulation clock (``/clock``, docs/interfaces.md "Time"), and a publisher on wall time
stamps some 1.7e9 s ahead of it."""


def schedule_reason(stamp_ns: int, grid_ns: int) -> Reason | None:
    """Lockstep: a command stamped off its channel's grid (``k * grid_ns``) [ns].

    The plant advances a tick once the commands of that tick are in; a command stamped between
    two ticks would be applied or not as its arrival happens to fall, and the run would no
    longer be deterministic.
    """
    if stamp_ns % grid_ns == 0:
        return None
    return Reason('header.stamp', 'off_schedule',
                  f'{stamp_ns * 1e-9:.4f} s is not a tick of this command (every '
                  f'{grid_ns * 1e-9:g} s in lockstep): stamp it with the state it answers')


def expired(what: str, limit_ns: int) -> Reason:
    """A message too old to act on: ``what`` says by how much, ``limit_ns`` is its max age."""
    return Reason('header.stamp', 'expired',
                  f'{what} (the limit: {limit_ns * 1e-9:.3f} s, stale_periods x its period): '
                  'a command or state that old is not acted on')


class StampGuard:
    """Stamp rule of one input topic (docs/sil.md, "Bad input").

    A stamp more than :data:`CLOCK_MISMATCH_NS` from the node's clock ``now_ns`` is on another
    clock; one older than the last accepted one is rejected (an equal one is a repeat and
    passes), so is one more than ``max_age_ns`` behind ``now_ns`` (0: no limit) and one ahead of
    ``now_ns`` by more than ``slack_ns`` (one period of the topic). ``now_ns`` None: no clock
    yet, only the order is checked.
    """

    def __init__(self, slack_ns: int, max_age_ns: int = 0) -> None:
        self.slack_ns = slack_ns
        self.max_age_ns = max_age_ns
        self.last_ns: int | None = None

    def reason(self, stamp_ns: int, now_ns: int | None) -> Reason | None:
        if now_ns is not None and abs(stamp_ns - now_ns) > CLOCK_MISMATCH_NS:
            offset = (stamp_ns - now_ns) * 1e-9
            return Reason('header.stamp', 'wrong_clock',
                          f'{abs(offset):.3f} s {"ahead of" if offset > 0 else "behind"} this '
                          f"node's clock ({now_ns * 1e-9:.3f} s): the publisher and this node "
                          'are not on one clock; every node of a run uses the simulation clock '
                          '/clock (use_sim_time:=true; docs/interfaces.md, "Time")')
        if self.last_ns is not None and stamp_ns < self.last_ns:
            return Reason('header.stamp', 'stamp_old',
                          f'older than the last accepted ({stamp_ns * 1e-9:.3f} s < '
                          f'{self.last_ns * 1e-9:.3f} s)')
        if self.max_age_ns and now_ns is not None and now_ns - stamp_ns > self.max_age_ns:
            return expired(f"{(now_ns - stamp_ns) * 1e-9:.3f} s older than this node's clock",
                           self.max_age_ns)
        if now_ns is not None and stamp_ns > now_ns + self.slack_ns:
            return Reason('header.stamp', 'stamp_future',
                          f'in the future ({stamp_ns * 1e-9:.3f} s, node clock '
                          f'{now_ns * 1e-9:.3f} s)')
        return None

    def accept(self, stamp_ns: int) -> None:
        self.last_ns = stamp_ns


class Rejections:
    """Rejected messages counted per topic and per field and kind, the last reason per topic."""

    def __init__(self) -> None:
        self.count: dict[str, int] = {}
        self.by_reason: dict[str, int] = {}
        """``'<topic>/<field>:<kind>'`` -> count."""
        self.last: dict[str, str] = {}

    def add(self, topic: str, reason: Reason) -> None:
        self.count[topic] = self.count.get(topic, 0) + 1
        key = f'{topic}/{reason.field}:{reason.kind}'
        self.by_reason[key] = self.by_reason.get(key, 0) + 1
        self.last[topic] = str(reason)

    @property
    def total(self) -> int:
        return sum(self.count.values())

    def values(self) -> list[tuple[str, str]]:
        """Diagnostic key/values.

        ``rejected/<topic>`` and ``rejected/<topic>/<field>:<kind>`` counts,
        ``last_rejected/<topic>`` reasons.
        """
        out = [(f'rejected/{k}', f'{v}') for k, v in sorted(self.count.items())]
        out += [(f'rejected/{k}', f'{v}') for k, v in sorted(self.by_reason.items())]
        out += [(f'last_rejected/{k}', v) for k, v in sorted(self.last.items())]
        return out
