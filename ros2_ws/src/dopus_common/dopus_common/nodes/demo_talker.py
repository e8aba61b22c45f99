"""Demo node: publishes a counter on /demo/chatter (used by the launcher's demo and tests)."""

from __future__ import annotations

import sys
from dataclasses import dataclass

from rclpy.node import Node
from std_msgs.msg import String

from dopus_common.config import param
from dopus_common.ros import QOS_EVENTS, declare_config, run_node


@dataclass
class TalkerConfig:
    rate_hz: float = param(5.0, "messages per second", lo=0.1, hi=1000.0)
    topic: str = param("/demo/chatter", "topic to publish on")


class DemoTalker(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("demo_talker", **kwargs)
        self.cfg = declare_config(self, TalkerConfig)
        self.count = 0
        self.pub = self.create_publisher(String, self.cfg.topic, QOS_EVENTS)
        self.create_timer(1.0 / self.cfg.rate_hz, self.tick)

    def tick(self) -> None:
        self.count += 1
        self.pub.publish(String(data=f"hello {self.count}"))


NODE = DemoTalker


def main(args: list[str] | None = None) -> int:
    return run_node(DemoTalker, args)


if __name__ == "__main__":
    sys.exit(main())
