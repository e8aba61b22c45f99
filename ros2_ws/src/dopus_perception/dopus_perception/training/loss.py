"""Soft Dice loss of the paper's Eq. 2, foreground and background averaged.

    L_c = 1 - (2 * sum(p * y) + 1) / (sum(p^2) + sum(y^2) + 1)

summed over every pixel of the batch (N = all pixels of all frames given), for the vessel class
(p = sigmoid(logit), y = label) and the background class (1 - p, 1 - y); the loss is their mean.
Computed in float32 whatever the autocast dtype of the network.
"""

from __future__ import annotations

import torch

SMOOTH = 1.0


def soft_dice(prob: torch.Tensor, target: torch.Tensor, smooth: float = SMOOTH) -> torch.Tensor:
    """Eq. 2 for one class over all elements of ``prob`` and ``target`` (same shape)."""
    prob, target = prob.float(), target.float()
    num = 2.0 * (prob * target).sum() + smooth
    den = (prob * prob).sum() + (target * target).sum() + smooth
    return 1.0 - num / den


def soft_dice_loss(logits: torch.Tensor, target: torch.Tensor, smooth: float = SMOOTH) -> torch.Tensor:
    """Mean of the vessel and background soft Dice losses; ``logits`` and ``target`` (B, 1, H, W)."""
    prob = torch.sigmoid(logits.float())
    target = target.float()
    return 0.5 * (soft_dice(prob, target, smooth) + soft_dice(1.0 - prob, 1.0 - target, smooth))
