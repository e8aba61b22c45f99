"""Test node: removes the Doppler signal while the sweep is between two fractions of its length."""

from __future__ import annotations

import sys
from dataclasses import dataclass

from rclpy.node import Node
from std_msgs.msg import Bool

from dopus_common import topics
from dopus_common.config import param
from dopus_common.ros import QOS_EVENTS, QOS_STATE, declare_config, run_node
from dopus_msgs.msg import SweepState


@dataclass
class FaultConfig:
    dropout_from: float = param(0.2, "sweep progress at which the Doppler signal disappears", lo=0.0, hi=1.0)
    dropout_until: float = param(0.5, "sweep progress at which it comes back", lo=0.0, hi=1.0)


class FaultInjector(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("fault_injector", **kwargs)
        self.cfg = declare_config(self, FaultConfig)
        self.pub = self.create_publisher(Bool, topics.FAULT_DOPPLER_DROPOUT, QOS_EVENTS)
        self.create_subscription(SweepState, topics.SWEEP_STATE, self.on_sweep, QOS_STATE)
        self.active = False

    def on_sweep(self, msg: SweepState) -> None:
        active = msg.state != SweepState.STATE_DONE and self.cfg.dropout_from <= msg.progress < self.cfg.dropout_until
        if active != self.active:
            self.active = active
            self.pub.publish(Bool(data=active))


NODE = FaultInjector


def main(args: list[str] | None = None) -> int:
    return run_node(FaultInjector, args)


if __name__ == "__main__":
    sys.exit(main())
