"""Intra-process delivery of large messages between nodes that share one rclpy context (one process).

rclpy has no intra-process transport: a 1600 x 900 screen (4.3 MB) published to a node in the same
process still goes through Fast DDS and reaches the subscription's callback ~18 ms after ``publish()``
on this machine, ~1 ms when handed over (``benchmarks/bench_dds.py`` times both). Like rclcpp's
intra-process communication, a :class:`LocalPublisher` hands the message object itself to the
:class:`LocalSubscription` s of its topic in the same context (run as a task of the subscriber's
executor: no copy, no serialisation), and publishes over DDS only when a subscriber outside the process
is matched (a recorder, a node of another process). A local subscription keeps its DDS subscription for
publishers elsewhere (a replay, a process-per-node layout); it takes those messages raw and drops, before
deserialising them, the DDS copies of messages it already had locally (matched by header stamp).

Subscribers must treat a delivered message as read-only: every local subscriber gets the same object.
Messages must start with a ``std_msgs/Header`` (the stamp identifies the DDS copy of a local message).
"""

from __future__ import annotations

import struct
import threading
import traceback
from collections import deque
from collections.abc import Callable
from typing import Any

from rclpy.context import Context
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.serialization import deserialize_message

# (context, resolved topic) -> local subscriptions; the context itself is the key (an id could be reused)
_REGISTRY: dict[tuple[Context, str], list[LocalSubscription]] = {}
_REGISTRY_LOCK = threading.Lock()
_CDR_STAMP = struct.Struct("<iI")  # header.stamp (int32 sec, uint32 nanosec) after the 4-byte CDR header


def _key(node: Node, topic: str) -> tuple[Context, str]:
    return node.context, node.resolve_topic_name(topic)


def _live_subscriptions(key: tuple[Context, str]) -> list[LocalSubscription]:
    """The key's subscriptions whose node still holds them; forgets the others and dead contexts."""
    with _REGISTRY_LOCK:
        for k in [k for k in _REGISTRY if not k[0].ok()]:
            del _REGISTRY[k]
        subs = [s for s in _REGISTRY.get(key, ()) if s.alive()]
        if key in _REGISTRY:
            _REGISTRY[key] = subs
        return subs


def stamp_of_serialized(raw: bytes) -> tuple[int, int] | None:
    """(sec, nanosec) of the header stamp of a little-endian CDR message; ``None`` when it is not one."""
    if len(raw) < 4 + _CDR_STAMP.size or raw[1] != 0x01:  # encapsulation CDR_LE (0x0001)
        return None
    return _CDR_STAMP.unpack_from(raw, 4)


class LocalSubscription:
    """A subscription that takes messages from :class:`LocalPublisher` s of this process without DDS."""

    def __init__(self, node: Node, msg_type: type, topic: str, callback: Callable[[Any], None],
                 qos: QoSProfile) -> None:
        self.node, self.msg_type, self.callback = node, msg_type, callback
        self.topic = node.resolve_topic_name(topic)
        self.local_messages = 0
        self.dds_messages = 0
        self.duplicates_dropped = 0
        self.local_dropped = 0  # local messages overwritten while the callback was behind (KEEP_LAST)
        self._pending: deque[Any] = deque()
        self._depth = max(1, qos.depth)
        self._awaiting_dds_copy: deque[tuple[int, int]] = deque(maxlen=4 * self._depth)
        self._lock = threading.Lock()
        self._callback_lock = threading.Lock()  # one callback at a time, as in a mutually exclusive group
        self._key = (node.context, self.topic)
        self.subscription = node.create_subscription(msg_type, topic, self._on_serialized, qos, raw=True)
        with _REGISTRY_LOCK:
            _REGISTRY.setdefault(self._key, []).append(self)

    def alive(self) -> bool:
        """False once the node was destroyed (it destroys its subscriptions) or its context shut down."""
        return self.node.context.ok() and self.subscription in self.node.subscriptions

    def deliver(self, msg: Any, dds_copy_follows: bool) -> None:
        """Called by a local publisher: queue ``msg`` (keep the newest ``depth``) for the node's executor;
        ``dds_copy_follows``: the publisher also sends it over DDS, so its copy is to be dropped."""
        executor = self.node.executor
        if executor is None:  # not spinning yet: nothing would run the callback
            return
        with self._lock:
            if len(self._pending) >= self._depth:
                self._pending.popleft()
                self.local_dropped += 1
            self._pending.append(msg)
            if dds_copy_follows:
                self._awaiting_dds_copy.append((msg.header.stamp.sec, msg.header.stamp.nanosec))
        executor.create_task(self._run_pending)

    def _run_pending(self) -> None:
        # the message is taken under the callback lock: while a callback runs, new deliveries wait in the
        # KEEP_LAST queue (and push its oldest out), as in a subscription's own history
        with self._callback_lock:
            with self._lock:
                if not self._pending or not self.alive():  # nothing left, or destroyed while the task waited
                    return
                msg = self._pending.popleft()
            self.local_messages += 1
            try:
                self.callback(msg)
            except Exception:  # an executor task's exception would only reach the garbage collector
                if self.alive():
                    self.node.get_logger().error(f"{self.topic} callback failed:\n{traceback.format_exc()}")

    def _on_serialized(self, raw: bytes) -> None:
        stamp = stamp_of_serialized(raw)
        with self._lock:
            if stamp is not None and stamp in self._awaiting_dds_copy:
                self._awaiting_dds_copy.remove(stamp)
                self.duplicates_dropped += 1
                return
        msg = deserialize_message(raw, self.msg_type)
        with self._callback_lock:
            self.dds_messages += 1
            self.callback(msg)

    def destroy(self) -> None:
        self.node.destroy_subscription(self.subscription)  # alive() is False from now on


class LocalPublisher:
    """A publisher that hands messages to :class:`LocalSubscription` s in this process directly."""

    def __init__(self, node: Node, msg_type: type, topic: str, qos: QoSProfile) -> None:
        self.publisher = node.create_publisher(msg_type, topic, qos)
        self._key = _key(node, topic)
        self.local_deliveries = 0
        self.dds_publishes = 0

    def publish(self, msg: Any) -> None:
        local = _live_subscriptions(self._key)
        # every local subscription also holds a matched DDS reader: more readers means one outside
        outside = self.publisher.get_subscription_count() > len(local)
        for sub in local:
            sub.deliver(msg, dds_copy_follows=outside)
        self.local_deliveries += len(local)
        if outside:
            self.publisher.publish(msg)
            self.dds_publishes += 1

    def get_subscription_count(self) -> int:
        return self.publisher.get_subscription_count()
