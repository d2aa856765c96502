"""A Foxglove WebSocket client for the live view's tests and benchmark (protocol foxglove.sdk.v1).

What a viewer does, without the app: connect with the subprotocol ``foxglove.sdk.v1``, read the
server's ``serverInfo`` and ``advertise`` messages, subscribe to channels, and take the binary
message frames (opcode 1: subscription id uint32, log time uint64, payload; opcode 2: the
server's time). The decoders work from what the server advertises alone: CDR with the channel's
``ros2msg`` schema (``mcap_ros2``'s decoder), protobuf with its ``FileDescriptorSet``
(``google.protobuf``), JSON.

The client runs its event loop in a thread of its own. ``stall`` subscribes and then never
reads again: the socket fills and the server must drop that client's messages.
"""

from __future__ import annotations

import asyncio
import base64
import json
import struct
import threading
import time
from collections import defaultdict
from pathlib import Path
from types import SimpleNamespace

import websockets
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from mcap_ros2.decoder import DecoderFactory

from arc_tvc_ros.topics import LIVE_LINE

SUBPROTOCOL = 'foxglove.sdk.v1'
MESSAGE_DATA, TIME = 1, 2


class LiveClient:
    """Connect to ``url``, subscribe to the advertised channels whose topic ``wanted`` accepts.

    Parameters
    ----------
    url : str
        ``ws://host:port``.
    wanted : callable, optional
        Topic -> whether to subscribe (default every channel).
    keep : bool
        Keep the payloads (``messages``); without, only count them (``counts``).
    stall : bool
        Subscribe, then stop reading (a stalled viewer).
    """

    def __init__(self, url: str, wanted=None, keep: bool = True, stall: bool = False) -> None:
        self.url = url
        self.wanted = wanted or (lambda topic: True)
        self.keep = keep
        self.stall = stall
        self.server_info: dict = {}
        self.channels: dict[str, dict] = {}
        """Topic -> its advertisement (id, topic, encoding, schemaName, schemaEncoding, schema)."""
        self.messages: dict[str, list[tuple[int, bytes]]] = defaultdict(list)
        """Topic -> (log time [ns], payload) in arrival order."""
        self.counts: dict[str, int] = defaultdict(int)
        self.bytes = 0
        self.times: list[int] = []
        """The server's broadcast times [ns]."""
        self.subscribed = threading.Event()
        self.error: BaseException | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def start(self, timeout: float = 20.0) -> LiveClient:
        """Connect, and return once subscribed to what was advertised (raises on failure)."""
        self._thread.start()
        deadline = time.monotonic() + timeout
        while not self.subscribed.wait(0.05):
            if self.error is not None:
                raise self.error
            if time.monotonic() > deadline:
                raise TimeoutError(f'{self.url}: not subscribed within {timeout:g} s')
        return self

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(10.0)

    def _run(self) -> None:
        try:
            asyncio.run(self._session())
        except BaseException as exc:   # noqa: BLE001  (kept for the caller)
            self.error = exc

    async def _session(self) -> None:
        async with websockets.connect(self.url, subprotocols=[SUBPROTOCOL], max_size=None,
                                      max_queue=4 if self.stall else 4096,
                                      open_timeout=10) as ws:
            by_sub: dict[int, str] = {}
            advertised = None   # when the last advertisement came
            while not self._stop.is_set():
                try:
                    frame = await asyncio.wait_for(ws.recv(), 0.1)
                except asyncio.TimeoutError:
                    frame = None
                except websockets.ConnectionClosed:
                    return
                if isinstance(frame, str):
                    msg = json.loads(frame)
                    if msg.get('op') == 'serverInfo':
                        self.server_info = msg
                    elif msg.get('op') == 'advertise':
                        await self._subscribe(ws, msg['channels'], by_sub)
                        advertised = time.monotonic()
                elif frame is not None:
                    self._take(frame, by_sub)
                # The server advertises its channels right after serverInfo, maybe in several
                # messages: subscribed once none came for 0.2 s.
                if (not self.subscribed.is_set() and advertised is not None
                        and time.monotonic() - advertised > 0.2):
                    self.subscribed.set()
                    if self.stall:
                        while not self._stop.is_set():
                            await asyncio.sleep(0.05)
                        return

    async def _subscribe(self, ws, channels: list[dict], by_sub: dict[int, str]) -> None:
        subs = []
        for channel in channels:
            if self.wanted(channel['topic']):
                self.channels[channel['topic']] = channel
                sub = len(by_sub) + 1
                by_sub[sub] = channel['topic']
                subs.append({'id': sub, 'channelId': channel['id']})
        if subs:
            await ws.send(json.dumps({'op': 'subscribe', 'subscriptions': subs}))

    def _take(self, frame: bytes, by_sub: dict[int, str]) -> None:
        if frame[0] == MESSAGE_DATA:
            sub, log_time = struct.unpack_from('<IQ', frame, 1)
            topic = by_sub.get(sub)
            if topic is None:
                return
            self.counts[topic] += 1
            self.bytes += len(frame)
            if self.keep:
                self.messages[topic].append((log_time, frame[13:]))
        elif frame[0] == TIME:
            self.times.append(struct.unpack_from('<Q', frame, 1)[0])

    def decoder(self, topic: str):
        """A function payload -> decoded message of ``topic``'s advertised channel."""
        return channel_decoder(self.channels[topic])


def channel_decoder(channel: dict):
    """Payload -> message, from a channel's advertisement (``schema`` as the server sent it)."""
    encoding, name = channel['encoding'], channel['schemaName']
    if encoding == 'cdr':
        schema = SimpleNamespace(id=channel['id'], name=name, encoding=channel['schemaEncoding'],
                                 data=channel['schema'].encode())
        return DecoderFactory().decoder_for('cdr', schema)
    if encoding == 'protobuf':
        return protobuf_decoder(name, base64.b64decode(channel['schema']))
    if encoding == 'json':
        return json.loads
    raise ValueError(f'{channel["topic"]}: no decoder for {encoding}')


def protobuf_decoder(name: str, descriptor_set: bytes):
    """Payload -> message of the protobuf type ``name`` described by a FileDescriptorSet."""
    files = descriptor_pb2.FileDescriptorSet.FromString(descriptor_set)
    pool = descriptor_pool.DescriptorPool()
    for file in files.file:
        pool.Add(file)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(name))
    return cls.FromString


def live_url(out_dir: Path, timeout: float = 30.0) -> str:
    """The WebSocket address the live view of a run in ``out_dir`` printed in its log."""
    log = out_dir / 'logs' / 'arc_tvc_live.log'
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for line in log.read_text().splitlines() if log.exists() else []:
            if line.startswith(LIVE_LINE):
                return line.split()[-1]
        time.sleep(0.05)
    raise RuntimeError(f'{log}: the live view printed no address within {timeout:g} s')
