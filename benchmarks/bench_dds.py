"""What one large image costs to cross a process boundary over DDS (why ./dopus screen groups nodes).

    ./dopus exec -- python benchmarks/bench_dds.py [--sizes 900x1600 320x320] [--count 60]

This process publishes ``sensor_msgs/Image`` (bgr8) at 10 Hz; a child process echoes each header back
on a tiny topic; the round trip is timed here (median, p99). Also printed: rclpy's serialise and
deserialise time for the same message, in this process, and from ``publish()`` to the callback of a
subscriber in this same process: over DDS, and with ``dopus_common.ros.intraprocess`` (the message
object handed over, as the frame grabber hands the screen to the HSV split).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import threading
import time

import numpy as np
import rclpy
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.serialization import deserialize_message, serialize_message
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from dopus_common.ros import QOS_FRAMES, array_to_image, sec_to_stamp, stamp_key
from dopus_common.ros.intraprocess import LocalPublisher, LocalSubscription

IMAGES, ECHO = "/bench_dds/image", "/bench_dds/echo"


def echo() -> None:
    rclpy.init()
    node = Node("bench_dds_echo")
    pub = node.create_publisher(Header, ECHO, QOS_FRAMES)
    node.create_subscription(Image, IMAGES, lambda m: pub.publish(m.header), QOS_FRAMES)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def round_trips(node: Node, image: Image, count: int, got: dict[int, float]) -> list[float]:
    pub = node.create_publisher(Image, IMAGES, QOS_FRAMES)
    deadline = time.monotonic() + 30
    while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    sent = {}
    for i in range(count):
        image.header.stamp = sec_to_stamp(float(len(got) + i + 1) + 1000 * image.width)
        sent[stamp_key(image.header.stamp)] = time.perf_counter()
        pub.publish(image)
        time.sleep(0.1)
    time.sleep(1.0)
    node.destroy_publisher(pub)
    return [(got[k] - t) * 1e3 for k, t in sent.items() if k in got]


def serialisation_ms(image: Image, reps: int = 10) -> tuple[float, float]:
    start = time.perf_counter()
    for _ in range(reps):
        data = serialize_message(image)
    mid = time.perf_counter()
    for _ in range(reps):
        deserialize_message(data, Image)
    end = time.perf_counter()
    return (mid - start) * 1e3 / reps, (end - mid) * 1e3 / reps


def in_process(image: Image, count: int, local: bool) -> list[float]:
    """publish() -> callback between two nodes of one context (one process), over DDS or handed over."""
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=90 + os.getpid() % 10)
    sender, receiver = Node("bench_sender", context=context), Node("bench_receiver", context=context)
    got: dict[int, float] = {}

    def on_image(msg: Image) -> None:
        got.setdefault(stamp_key(msg.header.stamp), time.perf_counter())

    if local:
        LocalSubscription(receiver, Image, IMAGES, on_image, QOS_FRAMES)
        pub = LocalPublisher(sender, Image, IMAGES, QOS_FRAMES)
    else:
        receiver.create_subscription(Image, IMAGES, on_image, QOS_FRAMES)
        pub = sender.create_publisher(Image, IMAGES, QOS_FRAMES)
    executor = MultiThreadedExecutor(context=context)
    executor.add_node(sender)
    executor.add_node(receiver)
    threading.Thread(target=executor.spin, daemon=True).start()
    deadline = time.monotonic() + 30
    while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    sent = {}
    for i in range(count):
        image.header.stamp = sec_to_stamp(float(i + 1))
        sent[stamp_key(image.header.stamp)] = time.perf_counter()
        pub.publish(image)
        time.sleep(0.1)
    time.sleep(0.5)
    executor.shutdown()
    sender.destroy_node()
    receiver.destroy_node()
    context.try_shutdown()
    return [(got[k] - t) * 1e3 for k, t in sent.items() if k in got]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", default=["900x1600", "320x320"], help="HxW of the bgr8 images")
    parser.add_argument("--count", type=int, default=60)
    parser.add_argument("--echo", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.echo:
        echo()
        return 0
    child = subprocess.Popen([sys.executable, __file__, "--echo"], env=dict(os.environ))
    rclpy.init()
    node = Node("bench_dds")
    got: dict[int, float] = {}
    node.create_subscription(Header, ECHO, lambda m: got.setdefault(stamp_key(m.stamp), time.perf_counter()),
                             QOS_FRAMES)
    executor = MultiThreadedExecutor()
    executor.add_node(node)
    threading.Thread(target=executor.spin, daemon=True).start()
    try:
        for size in args.sizes:
            h, w = (int(v) for v in size.split("x"))
            image = array_to_image(np.random.default_rng(0).integers(0, 255, (h, w, 3), dtype=np.uint8), "bgr8")
            lat = round_trips(node, image, args.count, got)
            ser, de = serialisation_ms(image)
            print(f"{h}x{w} bgr8 ({h * w * 3 / 1e6:.2f} MB): round trip median {statistics.median(lat):.1f} ms, "
                  f"p99 {percentile(lat, 99):.1f} ms ({len(lat)}/{args.count}); serialise {ser:.1f} ms, "
                  f"deserialise {de:.1f} ms", flush=True)
            for local in (False, True):
                lat = in_process(image, args.count, local)
                how = "handed over (dopus_common.ros.intraprocess)" if local else "over DDS"
                print(f"  in one process, {how}: publish -> callback median {statistics.median(lat):.2f} ms, "
                      f"p99 {percentile(lat, 99):.2f} ms ({len(lat)}/{args.count})", flush=True)
    finally:
        child.terminate()
        child.wait(timeout=10)
        executor.shutdown()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
