"""HSV split + segmentation nodes in-process: a published screen becomes a mask with the same stamp."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from rclpy.node import Node
from sensor_msgs.msg import Image
from std_msgs.msg import Header

from dopus_common import screen, topics
from dopus_common.config import ConfigError
from dopus_common.ros import QOS_FRAMES, QOS_STATE, array_to_image, sec_to_stamp
from dopus_msgs.msg import DuplexFrame, SegmentationResult, SweepState
from dopus_perception.checkpoint import save_checkpoint
from dopus_perception.models import build_model
from dopus_perception.nodes.hsv_split import HsvSplitNode
from dopus_perception.nodes.segmentation import FrameMailbox, SegmentationNode

SIZE = 64


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory: pytest.TempPathFactory) -> Path:
    torch.manual_seed(0)
    model = build_model("dopusnet4", filters=[4, 8, 8, 8, 16], gru_hidden=[8, 8, 16]).eval()
    return save_checkpoint(tmp_path_factory.mktemp("ckpt") / "tiny.pt", model, input_size=(SIZE, SIZE))


def screen_msg(t: float, encoding: str = "bgr8", width: int = screen.SCREEN_WIDTH) -> Image:
    img = np.zeros((screen.SCREEN_HEIGHT, width, 3), np.uint8)
    img[screen.BMODE_PANE.slices()] = 80
    rows, cols = screen.DOPPLER_PANE.slices()
    img[rows, cols][300:360, 200:260] = (0, 0, 220)  # a red vessel
    return array_to_image(img, encoding, Header(stamp=sec_to_stamp(t), frame_id="image"))


class Probe(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("perception_probe", **kwargs)
        self.duplex: list[DuplexFrame] = []
        self.masks: list[Image] = []
        self.results: list[SegmentationResult] = []
        self.screen = self.create_publisher(Image, topics.SCREEN, QOS_FRAMES)
        self.sweep = self.create_publisher(SweepState, topics.SWEEP_STATE, QOS_STATE)
        self.create_subscription(DuplexFrame, topics.DUPLEX, self.duplex.append, QOS_FRAMES)
        self.create_subscription(Image, topics.MASK, self.masks.append, QOS_FRAMES)
        self.create_subscription(SegmentationResult, topics.SEGMENTATION, self.results.append, QOS_FRAMES)


@pytest.fixture
def graph(make_node, executor, spin_until, checkpoint: Path):
    split = make_node(HsvSplitNode, output_width=SIZE, output_height=SIZE)
    seg = make_node(SegmentationNode, checkpoint=str(checkpoint), device="cpu", backend="eager_fp32",
                    frame_width=SIZE, frame_height=SIZE)
    probe = make_node(Probe)
    assert spin_until(executor, lambda: probe.screen.get_subscription_count() > 0
                      and split.count_subscribers(topics.DUPLEX) >= 2
                      and probe.count_publishers(topics.MASK) > 0)
    return split, seg, probe


def test_screen_becomes_mask_with_the_same_stamp(graph, executor, spin_until) -> None:
    split, seg, probe = graph
    probe.screen.publish(screen_msg(12.5))
    assert spin_until(executor, lambda: probe.masks and probe.results and probe.duplex)
    stamp = sec_to_stamp(12.5)
    (duplex,), (mask,), (result,) = probe.duplex, probe.masks, probe.results
    assert duplex.header.stamp == duplex.screen_stamp == stamp and duplex.header.frame_id == "image"
    assert (duplex.bmode.width, duplex.bmode.height, duplex.bmode.encoding) == (SIZE, SIZE, "mono8")
    doppler = np.frombuffer(duplex.doppler.data, np.uint8).reshape(SIZE, SIZE)
    assert doppler.max() == 220 and 0 < np.count_nonzero(doppler) < SIZE * SIZE // 10
    assert duplex.mm_per_px_x == pytest.approx(screen.IMAGE_WIDTH_MM / SIZE)
    assert mask.header.stamp == result.header.stamp == stamp and mask.header.frame_id == "image"
    assert (mask.encoding, mask.width, mask.height) == ("mono8", SIZE, SIZE)
    assert set(np.unique(np.frombuffer(mask.data, np.uint8))) <= {0, 255}
    assert result.model_name == "dopusnet4" and result.frames_dropped == 0
    assert result.inference_ms > 0 and result.processing_ms >= result.inference_ms


def test_bad_screens_are_dropped_and_the_graph_keeps_running(graph, executor, spin_until) -> None:
    split, seg, probe = graph
    probe.screen.publish(screen_msg(1.0, encoding="rgb8"))
    probe.screen.publish(screen_msg(1.1, width=1280))
    assert spin_until(executor, lambda: split.inputs.counts["screen"] == 2)
    probe.screen.publish(screen_msg(1.2))
    assert spin_until(executor, lambda: len(probe.masks) == 1)
    assert probe.masks[0].header.stamp == sec_to_stamp(1.2)


def test_wrong_duplex_size_is_dropped(graph, executor, spin_until) -> None:
    _, seg, _ = graph
    bad = DuplexFrame()
    bad.bmode = array_to_image(np.zeros((32, 32), np.uint8), "mono8")
    bad.doppler = array_to_image(np.zeros((32, 32), np.uint8), "mono8")
    seg.process(bad, 0.0)
    assert seg.inputs.counts["duplex"] == 1 and seg.processed == 0


def test_sweep_start_resets_the_state(graph) -> None:
    _, seg, _ = graph

    def state(value: int, sweep_id: int = 1) -> SweepState:
        return SweepState(state=value, sweep_id=sweep_id)

    seg.on_sweep_state(state(SweepState.STATE_IDLE))
    assert not seg._reset_pending.is_set()
    seg.on_sweep_state(state(SweepState.STATE_MOVING))
    assert seg._reset_pending.is_set()
    seg._reset_pending.clear()
    seg.on_sweep_state(state(SweepState.STATE_PAUSED))
    seg.on_sweep_state(state(SweepState.STATE_MOVING))  # resuming a paused sweep keeps the state
    assert not seg._reset_pending.is_set()
    seg.on_sweep_state(state(SweepState.STATE_MOVING, sweep_id=2))
    assert seg._reset_pending.is_set()


def test_mailbox_keeps_only_the_newest_frame() -> None:
    box = FrameMailbox()
    frames = [DuplexFrame(sweep_id=i) for i in range(3)]
    for f in frames:
        box.put(f)
    msg, _ = box.take()
    assert msg.sweep_id == 2 and box.replaced == 2
    assert box.take(timeout_s=0.01) is None


def test_missing_checkpoint_is_a_config_error(make_node, tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="checkpoint not found"):
        make_node(SegmentationNode, checkpoint=str(tmp_path / "nope.pt"), device="cpu", backend="eager_fp32")
