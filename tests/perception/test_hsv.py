"""HSV split on constructed screens: known colour pixels in, exact Doppler image out."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from dopus_common import screen
from dopus_common.config import ConfigError
from dopus_perception.hsv import HsvSplitConfig, ScreenError, split_screen

RED = (0, 0, 200)  # BGR: H 0, S 255, V 200
BLUE = (210, 40, 0)  # S 255, V 210
PALE = (120, 120, 200)  # S = 255 * 80 / 200 = 102 -> kept
TOO_PALE = (150, 150, 200)  # S = 63 -> dropped
TOO_DARK = (0, 0, 15)  # V 15 -> dropped
EDGE = (0, 0, 20)  # S 255, V 20 -> kept (thresholds are inclusive)


def blank_screen() -> np.ndarray:
    """A 1600x900 screen with chrome outside the panes: grey text and a red/blue colour bar."""
    img = np.zeros((screen.SCREEN_HEIGHT, screen.SCREEN_WIDTH, 3), np.uint8)
    cv2.putText(img, "12L3 THI 8.4MHz", (20, 60), cv2.FONT_HERSHEY_SIMPLEX, 1.0, (200, 200, 200), 2)
    img[200:600, 1530:1550] = RED  # colour bar right of the Doppler pane
    img[600:800, 1530:1550] = BLUE
    img[130:140, 20:400] = BLUE  # coloured chrome left of the B-mode pane
    return img


def identity_config(**overrides) -> HsvSplitConfig:
    """Panes of 320x320 at the default corners, output 320x320: the resize is the identity."""
    cfg = dict(bmode_width=320, bmode_height=320, doppler_width=320, doppler_height=320,
               output_width=320, output_height=320)
    cfg.update(overrides)
    return HsvSplitConfig(**cfg)


def paint(img: np.ndarray, pane: screen.Pane, rows: slice, cols: slice, bgr) -> None:
    img[pane.y + rows.start:pane.y + rows.stop, pane.x + cols.start:pane.x + cols.stop] = bgr


def test_doppler_keeps_saturated_bright_pixels_with_their_v_value() -> None:
    img = blank_screen()
    rng = np.random.default_rng(0)
    grey = rng.integers(0, 256, (320, 320), dtype=np.uint8)
    pane = screen.DOPPLER_PANE
    img[pane.y:pane.y + 320, pane.x:pane.x + 320] = grey[..., None]  # grey B-mode showing through
    swatches = {RED: 200, BLUE: 210, PALE: 200, TOO_PALE: 0, TOO_DARK: 0, EDGE: 20}
    expected = np.zeros((320, 320), np.uint8)
    for i, (colour, value) in enumerate(swatches.items()):
        rows, cols = slice(10 + 40 * i, 30 + 40 * i), slice(50, 90 + 7 * i)
        paint(img, pane, rows, cols, colour)
        expected[rows, cols] = value
    _, doppler = split_screen(img, identity_config())
    np.testing.assert_array_equal(doppler, expected)


def test_bmode_is_the_grey_pane_and_ignores_chrome() -> None:
    img = blank_screen()
    pane = screen.BMODE_PANE
    rng = np.random.default_rng(1)
    img[pane.y:pane.y + 320, pane.x:pane.x + 320] = rng.integers(0, 256, (320, 320, 3), dtype=np.uint8)
    bmode, doppler = split_screen(img, identity_config())
    expected = cv2.cvtColor(np.ascontiguousarray(img[pane.y:pane.y + 320, pane.x:pane.x + 320]), cv2.COLOR_BGR2GRAY)
    np.testing.assert_array_equal(bmode, expected)
    assert not doppler.any()  # the coloured chrome lies outside the Doppler pane


def test_default_geometry_matches_the_simulator_screen() -> None:
    img = blank_screen()
    pane = screen.DOPPLER_PANE
    paint(img, pane, slice(300, 420), slice(200, 300), RED)  # a 100x120 px vessel in pane pixels
    img[screen.BMODE_PANE.slices()] = 90
    bmode, doppler = split_screen(img)
    assert bmode.shape == doppler.shape == (320, 320) and bmode.dtype == doppler.dtype == np.uint8
    assert np.all(bmode == 90)
    sx, sy = 320 / screen.PANE_WIDTH, 320 / screen.PANE_HEIGHT
    ys, xs = np.nonzero(doppler)
    assert abs(ys.mean() - 360 * sy) < 2 and abs(xs.mean() - 250 * sx) < 2
    assert doppler[int(360 * sy), int(250 * sx)] == 200
    # interior area ~ 100*sx x 120*sy output pixels
    assert abs(np.count_nonzero(doppler == 200) - 100 * sx * 120 * sy) < 0.25 * 100 * sx * 120 * sy


def test_border_margin_zeroes_the_doppler_rim_only() -> None:
    img = blank_screen()
    pane = screen.DOPPLER_PANE
    paint(img, pane, slice(0, 320), slice(0, 320), RED)
    _, doppler = split_screen(img, identity_config(border_margin=10))
    assert not doppler[:10].any() and not doppler[-10:].any()
    assert not doppler[:, :10].any() and not doppler[:, -10:].any()
    assert np.all(doppler[10:-10, 10:-10] == 200)


@pytest.mark.parametrize(
    "bad",
    [
        np.zeros((900, 1600, 3), np.float32),
        np.zeros((900, 1600), np.uint8),
        np.zeros((900, 1600, 4), np.uint8),
        np.zeros((899, 1600, 3), np.uint8),
        np.zeros((900, 1280, 3), np.uint8),
        [[0, 0, 0]],
    ],
    ids=["float", "mono", "bgra", "short", "narrow", "list"],
)
def test_wrong_screens_are_rejected(bad) -> None:
    with pytest.raises(ScreenError):
        split_screen(bad)


def test_screen_error_is_a_value_error() -> None:
    assert issubclass(ScreenError, ValueError)


@pytest.mark.parametrize(
    "overrides",
    [
        {"doppler_x": 1200},  # pane runs off the right edge
        {"bmode_y": 200},  # pane runs off the bottom
        {"output_width": 300},  # not a multiple of 16
        {"saturation_min": 300},
        {"border_margin": 250},
    ],
)
def test_bad_configs_are_rejected(overrides) -> None:
    with pytest.raises(ConfigError):
        split_screen(blank_screen(), HsvSplitConfig(**overrides))


def test_output_size_is_configurable() -> None:
    bmode, doppler = split_screen(blank_screen(), HsvSplitConfig(output_width=160, output_height=128))
    assert bmode.shape == doppler.shape == (128, 160)
