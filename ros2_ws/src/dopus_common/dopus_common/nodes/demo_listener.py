"""Demo node: logs what arrives on /demo/chatter (used by the launcher's demo and tests)."""

from __future__ import annotations

import sys
from dataclasses import dataclass

from rclpy.node import Node
from std_msgs.msg import String

from dopus_common.config import param
from dopus_common.ros import QOS_EVENTS, declare_config, run_node


@dataclass
class ListenerConfig:
    topic: str = param("/demo/chatter", "topic to listen on")


class DemoListener(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("demo_listener", **kwargs)
        self.cfg = declare_config(self, ListenerConfig)
        self.received: list[str] = []
        self.create_subscription(String, self.cfg.topic, self.on_message, QOS_EVENTS)

    def on_message(self, msg: String) -> None:
        self.received.append(msg.data)
        self.get_logger().info(f"heard '{msg.data}'")


NODE = DemoListener


def main(args: list[str] | None = None) -> int:
    return run_node(DemoListener, args)


if __name__ == "__main__":
    sys.exit(main())
