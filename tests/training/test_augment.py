"""Table II augmentation: one draw per sequence, same for every frame and the label, fresh per draw."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import torch

from dopus_perception.training.augment import (
    IDENTITY,
    PAPER_RANGES,
    AugmentParams,
    affine_matrix,
    augment_sequence,
    draw_params,
    warp_frames,
)
from dopus_perception.training.data import SequenceDataset, SequenceRef
from tests.training.helpers import make_volunteer


def _static_sequence_file(tmp_path: Path, frames: int = 6, size: int = 32) -> SequenceRef:
    """One sequence whose frames are all the same asymmetric binary pattern; label = that pattern."""
    img = np.zeros((size, size), np.uint8)
    img[4:14, 6:12] = 255
    img[20:24, 18:28] = 255
    seq = np.repeat(img[None, None], frames, axis=1)  # (1, T, H, W)
    path = tmp_path / "volunteer_0.h5"
    with h5py.File(path, "w") as f:
        for name in ("bmode", "doppler", "label"):
            f.create_dataset(name, data=seq)
    return SequenceRef(0, str(path), 0)


def test_draws_stay_in_table2_ranges_and_flip_half_the_time():
    rng = np.random.default_rng(0)
    draws = [draw_params(rng) for _ in range(2000)]
    assert all(abs(p.dx) <= 0.01 and abs(p.dy) <= 0.01 for p in draws)
    assert all(abs(p.angle_deg) <= 15 and 0.8 <= p.scale <= 1.2 for p in draws)
    assert 0.45 < np.mean([p.flip for p in draws]) < 0.55
    assert max(abs(p.angle_deg) for p in draws) > 14 and min(p.scale for p in draws) < 0.81


def test_flip_and_identity_matrices():
    frame = np.arange(12, dtype=np.uint8).reshape(1, 3, 4)
    flipped = warp_frames(frame, affine_matrix(AugmentParams(flip=True), 3, 4), nearest=True)
    assert np.array_equal(flipped[0], frame[0, :, ::-1])
    assert np.allclose(affine_matrix(IDENTITY, 3, 4), [[1, 0, 0], [0, 1, 0]])


def test_every_frame_and_the_label_get_the_same_warp(tmp_path: Path):
    ds = SequenceDataset([_static_sequence_file(tmp_path)], input_size=32, ranges=PAPER_RANGES, seed=3)
    for k in range(5):
        x, y = ds[(0, 0, k)]
        assert not torch.equal(x[0, 0], torch.full_like(x[0, 0], x[0, 0, 0, 0].item()))
        for t in range(1, x.shape[0]):
            assert torch.equal(x[t], x[0]) and torch.equal(y[t], y[0])
        image_mask = x[0, 0] > 0  # B-mode 255 -> +1, bilinear edges around 0
        agree = (image_mask == y[0, 0].bool()).float().mean().item()
        assert agree > 0.97  # label warped with the image's map (nearest vs bilinear only differ at edges)


def test_draws_differ_and_never_accumulate(tmp_path: Path):
    ref = _static_sequence_file(tmp_path)
    ds = SequenceDataset([ref], input_size=32, ranges=PAPER_RANGES, seed=3)
    first, _ = ds[(0, 0, 0)]
    others = [ds[(0, epoch, 0)][0] for epoch in range(1, 6)]
    assert all(not torch.equal(first, o) for o in others)  # a fresh draw each epoch
    again, _ = ds[(0, 0, 0)]
    assert torch.equal(first, again)  # same key, same draw: built from the stored frames, not the last output
    plain = SequenceDataset([ref], input_size=32)[0][0]
    params = draw_params(np.random.default_rng([3, 0, 0, 0]))
    with h5py.File(ref.path) as f:
        images = np.stack([f["bmode"][0], f["doppler"][0]])
        label = f["label"][0]
    expected, _ = augment_sequence(images, label, params)
    assert torch.allclose(first[:, 0], torch.from_numpy(expected[0]).float() / 127.5 - 1)
    assert torch.equal(plain[:, 0], torch.from_numpy(images[0]).float() / 127.5 - 1)


def test_label_stays_binary_after_warp():
    label = np.zeros((3, 16, 16), np.uint8)
    label[:, 5:9, 4:10] = 255
    images = np.stack([label, label])
    _, out = augment_sequence(images, label, AugmentParams(dx=0.01, angle_deg=10, scale=1.1, flip=True))
    assert set(np.unique(out).tolist()) <= {0, 255} and out.any()


def test_soft_labels_keep_area_fractions_when_downsizing(tmp_path: Path):
    make_volunteer(tmp_path, 0, n_seq=1, frames=3)
    ref = SequenceRef(0, str(tmp_path / "volunteer_00.h5"), 0)
    hard = SequenceDataset([ref], input_size=32)[0][1]
    soft_ds = SequenceDataset([ref], input_size=32, soft_labels=True, ranges=PAPER_RANGES)
    soft = SequenceDataset([ref], input_size=32, soft_labels=True)[0][1]
    assert set(hard.unique().tolist()) == {0.0, 1.0}
    assert ((soft > 0) & (soft < 1)).any() and soft.max() == 1.0
    assert torch.equal(soft > 0.5, hard > 0.5)  # same mask after thresholding
    warped = soft_ds[(0, 0, 0)][1]
    assert ((warped > 0) & (warped < 1)).any()
