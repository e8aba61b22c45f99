"""Geometry of the simulated scanner screen, shared by the renderer and the HSV split.

The screen is ``SCREEN_WIDTH`` x ``SCREEN_HEIGHT`` px (bgr8). Two panes of 497 x 733 px (w x h), as in
the paper's frame-grabber setup, sit side by side: B-mode left, colour Doppler right. Each pane is
filled by the full ultrasound image (51.3 mm wide, 45 mm deep), so pane pixels are anisotropic:
0.1032 mm lateral x 0.0614 mm axial. Nothing but ultrasound image pixels lies inside a pane; the
scanner's chrome (text, scales, colour bar, focus marker) is drawn outside both panes.
"""

from __future__ import annotations

from dataclasses import dataclass

SCREEN_WIDTH = 1600
SCREEN_HEIGHT = 900
PANE_WIDTH = 497
PANE_HEIGHT = 733
IMAGE_WIDTH_MM = 51.3
IMAGE_DEPTH_MM = 45.0


@dataclass(frozen=True)
class Pane:
    """A pane's top-left corner and size on the screen, in pixels."""

    x: int
    y: int
    width: int = PANE_WIDTH
    height: int = PANE_HEIGHT

    def slices(self) -> tuple[slice, slice]:
        """Row and column slices that cut this pane out of a screen array."""
        return slice(self.y, self.y + self.height), slice(self.x, self.x + self.width)


BMODE_PANE = Pane(x=482, y=120)
DOPPLER_PANE = Pane(x=1014, y=120)


def mm_per_px(width_px: int, height_px: int) -> tuple[float, float]:
    """Pixel spacing (lateral, axial) in mm when the ultrasound image is resampled to this size."""
    return IMAGE_WIDTH_MM / width_px, IMAGE_DEPTH_MM / height_px
