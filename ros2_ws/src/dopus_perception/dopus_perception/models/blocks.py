"""Building blocks shared by every network of the family: conv block, encoder, decoder, attention gate.

All blocks keep the spatial size except the encoder's max-pool (÷2) and the decoder's transposed
convolution (×2), so a network with ``L`` levels accepts any H, W divisible by ``2**(L-1)``.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

State = tuple[torch.Tensor, ...]
CHANNELS = {"B": slice(0, 1), "D": slice(1, 2), "BD": slice(0, 2)}


def select(x: torch.Tensor, inputs: str) -> torch.Tensor:
    """The channels named by ``inputs`` of a duplex tensor (B, 2, H, W): channel 0 B-mode, 1 Doppler."""
    return x[:, CHANNELS[inputs]]


def cat_channels(tensors: Sequence[torch.Tensor]) -> torch.Tensor:
    """The tensors concatenated along the channels (the tensor itself when there is one)."""
    return torch.cat(list(tensors), dim=1) if len(tensors) > 1 else tensors[0]


def check_input(x: torch.Tensor, levels: int) -> None:
    """Reject input that is not (B, 2, H, W) with H, W divisible by ``2**(levels-1)``."""
    if torch.jit.is_tracing():  # shapes are fixed by the example input of a trace
        return
    factor = 2 ** (levels - 1)
    if x.dim() != 4 or x.shape[1] != 2:
        raise ValueError(f"expected duplex input (B, 2, H, W), got shape {tuple(x.shape)}")
    if x.shape[2] % factor or x.shape[3] % factor:
        raise ValueError(f"input H, W must be divisible by {factor}, got {tuple(x.shape[2:])}")


class ConvBlock(nn.Sequential):
    """Two (k×k conv, BatchNorm, ReLU) layers: ``in_ch -> out_ch -> out_ch``."""

    def __init__(self, in_ch: int, out_ch: int, kernel: int = 3) -> None:
        pad = kernel // 2
        super().__init__(
            nn.Conv2d(in_ch, out_ch, kernel, padding=pad),
            nn.BatchNorm2d(out_ch),
            nn.ReLU(inplace=True),
            nn.Conv2d(out_ch, out_ch, kernel, padding=pad),
            nn.BatchNorm2d(out_ch),
            nn.ReLU(inplace=True),
        )


class Encoder(nn.Module):
    """``len(filters)`` conv blocks with a 2×2 max-pool between consecutive levels.

    ``forward`` returns the feature map of every level, finest first; the last one is the bottleneck.
    """

    def __init__(self, in_ch: int, filters: Sequence[int], kernel: int = 3) -> None:
        super().__init__()
        chans = [in_ch, *filters]
        self.blocks = nn.ModuleList(ConvBlock(a, b, kernel) for a, b in zip(chans[:-1], chans[1:], strict=True))
        self.pool = nn.MaxPool2d(2)

    @property
    def out_channels(self) -> list[int]:
        return [block[0].out_channels for block in self.blocks]

    def forward(self, x: torch.Tensor) -> list[torch.Tensor]:
        feats = []
        for i, block in enumerate(self.blocks):
            x = block(x if i == 0 else self.pool(x))
            feats.append(x)
        return feats


class AttentionGate(nn.Module):
    """Additive attention gate on a skip connection (Oktay et al., Attention U-Net).

    The coarser gating signal ``g`` is projected and upsampled to the skip's size; ``sigmoid(psi(relu(
    Wx x + Wg g)))`` is a one-channel map that weights the skip features ``x``.
    """

    def __init__(self, skip_ch: int, gate_ch: int, inter_ch: int | None = None) -> None:
        super().__init__()
        inter_ch = inter_ch or max(skip_ch // 2, 1)
        self.theta_x = nn.Conv2d(skip_ch, inter_ch, 1, bias=False)
        self.phi_g = nn.Conv2d(gate_ch, inter_ch, 1)
        self.psi = nn.Conv2d(inter_ch, 1, 1)

    def forward(self, x: torch.Tensor, g: torch.Tensor) -> torch.Tensor:
        gate = nn.functional.interpolate(self.phi_g(g), size=x.shape[-2:], mode="bilinear", align_corners=False)
        alpha = torch.sigmoid(self.psi(torch.relu(self.theta_x(x) + gate)))
        return x * alpha


class UpBlock(nn.Module):
    """ConvTranspose (4/2/1) ``in_ch -> out_ch``, concat the skip(s), conv block ``-> out_ch``."""

    def __init__(self, in_ch: int, skip_ch: int, out_ch: int, kernel: int = 3) -> None:
        super().__init__()
        self.up = nn.ConvTranspose2d(in_ch, out_ch, kernel_size=4, stride=2, padding=1)
        self.conv = ConvBlock(out_ch + skip_ch, out_ch, kernel)

    def forward(self, x: torch.Tensor, skips: Sequence[torch.Tensor]) -> torch.Tensor:
        return self.conv(torch.cat([*skips, self.up(x)], dim=1))


def _input_channels(conv: nn.Conv2d, channels: slice, bias: bool) -> nn.Conv2d:
    """A copy of ``conv`` that reads only the input ``channels`` (its weights cut along the input axis)."""
    weight = conv.weight[:, channels]
    part = nn.Conv2d(weight.shape[1], conv.out_channels, conv.kernel_size, conv.stride, conv.padding, conv.dilation,
                     bias=bias).to(weight.device, weight.dtype)
    with torch.no_grad():
        part.weight.copy_(weight)
        if bias:
            part.bias.copy_(conv.bias)
    return part


class SplitUpBlock(nn.Module):
    """The function of a trained :class:`UpBlock` without its concatenated tensor, for inference.

    The first convolution is cut along its input channels: ``conv(cat[skip, up]) = conv_skip(skip) +
    conv_up(up)`` with the same weights. On OpenVINO's CPU plugin a channel concat of a few channels at
    full resolution runs a reference kernel, while the sum fuses into the second convolution.
    """

    def __init__(self, block: UpBlock) -> None:
        super().__init__()
        first = block.conv[0]
        skip_ch = first.in_channels - block.up.out_channels
        self.up = block.up
        self.conv_skip = _input_channels(first, slice(0, skip_ch), bias=False)
        self.conv_up = _input_channels(first, slice(skip_ch, None), bias=first.bias is not None)
        self.rest = nn.Sequential(*list(block.conv)[1:])

    def forward(self, x: torch.Tensor, skips: Sequence[torch.Tensor]) -> torch.Tensor:
        return self.rest(self.conv_skip(cat_channels(skips)) + self.conv_up(self.up(x)))


def split_skip_concats(model: nn.Module) -> nn.Module:
    """Replace every :class:`UpBlock` of ``model``'s decoders by its :class:`SplitUpBlock` (in place)."""
    for decoder in [m for m in model.modules() if isinstance(m, Decoder)]:
        decoder.ups = nn.ModuleList(SplitUpBlock(up) if isinstance(up, UpBlock) else up for up in decoder.ups)
    return model


class Decoder(nn.Module):
    """U-Net decoder: one :class:`UpBlock` per level above the bottleneck, then a 1×1 head (logits).

    ``filters`` are the encoder's channels finest first (the decoder mirrors them); ``skip_channels``
    are the channels concatenated at each level (finest first), e.g. doubled when two encoders skip.
    With ``attention`` each skip passes an :class:`AttentionGate` driven by the coarser decoder state.
    """

    def __init__(
        self,
        filters: Sequence[int],
        skip_channels: Sequence[int] | None = None,
        attention: bool = False,
        kernel: int = 3,
        out_ch: int = 1,
        bottleneck_ch: int | None = None,
    ) -> None:
        super().__init__()
        skip_channels = list(skip_channels or filters[:-1])
        ins = [*filters[1:-1], bottleneck_ch or filters[-1]]  # channels entering each up block
        levels = range(len(filters) - 2, -1, -1)  # coarse to fine, bottleneck excluded
        self.ups = nn.ModuleList(UpBlock(ins[i], skip_channels[i], filters[i], kernel) for i in levels)
        self.gates = nn.ModuleList(
            AttentionGate(skip_channels[i], ins[i]) if attention else nn.Identity() for i in levels
        )
        self.head = nn.Conv2d(filters[0], out_ch, 1)

    def forward(self, bottleneck: torch.Tensor, skips: Sequence[Sequence[torch.Tensor]]) -> torch.Tensor:
        """``skips[k]`` are the tensors concatenated at the k-th level, finest first."""
        x = bottleneck
        for up, gate, level_skips in zip(self.ups, self.gates, reversed(skips), strict=True):
            cat = cat_channels(level_skips)
            if isinstance(gate, AttentionGate):
                cat = gate(cat, x)
            x = up(x, [cat])
        return self.head(x)
