"""Every dopus_msgs message and the FanMotion action round-trip in one process and between two processes."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import rclpy
from rclpy.action import ActionClient

from dopus_common.ros import QOS_EVENTS
from dopus_msgs.action import FanMotion
from dopus_msgs.srv import StartSweep
from tests.common.echo_peer import FAN_ACTION, SWEEP_SERVICE, EchoPeer, in_topic, out_topic
from tests.common.msg_fill import fill, message_types
from tests.conftest import wait_future

ROOT = Path(__file__).resolve().parents[2]
EXPECTED_TYPES = {
    "DuplexFrame", "SegmentationResult", "DopplerTrack", "DopplerTracks", "QualityStatus", "ReidState", "SweepState",
}


@pytest.fixture
def client_node(ros_context, executor):
    node = rclpy.create_node("rt_client", context=ros_context)
    executor.add_node(node)
    yield node
    executor.remove_node(node)
    node.destroy_node()


@pytest.fixture(params=["in_process", "two_processes"])
def peer(request, make_node, ros_domain_id):
    """The echo peer, either in this process or in a child process on the same domain."""
    if request.param == "in_process":
        yield make_node(EchoPeer)
        return
    env = dict(os.environ, ROS_DOMAIN_ID=str(ros_domain_id), PYTHONPATH=f"{ROOT}:{os.environ.get('PYTHONPATH', '')}")
    proc = subprocess.Popen([sys.executable, "-m", "tests.common.echo_peer"], env=env, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.stdout.readline().strip() == "echo_peer ready"
    yield proc
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def test_all_interfaces_exist():
    assert EXPECTED_TYPES <= {cls.__name__ for cls in message_types()}


def test_every_message_round_trips(peer, client_node, executor, spin_until):
    received: dict[str, object] = {}
    pubs = {}
    for cls in message_types():
        pubs[cls] = client_node.create_publisher(cls, in_topic(cls), QOS_EVENTS)
        client_node.create_subscription(
            cls, out_topic(cls), lambda msg, name=cls.__name__: received.setdefault(name, msg), QOS_EVENTS
        )
    sent = {cls.__name__: fill(cls(), seed=3) for cls in message_types()}

    def publish_missing() -> bool:
        for cls, pub in pubs.items():
            if cls.__name__ not in received:
                pub.publish(sent[cls.__name__])
        return len(received) == len(sent)

    def all_back() -> bool:
        publish_missing()
        time.sleep(0.05)
        return len(received) == len(sent)

    assert spin_until(executor, all_back, timeout_s=20.0), f"missing: {set(sent) - set(received)}"
    for name, msg in sent.items():
        assert received[name] == msg, name


def test_fan_motion_goal_feedback_result(peer, client_node, executor):
    client = ActionClient(client_node, FanMotion, FAN_ACTION)
    assert client.wait_for_server(timeout_sec=10.0)
    feedback = []
    handle = wait_future(client.send_goal_async(
        FanMotion.Goal(angle_deg=10.0), feedback_callback=lambda fb: feedback.append(fb.feedback.current_angle_deg)
    ))
    assert handle.accepted
    result = wait_future(handle.get_result_async()).result
    assert result.reached and result.final_angle_deg == pytest.approx(10.0)
    assert result.final_pose.header.frame_id == "world"
    assert feedback and feedback[-1] == pytest.approx(10.0)


def test_fan_motion_cancel_and_reject(peer, client_node, executor):
    client = ActionClient(client_node, FanMotion, FAN_ACTION)
    assert client.wait_for_server(timeout_sec=10.0)
    rejected = wait_future(client.send_goal_async(FanMotion.Goal(angle_deg=500.0)))
    assert not rejected.accepted
    handle = wait_future(client.send_goal_async(FanMotion.Goal(angle_deg=99.0)))
    assert handle.accepted
    cancel = wait_future(handle.cancel_goal_async())
    assert len(cancel.goals_canceling) == 1
    result = wait_future(handle.get_result_async())
    assert result.result.message == "canceled"


def test_start_sweep_service(peer, client_node, executor):
    client = client_node.create_client(StartSweep, SWEEP_SERVICE)
    assert client.wait_for_service(timeout_sec=10.0)
    request = StartSweep.Request()
    request.start.x, request.end.x = 0.10, 0.20
    response = wait_future(client.call_async(request))
    assert response.accepted and response.sweep_id == 7 and response.length_mm == pytest.approx(100.0)
