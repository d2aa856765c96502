"""The graph's nodes as ROS 2 managed (lifecycle) nodes.

Every node of the graph follows the ROS convention for a controlled start (docs/sil.md,
"Start-up"):

- construction: its parameters are read and validated and its core is built (any
  configuration error ends the process with exit code 2 before it joins the graph);
- ``configure``: it creates its publishers and subscriptions and starts its start gate; when
  the gate is satisfied it prints :data:`~arc_tvc_ros.topics.READY_LINE`;
- ``activate``: it runs (the plant integrates, the controllers step, the recorder records);
  its outputs are managed publishers, silent while the node is inactive;
- ``deactivate``: it stops running.

With ``autostart`` (the default, for nodes started by hand) a node configures itself at start
and activates itself once its gate is satisfied; the graph starts its nodes with ``autostart``
off and drives the transitions over the standard lifecycle services (``<node>/change_state``),
as ``ros2 lifecycle set`` does.
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable

from rclpy._rclpy_pybind11 import RCLError
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

from arc_tvc_ros.gate import Endpoint, QosMismatches, StartGate, parse_wait_for
from arc_tvc_ros.monitor import StepMonitor, wall
from arc_tvc_ros.params import read_parameters
from arc_tvc_ros.topics import READY_LINE

SUCCESS = TransitionCallbackReturn.SUCCESS
MATCH_WAIT_S = 1.0
"""How long [s] activation waits for peers discovered after the start gate to be matched."""


class GraphNode(LifecycleNode):
    """Base of the graph's nodes: parameters at construction, endpoints at configure.

    Subclasses implement :meth:`configure` (create endpoints with :meth:`output` and
    :meth:`input`), :meth:`activate` and optionally :meth:`deactivate` and
    :meth:`start_condition`.

    Parameters
    ----------
    name : str
        The node's default name.
    params_cls : type
        Its parameter dataclass (a :class:`~arc_tvc_ros.params.NodeParams`).
    """

    def __init__(self, name: str, params_cls: type) -> None:
        super().__init__(name)
        self.p = read_parameters(self, params_cls)
        self._wait_for = parse_wait_for(self.p.wait_for)
        self.qos_mismatches = QosMismatches(self)
        self.monitor: StepMonitor | None = None
        self.gate: StartGate | None = None
        self.active = False
        self._endpoints: list[Endpoint] = []

    # -- what subclasses provide -----------------------------------------------------------

    def configure(self) -> None:
        """Create the monitor (:meth:`monitored`), publishers and subscriptions."""
        raise NotImplementedError

    def activate(self) -> None:
        """Start running."""

    def deactivate(self) -> None:
        """Stop running."""

    start_condition_text = 'the start condition'
    """What :meth:`start_condition` waits for, as the node says it while waiting."""

    def start_condition(self) -> bool:
        """Besides its endpoints, what the node needs before it is ready."""
        return True

    # -- endpoint helpers ------------------------------------------------------------------

    def monitored(self, period_s: float, stamp: Callable[[], object]) -> StepMonitor:
        """The node's step monitor (timing and /diagnostics), its publishers in the gate."""
        self.monitor = StepMonitor(self, period_s, stamp, self.qos_mismatches)
        self._endpoints += [Endpoint(pub, needs_peer=False) for pub in self.monitor.publishers]
        return self.monitor

    def output(self, cls, topic: str, deadline_s: float = 0.0, latched: bool = False):
        """A managed publisher on ``topic`` (offering a deadline when > 0), in the gate."""
        pub = self.monitor.publisher(cls, topic, deadline_s, latched=latched)
        self._endpoints.append(Endpoint(pub, needs_peer=False))
        return pub

    def input(self, cls, topic: str, callback: Callable, deadline_s: float = 0.0,
              required: bool = True, latched: bool = False):
        """A subscription on ``topic``; ``required``: the gate waits for a publisher."""
        sub = self.monitor.subscription(cls, topic, callback, deadline_s, latched=latched)
        if required:
            self._endpoints.append(Endpoint(sub, needs_peer=True))
        return sub

    def newest(self, sub, accept: Callable[[object], object], value: object) -> object:
        """``value`` (what ``sub``'s callback accepted), or a newer one waiting behind it.

        Called from ``sub``'s callback: after a stall of this node, the messages queued behind
        the one in hand are taken at once (each through ``accept``, which checks and counts it;
        the monitor counts them as ``skipped_backlog``), so the node acts on the newest only,
        never on the backlog (docs/sil.md, "Realtime").
        """
        while True:
            with sub.handle:
                got = sub.handle.take_message(sub.msg_type, sub.raw)
            if got is None:
                return value
            self.monitor.skipped_backlog += 1
            taken = accept(got[0])
            if taken is not None:
                value = taken

    def too_late(self, started: float, period_s: float) -> bool:
        """Whether a step begun at wall time ``started`` [s] took its output past its age limit.

        Realtime only: simulated time runs at wall rate, so an output that left later than
        ``stale_periods`` periods of its topic after its state was taken answers a state older
        than its reader accepts (a step the node was stopped in, or a starved one). It is not
        sent: the monitor counts it as ``late_outputs`` and the reader falls back as for a
        silent publisher.
        """
        limit = self.p.max_age_ns(period_s)
        if not limit or (wall() - started) * 1e9 <= limit:
            return False
        self.monitor.late_outputs += 1
        self.get_logger().warn('a step outlasted the age limit of its output: not sent',
                               throttle_duration_sec=1.0)
        return True

    # -- lifecycle -------------------------------------------------------------------------

    def _LifecycleNodeMixin__change_state(  # noqa: N802 (rclpy's private method)
            self, transition_id: int) -> TransitionCallbackReturn:
        # rclpy raises (and the node dies) on a requested transition its state has not, e.g. a
        # second run's configure reaching a node of this one by name: refuse it instead.
        try:
            return super()._LifecycleNodeMixin__change_state(transition_id)
        except RCLError:
            state = self._state_machine.current_state[1]
            self.get_logger().warn(f'lifecycle transition {transition_id} refused: not '
                                   f'possible from {state}')
            return TransitionCallbackReturn.FAILURE

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        try:
            self.configure()
        except Exception:   # noqa: BLE001 (rclpy would swallow it: say what failed)
            self.get_logger().error(f'configure failed:\n{traceback.format_exc()}')
            return TransitionCallbackReturn.FAILURE
        self.gate = StartGate(self, self._endpoints, self._wait_for, self._ready,
                              self.start_condition, self.qos_mismatches,
                              self.start_condition_text)
        return SUCCESS

    def _ready(self) -> None:
        print(f'{READY_LINE} {self.get_name()}', flush=True)
        if self.p.autostart:
            self.trigger_activate()

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        result = super().on_activate(state)
        self._await_matches()
        self.active = True
        try:
            self.activate()
        except Exception:   # noqa: BLE001 (as in on_configure)
            self.get_logger().error(f'activate failed:\n{traceback.format_exc()}')
            self.active = False
            return TransitionCallbackReturn.FAILURE
        return result

    def _await_matches(self) -> None:
        """Wait up to :data:`MATCH_WAIT_S` until the gate holds again, then warn what does not.

        A peer discovered after the gate was satisfied (an outside listener our nodes learned
        of late, ``run_sil --discovery-wait``) is matched before the node's first message.
        """
        if self.gate is None:
            return
        until = time.monotonic() + MATCH_WAIT_S
        while (missing := self.gate.missing()) and time.monotonic() < until:
            time.sleep(0.01)
        if missing:
            self.get_logger().warn(f'activated with {", ".join(missing)}')

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        self.deactivate()
        return super().on_deactivate(state)
