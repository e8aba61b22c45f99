"""Tracker node in-process: tracks every frame, quality matched to the mask by stamp."""

from __future__ import annotations

import cv2
import numpy as np
from rclpy.node import Node

from dopus_common import topics
from dopus_common.ros import QOS_FRAMES, array_to_image, sec_to_stamp
from dopus_msgs.msg import DopplerTracks, DuplexFrame, QualityStatus, SegmentationResult
from dopus_perception.nodes.tracker import TrackerNode

SIZE = 64
VESSEL = (32, 30)


def duplex(t: float, signal: bool, sweep_id: int = 1) -> DuplexFrame:
    doppler = np.zeros((SIZE, SIZE), np.uint8)
    if signal:
        cv2.circle(doppler, VESSEL, 10, 180, -1)
    msg = DuplexFrame(mm_per_px_x=0.2, mm_per_px_y=0.2, sweep_id=sweep_id)
    msg.header.stamp = sec_to_stamp(t)
    msg.doppler = array_to_image(doppler, "mono8", msg.header)
    msg.bmode = array_to_image(np.zeros((SIZE, SIZE), np.uint8), "mono8", msg.header)
    return msg


def segmentation(t: float, vessel_at: tuple[int, int] = VESSEL) -> SegmentationResult:
    mask = np.zeros((SIZE, SIZE), np.uint8)
    cv2.circle(mask, vessel_at, 8, 255, -1)
    msg = SegmentationResult()
    msg.header.stamp = sec_to_stamp(t)
    msg.mask = array_to_image(mask, "mono8", msg.header)
    return msg


class Probe(Node):
    """Test-side publishers and collected outputs."""

    def __init__(self, **kwargs) -> None:
        super().__init__("tracker_probe", **kwargs)
        self.tracks: list[DopplerTracks] = []
        self.quality: list[QualityStatus] = []
        self.duplex = self.create_publisher(DuplexFrame, topics.DUPLEX, QOS_FRAMES)
        self.seg = self.create_publisher(SegmentationResult, topics.SEGMENTATION, QOS_FRAMES)
        self.create_subscription(DopplerTracks, topics.TRACKS, self.tracks.append, QOS_FRAMES)
        self.create_subscription(QualityStatus, topics.QUALITY, self.quality.append, QOS_FRAMES)


def _connected(probe: Probe) -> bool:
    return probe.duplex.get_subscription_count() > 0 and probe.seg.get_subscription_count() > 0


def test_tracks_and_quality_every_frame(make_node, executor, spin_until) -> None:
    tracker = make_node(TrackerNode, window=5, border_px=2)
    probe = make_node(Probe)
    assert spin_until(executor, lambda: _connected(probe) and tracker.count_publishers(topics.QUALITY) > 0)
    for i in range(4):  # frames 0..3 with their masks
        probe.duplex.publish(duplex(i * 0.1, True))
        assert spin_until(executor, lambda i=i: len(probe.tracks) == i + 1)
        probe.seg.publish(segmentation(i * 0.1))
        assert spin_until(executor, lambda i=i: len(probe.quality) == i + 1)
    assert [q.good for q in probe.quality] == [True] * 4  # 1 of 5 new is valid at 20 %
    assert probe.quality[-1].header.stamp == sec_to_stamp(0.3)
    (track,) = probe.tracks[-1].tracks
    assert track.valid and abs(track.centre_px.x - VESSEL[0]) < 1 and abs(track.centre_mm.y - 6.0) < 0.3
    # frame 4 gets no mask (segmenter skipped it), frame 5's mask lies elsewhere
    probe.duplex.publish(duplex(0.4, True))
    probe.duplex.publish(duplex(0.5, True))
    assert spin_until(executor, lambda: len(probe.tracks) == 6)
    probe.seg.publish(segmentation(0.5, vessel_at=(15, 50)))
    assert spin_until(executor, lambda: len(probe.quality) == 6)
    codes = [q.reason_code for q in probe.quality[4:]]
    assert codes == [QualityStatus.REASON_NO_MASK, QualityStatus.REASON_TRACKS_OUTSIDE_MASK]
    assert probe.quality[4].header.stamp == sec_to_stamp(0.4)


def test_bad_frame_is_dropped_and_node_keeps_running(make_node, executor, spin_until) -> None:
    tracker = make_node(TrackerNode)
    probe = make_node(Probe)
    assert spin_until(executor, lambda: _connected(probe))
    bad = duplex(0.0, True)
    bad.doppler.step = 3  # inconsistent image
    probe.duplex.publish(bad)
    assert spin_until(executor, lambda: tracker.inputs.total == 1)
    probe.duplex.publish(duplex(0.1, True))
    assert spin_until(executor, lambda: len(probe.tracks) == 1)
