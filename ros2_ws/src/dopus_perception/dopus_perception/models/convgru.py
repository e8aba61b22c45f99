"""Convolutional GRU (Ballas et al.) exactly as the paper's Eq. 1, and a stack of such cells.

    z_t = sigmoid(W_z [x_t, h_{t-1}])
    r_t = sigmoid(W_r [x_t, h_{t-1}])
    h~_t = tanh(W [x_t, r_t * h_{t-1}])
    h_t = (1 - z_t) * h_{t-1} + z_t * h~_t

``W_z`` and ``W_r`` are computed by one convolution with ``2 * hidden`` output channels (the same
parameters as two separate convolutions, one kernel launch fewer). All convolutions carry a bias.

Precision: the hidden state keeps the dtype it is given while the convolutions run in the weights'
dtype. Streaming inference with bf16/fp16 weights passes an fp32 state, so the blend above — small
updates of a slowly varying state, frame after frame — is not rounded to 8 mantissa bits each frame.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn


class ConvGRUCell(nn.Module):
    """One ConvGRU layer: ``(x (B,in,H,W), h (B,hidden,H,W)) -> h_new``."""

    def __init__(self, in_ch: int, hidden: int, kernel: int) -> None:
        super().__init__()
        self.hidden = hidden
        self.gates = nn.Conv2d(in_ch + hidden, 2 * hidden, kernel, padding=kernel // 2)
        self.candidate = nn.Conv2d(in_ch + hidden, hidden, kernel, padding=kernel // 2)
        nn.init.zeros_(self.gates.bias)
        nn.init.zeros_(self.candidate.bias)

    def forward(self, x: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        """-> new hidden state, in ``h``'s dtype."""
        dtype = self.gates.weight.dtype
        x, h_low = x.to(dtype), h.to(dtype)
        z, r = torch.sigmoid(self.gates(torch.cat([x, h_low], dim=1))).chunk(2, dim=1)
        h_tilde = torch.tanh(self.candidate(torch.cat([x, r * h_low], dim=1)))
        return h + z.to(h.dtype) * (h_tilde.to(h.dtype) - h)  # = (1 - z) h + z h~


class ConvGRU(nn.Module):
    """A stack of :class:`ConvGRUCell`; layer ``i`` feeds its new hidden state to layer ``i+1``.

    The state is a tuple with one tensor per layer; the output is the last layer's hidden state, in the
    dtype of the input ``x`` (the state itself keeps its own dtype).
    """

    def __init__(self, in_ch: int, hidden: Sequence[int], kernels: Sequence[int]) -> None:
        super().__init__()
        if len(hidden) != len(kernels) or not hidden:
            raise ValueError(f"ConvGRU needs one kernel per layer, got hidden={hidden} kernels={kernels}")
        chans = [in_ch, *hidden]
        self.cells = nn.ModuleList(
            ConvGRUCell(a, h, k) for a, h, k in zip(chans[:-1], hidden, kernels, strict=True)
        )

    @property
    def out_channels(self) -> int:
        return self.cells[-1].hidden

    @property
    def num_layers(self) -> int:
        return len(self.cells)

    def init_state(self, like: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """Zero hidden states for an input shaped like ``like`` (B, C, H, W)."""
        b, _, h, w = like.shape
        return tuple(like.new_zeros(b, cell.hidden, h, w) for cell in self.cells)

    def forward(
        self, x: torch.Tensor, state: Sequence[torch.Tensor] | None = None
    ) -> tuple[torch.Tensor, tuple[torch.Tensor, ...]]:
        state = self.init_state(x) if state is None else state
        new_state = []
        out = x
        for cell, h in zip(self.cells, state, strict=True):
            out = cell(out, h)
            new_state.append(out)
        return out.to(x.dtype), tuple(new_state)
