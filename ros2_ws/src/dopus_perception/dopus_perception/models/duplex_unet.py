"""One configurable U-shaped network that covers the U-Net and DopUS-Net rows of the paper's Table III.

A *top* encoder sees a choice of input channels (``"B"``, ``"D"`` or ``"BD"``); an optional *bottom*
encoder sees the Doppler channel only. Either encoder may end in a ConvGRU stack at its bottleneck.
With two encoders their bottlenecks are concatenated and fused by a conv block. The decoder takes its
skips from the top encoder only, or from both when ``bottom_skips`` (DopUS-Net(1)).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from .blocks import CHANNELS, ConvBlock, Decoder, Encoder, State, check_input, select
from .convgru import ConvGRU


class RecurrentEncoder(nn.Module):
    """An :class:`Encoder` whose bottleneck optionally passes a :class:`ConvGRU` stack."""

    def __init__(
        self, inputs: str, filters: Sequence[int], rnn: bool, gru_hidden: Sequence[int], gru_kernels: Sequence[int]
    ) -> None:
        super().__init__()
        self.inputs = inputs
        self.encoder = Encoder(CHANNELS[inputs].stop - CHANNELS[inputs].start, filters)
        self.gru = ConvGRU(filters[-1], gru_hidden, gru_kernels) if rnn else None

    @property
    def num_state(self) -> int:
        return self.gru.num_layers if self.gru is not None else 0

    @property
    def out_channels(self) -> int:
        return self.gru.out_channels if self.gru is not None else self.encoder.out_channels[-1]

    def forward(self, x: torch.Tensor, state: State) -> tuple[list[torch.Tensor], torch.Tensor, State]:
        """-> (skip features finest first, bottleneck features, new GRU state)."""
        feats = self.encoder(select(x, self.inputs))
        bottleneck = feats[-1]
        if self.gru is None:
            return feats[:-1], bottleneck, ()
        bottleneck, state = self.gru(bottleneck, state if state else None)
        return feats[:-1], bottleneck, state


class DuplexUNet(nn.Module):
    """U-Net (one encoder) or DopUS-Net (two encoders), with or without ConvGRU bottlenecks.

    ``forward(x (B, 2, H, W), state=None) -> (logits (B, 1, H, W), new_state)``; the state is a tuple
    of tensors (top GRU layers, then bottom GRU layers), ``None`` for non-recurrent configurations.
    """

    def __init__(
        self,
        top_inputs: str = "BD",
        bottom_inputs: str | None = None,
        top_rnn: bool = False,
        bottom_rnn: bool = False,
        bottom_skips: bool = False,
        filters: Sequence[int] = (8, 16, 32, 64, 128),
        gru_hidden: Sequence[int] = (64, 64, 128),
        gru_kernels: Sequence[int] = (3, 3, 5),
    ) -> None:
        super().__init__()
        if top_inputs not in CHANNELS or bottom_inputs not in (None, *CHANNELS):
            raise ValueError(f"inputs must be one of {list(CHANNELS)}, got {top_inputs!r}/{bottom_inputs!r}")
        if bottom_inputs is None and (bottom_rnn or bottom_skips):
            raise ValueError("bottom_rnn / bottom_skips need a bottom encoder (bottom_inputs)")
        self.filters = list(filters)
        self.top = RecurrentEncoder(top_inputs, filters, top_rnn, gru_hidden, gru_kernels)
        self.bottom = (
            RecurrentEncoder(bottom_inputs, filters, bottom_rnn, gru_hidden, gru_kernels) if bottom_inputs else None
        )
        self.bottom_skips = bottom_skips
        self.fusion = ConvBlock(self.top.out_channels + self.bottom.out_channels, filters[-1]) if self.bottom else None
        skip_factor = 2 if bottom_skips else 1
        self.decoder = Decoder(
            filters, [skip_factor * f for f in filters[:-1]], bottleneck_ch=self._bottleneck_channels()
        )

    def _bottleneck_channels(self) -> int:
        return self.filters[-1] if self.fusion is not None else self.top.out_channels

    @property
    def recurrent(self) -> bool:
        return self._num_state() > 0

    def _num_state(self) -> int:
        return self.top.num_state + (self.bottom.num_state if self.bottom is not None else 0)

    def init_state(self, x: torch.Tensor) -> State | None:
        """Zero hidden state for a batch shaped like ``x`` (B, 2, H, W); ``None`` when not recurrent."""
        if not self.recurrent:
            return None
        b, _, h, w = x.shape
        factor = 2 ** (len(self.filters) - 1)
        like = x.new_zeros(b, 1, h // factor, w // factor)
        encoders = [e for e in (self.top, self.bottom) if e is not None and e.gru is not None]
        return tuple(t for e in encoders for t in e.gru.init_state(like))

    def forward(self, x: torch.Tensor, state: State | None = None) -> tuple[torch.Tensor, State | None]:
        check_input(x, len(self.filters))
        if self.recurrent and state is None:
            state = self.init_state(x)
        state = tuple(state) if state is not None else ()
        n_top = self.top.num_state
        skips, center, top_state = self.top(x, state[:n_top])
        level_skips = [[s] for s in skips]
        new_state = top_state
        if self.bottom is not None:
            b_skips, b_center, b_state = self.bottom(x, state[n_top:])
            center = self.fusion(torch.cat([center, b_center], dim=1))
            new_state = new_state + b_state
            if self.bottom_skips:
                level_skips = [[t, b] for t, b in zip(skips, b_skips, strict=True)]
        logits = self.decoder(center, level_skips)
        return logits, (new_state if self.recurrent else None)
