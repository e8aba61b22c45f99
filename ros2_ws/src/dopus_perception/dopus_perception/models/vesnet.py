"""VesNet baseline (BD-RNN): a ConvGRU on every encoder level and attention gates on the skips.

The paper compares against its own re-implementation of VesNet (Jiang et al. 2021); this one keeps the
features the paper names — duplex (B, D) input, 5×5 convolutions, a one-layer ConvGRU at every
resolution so that each skip carries temporal context, and additive attention gates on the skips — on
the family's shared blocks. Four levels of ``filters`` (16, 32, 64, 128) give 2.6 M parameters as in
Table III; VesNet+ widens them to (25, 50, 100, 200) for 6.3 M.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from .blocks import Decoder, Encoder, State, check_input, select
from .convgru import ConvGRU


class VesNet(nn.Module):
    """``forward(x (B, 2, H, W), state=None) -> (logits (B, 1, H, W), new_state)``; one state per level."""

    recurrent = True

    def __init__(
        self, filters: Sequence[int] = (16, 32, 64, 128), kernel: int = 5, gru_kernel: int = 3
    ) -> None:
        super().__init__()
        self.filters = list(filters)
        self.encoder = Encoder(2, filters, kernel)
        self.grus = nn.ModuleList(ConvGRU(f, [f], [gru_kernel]) for f in filters)
        self.decoder = Decoder(filters, attention=True, kernel=kernel)

    def init_state(self, x: torch.Tensor) -> State:
        """Zero hidden state (one tensor per level) for a batch shaped like ``x`` (B, 2, H, W)."""
        b, _, h, w = x.shape
        return tuple(x.new_zeros(b, f, h // 2**i, w // 2**i) for i, f in enumerate(self.filters))

    def forward(self, x: torch.Tensor, state: State | None = None) -> tuple[torch.Tensor, State]:
        check_input(x, len(self.filters))
        state = self.init_state(x) if state is None else state
        feats = self.encoder(select(x, "BD"))
        steps = [gru(f, (h,)) for gru, f, h in zip(self.grus, feats, state, strict=True)]
        temporal = [out for out, _ in steps]
        logits = self.decoder(temporal[-1], [[t] for t in temporal[:-1]])
        return logits, tuple(new for _, (new,) in steps)
