"""Soft Dice loss (Eq. 2, both classes averaged) and the evaluation metrics against hand-computed values."""

from __future__ import annotations

import math

import pytest
import torch

from dopus_perception.training.loss import soft_dice, soft_dice_loss
from dopus_perception.training.metrics import EMPTY_SCORE, frame_scores, histogram, mean_sd


def test_soft_dice_one_class_matches_eq2_by_hand():
    p = torch.tensor([1.0, 0.0, 0.5, 0.0])
    y = torch.tensor([1.0, 0.0, 1.0, 0.0])
    # 2*sum(p*y) + 1 = 2*1.5 + 1 = 4 ; sum(p^2) + sum(y^2) + 1 = 1.25 + 2 + 1 = 4.25
    assert soft_dice(p, y).item() == pytest.approx(1 - 4 / 4.25)


def test_soft_dice_loss_averages_vessel_and_background():
    logits = torch.zeros(1, 1, 2, 2)  # p = 0.5 everywhere
    y = torch.tensor([[[[1.0, 0.0], [0.0, 0.0]]]])
    fg = 1 - (2 * 0.5 + 1) / (4 * 0.25 + 1 + 1)  # sum(p*y) = 0.5, sum(p^2) = 1, sum(y^2) = 1
    bg = 1 - (2 * 1.5 + 1) / (4 * 0.25 + 3 + 1)  # background: sum = 1.5, sum(q^2) = 1, sum(t^2) = 3
    assert soft_dice_loss(logits, y).item() == pytest.approx((fg + bg) / 2)


def test_soft_dice_loss_sums_over_the_whole_batch():
    logits = torch.tensor([[[[4.0, -4.0]]], [[[-4.0, -4.0]]]])
    y = torch.tensor([[[[1.0, 0.0]]], [[[0.0, 1.0]]]])
    p = torch.sigmoid(logits).flatten()
    t = y.flatten()
    by_hand = 0.5 * ((1 - (2 * (p * t).sum() + 1) / ((p * p).sum() + (t * t).sum() + 1))
                     + (1 - (2 * ((1 - p) * (1 - t)).sum() + 1) / (((1 - p) ** 2).sum() + ((1 - t) ** 2).sum() + 1)))
    assert soft_dice_loss(logits, y).item() == pytest.approx(by_hand.item())


def test_soft_dice_loss_is_zero_for_a_perfect_prediction_and_has_gradients():
    y = torch.zeros(2, 1, 8, 8)
    y[:, :, 2:5, 3:6] = 1
    logits = (y * 2 - 1) * 40
    assert soft_dice_loss(logits, y).item() == pytest.approx(0.0, abs=1e-6)
    logits = torch.zeros(2, 1, 8, 8, requires_grad=True)
    soft_dice_loss(logits, y).backward()
    assert (logits.grad[y.bool()] < 0).all() and (logits.grad[~y.bool()] > 0).all()


def _mask(rows: list[str]) -> torch.Tensor:
    return torch.tensor([[c == "#" for c in r] for r in rows])


def test_frame_dice_and_iou_by_hand():
    pred = _mask(["##..", "##..", "....", "...."])
    label = _mask([".#..", ".##.", "....", "...."])
    # |P| = 4, |Y| = 3, |P & Y| = 2, |P | Y| = 5
    dice, iou = frame_scores(pred[None], label[None])
    assert dice.item() == pytest.approx(2 * 2 / 7)
    assert iou.item() == pytest.approx(2 / 5)


def test_empty_frames():
    empty = torch.zeros(1, 4, 4, dtype=torch.bool)
    full = torch.ones(1, 4, 4, dtype=torch.bool)
    assert frame_scores(empty, empty)[0].item() == EMPTY_SCORE == 1.0
    assert frame_scores(empty, empty)[1].item() == 1.0
    assert frame_scores(full, empty)[0].item() == 0.0
    assert frame_scores(empty, full)[1].item() == 0.0


def test_histogram_uses_the_ten_paper_bins():
    counts = histogram([0.0, 0.05, 0.1, 0.19, 0.5, 0.8999, 0.9, 1.0, 0.95])
    assert counts == [2, 2, 0, 0, 0, 1, 0, 0, 1, 3]
    assert sum(counts) == 9


def test_mean_sd_is_population_sd_like_table3():
    mean, sd = mean_sd([0.61, 0.51, 0.45, 0.40, 0.45, 0.29, 0.38])  # Table III U-Net (B): 0.44 (0.09)
    assert round(mean, 2) == 0.44 and round(sd, 2) == 0.09
    assert all(math.isnan(v) for v in mean_sd([]))
