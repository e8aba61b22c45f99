"""Reading a recording back and timing its replay (no rclpy; the publishing lives in ``nodes.replay``).

:func:`read_messages` yields every message of an MCAP file in log-time order; a file without a
summary (the recorder was killed) is read sequentially chunk by chunk up to the last complete
record. :class:`ReplayClock` turns recorded log times into wall-clock deadlines at a rate
(rate 2 = twice as fast; rate 0 = as fast as possible).
"""

from __future__ import annotations

import struct
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader


@dataclass(frozen=True)
class RecordedMessage:
    topic: str
    type_name: str          # 'pkg/msg/Name'
    data: bytes             # serialized CDR, as recorded
    log_time_ns: int
    publish_time_ns: int
    metadata: dict[str, str] = field(default_factory=dict)


def _recorded(schema: Schema | None, channel: Channel, message: Message) -> RecordedMessage:
    return RecordedMessage(channel.topic, schema.name if schema else "", bytes(message.data), message.log_time,
                           message.publish_time, dict(channel.metadata))


def _read_indexed(path: Path, topics: set[str] | None) -> Iterator[RecordedMessage]:
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(
                topics=sorted(topics) if topics is not None else None, log_time_order=True):
            yield _recorded(schema, channel, message)


def read_truncated(path: str | Path, topics: Iterable[str] | None = None) -> Iterator[RecordedMessage]:
    """Messages of a file read sequentially (file order), stopping quietly at a truncated record."""
    wanted = set(topics) if topics is not None else None
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    with open(path, "rb") as f:
        records = StreamReader(f, skip_magic=False).records
        while True:
            try:
                record = next(records)
            except (StopIteration, McapError, EOFError, ValueError, struct.error):
                return
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
            elif isinstance(record, Message) and record.channel_id in channels:
                channel = channels[record.channel_id]
                if wanted is None or channel.topic in wanted:
                    yield _recorded(schemas.get(channel.schema_id), channel, record)


def has_summary(path: str | Path) -> bool:
    """True when the file ends with a valid footer and summary (it was closed cleanly)."""
    try:
        with open(path, "rb") as f:
            return make_reader(f).get_summary() is not None
    except (McapError, OSError, ValueError, StopIteration):
        return False


def read_messages(path: str | Path, topics: Iterable[str] | None = None) -> list[RecordedMessage]:
    """Every message (of ``topics``, default all) in log-time order, from a complete or a truncated file."""
    wanted = set(topics) if topics is not None else None
    if has_summary(path):
        return list(_read_indexed(Path(path), wanted))
    return sorted(read_truncated(path, wanted), key=lambda m: m.log_time_ns)


class ReplayClock:
    """Wall-clock deadlines for recorded log times: t_wall = start + (log − first_log) / rate."""

    def __init__(self, first_log_ns: int, rate: float, now: Callable[[], float] = time.monotonic) -> None:
        if rate < 0:
            raise ValueError(f"rate must be >= 0, got {rate}")
        self.first_log_ns = first_log_ns
        self.rate = rate
        self._now = now
        self.start = now()

    def deadline(self, log_time_ns: int) -> float:
        if self.rate == 0:
            return self.start
        return self.start + (log_time_ns - self.first_log_ns) * 1e-9 / self.rate

    def wait(self, log_time_ns: int, sleep: Callable[[float], None] = time.sleep) -> float:
        """Sleep until the message is due; returns how late it is (s, >= 0)."""
        delay = self.deadline(log_time_ns) - self._now()
        if delay > 0:
            sleep(delay)
            return 0.0
        return -delay


@dataclass
class ReplayStats:
    messages: int = 0
    per_topic: dict[str, int] = field(default_factory=dict)
    skipped_topics: list[str] = field(default_factory=list)
    duration_s: float = 0.0
    recorded_duration_s: float = 0.0
    max_lateness_s: float = 0.0
