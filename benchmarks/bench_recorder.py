"""Recorder node throughput: the recorder in its own process (as launched), a publisher process floods it."""
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, "ros2_ws/src/dopus_mapping")
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"; os.environ["ROS_DOMAIN_ID"] = "78"
import numpy as np
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image

import dopus_common.ros  # noqa
from dopus_mapping.replay import read_messages


def screen(k):
    m = Image(height=900, width=1600, encoding="bgr8", step=4800)
    arr = np.zeros((900, 1600, 3), np.uint8); arr[120:853, 482:979] = np.random.default_rng(k).integers(0, 255, (733, 497, 3), dtype=np.uint8)
    m.data = arr.tobytes(); return m

def run(kind, rate_hz, seconds=4.0):
    tmp = tempfile.mkdtemp(); path = f"{tmp}/r.mcap"
    env = dict(os.environ, PYTHONPATH="ros2_ws/src/dopus_mapping:.")
    proc = subprocess.Popen([sys.executable, "-m", "dopus_mapping.nodes.recorder", "--ros-args", "-p", f"path:={path}",
                             "-p", "discover_period_s:=0.1"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    node = rclpy.create_node("flood")
    topic, cls, make = ("/sim/screen", Image, None) if kind == "screen" else ("/robot/probe_pose", PoseStamped, None)
    pub = node.create_publisher(cls, topic, QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
    while pub.get_subscription_count() == 0: time.sleep(0.05)
    time.sleep(0.5)
    msgs = [screen(k) for k in range(10)] if kind == "screen" else [PoseStamped()]
    t = time.perf_counter(); sent = 0
    while time.perf_counter() - t < seconds:
        pub.publish(msgs[sent % len(msgs)]); sent += 1
        if rate_hz:
            nxt = t + sent / rate_hz
            time.sleep(max(0.0, nxt - time.perf_counter()))
    dt = time.perf_counter() - t
    time.sleep(1.0); proc.send_signal(signal.SIGINT); out, _ = proc.communicate(timeout=60)
    node.destroy_node()
    got = len(read_messages(path, [topic])); size = os.path.getsize(path)
    line = [l for l in out.splitlines() if "wrote" in l]
    print(f"{kind} at {'max' if not rate_hz else rate_hz} Hz: sent {sent/dt:.0f}/s ({sent}), in file {got} "
          f"({got/dt:.0f}/s, {size/dt/1e6:.1f} MB/s on disk); {line[-1].split('];')[-1].strip() if line else out[-300:]}")

rclpy.init()
run("screen", 10); run("screen", 30); run("screen", 0); run("pose", 1000); run("pose", 0)
rclpy.shutdown()
